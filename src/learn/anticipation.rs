//! Anticipation of interactions from frame predictions: for each interaction (the first
//! `interact` frame right after a `will_interact` run, i.e. the first touch), how many
//! seconds before that touch `will_interact` is first detected (k consecutive predicted
//! frames inside the run), and how many false alarms (k consecutive `will_interact`
//! predictions inside true `someone_around` time) there are per hour of `someone_around`.

use serde::{Deserialize, Serialize};

/// Which classes play which part, and the detection rule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AnticipationParams {
    /// Consecutive predicted frames that make a detection; default 3.
    pub k: usize,
}

impl Default for AnticipationParams {
    fn default() -> Self {
        Self { k: 3 }
    }
}

/// One interaction's anticipation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Interaction {
    pub session: String,
    pub first_touch_nanos: i64,
    /// Start of the true `will_interact` run before the touch.
    pub approach_start_nanos: i64,
    /// Seconds from detection to first touch; `None` when not detected before the touch.
    pub lead_s: Option<f64>,
}

/// All interactions and the false-alarm rate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AnticipationReport {
    pub k: usize,
    pub interactions: Vec<Interaction>,
    pub detected: usize,
    pub mean_lead_s: Option<f64>,
    pub median_lead_s: Option<f64>,
    pub false_alarms: usize,
    pub someone_around_hours: f64,
    pub false_alarms_per_hour: Option<f64>,
}

/// Class indices of the three classes the figure uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Roles {
    pub will_interact: usize,
    pub interact: usize,
    pub someone_around: usize,
}

/// Computes the figure. Rows may come in any order; they are sorted by (session, time).
/// `pred[i] = None` (a row in no test fold) breaks consecutive runs. The duration of a
/// `someone_around` frame is the median spacing of frames within sessions.
pub fn anticipation(
    times_nanos: &[i64],
    sessions: &[String],
    truth: &[usize],
    pred: &[Option<usize>],
    roles: Roles,
    p: &AnticipationParams,
) -> AnticipationReport {
    let k = p.k.max(1);
    let mut order: Vec<usize> = (0..truth.len()).collect();
    order.sort_by(|&a, &b| {
        sessions[a]
            .cmp(&sessions[b])
            .then(times_nanos[a].cmp(&times_nanos[b]))
    });
    let mut gaps: Vec<i64> = order
        .windows(2)
        .filter(|w| sessions[w[0]] == sessions[w[1]])
        .map(|w| times_nanos[w[1]] - times_nanos[w[0]])
        .filter(|&g| g > 0)
        .collect();
    gaps.sort_unstable();
    let frame_s = gaps.get(gaps.len() / 2).map_or(0.0, |&g| g as f64 / 1e9);
    let mut interactions = Vec::new();
    let mut false_alarms = 0;
    let mut around_frames = 0usize;
    let mut s = 0;
    while s < order.len() {
        let mut e = s;
        while e < order.len() && sessions[order[e]] == sessions[order[s]] {
            e += 1;
        }
        let rows = &order[s..e];
        // Runs of true labels within the session.
        let mut a = 0;
        while a < rows.len() {
            let c = truth[rows[a]];
            let mut b = a;
            while b < rows.len() && truth[rows[b]] == c {
                b += 1;
            }
            let run = &rows[a..b];
            if c == roles.will_interact && b < rows.len() && truth[rows[b]] == roles.interact {
                let touch = times_nanos[rows[b]];
                let lead_s = first_detection(run, pred, roles.will_interact, k)
                    .map(|i| (touch - times_nanos[i]) as f64 / 1e9);
                interactions.push(Interaction {
                    session: sessions[rows[b]].clone(),
                    first_touch_nanos: touch,
                    approach_start_nanos: times_nanos[run[0]],
                    lead_s,
                });
            }
            if c == roles.someone_around {
                around_frames += run.len();
                false_alarms += count_alarms(run, pred, roles.will_interact, k);
            }
            a = b;
        }
        s = e;
    }
    let mut leads: Vec<f64> = interactions.iter().filter_map(|i| i.lead_s).collect();
    leads.sort_by(f64::total_cmp);
    let median = if leads.is_empty() {
        None
    } else if leads.len() % 2 == 1 {
        Some(leads[leads.len() / 2])
    } else {
        Some((leads[leads.len() / 2 - 1] + leads[leads.len() / 2]) / 2.0)
    };
    let hours = around_frames as f64 * frame_s / 3600.0;
    AnticipationReport {
        k,
        detected: leads.len(),
        mean_lead_s: (!leads.is_empty()).then(|| leads.iter().sum::<f64>() / leads.len() as f64),
        median_lead_s: median,
        interactions,
        false_alarms,
        someone_around_hours: hours,
        false_alarms_per_hour: (hours > 0.0).then(|| false_alarms as f64 / hours),
    }
}

