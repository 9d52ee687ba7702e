//! What an extraction warns of, by stream and kind: messages an extractor could not use
//! (grouped by the reason's wording, numbers aside) and samples that arrived too late.

use crate::frames::SensorStream;

/// One kind of warning of one stream: how many, and the first one.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Warning {
    pub stream: String,
    /// The reason with its numbers replaced by `#` (`skipped: scan has # ranges`), or
    /// `late` for samples that arrived after a later one of their stream.
    pub kind: String,
    pub count: usize,
    /// The first message of this kind, with its recording time in seconds (none for `late`).
    pub first: Option<String>,
}

/// The kind of a skip reason: its wording, each run of digits (and decimal points) as `#`.
fn kind(reason: &str) -> String {
    let mut out = String::with_capacity(reason.len());
    let mut in_number = false;
    for c in reason.chars() {
        let digit = c.is_ascii_digit() || (in_number && c == '.');
        if digit && !in_number {
            out.push('#');
        } else if !digit {
            out.push(c);
        }
        in_number = digit;
    }
    out
}

/// The warnings of a run, stream by stream in their order, kinds in order of first
/// appearance; `late[i]` is the count of late samples of `streams[i]`.
pub fn warnings(streams: &[SensorStream], late: &[usize]) -> Vec<Warning> {
    let mut out = Vec::new();
    for (i, s) in streams.iter().enumerate() {
        let mut kinds: Vec<Warning> = Vec::new();
        for skip in &s.skipped {
            let k = kind(&skip.reason);
            match kinds.iter_mut().find(|w| w.kind == k) {
                Some(w) => w.count += 1,
                None => kinds.push(Warning {
                    stream: s.name.clone(),
                    kind: k,
                    count: 1,
                    first: Some(format!(
                        "at {:.3} s: {}",
                        skip.time_nanos as f64 / 1e9,
                        skip.reason
                    )),
                }),
            }
        }
        out.extend(kinds);
        if let Some(&n) = late.get(i).filter(|&&n| n > 0) {
            out.push(Warning {
                stream: s.name.clone(),
                kind: "late".into(),
                count: n,
                first: None,
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::Skip;

    #[test]
    fn skips_group_by_wording_with_the_first_as_example() {
        let skip = |t: i64, r: &str| Skip {
            time_nanos: t,
            reason: r.into(),
        };
        let laser = SensorStream {
            name: "laser".into(),
            skipped: vec![
                skip(1_500_000_000, "scan has 726 ranges, expected 683"),
                skip(2_000_000_000, "bad header"),
                skip(3_000_000_000, "scan has 700 ranges, expected 683"),
            ],
            ..SensorStream::default()
        };
        let face = SensorStream {
            name: "face".into(),
            ..SensorStream::default()
        };
        let w = warnings(&[laser, face], &[0, 4]);
        assert_eq!(w.len(), 3, "{w:?}");
        assert_eq!(w[0].kind, "scan has # ranges, expected #");
        assert_eq!(w[0].count, 2);
        assert_eq!(
            w[0].first.as_deref(),
            Some("at 1.500 s: scan has 726 ranges, expected 683")
        );
        assert_eq!((w[1].kind.as_str(), w[1].count), ("bad header", 1));
        assert_eq!(
            (w[2].stream.as_str(), w[2].kind.as_str(), w[2].count),
            ("face", "late", 4)
        );
        assert_eq!(kind("t 1.25 s late by 0.5"), "t # s late by #");
    }
}
