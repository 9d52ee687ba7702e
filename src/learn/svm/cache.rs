//! A bounded kernel-column cache, least recently used out first (libsvm's `Cache`): columns
//! grow on demand to the solver's active length, and index swaps from shrinking are
//! mirrored in every cached column. Buffers are reused, from evicted columns and from the
//! caches of finished problems.

use std::sync::Mutex;

/// A kernel cache per binary problem sized to the machine: an eighth of the available
/// memory (`MemAvailable` of /proc/meminfo) shared by `workers` concurrent problems, kept
/// between 200 MB (scikit-learn's default) and [`CACHE_MAX_MB`]. 200 MB where the memory is
/// unknown.
pub fn machine_cache_mb(workers: usize) -> f64 {
    let avail_kb = std::fs::read_to_string("/proc/meminfo").ok().and_then(|m| {
        m.lines()
            .find(|l| l.starts_with("MemAvailable:"))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|v| v.parse::<f64>().ok())
    });
    match avail_kb {
        Some(kb) => (kb / 1024.0 / 8.0 / workers.max(1) as f64).clamp(200.0, CACHE_MAX_MB),
        None => 200.0,
    }
}

/// The largest machine-sized cache, MB. A larger one made fits slower, not faster: on
/// 142,362 training rows (5 classes, 2 cores) a 1,500 MB cache took 13.4 s (5 features) and
/// 29.3 s (32 features) against 9.5 s and 26.3 s at 200 MB, the same iterations and solution.
/// Each shrinking pass mirrors its swaps in every cached column, and the columns of a large
/// cache come from memory rather than the processor's cache.
pub const CACHE_MAX_MB: f64 = 512.0;

/// Column buffers of finished problems, handed to the next problems' new columns: a fresh
/// buffer of a column's size is a new mapping whose pages the kernel must zero. With the
/// entries they hold; a cache gives back no more than twice its budget.
static SPARE: Mutex<(Vec<Vec<f32>>, usize)> = Mutex::new((Vec::new(), 0));

/// Frees the buffers finished problems left for the next ones (at the end of a batch of
/// fits).
pub fn release_spare() {
    if let Ok(mut s) = SPARE.lock() {
        *s = (Vec::new(), 0);
    }
}

fn take_spare() -> Vec<f32> {
    SPARE
        .lock()
        .ok()
        .and_then(|mut s| {
            let b = s.0.pop()?;
            s.1 -= b.capacity();
            Some(b)
        })
        .unwrap_or_default()
}

/// Column storage for `l` indices under a budget of f32 entries.
pub struct Cache {
    cols: Vec<Vec<f32>>,
    prev: Vec<usize>,
    next: Vec<usize>,
    /// f32 entries still free.
    free: usize,
    /// Sentinel of the LRU ring (index `l`).
    head: usize,
    /// The budget, in f32 entries.
    budget: usize,
}

impl Drop for Cache {
    fn drop(&mut self) {
        let Ok(mut s) = SPARE.lock() else { return };
        for c in self.cols.drain(..) {
            if c.capacity() > 0 && s.1 + c.capacity() <= 2 * self.budget {
                s.1 += c.capacity();
                s.0.push(c);
            }
        }
    }
}

impl Cache {
    /// At least two full columns, whatever the budget.
    pub fn new(l: usize, bytes: usize) -> Self {
        let free = (bytes / 4).max(2 * l);
        Self {
            cols: vec![Vec::new(); l],
            prev: vec![l; l + 1],
            next: vec![l; l + 1],
            free,
            head: l,
            budget: free,
        }
    }

    fn unlink(&mut self, i: usize) {
        let (p, n) = (self.prev[i], self.next[i]);
        self.next[p] = n;
        self.prev[n] = p;
    }

    fn push_back(&mut self, i: usize) {
        let last = self.prev[self.head];
        self.next[last] = i;
        self.prev[i] = last;
        self.next[i] = self.head;
        self.prev[self.head] = i;
    }

    /// Makes column `i` at least `len` long and most recently used; returns how many leading
    /// entries already hold values (the caller fills the rest).
    pub fn request(&mut self, i: usize, len: usize) -> usize {
        let have = self.cols[i].len();
        if have > 0 {
            self.unlink(i);
        }
        if len > have {
            let more = len - have;
            // An evicted column's buffer is reused for a new column: a fresh allocation of a
            // column's size is a new mapping whose pages the kernel zeroes, once per kernel
            // column computed when the cache is full.
            let mut spare = Vec::new();
            while self.free < more {
                let victim = self.next[self.head];
                if victim == self.head {
                    break;
                }
                self.unlink(victim);
                self.free += self.cols[victim].len();
                let buf = std::mem::take(&mut self.cols[victim]);
                if have == 0 && buf.capacity() > spare.capacity() {
                    spare = buf;
                }
            }
            if have == 0 && spare.capacity() == 0 {
                spare = take_spare();
            }
            if have == 0 && spare.capacity() > 0 {
                // Stale values are fine: the caller overwrites every entry from 0.
                spare.truncate(len);
                if spare.capacity() > 2 * len {
                    spare.shrink_to(len);
                }
                self.cols[i] = spare;
            }
            self.cols[i].resize(len, 0.0);
            self.free = self.free.saturating_sub(more);
        }
        self.push_back(i);
        have.min(len)
    }

