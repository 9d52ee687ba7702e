//! Experimenter notes: the timestamped CSV described in `corpus-schema/notes.md`.
//!
//! Columns: `time_s,participant,event,arg,text`. `time_s` is seconds on the robot clock;
//! `event` is one of [`NoteEvent`]; `arg` is the door (A, B, C) for `enter`/`leave` and the
//! task for `task_asked`/`task_done`.

use std::fmt;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

/// A door of the room.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, PartialOrd, Ord)]
pub enum Door {
    A,
    B,
    C,
}

/// A task the experimenter (or the phone) asks a participant to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, PartialOrd, Ord)]
#[serde(rename_all = "snake_case")]
pub enum Task {
    Interact,
    Sink,
    Cross,
    Cards,
    Sit,
}

impl Task {
    pub fn as_str(self) -> &'static str {
        match self {
            Task::Interact => "interact",
            Task::Sink => "sink",
            Task::Cross => "cross",
            Task::Cards => "cards",
            Task::Sit => "sit",
        }
    }
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "interact" => Task::Interact,
            "sink" => Task::Sink,
            "cross" => Task::Cross,
            "cards" => Task::Cards,
            "sit" => Task::Sit,
            _ => return None,
        })
    }
}

/// What a note says happened.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum NoteEvent {
    SessionStart,
    SessionEnd,
    Enter(Door),
    Leave(Door),
    TaskAsked(Task),
    TaskDone(Task),
    /// Free text only.
    Comment,
}

impl NoteEvent {
    fn columns(self) -> (&'static str, String) {
        match self {
            NoteEvent::SessionStart => ("session_start", String::new()),
            NoteEvent::SessionEnd => ("session_end", String::new()),
            NoteEvent::Enter(d) => ("enter", format!("{d:?}")),
            NoteEvent::Leave(d) => ("leave", format!("{d:?}")),
            NoteEvent::TaskAsked(t) => ("task_asked", t.as_str().into()),
            NoteEvent::TaskDone(t) => ("task_done", t.as_str().into()),
            NoteEvent::Comment => ("comment", String::new()),
        }
    }
}

/// One row of the notes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Note {
    pub time_nanos: i64,
    /// Participant id, empty for session-wide notes.
    pub participant: String,
    pub event: NoteEvent,
    pub text: String,
}

/// A notes file that cannot be used, with the line it failed on (1-based, header = line 1).
#[derive(Debug, Clone, PartialEq)]
pub struct NotesError {
    pub path: PathBuf,
    pub line: usize,
    pub message: String,
}

impl fmt::Display for NotesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.path.display(), self.line, self.message)
    }
}

impl std::error::Error for NotesError {}

const HEADER: [&str; 5] = ["time_s", "participant", "event", "arg", "text"];

/// Writes notes as CSV text.
pub fn to_csv(notes: &[Note]) -> String {
    let mut w = csv::WriterBuilder::new().from_writer(Vec::new());
    w.write_record(HEADER).expect("in-memory write");
    for n in notes {
        let (event, arg) = n.event.columns();
        let t = format!("{:.3}", n.time_nanos as f64 / 1e9);
        w.write_record([t.as_str(), &n.participant, event, &arg, &n.text])
            .expect("in-memory write");
    }
    String::from_utf8(w.into_inner().expect("in-memory flush")).expect("utf-8 csv")
}

