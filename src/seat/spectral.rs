//! The seat on a floor in the frequency domain, for the map of a linear seat (no end stops)
//! and the a_w / SEAT figures (issue 15: "for a linear seat the frequency domain gives a_w").
//!
//! The floor's samples on the record's own grid (every `factor`-th analysis sample, mean
//! removed), zero-padded by the ring-out time asked for (the map: 20 time constants 2·m/c of
//! its least damped seat, plus [`WK_RING_S`] for the weighting) to M points (a power of two),
//! give X_k at f_k = k/(M·h) once per floor, and Wk(f_k)·X_k with the analog Wk ([`analog_response`]). Per cell, with T(f) the
//! seat pan's transmissibility a_s/a_f and R(f) the travel's r/a_f of the column
//! ([`transfer`]), one inverse FFT of the packed spectrum R·X + j·Wk·T·X (both halves from
//! k ≤ M/2, the two signals being real) gives the travel r(t) as its real part and the
//! weighted seat acceleration a_w(t) as its imaginary part, over the record's n instants:
//!
//! ```text
//! a_w,seat = √(Σ_{t<n} a_w(t)² / n),   travel = max_{t<n} |r(t)|
//! ```
//!
//! That is Parseval's a_w without the ring-out after the record's end (the padding makes the
//! circular convolution the linear one of a seat starting at rest, as the time domain does;
//! a lightly damped soft seat would otherwise gain ~5 % from its tail). The time domain
//! weights with the digital filter on the analysis grid and takes the travel at every
//! sub-step, so the two agree to the tolerance of the tests in `seat::tune`, not to the bit.

use super::column::SeatColumn;
use super::floor::Floor;
use crate::analysis::weighting::{Weighting, analog_response};
use crate::error::InputError;
use crate::model::occupant::OccupantModel;
use crate::msg;
use crate::road::fft::{Complex, Fft};

/// Most points of the floor's transform (2²³: 70 min at 1 kHz, padded).
pub const MAX_POINTS: usize = 1 << 23;

/// Ring-out of the Wk filter allowed for in the padding (s): its slowest pole, the 0.4 Hz
/// high-pass (Q 0.71), decays with a time constant of 0.56 s.
pub const WK_RING_S: f64 = 5.0;

/// A floor made ready for the frequency domain.
#[derive(Debug, Clone)]
pub struct FloorSpectrum {
    /// X_k, k = 0 … M/2.
    x: Vec<Complex>,
    /// Wk(f_k)·X_k, k = 0 … M/2.
    wx: Vec<Complex>,
    /// ω_k = 2πf_k (rad/s), k = 0 … M/2.
    omega: Vec<f64>,
    /// Transform points M.
    m: usize,
    /// Record samples n.
    n: usize,
    fft: Fft,
}

/// (a_s/a_f, r/a_f) of `column` at ω (rad/s): the pan's transmissibility and the travel's
/// receptance to the floor's acceleration (s²), from (K − ω²M + jωC)·R = −M·1.
pub fn transfer(column: &SeatColumn, omega: f64) -> ((f64, f64), (f64, f64)) {
    let w2 = omega * omega;
    let r = match column.occupant.model {
        OccupantModel::Rigid => {
            let [m, c, k] = column.matrices1(0.0);
            // r = −m / (k − ω²m + jωc)
            div(
                (-m[(0, 0)], 0.0),
                (k[(0, 0)] - w2 * m[(0, 0)], omega * c[(0, 0)]),
            )
        }
        OccupantModel::OneDof => {
            let [m, c, k] = column.matrices2(0.0);
            let a = |i: usize, j: usize| (k[(i, j)] - w2 * m[(i, j)], omega * c[(i, j)]);
            let (a00, a01, a10, a11) = (a(0, 0), a(0, 1), a(1, 0), a(1, 1));
            let (b0, b1) = ((-m[(0, 0)], 0.0), (-m[(1, 1)], 0.0));
            // Cramer: r0 = (b0·a11 − a01·b1) / (a00·a11 − a01·a10)
            let det = sub(mul(a00, a11), mul(a01, a10));
            div(sub(mul(b0, a11), mul(a01, b1)), det)
        }
    };
    // a_s = a_f + r̈ = a_f·(1 − ω²·r/a_f)
    ((1.0 - w2 * r.0, -w2 * r.1), r)
}

fn mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn sub(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 - b.0, a.1 - b.1)
}

