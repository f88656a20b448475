//! ISO 2631-1 Annex A frequency weightings Wk and Wd: the analog magnitude and a cheap
//! digital filter (cascade of second-order sections) for the simulation loop.
//!
//! Each weighting is the product of analog stages (s the Laplace variable, ωᵢ = 2πfᵢ):
//!
//! ```text
//! Hh = s² / (s² + ω1 s/Q1 + ω1²)                       high-pass    f1 = 0.4 Hz,  Q1 = 1/√2
//! Hl = ω2² / (s² + ω2 s/Q2 + ω2²)                      low-pass     f2 = 100 Hz,  Q2 = 1/√2
//! Ht = (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²)           a-v transition
//! Hs = (s² + ω5 s/Q5 + ω5²) / (s² + ω6 s/Q6 + ω6²)     upward step (Wk only)
//! ```
//!
//! Wk (vertical, seated): f3 = f4 = 12.5 Hz, Q4 = 0.63, f5 = 2.37 Hz, Q5 = 0.91,
//! f6 = 3.35 Hz, Q6 = 0.91. Wd (horizontal): f3 = f4 = 2 Hz, Q4 = 0.63, no upward step.
//!
//! # Discretisation
//!
//! Every analog stage becomes one biquad by the bilinear transform
//! `s = c (1 − z⁻¹)/(1 + z⁻¹)` with `c = ωp / tan(ωp T/2)`, pre-warped at the stage's
//! characteristic frequency `fp` so that the digital response equals the analog one exactly
//! at `fp`: f1 for the high-pass, f3 for the a-v transition, √(f5 f6) for the upward step and
//! f2 for the low-pass. The pre-warp frequency is clamped to `0.45 fs`, which only matters for
//! the 100 Hz low-pass when fs < 222 Hz: `tan(π fp/fs)` then stays finite (≈ 6.3) instead of
//! blowing up at fs = 2 f2, and the digital low-pass pole lands below Nyquist, i.e. the
//! band-limiting stage becomes a slightly lower low-pass — harmless, since the sampled signal
//! holds nothing above fs/2 anyway.
//!
//! Digital against analog magnitude (largest relative departure over the band, on a log
//! grid of 400 frequencies; checked by this module's unit tests):
//!
//! | fs      | Wk 0.5–20 Hz | Wk 0.5–30 Hz | Wk 0.5–80 Hz | Wd 0.5–20 Hz | Wd 0.5–30 Hz | Wd 0.5–80 Hz |
//! |---------|--------------|--------------|--------------|--------------|--------------|--------------|
//! | 300 Hz  | 0.76 %       | 2.5 %        | —            | 1.4 %        | 3.0 %        | —            |
//! | 500 Hz  | 0.26 %       | 0.84 %       | —            | 0.49 %       | 1.02 %       | —            |
//! | 1 kHz   | 0.064 %      | 0.20 %       | 1.4 %        | 0.12 %       | 0.25 %       | 1.4 %        |
//! | 10 kHz  | 0.0006 %     | 0.002 %      | 0.014 %      | 0.0012 %     | 0.0025 %     | 0.014 %      |
//!
//! The departure comes from the a-v transition stage: its 1/f slope above f3 is read on the bilinear
//! frequency axis, compressed by tan(πf/fs)/(πf/fs) relative to the pre-warp point, so it
//! grows like (f/fs)²; Wd, whose slope starts at 2 Hz, departs a little more than Wk. A
//! magnitude-matched design (exact pole mapping plus a fitted numerator) could do better
//! near Nyquist, but at the simulator's rates (≥ 300 Hz) the bilinear error is within the
//! figures above, the sections stay textbook-simple, and the filter is unconditionally stable.

use nalgebra::Complex;

use crate::error::{InputError, require_positive};
use crate::msg;

/// One of the ISO 2631-1 principal frequency weightings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Weighting {
    /// Vertical (z) acceleration of a seated person (seat surface): comfort and health.
    Wk,
    /// Horizontal (x, y) acceleration of a seated person.
    Wd,
}

/// An analog second-order section `(n2 s² + n1 s + n0) / (d2 s² + d1 s + d0)`, with the
/// frequency (Hz) at which its bilinear image is pre-warped.
#[derive(Debug, Clone, Copy)]
struct AnalogStage {
    num: [f64; 3],
    den: [f64; 3],
    prewarp_hz: f64,
}

impl AnalogStage {
    fn eval(&self, s: Complex<f64>) -> Complex<f64> {
        let n = (s * self.num[0] + self.num[1]) * s + self.num[2];
        let d = (s * self.den[0] + self.den[1]) * s + self.den[2];
        n / d
    }
}

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// High-pass and low-pass band limiting, common to Wk and Wd.
fn band_limiting() -> [AnalogStage; 2] {
    let (f1, q1) = (0.4, std::f64::consts::FRAC_1_SQRT_2);
    let (f2, q2) = (100.0, std::f64::consts::FRAC_1_SQRT_2);
    let (w1, w2) = (TWO_PI * f1, TWO_PI * f2);
    [
        AnalogStage {
            num: [1.0, 0.0, 0.0],
            den: [1.0, w1 / q1, w1 * w1],
            prewarp_hz: f1,
        },
        AnalogStage {
            num: [0.0, 0.0, w2 * w2],
            den: [1.0, w2 / q2, w2 * w2],
            prewarp_hz: f2,
        },
    ]
}

