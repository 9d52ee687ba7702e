//! Face search at corpus scale. A recording's features live on frames (80 ms by default), so
//! only the newest image at each frame tick needs detecting ([`FrameTicks`]); and in that
//! image a face can only be where the robot's range sensors see a person, at the pixel size
//! its distance gives ([`FaceSearch`]):
//!
//! - a skeleton's head joint, projected with the camera model: the face is around it, and
//!   its box is `f · side / depth` pixels for a face side between
//!   [`FaceParams::min_face_box_m`] and [`FaceParams::max_face_box_m`];
//! - a leg-shaped laser cluster (the laser's leg detector, [`crate::sensors::laser::feet`]):
//!   the face is above it, between [`FACE_HEIGHT_M`] above the floor, at about its range
//!   ([`FaceParams::range_margin_m`] nearer or further); walls, furniture and other clutter,
//!   most of a scan's clusters, give no region;
//! - a face found in the previous searched image, for people neither sensor sees;
//! - and the whole frame every [`FaceParams::full_scan_interval_s`], so that such people are
//!   found in the first place.
//!
//! Regions are scanned with [`detect_in_regions`], whose boxes are the full frame's. Nothing
//! here depends on how messages are delivered: a caller gives each image with its time and
//! what the sensors showed up to then.

use serde::{Deserialize, Serialize};

use super::detect::{detect_multi_scale, Detection};
use super::range::{BodyEvidence, CameraModel};
use super::scan_regions::{detect_in_regions, Region};
use super::{Cascade, FaceParams, GrayImage, Rect};
use crate::recording::msgs::Transform;

/// How an image is searched (`face.search`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SearchMode {
    /// Regions from the skeletons, the laser and the previous faces, and the whole frame
    /// every `full_scan_interval_s` (default).
    #[default]
    Guided,
    /// The whole frame, every image.
    Full,
}

/// Height above the floor (`base_link`'s plane) of a face centre, metres: from a small child
/// seated to a tall adult standing.
pub const FACE_HEIGHT_M: (f64, f64) = (0.6, 2.1);
/// How far sideways of its laser cluster a face may be, metres (leaning, legs apart, the
/// cluster being one leg).
pub const LATERAL_M: f64 = 0.4;
/// How far a face centre may be from its skeleton's head joint in the image plane, metres,
/// and how much nearer or further than the joint, for the joint's offset from the face and
/// motion between the skeleton and the image.
pub const HEAD_SLACK_M: f64 = 0.3;
/// Nearest depth a region is computed for, metres.
const MIN_DEPTH_M: f64 = 0.3;

/// What the range sensors showed at an image's time (see `RangeIndex::latest`).
#[derive(Debug, Clone, Copy, Default)]
pub struct SearchContext<'a> {
    /// The leg-shaped clusters of the latest scan, robot frame (x forward, y left).
    pub legs: &'a [[f64; 2]],
    /// The latest tracked skeletons, in the camera frame.
    pub bodies: &'a [BodyEvidence],
}

/// The newest image at each frame tick: ticks every `period` from `origin`, and an image is
/// kept when the next image comes after a tick that it precedes (or is at), which is the
/// image the frame synchroniser carries at that tick ("last value at or before"). Images
/// come in time order; the newest is held until the next one (or [`Self::finish`]) shows
/// whether a tick falls before it.
#[derive(Debug, Clone)]
pub struct FrameTicks<T> {
    origin: i64,
    period: i64,
    pending: Option<(i64, T)>,
}

impl<T> FrameTicks<T> {
    /// Ticks at `origin_nanos + k · period_nanos`, `k >= 0`; `period_nanos` must be > 0.
    pub fn new(origin_nanos: i64, period_nanos: i64) -> Self {
        assert!(period_nanos > 0, "frame period must be positive");
        Self {
            origin: origin_nanos,
            period: period_nanos,
            pending: None,
        }
    }

    /// The first tick at or after `t`.
    pub fn tick_index(&self, t: i64) -> i64 {
        let d = t - self.origin;
        (d.div_euclid(self.period) + i64::from(d.rem_euclid(self.period) != 0)).max(0)
    }

    /// Offers the next image; returns the previous one when it is the newest at some tick.
    pub fn push(&mut self, time_nanos: i64, item: T) -> Option<(i64, T)> {
        let prev = self.pending.replace((time_nanos, item));
        prev.filter(|(t, _)| self.tick_index(*t) < self.tick_index(time_nanos))
    }

