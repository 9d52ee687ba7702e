//! Review sheets: one SVG (and PNG) timeline per session so that an expert can check the
//! labels against the evidence. The session is cut into strips of `STRIP_S` seconds; each
//! strip shows the label band, the tracked target's distance to the robot (grey where the
//! laser tracks nobody) with the tablet touches as red ticks, its bearing, and the notes
//! as dashed lines with their text. The header lists the episodes and the contradictions
//! with their times. PNG text uses DejaVu Sans when it is installed; without it the PNG has
//! no text (the SVG always has).

use std::fmt::Write as _;
use std::path::Path;

use crate::catalogue::Label;
use crate::recording::notes::{Note, NoteEvent};
use crate::table::Table;

use super::rules::SessionLabels;
use super::LabelError;

/// Seconds per strip of the timeline.
pub const STRIP_S: f64 = 120.0;
const PX_PER_S: f64 = 8.0;
const LEFT: f64 = 70.0;
const STRIP_H: f64 = 190.0;

/// Session time (from the session's first frame) as mm:ss.s, as an experimenter's notes
/// and a video player count it.
fn mmss(nanos: i64) -> String {
    let s = nanos as f64 / 1e9;
    let sign = if s < 0.0 { "-" } else { "" };
    let s = s.abs();
    format!("{sign}{:02}:{:04.1}", (s / 60.0).floor() as i64, s % 60.0)
}

