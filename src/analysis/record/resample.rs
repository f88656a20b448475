//! Sample timing of a record (rate, jitter, gaps), resampling onto a uniform grid, and
//! band-limited upsampling to the analysis rate.
//!
//! - Rate: 1 / h with h the mean step (duration / (samples − 1)). Phones deliver jittered,
//!   sometimes batched timestamps (steps alternating around h); the mean is their true rate,
//!   where a median can land off it. Jitter: the r.m.s. and the largest departure of the
//!   steps from h, in % of h.
//! - Gaps: a step longer than [`GAP_FACTOR`] × the median step (a lost stretch of samples,
//!   the app paused) is refused, naming the lines and times on both sides: interpolating
//!   across it would invent a signal; cut the file there instead.
//! - Uniform grid: if every step is within [`UNIFORM_TOLERANCE`] (1 %) of h the samples are
//!   used as they are (dt = h). Otherwise they are resampled onto t_k = k·h (k = 0 … while
//!   t_k ≤ the last time) by 8-point Lagrange interpolation over the nearest samples (the
//!   window shifted inside the record at its ends). With steps jittering by ±10 % this
//!   reproduces a 20 Hz sine sampled at 100 Hz to 0.1 % r.m.s. of its amplitude, where
//!   linear interpolation is off by 4 %; in a window whose steps differ by more than 3× it
//!   falls back to linear interpolation (no overshoot next to a long step).
//! - Upsampling: the bilinear Wk/Wd filters depart from the analog weighting like (f/fs)²
//!   (measured at fs = 100 Hz: Wk −8.2 %, Wd −13.4 % at 20 Hz; 200 Hz: −1.8 %, −3.2 %), so
//!   records slower than [`ANALYSIS_RATE_HZ`] are upsampled by the integer factor
//!   L = ⌈990 Hz · h⌉ (to ≥ 990 Hz) with a Kaiser-windowed sinc (β = 8,
//!   ±16 input samples, cut-off at the input's Nyquist frequency, each phase normalised to
//!   unit DC gain; phase 0 returns the input samples exactly). It reproduces a sine to
//!   0.1 % of its amplitude up to 0.2 × the input rate and 0.2 % up to 0.35 × (unit test);
//!   the whole chain keeps every axis's a_w within 0.5 % of the analog Wk/Wd from 1 to 20 Hz
//!   for 100 Hz records, jittered or not (tests/record.rs). The record is taken as zero outside itself, as the
//!   weighting filters take it (after the mean is removed, see [`super::assess`]).

use crate::error::InputError;
use crate::msg;

/// Steps within this fraction of the mean step count as uniform (no resampling).
pub const UNIFORM_TOLERANCE: f64 = 0.01;

/// A step longer than this many median steps is a gap: refused.
pub const GAP_FACTOR: f64 = 5.0;

/// Records sampled slower than this (Hz) are upsampled to at least this rate before the
/// weighting filters.
pub const ANALYSIS_RATE_HZ: f64 = 1000.0;

/// Half-width (input samples) of the upsampling kernel.
const SINC_HALF_WIDTH: usize = 16;

/// Kaiser window parameter β of the upsampling kernel.
const KAISER_BETA: f64 = 8.0;

/// Points of the Lagrange resampler.
const LAGRANGE_POINTS: usize = 8;

/// Sample timing of a record.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Timing {
    /// Mean time step h (s): the grid step; the record's rate is 1/h.
    pub step_s: f64,
    /// Median time step (s): the reference for gaps.
    pub median_step_s: f64,
    /// Shortest step (s).
    pub min_step_s: f64,
    /// Longest step (s).
    pub max_step_s: f64,
    /// r.m.s. departure of the steps from h, in % of h.
    pub rms_percent: f64,
    /// Largest departure of a step from h, in % of h.
    pub max_percent: f64,
    /// True if the record was resampled onto the uniform grid (some step departs from h by
    /// more than 1 %).
    pub resampled: bool,
}

