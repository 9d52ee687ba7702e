//! The `face` extractor: decodes the Kinect's RGB frames (`sensor_msgs/Image` rgb8, bgr8,
//! mono8, or `CompressedImage` jpeg/png), detects faces and reports, per frame, `nb_faces`
//! and for each face `face_x`, `face_y` (pixels from the image centre, x right, y up) and
//! `face_size` (box side), largest face first, with the face centre's bearing in the robot
//! frame from a pinhole model of the camera turned by its pose in `/tf_static` (the
//! `camera_frame`, `kinect` by default).
//! Boxes too large for anything the laser or the skeletons show at their bearing are dropped
//! (see [`super::range`]).

use std::borrow::Cow;
use std::collections::HashMap;

use super::cascade::Cascade;
use super::detect::{detect_multi_scale, Detection};
use super::guided::{search_images, search_images_in_order, FrameFaces, SearchMode, SearchState};
use super::pyramid::{ChannelOrder, GrayImage};
use super::range::{camera_pose, plausible, CameraModel, FrameEvidence, RangeIndex};
use super::{FaceError, FaceParams};
use crate::frames::{Person, Sample, SensorStream, Skip};
use crate::recording::msgs::{CompressedImage, Image, Skeletons, Transform};
use crate::recording::{RawMessage, Recording, RecordingError, Stamped, Topics};
use crate::sensors::laser::laser_mount;
use crate::sensors::{Extractor, SensorError, StreamingExtractor};

/// Scene and person columns of the stream.
pub const SCENE_COLUMNS: [&str; 1] = ["nb_faces"];
pub const PERSON_COLUMNS: [&str; 3] = ["face_x", "face_y", "face_size"];

/// Faces in RGB frames.
pub struct FaceExtractor {
    pub params: FaceParams,
    cascade: &'static Cascade,
    /// The frame clock's period: the newest image at each tick is searched.
    frame_period_nanos: i64,
    /// Streamed, each image is searched as soon as its evidence is in, on one thread, rather
    /// than in windows of images searched in parallel: the same faces, with less delay.
    in_order: bool,
}

impl FaceExtractor {
    /// An extractor with OpenCV's frontal face cascade.
    pub fn new(params: FaceParams) -> Result<Self, FaceError> {
        Self::with_cascade(params, Cascade::frontal_face_default())
    }

    /// An extractor with another cascade (for example one loaded with [`Cascade::from_xml`]
    /// and leaked for the program's lifetime).
    pub fn with_cascade(params: FaceParams, cascade: &'static Cascade) -> Result<Self, FaceError> {
        params.check()?;
        Ok(Self {
            params,
            cascade,
            frame_period_nanos: crate::frames::DEFAULT_FRAME_PERIOD_NANOS,
            in_order: false,
        })
    }

    /// The same extractor searching, when streamed, each image as soon as its evidence is
    /// in (`true`: what an online replay wants) or windows of images in parallel (`false`,
    /// the default: what a corpus extraction wants). The faces are the same.
    pub fn searching_in_order(self, in_order: bool) -> Self {
        Self { in_order, ..self }
    }

    /// Whether streamed images are searched one by one as they come.
    pub fn in_order(&self) -> bool {
        self.in_order
    }

    /// The same extractor on frames of `period_nanos` (> 0).
    pub fn with_frame_period(self, period_nanos: i64) -> Result<Self, FaceError> {
        if period_nanos <= 0 {
            return Err(FaceError::Param(format!(
                "frame period = {period_nanos} ns (must be > 0)"
            )));
        }
        Ok(Self {
            frame_period_nanos: period_nanos,
            ..self
        })
    }

    /// The frame clock's period, nanoseconds.
    pub fn frame_period_nanos(&self) -> i64 {
        self.frame_period_nanos
    }

