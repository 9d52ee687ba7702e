//! Touch episodes: the tablet touches of a session grouped into interactions. Touches
//! closer together than `episode_gap_s` belong to one episode; an episode runs from its
//! first to its last touch.

use serde::Serialize;

use super::params::{nanos, LabelParams};

/// One interaction as the tablet saw it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct TouchEpisode {
    pub first_touch_nanos: i64,
    pub last_touch_nanos: i64,
    pub touches: usize,
}

/// Groups touches (any order) into episodes, in time order. Groups with fewer than
/// `min_touches` touches are dropped and returned apart, in time order.
pub fn touch_episodes(
    touches_nanos: &[i64],
    params: &LabelParams,
) -> (Vec<TouchEpisode>, Vec<TouchEpisode>) {
    let mut t = touches_nanos.to_vec();
    t.sort_unstable();
    let gap = nanos(params.episode_gap_s);
    let mut groups: Vec<TouchEpisode> = Vec::new();
    for &x in &t {
        match groups.last_mut() {
            Some(g) if x - g.last_touch_nanos < gap => {
                g.last_touch_nanos = x;
                g.touches += 1;
            }
            _ => groups.push(TouchEpisode {
                first_touch_nanos: x,
                last_touch_nanos: x,
                touches: 1,
            }),
        }
    }
    groups
        .into_iter()
        .partition(|g| g.touches >= params.min_touches)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn touches_split_on_the_gap() {
        let s = 1_000_000_000;
        let p = LabelParams {
            episode_gap_s: 10.0,
            min_touches: 2,
            ..LabelParams::default()
        };
        // 0..5 s, then 14.9 s (gap 9.9 s, same episode), then 30 s alone, then 50, 51.
        let touches = [51 * s, 0, s, 2 * s, 5 * s, 14_900_000_000, 30 * s, 50 * s];
        let (eps, dropped) = touch_episodes(&touches, &p);
        assert_eq!(
            eps,
            vec![
                TouchEpisode {
                    first_touch_nanos: 0,
                    last_touch_nanos: 14_900_000_000,
                    touches: 5
                },
                TouchEpisode {
                    first_touch_nanos: 50 * s,
                    last_touch_nanos: 51 * s,
                    touches: 2
                },
            ]
        );
        assert_eq!(
            dropped,
            vec![TouchEpisode {
                first_touch_nanos: 30 * s,
                last_touch_nanos: 30 * s,
                touches: 1
            }]
        );
    }
}