/// The median of `v` (sorts it); 0 for an empty slice.
pub fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Timing of strictly increasing times `t` (at least 2).
pub fn timing(t: &[f64]) -> Timing {
    let steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let mut sorted = steps.clone();
    let med = median(&mut sorted);
    let n = steps.len().max(1) as f64;
    let h = (t[t.len() - 1] - t[0]) / n;
    let (lo, hi) = (
        sorted.first().copied().unwrap_or(h),
        sorted.last().copied().unwrap_or(h),
    );
    let rms = (steps.iter().map(|s| (s / h - 1.0).powi(2)).sum::<f64>() / n).sqrt();
    let max = ((lo / h - 1.0).abs()).max((hi / h - 1.0).abs());
    Timing {
        step_s: h,
        median_step_s: med,
        min_step_s: lo,
        max_step_s: hi,
        rms_percent: 100.0 * rms,
        max_percent: 100.0 * max,
        resampled: max > UNIFORM_TOLERANCE,
    }
}

/// The first step longer than [`GAP_FACTOR`] × `h` (the median step): the index i of the
/// sample after it.
pub fn find_gap(t: &[f64], h: f64) -> Option<usize> {
    t.windows(2)
        .position(|w| w[1] - w[0] > GAP_FACTOR * h)
        .map(|i| i + 1)
}

/// Number of samples of the uniform grid k·h, k = 0 … while k·h ≤ `last` (up to rounding).
pub fn grid_len(last: f64, h: f64) -> usize {
    ((last / h) * (1.0 + 1e-12) + 1e-9).floor() as usize + 1
}

/// Resamples `channels` sampled at times `t` (from 0, strictly increasing) onto the grid
/// k·h. Returns one vector per channel, of [`grid_len`] samples.
pub fn to_uniform(t: &[f64], channels: &[&[f64]], h: f64) -> Vec<Vec<f64>> {
    let n = t.len();
    let m = grid_len(t[n - 1], h);
    let mut out: Vec<Vec<f64>> = channels.iter().map(|_| Vec::with_capacity(m)).collect();
    let mut j = 0; // t[j] ≤ τ < t[j + 1]
    let mut weights = [0.0; LAGRANGE_POINTS];
    for k in 0..m {
        let tau = (k as f64 * h).min(t[n - 1]);
        while j + 2 < n && t[j + 1] <= tau {
            j += 1;
        }
        let (lo, count) = window(t, j, tau, &mut weights);
        for (c, o) in channels.iter().zip(out.iter_mut()) {
            let v: f64 = (0..count).map(|i| weights[i] * c[lo + i]).sum();
            o.push(v);
        }
    }
    out
}

/// Interpolation weights at `tau` (t[j] ≤ tau ≤ t[j+1]): the first sample index and the
/// number of weights written.
fn window(t: &[f64], j: usize, tau: f64, w: &mut [f64; LAGRANGE_POINTS]) -> (usize, usize) {
    let n = t.len();
    if tau == t[j] {
        w[0] = 1.0;
        return (j, 1);
    }
    let p = LAGRANGE_POINTS.min(n);
    let lo = (j + 1).saturating_sub(p / 2).min(n - p);
    let ts = &t[lo..lo + p];
    let (mut smin, mut smax) = (f64::INFINITY, 0.0f64);
    for s in ts.windows(2) {
        let d = s[1] - s[0];
        smin = smin.min(d);
        smax = smax.max(d);
    }
    if p < 4 || smax > 3.0 * smin {
        let u = ((tau - t[j]) / (t[j + 1] - t[j])).clamp(0.0, 1.0);
        w[0] = 1.0 - u;
        w[1] = u;
        return (j, 2);
    }
    for i in 0..p {
        let mut l = 1.0;
        for m in 0..p {
            if m != i {
                l *= (tau - ts[m]) / (ts[i] - ts[m]);
            }
        }
        w[i] = l;
    }
    (lo, p)
}

/// The upsampling factor for a uniform step `h` (s): the smallest L with L/h ≥ 99 % of
/// [`ANALYSIS_RATE_HZ`] (the 1 % spares a phone's "100 Hz" that is 99.97 Hz an 11th
/// phase); 1 for records at 990 Hz or faster.
pub fn upsample_factor(h: f64) -> usize {
    let l = (0.99 * ANALYSIS_RATE_HZ * h).ceil();
    if l.is_finite() && l > 1.0 {
        l.min(1000.0) as usize
    } else {
        1
    }
}

