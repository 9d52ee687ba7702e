//! `cargo bench --bench faces_corpus -- DIR`: the face stage of extraction on a simulated
//! corpus `DIR` (RGB on), guided search against full-frame search in the same run, on the
//! images extraction searches (the newest at each 80 ms frame tick, decoded only then).
//! Prints, per search, wall and CPU seconds, images searched per second and the time for a
//! paper-size corpus (158,200 frames of 80 ms, 3 h 31 min) extrapolated from the measured
//! share of it at the measured rate, on this machine's cores. `benches/faces_corpus.sh`
//! simulates a corpus with JPEG RGB at 30 Hz and runs this.

use std::path::PathBuf;
use std::time::Instant;

use engage::frames::DEFAULT_FRAME_PERIOD_NANOS;
use engage::recording::msgs::CompressedImage;
use engage::recording::{Recording, Topics};
use engage::sensors::face::extractor::range_evidence;
use engage::sensors::face::guided::{search_images, FrameFaces, SearchMode};
use engage::sensors::face::{decode_compressed, FaceExtractor, FaceParams};

/// Frames of 80 ms in the paper's corpus (3 h 31 min).
const PAPER_FRAMES: f64 = 158_200.0;

/// CPU seconds used by this process so far (Linux `/proc/self/stat`, 100 ticks per second).
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = stat.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = after.split_whitespace().collect();
    let tick = |i: usize| f.get(i).and_then(|x| x.parse::<f64>().ok());
    tick(11)
        .zip(tick(12))
        .map_or(f64::NAN, |(u, s)| (u + s) / 100.0)
}

#[derive(Default)]
struct Tally {
    wall: f64,
    cpu: f64,
    images: usize,
    full: usize,
    boxes: usize,
}

fn main() {
    let dir: PathBuf = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .map(PathBuf::from)
        .expect("usage: cargo bench --bench faces_corpus -- CORPUS_DIR");
    let ids = engage::evaluate::sessions(&dir).expect("a corpus with DIR/recordings/*.mcap");
    let base = FaceParams::default();
    let modes = [SearchMode::Guided, SearchMode::Full];
    let mut tallies: Vec<Tally> = modes.iter().map(|_| Tally::default()).collect();
    let (mut camera_frames, mut frames, mut read_wall, mut same, mut full_boxes) =
        (0usize, 0f64, 0f64, 0usize, 0usize);
    for id in &ids {
        let t0 = Instant::now();
        let rec = Recording::open(
            &dir.join("recordings").join(format!("{id}.mcap")),
            &Topics::default(),
        )
        .expect("recording opens");
        let topics = rec.topics().clone();
        let images = rec
            .read::<CompressedImage>(&topics.rgb_compressed, |m| m.header.stamp_nanos)
            .expect("compressed RGB reads")
            .expect("the corpus has JPEG RGB");
        let (camera, ranges) =
            range_evidence(&rec, None, &base.camera_frame).expect("laser and skeletons read");
        read_wall += t0.elapsed().as_secs_f64();
        camera_frames += images.len();
        let s = &rec.session;
        frames += (s.end_nanos - s.start_nanos) as f64 / DEFAULT_FRAME_PERIOD_NANOS as f64;
        let mut results: Vec<Vec<FrameFaces>> = Vec::new();
        for (mode, tally) in modes.iter().zip(&mut tallies) {
            let ex = FaceExtractor::new(FaceParams {
                search: *mode,
                ..base.clone()
            })
            .expect("default face parameters");
            let (t, c) = (Instant::now(), cpu_seconds());
            let found = search_images(
                &ex,
                &images,
                decode_compressed,
                camera,
                &ranges,
                s.start_nanos,
                DEFAULT_FRAME_PERIOD_NANOS,
            );
            tally.wall += t.elapsed().as_secs_f64();
            tally.cpu += cpu_seconds() - c;
            tally.images += found.len();
            for f in found.iter().filter_map(|f| f.result.as_ref().ok()) {
                tally.full += usize::from(f.full);
                tally.boxes += f.faces.len();
            }
            results.push(found);
        }
        for (g, f) in results[0].iter().zip(&results[1]) {
            if let (Ok(g), Ok(f)) = (&g.result, &f.result) {
                full_boxes += f.faces.len();
                same += f
                    .faces
                    .iter()
                    .filter(|d| g.faces.iter().any(|e| e.rect == d.rect))
                    .count();
            }
        }
    }
    let cores = rayon::current_num_threads();
    println!(
        "face search on {} ({} sessions): {camera_frames} JPEG camera frames, {frames:.0} frames \
         of 80 ms ({:.2}% of the paper's {PAPER_FRAMES}); reading the recordings {read_wall:.1} s",
        dir.display(),
        ids.len(),
        100.0 * frames / PAPER_FRAMES
    );
    for (mode, t) in modes.iter().zip(&tallies) {
        let scale = PAPER_FRAMES / frames;
        println!(
            "  {:<7} {} images searched ({} whole), {} boxes: {:.1} s wall, {:.1} s CPU, \
             {:.1} images/s; paper-size corpus: {:.1} min wall on {cores} cores \
             ({:.1} min from CPU time / {cores})",
            format!("{mode:?}").to_lowercase(),
            t.images,
            t.full,
            t.boxes,
            t.wall,
            t.cpu,
            t.images as f64 / t.wall,
            t.wall * scale / 60.0,
            t.cpu * scale / 60.0 / cores as f64
        );
    }
    println!(
        "  guided found {same} of the {full_boxes} full-frame boxes with the same coordinates \
         ({:.2}%)",
        100.0 * same as f64 / full_boxes.max(1) as f64
    );
}
