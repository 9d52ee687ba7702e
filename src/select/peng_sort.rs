//! The order in which Peng's `mrmr` program lists features by relevance.
//!
//! The program stores −relevance as single-precision floats and sorts them with the
//! median-of-three quicksort of Numerical Recipes (`sort2`: insertion sort below 7
//! elements, partition around the median of the first, middle and last elements). That
//! sort is not stable, so equal relevances come out in the order its partitioning leaves
//! them, and that order decides both the first feature and every later tie. This module
//! reproduces the same sequence of comparisons and swaps.

/// Feature indices ordered as the program orders them: ascending by `keys[i]` (the program
/// passes −relevance as `f32`), ties as the quicksort leaves them.
pub(crate) fn peng_order(keys: &[f32]) -> Vec<usize> {
    let n = keys.len();
    // 1-based like the original; slot 0 is unused.
    let mut arr = Vec::with_capacity(n + 1);
    let mut brr = Vec::with_capacity(n + 1);
    arr.push(f32::NEG_INFINITY);
    brr.push(usize::MAX);
    arr.extend_from_slice(keys);
    brr.extend(0..n);
    const M: usize = 7;
    let mut stack: Vec<(usize, usize)> = Vec::new();
    let (mut l, mut ir) = (1usize, n);
    if n == 0 {
        return Vec::new();
    }
    loop {
        if ir - l < M {
            for j in l + 1..=ir {
                let (a, b) = (arr[j], brr[j]);
                let mut i = j - 1;
                while i >= 1 {
                    if arr[i] <= a {
                        break;
                    }
                    arr[i + 1] = arr[i];
                    brr[i + 1] = brr[i];
                    i -= 1;
                }
                arr[i + 1] = a;
                brr[i + 1] = b;
            }
            match stack.pop() {
                None => break,
                Some((nl, nir)) => {
                    l = nl;
                    ir = nir;
                }
            }
        } else {
            let k = (l + ir) >> 1;
            arr.swap(k, l + 1);
            brr.swap(k, l + 1);
            if arr[l + 1] > arr[ir] {
                arr.swap(l + 1, ir);
                brr.swap(l + 1, ir);
            }
            if arr[l] > arr[ir] {
                arr.swap(l, ir);
                brr.swap(l, ir);
            }
            if arr[l + 1] > arr[l] {
                arr.swap(l + 1, l);
                brr.swap(l + 1, l);
            }
            let mut i = l + 1;
            let mut j = ir;
            let (a, b) = (arr[l], brr[l]);
            loop {
                i += 1;
                while arr[i] < a {
                    i += 1;
                }
                j -= 1;
                while arr[j] > a {
                    j -= 1;
                }
                if j < i {
                    break;
                }
                arr.swap(i, j);
                brr.swap(i, j);
            }
            arr[l] = arr[j];
            arr[j] = a;
            brr[l] = brr[j];
            brr[j] = b;
            if ir - i + 1 >= j - l {
                stack.push((i, ir));
                ir = j - 1;
            } else {
                stack.push((l, j - 1));
                l = i;
            }
        }
    }
    brr.split_off(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sorts_ascending() {
        let keys: Vec<f32> = (0..200).map(|i| ((i * 7919) % 211) as f32).collect();
        let order = peng_order(&keys);
        assert!(order.windows(2).all(|w| keys[w[0]] <= keys[w[1]]));
        let mut seen = order.clone();
        seen.sort();
        assert_eq!(seen, (0..200).collect::<Vec<_>>());
    }

    #[test]
    fn small_inputs_keep_ties_in_index_order() {
        // Fewer than 8 elements: only the (stable) insertion sort runs.
        assert_eq!(peng_order(&[-1.0, -2.0, -1.0, -2.0]), vec![1, 3, 0, 2]);
    }

    #[test]
    fn partitioning_reorders_ties() {
        // Ten equal keys, traced by hand through one partition around the median of
        // three and two insertion sorts.
        assert_eq!(peng_order(&[0.0; 10]), vec![6, 4, 8, 7, 0, 5, 1, 3, 2, 9]);
    }

    #[test]
    fn matches_the_numerical_recipes_sort_on_many_ties() {
        // Expected order printed by the Numerical Recipes sort2 compiled from C on these keys.
        let keys: [f32; 60] = [
            1.0, 1.0, 2.0, 3.0, 0.0, 0.0, 3.0, 2.0, 1.0, 1.0, 3.0, 3.0, 3.0, 1.0, 1.0, 1.0, 3.0,
            0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 2.0, 3.0, 3.0, 3.0, 3.0, 3.0, 1.0, 2.0, 0.0, 0.0, 1.0,
            3.0, 1.0, 2.0, 3.0, 2.0, 3.0, 3.0, 2.0, 3.0, 1.0, 2.0, 0.0, 2.0, 1.0, 2.0, 0.0, 1.0,
            2.0, 2.0, 0.0, 0.0, 3.0, 3.0, 0.0, 2.0, 0.0,
        ];
        let want = [
            59, 22, 18, 17, 31, 32, 45, 20, 49, 4, 5, 57, 54, 53, 1, 50, 33, 35, 43, 47, 0, 29, 8,
            13, 14, 15, 9, 19, 58, 2, 44, 46, 7, 48, 52, 51, 41, 21, 38, 36, 23, 30, 3, 56, 6, 26,
            55, 28, 24, 25, 39, 12, 10, 42, 11, 27, 37, 34, 16, 40,
        ];
        assert_eq!(peng_order(&keys), want);
    }
}
