//! Joint counts of two small-alphabet variables by bit sets: each state but the last of a
//! variable is a bit set over the rows, a joint cell is the popcount of an AND, and the
//! last row and column of the table follow from the marginal counts. For three-state
//! features that is 4 AND-popcounts per 64 rows instead of 64 histogram increments.
//! Counts are exact integers, so the mutual information computed from them is the same
//! as from a plain histogram.

/// One variable as codes, per-state counts and per-state bit sets (all states but the last).
#[derive(Debug, Clone)]
pub(crate) struct BitVar {
    pub states: usize,
    pub counts: Vec<u64>,
    pub codes: Vec<u8>,
    bits: Vec<u64>,
    words: usize,
}

/// Above this many counted cells the plain histogram is used instead.
const MAX_BIT_CELLS: usize = 24;

impl BitVar {
    pub fn new(codes: Vec<u8>, states: usize) -> Self {
        let n = codes.len();
        let words = n.div_ceil(64);
        let mut counts = vec![0u64; states];
        for &c in &codes {
            counts[c as usize] += 1;
        }
        let nbits = if states <= 16 {
            states.saturating_sub(1)
        } else {
            0
        };
        let mut bits = vec![0u64; nbits * words];
        if nbits > 0 {
            for (r, &c) in codes.iter().enumerate() {
                let c = c as usize;
                if c < nbits {
                    bits[c * words + r / 64] |= 1u64 << (r % 64);
                }
            }
        }
        Self {
            states,
            counts,
            codes,
            bits,
            words,
        }
    }

    fn state_bits(&self, s: usize) -> &[u64] {
        &self.bits[s * self.words..(s + 1) * self.words]
    }

    fn has_bits(&self) -> bool {
        self.states <= 16
    }
}

/// Joint counts `out[j * a.states + i]` of rows with `a == i` and `b == j`.
pub(crate) fn joint_counts(a: &BitVar, b: &BitVar) -> Vec<u64> {
    let (na, nb) = (a.states, b.states);
    let mut out = vec![0u64; na * nb];
    let cells = (na - 1) * (nb - 1);
    if a.has_bits() && b.has_bits() && cells <= MAX_BIT_CELLS {
        let mut row_rest = a.counts.clone(); // a == i, b == last
        let mut col_rest = b.counts.clone(); // b == j, a == last
        let mut counted = 0u64;
        for j in 0..nb - 1 {
            for i in 0..na - 1 {
                let c = and_count(a.state_bits(i), b.state_bits(j));
                out[j * na + i] = c;
                row_rest[i] -= c;
                col_rest[j] -= c;
                counted += c;
            }
        }
        for i in 0..na - 1 {
            out[(nb - 1) * na + i] = row_rest[i];
        }
        for j in 0..nb - 1 {
            out[j * na + na - 1] = col_rest[j];
        }
        let n = a.codes.len() as u64;
        let rest_rows: u64 = row_rest[..na - 1].iter().sum();
        let rest_cols: u64 = col_rest[..nb - 1].iter().sum();
        out[nb * na - 1] = n - counted - rest_rows - rest_cols;
    } else {
        for (&x, &y) in a.codes.iter().zip(&b.codes) {
            out[y as usize * na + x as usize] += 1;
        }
    }
    out
}

fn and_count(a: &[u64], b: &[u64]) -> u64 {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("popcnt") {
            // SAFETY: the CPU was just checked to have the popcnt instruction.
            return unsafe { and_count_popcnt(a, b) };
        }
    }
    and_count_plain(a, b)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "popcnt")]
fn and_count_popcnt(a: &[u64], b: &[u64]) -> u64 {
    and_count_plain(a, b)
}

#[inline(always)]
fn and_count_plain(a: &[u64], b: &[u64]) -> u64 {
    let mut acc = [0u64; 4];
    let (ac, bc) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ar, br) = (ac.remainder(), bc.remainder());
    for (x, y) in ac.zip(bc) {
        for l in 0..4 {
            acc[l] += (x[l] & y[l]).count_ones() as u64;
        }
    }
    let mut s = acc.iter().sum::<u64>();
    for (x, y) in ar.iter().zip(br) {
        s += (x & y).count_ones() as u64;
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn bit_counts_equal_histogram_counts() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for &(na, nb, n) in &[
            (3usize, 3usize, 1000usize),
            (5, 3, 130),
            (2, 2, 64),
            (1, 3, 70),
            (20, 3, 300),
            (3, 40, 99),
        ] {
            let a: Vec<u8> = (0..n).map(|_| rng.gen_range(0..na) as u8).collect();
            let b: Vec<u8> = (0..n).map(|_| rng.gen_range(0..nb) as u8).collect();
            let mut want = vec![0u64; na * nb];
            for (&x, &y) in a.iter().zip(&b) {
                want[y as usize * na + x as usize] += 1;
            }
            let got = joint_counts(&BitVar::new(a, na), &BitVar::new(b, nb));
            assert_eq!(got, want, "{na}x{nb} n={n}");
        }
    }
}
