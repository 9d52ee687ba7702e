//! The `engage` command: parse, set up logging, dispatch, map the outcome to an exit code.

use std::process::ExitCode;

use clap::Parser;

mod cli;

fn main() -> ExitCode {
    let args = match cli::Cli::try_parse() {
        Ok(a) => a,
        Err(e) => {
            let code = if e.use_stderr() {
                cli::EXIT_USAGE
            } else {
                cli::EXIT_OK
            };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    cli::init_logging(args.global.verbose, args.global.quiet);
    let ctx = cli::Context::new(&args.global);
    match cli::dispatch(&ctx, args.command) {
        Ok(cli::Outcome::Ok) => ExitCode::from(cli::EXIT_OK),
        Ok(cli::Outcome::Warnings(n)) => {
            tracing::warn!("finished with {n} warning(s)");
            ExitCode::from(cli::EXIT_WARNINGS)
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(cli::EXIT_ERROR)
        }
    }
}
