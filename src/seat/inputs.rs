//! Standard seat-test inputs: the vertical floor accelerations of ISO 7096 (earth-moving
//! machinery, EM), EN 13490 (industrial trucks, IT) and ISO 5007 (agricultural tractors,
//! AG) as tabulated in MODEL.md (after ISVR's HVLab `hvtestsignal`), made into seeded,
//! reproducible floor records.
//!
//! - PSD: G·|HP(f)|²·|LP(f)|² with Butterworth magnitudes |HP|² = (f/f_h)^(2n)/(1 +
//!   (f/f_h)^(2n)) and |LP|² = 1/(1 + (f/f_l)^(2m)), scaled by s so that its integral over
//!   the class's band is the target r.m.s. squared; zero outside the band ([`InputClass::psd`]).
//! - Record: N = 2^p ≥ the number of samples; every FFT bin f_k = k·rate/N inside the band
//!   gets the amplitude √(2·PSD(f_k)·Δf) (deterministic, so the periodogram over the period
//!   is the PSD) and a phase 2π·u, u uniform from the seeded xoshiro256** of the random road;
//!   one inverse FFT ([`crate::road`]'s, twiddles from `libm`) gives the period, of which the
//!   record is the first samples, finally scaled to the target r.m.s. exactly (a record
//!   shorter than the period holds the band's power only on average).
//! - Identical on every platform: integer random numbers, `libm` trigonometry, IEEE
//!   arithmetic (the same argument as the random road's).

use crate::error::InputError;
use crate::msg;
use crate::road::fft::{Complex, Fft};
use crate::road::random::Xoshiro256;

/// Most samples of a generated record (2²², e.g. 70 min at 1 kHz).
pub const MAX_INPUT_SAMPLES: usize = 1 << 22;

/// Length of a standard input unless told (s): `ridelab seat --input` and the page's
/// "Standard input". Default 120.
pub const DEFAULT_DURATION_S: f64 = 120.0;

/// Seed of a standard input unless told. Default 1.
pub const DEFAULT_SEED: u64 = 1;

/// Sample rate of a standard input unless told (Hz). Default 200.
pub const DEFAULT_RATE_HZ: f64 = 200.0;

/// One class of MODEL.md's table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClassSpec {
    /// Name (`EM1`, …).
    pub name: &'static str,
    /// Other names of the same input (`IT3` for `EM4`).
    pub alias: Option<&'static str>,
    /// High-pass Butterworth order n.
    pub hp_order: i32,
    /// High-pass corner f_h (Hz).
    pub hp_hz: f64,
    /// Low-pass Butterworth order m.
    pub lp_order: i32,
    /// Low-pass corner f_l (Hz).
    pub lp_hz: f64,
    /// Scale G ((m/s²)²/Hz).
    pub g: f64,
    /// Target r.m.s. over the band (m/s²).
    pub target_rms: f64,
    /// Band (Hz).
    pub band: (f64, f64),
}

const fn spec(
    name: &'static str,
    alias: Option<&'static str>,
    hp: (i32, f64),
    lp: (i32, f64),
    g: f64,
    target_rms: f64,
    hi: f64,
) -> ClassSpec {
    ClassSpec {
        name,
        alias,
        hp_order: hp.0,
        hp_hz: hp.1,
        lp_order: lp.0,
        lp_hz: lp.1,
        g,
        target_rms,
        band: (0.89, hi),
    }
}

/// MODEL.md's table (EM7 left out: its scale and target disagree in the source).
pub const CLASSES: [ClassSpec; 13] = [
    spec("EM1", None, (4, 1.5), (4, 2.5), 2.82, 1.71, 11.22),
    spec("EM2", None, (4, 1.5), (4, 3.0), 2.72, 2.05, 11.22),
    spec("EM3", None, (4, 1.5), (4, 3.0), 1.93, 1.73, 11.22),
    spec("EM4", Some("IT3"), (4, 1.5), (4, 3.0), 0.60, 0.96, 11.22),
    spec("EM5", None, (4, 1.5), (1, 3.5), 1.11, 1.94, 17.78),
    spec("EM6", None, (2, 6.5), (2, 9.0), 0.79, 1.65, 17.78),
    spec("EM8", Some("IT2"), (4, 3.0), (2, 3.0), 1.45, 1.05, 17.78),
    spec("EM9", None, (4, 3.5), (2, 4.0), 2.10, 1.63, 17.78),
    spec("IT1", None, (4, 4.5), (2, 5.0), 1.66, 1.58, 17.78),
    spec("IT4", None, (4, 1.5), (4, 3.0), 1.64, 1.59, 17.78),
    spec("AG1", None, (8, 3.0), (8, 3.5), 9.25, 2.26, 11.22),
    spec("AG2", None, (8, 2.1), (8, 2.6), 7.22, 1.94, 11.22),
    spec("AG3", None, (8, 1.95), (8, 2.45), 5.85, 1.74, 11.22),
];

/// A standard input class.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputClass {
    /// Its row of the table.
    pub spec: ClassSpec,
    /// The scale s that brings the band's power to the target r.m.s. squared.
    pub scale: f64,
}

/// Points of the midpoint rule for the band integral.
const BAND_POINTS: usize = 20_000;