fn div(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

impl FloorSpectrum {
    /// The transform of `floor`'s record-grid samples padded with at least `ring_s` seconds
    /// of zeros (the longest ring-out of the seats it will serve, so that none wraps round
    /// onto the record); refused when it would exceed [`MAX_POINTS`].
    pub fn new(floor: &Floor, ring_s: f64) -> Result<Self, InputError> {
        let samples: Vec<f64> = floor.a.iter().step_by(floor.factor).copied().collect();
        let n = samples.len();
        let pad = (ring_s.max(0.0) / floor.h).ceil();
        if !(pad.is_finite() && pad < MAX_POINTS as f64) {
            return Err(InputError::new(
                "floor",
                msg!(
                    "a ring-out of {ring_s} s needs more than {MAX_POINTS} points: use the \
                     time-domain map",
                    // Four significant figures: a seat with next to no damping rings for
                    // years, which in full would be a number of twenty digits.
                    ring_s = format!("{:.4}", Sig4(ring_s)),
                    MAX_POINTS = MAX_POINTS
                ),
            ));
        }
        let m = n.saturating_add(pad as usize).next_power_of_two();
        if m > MAX_POINTS {
            return Err(InputError::new(
                "floor",
                msg!(
                    "{n} samples need a transform of {m} points, more than {MAX_POINTS}: use \
                     the time-domain map",
                    n = n,
                    m = m,
                    MAX_POINTS = MAX_POINTS
                ),
            ));
        }
        let mean = samples.iter().sum::<f64>() / n.max(1) as f64;
        let mut z = vec![Complex::default(); m];
        for (z, v) in z.iter_mut().zip(&samples) {
            z.re = v - mean;
        }
        let fft = Fft::new(m);
        fft.transform(&mut z, false);
        z.truncate(m / 2 + 1);
        let df = 1.0 / (m as f64 * floor.h);
        let f: Vec<f64> = (0..z.len()).map(|k| k as f64 * df).collect();
        let wx = z
            .iter()
            .zip(&f)
            .map(|(x, &f)| {
                let w = analog_response(Weighting::Wk, f);
                Complex::new(x.re * w.re - x.im * w.im, x.re * w.im + x.im * w.re)
            })
            .collect();
        Ok(Self {
            x: z,
            wx,
            omega: f.iter().map(|f| 2.0 * std::f64::consts::PI * f).collect(),
            m,
            n,
            fft,
        })
    }

    /// The seat's a_w (m/s²) and largest travel |r| (m) over the record's instants, for a
    /// linear `column` (its end stops ignored): one inverse FFT.
    pub fn aw_and_travel(&self, column: &SeatColumn) -> (f64, f64) {
        let m = self.m;
        let mut z = vec![Complex::default(); m];
        let half = m / 2;
        for k in 0..=half {
            let (t, r) = transfer(column, self.omega[k]);
            let (x, wx) = (self.x[k], self.wx[k]);
            // A = R·X (travel), B = T·Wk·X (weighted seat acceleration)
            let a = (x.re * r.0 - x.im * r.1, x.re * r.1 + x.im * r.0);
            let b = (wx.re * t.0 - wx.im * t.1, wx.re * t.1 + wx.im * t.0);
            if k == 0 || k == half {
                // real signals: these bins are real
                z[k] = Complex::new(a.0, b.0);
            } else {
                // Z_k = A_k + jB_k; Z_{M−k} = conj(A_k) + j·conj(B_k)
                z[k] = Complex::new(a.0 - b.1, a.1 + b.0);
                z[m - k] = Complex::new(a.0 + b.1, b.0 - a.1);
            }
        }
        self.fft.transform(&mut z, true);
        let scale = 1.0 / m as f64;
        let (mut sq, mut travel) = (0.0f64, 0.0f64);
        for c in &z[..self.n] {
            travel = travel.max(c.re.abs());
            sq += c.im * c.im;
        }
        ((sq / self.n as f64).sqrt() * scale, travel * scale)
    }
}

/// A number with four significant figures, in exponent form outside 0.001 ..< 100 000
/// (`format!("{:.4}", Sig4(x))`; the precision is the figures' count).
struct Sig4(f64);

impl std::fmt::Display for Sig4 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let x = self.0;
        let figures = f.precision().unwrap_or(4).max(1);
        if x == 0.0 || !x.is_finite() {
            return write!(f, "{x}");
        }
        let exp = x.abs().log10().floor() as i32;
        if (-3..=4).contains(&exp) {
            let decimals = (figures as i32 - 1 - exp).max(0) as usize;
            write!(f, "{x:.decimals$}")
        } else {
            write!(f, "{x:.prec$e}", prec = figures - 1)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Sig4;

    #[test]
    fn four_figures_with_an_exponent_only_for_huge_or_tiny_numbers() {
        let f = |x: f64| format!("{:.4}", Sig4(x));
        assert_eq!(f(150.0), "150.0");
        assert_eq!(f(2.5), "2.500");
        assert_eq!(f(-0.01234), "-0.01234");
        assert_eq!(f(1_234_567.0), "1.235e6");
        assert_eq!(f(3.2e19), "3.200e19");
        assert_eq!(f(1.234_5e-4), "1.234e-4");
        assert_eq!(f(0.0), "0");
        assert_eq!(f(f64::INFINITY), "inf");
    }
}
