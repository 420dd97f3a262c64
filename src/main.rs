//! The `trackside` command line: parses arguments and calls the library.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use trackside::cli;
use trackside::setup::Override;
use trackside::tui::{self, theme::Theme};

/// A terminal workbench for Formula Student vehicle dynamics.
#[derive(Parser)]
#[command(name = "trackside", version, args_conflicts_with_subcommands = true)]
struct Args {
    /// Setup file to open in the workbench (default: the built-in FS EV setup).
    setup: Option<PathBuf>,
    /// Plain ASCII borders and charts.
    #[arg(long)]
    ascii: bool,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Check setup files; prints file:line:col: key: problem for each problem.
    Check {
        #[arg(required = true)]
        setups: Vec<PathBuf>,
    },
    /// Print every table, as text or JSON.
    Report {
        setup: Option<PathBuf>,
        #[arg(long)]
        json: bool,
        /// Override a setup key, e.g. vehicle.cg_height_m=0.30 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<Override>,
    },
    /// Write every table and series as CSV files into a folder.
    Export {
        setup: Option<PathBuf>,
        #[arg(long)]
        out: PathBuf,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<Override>,
    },
    /// Tyre model tools.
    Tyre {
        #[command(subcommand)]
        command: TyreCommand,
    },
    /// Write the default setup, with its comments, to a new file.
    New {
        path: PathBuf,
        /// Overwrite an existing file.
        #[arg(long)]
        force: bool,
    },
    /// List every setup key with its unit, range and default (Markdown).
    Keys,
}

#[derive(Subcommand)]
enum TyreCommand {
    /// Evaluate a tyre model on a grid of operating points.
    Eval {
        #[arg(long)]
        grid: PathBuf,
        #[arg(long, conflicts_with = "setup")]
        tir: Option<PathBuf>,
        #[arg(long)]
        setup: Option<PathBuf>,
        #[arg(long, value_enum, default_value = "front", requires = "setup")]
        axle: Axle,
        #[arg(long, value_enum)]
        model: Option<Model>,
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum Axle {
    Front,
    Rear,
}

#[derive(Clone, Copy, ValueEnum)]
enum Model {
    Mf,
    Simple,
    Fiala,
    Brush,
}

fn main() -> ExitCode {
    let args = Args::parse();
    let code = match args.command {
        None => match cli::open(args.setup.as_deref(), &[]) {
            Ok(file) => match tui::run(file, Theme::from_env(args.ascii)) {
                Ok(()) => cli::OK,
                Err(e) => {
                    eprintln!("trackside: terminal error: {e}");
                    cli::INVALID
                }
            },
            Err(code) => code,
        },
        Some(Command::Check { setups }) => cli::check(&setups),
        Some(Command::Report { setup, json, set }) => cli::report(setup.as_deref(), json, &set),
        Some(Command::Export { setup, out, set }) => cli::export(setup.as_deref(), &out, &set),
        Some(Command::Tyre {
            command: TyreCommand::Eval { .. },
        }) => cli::tyre_eval(),
        Some(Command::New { path, force }) => cli::new(&path, force),
        Some(Command::Keys) => cli::keys(),
    };
    ExitCode::from(code)
}
