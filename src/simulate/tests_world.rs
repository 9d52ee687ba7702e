//! The world is the simulator's own: it reads nothing an extractor writes, and the
//! `realistic` profile's people and Kinect behave as `corpus-schema/simulation.md` says.

use std::path::Path;

use super::config::Profile;
use super::motion::{state, HEAD};
use super::plan::{plan, Activity, Attention, SEC};
use super::tests::experiments;
use super::world::{wrap, World};

/// The crate items the simulator may use, by module: the recording writer and message types
/// (the format it writes), the table writer, the atomic file helper, the frame period and
/// class names, the parameter error, and libjpeg's error message. Anything else (an extractor, the labeling, a
/// reader) is refused.
const ALLOWED: &[(&str, &[&str])] = &[
    (
        "recording",
        &[
            "msgs",
            "notes",
            "topics",
            "RecordingWriter",
            "RecordingError",
            "SessionInfo",
            "Topics",
            "WriterOptions",
        ],
    ),
    ("table", &["Column", "Table", "TableError"]),
    ("fsio", &["write_bytes_atomic"]),
    ("catalogue", &["FRAME_PERIOD_NANOS", "Label"]),
    ("config", &["ConfigError", "ParamError", "parse", "read"]),
    ("libjpeg", &["panic_message"]),
];

/// Text that would mean reading a recording, a feature table or an extractor's output.
const FORBIDDEN_TEXT: &[&str] = &[
    "engage::",
    "super::super",
    "RecordingReader",
    "read_parquet",
    "read_csv",
    "Table::read",
    "each_message",
    "join(\"frames\")",
    "join(\"streams\")",
    "corpus.parquet",
];

fn ident(s: &str) -> &str {
    let end = s
        .find(|c: char| !(c.is_alphanumeric() || c == '_'))
        .unwrap_or(s.len());
    &s[..end]
}

/// The (module, item) pairs of every `crate::` path on a line of code.
fn crate_paths(code: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (i, _) in code.match_indices("crate::") {
        let rest = &code[i + "crate::".len()..];
        let module = ident(rest);
        let after = rest[module.len()..].strip_prefix("::").unwrap_or("");
        if module == "simulate" {
            continue;
        }
        if let Some(group) = after.strip_prefix('{') {
            let inner = &group[..group.find('}').unwrap_or(group.len())];
            for item in inner.split(',') {
                out.push((module.to_string(), ident(item.trim()).to_string()));
            }
        } else {
            out.push((module.to_string(), ident(after).to_string()));
        }
    }
    out
}

fn simulator_sources() -> Vec<std::path::PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/simulate");
    let mut files = Vec::new();
    let mut dirs = vec![root];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                files.push(p);
            }
        }
    }
    files
}

#[test]
fn nothing_in_the_simulator_reads_what_the_extractors_write() {
    assert_eq!(
        crate_paths("use crate::recording::{notes, RecordingWriter}; crate::sensors::laser::x"),
        [
            ("recording".into(), "notes".into()),
            ("recording".into(), "RecordingWriter".into()),
            ("sensors".into(), "laser".into())
        ]
    );
    let files = simulator_sources();
    assert!(
        files.len() >= 17,
        "{} files under src/simulate",
        files.len()
    );
    let mut uses = 0;
    for f in &files {
        // the two test files name what they look for, and load the experiment configs
        let name = f.file_name().unwrap().to_string_lossy();
        if name == "tests.rs" || name == "tests_world.rs" {
            continue;
        }
        let text = std::fs::read_to_string(f).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for (module, item) in crate_paths(code) {
                let ok = ALLOWED
                    .iter()
                    .any(|(m, items)| *m == module && items.contains(&item.as_str()));
                assert!(
                    ok,
                    "{}:{}: the simulator uses crate::{module}::{item}: {line}",
                    f.display(),
                    n + 1
                );
                uses += 1;
            }
            for bad in FORBIDDEN_TEXT {
                assert!(
                    !code.contains(bad),
                    "{}:{}: the simulator uses `{bad}`: {line}",
                    f.display(),
                    n + 1
                );
            }
        }
    }
    // the scan saw the simulator's real imports (the writer, the message types, ...)
    assert!(uses >= 20, "{uses} crate paths");
}

