//! Mutual information in bits between two discrete variables, from their joint counts.
//!
//! The arithmetic follows Peng's `compute_jointprob` / `compute_mutualinfo` step by step
//! (probabilities as count / n, marginals summed from those probabilities, the sum taken
//! over the second variable's states outside and the first's inside, natural logarithms
//! divided by ln 2 at the end), so scores and therefore ties come out bit for bit as his
//! program computes them.

use super::bitcount::{joint_counts, BitVar};

/// I(A; B) in bits from joint counts `counts[j * na + i]` (`A == i`, `B == j`) over `n` rows.
pub fn mi_from_counts(counts: &[u64], na: usize, nb: usize, n: usize) -> f64 {
    debug_assert_eq!(counts.len(), na * nb);
    let len = n as f64;
    let p: Vec<f64> = counts.iter().map(|&c| c as f64 / len).collect();
    let mut p1 = vec![0.0f64; na];
    let mut p2 = vec![0.0f64; nb];
    for i in 0..na {
        for j in 0..nb {
            p1[i] += p[j * na + i];
            p2[j] += p[j * na + i];
        }
    }
    let mut mi = 0.0f64;
    for j in 0..nb {
        for i in 0..na {
            let pab = p[j * na + i];
            if pab != 0.0 && p1[i] != 0.0 && p2[j] != 0.0 {
                mi += pab * (pab / p1[i] / p2[j]).ln();
            }
        }
    }
    mi / 2f64.ln()
}

/// I(A; B) in bits of two code vectors with `na` and `nb` states (codes `0..na`, `0..nb`).
pub fn mutual_info(a: &[u8], na: usize, b: &[u8], nb: usize) -> f64 {
    let va = BitVar::new(a.to_vec(), na);
    let vb = BitVar::new(b.to_vec(), nb);
    mi_bits(&va, &vb)
}

pub(crate) fn mi_bits(a: &BitVar, b: &BitVar) -> f64 {
    mi_from_counts(&joint_counts(a, b), a.states, b.states, a.codes.len())
}

/// Entropy in bits of a code vector with `n` states (I(A; A)).
pub fn entropy(a: &[u8], n: usize) -> f64 {
    mutual_info(a, n, a, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_values() {
        // Identical fair bits: 1 bit.
        let a = [0u8, 1, 0, 1];
        assert!((mutual_info(&a, 2, &a, 2) - 1.0).abs() < 1e-15);
        // Independent: p(a,b) = p(a)p(b) in every cell → 0.
        let x = [0u8, 0, 1, 1];
        let y = [0u8, 1, 0, 1];
        assert_eq!(mutual_info(&x, 2, &y, 2), 0.0);
        // Uniform over 4 states, identical: 2 bits.
        let u = [0u8, 1, 2, 3];
        assert!((entropy(&u, 4) - 2.0).abs() < 1e-15);
        // a = (0,0,1,1), b = (0,0,0,1): cells (0,0)=1/2, (1,0)=1/4, (1,1)=1/4;
        // p(a) = (1/2, 1/2), p(b) = (3/4, 1/4).
        // I = 1/2 log2(1/2 / (1/2·3/4)) + 1/4 log2(1/4 / (1/2·3/4)) + 1/4 log2(1/4 / (1/2·1/4))
        //   = 1/2 log2(4/3) + 1/4 log2(2/3) + 1/4 log2(2) = 0.311278...
        let b = [0u8, 0, 0, 1];
        let want = 0.5 * (4.0f64 / 3.0).log2() + 0.25 * (2.0f64 / 3.0).log2() + 0.25;
        assert!((mutual_info(&x, 2, &b, 2) - want).abs() < 1e-15);
        assert!((want - 0.311_278_124_459_132_8).abs() < 1e-15);
        // A state with no rows changes nothing.
        assert_eq!(mutual_info(&x, 3, &b, 2), mutual_info(&x, 2, &b, 2));
        // A constant variable carries no information.
        assert_eq!(mutual_info(&[0u8; 4], 1, &b, 2), 0.0);
    }
}
