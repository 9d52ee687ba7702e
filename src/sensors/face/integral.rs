//! Integral images (summed-area tables) of pixel values and of their squares.
//!
//! Both tables are `i32` with a zero first row and column, like OpenCV's `integral(...,
//! CV_32S, CV_32S)`. The table of squares may wrap around for large images; rectangle sums
//! are taken with wrapping arithmetic, so any rectangle whose true sum of squares fits in
//! 32 bits (every detection window does) comes out exact.

use super::pyramid::GrayImage;

/// Sums over `[0, x) x [0, y)` at index `y * stride + x`, for `x <= width`, `y <= height`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Integral {
    /// Width and height of the image (the tables have one more column and row).
    pub width: usize,
    pub height: usize,
    /// Distance between rows of the tables, at least `width + 1`.
    pub stride: usize,
    pub sum: Vec<i32>,
    pub sqsum: Vec<i32>,
}

impl Integral {
    /// The tables of `img`, rows `stride` apart (`stride` is raised to `width + 1` if smaller).
    pub fn new(img: &GrayImage, stride: usize) -> Self {
        let (w, h) = (img.width, img.height);
        let stride = stride.max(w + 1);
        let mut sum = vec![0i32; stride * (h + 1)];
        let mut sqsum = vec![0i32; stride * (h + 1)];
        for y in 0..h {
            let row = &img.data[y * w..(y + 1) * w];
            let (prev, cur) = sum.split_at_mut((y + 1) * stride);
            let (qprev, qcur) = sqsum.split_at_mut((y + 1) * stride);
            let prev = &prev[y * stride..];
            let qprev = &qprev[y * stride..];
            let (mut s, mut q) = (0i32, 0i32);
            for x in 0..w {
                let v = row[x] as i32;
                s += v;
                q = q.wrapping_add(v * v);
                cur[x + 1] = prev[x + 1] + s;
                qcur[x + 1] = qprev[x + 1].wrapping_add(q);
            }
        }
        Self {
            width: w,
            height: h,
            stride,
            sum,
            sqsum,
        }
    }

    /// Sum of the pixels of the rectangle at (x, y) of size w x h.
    pub fn rect_sum(&self, x: usize, y: usize, w: usize, h: usize) -> i32 {
        rect(&self.sum, self.stride, x, y, w, h)
    }

    /// Sum of the squared pixels of the rectangle (wrapping, see the module doc).
    pub fn rect_sqsum(&self, x: usize, y: usize, w: usize, h: usize) -> i32 {
        rect(&self.sqsum, self.stride, x, y, w, h)
    }
}

fn rect(t: &[i32], stride: usize, x: usize, y: usize, w: usize, h: usize) -> i32 {
    let (a, b) = (y * stride + x, y * stride + x + w);
    let (c, d) = ((y + h) * stride + x, (y + h) * stride + x + w);
    t[a].wrapping_sub(t[b])
        .wrapping_sub(t[c])
        .wrapping_add(t[d])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_match_brute_force() {
        let (w, h) = (7, 5);
        let data: Vec<u8> = (0..w * h).map(|i| ((i * 37 + 11) % 256) as u8).collect();
        let img = GrayImage::new(w, h, data.clone()).unwrap();
        let ii = Integral::new(&img, 10);
        assert_eq!(ii.stride, 10);
        for (x, y, rw, rh) in [(0, 0, 7, 5), (1, 2, 3, 2), (6, 4, 1, 1), (2, 0, 0, 3)] {
            let mut s = 0i64;
            let mut q = 0i64;
            for yy in y..y + rh {
                for xx in x..x + rw {
                    let v = data[yy * w + xx] as i64;
                    s += v;
                    q += v * v;
                }
            }
            assert_eq!(ii.rect_sum(x, y, rw, rh) as i64, s);
            assert_eq!(ii.rect_sqsum(x, y, rw, rh) as i64, q);
        }
        // 2x2 hand check: [[1, 2], [3, 4]] -> total 10, squares 30.
        let ii = Integral::new(&GrayImage::new(2, 2, vec![1, 2, 3, 4]).unwrap(), 0);
        assert_eq!(ii.sum, vec![0, 0, 0, 0, 1, 3, 0, 4, 10]);
        assert_eq!(ii.rect_sqsum(0, 0, 2, 2), 30);
        assert_eq!(ii.rect_sum(1, 1, 1, 1), 4);
    }

    #[test]
    fn wrapped_squares_still_give_exact_windows() {
        // 200x200 of 255: total squares 2.6e9 overflow i32, a 24x24 window does not.
        let img = GrayImage::new(200, 200, vec![255; 40_000]).unwrap();
        let ii = Integral::new(&img, 0);
        assert_eq!(ii.rect_sqsum(170, 170, 24, 24), 576 * 65_025);
        assert_eq!(ii.rect_sum(0, 0, 200, 200), 40_000 * 255);
    }
}
