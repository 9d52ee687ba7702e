//! CARMEN log files, the text format of many public 2D-laser data sets (one message per line:
//! `NAME fields... ipc_timestamp ipc_hostname logger_timestamp`). engage reads the laser
//! messages `ROBOTLASER1`/`ROBOTLASER2` (configuration, ranges, laser and robot poses),
//! `RAWLASER1`..`RAWLASER4` (configuration and ranges) and the old `FLASER`/`RLASER`
//! (ranges over 180° from −90°, laser and odometry poses), plus `ODOM` for the robot's
//! odometry. Other messages (`PARAM`, `SYNC`, `TRUEPOS`, ...) and `#` comments are passed
//! over. Times are the sensor's `ipc_timestamp`, read exactly from its decimal digits.
//!
//! A log may carry several lasers; one message name is read (by default the first laser
//! message of the file). Its ranges become `sensor_msgs/LaserScan`s: a reading of 0 carries no
//! information and one at or beyond `maximum_range` means nothing in range, as the laser
//! extractor reads them. The laser's mount on the robot comes from the first message that
//! carries both poses (laser pose composed with the inverse of the robot pose).

use std::path::{Path, PathBuf};

use super::msgs::{Header, LaserScan, Odometry, Transform};
use super::Stamped;

/// Laser message names engage reads, in the order a default is chosen.
pub const LASER_MESSAGES: [&str; 8] = [
    "ROBOTLASER1",
    "ROBOTLASER2",
    "FLASER",
    "RLASER",
    "RAWLASER1",
    "RAWLASER2",
    "RAWLASER3",
    "RAWLASER4",
];

/// Why a CARMEN log could not be read.
#[derive(Debug, thiserror::Error)]
pub enum CarmenError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}:{line}: field {field} of {message}: {detail}")]
    Field {
        path: PathBuf,
        line: usize,
        field: usize,
        message: String,
        detail: String,
    },
    #[error("{path}: no laser message ({})", LASER_MESSAGES.join(", "))]
    NoLaser { path: PathBuf },
    #[error("{path}: no {message} message")]
    MissingMessage { path: PathBuf, message: String },
    #[error("{path}: {message} is not a laser message engage reads ({})", LASER_MESSAGES.join(", "))]
    UnknownLaser { path: PathBuf, message: String },
}

/// The scans of one laser of a log, the robot's odometry and the laser's mount.
#[derive(Debug, Clone, Default)]
pub struct CarmenLog {
    /// The laser message name read.
    pub laser: String,
    pub scans: Vec<Stamped<LaserScan>>,
    /// Robot poses: from the laser messages when they carry them, else from `ODOM`.
    pub odom: Vec<Stamped<Odometry>>,
    /// Pose of the laser on the robot, when a message gave both poses.
    pub mount: Option<Transform>,
    /// Lines of other laser messages left out.
    pub other_laser_lines: usize,
}

/// Whether `text` starts like a CARMEN log (its first message line names a CARMEN message).
pub fn looks_like_carmen(text: &[u8]) -> bool {
    let head = String::from_utf8_lossy(&text[..text.len().min(4096)]);
    head.lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .and_then(|l| l.split_whitespace().next())
        .is_some_and(|name| {
            LASER_MESSAGES.contains(&name)
                || [
                    "ODOM",
                    "PARAM",
                    "SYNC",
                    "TRUEPOS",
                    "NMEAGGA",
                    "ROBOTVELOCITY",
                ]
                .contains(&name)
        })
}

