//! `cargo bench --bench audio`: real-time factor of the audio analysis (speech detection and
//! SRP-PHAT localisation, one core), speech-detection frame accuracy of each WebRTC mode,
//! hangover and channel choice on espeak-ng speech in room noise, and localisation error of
//! a talker at known azimuths on the Kinect array. Without espeak-ng and sox the speech
//! parts are skipped with a note and the timing runs on noise. With `ENGAGE_SIM_DIR=DIR` (a
//! corpus written by `engage simulate`), also the errors against its truth.
#![allow(clippy::type_complexity)]

use std::process::Command;
use std::time::Instant;

use engage::sensors::audio::synth::{interleave_i16, plane_wave, white_noise};
use engage::sensors::audio::{AudioAnalyser, AudioParams, Localizer, PcmFormat, SadParams};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const FS: u32 = 16_000;

const SENTENCES: [(&str, &str); 8] = [
    ("en", "Hello robot, what are you doing today?"),
    ("en+f3", "I would like to play a game of cards with you."),
    ("fr", "Bonjour, est-ce que tu veux jouer avec moi?"),
    ("en+m3", "The kitchen is on the left, after the door."),
    ("de", "Guten Tag, ich gehe jetzt nach Hause."),
    ("en+f2", "Can you show me the news on the tablet please?"),
    ("fr+f3", "Il fait beau aujourd'hui, on va se promener."),
    ("en", "No thanks, I am just passing by."),
];

fn espeak(voice: &str, text: &str, dir: &std::path::Path, k: usize) -> Option<Vec<f64>> {
    let raw = dir.join(format!("raw{k}.wav"));
    let wav = dir.join(format!("s{k}.wav"));
    let ok = Command::new("espeak-ng")
        .args(["-v", voice, "-w"])
        .arg(&raw)
        .arg(text)
        .status()
        .ok()?
        .success()
        && Command::new("sox")
            .arg(&raw)
            .args(["-r", "16000", "-c", "1", "-b", "16"])
            .arg(&wav)
            .status()
            .ok()?
            .success();
    if !ok {
        return None;
    }
    let mut r = hound::WavReader::open(&wav).ok()?;
    let s: Vec<i16> = r.samples::<i16>().collect::<Result<_, _>>().ok()?;
    // trim the synthesiser's leading and trailing silence: the utterance is what remains
    let loud = |x: &i16| x.unsigned_abs() > 200;
    let a = s.iter().position(loud)?;
    let b = s.len() - s.iter().rev().position(loud)?;
    Some(s[a..b].iter().map(|&v| v as f64).collect())
}

/// A mono track of utterances separated by 0.5–2.5 s pauses, and its speech intervals.
fn speech_track(seconds: f64, seed: u64) -> Option<(Vec<f64>, Vec<(usize, usize)>)> {
    let dir = tempfile::tempdir().ok()?;
    let utts: Vec<Vec<f64>> = SENTENCES
        .iter()
        .enumerate()
        .map(|(k, (v, t))| espeak(v, t, dir.path(), k))
        .collect::<Option<_>>()?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = (seconds * FS as f64) as usize;
    let mut x = vec![0.0; n];
    let mut spans = Vec::new();
    let mut t = FS as usize / 2;
    let mut k = 0;
    loop {
        let u = &utts[k % utts.len()];
        if t + u.len() >= n {
            break;
        }
        let gain = rng.gen_range(0.5..1.0);
        for (i, &v) in u.iter().enumerate() {
            x[t + i] = v * gain;
        }
        spans.push((t, t + u.len()));
        t += u.len() + rng.gen_range(FS as usize / 2..5 * FS as usize / 2);
        k += 1;
    }
    Some((x, spans))
}