/// Polyphase windowed-sinc interpolator by an integer factor.
#[derive(Debug, Clone)]
pub struct Upsampler {
    factor: usize,
    /// taps[p][i] multiplies x[n + i + 1 − K] for the output at n + p/L.
    taps: Vec<[f64; 2 * SINC_HALF_WIDTH]>,
}

impl Upsampler {
    /// An interpolator by `factor` (≥ 1).
    pub fn new(factor: usize) -> Self {
        let factor = factor.max(1);
        let k = SINC_HALF_WIDTH as f64;
        let i0b = bessel_i0(KAISER_BETA);
        let taps = (0..factor)
            .map(|p| {
                let frac = p as f64 / factor as f64;
                let mut row = [0.0; 2 * SINC_HALF_WIDTH];
                for (i, tap) in row.iter_mut().enumerate() {
                    let x = (i as f64 + 1.0 - k) - frac;
                    let u = x / k;
                    let win = if u.abs() < 1.0 {
                        bessel_i0(KAISER_BETA * (1.0 - u * u).sqrt()) / i0b
                    } else {
                        0.0
                    };
                    *tap = sinc(x) * win;
                }
                let sum: f64 = row.iter().sum();
                for tap in &mut row {
                    *tap /= sum;
                }
                row
            })
            .collect();
        Self { factor, taps }
    }

    /// The factor L.
    pub fn factor(&self) -> usize {
        self.factor
    }

    /// Feeds `sink` the upsampled signal of `x`: L samples per input sample, the sample at
    /// n + p/L for n = 0 … len − 1 (so the output ends at the last input sample, then
    /// L − 1 interpolated samples after it are not produced), i.e. (len − 1)·L + 1 samples.
    pub fn run(&self, x: &[f64], mut sink: impl FnMut(f64)) {
        let n = x.len();
        if self.factor == 1 {
            x.iter().for_each(|&v| sink(v));
            return;
        }
        let k = SINC_HALF_WIDTH;
        for i in 0..n {
            sink(x[i]);
            if i + 1 == n {
                break;
            }
            // x[i + j + 1 − K] for j = 0 … 2K − 1, zero outside
            if i + 1 >= k && i + k < n {
                let window = &x[i + 1 - k..i + 1 + k];
                for row in &self.taps[1..] {
                    sink(row.iter().zip(window).map(|(a, b)| a * b).sum());
                }
                continue;
            }
            let lo = (i + 1).saturating_sub(k);
            let hi = (i + k + 1).min(n);
            for row in &self.taps[1..] {
                let mut acc = 0.0;
                for (m, &xv) in x[lo..hi].iter().enumerate() {
                    // tap index j with i + j + 1 − K = lo + m
                    let j = lo + m + k - i - 1;
                    acc += row[j] * xv;
                }
                sink(acc);
            }
        }
    }
}

fn sinc(x: f64) -> f64 {
    if x == 0.0 {
        1.0
    } else {
        let px = std::f64::consts::PI * x;
        px.sin() / px
    }
}

/// Modified Bessel function of the first kind, order 0 (power series; |x| ≤ 30 here).
fn bessel_i0(x: f64) -> f64 {
    let q = x * x / 4.0;
    let (mut term, mut sum) = (1.0, 1.0);
    for k in 1..200 {
        term *= q / (k * k) as f64;
        sum += term;
        if term < 1e-17 * sum {
            break;
        }
    }
    sum
}

