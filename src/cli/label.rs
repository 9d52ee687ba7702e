//! `engage label --corpus DIR`: the five-class (or 3-class) labeled corpus, review sheets,
//! overrides, and the contradictions left for review (exit code 3 while any remain).

use std::path::PathBuf;

use clap::Args;
use engage::labels::{self, LabelOptions, LabelParams};

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct LabelArgs {
    /// A corpus directory (reads DIR/frames/, DIR/recordings/, DIR/notes/).
    #[arg(long)]
    pub corpus: PathBuf,
    /// Write the 3-class corpus (interact dropped, leave_interact as someone_around).
    #[arg(long)]
    pub three_class: bool,
    /// Expert corrections, CSV `session,start_s,end_s,label`, applied after the rules.
    #[arg(long)]
    pub overrides: Option<PathBuf>,
    /// TOML with the labeling parameters (an experiment config's [label] table or the bare fields).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Label only this session (one job of a cluster array) into DIR/labels/<session>.parquet
    /// (DIR/labels3/ with --three-class); `engage merge` of every session's file, in session
    /// order, is the table `engage label --corpus DIR` writes.
    #[arg(long)]
    pub session: Option<String>,
    /// Output Parquet (default DIR/corpus.parquet, or DIR/corpus3.parquet with --three-class).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Do not write the review sheets (DIR/review/<session>.svg and .png).
    #[arg(long)]
    pub no_review: bool,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
}

/// Reads labeling parameters from a TOML file: its `[label]` table, or the bare fields.
pub fn load_params(path: Option<&PathBuf>) -> anyhow::Result<LabelParams> {
    Ok(engage::config::load(path.map(PathBuf::as_path))?)
}

pub fn run(ctx: &Context, args: LabelArgs) -> anyhow::Result<Outcome> {
    let params = load_params(args.params.as_ref())?;
    if let Some(out) = &args.out {
        let c = &args.corpus;
        let (frames, recs, notes) = (c.join("frames"), c.join("recordings"), c.join("notes"));
        let mut inputs = vec![
            c.as_path(),
            frames.as_path(),
            recs.as_path(),
            notes.as_path(),
        ];
        inputs.extend(args.overrides.as_deref());
        inputs.extend(args.params.as_deref());
        engage::fsio::check_not_input(out, &inputs)?;
    }
    let n = match &args.session {
        Some(_) => 1,
        None => labels::corpus::sessions(&args.corpus)?.len(),
    };
    let pb = ctx.progress(n as u64, "label");
    let progress = |s: &str| {
        pb.set_message(s.to_string());
        pb.inc(1);
    };
    let opts = LabelOptions {
        params,
        overrides: args.overrides.clone(),
        three_class: args.three_class,
        out: args.out.clone(),
        session: args.session.clone(),
        no_review: args.no_review,
        progress: Some(&progress),
    };
    let summary = labels::label_corpus_with(&args.corpus, &opts)?;
    pb.finish_and_clear();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        for s in &summary.sessions {
            let counts: Vec<String> = s.counts.iter().map(|(k, v)| format!("{k} {v}")).collect();
            println!(
                "{:<16} {:>7} frames, {} episode(s): {}",
                s.session,
                s.frames,
                s.episodes.len(),
                counts.join(", ")
            );
            if s.overridden_frames > 0 || !s.reviewed.is_empty() {
                println!(
                    "{:<16} overrides changed {} frame(s), {} contradiction(s) reviewed",
                    "",
                    s.overridden_frames,
                    s.reviewed.len()
                );
            }
            for c in &s.contradictions {
                println!("{:<16} contradiction at {c}", "");
            }
        }
        for line in &summary.unused_override_lines {
            eprintln!("warning: overrides line {line} names a session the corpus does not have");
        }
        println!(
            "{} rows -> {} (params {})",
            summary.rows,
            summary.out.display(),
            summary.params_hash
        );
    }
    let left = summary.unresolved();
    if left > 0 {
        eprintln!(
            "{left} contradiction(s) left: check them on the review sheets, then add overrides"
        );
        return Ok(Outcome::Warnings(left));
    }
    Ok(Outcome::Ok)
}

#[cfg(test)]
mod tests {
    use clap::Parser;

    use super::super::{Cli, Command};
    use super::*;

    #[test]
    fn parses_label_arguments() {
        let cli = Cli::try_parse_from([
            "engage",
            "label",
            "--corpus",
            "c",
            "--three-class",
            "--overrides",
            "o.csv",
            "--out",
            "x.parquet",
        ])
        .unwrap();
        assert_eq!(
            cli.command,
            Command::Label(LabelArgs {
                corpus: "c".into(),
                three_class: true,
                overrides: Some("o.csv".into()),
                params: None,
                session: None,
                out: Some("x.parquet".into()),
                no_review: false,
                json: false,
            })
        );
        assert!(
            Cli::try_parse_from(["engage", "label"]).is_err(),
            "--corpus is required"
        );
    }

    #[test]
    fn params_file_takes_a_label_table_or_bare_fields() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("p.toml");
        std::fs::write(&p, "[label]\nepisode_gap_s = 9.0\n").unwrap();
        assert_eq!(load_params(Some(&p)).unwrap().episode_gap_s, 9.0);
        std::fs::write(&p, "max_dwell_s = 3.0\n").unwrap();
        assert_eq!(load_params(Some(&p)).unwrap().max_dwell_s, 3.0);
        std::fs::write(&p, "[label]\nmax_dwel_s = 3.0\n").unwrap();
        assert!(load_params(Some(&p)).is_err());
    }
}
