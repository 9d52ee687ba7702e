//! `engage audio FILE.wav...`: the 10 ms speech decisions and the 8 Hz source directions of
//! WAV files, as CSV or JSON, for checking the detectors on one's own microphones. The
//! array geometry is the Kinect v1's or a TOML file (`corpus-schema/audio.md`); a file
//! with one channel, or with a channel count other than the array's, gets speech decisions
//! only.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _};
use clap::Args;
use engage::sensors::audio::{Analysis, ArrayGeometry, AudioAnalyser, AudioParams, PcmFormat};

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct AudioArgs {
    /// WAV files (8, 16, 24 or 32-bit integer or 32-bit float PCM, 8 kHz or more; rates other
    /// than 8, 16, 32 or 48 kHz are converted to 16 kHz for the speech detector).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Microphone geometry: `kinect` (Kinect v1) or a TOML file of [[mic]] x, y, z in metres.
    #[arg(long, default_value = "kinect")]
    pub array: String,
    /// Print JSON instead of CSV.
    #[arg(long)]
    pub json: bool,
    /// WebRTC VAD aggressiveness, 0..=3.
    #[arg(long)]
    pub vad_mode: Option<u8>,
    /// 10 ms frames a speech decision is held after the detector drops it.
    #[arg(long)]
    pub hangover_frames: Option<usize>,
    /// Feed this channel (0-based) to the speech detector instead of the mean of all.
    #[arg(long)]
    pub sad_channel: Option<usize>,
}

/// Interleaved 16-bit samples of a WAV file and its format.
fn read_wav(path: &Path) -> anyhow::Result<(PcmFormat, Vec<i16>)> {
    let mut r =
        hound::WavReader::open(path).with_context(|| format!("reading {}", path.display()))?;
    let spec = r.spec();
    let bad = |e: hound::Error| anyhow::anyhow!("{}: {e}", path.display());
    let samples: Vec<i16> = match (spec.sample_format, spec.bits_per_sample) {
        (hound::SampleFormat::Int, 16) => {
            r.samples::<i16>().collect::<Result<_, _>>().map_err(bad)?
        }
        (hound::SampleFormat::Int, b @ (8 | 24 | 32)) => {
            let shift = b as i32 - 16;
            r.samples::<i32>()
                .map(|s| {
                    s.map(|v| {
                        if shift >= 0 {
                            (v >> shift) as i16
                        } else {
                            (v << -shift) as i16
                        }
                    })
                })
                .collect::<Result<_, _>>()
                .map_err(bad)?
        }
        (hound::SampleFormat::Float, 32) => r
            .samples::<f32>()
            .map(|s| s.map(|v| (v * 32767.0).round().clamp(-32768.0, 32767.0) as i16))
            .collect::<Result<_, _>>()
            .map_err(bad)?,
        (f, b) => bail!(
            "{}: {b}-bit {f:?} samples are not supported",
            path.display()
        ),
    };
    Ok((
        PcmFormat {
            channels: spec.channels as usize,
            sample_rate: spec.sample_rate,
        },
        samples,
    ))
}

