//! The `trackside` command line: parses arguments and calls the library.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use trackside::cli;
use trackside::cli::tyre_eval;
use trackside::setup::choice::TyreModel;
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
    /// Compare against another setup file, or against SETUP as committed at a git revision
    /// (git:REV, e.g. git:HEAD~1): every header shows the difference (checked like `check`;
    /// a bad one exits 1).
    #[arg(long, value_name = "OTHER.toml|git:REV")]
    baseline: Option<String>,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Check setup files; prints file:line:col: key: problem for each problem.
    Check {
        /// Setup files (TOML) to check; each valid one prints "FILE: ok (NAME)".
        #[arg(required = true)]
        setups: Vec<PathBuf>,
    },
    /// Print every table, as text or JSON.
    Report {
        /// Setup file (default: the built-in FS EV setup).
        setup: Option<PathBuf>,
        /// Print one JSON document instead of text tables.
        #[arg(long)]
        json: bool,
        /// Override a setup key, e.g. vehicle.cg_height_m=0.30 (repeatable; checked like the
        /// file, a bad one exits 1).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Only this table, by its id (the CSV file's name without .csv, e.g. ride_cases);
        /// repeatable, printed in the order given; an unknown id exits 1 and lists them all.
        #[arg(long = "table", value_name = "ID")]
        table: Vec<String>,
        /// The headline figures of every analysis, one screen long (with --table, the
        /// figures first, then those tables).
        #[arg(long)]
        summary: bool,
        /// The track of the lap (`lap`, lap_trace, lap_sectors, lap_corners) in place of the
        /// setup's events.autocross_track: a centre-line (x_m,y_m) or segments
        /// (kind,length_m,radius_m) CSV, or a shipped track's name (fs-autocross, ...); a bad
        /// file exits 1.
        #[arg(long, value_name = "FILE")]
        track: Option<PathBuf>,
    },
    /// Compare two setups: the keys that differ, then every headline figure of both with
    /// the difference (exit 0 whatever differs).
    Compare {
        /// The setup compared against.
        base: PathBuf,
        /// The setup compared with it.
        other: PathBuf,
        /// Print one JSON document (`compare`: `changed_keys`, `figures`).
        #[arg(long)]
        json: bool,
    },
    /// Write every table and series as CSV files into a folder.
    Export {
        /// Setup file (default: the built-in FS EV setup).
        setup: Option<PathBuf>,
        /// Folder to write the CSV files into (created if missing).
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Override a setup key, e.g. vehicle.cg_height_m=0.30 (repeatable; checked like the
        /// file, a bad one exits 1).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// The track of the lap (`lap`, lap_trace, lap_sectors, lap_corners) in place of the
        /// setup's events.autocross_track: a centre-line (x_m,y_m) or segments
        /// (kind,length_m,radius_m) CSV, or a shipped track's name (fs-autocross, ...); a bad
        /// file exits 1.
        #[arg(long, value_name = "FILE")]
        track: Option<PathBuf>,
    },
    /// Write every chart the screens draw as an SVG file into a folder (file names in the
    /// README's "Plots").
    Plot {
        /// Setup file (default: the built-in FS EV setup).
        setup: Option<PathBuf>,
        /// Folder to write the SVG files into (created if missing).
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Override a setup key, e.g. vehicle.cg_height_m=0.30 (repeatable; checked like the
        /// file, a bad one exits 1).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// The track of the lap charts in place of the setup's events.autocross_track: a
        /// centre-line (x_m,y_m) or segments (kind,length_m,radius_m) CSV, or a shipped
        /// track's name (fs-autocross, ...); a bad file exits 1.
        #[arg(long, value_name = "FILE")]
        track: Option<PathBuf>,
    },
    /// Solve the setup at every point of a grid (or a Latin hypercube) of setup values and
    /// write one CSV row per point: the varied keys, the outputs, the reason a point breaks a
    /// rule.
    Sweep {
        /// Setup file (default: the built-in FS EV setup).
        setup: Option<PathBuf>,
        /// A setup key and its values, KEY=FROM:TO:N (N values from FROM to TO, both
        /// included; with --method lhs, N may be left out); repeatable, the first changes
        /// slowest on a grid.
        #[arg(long = "vary", value_name = "KEY=FROM:TO:N", required = true)]
        vary: Vec<String>,
        /// grid: every combination; lhs: a Latin hypercube of --samples points.
        #[arg(long, value_enum, default_value = "grid")]
        method: SweepMethod,
        /// The number of points of a Latin hypercube.
        #[arg(long, value_name = "N")]
        samples: Option<usize>,
        /// The Latin hypercube's seed (default 1): the same seed, the same points.
        #[arg(long, value_name = "S")]
        seed: Option<u64>,
        /// The outputs, comma separated, by their `report --json` paths
        /// (accel.t_75m_event_s,events.points_total); default: the headline figures.
        #[arg(long, value_name = "LIST")]
        outputs: Option<String>,
        /// The CSV file to write (atomically, when every point is solved).
        #[arg(long, value_name = "FILE.csv")]
        out: PathBuf,
        /// Solve N points at a time (default: one per core).
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
        jobs: Option<u16>,
        /// Solve only the I-th of N interleaved parts: the points k with k mod N = I, I from 0.
        #[arg(long, value_name = "I/N")]
        shard: Option<String>,
    },
    /// Tyre model tools.
    Tyre {
        #[command(subcommand)]
        command: TyreCommand,
    },
    /// Write the default setup, with its comments, to a new file.
    New {
        /// Where to write the setup (TOML).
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
    /// Evaluate a tyre model on a grid of operating points (CSV in, CSV out, ISO-W, SI).
    ///
    /// The grid has the columns Fz_N,kappa,alpha_rad,gamma_rad,Vx_mps and optionally P_Pa,
    /// each value within its physical range (|Fz_N| <= 1e5, |kappa| <= 1.5,
    /// |alpha_rad| <= pi/2, |gamma_rad| <= 0.5, |Vx_mps| <= 200, P_Pa 1e4..=1e6; a value
    /// outside is refused with its line, exit 1); the output repeats them and adds
    /// Fx_N,Fy_N,Mz_Nm,Mx_Nm,My_Nm (empty where the model has no such output, or none that is
    /// a finite number).
    Eval {
        /// Grid of operating points (CSV with a header row).
        #[arg(long, value_name = "IN.csv")]
        grid: PathBuf,
        /// Tyre property file (.tir) to evaluate.
        #[arg(long, value_name = "FILE", conflicts_with_all = ["setup", "axle"])]
        tir: Option<PathBuf>,
        /// Setup whose tyre to evaluate (default: the built-in FS EV setup).
        #[arg(long, value_name = "SETUP")]
        setup: Option<PathBuf>,
        /// Which axle's tyre of the setup.
        #[arg(long, value_enum, default_value = "front")]
        axle: Axle,
        /// Tyre model (default: mf with --tir, the setup's tyres.model otherwise).
        #[arg(long, value_enum)]
        model: Option<Model>,
        /// Write the CSV here (atomically) instead of to stdout.
        #[arg(long, value_name = "OUT.csv")]
        out: Option<PathBuf>,
    },
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum SweepMethod {
    Grid,
    Lhs,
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

impl TyreCommand {
    fn run(self) -> u8 {
        match self {
            TyreCommand::Eval {
                grid,
                tir,
                setup,
                axle,
                model,
                out,
            } => {
                let axle = match axle {
                    Axle::Front => trackside::tyre::axle::Axle::Front,
                    Axle::Rear => trackside::tyre::axle::Axle::Rear,
                };
                let source = match tir {
                    Some(tir) => tyre_eval::Source::Tir(tir),
                    None => tyre_eval::Source::Setup(setup, axle),
                };
                let model = model.map(|m| match m {
                    Model::Mf => TyreModel::Mf,
                    Model::Simple => TyreModel::Simple,
                    Model::Fiala => TyreModel::Fiala,
                    Model::Brush => TyreModel::Brush,
                });
                cli::tyre_eval(&tyre_eval::Request {
                    grid,
                    source,
                    model,
                    out,
                })
            }
        }
    }
}

fn main() -> ExitCode {
    let args = Args::parse();
    let code = match args.command {
        None => match cli::open(args.setup.as_deref(), &[])
            .and_then(|file| Ok((cli::baseline(args.baseline.as_deref(), &file)?, file)))
        {
            Ok((baseline, file)) => match tui::run(file, baseline, Theme::from_env(args.ascii)) {
                Ok(()) => cli::OK,
                Err(e) => {
                    eprintln!("trackside: terminal error: {e}");
                    cli::INVALID
                }
            },
            Err(code) => code,
        },
        Some(Command::Check { setups }) => cli::check(&setups),
        Some(Command::Report {
            setup,
            json,
            set,
            table,
            summary,
            track,
        }) => cli::report(
            setup.as_deref(),
            &cli::ReportRequest {
                json,
                set: &set,
                tables: &table,
                summary,
                track: track.as_deref(),
            },
        ),
        Some(Command::Compare { base, other, json }) => cli::compare(&base, &other, json),
        Some(Command::Export {
            setup,
            out,
            set,
            track,
        }) => cli::export(setup.as_deref(), &out, &set, track.as_deref()),
        Some(Command::Plot {
            setup,
            out,
            set,
            track,
        }) => cli::plot(setup.as_deref(), &out, &set, track.as_deref()),
        Some(Command::Sweep {
            setup,
            vary,
            method,
            samples,
            seed,
            outputs,
            out,
            jobs,
            shard,
        }) => cli::sweep(&cli::sweep::Request {
            setup: setup.as_deref(),
            vary: &vary,
            lhs: method == SweepMethod::Lhs,
            samples,
            seed,
            outputs: outputs.as_deref(),
            out: &out,
            jobs: jobs.map(usize::from),
            shard: shard.as_deref(),
        }),
        Some(Command::Tyre { command }) => command.run(),
        Some(Command::New { path, force }) => cli::new(&path, force),
        Some(Command::Keys) => cli::keys(),
    };
    ExitCode::from(code)
}
