//! The `railslip` command-line tool. Thin: parse arguments, call the library, map errors to
//! exit codes (2 for bad input, 1 for everything else, 101 for an internal error).

use std::process::ExitCode;

use clap::Parser;

/// The exit code of an internal error (a panic: a bug, whatever the input), Rust's own.
const INTERNAL_ERROR: u8 = 101;

fn main() -> ExitCode {
    // NOTE: one line, as for any other error. The panic still unwinds, so every staging
    // directory and temporary file on the way is removed by its drop guard before exit.
    std::panic::set_hook(Box::new(|info| {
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
    let cli = railslip::cli::Cli::parse();
    match std::panic::catch_unwind(move || railslip::cli::run(cli)) {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(err)) => {
            eprintln!("railslip: error: {err}");
            ExitCode::from(err.exit_code())
        }
        Err(_) => ExitCode::from(INTERNAL_ERROR),
    }
}
