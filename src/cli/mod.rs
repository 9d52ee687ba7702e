//! Command-line interface: every clap type lives here or in the subcommand's own file;
//! each subcommand has `run(&Context, Args) -> anyhow::Result<Outcome>` and only parses
//! arguments, calls the library and reports.
//!
//! Exit codes: 0 success, 1 error, 2 usage error, 3 finished with warnings (for example
//! skipped sessions or label contradictions left unresolved).

use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};

mod audio;
mod body;
mod completions;
mod cv;
mod detect;
mod evaluate;
mod extract;
mod faces;
mod inspect;
mod kmeans;
mod label;
mod laser;
mod merge;
mod mrmr;
mod predict;
mod reproduce;
mod schema;
mod simulate;
mod train;

pub const EXIT_OK: u8 = 0;
pub const EXIT_ERROR: u8 = 1;
pub const EXIT_USAGE: u8 = 2;
pub const EXIT_WARNINGS: u8 = 3;

/// engage: multimodal starting-engagement corpora and experiments for companion robots.
#[derive(Debug, Parser, PartialEq)]
#[command(name = "engage", version, about, long_about = None, after_help = "Exit codes: 0 ok, 1 error, 2 usage, 3 finished with warnings.")]
pub struct Cli {
    #[command(flatten)]
    pub global: GlobalArgs,
    #[command(subcommand)]
    pub command: Command,
}

/// Options every subcommand takes.
#[derive(Debug, Args, PartialEq, Clone, Default)]
pub struct GlobalArgs {
    /// More log output on stderr (-v info, -vv debug, -vvv trace).
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    pub verbose: u8,
    /// Only errors on stderr; no progress bars.
    #[arg(short, long, global = true, conflicts_with = "verbose")]
    pub quiet: bool,
    /// Do not check MCAP chunk, data and summary CRCs (faster on a copy known to be intact;
    /// damage inside a chunk then goes unnoticed unless its decompressor sees it).
    #[arg(long, global = true)]
    pub skip_crc: bool,
    /// The laser's leg detector from this file (written by `engage train-legs --out`), in
    /// place of the one engage ships: one trained for another scanner, or with `--context`.
    #[arg(long, global = true, value_name = "FILE")]
    pub leg_model: Option<std::path::PathBuf>,
}

#[derive(Debug, Subcommand, PartialEq)]
pub enum Command {
    /// Write a synthetic corpus (recordings, notes, ground truth) from a simulation config.
    Simulate(simulate::SimulateArgs),
    /// Show a recording's channels, message counts, time span, rates and usable sensors.
    Inspect(inspect::InspectArgs),
    /// Extract 80 ms frames from recordings (a corpus directory or one recording).
    Extract(extract::ExtractArgs),
    /// Label a corpus's frames with the five classes (or three), write review sheets.
    Label(label::LabelArgs),
    /// Cross-validate an SVM or MLP on a table or an experiment config (per-class precision, recall, F1).
    Cv(cv::CvArgs),
    /// Fit an SVM or MLP on a whole table (or some sessions) and write a model file.
    Train(train::TrainArgs),
    /// Apply a model file to a frames or corpus table: each frame's class and per-class scores.
    Predict(predict::PredictArgs),
    /// Replay recordings through the extractors and a model frame by frame: will_interact onsets, leads, latency, an annotated MCAP.
    Detect(detect::DetectArgs),
    /// Rank a table's features by minimum redundancy, maximum relevance (MID, MIQ, FCD, FCQ).
    Mrmr(mrmr::MrmrArgs),
    /// k-means over a range of k and how two classes separate over the clusters.
    Kmeans(kmeans::KmeansArgs),
    /// Run the paper's experiments end to end and write its tables and figures.
    Reproduce(reproduce::ReproduceArgs),
    /// Score a stage against a simulated corpus's ground truth (laser tracking, ...).
    Evaluate(evaluate::EvaluateArgs),
    /// Print the face boxes found in image files (CSV or JSON).
    Faces(faces::FacesArgs),
    /// Print the 10 ms speech decisions and 8 Hz sound directions of WAV files.
    Audio(audio::AudioArgs),
    /// Print the body-pose features (segments, torques, distance) of Kinect skeletons from a CSV file or a recording.
    Body(body::BodyArgs),
    /// Print the pedestrians the laser tracker follows in a recording or a CARMEN log.
    Laser(laser::LaserArgs),
    /// Train the laser's leg detector on labelled scans (the leg_tracker training bags).
    TrainLegs(laser::TrainLegsArgs),
    /// Join tables with the same columns (per-session or per-job outputs).
    Merge(merge::MergeArgs),
    /// Print the feature catalogue and the label set.
    Schema(schema::SchemaArgs),
    /// Print a shell completion script.
    Completions(completions::CompletionsArgs),
}

/// How a command ended when it did not fail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    Ok,
    /// Finished, with this many warnings worth a non-zero exit (code 3).
    Warnings(usize),
}

impl Outcome {
    /// `Ok` when nothing was worth a warning, else `Warnings(n)`.
    pub fn from_warnings(n: usize) -> Self {
        if n > 0 {
            Outcome::Warnings(n)
        } else {
            Outcome::Ok
        }
    }
}

/// What every subcommand may use: verbosity and progress reporting.
pub struct Context {
    pub quiet: bool,
}

impl Context {
    /// Sets the process-wide reading options and leg detector of `g`.
    pub fn new(g: &GlobalArgs) -> anyhow::Result<Self> {
        engage::recording::ReadOptions {
            verify_crcs: !g.skip_crc,
            ..Default::default()
        }
        .set_default();
        if let Some(path) = &g.leg_model {
            use engage::sensors::laser::feet::{install_leg_forest, read_leg_forest};
            install_leg_forest(read_leg_forest(path)?)?;
        }
        Ok(Self { quiet: g.quiet })
    }