/// Reads the log at `path`; `laser` names the laser message to read (default: the first
/// laser message of the file).
pub fn read_carmen(path: &Path, laser: Option<&str>) -> Result<CarmenLog, CarmenError> {
    let text = std::fs::read_to_string(path).map_err(|source| CarmenError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_carmen(&text, path, laser)
}

/// Parses the text of a log (`path` names it in errors).
pub fn parse_carmen(
    text: &str,
    path: &Path,
    laser: Option<&str>,
) -> Result<CarmenLog, CarmenError> {
    if let Some(l) = laser {
        if !LASER_MESSAGES.contains(&l) {
            return Err(CarmenError::UnknownLaser {
                path: path.to_path_buf(),
                message: l.to_string(),
            });
        }
    }
    let chosen = match laser {
        Some(l) => l.to_string(),
        None => text
            .lines()
            .filter_map(|l| l.split_whitespace().next())
            .find(|n| LASER_MESSAGES.contains(n))
            .ok_or_else(|| CarmenError::NoLaser {
                path: path.to_path_buf(),
            })?
            .to_string(),
    };
    let mut log = CarmenLog {
        laser: chosen.clone(),
        ..Default::default()
    };
    let mut odom_lines = Vec::new();
    let mut scan_poses = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let tokens: Vec<&str> = line.split_whitespace().collect();
        let Some(&name) = tokens.first() else {
            continue;
        };
        if name.starts_with('#') {
            continue;
        }
        let f = Fields {
            tokens: &tokens,
            path,
            line: k + 1,
        };
        if name == chosen {
            let (scan, poses) = f.laser(name)?;
            if let Some((laser_pose, robot_pose)) = poses {
                if log.mount.is_none() {
                    log.mount = Some(relative(robot_pose, laser_pose));
                }
                scan_poses.push(odometry(scan.time_nanos, robot_pose));
            }
            if log
                .scans
                .last()
                .is_some_and(|s| s.time_nanos > scan.time_nanos)
            {
                return Err(f.err(
                    tokens.len() - 3,
                    "timestamp earlier than the previous scan's",
                ));
            }
            log.scans.push(scan);
        } else if LASER_MESSAGES.contains(&name) {
            log.other_laser_lines += 1;
        } else if name == "ODOM" {
            let t = f.time()?;
            let (x, y, th) = (f.num(1)?, f.num(2)?, f.num(3)?);
            odom_lines.push(odometry(t, (x, y, th)));
        }
    }
    if log.scans.is_empty() {
        return Err(CarmenError::MissingMessage {
            path: path.to_path_buf(),
            message: chosen,
        });
    }
    odom_lines.sort_by_key(|o: &Stamped<Odometry>| o.time_nanos);
    log.odom = if scan_poses.is_empty() {
        odom_lines
    } else {
        scan_poses
    };
    Ok(log)
}

/// `child` in the frame of `parent`, both planar poses in one world frame.
fn relative(parent: (f64, f64, f64), child: (f64, f64, f64)) -> Transform {
    let (dx, dy) = (child.0 - parent.0, child.1 - parent.1);
    let (c, s) = (parent.2.cos(), parent.2.sin());
    Transform::from_xyz_yaw([c * dx + s * dy, -s * dx + c * dy, 0.0], child.2 - parent.2)
}

fn odometry(time_nanos: i64, (x, y, theta): (f64, f64, f64)) -> Stamped<Odometry> {
    Stamped {
        time_nanos,
        msg: Odometry {
            header: Header::new(time_nanos, "odom"),
            child_frame_id: "base_link".into(),
            pose: Transform::from_xyz_yaw([x, y, 0.0], theta),
            twist: [0.0; 6],
        },
    }
}

/// Seconds written in decimal as exact nanoseconds.
fn seconds_to_nanos(s: &str) -> Option<i64> {
    let (neg, body) = match s.strip_prefix('-') {
        Some(b) => (true, b),
        None => (false, s),
    };
    let (int, frac) = body.split_once('.').unwrap_or((body, ""));
    if int.is_empty() && frac.is_empty()
        || !int.bytes().all(|b| b.is_ascii_digit())
        || !frac.bytes().all(|b| b.is_ascii_digit())
    {
        return None;
    }
    let secs: i64 = if int.is_empty() { 0 } else { int.parse().ok()? };
    let mut nanos = 0i64;
    for (i, b) in frac.bytes().take(9).enumerate() {
        nanos += (b - b'0') as i64 * 10i64.pow(8 - i as u32);
    }
    let t = secs.checked_mul(1_000_000_000)?.checked_add(nanos)?;
    Some(if neg { -t } else { t })
}

type Poses = Option<((f64, f64, f64), (f64, f64, f64))>;

/// The fields of one line, for reading with positions in errors.
struct Fields<'a> {
    tokens: &'a [&'a str],
    path: &'a Path,
    line: usize,
}

