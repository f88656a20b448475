//! Contour lines of a field sampled on a grid: the segments where it crosses a level, by
//! marching squares (linear interpolation along each square's edges). The seat-tuning map
//! draws its travel limit with it.

/// Segments of the contour `field = level` through a grid of values at integer points
/// (`field[i][j]` at x = i, y = j), by marching squares; NaN squares are skipped.
pub fn contour_segments(field: &[Vec<f64>], level: f64) -> Vec<((f64, f64), (f64, f64))> {
    let mut out = Vec::new();
    let n = field.len();
    for i in 0..n.saturating_sub(1) {
        let m = field[i].len().min(field[i + 1].len());
        for j in 0..m.saturating_sub(1) {
            // Corners counter-clockwise from (i, j).
            let corners = [
                ((i as f64, j as f64), field[i][j]),
                (((i + 1) as f64, j as f64), field[i + 1][j]),
                (((i + 1) as f64, (j + 1) as f64), field[i + 1][j + 1]),
                ((i as f64, (j + 1) as f64), field[i][j + 1]),
            ];
            if corners.iter().any(|c| !c.1.is_finite()) {
                continue;
            }
            let mut cross = Vec::with_capacity(4);
            for e in 0..4 {
                let (pa, a) = corners[e];
                let (pb, b) = corners[(e + 1) % 4];
                if (a > level) != (b > level) {
                    let f = (level - a) / (b - a);
                    cross.push((pa.0 + f * (pb.0 - pa.0), pa.1 + f * (pb.1 - pa.1)));
                }
            }
            if cross.len() == 2 {
                out.push((cross[0], cross[1]));
            } else if cross.len() == 4 {
                out.push((cross[0], cross[1]));
                out.push((cross[2], cross[3]));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    type Seg = ((f64, f64), (f64, f64));

    fn grid(n: usize, f: impl Fn(f64, f64) -> f64) -> Vec<Vec<f64>> {
        (0..n)
            .map(|i| (0..n).map(|j| f(i as f64, j as f64)).collect())
            .collect()
    }

    fn ends(segs: &[Seg]) -> impl Iterator<Item = (f64, f64)> + '_ {
        segs.iter().flat_map(|s| [s.0, s.1])
    }

    #[test]
    fn a_plane_gives_its_level_line_exactly() {
        // f = x + 2y is linear: the interpolation along each edge is exact
        let segs = contour_segments(&grid(9, |x, y| x + 2.0 * y), 5.5);
        assert!(!segs.is_empty());
        for (x, y) in ends(&segs) {
            assert!((x + 2.0 * y - 5.5).abs() < 1e-12, "({x}, {y})");
        }
        // from (5.5, 0) to (0, 2.75): length √(5.5² + 2.75²)
        let len: f64 = segs.iter().map(|(a, b)| (b.0 - a.0).hypot(b.1 - a.1)).sum();
        assert!((len - 5.5f64.hypot(2.75)).abs() < 1e-12, "{len}");
    }

    #[test]
    fn a_paraboloid_gives_its_circle() {
        // f = (x − c)² + (y − c)², level r²: the circle of radius r about (c, c). Along an
        // edge f is a parabola of curvature 2, so linear interpolation is off by at most
        // 2·1²/8 = 0.25 in f, i.e. by 0.25 / (2r) in radius.
        let (c, r) = (20.0, 12.3);
        let segs = contour_segments(&grid(41, |x, y| (x - c).powi(2) + (y - c).powi(2)), r * r);
        let bound = 0.25 / (2.0 * r) * 1.01;
        for (x, y) in ends(&segs) {
            let rho = (x - c).hypot(y - c);
            assert!((rho - r).abs() <= bound, "({x}, {y}): radius {rho} vs {r}");
        }
        // a closed polygon: every end shared by exactly two segments; about 2πr long
        for p in ends(&segs) {
            let shared = ends(&segs)
                .filter(|q| (q.0 - p.0).abs() < 1e-9 && (q.1 - p.1).abs() < 1e-9)
                .count();
            assert_eq!(shared, 2, "{p:?}");
        }
        let len: f64 = segs.iter().map(|(a, b)| (b.0 - a.0).hypot(b.1 - a.1)).sum();
        let circle = 2.0 * std::f64::consts::PI * r;
        assert!((len / circle - 1.0).abs() < 0.01, "{len} vs {circle}");
    }

    #[test]
    fn a_saddle_gives_two_segments_and_nan_squares_are_skipped() {
        let saddle = vec![vec![1.0, 0.0], vec![0.0, 1.0]];
        assert_eq!(contour_segments(&saddle, 0.5).len(), 2);
        let mut f = grid(5, |x, _| x);
        let full = contour_segments(&f, 1.5).len();
        assert_eq!(full, 4); // x = 1.5 across the four rows of squares
        f[1][2] = f64::NAN; // touches the squares (1, 1) and (1, 2) on the level line
        let segs = contour_segments(&f, 1.5);
        assert_eq!(segs.len(), 2);
        assert!(
            segs.iter()
                .all(|(a, b)| (a.1 + b.1) / 2.0 < 1.0 || (a.1 + b.1) / 2.0 > 3.0),
            "{segs:?}"
        );
        assert!(contour_segments(&[], 1.0).is_empty());
    }
}
