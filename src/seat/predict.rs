//! The seat column driven by a floor: Newmark average acceleration on the floor's analysis
//! grid, refined by integer sub-steps (floor input interpolated linearly) when the column's
//! shortest period asks for it; the linear column by [`Newmark`], with an end stop by
//! [`PiecewiseNewmark`] and the [`EndStop`] element (switches located inside the step).
//!
//! Start at rest at static equilibrium (r = ṙ = 0), the acceleration consistent with the
//! floor's first sample. The seat pan's acceleration a_s = a_f + r̈ is weighted (Wk) on the
//! analysis grid as the floor is, so SEAT compares like with like.

use nalgebra::{SMatrix, SVector};
use serde::Serialize;

use super::column::SeatColumn;
use super::floor::Floor;
use crate::analysis::comfort::{Comfort, ComfortClass, ComfortMeter};
use crate::analysis::weighting::Weighting;
use crate::error::InputError;
use crate::model::piecewise::{EndStop, FREE, Piecewise};
use crate::solver::newmark::{Newmark, State};
use crate::solver::nonlinear::PiecewiseNewmark;

/// Steps per shortest period of the column (its stop engaged) below which the analysis step
/// is divided into sub-steps.
pub const STEPS_PER_PERIOD: f64 = 50.0;

/// Most sub-steps per analysis step.
pub const MAX_SUBSTEPS: usize = 1000;

/// What the prediction gives.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Prediction {
    /// ISO 2631-1 figures of the seat pan (Wk); `peak` is of |a_s| at the record's samples.
    pub seat: Comfort,
    /// Largest |r|, the seat's travel over the floor (m).
    pub travel_max_m: f64,
    /// Times the end stop was met (each entry into a stop from free travel).
    pub end_stop_hits: usize,
    /// Sub-steps per analysis step.
    pub substeps: usize,
}

/// One sample of the predicted time history, on the analysis grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Index on the analysis grid (t = index·dt).
    pub index: usize,
    /// Floor acceleration a_f (m/s²).
    pub a_floor: f64,
    /// Seat pan acceleration a_s (m/s²).
    pub a_seat: f64,
    /// Travel r (m).
    pub travel: f64,
}

/// Sub-steps per analysis step `dt` for `column`.
pub fn substeps(column: &SeatColumn, dt: f64) -> usize {
    let n = (STEPS_PER_PERIOD * dt / column.shortest_period()).ceil();
    if n.is_finite() && n > 1.0 {
        (n as usize).min(MAX_SUBSTEPS)
    } else {
        1
    }
}

/// Predicts the seat on `floor`; `sink` sees every analysis-grid sample.
pub fn predict(
    column: &SeatColumn,
    floor: &Floor,
    mut sink: impl FnMut(Sample),
) -> Result<Prediction, InputError> {
    predict_dyn(column, floor, &mut sink)
}

/// [`predict`] with the sink behind a pointer: one copy of the integrator for every caller
/// (each closure type would make its own, ~10 KB of wasm each), at one indirect call a sample.
fn predict_dyn(
    column: &SeatColumn,
    floor: &Floor,
    sink: &mut dyn FnMut(Sample),
) -> Result<Prediction, InputError> {
    column.validate()?;
    if column.dofs() == 1 {
        // The rigid column as the 2-DOF one with a second, unloaded DOF of its own (unit mass,
        // no spring, no damper, no load): it stays at rest and the pan's equations are the
        // 1-DOF's, term for term (products with exact zeros add nothing), so one copy of the
        // integrator serves both occupants (the page's bundle carries one).
        let [m1, c1, k1] = column.matrices1(0.0);
        let m = SMatrix::<f64, 2, 2>::new(m1[(0, 0)], 0.0, 0.0, 1.0);
        let c = SMatrix::<f64, 2, 2>::new(c1[(0, 0)], 0.0, 0.0, 0.0);
        let k = SMatrix::<f64, 2, 2>::new(k1[(0, 0)], 0.0, 0.0, 0.0);
        run::<2>(column, floor, m, c, k, 1, sink)
    } else {
        let [m, c, k] = column.matrices2(0.0);
        run::<2>(column, floor, m, c, k, 2, sink)
    }
}