/// Band colour of each label.
pub fn colour(l: Label) -> &'static str {
    match l {
        Label::WillInteract => "#f4a261",
        Label::Interact => "#e63946",
        Label::LeaveInteract => "#9b5de5",
        Label::NoOne => "#d9d9d9",
        Label::SomeoneAround => "#a8dadc",
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn note_text(n: &Note) -> String {
    let ev = match n.event {
        NoteEvent::SessionStart => "session start".to_string(),
        NoteEvent::SessionEnd => "session end".to_string(),
        NoteEvent::Enter(d) => format!("enter {d:?}"),
        NoteEvent::Leave(d) => format!("leave {d:?}"),
        NoteEvent::TaskAsked(t) => format!("asked {}", t.as_str()),
        NoteEvent::TaskDone(t) => format!("done {}", t.as_str()),
        NoteEvent::Comment => format!("\u{201c}{}\u{201d}", n.text),
    };
    if n.participant.is_empty() {
        ev
    } else {
        format!("{} {ev}", n.participant)
    }
}

/// The review sheet of one session as SVG text.
pub fn review_svg(
    session: &str,
    frames: &Table,
    touches_nanos: &[i64],
    notes: &[Note],
    labels: &SessionLabels,
) -> Result<String, LabelError> {
    let dist = frames.numbers("cible_dist")?;
    let (x, y) = (frames.numbers("cible_x")?, frames.numbers("cible_y")?);
    let id = frames.numbers("cible_id")?;
    let t = &labels.time_nanos;
    let (t0, t1) = match (t.first(), t.last()) {
        (Some(&a), Some(&b)) => (a, b),
        _ => (0, 0),
    };
    let span_s = ((t1 - t0) as f64 / 1e9).max(1.0);
    let strips = (span_s / STRIP_S).ceil().max(1.0) as usize;
    let width = LEFT + STRIP_S * PX_PER_S + 20.0;
    let header_lines = 3 + labels.episodes.len() + labels.contradictions.len().min(30);
    let header_h = 20.0 + 15.0 * header_lines as f64;
    let height = header_h + STRIP_H * strips as f64 + 10.0;
    let dmax = dist
        .iter()
        .cloned()
        .filter(|d| d.is_finite())
        .fold(5.0f64, f64::max)
        .ceil();
    let mut s = String::new();
    let w = &mut s;
    let _ = writeln!(
        w,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="DejaVu Sans, sans-serif" font-size="11">"#
    );
    let _ = writeln!(w, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let mut hy = 18.0;
    let _ = writeln!(
        w,
        r#"<text x="10" y="{hy}" font-size="14" font-weight="bold">session {} — {:.1} s, {} frames</text>"#,
        esc(session),
        span_s,
        t.len()
    );
    hy += 16.0;
    let mut lx = 10.0;
    for l in Label::ALL {
        let n = labels.labels.iter().filter(|&&x| x == l).count();
        let _ = writeln!(
            w,
            r#"<rect x="{lx}" y="{}" width="12" height="10" fill="{}"/><text x="{}" y="{hy}">{} ({n})</text>"#,
            hy - 9.0,
            colour(l),
            lx + 16.0,
            l.as_str()
        );
        lx += 170.0;
    }
    hy += 15.0;
    let _ = writeln!(
        w,
        r#"<text x="10" y="{hy}">distance of the laser target 0–{dmax} m (red ticks: touches), bearing −180°…180°, dashed: notes</text>"#
    );
    for e in &labels.episodes {
        hy += 15.0;
        let opt = |v: Option<i64>| v.map_or("—".to_string(), |v| mmss(v - t0));
        let _ = writeln!(
            w,
            r#"<text x="10" y="{hy}">episode {}: approach from {} (ended: {:?}), touches {}–{} ({}), leave until {} (ended: {:?})</text>"#,
            esc(&e.participant),
            opt(e.approach_start_nanos),
            e.approach_end,
            mmss(e.episode.first_touch_nanos - t0),
            mmss(e.episode.last_touch_nanos - t0),
            e.episode.touches,
            opt(e.leave_end_nanos),
            e.leave_end
        );
    }
    for c in labels.contradictions.iter().take(30) {
        hy += 15.0;
        let _ = writeln!(
            w,
            r##"<text x="10" y="{hy}" fill="#b00020">contradiction: {}</text>"##,
            esc(&c.to_string())
        );
    }
    for k in 0..strips {
        let top = header_h + STRIP_H * k as f64;
        let s0 = t0 + (k as f64 * STRIP_S * 1e9) as i64;
        let s1 = s0 + (STRIP_S * 1e9) as i64;
        let px = |tn: i64| LEFT + (tn - s0) as f64 / 1e9 * PX_PER_S;
        let (band_y, dist_y, dist_h, bear_y, bear_h) =
            (top + 5.0, top + 30.0, 80.0, top + 118.0, 50.0);
        let _ = writeln!(
            w,
            r#"<text x="5" y="{}">{}</text>"#,
            band_y + 12.0,
            mmss(s0 - t0)
        );
        let a = t.partition_point(|&x| x < s0);
        let z = t.partition_point(|&x| x < s1);
        // Label band: one rectangle per run.
        let mut i = a;
        while i < z {
            let mut j = i;
            while j + 1 < z && labels.labels[j + 1] == labels.labels[i] {
                j += 1;
            }
            let x0 = px(t[i]);
            let x1 = if j + 1 < t.len() {
                px(t[j + 1])
            } else {
                px(t[j]) + 0.64
            };
            let _ = writeln!(
                w,
                r#"<rect x="{x0:.1}" y="{band_y}" width="{:.1}" height="18" fill="{}"/>"#,
                (x1 - x0).max(0.5),
                colour(labels.labels[i])
            );
            i = j + 1;
        }
        let _ = writeln!(
            w,
            r##"<rect x="{LEFT}" y="{dist_y}" width="{}" height="{dist_h}" fill="none" stroke="#999"/>"##,
            STRIP_S * PX_PER_S
        );
        let _ = writeln!(
            w,
            r##"<rect x="{LEFT}" y="{bear_y}" width="{}" height="{bear_h}" fill="none" stroke="#999"/>"##,
            STRIP_S * PX_PER_S
        );
        let _ = writeln!(
            w,
            r#"<text x="5" y="{}">dist</text><text x="5" y="{}">bearing</text>"#,
            dist_y + 40.0,
            bear_y + 28.0
        );
        for m in 1..(dmax as usize) {
            let yy = dist_y + dist_h * (1.0 - m as f64 / dmax);
            let _ = writeln!(
                w,
                r##"<line x1="{LEFT}" x2="{}" y1="{yy:.1}" y2="{yy:.1}" stroke="#eee"/><text x="{}" y="{:.1}" font-size="8">{m}</text>"##,
                LEFT + STRIP_S * PX_PER_S,
                LEFT - 10.0,
                yy + 3.0
            );
        }
        // Distance polyline, broken where the target is lost or changes.
        let mut path = String::new();
        let mut bearing = String::new();
        for i in a..z {
            let present = id[i].is_finite() && id[i] != 0.0 && dist[i].is_finite();
            if !present {
                continue;
            }
            let cont = i > a && id[i - 1] == id[i];
            let xx = px(t[i]);
            let yy = dist_y + dist_h * (1.0 - (dist[i] / dmax).clamp(0.0, 1.0));
            let _ = write!(path, "{}{xx:.1},{yy:.1} ", if cont { "L" } else { "M" });
            let b = y[i].atan2(x[i]);
            let by = bear_y + bear_h * (0.5 - b / (2.0 * std::f64::consts::PI));
            let _ = write!(bearing, "M{xx:.1},{by:.1}h1 ");
        }
        let _ = writeln!(
            w,
            r##"<path d="{path}" fill="none" stroke="#1d3557" stroke-width="1.2"/>"##
        );
        let _ = writeln!(
            w,
            r##"<path d="{bearing}" fill="none" stroke="#457b9d" stroke-width="2"/>"##
        );
        for &tt in touches_nanos.iter().filter(|&&tt| tt >= s0 && tt < s1) {
            let xx = px(tt);
            let _ = writeln!(
                w,
                r##"<line x1="{xx:.1}" x2="{xx:.1}" y1="{dist_y}" y2="{}" stroke="#e63946"/>"##,
                dist_y + 8.0
            );
        }
        for n in notes
            .iter()
            .filter(|n| n.time_nanos >= s0 && n.time_nanos < s1)
        {
            let xx = px(n.time_nanos);
            let _ = writeln!(
                w,
                r##"<line x1="{xx:.1}" x2="{xx:.1}" y1="{band_y}" y2="{}" stroke="#333" stroke-dasharray="3,2"/><text x="{:.1}" y="{}" font-size="9">{}</text>"##,
                bear_y + bear_h,
                xx + 2.0,
                bear_y + bear_h + 11.0,
                esc(&note_text(n))
            );
        }
    }
    s.push_str("</svg>\n");
    Ok(s)
}

/// Renders SVG text to a PNG file, atomically, with the font compiled into engage (the
/// same pictures on a machine without fonts).
pub fn write_png(svg: &str, path: &Path) -> Result<(), LabelError> {
    let png = crate::report::svg_to_png(svg).map_err(|e| LabelError::Review {
        path: path.to_path_buf(),
        detail: e.to_string(),
    })?;
    crate::fsio::write_bytes_atomic(path, &png).map_err(|e| LabelError::Io {
        path: path.to_path_buf(),
        source: e,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn session_time_reads_as_minutes_and_seconds() {
        assert_eq!(mmss(0), "00:00.0");
        assert_eq!(mmss(83_300_000_000), "01:23.3");
        assert_eq!(mmss(600_000_000_000), "10:00.0");
        assert_eq!(mmss(-1_500_000_000), "-00:01.5");
    }

    #[test]
    fn png_renders_text_without_system_fonts() {
        let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="60" height="20"><text x="2" y="15" font-size="14">01:23</text></svg>"#;
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.png");
        write_png(svg, &p).unwrap();
        let img = image::open(&p).unwrap().to_luma8();
        let dark = img.pixels().filter(|p| p.0[0] < 128).count();
        assert!(dark > 20, "the text is drawn: {dark} dark pixels");
    }
}