    /// A progress bar on stderr (hidden when quiet or when stderr is not a terminal).
    pub fn progress(&self, len: u64, what: &str) -> ProgressBar {
        if self.quiet {
            return ProgressBar::hidden();
        }
        let pb = ProgressBar::new(len);
        pb.set_style(
            ProgressStyle::with_template(
                "{prefix:>12} [{bar:30}] {pos}/{len} {msg} ({elapsed}, eta {eta})",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        pb.set_prefix(what.to_string());
        pb
    }

    /// A bar over weighted work (no step counts shown): percent done and the time left.
    pub fn progress_weighted(&self, len: u64, what: &str) -> ProgressBar {
        if self.quiet {
            return ProgressBar::hidden();
        }
        let pb = ProgressBar::new(len);
        pb.set_style(
            ProgressStyle::with_template(
                "{prefix:>12} [{bar:30}] {percent:>3}% {msg} ({elapsed}, about {eta} left)",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        pb.set_prefix(what.to_string());
        pb
    }
}

/// Checked parameters of type `T` from a TOML file (the bare fields, or an experiment
/// config holding their table), or the defaults without a file; `what` names them in errors.
pub fn params_from_toml<T: engage::config::Params>(
    path: Option<&std::path::Path>,
    what: &str,
) -> anyhow::Result<T> {
    use anyhow::Context as _;
    engage::config::load(path).with_context(|| what.to_string())
}

/// Warns on stderr of the first ten things of `path` that were skipped (`lines`, each a
/// description such as `time_s 1.000000: scan skipped: ...`), then of how many more `what`
/// were skipped.
pub fn warn_skipped(pb: &ProgressBar, path: &std::path::Path, lines: &[String], what: &str) {
    const SHOWN: usize = 10;
    pb.suspend(|| {
        for l in lines.iter().take(SHOWN) {
            eprintln!("warning: {}: {l}", path.display());
        }
        if lines.len() > SHOWN {
            eprintln!(
                "warning: {}: {} more {what} skipped",
                path.display(),
                lines.len() - SHOWN
            );
        }
    });
}

/// Ends a command over several input files: prints the JSON documents gathered (when there
/// are any to print), fails when no file could be read, and otherwise reports `summary` and
/// the files not read on stderr.
pub fn finish_files(
    ctx: &Context,
    json: Option<&[serde_json::Value]>,
    files: usize,
    failed: usize,
    summary: &str,
) -> anyhow::Result<()> {
    if let Some(j) = json {
        println!("{}", serde_json::to_string_pretty(j)?);
    }
    if failed == files {
        anyhow::bail!("no file could be read");
    }
    if !ctx.quiet {
        let not_read = if failed > 0 {
            format!(", {failed} file(s) not read")
        } else {
            String::new()
        };
        eprintln!("{summary}{not_read}");
    }
    Ok(())
}

/// The error and its causes on one line, each cause once (a message that already quotes its
/// cause is not followed by it again).
pub fn one_line(e: &anyhow::Error) -> String {
    let mut msg = e.to_string();
    for cause in e.chain().skip(1) {
        let c = cause.to_string();
        if !msg.contains(&c) {
            msg.push_str(": ");
            msg.push_str(&c);
        }
    }
    msg
}

pub fn init_logging(verbose: u8, quiet: bool) {
    let level = if quiet {
        "error"
    } else {
        match verbose {
            0 => "warn",
            1 => "info",
            2 => "debug",
            _ => "trace",
        }
    };
    let filter = tracing_subscriber::EnvFilter::try_from_env("ENGAGE_LOG")
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(format!("engage={level},{level}")));
    tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .with_target(false)
        .init();
}

pub fn dispatch(ctx: &Context, command: Command) -> anyhow::Result<Outcome> {
    match command {
        Command::Inspect(a) => inspect::run(ctx, a),
        Command::Schema(a) => schema::run(ctx, a),
        Command::Audio(a) => audio::run(ctx, a),
        Command::Faces(a) => faces::run(ctx, a),
        Command::Body(a) => body::run(ctx, a),
        Command::Laser(a) => laser::run(ctx, a),
        Command::TrainLegs(a) => laser::run_train_legs(ctx, a),
        Command::Completions(a) => completions::run(ctx, a),
        Command::Cv(a) => cv::run(ctx, a),
        Command::Train(a) => train::run(ctx, a),
        Command::Predict(a) => predict::run(ctx, a),
        Command::Detect(a) => detect::run(ctx, a),
        Command::Evaluate(a) => evaluate::run(ctx, a),
        Command::Simulate(a) => simulate::run(ctx, a),
        Command::Extract(a) => extract::run(ctx, a),
        Command::Merge(a) => merge::run(ctx, a),
        Command::Mrmr(a) => mrmr::run(ctx, a),
        Command::Kmeans(a) => kmeans::run(ctx, a),
        Command::Reproduce(a) => reproduce::run(ctx, a),
        Command::Label(a) => label::run(ctx, a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_whole_structs() {
        let cli = Cli::try_parse_from(["engage", "-vv", "schema", "--json"]).unwrap();
        assert_eq!(
            cli,
            Cli {
                global: GlobalArgs {
                    verbose: 2,
                    quiet: false,
                    skip_crc: false,
                    leg_model: None,
                },
                command: Command::Schema(schema::SchemaArgs { json: true }),
            }
        );
        assert!(Cli::try_parse_from(["engage", "-q", "-v", "schema"]).is_err());
    }
}
