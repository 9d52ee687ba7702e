//! The RGB stage: frames of the Kinect's colour camera, raw or JPEG, and the faces table
//! (where each visible face is in the image).

use std::path::Path;

use rand_chacha::ChaCha8Rng;

use super::{Ctx, Msg, Outbox};
use crate::recording::msgs::{joint, CompressedImage, Header, Image};
use crate::simulate::config::Profile;
use crate::simulate::face_sprites::Lighting;
use crate::simulate::jpeg;
use crate::simulate::motion::{joints, BodyState, HEAD};
use crate::simulate::plan::SEC;
use crate::simulate::rgb::{Camera, Face, Figure, Renderer};
use crate::simulate::truth::{self, Cell, Rows};
use crate::simulate::SimError;

/// Delay from exposure to the frame's message in the log, nanoseconds.
const LOG_DELAY_NANOS: i64 = 30_000_000;

/// The random stream of the participants' looks and the camera's exposure (its own, so the
/// other streams draw what they drew before faces and light were added).
const LOOK_STREAM: u64 = 10;

/// The camera between frames.
pub struct RgbStage {
    renderer: Renderer,
    lighting: Lighting,
    rng: ChaCha8Rng,
    period: i64,
    next: i64,
    rows: Rows,
}

impl RgbStage {
    pub fn new(ctx: &Ctx) -> Self {
        let sp = &ctx.cfg.sensors;
        let mut rng = ctx.rng(6);
        let renderer = Renderer::new(
            Camera::new(sp.rgb_width, sp.rgb_height, ctx.world.kinect),
            sp.face_box_m,
            &mut rng,
        )
        .with_oval_head(ctx.cfg.profile == Profile::Realistic)
        .with_head_pitch(ctx.cfg.profile == Profile::Realistic);
        let lighting = Lighting::draw(
            ctx.plan.people.len(),
            ctx.cfg.profile == Profile::Realistic,
            &mut ctx.rng(LOOK_STREAM),
        );
        Self {
            renderer,
            lighting,
            rng,
            period: (SEC as f64 / sp.rgb_rate_hz).round() as i64,
            next: 0,
            rows: Rows::new(truth::FACES),
        }
    }

    /// Every frame before session time `t_end`.
    pub fn step(&mut self, ctx: &Ctx, t_end: i64, out: &mut Outbox) -> Result<(), SimError> {
        while self.next < t_end {
            let tr = self.next;
            self.next += self.period;
            if tr >= ctx.dur {
                continue;
            }
            let m = self.frame(ctx, tr)?;
            out.post(ctx.start + tr + LOG_DELAY_NANOS, m);
        }
        Ok(())
    }

    fn frame(&mut self, ctx: &Ctx, tr: i64) -> Result<Msg, SimError> {
        let (st, _) = ctx.scene(tr);
        // the exposure, centred on the frame's time
        let half = (self.lighting.exposure_s * SEC as f64 / 2.0).round() as i64;
        let ends = (half > 0).then(|| [ctx.scene((tr - half).max(0)).0, ctx.scene(tr + half).0]);
        let head_at = |b: &BodyState, i: usize| {
            let stature = ctx.plan.people[i].traits.stature_m;
            (joints(b, stature)[joint::HEAD], b.yaw[HEAD], b.pitch)
        };
        let figs: Vec<Figure> = st
            .iter()
            .enumerate()
            .filter_map(|(i, b)| {
                let b = b.as_ref()?;
                let p = &ctx.plan.people[i];
                Some(Figure {
                    person: i,
                    body: b,
                    joints: joints(b, p.traits.stature_m),
                    shirt: p.traits.shirt,
                    trousers: p.traits.trousers,
                    look: self.lighting.looks[i],
                    exposure: ends.as_ref().and_then(|e| {
                        Some([head_at(e[0][i].as_ref()?, i), head_at(e[1][i].as_ref()?, i)])
                    }),
                })
            })
            .collect();
        let (data, faces) = self.renderer.render(&figs, &mut self.rng);
        for fc in faces {
            self.rows.push(face_row(ctx, tr, &fc));
        }
        let header = Header::new(ctx.kinect_stamp(tr), "kinect_rgb");
        encode(ctx, &self.renderer.cam, header, data)
    }

    /// Writes the faces table.
    pub fn write_truth(self, tdir: &Path, id: &str) -> Result<(), SimError> {
        self.rows
            .write(&tdir.join(format!("{id}_faces.parquet")), id)
    }
}

fn face_row(ctx: &Ctx, tr: i64, fc: &Face) -> Vec<Cell> {
    vec![
        Cell::I(ctx.start + tr),
        Cell::S(ctx.plan.people[fc.person].id.clone()),
        Cell::N(fc.cx_px),
        Cell::N(fc.cy_px),
        Cell::N(fc.size_px),
        Cell::I(fc.frontal as i64),
    ]
}

/// The frame as the configured message: rgb8 `Image` or JPEG `CompressedImage`.
fn encode(ctx: &Ctx, cam: &Camera, header: Header, data: Vec<u8>) -> Result<Msg, SimError> {
    let sp = &ctx.cfg.sensors;
    let (wd, ht) = (cam.width, cam.height);
    if sp.rgb_format == "raw" {
        return Ok(Msg::Raw(Image {
            header,
            height: ht,
            width: wd,
            encoding: "rgb8".into(),
            is_bigendian: 0,
            step: wd * 3,
            data,
        }));
    }
    let buf =
        jpeg::encode_rgb(&data, wd, ht, sp.jpeg_quality).map_err(|source| SimError::Encode {
            session: ctx.plan.id.clone(),
            source,
        })?;
    Ok(Msg::Jpeg(CompressedImage {
        header,
        format: "jpeg".into(),
        data: buf,
    }))
}