    /// The last image, newest at every tick from its time on.
    pub fn finish(self) -> Option<(i64, T)> {
        self.pending
    }
}

/// The indices of `times` (non-decreasing) that [`FrameTicks`] keeps.
pub fn tick_images(times: &[i64], origin_nanos: i64, period_nanos: i64) -> Vec<usize> {
    let mut ticks = FrameTicks::new(origin_nanos, period_nanos);
    let mut out: Vec<usize> = times
        .iter()
        .enumerate()
        .filter_map(|(i, &t)| ticks.push(t, i).map(|(_, i)| i))
        .collect();
    out.extend(ticks.finish().map(|(_, i)| i));
    out
}

/// One searched image.
#[derive(Debug, Clone, PartialEq)]
pub struct Searched {
    pub detections: Vec<Detection>,
    /// Whether the whole frame was scanned.
    pub full: bool,
    pub regions: usize,
}

/// What a search carries from one image to the next: the interval of its last full scan and
/// the faces of the previous image. With it a camera's images can be searched in pieces.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SearchState {
    last_full: Option<i64>,
    previous: Vec<Rect>,
}

/// The search over one camera's images in time order.
pub struct FaceSearch<'c> {
    cascade: &'c Cascade,
    params: FaceParams,
    camera_pose: Transform,
    origin: i64,
    interval: i64,
    last_full: Option<i64>,
    previous: Vec<Rect>,
}

impl<'c> FaceSearch<'c> {
    /// A search with `params` (checked by the caller) for a camera at `camera_pose` on the
    /// robot; full scans fall on the first image of each `full_scan_interval_s` from
    /// `origin_nanos`.
    pub fn new(
        cascade: &'c Cascade,
        params: &FaceParams,
        camera_pose: Transform,
        origin_nanos: i64,
    ) -> Self {
        Self {
            cascade,
            params: params.clone(),
            camera_pose,
            origin: origin_nanos,
            interval: full_interval_nanos(params),
            last_full: None,
            previous: Vec::new(),
        }
    }

    /// [`FaceSearch::new`] going on from where a search left `state`.
    pub fn resume(
        cascade: &'c Cascade,
        params: &FaceParams,
        camera_pose: Transform,
        origin_nanos: i64,
        state: SearchState,
    ) -> Self {
        Self {
            last_full: state.last_full,
            previous: state.previous,
            ..Self::new(cascade, params, camera_pose, origin_nanos)
        }
    }

    /// Where the search stands, for [`FaceSearch::resume`].
    pub fn into_state(self) -> SearchState {
        SearchState {
            last_full: self.last_full,
            previous: self.previous,
        }
    }

    /// Which full-scan interval `t` falls in.
    pub fn interval_index(&self, t: i64) -> i64 {
        (t - self.origin).div_euclid(self.interval)
    }

    /// Faces of the image `img` taken at `time_nanos`, OpenCV's boxes, largest first.
    pub fn search(&mut self, img: &GrayImage, time_nanos: i64, ctx: SearchContext<'_>) -> Searched {
        let scan = self.params.scan();
        let k = self.interval_index(time_nanos);
        let full = self.params.search == SearchMode::Full || self.last_full != Some(k);
        let (detections, regions) = if full {
            self.last_full = Some(k);
            (detect_multi_scale(self.cascade, img, &scan), 0)
        } else {
            let regions = self.regions(img.width, img.height, ctx);
            let d = detect_in_regions(self.cascade, img, &scan, &regions);
            (d, regions.len())
        };
        self.previous = detections.iter().map(|d| d.rect).collect();
        Searched {
            detections,
            full,
            regions,
        }
    }

    /// The search regions of a `width` x `height` image given `ctx` and the previous faces.
    pub fn regions(&self, width: usize, height: usize, ctx: SearchContext<'_>) -> Vec<Region> {
        let camera = CameraModel::new(width, self.params.hfov_deg, self.camera_pose);
        let g = Geometry {
            camera,
            width: width as f64,
            height: height as f64,
            params: &self.params,
        };
        let mut out: Vec<Region> = ctx.bodies.iter().filter_map(|b| g.head(b.head)).collect();
        out.extend(ctx.legs.iter().filter_map(|c| g.laser(*c)));
        out.extend(self.previous.iter().map(|r| {
            let s = r.width as f64;
            Region {
                area: grow(r, s),
                min_size: s / 1.5,
                max_size: s * 1.5,
            }
        }));
        out.retain(|r| r.max_size >= self.params.min_size_px as f64 && r.area.width > 0);
        out
    }
}