/// Acceleration-velocity transition `(1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²)`.
fn transition(f3: f64, f4: f64, q4: f64) -> AnalogStage {
    let (w3, w4) = (TWO_PI * f3, TWO_PI * f4);
    AnalogStage {
        num: [0.0, 1.0 / w3, 1.0],
        den: [1.0 / (w4 * w4), 1.0 / (q4 * w4), 1.0],
        prewarp_hz: f3,
    }
}

/// Upward step `(s² + ω5 s/Q5 + ω5²) / (s² + ω6 s/Q6 + ω6²)`.
fn upward_step(f5: f64, q5: f64, f6: f64, q6: f64) -> AnalogStage {
    let (w5, w6) = (TWO_PI * f5, TWO_PI * f6);
    AnalogStage {
        num: [1.0, w5 / q5, w5 * w5],
        den: [1.0, w6 / q6, w6 * w6],
        prewarp_hz: (f5 * f6).sqrt(),
    }
}

impl Weighting {
    /// The short name used by ISO 2631-1 ("Wk", "Wd").
    pub fn label(&self) -> &'static str {
        match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
        }
    }

    /// The analog stages, low-pass first (it keeps high-frequency content out of the
    /// following sections).
    fn stages(&self) -> Vec<AnalogStage> {
        let [hh, hl] = band_limiting();
        match self {
            Weighting::Wk => vec![
                hl,
                hh,
                transition(12.5, 12.5, 0.63),
                upward_step(2.37, 0.91, 3.35, 0.91),
            ],
            Weighting::Wd => vec![hl, hh, transition(2.0, 2.0, 0.63)],
        }
    }
}

/// Analog weighting magnitude |W(j2πf)| (dimensionless) at frequency `f_hz` (Hz), by exact
/// complex evaluation of the rational stage functions. |W(0)| = 0; negative frequencies give
/// the same value as positive ones.
pub fn magnitude(w: Weighting, f_hz: f64) -> f64 {
    analog_response(w, f_hz.abs()).norm()
}

/// Analog weighting W(j2πf) (complex, dimensionless) at signed frequency `f_hz` (Hz), by
/// exact evaluation of the rational stage functions: W(−f) is the conjugate of W(f).
pub fn analog_response(w: Weighting, f_hz: f64) -> Complex<f64> {
    let s = Complex::new(0.0, TWO_PI * f_hz);
    w.stages()
        .iter()
        .fold(Complex::new(1.0, 0.0), |acc, st| acc * st.eval(s))
}

/// A digital biquad `(b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²)` in transposed direct
/// form II.
#[derive(Debug, Clone, Copy)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    s1: f64,
    s2: f64,
}

impl Biquad {
    /// Bilinear transform of `st` for sampling interval `dt` (s), pre-warped at
    /// `min(st.prewarp_hz, 0.45/dt)`.
    fn bilinear(st: &AnalogStage, dt: f64) -> Self {
        let fs = 1.0 / dt;
        let fp = st.prewarp_hz.min(0.45 * fs);
        let wp = TWO_PI * fp;
        let c = wp / (wp * dt / 2.0).tan();
        let c2 = c * c;
        let [n2, n1, n0] = st.num;
        let [d2, d1, d0] = st.den;
        let a0 = d2 * c2 + d1 * c + d0;
        let a1 = 2.0 * (d0 - d2 * c2);
        let a2 = d2 * c2 - d1 * c + d0;
        let b0 = n2 * c2 + n1 * c + n0;
        let b1 = 2.0 * (n0 - n2 * c2);
        let b2 = n2 * c2 - n1 * c + n0;
        Biquad {
            b: [b0 / a0, b1 / a0, b2 / a0],
            a: [a1 / a0, a2 / a0],
            s1: 0.0,
            s2: 0.0,
        }
    }

    #[inline(always)]
    fn process(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.s1;
        self.s1 = self.b[1] * x - self.a[0] * y + self.s2;
        self.s2 = self.b[2] * x - self.a[1] * y;
        y
    }

    /// Complex response at `zinv = e^{−jωT}`.
    fn response(&self, zinv: Complex<f64>) -> Complex<f64> {
        let n = (zinv * self.b[2] + self.b[1]) * zinv + self.b[0];
        let d = (zinv * self.a[1] + self.a[0]) * zinv + 1.0;
        n / d
    }
}

/// A digital ISO 2631-1 weighting filter: one biquad per analog stage (see the module
/// documentation for the discretisation and its accuracy). Per sample it costs 4 biquads
/// (Wk) or 3 (Wd) and never allocates.
#[derive(Debug, Clone)]
pub struct WeightingFilter {
    weighting: Weighting,
    dt_s: f64,
    sections: Vec<Biquad>,
}

