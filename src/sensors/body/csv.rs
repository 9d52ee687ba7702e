//! Reads Kinect v1 skeletons from a CSV file (one row per body per frame) into the
//! `Skeletons` frames the body extractor takes, so that skeletons recorded by other tools
//! get the same features as an engage recording's. Format: `corpus-schema/body.md`.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use crate::recording::msgs::{
    body_state, joint_state, Body, Header, Joint, Skeletons, KINECT_JOINTS, KINECT_JOINT_NAMES,
};
use crate::recording::Stamped;

/// Why a skeleton CSV file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum SkeletonCsvError {
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{}: no header line", path.display())]
    NoHeader { path: PathBuf },
    #[error("{}: missing column `{column}` (the header has {found} columns; joint names are Kinect SDK ones, e.g. HipCenter_x)", path.display())]
    MissingColumn {
        path: PathBuf,
        column: String,
        found: usize,
    },
    #[error("{}: column `{column}` appears twice (columns {first} and {second})", path.display())]
    DuplicateColumn {
        path: PathBuf,
        column: String,
        first: usize,
        second: usize,
    },
    #[error("{}: line {line}, column {index} (`{column}`): `{value}` is not {expected}", path.display())]
    BadValue {
        path: PathBuf,
        line: u64,
        index: usize,
        column: String,
        value: String,
        expected: &'static str,
    },
    #[error("{}: line {line}: body {body} already appears at time_s {time_s} on line {first_line}", path.display())]
    DuplicateBody {
        path: PathBuf,
        line: u64,
        body: u32,
        time_s: String,
        first_line: u64,
    },
    #[error("{}: line {line}: {detail}", path.display())]
    Malformed {
        path: PathBuf,
        line: u64,
        detail: String,
    },
}

/// Column indices of one joint.
struct JointColumns {
    xyz: [usize; 3],
    state: Option<usize>,
}

/// Where each needed column is in the header.
struct Layout {
    time: usize,
    body: usize,
    joints: Vec<JointColumns>,
}

fn norm(name: &str) -> String {
    name.trim()
        .trim_start_matches('\u{feff}')
        .to_ascii_lowercase()
}

impl Layout {
    fn from_header(path: &Path, header: &csv::StringRecord) -> Result<Self, SkeletonCsvError> {
        let mut index: HashMap<String, usize> = HashMap::new();
        for (i, name) in header.iter().enumerate() {
            if let Some(first) = index.insert(norm(name), i) {
                return Err(SkeletonCsvError::DuplicateColumn {
                    path: path.to_path_buf(),
                    column: name.trim().to_string(),
                    first: first + 1,
                    second: i + 1,
                });
            }
        }
        let need = |column: String| {
            index
                .get(&norm(&column))
                .copied()
                .ok_or_else(|| SkeletonCsvError::MissingColumn {
                    path: path.to_path_buf(),
                    column,
                    found: header.len(),
                })
        };
        let time = need("time_s".into())?;
        let body = need("body".into())?;
        let mut joints = Vec::with_capacity(KINECT_JOINTS);
        for name in KINECT_JOINT_NAMES {
            let xyz = [
                need(format!("{name}_x"))?,
                need(format!("{name}_y"))?,
                need(format!("{name}_z"))?,
            ];
            let state = index.get(&norm(&format!("{name}_state"))).copied();
            joints.push(JointColumns { xyz, state });
        }
        Ok(Self { time, body, joints })
    }
}

