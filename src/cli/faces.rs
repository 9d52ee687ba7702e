//! `engage faces IMAGE...`: the face boxes engage's detector finds in image files (PNG or
//! JPEG), as CSV or JSON, for checking the detector on one's own camera. The parameters and
//! their defaults are OpenCV's `detectMultiScale` ones, so `engage faces IMG` prints what
//! `detectMultiScale(img)` returns; `--min-neighbors 0` prints the raw windows.

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use clap::Args;
use engage::sensors::face::decode::decode_image;
use engage::sensors::face::{detect_multi_scale, extractor::gray_of_dynamic, Cascade, FaceParams};

use super::{Context, Outcome};

/// Defaults are OpenCV's `CascadeClassifier::detectMultiScale(img)` defaults (scale factor
/// 1.1, 3 neighbours, no minimum or maximum size), so that with no flags engage prints
/// OpenCV's boxes. Extraction's `[face]` settings are separate (minimum size 30 px there).
#[derive(Debug, Args, PartialEq)]
pub struct FacesArgs {
    /// Image files: JPEG, PNG, BMP, PGM/PPM/PBM, GIF or TIFF, told apart by their content.
    #[arg(required = true)]
    pub images: Vec<PathBuf>,
    /// Print JSON instead of CSV.
    #[arg(long)]
    pub json: bool,
    /// Pyramid step between scales (OpenCV scaleFactor; OpenCV's default 1.1).
    #[arg(long, default_value_t = 1.1)]
    pub scale_factor: f64,
    /// Raw windows a face needs beyond its own (OpenCV minNeighbors; OpenCV's default 3);
    /// 0 prints raw windows.
    #[arg(long, default_value_t = 3)]
    pub min_neighbors: u32,
    /// Smallest box side, pixels (OpenCV minSize; OpenCV's default: none beyond the
    /// cascade's 24 px window, written 0).
    #[arg(long, default_value_t = 0)]
    pub min_size: u32,
    /// Largest box side, pixels (OpenCV maxSize; OpenCV's default: none).
    #[arg(long)]
    pub max_size: Option<u32>,
    /// Another OpenCV HAAR cascade XML file instead of the shipped frontal face cascade.
    #[arg(long)]
    pub cascade: Option<PathBuf>,
    /// Keep the stored pixel layout of JPEGs with an EXIF orientation instead of turning them
    /// upright (OpenCV's `imread` turns them upright unless told IMREAD_IGNORE_ORIENTATION).
    #[arg(long)]
    pub ignore_orientation: bool,
}

/// Reads and decodes an image by its content (not its extension), with OpenCV's JPEG pixels,
/// upright as its EXIF orientation says unless `ignore_orientation`.
fn open_image(path: &Path, ignore_orientation: bool) -> anyhow::Result<image::DynamicImage> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    decode_image(&bytes, !ignore_orientation)
        .with_context(|| format!("decoding {}", path.display()))
}

pub fn run(ctx: &Context, args: FacesArgs) -> anyhow::Result<Outcome> {
    let params = FaceParams {
        scale_factor: args.scale_factor,
        min_neighbors: args.min_neighbors,
        min_size_px: args.min_size,
        max_size_px: args.max_size,
        ..FaceParams::default()
    };
    params.check()?;
    let loaded;
    let cascade = match &args.cascade {
        Some(p) => {
            let text =
                std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?;
            loaded = Cascade::from_xml(&text)
                .with_context(|| format!("loading cascade {}", p.display()))?;
            &loaded
        }
        None => Cascade::frontal_face_default(),
    };
    let scan = params.scan();
    let pb = ctx.progress(args.images.len() as u64, "faces");
    let mut warnings = 0;
    let mut failed = 0;
    let mut json = Vec::new();
    if !args.json {
        println!("image,x,y,width,height,neighbors,face_x,face_y");
    }
    for path in &args.images {
        pb.inc(1);
        let img = match open_image(path, args.ignore_orientation) {
            Ok(i) => gray_of_dynamic(&i),
            Err(e) => {
                pb.suspend(|| eprintln!("warning: {}", super::one_line(&e)));
                warnings += 1;
                failed += 1;
                continue;
            }
        };
        let faces = detect_multi_scale(cascade, &img, &scan);
        let (w, h) = (img.width as f64, img.height as f64);
        let centre = |r: &engage::sensors::face::Rect| {
            (
                r.x as f64 + r.width as f64 / 2.0 - w / 2.0,
                h / 2.0 - (r.y as f64 + r.height as f64 / 2.0),
            )
        };
        if args.json {
            json.push(serde_json::json!({
                "image": path, "width": img.width, "height": img.height,
                "faces": faces.iter().map(|d| {
                    let (fx, fy) = centre(&d.rect);
                    serde_json::json!({"x": d.rect.x, "y": d.rect.y, "width": d.rect.width, "height": d.rect.height,
                        "neighbors": d.neighbors, "face_x": fx, "face_y": fy})
                }).collect::<Vec<_>>(),
            }));
        } else {
            for d in &faces {
                let (fx, fy) = centre(&d.rect);
                let r = d.rect;
                println!(
                    "{},{},{},{},{},{},{fx},{fy}",
                    path.display(),
                    r.x,
                    r.y,
                    r.width,
                    r.height,
                    d.neighbors
                );
            }
        }
    }
    pb.finish_and_clear();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&json)?);
    }
    if failed == args.images.len() {
        anyhow::bail!("no image could be read ({failed} failed)");
    }
    Ok(Outcome::from_warnings(warnings))
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[test]
    fn parses_whole_struct() {
        let cli = crate::cli::Cli::try_parse_from([
            "engage",
            "faces",
            "a.png",
            "b.jpg",
            "--json",
            "--min-size",
            "40",
        ])
        .unwrap();
        assert_eq!(
            cli.command,
            crate::cli::Command::Faces(FacesArgs {
                images: vec!["a.png".into(), "b.jpg".into()],
                json: true,
                scale_factor: 1.1,
                min_neighbors: 3,
                min_size: 40,
                max_size: None,
                cascade: None,
                ignore_orientation: false,
            })
        );
        assert!(crate::cli::Cli::try_parse_from(["engage", "faces"]).is_err());
        // OpenCV's defaults when no flag is given
        let cli = crate::cli::Cli::try_parse_from(["engage", "faces", "a.png"]).unwrap();
        let crate::cli::Command::Faces(a) = cli.command else {
            panic!("not faces")
        };
        assert_eq!(
            (a.scale_factor, a.min_neighbors, a.min_size, a.max_size),
            (1.1, 3, 0, None)
        );
    }
}
