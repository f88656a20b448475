//! Min/max decimation for drawing, as the samples come: a line of `total` points, announced
//! in advance, is cut into `max_points / 2` consecutive buckets and each bucket keeps its
//! minimum and its maximum, in time order — every peak stays visible, the line has at most
//! `max_points` points whatever its length, and nothing but the kept points is stored.

/// A streaming min/max decimator (see the module's doc).
#[derive(Debug, Clone)]
pub struct MinMax {
    total: u64,
    buckets: u64,
    /// Index of the next point pushed.
    i: u64,
    /// The bucket being filled and the index where it ends.
    bucket: u64,
    end: u64,
    /// Its first minimum and first maximum so far: (index, t, v).
    lo: Option<(u64, f64, f64)>,
    hi: Option<(u64, f64, f64)>,
    out: Vec<[f64; 2]>,
}

impl MinMax {
    /// A decimator for a line of `total` points reduced to at most `max_points` (≥ 2): a line
    /// of `max_points` points or fewer is kept whole.
    pub fn new(total: usize, max_points: usize) -> Self {
        let max_points = max_points.max(2);
        let total = total as u64;
        let whole = total <= max_points as u64;
        let buckets = if whole {
            total.max(1)
        } else {
            (max_points / 2) as u64
        };
        let mut d = Self {
            total,
            buckets,
            i: 0,
            bucket: 0,
            end: 0,
            lo: None,
            hi: None,
            out: Vec::with_capacity(if whole {
                total as usize
            } else {
                2 * buckets as usize
            }),
        };
        d.end = d.edge(1);
        d
    }

    /// The index where bucket `b` starts (b · total / buckets, in 64 bits on every target).
    fn edge(&self, b: u64) -> u64 {
        b * self.total / self.buckets
    }

    /// Adds the next point (t, v); points beyond the announced total are ignored.
    #[inline]
    pub fn push(&mut self, t: f64, v: f64) {
        if self.i >= self.total {
            return;
        }
        if self.i >= self.end {
            self.flush();
            self.bucket += 1;
            self.end = self.edge(self.bucket + 1).max(self.i + 1);
        }
        let i = self.i;
        if self.lo.is_none_or(|(_, _, m)| v < m) {
            self.lo = Some((i, t, v));
        }
        if self.hi.is_none_or(|(_, _, m)| v > m) {
            self.hi = Some((i, t, v));
        }
        self.i += 1;
    }

    fn flush(&mut self) {
        if let (Some(a), Some(b)) = (self.lo.take(), self.hi.take()) {
            let (first, second) = if a.0 <= b.0 { (a, b) } else { (b, a) };
            self.out.push([first.1, first.2]);
            if second.0 != first.0 {
                self.out.push([second.1, second.2]);
            }
        }
    }

    /// The kept points, in time order.
    pub fn finish(mut self) -> Vec<[f64; 2]> {
        self.flush();
        self.out
    }
}

/// `(x, y)` reduced to at most `max_points` points by [`MinMax`].
pub fn min_max(x: &[f64], y: &[f64], max_points: usize) -> Vec<[f64; 2]> {
    let n = x.len().min(y.len());
    let mut d = MinMax::new(n, max_points);
    for i in 0..n {
        d.push(x[i], y[i]);
    }
    d.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_lines_are_kept_whole() {
        let x = [0.0, 1.0, 2.0];
        let y = [3.0, -1.0, 2.0];
        assert_eq!(
            min_max(&x, &y, 10),
            vec![[0.0, 3.0], [1.0, -1.0], [2.0, 2.0]]
        );
    }

    #[test]
    fn buckets_keep_their_extremes_in_time_order() {
        // 10 points, 4 kept: buckets [0, 5) and [5, 10)
        let x: Vec<f64> = (0..10).map(f64::from).collect();
        let y = [0.0, 5.0, -2.0, 1.0, 1.0, 7.0, 7.0, -3.0, 0.0, 2.0];
        assert_eq!(
            min_max(&x, &y, 4),
            vec![[1.0, 5.0], [2.0, -2.0], [5.0, 7.0], [7.0, -3.0]]
        );
    }

    #[test]
    fn a_long_line_is_bounded_and_keeps_its_peaks() {
        let n = 1_000_003;
        let x: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let mut y: Vec<f64> = x.iter().map(|t| (t * 0.001).sin()).collect();
        y[123_457] = 9.0;
        y[876_543] = -9.0;
        let d = min_max(&x, &y, 2000);
        assert!(d.len() <= 2000 && d.len() >= 1000, "{}", d.len());
        assert!(d.contains(&[123_457.0, 9.0]) && d.contains(&[876_543.0, -9.0]));
        assert!(d.windows(2).all(|w| w[0][0] < w[1][0]));
        // the first and last buckets reach the line's ends
        assert!(d[0][0] < 500.0 && d[d.len() - 1][0] > n as f64 - 501.0);
    }
}