impl WeightingFilter {
    /// Builds the filter for sampling interval `dt_s` (s), at rest. Refuses a non-finite or
    /// non-positive `dt_s` (field "dt").
    pub fn new(w: Weighting, dt_s: f64) -> Result<Self, InputError> {
        let dt_s = require_positive("dt", dt_s)?;
        let sections = w
            .stages()
            .iter()
            .map(|st| Biquad::bilinear(st, dt_s))
            .collect::<Vec<_>>();
        if sections
            .iter()
            .any(|b| b.b.iter().chain(b.a.iter()).any(|v| !v.is_finite()))
        {
            return Err(InputError::new(
                "dt",
                msg!("{dt_s} s gives a degenerate weighting filter", dt_s = dt_s),
            ));
        }
        Ok(Self {
            weighting: w,
            dt_s,
            sections,
        })
    }

    /// The weighting this filter realises.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// The sampling interval (s).
    pub fn dt(&self) -> f64 {
        self.dt_s
    }

    /// Filters one sample (any unit; the output has the same unit).
    #[inline(always)]
    pub fn process(&mut self, x: f64) -> f64 {
        self.sections
            .iter_mut()
            .fold(x, |acc, section| section.process(acc))
    }

    /// Returns the filter to rest (all states zero).
    pub fn reset(&mut self) {
        for s in &mut self.sections {
            s.s1 = 0.0;
            s.s2 = 0.0;
        }
    }

    /// Digital magnitude |H(e^{j2πf·dt})| (dimensionless) at `f_hz` (Hz).
    pub fn response(&self, f_hz: f64) -> f64 {
        let zinv = Complex::from_polar(1.0, -TWO_PI * f_hz * self.dt_s);
        self.sections
            .iter()
            .fold(Complex::new(1.0, 0.0), |acc, s| acc * s.response(zinv))
            .norm()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Largest relative departure of the digital from the analog magnitude over
    /// [f_lo, f_hi], on a log grid of 400 points.
    fn max_departure(w: Weighting, fs: f64, f_lo: f64, f_hi: f64) -> f64 {
        let filt = WeightingFilter::new(w, 1.0 / fs).unwrap();
        (0..=400)
            .map(|i| {
                let f = f_lo * (f_hi / f_lo).powf(i as f64 / 400.0);
                (filt.response(f) / magnitude(w, f) - 1.0).abs()
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn documented_accuracy_table_holds() {
        // The figures quoted in the module documentation, with a little headroom.
        // (fs, f_hi, Wk tolerance, Wd tolerance)
        let cases = [
            (300.0, 20.0, 0.008, 0.0145),
            (300.0, 30.0, 0.026, 0.031),
            (500.0, 20.0, 0.0028, 0.0051),
            (500.0, 30.0, 0.0087, 0.0105),
            (1000.0, 30.0, 0.0021, 0.0026),
            (1000.0, 80.0, 0.0145, 0.0147),
            (10_000.0, 30.0, 0.00003, 0.00003),
            (10_000.0, 80.0, 0.00015, 0.00015),
        ];
        for (fs, f_hi, tol_k, tol_d) in cases {
            for (w, tol) in [(Weighting::Wk, tol_k), (Weighting::Wd, tol_d)] {
                let e = max_departure(w, fs, 0.5, f_hi);
                assert!(e < tol, "{w:?} fs={fs} up to {f_hi} Hz: {e}");
            }
        }
    }

    #[test]
    fn low_sample_rate_prewarp_stays_finite() {
        // fs = 150 Hz < 2 f2: the low-pass pre-warp is clamped, the filter is stable.
        let mut f = WeightingFilter::new(Weighting::Wk, 1.0 / 150.0).unwrap();
        let mut peak: f64 = 0.0;
        for i in 0..15_000 {
            let x = (TWO_PI * 5.0 * i as f64 / 150.0).sin();
            peak = peak.max(f.process(x).abs());
        }
        assert!(peak.is_finite() && peak < 1.2, "peak {peak}");
        assert!((f.response(5.0) / magnitude(Weighting::Wk, 5.0) - 1.0).abs() < 0.02);
    }

    #[test]
    fn reset_returns_to_rest() {
        let mut f = WeightingFilter::new(Weighting::Wd, 1e-3).unwrap();
        let first: Vec<f64> = (0..50).map(|i| f.process((i as f64).cos())).collect();
        f.reset();
        let again: Vec<f64> = (0..50).map(|i| f.process((i as f64).cos())).collect();
        assert_eq!(first, again);
    }

    #[test]
    fn bad_dt_refused() {
        for dt in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            let e = WeightingFilter::new(Weighting::Wk, dt).unwrap_err();
            assert_eq!(e.field, "dt");
        }
    }

    #[test]
    fn magnitude_limits() {
        assert_eq!(magnitude(Weighting::Wk, 0.0), 0.0);
        assert_eq!(
            magnitude(Weighting::Wk, 1.0),
            magnitude(Weighting::Wk, -1.0)
        );
        // Far above 100 Hz both fall off steeply (low-pass and a-v transition).
        assert!(magnitude(Weighting::Wk, 1000.0) < 0.002);
        assert!(magnitude(Weighting::Wd, 1000.0) < 0.0005);
    }
}
