//! Discretisation for the mutual-information criteria, as Peng's `mrmr` program does it:
//! each feature is z-scored (sample standard deviation, n − 1) and mapped to −1 / 0 / +1 at
//! ±t standard deviations (`-t t`); or, for data that is already discrete, each value is
//! cut to an integer (truncation toward zero, like the program's `int()` cast). The codes
//! are then numbered densely in value order, so a feature becomes `u8` codes `0..states`.
//!
//! Peng's program keeps the table in single precision: values are read as `float`, the
//! z-scores are stored back as `float` and only the sums run in double. The threshold
//! path repeats those roundings so a value that sits on ±t·sd lands on the same side.
//!
//! A constant feature has standard deviation 0; its z-scores are 0/0, which compares
//! neither above t nor below −t, so it becomes one state (code 0) and has zero mutual
//! information with everything. That is Peng's behaviour and engage keeps it.

use super::SelectError;

/// Peng's three-level code of one continuous feature: −1 → 0, 0 → 1, +1 → 2 (before the
/// dense renumbering of [`dense_codes`]).
pub fn threshold_levels(col: &[f64], threshold: f64) -> Vec<i64> {
    let n = col.len();
    let x32: Vec<f32> = col.iter().map(|&x| x as f32).collect();
    let mut sum = 0.0f64;
    for &x in &x32 {
        sum += x as f64;
    }
    let mean = sum / n as f64;
    let mut ss = 0.0f64;
    for &x in &x32 {
        let d = x as f64 - mean;
        ss += d * d;
    }
    let sd = if n == 1 {
        0.0
    } else {
        (ss / (n as f64 - 1.0)).sqrt()
    };
    x32.iter()
        .map(|&x| {
            let z = ((x as f64 - mean) / sd) as f32 as f64;
            if z > threshold {
                1
            } else if z < -threshold {
                -1
            } else {
                0
            }
        })
        .collect()
}

/// Whether a column is already discrete: every value an integer and at most 256 distinct
/// values (what a discrete code can hold).
pub fn is_discrete(col: &[f64]) -> bool {
    let mut seen = std::collections::BTreeSet::new();
    for &x in col {
        if !x.is_finite() || x.fract() != 0.0 || x.abs() > 1e15 {
            return false;
        }
        seen.insert(x as i64);
        if seen.len() > 256 {
            return false;
        }
    }
    true
}

/// Integer levels of already-discrete data: each value truncated toward zero.
pub fn integer_levels(col: &[f64]) -> Vec<i64> {
    col.iter().map(|&x| x as f32 as i64).collect()
}

/// Numbers the distinct levels 0.. in increasing order. Errors past 256 distinct levels.
pub fn dense_codes(levels: &[i64], name: &str) -> Result<(Vec<u8>, usize), SelectError> {
    let too_many = |states| {
        Err(SelectError::TooManyStates {
            column: name.to_string(),
            states,
        })
    };
    let lo = levels.iter().copied().min().unwrap_or(0);
    let hi = levels.iter().copied().max().unwrap_or(0);
    if (hi as i128 - lo as i128) < 65_536 {
        // Narrow range (the usual case): mark the levels present, number them in order.
        let mut table = vec![u16::MAX; (hi - lo + 1) as usize];
        for &v in levels {
            table[(v - lo) as usize] = 0;
        }
        let mut states = 0usize;
        for t in table.iter_mut().filter(|t| **t == 0) {
            *t = states as u16;
            states += 1;
        }
        if states > 256 {
            return too_many(states);
        }
        return Ok((
            levels
                .iter()
                .map(|&v| table[(v - lo) as usize] as u8)
                .collect(),
            states,
        ));
    }
    let mut d: Vec<i64> = levels.to_vec();
    d.sort_unstable();
    d.dedup();
    if d.len() > 256 {
        return too_many(d.len());
    }
    Ok((
        levels
            .iter()
            .map(|v| d.binary_search(v).expect("level present") as u8)
            .collect(),
        d.len(),
    ))
}

/// A discretised feature: codes `0..states`, one per row.
#[derive(Debug, Clone, PartialEq)]
pub struct Discrete {
    pub codes: Vec<u8>,
    pub states: usize,
}

/// Discretises one feature: Peng's threshold when `threshold` is `Some(t)`, integer
/// truncation otherwise.
pub fn discretize(
    col: &[f64],
    threshold: Option<f64>,
    name: &str,
) -> Result<Discrete, SelectError> {
    if col.is_empty() {
        return Err(SelectError::NoRows);
    }
    let levels = match threshold {
        Some(t) => threshold_levels(col, t),
        None => integer_levels(col),
    };
    let (codes, states) = dense_codes(&levels, name)?;
    Ok(Discrete { codes, states })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn discrete_columns_are_integers_with_few_values() {
        assert!(is_discrete(&[-2.0, 0.0, 2.0, 0.0]));
        assert!(is_discrete(&[0.0, 1.0, 1.0]));
        assert!(!is_discrete(&[0.0, 0.5, 1.0]));
        assert!(!is_discrete(&[0.0, f64::NAN]));
        let many: Vec<f64> = (0..300).map(f64::from).collect();
        assert!(!is_discrete(&many), "300 distinct values do not fit a code");
    }

    #[test]
    fn threshold_at_one_sd() {
        // mean 0, sample sd sqrt(10/4) = 1.58; ±1 sd = ±1.58
        let x = [-2.0, -1.0, 0.0, 1.0, 2.0];
        assert_eq!(threshold_levels(&x, 1.0), vec![-1, 0, 0, 0, 1]);
        // t = 0 binarises around the mean; the mean itself stays 0
        assert_eq!(threshold_levels(&x, 0.0), vec![-1, -1, 0, 1, 1]);
        let d = discretize(&x, Some(1.0), "x").unwrap();
        assert_eq!(d.codes, vec![0, 1, 1, 1, 2]);
        assert_eq!(d.states, 3);
    }

    #[test]
    fn constant_feature_is_one_state() {
        let d = discretize(&[3.0; 6], Some(1.0), "c").unwrap();
        assert_eq!(d.states, 1);
        assert!(d.codes.iter().all(|&c| c == 0));
    }

    #[test]
    fn integers_truncate_and_number_densely() {
        let d = discretize(&[-1.7, 5.0, 5.9, 100.0, -1.0], None, "i").unwrap();
        // levels -1, 5, 5, 100, -1
        assert_eq!(d.codes, vec![0, 1, 1, 2, 0]);
        assert_eq!(d.states, 3);
        let many: Vec<f64> = (0..300).map(f64::from).collect();
        let e = discretize(&many, None, "wide").unwrap_err().to_string();
        assert!(e.contains("wide") && e.contains("300"), "{e}");
    }
}
