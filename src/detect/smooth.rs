//! Online smoothing of per-frame `will_interact` decisions into detections, using only the
//! frames seen so far: `k` consecutive frames (the anticipation figure's rule), `k` of the
//! last `n` frames, or a hysteresis state machine (on after `on` consecutive frames, off
//! after `off` consecutive other frames, as ROS4HRI's `hri_engagement` steps between states).

use serde::{Deserialize, Serialize};

/// How per-frame decisions become a detection.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Smoothing {
    /// Active while the last `k` frames all say `will_interact`.
    Consecutive { k: usize },
    /// Active while at least `k` of the last `n` frames say `will_interact`.
    KOfN { k: usize, n: usize },
    /// Becomes active after `on` consecutive `will_interact` frames, inactive again after
    /// `off` consecutive other frames.
    Hysteresis { on: usize, off: usize },
}

impl Default for Smoothing {
    fn default() -> Self {
        Smoothing::Consecutive { k: 5 }
    }
}

impl std::str::FromStr for Smoothing {
    type Err = String;
    /// `consecutive:K`, `k-of-n:K:N` or `hysteresis:ON:OFF`.
    fn from_str(s: &str) -> Result<Self, String> {
        let parts: Vec<&str> = s.split(':').collect();
        let num = |i: usize| -> Result<usize, String> {
            parts
                .get(i)
                .and_then(|p| p.parse().ok())
                .filter(|&v: &usize| v > 0)
                .ok_or_else(|| format!("{s:?}: expected a positive whole number in part {}", i + 1))
        };
        let sm = match (parts[0], parts.len()) {
            ("consecutive", 2) => Smoothing::Consecutive { k: num(1)? },
            ("k-of-n", 3) => Smoothing::KOfN {
                k: num(1)?,
                n: num(2)?,
            },
            ("hysteresis", 3) => Smoothing::Hysteresis {
                on: num(1)?,
                off: num(2)?,
            },
            _ => {
                return Err(format!(
                    "{s:?}: expected consecutive:K, k-of-n:K:N or hysteresis:ON:OFF"
                ))
            }
        };
        if let Smoothing::KOfN { k, n } = sm {
            if k > n {
                return Err(format!("{s:?}: k must not exceed n"));
            }
        }
        Ok(sm)
    }
}

/// The running state of a [`Smoothing`].
#[derive(Debug, Clone)]
pub struct Smoother {
    rule: Smoothing,
    /// Last frames' decisions (k-of-n), newest last.
    window: std::collections::VecDeque<bool>,
    streak_on: usize,
    streak_off: usize,
    active: bool,
}

/// What one frame did to the detection.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Step {
    pub active: bool,
    /// The detection started at this frame.
    pub onset: bool,
}

impl Smoother {
    pub fn new(rule: Smoothing) -> Self {
        Self {
            rule,
            window: Default::default(),
            streak_on: 0,
            streak_off: 0,
            active: false,
        }
    }

    /// Feeds one frame's decision (`true` = `will_interact`); `None` (no decision, a gap)
    /// breaks every run.
    pub fn step(&mut self, will: Option<bool>) -> Step {
        let w = will == Some(true);
        if w {
            self.streak_on += 1;
            self.streak_off = 0;
        } else {
            self.streak_on = 0;
            self.streak_off += 1;
        }
        let was = self.active;
        self.active = match self.rule {
            Smoothing::Consecutive { k } => self.streak_on >= k,
            Smoothing::KOfN { k, n } => {
                if will.is_none() {
                    self.window.clear();
                } else {
                    self.window.push_back(w);
                    if self.window.len() > n {
                        self.window.pop_front();
                    }
                }
                self.window.iter().filter(|&&b| b).count() >= k
            }
            Smoothing::Hysteresis { on, off } => {
                if was {
                    self.streak_off < off && will.is_some()
                } else {
                    self.streak_on >= on
                }
            }
        };
        Step {
            active: self.active,
            onset: self.active && !was,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(rule: Smoothing, seq: &str) -> String {
        let mut s = Smoother::new(rule);
        seq.chars()
            .map(|c| {
                let st = s.step(match c {
                    'w' => Some(true),
                    '.' => Some(false),
                    _ => None,
                });
                match (st.onset, st.active) {
                    (true, _) => 'O',
                    (false, true) => 'a',
                    _ => '-',
                }
            })
            .collect()
    }

    #[test]
    fn rules_by_hand() {
        let c3 = Smoothing::Consecutive { k: 3 };
        assert_eq!(run(c3, "ww.wwww.www"), "-----Oa---O");
        // a gap breaks the run
        assert_eq!(run(c3, "ww_ww.w"), "-------");
        let kn = Smoothing::KOfN { k: 2, n: 3 };
        assert_eq!(run(kn, "w.w..ww"), "--O---O");
        let hy = Smoothing::Hysteresis { on: 2, off: 2 };
        assert_eq!(run(hy, "ww.w..w"), "-Oaaa--");
        assert_eq!("k-of-n:2:3".parse::<Smoothing>().unwrap(), kn);
        assert_eq!(
            "consecutive:5".parse::<Smoothing>().unwrap(),
            Smoothing::default()
        );
        assert!("k-of-n:4:3".parse::<Smoothing>().is_err());
        assert!("hysteresis:0:2".parse::<Smoothing>().is_err());
        assert!("majority".parse::<Smoothing>().is_err());
    }
}