/// The full-scan interval in nanoseconds (at least 1).
pub fn full_interval_nanos(params: &FaceParams) -> i64 {
    ((params.full_scan_interval_s * 1e9).round() as i64).max(1)
}

fn grow(r: &Rect, by: f64) -> Rect {
    let b = by.ceil() as i32;
    Rect {
        x: r.x - b,
        y: r.y - b,
        width: r.width + 2 * b,
        height: r.height + 2 * b,
    }
}

/// Camera geometry for regions.
struct Geometry<'p> {
    camera: CameraModel,
    width: f64,
    height: f64,
    params: &'p FaceParams,
}

impl Geometry<'_> {
    /// Box sides (pixels) of a face between depths `near` and `far`.
    fn sizes(&self, near: f64, far: f64) -> (f64, f64) {
        let f = self.camera.focal_px;
        (
            f * self.params.min_face_box_m / far,
            f * self.params.max_face_box_m / near.max(MIN_DEPTH_M),
        )
    }

    /// Image pixel (origin top-left, y down) of a camera-frame point.
    fn pixel(&self, c: [f64; 3]) -> Option<(f64, f64)> {
        let (u, v) = self.camera.project(c)?;
        Some((self.width / 2.0 + u, self.height / 2.0 - v))
    }

    /// The region of a skeleton's head joint (camera frame).
    fn head(&self, h: [f64; 3]) -> Option<Region> {
        if h[0] < MIN_DEPTH_M {
            return None;
        }
        let (u, v) = self.pixel(h)?;
        let (min_size, max_size) = self.sizes(h[0] - HEAD_SLACK_M, h[0] + HEAD_SLACK_M);
        let half = max_size / 2.0 + self.camera.focal_px * HEAD_SLACK_M / h[0];
        Some(Region {
            area: bounds(&[(u - half, v - half), (u + half, v + half)])?,
            min_size,
            max_size,
        })
    }

    /// The region above a laser cluster (robot frame).
    fn laser(&self, p: [f64; 2]) -> Option<Region> {
        let pose = self.camera.pose;
        let depth = pose.apply_inverse([p[0], p[1], 0.0])[0];
        let margin = self.params.range_margin_m;
        let (near, far) = ((depth - margin).max(MIN_DEPTH_M), depth + margin);
        if depth + margin < MIN_DEPTH_M {
            return None;
        }
        let (min_size, max_size) = self.sizes(near, far);
        // the corners of the volume the face centre can be in
        let (bearing_y, bearing_x) = (p[1], p[0]);
        let r = bearing_x.hypot(bearing_y).max(1e-9);
        let (ux, uy) = (bearing_x / r, bearing_y / r);
        let mut corners = Vec::with_capacity(16);
        for d in [-margin, margin] {
            for l in [-LATERAL_M, LATERAL_M] {
                for h in [FACE_HEIGHT_M.0, FACE_HEIGHT_M.1] {
                    // along the robot-to-cluster line by d, sideways by l
                    let q = [p[0] + ux * d - uy * l, p[1] + uy * d + ux * l, h];
                    let c = pose.apply_inverse(q);
                    if let Some(px) = self.pixel([c[0].max(MIN_DEPTH_M), c[1], c[2]]) {
                        corners.push(px);
                    }
                }
            }
        }
        let area = grow(&bounds(&corners)?, max_size / 2.0);
        let inside = area.x < self.width as i32
            && area.y < self.height as i32
            && area.x + area.width > 0
            && area.y + area.height > 0;
        inside.then_some(Region {
            area,
            min_size,
            max_size,
        })
    }
}

/// The bounding box of image points, `None` for none or non-finite ones.
fn bounds(points: &[(f64, f64)]) -> Option<Rect> {
    if points.is_empty() || points.iter().any(|p| !p.0.is_finite() || !p.1.is_finite()) {
        return None;
    }
    let clampi = |v: f64| v.clamp(-1e6, 1e6);
    let x0 = clampi(points.iter().map(|p| p.0).fold(f64::INFINITY, f64::min)).floor();
    let x1 = clampi(points.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max)).ceil();
    let y0 = clampi(points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min)).floor();
    let y1 = clampi(points.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max)).ceil();
    Some(Rect {
        x: x0 as i32,
        y: y0 as i32,
        width: (x1 - x0) as i32,
        height: (y1 - y0) as i32,
    })
}