#[test]
fn realistic_people_glance_watch_curve_hesitate_and_leave_before_the_last_touch() {
    let world = World::home();
    let mut cfg = experiments("paper.toml");
    assert_eq!(cfg.profile, Profile::Realistic);
    let real = plan(&cfg, &world).unwrap();
    cfg.profile = Profile::Clean;
    let clean = plan(&cfg, &world).unwrap();
    let segs = |p: &super::CorpusPlan| -> Vec<super::plan::Segment> {
        p.sessions
            .iter()
            .flat_map(|s| s.people.iter().flat_map(|q| q.segments.clone()))
            .collect()
    };
    let (sr, sc) = (segs(&real), segs(&clean));
    let is = |a: Attention| move |s: &&super::plan::Segment| s.att == a;
    assert_eq!(sc.iter().filter(is(Attention::Watch)).count(), 0);
    assert_eq!(sc.iter().filter(is(Attention::Glance)).count(), 0);
    // Onlookers stand in Hall's social zone (1.2-2.4 m, nearer only where the room's wall
    // cuts the spot), facing the robot, for 2-8 s.
    let watch: Vec<_> = sr.iter().filter(is(Attention::Watch)).collect();
    assert!(watch.len() >= 4, "{} onlookers", watch.len());
    for s in &watch {
        let Activity::Stand { pos, yaw } = s.act else {
            panic!("{s:?}")
        };
        let d = pos[0].hypot(pos[1]);
        assert!((0.9..=2.4).contains(&d), "{d}");
        assert!(wrap(yaw - (-pos[1]).atan2(-pos[0])).abs() < 1e-9);
        let dur = (s.t1 - s.t0) as f64 / SEC as f64;
        assert!((2.0..=8.0).contains(&dur), "{dur}");
    }
    assert!(sr.iter().filter(is(Attention::Glance)).count() >= 10);
    let (mut early, mut hesitant, mut curved, mut looked) = (0, 0, 0, 0);
    for s in &real.sessions {
        for p in &s.people {
            // A glancing walker within 3 m of the robot, with it ahead, looks at it.
            for g in p.segments.iter().filter(|g| g.att == Attention::Glance) {
                for t in (g.t0..g.t1).step_by((SEC / 5) as usize) {
                    let (Some(b), Some(b2)) = (state(p, &world, t), state(p, &world, t + SEC / 10))
                    else {
                        continue;
                    };
                    let h = (b2.pos[1] - b.pos[1]).atan2(b2.pos[0] - b.pos[0]);
                    let to = (-b.pos[1]).atan2(-b.pos[0]);
                    let moving = (b2.pos[0] - b.pos[0]).hypot(b2.pos[1] - b.pos[1]) > 0.08;
                    if moving && b.pos[0].hypot(b.pos[1]) < 2.9 && wrap(to - h).abs() < 1.0 {
                        assert!(wrap(b.yaw[HEAD] - to).abs() < 0.35, "{b:?}");
                        looked += 1;
                    }
                }
            }
        }
        for e in &s.episodes {
            let p = s.people.iter().find(|p| p.id == e.person).unwrap();
            let (a, b) = (
                state(p, &world, e.last_touch).unwrap(),
                state(p, &world, e.last_touch + SEC / 5).unwrap(),
            );
            early += ((a.pos[0] - b.pos[0]).hypot(a.pos[1] - b.pos[1]) > 0.01) as usize;
            let approach: Vec<_> = p
                .segments
                .iter()
                .filter(|g| g.t0 >= e.decide && g.t1 <= e.first_touch)
                .collect();
            // a stop facing the robot on the way (not the stand by the card table's chair)
            hesitant += approach.iter().any(|g| {
                g.att == Attention::Robot
                    && matches!(g.act, Activity::Stand { pos, .. } if pos[0].hypot(pos[1]) < 2.6)
            }) as usize;
            for g in &approach {
                if let Activity::Walk { path, .. } = &g.act {
                    let (u, v) = (path[0], *path.last().unwrap());
                    let len = (v[0] - u[0]).hypot(v[1] - u[1]).max(1e-9);
                    let off = path
                        .iter()
                        .map(|q| {
                            ((q[0] - u[0]) * (v[1] - u[1]) - (q[1] - u[1]) * (v[0] - u[0])).abs()
                                / len
                        })
                        .fold(0.0, f64::max);
                    curved += (g.att == Attention::Robot && off > 0.2) as usize;
                }
            }
        }
    }
    eprintln!(
        "glances {looked}, early {early}, hesitant {hesitant}, curved {curved}, onlookers {}",
        watch.len()
    );
    assert!(looked >= 10, "{looked} glances checked");
    // Of 29 games about half end while walking away (share 0.5), a third hesitate (0.3).
    assert!((6..=23).contains(&early), "{early} early leavers");
    assert!(
        (2..=18).contains(&hesitant),
        "{hesitant} hesitant approaches"
    );
    assert!(curved >= 5, "{curved} curved approach walks");
    // The clean world keeps its players still at the last touch.
    for s in &clean.sessions {
        for e in &s.episodes {
            let p = s.people.iter().find(|p| p.id == e.person).unwrap();
            let (a, b) = (
                state(p, &world, e.last_touch).unwrap(),
                state(p, &world, e.last_touch + SEC / 5).unwrap(),
            );
            assert_eq!(a.pos, b.pos);
        }
    }
}

#[test]
fn the_realistic_kinect_leaves_most_frames_of_the_ci_plan_without_a_skeleton() {
    // The paper: "more than 70 % of the frames have no information about a skeleton".
    let mut cfg = experiments("ci.toml");
    cfg.sensors.audio = false;
    cfg.sensors.rgb = false;
    let share = |profile: Profile| {
        let mut c = cfg.clone();
        c.profile = profile;
        let d = tempfile::tempdir().unwrap();
        let s = super::run(&c, None, d.path(), &|_, _| {}).unwrap();
        assert_eq!(s.frames, 7500);
        s.frames_with_skeleton as f64 / s.frames as f64
    };
    let (real, clean) = (share(Profile::Realistic), share(Profile::Clean));
    eprintln!("frames with a skeleton: realistic {real:.3}, clean {clean:.3}");
    assert!(real < 0.30, "realistic {real}");
    assert!(clean > real + 0.2, "clean {clean}, realistic {real}");
}
