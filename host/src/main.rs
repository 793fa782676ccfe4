//! The `railslip` command-line tool. Thin: parse arguments, call the library, map errors to
//! exit codes (2 for bad input, 1 for everything else, 101 for an internal error).

use std::process::ExitCode;

use clap::Parser;
use clap::error::ErrorKind;

/// The exit code of an internal error (a panic: a bug, whatever the input), Rust's own.
const INTERNAL_ERROR: u8 = 101;

fn main() -> ExitCode {
    // NOTE: one line, as for any other error. The panic still unwinds, so every staging
    // directory and temporary file on the way is removed by its drop guard before exit.
    std::panic::set_hook(Box::new(|info| {
        // NOTE: a panic that `panic_guard::catch` turns into a refusal is not an error.
        if railslip::panic_guard::is_quiet() {
            return;
        }
        let what = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| (*s).to_owned())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        let at = info
            .location()
            .map_or_else(String::new, |l| format!(" at {}:{}", l.file(), l.line()));
        eprintln!(
            "railslip: internal error (a bug; please report it with the command line): {}{at}",
            railslip::show::excerpt_to(&what, 200)
        );
    }));
    let cli = match railslip::cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_error(&e),
    };
    match std::panic::catch_unwind(move || railslip::cli::run(cli)) {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(err)) => {
            eprintln!("railslip: error: {err}");
            ExitCode::from(err.exit_code())
        }
        Err(_) => ExitCode::from(INTERNAL_ERROR),
    }
}

/// A command line clap refuses: one line naming the flag or value, exit code 2, as for
/// any other bad input (clap's own report adds usage and tips over several lines). Help
/// and version requests, and help shown for a missing subcommand, print as clap has them.
fn usage_error(e: &clap::Error) -> ExitCode {
    if matches!(
        e.kind(),
        ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    ) {
        e.exit();
    }
    eprintln!("railslip: error: {}", one_line(&e.render().to_string()));
    ExitCode::from(2)
}

/// The first paragraph of a clap report on one line: its first line without clap's
/// `error: `, and the indented lines that list what it names (the missing arguments).
fn one_line(report: &str) -> String {
    let mut lines = report.lines().take_while(|l| !l.trim().is_empty());
    let first = lines.next().unwrap_or("invalid command line");
    let first = first.strip_prefix("error: ").unwrap_or(first);
    let named: Vec<&str> = lines.map(str::trim).collect();
    let line = if named.is_empty() {
        first.to_owned()
    } else {
        format!("{first} {}", named.join(", "))
    };
    railslip::show::excerpt_to(&line, 200)
}
