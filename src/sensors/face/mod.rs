//! Face detection in the Kinect's RGB frames (paper section "Face detection"): Viola–Jones
//! with OpenCV's trained `haarcascade_frontalface_default.xml`, evaluated in pure Rust so
//! that on the same image with the same parameters it finds what OpenCV's
//! `CascadeClassifier::detectMultiScale` finds.
//!
//! - [`cascade`]: the cascade file (shipped, Intel licence kept in its header) and its loader;
//! - [`pyramid`]: gray conversion and OpenCV-exact down-scaling;
//! - [`integral`]: integral images;
//! - [`detect`]: the multi-scale scan; [`group`]: OpenCV's neighbour grouping;
//! - [`range`]: drops boxes too large to be a face at any distance the laser or the skeleton
//!   tracker sees at their bearing (extraction only; `engage faces` reports what OpenCV would);
//! - [`scan_regions`]: the same detection restricted to search regions, box for box;
//! - [`guided`]: which images to search (the newest at each frame tick) and where (around
//!   skeletons' heads, above laser clusters, around previous faces, the whole frame every
//!   second);
//! - [`extractor`]: the `face` extractor (features `face_x`, `face_y`, `face_size`, `nb_faces`).

pub mod cascade;
pub mod decode;
pub mod detect;
pub mod extractor;
pub mod group;
pub mod guided;
pub mod integral;
mod lanes;
pub mod pyramid;
pub mod range;
pub mod scan_regions;
pub mod streaming;

use serde::{Deserialize, Serialize};

pub use cascade::{Cascade, CascadeError};
pub use detect::{detect_multi_scale, raw_windows, Detection, ScanParams};
pub use extractor::{decode_compressed, decode_image, face_bearing_rad, FaceExtractor};
pub use guided::{FaceSearch, FrameTicks, SearchContext, SearchMode};
pub use pyramid::{ChannelOrder, GrayImage};

/// An axis-aligned box in image pixels (origin top-left, y down), OpenCV's `cv::Rect`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Rect {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

impl Rect {
    /// The overlap of two boxes, `None` when it is empty.
    pub fn intersect(&self, o: &Rect) -> Option<Rect> {
        let x0 = self.x.max(o.x);
        let y0 = self.y.max(o.y);
        let x1 = (self.x + self.width).min(o.x + o.width);
        let y1 = (self.y + self.height).min(o.y + o.height);
        (x1 > x0 && y1 > y0).then(|| Rect {
            x: x0,
            y: y0,
            width: x1 - x0,
            height: y1 - y0,
        })
    }
}

/// Why a face image could not be used.
#[derive(Debug, thiserror::Error)]
pub enum FaceError {
    #[error(transparent)]
    Cascade(#[from] CascadeError),
    /// An `Image` encoding other than rgb8, bgr8 and mono8.
    #[error("unsupported image encoding {0:?} (engage reads rgb8, bgr8 and mono8)")]
    Encoding(String),
    /// Size, step and data length that do not agree.
    #[error("image of {width}x{height}, step {step}: {len} data bytes do not fill it")]
    Shape {
        width: u32,
        height: u32,
        step: u32,
        len: usize,
    },
    #[error("cannot decode {format:?} image: {detail}")]
    Decode { format: String, detail: String },
    #[error("bad face parameter: {0}")]
    Param(String),
}

/// Face detection settings (TOML table `[face]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FaceParams {
    /// Pyramid step between scanned scales (OpenCV `scaleFactor`). Default 1.1, OpenCV's
    /// default (the paper gives no value).
    pub scale_factor: f64,
    /// Raw windows a face needs beyond its own (OpenCV `minNeighbors`). Default 3, OpenCV's
    /// default.
    pub min_neighbors: u32,
    /// Smallest face box side, pixels (OpenCV `minSize`). Default 30, the size OpenCV's own
    /// face-detection samples pass (`facedetect.cpp`, `facedetect.py`); OpenCV's bare default
    /// is the 24 px cascade window. At 640x480 and 62° a 30 px box is a face about 3.5 m away.
    pub min_size_px: u32,
    /// Largest face box side, pixels (OpenCV `maxSize`); absent = no limit. Default none.
    pub max_size_px: Option<u32>,
    /// Detect on every `frame_stride`-th RGB frame only (1 = every frame). Default 1.
    pub frame_stride: u32,
    /// Horizontal field of view of the RGB camera, degrees (Kinect v1: 62). Default 62.
    pub hfov_deg: f64,
    /// The RGB camera's frame in `/tf_static`, for face bearings and the range check.
    /// Default `kinect`; a frame whose name contains `optical` is read in the optical
    /// convention (z forward, x right, y down), as `camera_rgb_optical_frame`.
    pub camera_frame: String,
    /// Drop boxes too large to be a face at every distance the laser and the skeletons show
    /// at their bearing (see [`range`]). Default true.
    pub range_check: bool,
    /// Largest side of a real face's box, metres, for the range check. Default 0.25: the
    /// cascade's box on an adult face is about 0.18 m (2.9 inter-pupillary distances of
    /// 63 mm); 0.25 m allows for large heads and for faces seen slightly from below.
    pub max_face_box_m: f64,
    /// How much nearer a face may be than what the range sensors see below it, metres, for a
    /// person leaning forward, seated with the legs ahead, or moving between a scan and a
    /// frame. Default 0.5. The guided search looks for a face this much nearer or further
    /// than a laser cluster.
    pub range_margin_m: f64,
    /// How images are searched: `guided` (around the skeletons' heads, above the laser's
    /// clusters and around the previous image's faces, with a full-frame scan every
    /// `full_scan_interval_s`) or `full` (every image whole). Default `guided`.
    pub search: SearchMode,
    /// Seconds between full-frame scans of the guided search (the first image of each
    /// interval from the session start), so that people neither sensor sees are found.
    /// Default 1.
    pub full_scan_interval_s: f64,
    /// Smallest side of a real face's box, metres, for the sizes the guided search looks
    /// for at a given distance. Default 0.1: a small child's face (inter-pupillary distance
    /// about 45 mm, box 2.9 times that) less box-size jitter between scales.
    pub min_face_box_m: f64,
}