pub fn run(ctx: &Context, args: AudioArgs) -> anyhow::Result<Outcome> {
    let mut params = AudioParams::default();
    if args.array != "kinect" {
        params.geometry = ArrayGeometry::from_toml_file(Path::new(&args.array))?;
    }
    if let Some(m) = args.vad_mode {
        params.sad.mode = m;
    }
    if let Some(h) = args.hangover_frames {
        params.sad.hangover_frames = h;
    }
    params.sad.channel = args.sad_channel;
    params.check().map_err(|e| anyhow::anyhow!(e))?;
    let pb = ctx.progress(args.files.len() as u64, "audio");
    let mut warnings = 0;
    let mut failed = 0;
    let mut json = Vec::new();
    if !args.json {
        println!("file,stream,time_s,sad_event,angle_rad,angle_deg,beam_rad,source_confidence");
    }
    for path in &args.files {
        pb.inc(1);
        let analysed = read_wav(path).and_then(|(format, samples)| {
            let mut a = AudioAnalyser::new(format, Some(&params.geometry), &params)
                .with_context(|| format!("{}", path.display()))?;
            let note = a.localization_disabled().map(String::from);
            a.push(0, &samples);
            Ok((format, note, a.finish()))
        });
        let (format, note, out): (PcmFormat, Option<String>, Analysis) = match analysed {
            Ok(x) => x,
            Err(e) => {
                pb.suspend(|| eprintln!("warning: {}", super::one_line(&e)));
                warnings += 1;
                failed += 1;
                continue;
            }
        };
        if let Some(n) = &note {
            if format.channels > 1 {
                pb.suspend(|| eprintln!("warning: {}: no directions: {n}", path.display()));
                warnings += 1;
            }
        }
        let s = |t: i64| t as f64 / 1e9;
        if args.json {
            json.push(serde_json::json!({
                "file": path,
                "channels": format.channels,
                "sample_rate": format.sample_rate,
                "array": if note.is_none() { Some(&params.geometry.name) } else { None },
                "sad": out.sad.iter().map(|&(t, v)| serde_json::json!({"time_s": s(t), "sad_event": v as u8})).collect::<Vec<_>>(),
                "directions": out.directions.iter().map(|(t, d)| serde_json::json!({
                    "time_s": s(*t), "angle_rad": d.angle_rad, "angle_deg": d.angle_rad.to_degrees(),
                    "beam_rad": d.beam_rad, "source_confidence": d.confidence,
                })).collect::<Vec<_>>(),
            }));
            continue;
        }
        let name = path.display().to_string().replace(',', "_");
        let mut text = String::new();
        for &(t, v) in &out.sad {
            text.push_str(&format!("{name},sad,{:.3},{},,,,\n", s(t), v as u8));
        }
        for (t, d) in &out.directions {
            text.push_str(&format!(
                "{name},direction,{:.3},,{:.5},{:.2},{:.5},{:.3}\n",
                s(*t),
                d.angle_rad,
                d.angle_rad.to_degrees(),
                d.beam_rad,
                d.confidence
            ));
        }
        pb.suspend(|| print!("{text}"));
    }
    pb.finish_and_clear();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&json)?);
    }
    if failed == args.files.len() {
        anyhow::bail!("no WAV file could be read ({failed} failed)");
    }
    Ok(Outcome::from_warnings(warnings))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::{Cli, Command};
    use clap::Parser;

    #[test]
    fn parses_files_and_options() {
        let cli = Cli::try_parse_from([
            "engage",
            "audio",
            "a.wav",
            "b.wav",
            "--array",
            "g.toml",
            "--json",
            "--vad-mode",
            "2",
        ])
        .unwrap();
        assert_eq!(
            cli.command,
            Command::Audio(AudioArgs {
                files: vec!["a.wav".into(), "b.wav".into()],
                array: "g.toml".into(),
                json: true,
                vad_mode: Some(2),
                hangover_frames: None,
                sad_channel: None,
            })
        );
        assert!(Cli::try_parse_from(["engage", "audio"]).is_err());
    }

    #[test]
    fn wav_files_of_every_depth_read_as_16_bit() {
        let dir = tempfile::tempdir().unwrap();
        let write = |name: &str, bits: u16, float: bool, values: &[f64]| {
            let path = dir.path().join(name);
            let spec = hound::WavSpec {
                channels: 2,
                sample_rate: 16_000,
                bits_per_sample: bits,
                sample_format: if float {
                    hound::SampleFormat::Float
                } else {
                    hound::SampleFormat::Int
                },
            };
            let mut w = hound::WavWriter::create(&path, spec).unwrap();
            for &v in values {
                if float {
                    w.write_sample(v as f32).unwrap();
                } else {
                    w.write_sample((v * (1i64 << (bits - 1)) as f64) as i32)
                        .unwrap();
                }
            }
            w.finalize().unwrap();
            path
        };
        let v = [0.5, -0.25, 0.0, -1.0];
        for (name, bits, float) in [
            ("a.wav", 16, false),
            ("b.wav", 24, false),
            ("c.wav", 32, true),
        ] {
            let (f, s) = read_wav(&write(name, bits, float, &v)).unwrap();
            assert_eq!(
                f,
                PcmFormat {
                    channels: 2,
                    sample_rate: 16_000
                }
            );
            let want = [16384i16, -8192, 0, -32768];
            for (a, b) in s.iter().zip(want) {
                assert!((*a as i32 - b as i32).abs() <= 1, "{name}: {s:?}");
            }
        }
        assert!(read_wav(&dir.path().join("missing.wav")).is_err());
    }
}