    /// The cascade searched with.
    pub fn cascade(&self) -> &'static Cascade {
        self.cascade
    }

    /// Faces of one gray frame, largest first, as OpenCV finds them.
    pub fn detect(&self, img: &GrayImage) -> Vec<Detection> {
        detect_multi_scale(self.cascade, img, &self.params.scan())
    }

    /// Faces of one gray frame taken by a camera at `camera_pose` on the robot, without the
    /// boxes the range check drops (when it is on), and how many it dropped.
    pub fn faces(
        &self,
        img: &GrayImage,
        camera_pose: Transform,
        seen: FrameEvidence<'_>,
    ) -> (Vec<Detection>, usize) {
        self.range_checked(img, self.detect(img), camera_pose, seen)
    }

    /// `found` less the boxes the range check drops (when it is on), and how many it dropped.
    pub fn range_checked(
        &self,
        img: &GrayImage,
        mut found: Vec<Detection>,
        camera_pose: Transform,
        seen: FrameEvidence<'_>,
    ) -> (Vec<Detection>, usize) {
        if !self.params.range_check {
            return (found, 0);
        }
        let camera = CameraModel::new(img.width, self.params.hfov_deg, camera_pose);
        let before = found.len();
        found.retain(|d| plausible(&d.rect, img.width, img.height, &camera, seen, &self.params));
        let dropped = before - found.len();
        (found, dropped)
    }

    /// The stream of faces of a camera at `camera_pose` on the robot: the newest frame at
    /// each tick of the frame clock from `origin_nanos` is decoded and searched
    /// ([`super::guided`]), with the range sensors' `ranges` for the search and the range
    /// check. Frames that cannot be used are counted skips naming why.
    pub fn stream<F: Sync>(
        &self,
        frames: &[Stamped<F>],
        to_gray: impl Fn(&F) -> Result<GrayImage, FaceError> + Sync,
        camera_pose: Transform,
        ranges: &RangeIndex,
        origin_nanos: i64,
    ) -> SensorStream {
        self.found_stream(
            search_images(
                self,
                frames,
                to_gray,
                camera_pose,
                ranges,
                origin_nanos,
                self.frame_period_nanos,
            ),
            camera_pose,
        )
    }

    /// [`FaceExtractor::stream`] image after image on this thread, going on from the
    /// search `state` a previous call left (`guided::search_images_in_order`).
    pub fn stream_in_order<F>(
        &self,
        frames: &[Stamped<F>],
        to_gray: impl Fn(&F) -> Result<GrayImage, FaceError>,
        camera_pose: Transform,
        ranges: &RangeIndex,
        origin_nanos: i64,
        state: &mut SearchState,
    ) -> SensorStream {
        self.found_stream(
            search_images_in_order(
                self,
                frames,
                to_gray,
                camera_pose,
                ranges,
                origin_nanos,
                self.frame_period_nanos,
                state,
            ),
            camera_pose,
        )
    }

    fn found_stream(&self, found: Vec<FrameFaces>, camera_pose: Transform) -> SensorStream {
        let mut out = SensorStream::new("face", &SCENE_COLUMNS, &PERSON_COLUMNS);
        let (mut dropped_all, mut full) = (0, 0);
        for f in found {
            match f.result {
                Ok(r) => {
                    out.samples.push(self.sample(
                        f.time_nanos,
                        r.width,
                        r.height,
                        &r.faces,
                        camera_pose.yaw(),
                    ));
                    dropped_all += r.dropped;
                    full += usize::from(r.full);
                }
                Err(reason) => out.skipped.push(Skip {
                    time_nanos: f.time_nanos,
                    reason,
                }),
            }
        }
        tracing::info!(
            frames = out.samples.len(),
            full_scans = full,
            dropped = dropped_all,
            "faces searched; boxes too large for the range sensors dropped"
        );
        out
    }

    pub(crate) fn sample(
        &self,
        time_nanos: i64,
        width: usize,
        height: usize,
        faces: &[Detection],
        camera_yaw_rad: f64,
    ) -> Sample {
        let (w, h) = (width as f64, height as f64);
        let people = faces
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let r = d.rect;
                let cx = r.x as f64 + r.width as f64 / 2.0 - w / 2.0;
                let cy = h / 2.0 - (r.y as f64 + r.height as f64 / 2.0);
                Person {
                    id: i as i64,
                    bearing_rad: Some(face_bearing_rad(
                        cx,
                        width,
                        self.params.hfov_deg,
                        camera_yaw_rad,
                    )),
                    distance_m: None,
                    values: vec![cx, cy, r.width as f64],
                }
            })
            .collect::<Vec<_>>();
        Sample {
            time_nanos,
            scene: vec![people.len() as f64],
            people,
        }
    }
}