impl InputClass {
    /// The class called `name` (`EM1` … `AG3`, `IT2`/`IT3` as aliases; case ignored); the
    /// refusal names `field` and lists the classes.
    pub fn from_name(field: &str, name: &str) -> Result<Self, InputError> {
        let n = name.trim();
        let spec = CLASSES
            .iter()
            .find(|c| {
                c.name.eq_ignore_ascii_case(n) || c.alias.is_some_and(|a| a.eq_ignore_ascii_case(n))
            })
            .ok_or_else(|| {
                InputError::new(
                    field,
                    msg!(
                        "unknown standard input '{name}' ({value}, IT2, IT3)",
                        name = name,
                        value = CLASSES
                            .iter()
                            .map(|c| c.name)
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )
            })?;
        Ok(Self::of(*spec))
    }

    /// The class of a table row.
    pub fn of(spec: ClassSpec) -> Self {
        let (lo, hi) = spec.band;
        let df = (hi - lo) / BAND_POINTS as f64;
        let power: f64 = (0..BAND_POINTS)
            .map(|i| shape(&spec, lo + (i as f64 + 0.5) * df) * df)
            .sum();
        Self {
            spec,
            scale: spec.target_rms * spec.target_rms / power,
        }
    }

    /// The unscaled shape G·|HP(f)|²·|LP(f)|² ((m/s²)²/Hz).
    pub fn shape(&self, f_hz: f64) -> f64 {
        shape(&self.spec, f_hz)
    }

    /// The class's one-sided PSD ((m/s²)²/Hz): s·G·|HP|²·|LP|² inside the band, 0 outside.
    pub fn psd(&self, f_hz: f64) -> f64 {
        let (lo, hi) = self.spec.band;
        if (lo..=hi).contains(&f_hz) {
            self.scale * self.shape(f_hz)
        } else {
            0.0
        }
    }

    /// A floor record of `duration_s` s at `rate_hz` (samples at k/rate, k = 0 … ⌊duration·rate⌋),
    /// from `seed`. Refused: a rate whose Nyquist frequency is not above the band, a record
    /// shorter than 1 s or longer than [`MAX_INPUT_SAMPLES`].
    pub fn generate(
        &self,
        duration_s: f64,
        rate_hz: f64,
        seed: u64,
    ) -> Result<Vec<f64>, InputError> {
        let (lo, hi) = self.spec.band;
        if !(rate_hz.is_finite() && rate_hz > 2.0 * hi) {
            return Err(InputError::new(
                "--rate",
                msg!(
                    "{rate_hz} Hz: must be above {value} Hz, twice the top of {name}'s band ({lo}–{hi} Hz)",
                    rate_hz = rate_hz,
                    value = 2.0 * hi,
                    name = self.spec.name,
                    lo = lo,
                    hi = hi
                ),
            ));
        }
        if !(duration_s.is_finite() && duration_s >= 1.0) {
            return Err(InputError::new(
                "--duration",
                msg!(
                    "{duration_s} s: must be at least 1 s",
                    duration_s = duration_s
                ),
            ));
        }
        let samples = duration_s * rate_hz + 1.0;
        if samples > MAX_INPUT_SAMPLES as f64 {
            return Err(InputError::new(
                "--duration",
                msg!(
                    "{duration_s} s at {rate_hz} Hz is {samples} samples, more than \
                     {MAX_INPUT_SAMPLES}: shorten it or lower --rate",
                    duration_s = duration_s,
                    rate_hz = rate_hz,
                    samples = format!("{:.0}", samples),
                    MAX_INPUT_SAMPLES = MAX_INPUT_SAMPLES
                ),
            ));
        }
        let n = (duration_s * rate_hz * (1.0 + 1e-12)).floor() as usize + 1;
        let nfft = n.next_power_of_two().max(2);
        let df = rate_hz / nfft as f64;
        let mut rng = Xoshiro256::new(seed);
        let mut z = vec![Complex::default(); nfft];
        for k in 1..nfft / 2 {
            let f = k as f64 * df;
            let u = rng.next_f64();
            let p = self.psd(f);
            if p <= 0.0 {
                continue;
            }
            let amp = (2.0 * p * df).sqrt();
            let (s, c) = libm::sincos(2.0 * std::f64::consts::PI * u);
            z[k] = Complex::new(0.5 * amp * c, 0.5 * amp * s);
            z[nfft - k] = Complex::new(0.5 * amp * c, -0.5 * amp * s);
        }
        Fft::new(nfft).transform(&mut z, true);
        let mut x: Vec<f64> = z[..n].iter().map(|c| c.re).collect();
        let mean = x.iter().sum::<f64>() / n as f64;
        x.iter_mut().for_each(|v| *v -= mean);
        let rms = (x.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
        if rms > 0.0 {
            let g = self.spec.target_rms / rms;
            x.iter_mut().for_each(|v| *v *= g);
        }
        Ok(x)
    }

    /// The record of [`InputClass::generate`] as CSV `t,a` (s, m/s²).
    pub fn csv(&self, duration_s: f64, rate_hz: f64, seed: u64) -> Result<String, InputError> {
        let x = self.generate(duration_s, rate_hz, seed)?;
        let mut out = String::with_capacity(24 * x.len() + 8);
        out.push_str("t,a\n");
        for (k, v) in x.iter().enumerate() {
            out.push_str(&format!("{},{}\n", k as f64 / rate_hz, v));
        }
        Ok(out)
    }
}

fn shape(s: &ClassSpec, f: f64) -> f64 {
    if f <= 0.0 {
        return 0.0;
    }
    let h = power(f / s.hp_hz, 2 * s.hp_order);
    let l = power(f / s.lp_hz, 2 * s.lp_order);
    s.g * h / (1.0 + h) / (1.0 + l)
}

/// x^n by repeated multiplication (IEEE products only, the same bits on every target).
fn power(x: f64, n: i32) -> f64 {
    (0..n).fold(1.0, |acc, _| acc * x)
}