/// Parses notes CSV text. `source` names the file in errors. When `session` is given as
/// (start, end) robot-clock nanoseconds, a note outside it (with 1 s of slack) is an error.
pub fn parse_csv(
    text: &str,
    source: &Path,
    session: Option<(i64, i64)>,
) -> Result<Vec<Note>, NotesError> {
    let err = |line: usize, message: String| NotesError {
        path: source.to_path_buf(),
        line,
        message,
    };
    let mut r = csv::ReaderBuilder::new()
        .flexible(false)
        .from_reader(text.as_bytes());
    let header = r
        .headers()
        .map_err(|e| err(1, format!("unreadable header: {e}")))?
        .clone();
    let cols: Vec<&str> = header.iter().collect();
    if cols != HEADER {
        return Err(err(1, format!("header is {cols:?}, expected {HEADER:?}")));
    }
    let mut notes = Vec::new();
    for (i, rec) in r.records().enumerate() {
        let line = i + 2;
        let rec = rec.map_err(|e| err(line, format!("bad CSV row: {e}")))?;
        let time_s: f64 = rec[0]
            .trim()
            .parse()
            .map_err(|_| err(line, format!("time_s {:?} is not a number", &rec[0])))?;
        if !time_s.is_finite() {
            return Err(err(line, format!("time_s {:?} is not finite", &rec[0])));
        }
        let time_nanos = (time_s * 1e9).round() as i64;
        let arg = rec[3].trim();
        let door = || match arg {
            "A" => Ok(Door::A),
            "B" => Ok(Door::B),
            "C" => Ok(Door::C),
            _ => Err(err(line, format!("door {arg:?} is not A, B or C"))),
        };
        let task = || {
            Task::parse(arg).ok_or_else(|| {
                err(
                    line,
                    format!("task {arg:?} is not interact, sink, cross, cards or sit"),
                )
            })
        };
        let event = match rec[2].trim() {
            "session_start" => NoteEvent::SessionStart,
            "session_end" => NoteEvent::SessionEnd,
            "enter" => NoteEvent::Enter(door()?),
            "leave" => NoteEvent::Leave(door()?),
            "task_asked" => NoteEvent::TaskAsked(task()?),
            "task_done" => NoteEvent::TaskDone(task()?),
            "comment" => NoteEvent::Comment,
            other => {
                return Err(err(
                    line,
                    format!(
                        "unknown event {other:?} (expected session_start, session_end, enter, leave, task_asked, task_done, comment)"
                    ),
                ))
            }
        };
        if let Some((start, end)) = session {
            let slack = 1_000_000_000;
            if time_nanos < start - slack || time_nanos > end + slack {
                return Err(err(
                    line,
                    format!(
                        "time {time_s:.3} s is outside the session ({:.3} s to {:.3} s)",
                        start as f64 / 1e9,
                        end as f64 / 1e9
                    ),
                ));
            }
        }
        notes.push(Note {
            time_nanos,
            participant: rec[1].trim().to_string(),
            event,
            text: rec[4].to_string(),
        });
    }
    Ok(notes)
}

/// Reads a notes file from disk.
pub fn read_file(path: &Path, session: Option<(i64, i64)>) -> Result<Vec<Note>, NotesError> {
    let bytes = std::fs::read(path).map_err(|e| NotesError {
        path: path.to_path_buf(),
        line: 0,
        message: if path.is_dir() {
            "is a directory, not a notes file".into()
        } else {
            e.to_string()
        },
    })?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = good.iter().filter(|&&b| b == b'\n').count() + 1;
        NotesError {
            path: path.to_path_buf(),
            line,
            message: format!(
                "not UTF-8 text (byte {} of the file); save the notes as UTF-8",
                good.len()
            ),
        }
    })?;
    parse_csv(&text, path, session)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_utf8_notes_name_their_line_and_a_directory_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("s01.csv");
        std::fs::write(
            &p,
            b"time_s,participant,event,text\n10.0,,session_start,\n12.5,P01,enter_A,caf\xe9\n",
        )
        .unwrap();
        let e = read_file(&p, None).unwrap_err();
        assert_eq!(e.line, 3, "{e}");
        assert!(e.to_string().contains("UTF-8"), "{e}");
        let e = read_file(dir.path(), None).unwrap_err().to_string();
        assert!(e.contains("is a directory"), "{e}");
    }

    #[test]
    fn notes_round_trip_and_errors_name_the_line() {
        let notes = vec![
            Note {
                time_nanos: 10_000_000_000,
                participant: String::new(),
                event: NoteEvent::SessionStart,
                text: String::new(),
            },
            Note {
                time_nanos: 12_500_000_000,
                participant: "P03".into(),
                event: NoteEvent::Enter(Door::B),
                text: "by B, with coat".into(),
            },
            Note {
                time_nanos: 20_000_000_000,
                participant: "P03".into(),
                event: NoteEvent::TaskAsked(Task::Interact),
                text: String::new(),
            },
        ];
        let csv = to_csv(&notes);
        let back = parse_csv(
            &csv,
            Path::new("n.csv"),
            Some((10_000_000_000, 30_000_000_000)),
        )
        .unwrap();
        assert_eq!(back, notes);

        let bad = csv.replace("task_asked", "dance");
        let e = parse_csv(&bad, Path::new("n.csv"), None).unwrap_err();
        assert_eq!(e.line, 4);
        assert!(
            e.to_string().contains("n.csv:4: unknown event \"dance\""),
            "{e}"
        );

        let e = parse_csv(
            &csv,
            Path::new("n.csv"),
            Some((15_000_000_000, 30_000_000_000)),
        )
        .unwrap_err();
        assert_eq!(e.line, 2);
        assert!(e.message.contains("outside the session"));
    }
}