/// Refuses a gap: names the lines and times on both sides.
pub fn gap_error(field: String, t: &[f64], lines: &[usize], i: usize, h: f64) -> InputError {
    InputError::new(
        field,
        msg!(
            "a gap of {gap_s} s ({steps} sample steps of {h} s) between line {line1} (t = {t1} s) and \
             line {line2} (t = {t2} s): more than {GAP_FACTOR} steps are missing; cut the record \
             there and assess the parts",
            gap_s = format!("{:.4}", t[i] - t[i - 1]),
            steps = format!("{:.0}", (t[i] - t[i - 1]) / h),
            h = format!("{:.4}", h),
            line1 = lines[i - 1],
            t1 = format!("{:.4}", t[i - 1]),
            line2 = lines[i],
            t2 = format!("{:.4}", t[i]),
            GAP_FACTOR = GAP_FACTOR
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn upsampler_keeps_samples_and_is_band_limited() {
        let fs = 100.0;
        let up = Upsampler::new(10);
        for f in [1.0, 4.0, 20.0, 35.0] {
            let x: Vec<f64> = (0..600)
                .map(|i| (2.0 * PI * f * i as f64 / fs).sin())
                .collect();
            let mut y = Vec::new();
            up.run(&x, |v| y.push(v));
            assert_eq!(y.len(), (x.len() - 1) * 10 + 1);
            let mut worst: f64 = 0.0;
            for (m, v) in y.iter().enumerate() {
                if m % 10 == 0 {
                    assert_eq!(*v, x[m / 10]);
                }
                // away from the ends (±20 input samples)
                if (200..y.len() - 200).contains(&m) {
                    let exact = (2.0 * PI * f * m as f64 / (10.0 * fs)).sin();
                    worst = worst.max((v - exact).abs());
                }
            }
            let tol = if f <= 20.0 { 1e-3 } else { 2e-3 };
            assert!(worst < tol, "{f} Hz: {worst}");
        }
    }

    #[test]
    fn lagrange_resampling_of_jittered_samples() {
        // 20 Hz at 100 Hz with ±20 % jitter (steps 0.6 h … 1.4 h)
        let h = 0.01;
        let mut s = 12345u64;
        let t: Vec<f64> = (0..500)
            .map(|i| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let u = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                if i == 0 {
                    0.0
                } else {
                    i as f64 * h + 0.4 * h * u
                }
            })
            .collect();
        let a: Vec<f64> = t.iter().map(|&x| (2.0 * PI * 20.0 * x).sin()).collect();
        let tm = timing(&t);
        assert!(tm.resampled && tm.max_percent > 20.0);
        let r = &to_uniform(&t, &[&a], h)[0];
        assert_eq!(r.len(), grid_len(t[t.len() - 1], h));
        let err: Vec<f64> = r
            .iter()
            .enumerate()
            .map(|(k, v)| v - (2.0 * PI * 20.0 * k as f64 * h).sin())
            .collect();
        let worst = err.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        let rms = (err.iter().map(|e| e * e).sum::<f64>() / err.len() as f64).sqrt();
        assert!(worst < 1e-2 && rms < 2e-3, "worst {worst}, rms {rms}");
        // linear interpolation would be far off: the test can tell them apart
        let mut j = 0;
        let lin_rms = ((0..r.len() - 1)
            .map(|k| {
                let tau = k as f64 * h;
                while t[j + 1] <= tau {
                    j += 1;
                }
                let u = (tau - t[j]) / (t[j + 1] - t[j]);
                let v = a[j] * (1.0 - u) + a[j + 1] * u;
                (v - (2.0 * PI * 20.0 * tau).sin()).powi(2)
            })
            .sum::<f64>()
            / r.len() as f64)
            .sqrt();
        assert!(lin_rms > 10.0 * rms, "linear {lin_rms} vs {rms}");
    }

    #[test]
    fn gaps_and_factors() {
        let t = [0.0, 0.01, 0.02, 0.03, 0.09, 0.10];
        assert_eq!(find_gap(&t, 0.01), Some(4));
        assert_eq!(find_gap(&t[..4], 0.01), None);
        assert_eq!(upsample_factor(0.01), 10);
        assert_eq!(upsample_factor(0.001), 1);
        assert_eq!(upsample_factor(1.0 / 400.0), 3);
        assert_eq!(upsample_factor(1e-4), 1);
        assert_eq!(upsample_factor(1.0 / 99.97), 10);
        assert_eq!(upsample_factor(1.0 / 995.0), 1);
        let mut v = [3.0, 1.0, 2.0, 4.0];
        assert_eq!(median(&mut v), 2.5);
    }
}