/// Room noise per channel: a low-pass (brown-ish) part and a white part, independent per
/// microphone, scaled to `rms`.
fn room_noise(n: usize, rms: f64, seed: u64) -> Vec<f64> {
    let w = white_noise(n, 1.0, seed);
    let mut lp = 0.0;
    let mut v: Vec<f64> = w
        .iter()
        .map(|&x| {
            lp = 0.95 * lp + 0.05 * x * 6.0;
            lp + 0.5 * x
        })
        .collect();
    let r = (v.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt();
    v.iter_mut().for_each(|x| *x *= rms / r);
    v
}

fn speech_rms(x: &[f64], spans: &[(usize, usize)]) -> f64 {
    let (mut e, mut m) = (0.0, 0usize);
    for &(a, b) in spans {
        e += x[a..b].iter().map(|v| v * v).sum::<f64>();
        m += b - a;
    }
    (e / m.max(1) as f64).sqrt()
}

/// The 4-channel mixture: the talker from `deg` plus independent room noise at `snr_db`.
fn mixture(x: &[f64], spans: &[(usize, usize)], deg: f64, snr_db: f64, seed: u64) -> Vec<i16> {
    let p = AudioParams::default();
    let mut ch = plane_wave(x, &p.geometry, deg.to_radians(), FS);
    let noise_rms = speech_rms(x, spans) / 10f64.powf(snr_db / 20.0);
    for (c, v) in ch.iter_mut().enumerate() {
        let n = room_noise(v.len(), noise_rms, seed * 10 + c as u64);
        v.iter_mut().zip(n).for_each(|(a, b)| *a += b);
    }
    interleave_i16(&ch, 0.0, 0)
}

fn sad_accuracy(sig: &[i16], spans: &[(usize, usize)], sad: SadParams) -> f64 {
    let p = AudioParams {
        sad,
        ..AudioParams::default()
    };
    let mut a = AudioAnalyser::new(PcmFormat::KINECT, None, &p).expect("valid params");
    a.push(0, sig);
    let out = a.finish();
    let ok = out
        .sad
        .iter()
        .enumerate()
        .filter(|&(k, &(_, s))| {
            let mid = k * 160 + 80;
            s == spans.iter().any(|&(a, b)| a <= mid && mid < b)
        })
        .count();
    ok as f64 / out.sad.len() as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

fn main() {
    if let Ok(dir) = std::env::var("ENGAGE_SIM_DIR") {
        println!("simulated corpus {dir}: SAD accuracy; localisation error of single talkers within ±50° (degrees)");
        println!(
            "  {:<22} {:>7} {:>7} {:>7} {:>7} {:>7} {:>9} {:>9}",
            "ssl band", "SAD acc", "median", "p90", "<=5°", "bias", "conf.talk", "conf.quiet"
        );
        for (lo, hi) in [
            (200.0, 7000.0),
            (200.0, 4000.0),
            (400.0, 4000.0),
            (400.0, 7000.0),
        ] {
            let mut p = AudioParams::default();
            p.ssl.min_freq_hz = lo;
            p.ssl.max_freq_hz = hi;
            match engage::evaluate::audio::evaluate_audio(std::path::Path::new(&dir), &p) {
                Ok(e) => {
                    let row = |name: &str, s: &engage::evaluate::audio::SslEval, sad: f64| {
                        println!(
                            "  {:<22} {:>7.3} {:>7.2} {:>7.2} {:>7.3} {:>7.2} {:>9.3} {:>9.3}",
                            name,
                            sad,
                            s.error_deg.median,
                            s.error_deg.p90,
                            s.within_5deg,
                            s.bias_deg,
                            s.confidence_single,
                            s.confidence_silence
                        )
                    };
                    row(
                        &format!("SRP-PHAT {lo:.0}-{hi:.0} Hz"),
                        &e.ssl,
                        e.sad.accuracy,
                    );
                    if let Some(r) = &e.sdk_report {
                        if lo == 200.0 && hi == 7000.0 {
                            row("SDK report (reference)", r, f64::NAN);
                        }
                    }
                }
                Err(e) => println!("evaluation on {dir} failed: {e}"),
            }
        }
    }
    let seconds = 60.0;
    let track = speech_track(seconds, 1);
    if track.is_none() {
        println!(
            "note: espeak-ng or sox not found; speech accuracy parts skipped, timing on noise"
        );
    }

    // 1. real-time factor
    let sig = match &track {
        Some((x, spans)) => mixture(x, spans, 20.0, 15.0, 3),
        None => {
            let src = white_noise((seconds * FS as f64) as usize, 2000.0, 1);
            interleave_i16(
                &plane_wave(&src, &AudioParams::default().geometry, 0.35, FS),
                200.0,
                2,
            )
        }
    };
    let p = AudioParams::default();
    let best_of = |f: &mut dyn FnMut()| {
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let t0 = Instant::now();
            f();
            best = best.min(t0.elapsed().as_secs_f64());
        }
        best
    };
    let run = |geometry: bool| {
        let mut a = AudioAnalyser::new(PcmFormat::KINECT, geometry.then_some(&p.geometry), &p)
            .expect("valid");
        for (k, block) in sig.chunks(1600 * 4).enumerate() {
            a.push(k as i64 * 100_000_000, block);
        }
        std::hint::black_box(a.finish());
    };
    let t_sad = best_of(&mut || run(false));
    let t_all = best_of(&mut || run(true));
    let mut loc = Localizer::new(&p.geometry, &p.ssl, FS).expect("valid");
    let t_ssl = best_of(&mut || {
        for w in sig.chunks_exact(2000 * 4) {
            std::hint::black_box(loc.locate(w));
        }
    });
    println!("real-time factor, one core, {seconds:.0} s of 4-channel 16 kHz audio (best of 5):");
    println!(
        "  speech detection only        {:>8.0}x real time ({:.1} ms)",
        seconds / t_sad,
        t_sad * 1e3
    );
    println!(
        "  SRP-PHAT at 8 Hz only        {:>8.0}x real time ({:.1} ms)",
        seconds / t_ssl,
        t_ssl * 1e3
    );
    println!(
        "  both (the extractor)         {:>8.0}x real time ({:.1} ms)",
        seconds / t_all,
        t_all * 1e3
    );

    let Some((x, spans)) = track else { return };
    let speech_frac = spans.iter().map(|(a, b)| b - a).sum::<usize>() as f64 / x.len() as f64;
    println!("\nspeech detection frame accuracy, espeak-ng speech ({:.0}% of frames) in room noise, talker at 20°:", speech_frac * 100.0);
    println!(
        "  {:>6} {:>4} {:>9} {:>8} {:>8} {:>8}",
        "mode", "hang", "channel", "20 dB", "10 dB", "5 dB"
    );
    let mixes: Vec<Vec<i16>> = [20.0, 10.0, 5.0]
        .iter()
        .map(|&snr| mixture(&x, &spans, 20.0, snr, 5))
        .collect();
    for mode in 0..=3u8 {
        for hang in [0usize, 5, 10, 20] {
            for channel in [None, Some(0)] {
                let acc: Vec<f64> = mixes
                    .iter()
                    .map(|m| {
                        sad_accuracy(
                            m,
                            &spans,
                            SadParams {
                                mode,
                                hangover_frames: hang,
                                channel,
                            },
                        )
                    })
                    .collect();
                let ch = channel.map_or("mean".to_string(), |c| format!("ch{c}"));
                println!(
                    "  {:>6} {:>4} {:>9} {:>8.3} {:>8.3} {:>8.3}",
                    mode, hang, ch, acc[0], acc[1], acc[2]
                );
            }
        }
    }

    println!("\nlocalisation of the talker (Kinect array, windows fully inside speech):");
    println!(
        "  {:>6} {:>14} {:>14}",
        "true", "median 20 dB", "median 5 dB"
    );
    for deg in (-50i32..=50).step_by(10) {
        let mut row = Vec::new();
        for snr in [20.0, 5.0] {
            let m = mixture(&x, &spans, deg as f64, snr, 7 + deg.unsigned_abs() as u64);
            let mut a =
                AudioAnalyser::new(PcmFormat::KINECT, Some(&p.geometry), &p).expect("valid");
            a.push(0, &m);
            let out = a.finish();
            let errs: Vec<f64> = out
                .directions
                .iter()
                .enumerate()
                .filter(|&(w, _)| {
                    let (s, e) = (w * 2000, w * 2000 + 2000);
                    spans.iter().any(|&(a, b)| a <= s && e <= b)
                })
                .map(|(_, (_, d))| (d.angle_rad.to_degrees() - deg as f64).abs())
                .collect();
            row.push(median(errs));
        }
        println!("  {:>5}° {:>13.2}° {:>13.2}°", deg, row[0], row[1]);
    }
}