/// The camera's pose on the robot (the `camera_frame` of `/tf_static`; identity when absent)
/// and the laser scans and skeletons of `raw` (read from the recording when `raw` lacks them)
/// for the range check. Without the camera's pose the laser cannot be related to the image,
/// and only the skeletons are used.
pub fn range_evidence(
    recording: &Recording,
    raw: Option<&HashMap<String, Vec<RawMessage>>>,
    camera_frame: &str,
) -> Result<(Transform, RangeIndex), RecordingError> {
    let topics = recording.topics().clone();
    let transforms = recording.static_transforms()?;
    let camera = camera_pose(&transforms, camera_frame);
    // the messages already read for extraction are borrowed, not copied
    let read = |topic: &str| -> Result<Cow<'_, [RawMessage]>, RecordingError> {
        if !recording.has_topic(topic) {
            return Ok(Cow::Owned(Vec::new()));
        }
        match raw.and_then(|r| r.get(topic)) {
            Some(v) => Ok(Cow::Borrowed(v.as_slice())),
            None => Ok(Cow::Owned(
                recording
                    .read_raw(&[topic])?
                    .remove(topic)
                    .unwrap_or_default(),
            )),
        }
    };
    let scans = match camera {
        Some(_) => recording.decode_laser(&read(&topics.laser)?)?,
        None => {
            tracing::info!(
                "no pose of the camera frame {camera_frame:?} in the static transforms: \
                 the face range check uses the skeletons only"
            );
            Vec::new()
        }
    };
    let frame_id = scans.first().map_or("", |s| s.msg.header.frame_id.as_str());
    let laser = laser_mount(&transforms, frame_id).unwrap_or_default();
    let skeletons_raw = read(&topics.skeletons)?;
    let skeletons = if skeletons_raw.is_empty() {
        Vec::new()
    } else {
        recording.decode(&topics.skeletons, &skeletons_raw, |m: &Skeletons| {
            m.header.stamp_nanos
        })?
    };
    let camera = camera.unwrap_or_default();
    Ok((camera, RangeIndex::new(&scans, laser, &skeletons, camera)))
}

/// Bearing in the robot frame (radians, counter-clockwise positive) of a point `face_x_px`
/// pixels right of the image centre, for a pinhole camera of horizontal field of view
/// `hfov_deg` whose optical axis has yaw `camera_yaw_rad` on the robot. The camera's offset
/// from the robot centre is neglected (faces are metres away, the camera centimetres).
pub fn face_bearing_rad(
    face_x_px: f64,
    image_width: usize,
    hfov_deg: f64,
    camera_yaw_rad: f64,
) -> f64 {
    let focal_px = image_width as f64 / 2.0 / (hfov_deg.to_radians() / 2.0).tan();
    let a = camera_yaw_rad + (-face_x_px / focal_px).atan();
    a.sin().atan2(a.cos())
}

/// Gray pixels of a raw `sensor_msgs/Image`.
pub fn decode_image(msg: &Image) -> Result<GrayImage, FaceError> {
    let (w, h, step) = (msg.width as usize, msg.height as usize, msg.step as usize);
    let shape = || FaceError::Shape {
        width: msg.width,
        height: msg.height,
        step: msg.step,
        len: msg.data.len(),
    };
    match msg.encoding.as_str() {
        "rgb8" => GrayImage::from_color(w, h, step, &msg.data, ChannelOrder::Rgb).ok_or_else(shape),
        "bgr8" => GrayImage::from_color(w, h, step, &msg.data, ChannelOrder::Bgr).ok_or_else(shape),
        "mono8" | "8UC1" => GrayImage::from_mono(w, h, step, &msg.data).ok_or_else(shape),
        other => Err(FaceError::Encoding(other.to_string())),
    }
}

/// Gray pixels of a `sensor_msgs/CompressedImage` (jpeg or png; the format string may be
/// `jpeg`, `png` or the ROS transport's `bgr8; jpeg compressed bgr8`).
pub fn decode_compressed(msg: &CompressedImage) -> Result<GrayImage, FaceError> {
    let f = msg.format.to_ascii_lowercase();
    let format = if f.contains("png") {
        image::ImageFormat::Png
    } else if f.contains("jpeg") || f.contains("jpg") {
        image::ImageFormat::Jpeg
    } else {
        return Err(FaceError::Decode {
            format: msg.format.clone(),
            detail: "not jpeg or png".into(),
        });
    };
    let err = |detail: String| FaceError::Decode {
        format: msg.format.clone(),
        detail,
    };
    if format == image::ImageFormat::Jpeg {
        // libjpeg-turbo's pixels, as OpenCV's decoder gives them, straight to gray
        return super::decode::decode_jpeg_gray(&msg.data).map_err(|e| err(e.to_string()));
    }
    let img =
        image::load_from_memory_with_format(&msg.data, format).map_err(|e| err(e.to_string()))?;
    Ok(gray_of_dynamic(&img))
}

/// Gray pixels of a decoded image file (OpenCV's weights for colour, luma as is).
pub fn gray_of_dynamic(img: &image::DynamicImage) -> GrayImage {
    let (w, h) = (img.width() as usize, img.height() as usize);
    match img {
        image::DynamicImage::ImageLuma8(g) => GrayImage {
            width: w,
            height: h,
            data: g.as_raw().clone(),
        },
        _ => {
            let rgb = img.to_rgb8();
            GrayImage::from_color(w, h, w * 3, rgb.as_raw(), ChannelOrder::Rgb)
                .expect("rgb8 buffer fills the image")
        }
    }
}