/// The field separator: `,` unless the header line has more `;` or tabs.
fn sniff_delimiter(text: &str) -> u8 {
    let header = text
        .lines()
        .find(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .unwrap_or("");
    let count = |c: char| header.matches(c).count();
    let (commas, semis, tabs) = (count(','), count(';'), count('\t'));
    if tabs > commas && tabs >= semis {
        b'\t'
    } else if semis > commas {
        b';'
    } else {
        b','
    }
}

/// Reads a skeleton CSV file (see [`parse_skeleton_csv`]).
pub fn read_skeleton_csv(path: &Path) -> Result<Vec<Stamped<Skeletons>>, SkeletonCsvError> {
    let text = std::fs::read_to_string(path).map_err(|source| SkeletonCsvError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_skeleton_csv(path, &text)
}

/// Parses skeleton CSV text (`path` only names it in errors) into one `Skeletons` frame per
/// distinct `time_s`, in time order, each body TRACKED, in file order within a frame; times
/// become nanoseconds, rounded. Columns are found by name (any order, any case; extra
/// columns ignored); `<Joint>_state` is optional (absent or empty: TRACKED). An empty
/// coordinate is 0 for a NOT_TRACKED joint and NaN otherwise (the extractor then skips the
/// body, as it does any non-finite joint).
pub fn parse_skeleton_csv(
    path: &Path,
    text: &str,
) -> Result<Vec<Stamped<Skeletons>>, SkeletonCsvError> {
    let mut reader = csv::ReaderBuilder::new()
        .delimiter(sniff_delimiter(text))
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .has_headers(true)
        .from_reader(text.as_bytes());
    let malformed = |e: csv::Error| SkeletonCsvError::Malformed {
        path: path.to_path_buf(),
        line: e.position().map_or(0, |p| p.line()),
        detail: match e.kind() {
            csv::ErrorKind::UnequalLengths {
                expected_len, len, ..
            } => format!("{len} fields where the header has {expected_len}"),
            _ => e.to_string(),
        },
    };
    let header = reader.headers().map_err(malformed)?.clone();
    if header.iter().all(|h| h.trim().is_empty()) {
        return Err(SkeletonCsvError::NoHeader {
            path: path.to_path_buf(),
        });
    }
    let layout = Layout::from_header(path, &header)?;
    // time -> (bodies, line of each body)
    let mut frames: BTreeMap<i64, (Vec<Body>, Vec<u64>)> = BTreeMap::new();
    for record in reader.records() {
        let record = record.map_err(malformed)?;
        let line = record.position().map_or(0, |p| p.line());
        let bad = |i: usize, expected: &'static str| SkeletonCsvError::BadValue {
            path: path.to_path_buf(),
            line,
            index: i + 1,
            column: header[i].trim().to_string(),
            value: record[i].to_string(),
            expected,
        };
        let time_s: f64 = record[layout.time]
            .parse()
            .ok()
            .filter(|t: &f64| t.is_finite() && t.abs() < 9.2e9)
            .ok_or_else(|| bad(layout.time, "a finite time in seconds"))?;
        let whole = |i: usize, max: f64, expected: &'static str| {
            record[i]
                .parse::<f64>()
                .ok()
                .filter(|v| v.fract() == 0.0 && (0.0..=max).contains(v))
                .ok_or_else(|| bad(i, expected))
        };
        let id = whole(
            layout.body,
            u32::MAX as f64,
            "a tracking id (0 ..= 4294967295)",
        )? as u32;
        let mut body = Body {
            tracking_id: id,
            tracking_state: body_state::TRACKED,
            ..Body::default()
        };
        for (j, cols) in layout.joints.iter().enumerate() {
            let state = match cols.state {
                Some(i) if !record[i].is_empty() => whole(
                    i,
                    2.0,
                    "a joint state (0 not tracked, 1 inferred, 2 tracked)",
                )? as u8,
                _ => joint_state::TRACKED,
            };
            let mut xyz = [0f32; 3];
            for (a, &i) in cols.xyz.iter().enumerate() {
                let cell = &record[i];
                xyz[a] = if cell.is_empty() {
                    if state == joint_state::NOT_TRACKED {
                        0.0
                    } else {
                        f32::NAN
                    }
                } else {
                    cell.parse::<f64>()
                        .map_err(|_| bad(i, "a number (metres)"))? as f32
                };
            }
            body.joints[j] = Joint {
                x: xyz[0],
                y: xyz[1],
                z: xyz[2],
                state,
            };
        }
        let time_nanos = (time_s * 1e9).round() as i64;
        let (bodies, lines) = frames.entry(time_nanos).or_default();
        if let Some(k) = bodies.iter().position(|b| b.tracking_id == id) {
            return Err(SkeletonCsvError::DuplicateBody {
                path: path.to_path_buf(),
                line,
                body: id,
                time_s: record[layout.time].to_string(),
                first_line: lines[k],
            });
        }
        bodies.push(body);
        lines.push(line);
    }
    Ok(frames
        .into_iter()
        .map(|(time_nanos, (bodies, _))| Stamped {
            time_nanos,
            msg: Skeletons {
                header: Header::new(time_nanos, crate::recording::topics::frame::KINECT),
                bodies,
            },
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A header and one row per `(time, id)` of a person at 2 m, optionally dropping or
    /// renaming a column.
    fn file(rows: &[(&str, &str)], edit: impl Fn(&mut Vec<(String, String)>)) -> String {
        let mut cols: Vec<(String, String)> =
            vec![("extra".into(), "x".into()), ("body".into(), String::new())];
        for (j, n) in KINECT_JOINT_NAMES.iter().enumerate() {
            let x = format!("{:.3}", j as f64 * 0.01);
            cols.push((format!("{n}_z"), "2.0".into()));
            cols.push((format!("{n}_x"), x));
            cols.push((format!("{n}_y"), "1.0".into()));
        }
        cols.push(("time_s".into(), String::new()));
        edit(&mut cols);
        let mut out = cols
            .iter()
            .map(|c| c.0.as_str())
            .collect::<Vec<_>>()
            .join(",");
        out.push('\n');
        for (t, id) in rows {
            let vals: Vec<String> = cols
                .iter()
                .map(|(n, v)| match n.as_str() {
                    "time_s" => t.to_string(),
                    "body" => id.to_string(),
                    _ => v.clone(),
                })
                .collect();
            out.push_str(&vals.join(","));
            out.push('\n');
        }
        out
    }

    fn parse(text: &str) -> Result<Vec<Stamped<Skeletons>>, SkeletonCsvError> {
        parse_skeleton_csv(Path::new("people.csv"), text)
    }

    #[test]
    fn rows_group_into_frames_in_time_order_whatever_the_column_order() {
        let text = file(&[("0.5", "3"), ("0.1", "3"), ("0.5", "4")], |_| {});
        let frames = parse(&text).unwrap();
        assert_eq!(frames.len(), 2);
        assert_eq!(frames[0].time_nanos, 100_000_000);
        assert_eq!(frames[1].time_nanos, 500_000_000);
        let ids: Vec<u32> = frames[1].msg.bodies.iter().map(|b| b.tracking_id).collect();
        assert_eq!(ids, [3, 4]);
        let b = &frames[0].msg.bodies[0];
        assert_eq!(b.tracking_state, body_state::TRACKED);
        // FootRight is joint 19: x = 0.19
        assert_eq!(
            b.joints[19],
            Joint {
                x: 0.19,
                y: 1.0,
                z: 2.0,
                state: joint_state::TRACKED
            }
        );
    }

    #[test]
    fn states_semicolons_case_and_empty_cells() {
        let text = file(&[("1", "2")], |c| {
            c.push(("HeAd_StAtE".into(), "1".into()));
            c.push(("KneeLeft_state".into(), "0".into()));
            c.push(("Spine_state".into(), String::new()));
            for (n, v) in c.iter_mut() {
                if n.starts_with("KneeLeft_") && !n.ends_with("state") {
                    v.clear();
                }
                if n == "ElbowLeft_y" {
                    *v = "NaN".into();
                }
            }
        })
        .replace(',', ";");
        let b = &parse(&text).unwrap()[0].msg.bodies[0];
        assert_eq!(b.joints[3].state, joint_state::INFERRED);
        assert_eq!(b.joints[1].state, joint_state::TRACKED);
        let knee = b.joints[13];
        assert_eq!((knee.x, knee.y, knee.z, knee.state), (0.0, 0.0, 0.0, 0));
        assert!(b.joints[5].y.is_nan());
        // the extractor counts such a body as a skip rather than failing
        assert!(crate::sensors::body::body_features(b).is_err());
    }

    #[test]
    fn errors_name_the_file_the_line_and_the_column() {
        let missing = file(&[("0", "1")], |c| c.retain(|(n, _)| n != "AnkleRight_y"));
        let e = parse(&missing).unwrap_err().to_string();
        assert!(
            e.starts_with("people.csv: missing column `AnkleRight_y`"),
            "{e}"
        );

        let no_time = file(&[("0", "1")], |c| c.retain(|(n, _)| n != "time_s"));
        let e = parse(&no_time).unwrap_err().to_string();
        assert!(e.contains("missing column `time_s`"), "{e}");

        // third line (header, a good row, then the bad one); Head_z is column 3 + 3·3 = 12
        let mut bad = file(&[("0", "1"), ("0.1", "1")], |_| {});
        let last = bad.trim_end().rfind('\n').unwrap();
        let row: Vec<String> = bad[last + 1..]
            .trim_end()
            .split(',')
            .map(String::from)
            .collect();
        let mut row2 = row.clone();
        row2[11] = "2.o".into();
        bad = format!("{}\n{}\n", &bad[..last], row2.join(","));
        let e = parse(&bad).unwrap_err().to_string();
        assert_eq!(
            e,
            "people.csv: line 3, column 12 (`Head_z`): `2.o` is not a number (metres)"
        );

        let state = file(&[("0", "1")], |c| c.push(("Head_state".into(), "3".into())));
        let e = parse(&state).unwrap_err().to_string();
        assert!(
            e.contains("line 2, column 64 (`Head_state`): `3` is not a joint state"),
            "{e}"
        );

        let id = file(&[("0", "-1")], |_| {});
        assert!(parse(&id)
            .unwrap_err()
            .to_string()
            .contains("`-1` is not a tracking id"));

        let twice = file(&[("0.2", "5"), ("0.2", "5")], |_| {});
        let e = parse(&twice).unwrap_err().to_string();
        assert_eq!(
            e,
            "people.csv: line 3: body 5 already appears at time_s 0.2 on line 2"
        );

        let short = format!("{}0,1,2\n", file(&[], |_| {}));
        let e = parse(&short).unwrap_err().to_string();
        assert!(
            e.contains("line 2: 3 fields where the header has 63"),
            "{e}"
        );

        let dup = file(&[], |c| c.push(("TIME_S".into(), "1".into())));
        let e = parse(&dup).unwrap_err().to_string();
        assert!(
            e.contains("column `TIME_S` appears twice (columns 63 and 64)"),
            "{e}"
        );

        let e = read_skeleton_csv(Path::new("/no/such/skeletons.csv")).unwrap_err();
        assert!(e.to_string().starts_with("/no/such/skeletons.csv: "), "{e}");
        assert!(matches!(parse(""), Err(SkeletonCsvError::NoHeader { .. })));
    }
}