/// The row completing the first k consecutive predictions of `class`.
fn first_detection(run: &[usize], pred: &[Option<usize>], class: usize, k: usize) -> Option<usize> {
    let mut streak = 0;
    for &i in run {
        streak = if pred[i] == Some(class) {
            streak + 1
        } else {
            0
        };
        if streak == k {
            return Some(i);
        }
    }
    None
}

/// Maximal streaks of at least k predictions of `class`, each counted once.
fn count_alarms(run: &[usize], pred: &[Option<usize>], class: usize, k: usize) -> usize {
    let (mut streak, mut n) = (0, 0);
    for &i in run {
        streak = if pred[i] == Some(class) {
            streak + 1
        } else {
            0
        };
        if streak == k {
            n += 1;
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_sessions() {
        // Classes: 0 will_interact, 1 interact, 2 someone_around. 80 ms frames.
        // Session a: around x4, will x5, interact x2. Predictions: will at will-frames 2,3,4
        // (0-based in the run) -> k = 2 detection at run frame 3, i.e. frame 7; touch at
        // frame 9 -> lead 2 x 80 ms = 0.16 s. Around frames predict will at 0,1 -> 1 alarm.
        // Session b: around x6 with will predicted at 1,2,3 and 5 -> 1 alarm (5 is alone);
        // will x3 never predicted, then interact -> missed.
        let roles = Roles {
            will_interact: 0,
            interact: 1,
            someone_around: 2,
        };
        let truth_a = [2, 2, 2, 2, 0, 0, 0, 0, 0, 1, 1];
        let pred_a = [0, 0, 2, 2, 2, 2, 0, 0, 0, 1, 1];
        let truth_b = [2, 2, 2, 2, 2, 2, 0, 0, 0, 1];
        let pred_b = [2, 0, 0, 0, 2, 0, 2, 2, 2, 1];
        let mut times = Vec::new();
        let mut sess = Vec::new();
        let mut truth = Vec::new();
        let mut pred = Vec::new();
        // Session b first and reversed, to check the sorting.
        for i in (0..truth_b.len()).rev() {
            times.push(1_000 + i as i64 * 80_000_000);
            sess.push("b".to_string());
            truth.push(truth_b[i]);
            pred.push(Some(pred_b[i]));
        }
        for i in 0..truth_a.len() {
            times.push(i as i64 * 80_000_000);
            sess.push("a".to_string());
            truth.push(truth_a[i]);
            pred.push(Some(pred_a[i]));
        }
        let r = anticipation(
            &times,
            &sess,
            &truth,
            &pred,
            roles,
            &AnticipationParams { k: 2 },
        );
        assert_eq!(r.interactions.len(), 2);
        assert_eq!(r.interactions[0].session, "a");
        assert!((r.interactions[0].lead_s.unwrap() - 0.16).abs() < 1e-9);
        assert_eq!(r.interactions[0].first_touch_nanos, 9 * 80_000_000);
        assert_eq!(r.interactions[1].lead_s, None);
        assert_eq!(r.detected, 1);
        assert_eq!(r.false_alarms, 2);
        // 10 someone_around frames x 0.08 s = 0.8 s = 1/4500 h -> 9000 alarms per hour.
        assert!((r.someone_around_hours - 0.8 / 3600.0).abs() < 1e-12);
        assert!((r.false_alarms_per_hour.unwrap() - 9000.0).abs() < 1e-6);
        // k = 3: session a detection at frame 8 -> 0.08 s; session b alarm kept (3 in a row).
        let r = anticipation(
            &times,
            &sess,
            &truth,
            &pred,
            roles,
            &AnticipationParams { k: 3 },
        );
        assert!((r.interactions[0].lead_s.unwrap() - 0.08).abs() < 1e-9);
        assert_eq!(r.false_alarms, 1);
        // A row in no fold breaks a streak.
        pred[truth_b.len() + 6] = None; // session a, frame 6: the streak restarts at 7
        let r = anticipation(
            &times,
            &sess,
            &truth,
            &pred,
            roles,
            &AnticipationParams { k: 2 },
        );
        assert!((r.interactions[0].lead_s.unwrap() - 0.08).abs() < 1e-9);
    }
}