impl Extractor for FaceExtractor {
    fn name(&self) -> &'static str {
        "face"
    }

    fn topics(&self, topics: &Topics) -> Vec<String> {
        vec![
            topics.rgb.clone(),
            topics.rgb_compressed.clone(),
            topics.tf_static.clone(),
        ]
    }

    fn context_topics(&self, topics: &Topics) -> Vec<String> {
        if self.params.range_check || self.params.search == SearchMode::Guided {
            vec![topics.laser.clone(), topics.skeletons.clone()]
        } else {
            Vec::new()
        }
    }

    fn start(&self, recording: &Recording) -> Result<Box<dyn StreamingExtractor>, SensorError> {
        let ex = FaceExtractor::with_cascade(self.params.clone(), self.cascade)
            .and_then(|e| e.with_frame_period(self.frame_period_nanos))
            .map_err(|e| SensorError::Config(e.to_string()))?
            .searching_in_order(self.in_order);
        Ok(Box::new(super::streaming::FaceStream::new(ex, recording)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::recording::msgs::Header;

    fn image(encoding: &str, w: u32, h: u32, data: Vec<u8>) -> Image {
        Image {
            header: Header::new(0, "kinect_rgb"),
            height: h,
            width: w,
            encoding: encoding.into(),
            is_bigendian: 0,
            step: w * 3,
            data,
        }
    }

    #[test]
    fn encodings_decode_or_name_themselves() {
        let px = vec![96, 64, 2, 255, 255, 255];
        assert_eq!(
            decode_image(&image("rgb8", 2, 1, px.clone())).unwrap().data,
            vec![67, 255]
        );
        let bgr: Vec<u8> = px.chunks(3).flat_map(|p| [p[2], p[1], p[0]]).collect();
        assert_eq!(
            decode_image(&image("bgr8", 2, 1, bgr)).unwrap().data,
            vec![67, 255]
        );
        let mut mono = image("mono8", 2, 1, vec![7, 9]);
        mono.step = 2;
        assert_eq!(decode_image(&mono).unwrap().data, vec![7, 9]);
        let e = decode_image(&image("yuv422", 2, 1, vec![0; 6])).unwrap_err();
        assert!(e.to_string().contains("yuv422"));
        assert!(matches!(
            decode_image(&image("rgb8", 2, 2, vec![0; 6])),
            Err(FaceError::Shape { .. })
        ));
        let png = {
            let mut buf = std::io::Cursor::new(Vec::new());
            image::RgbImage::from_raw(2, 1, px)
                .unwrap()
                .write_to(&mut buf, image::ImageFormat::Png)
                .unwrap();
            buf.into_inner()
        };
        let c = CompressedImage {
            header: Header::new(0, "kinect_rgb"),
            format: "png".into(),
            data: png,
        };
        assert_eq!(decode_compressed(&c).unwrap().data, vec![67, 255]);
        let c = CompressedImage {
            format: "tiff".into(),
            ..c
        };
        assert!(decode_compressed(&c).is_err());
    }

    #[test]
    fn bearing_from_pinhole_and_camera_yaw() {
        // At the image edge the bearing is half the field of view; left of centre is positive.
        let b = face_bearing_rad(-320.0, 640, 62.0, 0.0);
        assert!((b - 31f64.to_radians()).abs() < 1e-12);
        assert!((face_bearing_rad(320.0, 640, 62.0, 0.0) + 31f64.to_radians()).abs() < 1e-12);
        assert_eq!(face_bearing_rad(0.0, 640, 62.0, 0.25), 0.25);
    }

    #[test]
    fn bad_frames_are_counted_skips() {
        let ex = FaceExtractor::new(FaceParams::default()).unwrap();
        let frames = vec![
            Stamped {
                time_nanos: 0,
                msg: image("rgb8", 40, 40, vec![128; 4800]),
            },
            Stamped {
                time_nanos: 100_000_000,
                msg: image("rgba8", 40, 40, vec![128; 6400]),
            },
        ];
        let s = ex.stream(
            &frames,
            decode_image,
            Transform::default(),
            &RangeIndex::default(),
            0,
        );
        assert_eq!(s.samples.len(), 1);
        assert_eq!(s.samples[0].scene, vec![0.0]);
        assert_eq!(s.skipped.len(), 1);
        assert!(s.skipped[0].reason.contains("rgba8"));
        assert_eq!(s.skipped[0].time_nanos, 100_000_000);
    }
}