impl Default for FaceParams {
    fn default() -> Self {
        Self {
            scale_factor: 1.1,
            min_neighbors: 3,
            min_size_px: 30,
            max_size_px: None,
            frame_stride: 1,
            hfov_deg: 62.0,
            camera_frame: crate::recording::topics::frame::KINECT.to_string(),
            range_check: true,
            max_face_box_m: 0.25,
            range_margin_m: 0.5,
            search: SearchMode::Guided,
            full_scan_interval_s: 1.0,
            min_face_box_m: 0.1,
        }
    }
}

impl FaceParams {
    /// Checks every value, naming the first bad one.
    pub fn check(&self) -> Result<(), FaceError> {
        let bad = |m: String| Err(FaceError::Param(m));
        if !(self.scale_factor > 1.0 && self.scale_factor <= 4.0) {
            return bad(format!(
                "scale_factor = {} (must be in (1, 4])",
                self.scale_factor
            ));
        }
        if let Some(m) = self.max_size_px {
            if m < self.min_size_px.max(1) {
                return bad(format!(
                    "max_size_px = {m} (must be >= min_size_px = {})",
                    self.min_size_px
                ));
            }
        }
        if self.frame_stride == 0 {
            return bad("frame_stride = 0 (must be >= 1)".into());
        }
        if !(self.hfov_deg > 0.0 && self.hfov_deg < 180.0) {
            return bad(format!(
                "hfov_deg = {} (must be in (0, 180))",
                self.hfov_deg
            ));
        }
        if !(self.max_face_box_m > 0.0 && self.max_face_box_m.is_finite()) {
            return bad(format!(
                "max_face_box_m = {} (must be > 0)",
                self.max_face_box_m
            ));
        }
        if !(self.range_margin_m >= 0.0 && self.range_margin_m.is_finite()) {
            return bad(format!(
                "range_margin_m = {} (must be >= 0)",
                self.range_margin_m
            ));
        }
        if !(self.full_scan_interval_s > 0.0 && self.full_scan_interval_s.is_finite()) {
            return bad(format!(
                "full_scan_interval_s = {} (must be > 0)",
                self.full_scan_interval_s
            ));
        }
        if !(self.min_face_box_m > 0.0 && self.min_face_box_m <= self.max_face_box_m) {
            return bad(format!(
                "min_face_box_m = {} (must be in (0, max_face_box_m = {}])",
                self.min_face_box_m, self.max_face_box_m
            ));
        }
        Ok(())
    }

    /// The scan settings in OpenCV's terms.
    pub fn scan(&self) -> ScanParams {
        ScanParams {
            scale_factor: self.scale_factor,
            min_neighbors: self.min_neighbors,
            min_size: self.min_size_px,
            max_size: self.max_size_px,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn params_check_names_the_bad_value() {
        assert!(FaceParams::default().check().is_ok());
        let e = FaceParams {
            scale_factor: 1.0,
            ..Default::default()
        }
        .check()
        .unwrap_err();
        assert!(e.to_string().contains("scale_factor = 1"));
        let e = FaceParams {
            max_size_px: Some(20),
            ..Default::default()
        }
        .check()
        .unwrap_err();
        assert!(e.to_string().contains("max_size_px = 20"));
        assert!(FaceParams {
            frame_stride: 0,
            ..Default::default()
        }
        .check()
        .is_err());
        assert!(FaceParams {
            hfov_deg: 180.0,
            ..Default::default()
        }
        .check()
        .is_err());
        let p: FaceParams = toml::from_str("min_neighbors = 5").unwrap();
        assert_eq!(
            p,
            FaceParams {
                min_neighbors: 5,
                ..Default::default()
            }
        );
        assert!(toml::from_str::<FaceParams>("min_neigbors = 5").is_err());
        let p: FaceParams = toml::from_str("search = \"full\"").unwrap();
        assert_eq!(p.search, SearchMode::Full);
        assert!(toml::from_str::<FaceParams>("search = \"fast\"").is_err());
        assert!(FaceParams {
            full_scan_interval_s: 0.0,
            ..Default::default()
        }
        .check()
        .is_err());
        assert!(FaceParams {
            min_face_box_m: 0.3,
            ..Default::default()
        }
        .check()
        .is_err());
    }

    #[test]
    fn rect_intersection() {
        let a = Rect {
            x: -5,
            y: 10,
            width: 20,
            height: 20,
        };
        let img = Rect {
            x: 0,
            y: 0,
            width: 100,
            height: 25,
        };
        assert_eq!(
            a.intersect(&img),
            Some(Rect {
                x: 0,
                y: 10,
                width: 15,
                height: 15
            })
        );
        assert_eq!(
            Rect {
                x: 100,
                y: 0,
                width: 5,
                height: 5
            }
            .intersect(&img),
            None
        );
    }
}