impl Fields<'_> {
    fn err(&self, field: usize, detail: impl Into<String>) -> CarmenError {
        CarmenError::Field {
            path: self.path.to_path_buf(),
            line: self.line,
            field,
            message: self.tokens[0].to_string(),
            detail: detail.into(),
        }
    }

    fn token(&self, i: usize) -> Result<&str, CarmenError> {
        self.tokens.get(i).copied().ok_or_else(|| {
            self.err(
                i,
                format!("missing (the line has {} fields)", self.tokens.len() - 1),
            )
        })
    }

    fn num(&self, i: usize) -> Result<f64, CarmenError> {
        let t = self.token(i)?;
        t.parse::<f64>()
            .map_err(|_| self.err(i, format!("{t:?} is not a number")))
    }

    fn count(&self, i: usize) -> Result<usize, CarmenError> {
        let t = self.token(i)?;
        let n = t
            .parse::<usize>()
            .map_err(|_| self.err(i, format!("{t:?} is not a count")))?;
        if n > 100_000 {
            return Err(self.err(i, format!("{n} readings is not a laser scan")));
        }
        Ok(n)
    }

    /// The `ipc_timestamp` (third field from the end).
    fn time(&self) -> Result<i64, CarmenError> {
        let n = self.tokens.len();
        if n < 4 {
            return Err(self.err(n, "missing ipc_timestamp ipc_hostname logger_timestamp"));
        }
        let t = self.tokens[n - 3];
        seconds_to_nanos(t).ok_or_else(|| self.err(n - 3, format!("{t:?} is not a timestamp")))
    }

    fn ranges(&self, first: usize, n: usize) -> Result<Vec<f32>, CarmenError> {
        (first..first + n)
            .map(|i| self.num(i).map(|r| r as f32))
            .collect()
    }

    /// A laser message: its scan and, when present, (laser pose, robot pose).
    fn laser(&self, name: &str) -> Result<(Stamped<LaserScan>, Poses), CarmenError> {
        let time_nanos = self.time()?;
        let (start, res, max_range, ranges, poses);
        if name == "FLASER" || name == "RLASER" {
            let n = self.count(1)?;
            ranges = self.ranges(2, n)?;
            let p = 2 + n;
            let v: Vec<f64> = (p..p + 6).map(|i| self.num(i)).collect::<Result<_, _>>()?;
            poses = Some(((v[0], v[1], v[2]), (v[3], v[4], v[5])));
            start = -std::f64::consts::FRAC_PI_2;
            res = std::f64::consts::PI / (n.max(2) - 1) as f64;
            max_range = f64::INFINITY;
        } else {
            start = self.num(2)?;
            res = self.num(4)?;
            max_range = self.num(5)?;
            let n = self.count(8)?;
            ranges = self.ranges(9, n)?;
            let rem = self.count(9 + n)?;
            let p = 10 + n + rem;
            poses = if name.starts_with("ROBOTLASER") {
                let v: Vec<f64> = (p..p + 6).map(|i| self.num(i)).collect::<Result<_, _>>()?;
                Some(((v[0], v[1], v[2]), (v[3], v[4], v[5])))
            } else {
                None
            };
            if !(res.is_finite() && res != 0.0) {
                return Err(self.err(4, format!("angular resolution {res}")));
            }
        }
        let scan = LaserScan {
            header: Header::new(time_nanos, "laser"),
            angle_min: start as f32,
            angle_max: (start + res * (ranges.len().max(1) - 1) as f64) as f32,
            angle_increment: res as f32,
            time_increment: 0.0,
            scan_time: 0.0,
            range_min: 0.0,
            range_max: max_range as f32,
            ranges,
            intensities: Vec::new(),
        };
        Ok((
            Stamped {
                time_nanos,
                msg: scan,
            },
            poses,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str, laser: Option<&str>) -> Result<CarmenLog, CarmenError> {
        parse_carmen(text, Path::new("t.log"), laser)
    }

    #[test]
    fn robotlaser_scans_poses_and_mount() {
        // 3 readings from -0.1 rad by 0.1 rad, max 8 m; laser 0.2 m ahead of a robot at
        // (1, 2) facing +y; a second laser line and an ODOM line that are not used.
        let text = "# a comment\n\
            PARAM robot_frontlaser_offset 0.2 nohost 0.0\n\
            ROBOTLASER1 0 -0.1 0.2 0.1 8.0 0.01 0 3 1.5 0 8.0 0 1.0 2.2 1.5707963267948966 1.0 2.0 1.5707963267948966 0 0 0 0 0 1288971230.123456 host 1288971230.2\n\
            RAWLASER2 0 -0.1 0.2 0.1 8.0 0.01 0 1 1.5 0 1288971230.2 host 1288971230.3\n\
            ODOM 5 5 0 0 0 0 1288971230.3 host 1288971230.4\n\
            ROBOTLASER1 0 -0.1 0.2 0.1 8.0 0.01 0 3 1.5 1.6 1.7 0 1.0 2.3 1.5707963267948966 1.0 2.1 1.5707963267948966 0 0 0 0 0 1288971230.223456 host 1288971230.3\n";
        let log = parse(text, None).unwrap();
        assert_eq!(log.laser, "ROBOTLASER1");
        assert_eq!(log.scans.len(), 2);
        assert_eq!(log.other_laser_lines, 1);
        let s = &log.scans[0];
        assert_eq!(s.time_nanos, 1_288_971_230_123_456_000);
        assert_eq!(s.msg.ranges, vec![1.5, 0.0, 8.0]);
        assert!((s.msg.angle_min + 0.1).abs() < 1e-7 && (s.msg.angle_max - 0.1).abs() < 1e-7);
        assert_eq!(s.msg.range_max, 8.0);
        let m = log.mount.unwrap();
        assert!((m.translation[0] - 0.2).abs() < 1e-9 && m.translation[1].abs() < 1e-9);
        assert!(m.yaw().abs() < 1e-12);
        // robot poses come from the scans, not from ODOM
        assert_eq!(log.odom.len(), 2);
        assert!((log.odom[1].msg.pose.translation[1] - 2.1).abs() < 1e-12);
    }

    #[test]
    fn flaser_spans_180_degrees_and_rawlaser_uses_odom() {
        let text = "FLASER 5 1 2 3 4 5 0.1 0 0 0 0 0 100.5 h 100.6\n";
        let log = parse(text, None).unwrap();
        let s = &log.scans[0].msg;
        assert!((s.angle_min as f64 + std::f64::consts::FRAC_PI_2).abs() < 1e-6);
        assert!((s.angle_max as f64 - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
        assert!((s.angle_increment as f64 - std::f64::consts::FRAC_PI_4).abs() < 1e-6);
        let m = log.mount.unwrap();
        assert!((m.translation[0] - 0.1).abs() < 1e-12);

        let text = "ODOM 0 0 0 0 0 0 1.0 h 1.0\n\
            RAWLASER1 0 -1.5 3.0 0.5 30 0.01 0 7 1 1 1 1 1 1 1 0 1.05 h 1.1\n\
            ODOM 1 0 0 0 0 0 2.0 h 2.0\n";
        let log = parse(text, None).unwrap();
        assert_eq!(log.laser, "RAWLASER1");
        assert!(log.mount.is_none());
        assert_eq!(log.odom.len(), 2);
        assert_eq!(log.scans[0].time_nanos, 1_050_000_000);
    }

    #[test]
    fn errors_name_line_field_and_message() {
        let text = "FLASER 3 1 2 x 0 0 0 0 0 0 1.0 h 1.0\n";
        let e = parse(text, None).unwrap_err().to_string();
        assert_eq!(e, "t.log:1: field 4 of FLASER: \"x\" is not a number");
        let text = "ODOM 0 0 0 0 0 0 1.0 h 1.0\nFLASER 3 1 2\n";
        let e = parse(text, None).unwrap_err().to_string();
        assert!(e.starts_with("t.log:2: field "), "{e}");
        let text = "FLASER 2 1 1 0 0 0 0 0 0 2.0 h 2\nFLASER 2 1 1 0 0 0 0 0 0 1.0 h 1\n";
        let e = parse(text, None).unwrap_err().to_string();
        assert!(e.contains("t.log:2") && e.contains("earlier"), "{e}");
        assert!(matches!(
            parse("ODOM 0 0 0 0 0 0 1.0 h 1.0\n", None),
            Err(CarmenError::NoLaser { .. })
        ));
        assert!(matches!(
            parse("FLASER 2 1 1 0 0 0 0 0 0 2.0 h 2\n", Some("RLASER")),
            Err(CarmenError::MissingMessage { .. })
        ));
        assert!(matches!(
            parse("FLASER 2 1 1 0 0 0 0 0 0 2.0 h 2\n", Some("SCAN")),
            Err(CarmenError::UnknownLaser { .. })
        ));
    }

    #[test]
    fn timestamps_are_exact_and_logs_are_recognised() {
        assert_eq!(
            seconds_to_nanos("1288971230.123456789"),
            Some(1_288_971_230_123_456_789)
        );
        assert_eq!(seconds_to_nanos("0.5"), Some(500_000_000));
        assert_eq!(seconds_to_nanos("-1.25"), Some(-1_250_000_000));
        assert_eq!(seconds_to_nanos("12"), Some(12_000_000_000));
        assert_eq!(seconds_to_nanos("1e9"), None);
        assert_eq!(seconds_to_nanos("."), None);
        assert!(looks_like_carmen(b"# log\n\nPARAM a 1 h 0\n"));
        assert!(looks_like_carmen(b"FLASER 1 2 0 0 0 0 0 0 1 h 1\n"));
        assert!(!looks_like_carmen(b"time_s,body,Head_x\n"));
        assert!(!looks_like_carmen(b"\x89MCAP0\r\n"));
    }
}
