//! Frequency response: steady-state response to a harmonic road of unit amplitude.
//!
//! Both wheel tracks see `u(t) = e^{jωt}` at the front wheels and the same input delayed by
//! wheelbase / speed at the rear, so `(K − ω²M + jωC) q = (K_g + jωC_g) u` with
//! `u = [1, e^{−jωτ}, 1, e^{−jωτ}]` (corner order fl, rl, fr, rr).

use nalgebra::{Complex, SMatrix, SVector};
use serde::Serialize;

use crate::analysis::weighting::{Weighting, magnitude};
use crate::error::{InputError, require_positive};
use crate::model::assembly::Assembly;
use crate::model::vehicle::{NDOF, Vehicle};
use crate::msg;

/// Magnitudes of the response per metre of road amplitude.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrequencyResponse {
    /// Frequencies (Hz), log-spaced.
    pub freq_hz: Vec<f64>,
    /// |z_seat / z_road| (1).
    pub seat: Vec<f64>,
    /// |z_body / z_road| (1).
    pub body: Vec<f64>,
    /// |θ / z_road| (rad/m).
    pub pitch_rad_per_m: Vec<f64>,
    /// |Wk(f)| · ω² |z_seat / z_road|: the seat's Wk-weighted acceleration (m/s² per m).
    pub seat_weighted_accel: Vec<f64>,
}

/// The largest value of one curve of a [`FrequencyResponse`] and where it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrfPeak {
    /// Frequency of the largest value (Hz).
    pub f_hz: f64,
    /// The largest value (the curve's unit).
    pub value: f64,
}

impl FrequencyResponse {
    /// The largest finite value of `curve` (one of this response's curves, sampled at
    /// `freq_hz`) and its frequency, at the sampled points; `None` for an empty or all
    /// non-finite curve.
    pub fn peak(&self, curve: &[f64]) -> Option<FrfPeak> {
        self.freq_hz
            .iter()
            .zip(curve)
            .filter(|(_, v)| v.is_finite())
            .fold(None, |best: Option<FrfPeak>, (&f_hz, &value)| match best {
                Some(b) if b.value >= value => Some(b),
                _ => Some(FrfPeak { f_hz, value }),
            })
    }
}

type C8 = SMatrix<Complex<f64>, NDOF, NDOF>;

/// The complex response q (per unit road amplitude) at `f_hz` and `speed` (m/s).
pub fn response_at(
    asm: &Assembly,
    wheelbase: f64,
    speed: f64,
    f_hz: f64,
) -> Option<[Complex<f64>; NDOF]> {
    let w = std::f64::consts::TAU * f_hz;
    let tau = wheelbase / speed;
    let delay = Complex::from_polar(1.0, -w * tau);
    let u = [Complex::new(1.0, 0.0), delay, Complex::new(1.0, 0.0), delay];
    let a: C8 =
        C8::from_fn(|i, j| Complex::new(asm.k[(i, j)] - w * w * asm.m[(i, j)], w * asm.c[(i, j)]));
    let mut rhs = SVector::<Complex<f64>, NDOF>::zeros();
    for i in 0..NDOF {
        for (c, uc) in u.iter().enumerate() {
            rhs[i] += Complex::new(asm.kg[(i, c)], w * asm.cg[(i, c)]) * uc;
        }
    }
    let q = a.lu().solve(&rhs)?;
    let mut out = [Complex::new(0.0, 0.0); NDOF];
    out.copy_from_slice(q.as_slice());
    Some(out)
}

/// The frequency response of `vehicle` at `speed_kmh` over `points` log-spaced frequencies
/// from `fmin` to `fmax` (Hz).
pub fn frequency_response(
    vehicle: &Vehicle,
    speed_kmh: f64,
    fmin: f64,
    fmax: f64,
    points: usize,
) -> Result<FrequencyResponse, InputError> {
    vehicle.validate()?;
    require_positive("speed_kmh", speed_kmh)?;
    require_positive("fmin", fmin)?;
    require_positive("fmax", fmax)?;
    if fmax <= fmin {
        return Err(InputError::new(
            "fmax",
            msg!(
                "must be above fmin ({fmin} Hz), got {fmax} Hz",
                fmin = fmin,
                fmax = fmax
            ),
        ));
    }
    if !(2..=100_000).contains(&points) {
        return Err(InputError::new(
            "points",
            msg!(
                "must be between 2 and 100000 (got {points})",
                points = points
            ),
        ));
    }
    let asm = Assembly::new(vehicle);
    let speed = speed_kmh / 3.6;
    let mut out = FrequencyResponse {
        freq_hz: Vec::with_capacity(points),
        seat: Vec::with_capacity(points),
        body: Vec::with_capacity(points),
        pitch_rad_per_m: Vec::with_capacity(points),
        seat_weighted_accel: Vec::with_capacity(points),
    };
    let ratio = (fmax / fmin).ln();
    for i in 0..points {
        let f = fmin * (ratio * i as f64 / (points - 1) as f64).exp();
        let q = response_at(&asm, vehicle.wheelbase(), speed, f).ok_or_else(|| {
            InputError::new("frequency", msg!("singular system at {f} Hz", f = f))
        })?;
        let w = std::f64::consts::TAU * f;
        out.freq_hz.push(f);
        out.seat.push(q[0].norm());
        out.body.push(q[1].norm());
        out.pitch_rad_per_m.push(q[2].norm());
        out.seat_weighted_accel
            .push(magnitude(Weighting::Wk, f) * w * w * q[0].norm());
    }
    Ok(out)
}