/// The seat's figures and travel accumulated over the run.
struct Tally {
    meter: ComfortMeter,
    factor: usize,
    peak: f64,
    travel: f64,
    hits: usize,
}

impl Tally {
    fn push(&mut self, i: usize, a_seat: f64) {
        self.meter.push(a_seat);
        if i.is_multiple_of(self.factor) {
            self.peak = self.peak.max(a_seat.abs());
        }
    }

    fn finish(&self, substeps: usize) -> Prediction {
        let mut seat = self.meter.finish();
        seat.peak = self.peak;
        seat.peak_class = ComfortClass::of(self.peak);
        Prediction {
            seat,
            travel_max_m: self.travel,
            end_stop_hits: self.hits,
            substeps,
        }
    }
}

fn run<const N: usize>(
    column: &SeatColumn,
    floor: &Floor,
    m: SMatrix<f64, N, N>,
    c: SMatrix<f64, N, N>,
    k: SMatrix<f64, N, N>,
    loaded: usize,
    sink: &mut dyn FnMut(Sample),
) -> Result<Prediction, InputError> {
    let a = &floor.a;
    let dt = floor.dt;
    let nsub = substeps(column, dt);
    let hs = dt / nsub as f64;
    // The floor loads the first `loaded` DOFs (G = −M·1 over them).
    let mut g = SeatColumn::load(&m);
    g.iter_mut().skip(loaded).for_each(|x| *x = 0.0);
    let mut tally = Tally {
        meter: ComfortMeter::new(Weighting::Wk, dt)?,
        factor: floor.factor,
        peak: 0.0,
        travel: 0.0,
        hits: 0,
    };
    let mut s = State::<N>::rest();
    s.a = g * a[0];
    s.a.iter_mut()
        .zip(m.diagonal().iter())
        .for_each(|(x, mi)| *x /= mi);
    let mut emit = |i: usize, s: &State<N>, tally: &mut Tally| {
        let a_seat = a[i] + s.a[0];
        tally.push(i, a_seat);
        sink(Sample {
            index: i,
            a_floor: a[i],
            a_seat,
            travel: s.d[0],
        });
    };
    emit(0, &s, &mut tally);
    // The floor between analysis samples i and i + 1, at fraction u.
    let at = |i: usize, u: f64| a[i] + u * (a[i + 1] - a[i]);
    match column.seat_stroke {
        None => {
            let nm = Newmark::new(m, c, k, hs)?;
            let gain = nm.load_gain() * g;
            for i in 0..a.len() - 1 {
                for j in 1..=nsub {
                    let af = at(i, j as f64 / nsub as f64);
                    nm.step_premultiplied(&mut s, &(gain * af));
                    tally.travel = tally.travel.max(s.d[0].abs());
                }
                emit(i + 1, &s, &mut tally);
            }
        }
        Some(stroke) => {
            let mut b = SVector::<f64, N>::zeros();
            b[0] = 1.0;
            let stop = Piecewise::<N, 1>::Stop(EndStop::new(
                b,
                stroke,
                column.k_seat_stop,
                "seat end stop",
            ));
            let gm = SMatrix::<f64, N, 1>::from_column_slice(g.as_slice());
            let w0 = SVector::<f64, 1>::new(a[0]);
            let mut nm =
                PiecewiseNewmark::new(m, c, k, gm, vec![stop], &s.d, &s.v, &w0, hs, 0.5, 0.25)?;
            s.a = nm.acceleration(&s.d, &s.v, &w0);
            let mut hits = 0usize;
            for i in 0..a.len() - 1 {
                for j in 1..=nsub {
                    let t0 = (i as f64 + (j - 1) as f64 / nsub as f64) * dt;
                    let w1 = SVector::<f64, 1>::new(at(i, j as f64 / nsub as f64));
                    let inputs = |t: f64| {
                        let u = ((t / dt) - i as f64).clamp(0.0, 1.0);
                        SVector::<f64, 1>::new(at(i, u))
                    };
                    nm.step(&mut s, t0, &w1, inputs, |sw| {
                        if sw.from == FREE {
                            hits += 1;
                        }
                    })?;
                    tally.travel = tally.travel.max(s.d[0].abs());
                }
                emit(i + 1, &s, &mut tally);
            }
            tally.hits = hits;
        }
    }
    Ok(tally.finish(nsub))
}