    pub fn col(&self, i: usize) -> &[f32] {
        &self.cols[i]
    }

    pub fn col_mut(&mut self, i: usize) -> &mut [f32] {
        &mut self.cols[i]
    }

    /// Mirrors a swap of indices `i` and `j`; columns that cover only one of them are dropped.
    pub fn swap_index(&mut self, i: usize, j: usize) {
        self.swap_indices(&[(i, j)]);
    }

    /// Mirrors a sequence of index swaps, as [`Cache::swap_index`] on each in turn. The
    /// columns are relinked swap by swap, their entries permuted afterwards one column at a
    /// time (every swap in order over one column stays in that column's cache lines).
    pub fn swap_indices(&mut self, swaps: &[(usize, usize)]) {
        let mut lo = usize::MAX;
        for &(i, j) in swaps {
            if i == j {
                continue;
            }
            lo = lo.min(i.min(j));
            let (li, lj) = (self.cols[i].len(), self.cols[j].len());
            if li > 0 {
                self.unlink(i);
            }
            if lj > 0 {
                self.unlink(j);
            }
            self.cols.swap(i, j);
            if lj > 0 {
                self.push_back(i);
            }
            if li > 0 {
                self.push_back(j);
            }
        }
        if lo == usize::MAX {
            return;
        }
        let mut h = self.next[self.head];
        while h != self.head {
            let nx = self.next[h];
            let len = self.cols[h].len();
            if len > lo {
                let col = &mut self.cols[h];
                let mut dropped = false;
                for &(i, j) in swaps {
                    let (a, b) = if i < j { (i, j) } else { (j, i) };
                    if a == b || len <= a {
                        continue;
                    }
                    if len > b {
                        col.swap(a, b);
                    } else {
                        dropped = true;
                        break;
                    }
                }
                if dropped {
                    self.unlink(h);
                    self.free += len;
                    self.cols[h] = Vec::new();
                }
            }
            h = nx;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn evicts_least_recently_used_and_mirrors_swaps() {
        // Budget of 12 entries for l = 4 columns of 4: three full columns fit.
        let mut c = Cache::new(4, 48);
        for i in 0..3 {
            assert_eq!(c.request(i, 4), 0);
            for (t, v) in c.col_mut(i).iter_mut().enumerate() {
                *v = (10 * i + t) as f32;
            }
        }
        assert_eq!(c.request(0, 4), 4, "already filled");
        // Column 3 evicts the least recently used, column 1.
        assert_eq!(c.request(3, 4), 0);
        assert!(c.col(1).is_empty());
        assert_eq!(c.col(0), [0.0, 1.0, 2.0, 3.0]);
        c.swap_index(0, 2);
        assert_eq!(c.col(2), [2.0, 1.0, 0.0, 3.0]);
        assert_eq!(c.col(0), [22.0, 21.0, 20.0, 23.0]);
        // A short column covering only the lower index is dropped on swap.
        let mut c = Cache::new(4, 1000);
        c.request(1, 2);
        c.swap_index(1, 3);
        assert!(c.col(3).is_empty() && c.col(1).is_empty());
        c.request(2, 4);
        c.swap_index(0, 1);
        assert_eq!(c.col(2).len(), 4);
    }
}

#[cfg(test)]
mod batch_tests {
    use super::*;

    fn state(c: &Cache) -> (Vec<Vec<f32>>, Vec<usize>, usize) {
        let mut order = Vec::new();
        let mut h = c.next[c.head];
        while h != c.head {
            order.push(h);
            h = c.next[h];
        }
        (c.cols.clone(), order, c.free)
    }

    #[test]
    fn batched_swaps_equal_swaps_one_by_one() {
        // Columns of mixed lengths, shrinking-like swaps (low index up, high index down) and
        // arbitrary ones: the batch ends in the same columns, LRU order and free space.
        let l = 12;
        let make = || {
            let mut c = Cache::new(l, 4 * 80);
            for (i, len) in [(0, 12), (3, 7), (5, 12), (6, 4), (8, 10), (11, 9), (2, 1)] {
                c.request(i, len);
                for (t, v) in c.col_mut(i).iter_mut().enumerate() {
                    *v = (100 * i + t) as f32;
                }
            }
            c
        };
        let swaps = [(1, 11), (2, 10), (4, 9), (6, 6), (7, 8), (0, 3), (9, 5)];
        let mut one = make();
        for &(i, j) in &swaps {
            one.swap_index(i, j);
        }
        let mut batch = make();
        batch.swap_indices(&swaps);
        assert_eq!(state(&batch), state(&one));
        // Something was both permuted and dropped.
        assert!(one.cols.iter().any(|c| c.len() == 12 && c[1] != c[0] + 1.0));
        assert!(one.cols.iter().filter(|c| !c.is_empty()).count() < 7);
    }
}
