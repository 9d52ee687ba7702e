//! `cargo bench --bench faces`: frames per second of the face detector at 640x480 against
//! OpenCV's `CascadeClassifier::detectMultiScale` on the same frames with the same parameters
//! (scale factor 1.1, 3 neighbours, minimum size 30), with all threads and with one thread,
//! and the ratio engage / OpenCV. The frames and OpenCV's timing come from
//! `benches/faces_opencv.py` (Python with scikit-image; OpenCV 4 with CascadeClassifier, e.g.
//! `PYTHONPATH` pointing at an opencv-python-headless 4.x install). Without Python the bench
//! times a synthetic frame and prints no ratio.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use engage::sensors::face::{
    detect_multi_scale, extractor::gray_of_dynamic, Cascade, FaceParams, GrayImage,
};

const SECONDS: f64 = 3.0;

/// CPU seconds used by this process so far (Linux `/proc/self/stat`, 100 ticks per second).
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = stat.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = after.split_whitespace().collect();
    // utime and stime are fields 14 and 15 of the line, indices 11 and 12 after the name.
    let tick = |i: usize| f.get(i).and_then(|x| x.parse::<f64>().ok());
    tick(11)
        .zip(tick(12))
        .map_or(f64::NAN, |(u, s)| (u + s) / 100.0)
}

/// Wall-clock frames per second and frames per CPU-second.
fn fps(frames: &[GrayImage]) -> (f64, f64) {
    let cascade = Cascade::frontal_face_default();
    let scan = FaceParams::default().scan();
    let (mut n, start, cpu) = (0usize, Instant::now(), cpu_seconds());
    loop {
        for f in frames {
            std::hint::black_box(detect_multi_scale(cascade, f, &scan));
            n += 1;
        }
        let el = start.elapsed().as_secs_f64();
        if el >= SECONDS {
            return (n as f64 / el, n as f64 / (cpu_seconds() - cpu).max(1e-9));
        }
    }
}

fn synthetic() -> GrayImage {
    let data = (0..640 * 480)
        .map(|i| (((i % 640) * 7 + (i / 640) * 13) % 251) as u8)
        .collect();
    GrayImage::new(640, 480, data).expect("640x480")
}

fn main() {
    let dir = std::env::temp_dir().join("engage_faces_bench");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/faces_opencv.py");
    let out = Command::new("python3")
        .arg(&script)
        .arg(&dir)
        .arg("--seconds")
        .arg(SECONDS.to_string())
        .output();
    let report: Option<serde_json::Value> = out
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| serde_json::from_slice(&o.stdout).ok());
    let frames: Vec<GrayImage> = report
        .as_ref()
        .and_then(|r| r["frames"].as_array().cloned())
        .map(|ps| {
            ps.iter()
                .filter_map(|p| image::open(p.as_str()?).ok())
                .map(|i| gray_of_dynamic(&i))
                .collect()
        })
        .filter(|v: &Vec<GrayImage>| !v.is_empty())
        .unwrap_or_else(|| vec![synthetic()]);
    Cascade::frontal_face_default();
    let (ours, _) = fps(&frames);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("one-thread pool");
    let (ours_1, ours_cpu) = pool.install(|| fps(&frames));
    println!(
        "engage faces, {} frames of 640x480, scale 1.1, 3 neighbours, min 30 px",
        frames.len()
    );
    println!(
        "  engage  all threads ({}): {ours:8.1} frames/s",
        rayon::current_num_threads()
    );
    println!(
        "  engage  1 thread:         {ours_1:8.1} frames/s, {ours_cpu:8.1} frames per CPU-second"
    );
    match report
        .as_ref()
        .map(|r| &r["opencv"])
        .filter(|v| !v.is_null())
    {
        Some(cv) => {
            let (f, f1) = (
                cv["fps"].as_f64().unwrap_or(f64::NAN),
                cv["fps_1_thread"].as_f64().unwrap_or(f64::NAN),
            );
            println!(
                "  OpenCV {} all threads ({}): {f:8.1} frames/s",
                cv["version"].as_str().unwrap_or("?"),
                cv["threads"]
            );
            println!("  OpenCV 1 thread:          {f1:8.1} frames/s");
            println!(
                "  ratio engage/OpenCV: {:.2} (all threads), {:.2} (1 thread)",
                ours / f,
                ours_1 / f1
            );
        }
        None => println!("  OpenCV with CascadeClassifier not available from python3: no ratio"),
    }
}
