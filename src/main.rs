//! The `engage` command: parse, set up logging, dispatch, map the outcome to an exit code.

use std::process::ExitCode;

use clap::Parser;

mod cli;

/// Whether `e` (or one of its causes) is a write to a closed pipe (`engage laser | head`).
fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// A reader of the output that went away (`| head`) ends the command quietly, as for any
/// Unix filter: `print!` reports it by panicking, which becomes exit 0 here.
fn quiet_on_broken_pipe() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let text = info
            .payload()
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| info.payload().downcast_ref::<&str>().copied())
            .unwrap_or("");
        if text.contains("Broken pipe") || text.contains("os error 32") {
            std::process::exit(cli::EXIT_OK as i32);
        }
        default(info)
    }));
}

fn main() -> ExitCode {
    quiet_on_broken_pipe();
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
    // a damaged recording read in part makes the command's result one with warnings
    let outcome = cli::Context::new(&args.global)
        .and_then(|ctx| cli::dispatch(&ctx, args.command))
        .map(|o| {
            let lost = engage::recording::losses_seen();
            match o {
                _ if lost == 0 => o,
                cli::Outcome::Ok => cli::Outcome::Warnings(lost),
                cli::Outcome::Warnings(n) => cli::Outcome::Warnings(n + lost),
            }
        });
    match outcome {
        Ok(cli::Outcome::Ok) => ExitCode::from(cli::EXIT_OK),
        Ok(cli::Outcome::Warnings(n)) => {
            tracing::warn!("finished with {n} warning(s)");
            ExitCode::from(cli::EXIT_WARNINGS)
        }
        Err(e) if is_broken_pipe(&e) => ExitCode::from(cli::EXIT_OK),
        Err(e) => {
            eprintln!("error: {}", cli::one_line(&e));
            ExitCode::from(cli::EXIT_ERROR)
        }
    }
}
