//! `engage completions SHELL`: prints a completion script.

use clap::{Args, CommandFactory};

use super::{Cli, Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct CompletionsArgs {
    /// bash, zsh, fish, elvish or powershell.
    pub shell: clap_complete::Shell,
}

pub fn run(_ctx: &Context, args: CompletionsArgs) -> anyhow::Result<Outcome> {
    clap_complete::generate(
        args.shell,
        &mut Cli::command(),
        "engage",
        &mut std::io::stdout(),
    );
    Ok(Outcome::Ok)
}