/// One selected image's outcome: its size, the boxes the search found and those the range
/// check kept (when on), or why it could not be decoded.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameFaces {
    pub time_nanos: i64,
    pub result: Result<FoundFaces, String>,
}

/// The faces of one image.
#[derive(Debug, Clone, PartialEq)]
pub struct FoundFaces {
    pub width: usize,
    pub height: usize,
    /// Boxes kept, largest first.
    pub faces: Vec<Detection>,
    /// Boxes the range check dropped.
    pub dropped: usize,
    pub full: bool,
}

/// Searches the images `frames` (time order) of a camera at `camera_pose`: the newest image
/// at each frame tick (`origin_nanos`, `period_nanos`), every `frame_stride`-th of those,
/// decoded with `to_gray` only when searched. Runs of images between full scans are searched
/// in parallel (each run starts with a full scan, so the result does not depend on it).
#[allow(clippy::too_many_arguments)]
pub fn search_images<F: Sync>(
    ex: &super::FaceExtractor,
    frames: &[crate::recording::Stamped<F>],
    to_gray: impl Fn(&F) -> Result<GrayImage, super::FaceError> + Sync,
    camera_pose: Transform,
    ranges: &super::range::RangeIndex,
    origin_nanos: i64,
    period_nanos: i64,
) -> Vec<FrameFaces> {
    use rayon::prelude::*;
    let times: Vec<i64> = frames.iter().map(|f| f.time_nanos).collect();
    let stride = ex.params.frame_stride.max(1) as usize;
    let picked: Vec<usize> = tick_images(&times, origin_nanos, period_nanos)
        .into_iter()
        .step_by(stride)
        .collect();
    let probe = FaceSearch::new(ex.cascade(), &ex.params, camera_pose, origin_nanos);
    let runs: Vec<&[usize]> = picked
        .chunk_by(|a, b| probe.interval_index(times[*a]) == probe.interval_index(times[*b]))
        .collect();
    runs.par_iter()
        .flat_map_iter(|run| {
            let mut search = FaceSearch::new(ex.cascade(), &ex.params, camera_pose, origin_nanos);
            run.iter()
                .map(|&i| search_one(ex, &mut search, &frames[i], &to_gray, camera_pose, ranges))
                .collect::<Vec<_>>()
        })
        .collect()
}

/// [`search_images`] on one thread, image after image, going on from `state` and leaving it
/// where the last image left it: the same faces whatever pieces the images come in, as long
/// as each piece ends at a frame tick (with `frame_stride` 1; a larger stride counts within
/// each piece).
#[allow(clippy::too_many_arguments)]
pub fn search_images_in_order<F>(
    ex: &super::FaceExtractor,
    frames: &[crate::recording::Stamped<F>],
    to_gray: impl Fn(&F) -> Result<GrayImage, super::FaceError>,
    camera_pose: Transform,
    ranges: &super::range::RangeIndex,
    origin_nanos: i64,
    period_nanos: i64,
    state: &mut SearchState,
) -> Vec<FrameFaces> {
    let times: Vec<i64> = frames.iter().map(|f| f.time_nanos).collect();
    let stride = ex.params.frame_stride.max(1) as usize;
    let mut search = FaceSearch::resume(
        ex.cascade(),
        &ex.params,
        camera_pose,
        origin_nanos,
        std::mem::take(state),
    );
    let found = tick_images(&times, origin_nanos, period_nanos)
        .into_iter()
        .step_by(stride)
        .map(|i| search_one(ex, &mut search, &frames[i], &to_gray, camera_pose, ranges))
        .collect();
    *state = search.into_state();
    found
}

/// One image searched and range-checked.
fn search_one<F>(
    ex: &super::FaceExtractor,
    search: &mut FaceSearch<'_>,
    frame: &crate::recording::Stamped<F>,
    to_gray: &impl Fn(&F) -> Result<GrayImage, super::FaceError>,
    camera_pose: Transform,
    ranges: &super::range::RangeIndex,
) -> FrameFaces {
    let t = frame.time_nanos;
    let result = to_gray(&frame.msg)
        .map(|img| {
            let s = search.search(&img, t, ranges.latest(t));
            let (faces, dropped) = ex.range_checked(&img, s.detections, camera_pose, ranges.at(t));
            FoundFaces {
                width: img.width,
                height: img.height,
                faces,
                dropped,
                full: s.full,
            }
        })
        .map_err(|e| e.to_string());
    FrameFaces {
        time_nanos: t,
        result,
    }
}

#[cfg(test)]
#[path = "guided_tests.rs"]
mod tests;
