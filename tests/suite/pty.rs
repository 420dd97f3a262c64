//! The real workbench binary in a pseudo-terminal: it starts on the built-in default, takes
//! keys, quits, and hands the terminal back (alternate screen left, cursor shown, raw mode off).

use std::time::Duration;

use rexpect::session::spawn_command;

fn session(args: &[&str]) -> rexpect::session::PtySession {
    // rexpect's pty starts without a size: give it one, as a terminal emulator would.
    let mut command = std::process::Command::new("sh");
    command
        .arg("-c")
        .arg(r#"stty rows 30 cols 100 && exec "$0" "$@""#)
        .arg(env!("CARGO_BIN_EXE_trackside"))
        .args(args)
        .env("TERM", "xterm-256color")
        .env("NO_COLOR", "1");
    spawn_command(command, Some(Duration::from_secs(20).as_millis() as u64))
        .expect("spawn trackside")
}

#[test]
fn starts_takes_keys_and_restores_the_terminal_on_quit() {
    let mut p = session(&[]);
    // The screen is drawn in runs of changed cells, so look for single words.
    p.exp_string("trackside").expect("the tab line");
    p.exp_string("Derived").expect("derived quantities");
    // Down to the CG height, nudge it, then quit: the workbench must ask, since there is a change.
    p.send("jjjl").unwrap();
    p.flush().unwrap();
    p.exp_string("[modified]")
        .expect("the edit marks the setup modified");
    p.send("q").unwrap();
    p.flush().unwrap();
    p.exp_string("discard").expect("asks before losing changes");
    p.send("y").unwrap();
    p.flush().unwrap();
    // Leaving the alternate screen and showing the cursor is the terminal handed back.
    p.exp_string("\u{1b}[?1049l")
        .expect("alternate screen left");
    p.exp_string("\u{1b}[?25h").expect("cursor shown again");
    p.exp_eof().expect("the program ends");
    let status = p.process.wait().expect("exit status");
    assert!(
        matches!(status, rexpect::process::wait::WaitStatus::Exited(_, 0)),
        "{status:?}"
    );
}

#[test]
fn an_invalid_setup_is_refused_before_the_terminal_is_touched() {
    let fixture = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/bad/negative-mass.toml"
    );
    let mut p = session(&[fixture]);
    p.exp_string("vehicle.mass_kg: -285 is out of range")
        .expect("the problem is printed");
    p.exp_eof().expect("the program ends");
    let status = p.process.wait().expect("exit status");
    assert!(
        matches!(status, rexpect::process::wait::WaitStatus::Exited(_, 1)),
        "{status:?}"
    );
}
