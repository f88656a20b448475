//! The run with tyres that can leave the road and end stops: the piecewise-linear Newmark
//! solver, each switch located inside its step and handed to the observer, rows on the grid
//! t = n·dt as in the linear run.

use nalgebra::SMatrix;

use crate::error::InputError;
use crate::model::assembly::Assembly;
use crate::model::assembly::ElementKind;
use crate::model::piecewise::{Piecewise, element_column, vehicle_elements};
use crate::model::vehicle::Vehicle;
use crate::pipeline::forces::{ElementForces, fill_row};
use crate::pipeline::plan::Plan;
use crate::pipeline::row::{COL_ELEMENT, ContactEvent, NCOL, Observer, wheel_inputs};
use crate::pipeline::scenario::Scenario;
use crate::road::Road;
use crate::solver::newmark::State;
use crate::solver::nonlinear::PiecewiseNewmark;

/// Road heights and rates at time `t`, stacked (fl, rl, fr, rr, then their rates): the
/// inputs of the piecewise solver.
#[inline(always)]
fn stacked_inputs(road: &Road, t: f64, wheelbase: f64, speed: f64) -> nalgebra::SVector<f64, 8> {
    let (u, ud) = wheel_inputs(road, speed * t, wheelbase, speed);
    nalgebra::SVector::<f64, 8>::from([u[0], u[1], u[2], u[3], ud[0], ud[1], ud[2], ud[3]])
}

/// The run with tyres that can leave the road and end stops: the piecewise-linear Newmark
/// solver, switches located inside each step and handed to the observer; rows on the grid.
pub(crate) fn run<O: Observer>(
    vehicle: &Vehicle,
    scenario: &Scenario,
    asm: &Assembly,
    road: &Road,
    plan: &Plan,
    observer: &mut O,
) -> Result<(), InputError> {
    let listed = vehicle_elements(vehicle, asm);
    let kinds: Vec<ElementKind> = listed.iter().map(|(k, _)| *k).collect();
    let elements: Vec<Piecewise<8, 8>> = listed.iter().map(|(_, e)| *e).collect();
    let mut g = SMatrix::<f64, 8, 8>::zeros();
    g.fixed_columns_mut::<4>(0).copy_from(&asm.kg);
    g.fixed_columns_mut::<4>(4).copy_from(&asm.cg);
    let (wheelbase, speed, dt) = (vehicle.wheelbase(), plan.speed, plan.dt);
    let inputs = |t: f64| stacked_inputs(road, t, wheelbase, speed);
    let mut s = State::<8>::rest();
    let w0 = inputs(0.0);
    let mut pn = PiecewiseNewmark::new(
        asm.m,
        asm.c,
        asm.k,
        g,
        elements.clone(),
        &s.d,
        &s.v,
        &w0,
        dt,
        scenario.gamma,
        scenario.beta,
    )?;
    s.a = pn.acceleration(&s.d, &s.v, &w0);
    let lp = PiecewiseLoop {
        road,
        wheelbase,
        inertia: [asm.m[(0, 0)], asm.m[(1, 1)], asm.m[(2, 2)], asm.m[(3, 3)]],
        forces: ElementForces::new(asm),
        columns: kinds.iter().map(|k| element_column(*k)).collect(),
        kinds,
        elements,
        plan,
    };
    observer.start(plan);
    let mut row = [0.0; NCOL];
    lp.fill(&mut row, 0.0, &s, &w0, pn.pieces());
    observer.observe(&row);
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU was just found to support AVX2, the only requirement of
        // `steps_avx2` beyond those of `steps`.
        return unsafe { lp.steps_avx2(&mut pn, &mut s, &mut row, observer) };
    }
    lp.steps(&mut pn, &mut s, &mut row, observer)
}

/// What the piecewise step loop reads: everything is fixed for the run.
struct PiecewiseLoop<'a> {
    road: &'a Road,
    wheelbase: f64,
    inertia: [f64; 4],
    forces: ElementForces,
    /// Per piecewise element: what it acts on, the element itself and the index of its
    /// force column.
    kinds: Vec<ElementKind>,
    elements: Vec<Piecewise<8, 8>>,
    columns: Vec<usize>,
    plan: &'a Plan,
}

impl PiecewiseLoop<'_> {
    /// Steps 1 ..= plan.steps: one piecewise Newmark step (its switches handed to the
    /// observer) and one row each.
    #[inline(always)]
    fn steps<O: Observer>(
        &self,
        pn: &mut PiecewiseNewmark<8, 8, Piecewise<8, 8>>,
        s: &mut State<8>,
        row: &mut [f64; NCOL],
        observer: &mut O,
    ) -> Result<(), InputError> {
        let (dt, speed) = (self.plan.dt, self.plan.speed);
        let inputs = |t: f64| stacked_inputs(self.road, t, self.wheelbase, speed);
        for n in 1..=self.plan.steps {
            let t = n as f64 * dt;
            let w1 = inputs(t);
            pn.step(s, (n - 1) as f64 * dt, &w1, inputs, |sw| {
                observer.switch(&ContactEvent {
                    t: sw.t,
                    element: self.kinds[sw.element],
                    from: self.elements[sw.element].state(sw.from),
                    to: self.elements[sw.element].state(sw.to),
                });
            })?;
            self.fill(row, t, s, &w1, pn.pieces());
            observer.observe(row);
        }
        Ok(())
    }

    /// The same loop compiled for AVX2 (no fused multiply-add: the results of
    /// [`PiecewiseLoop::steps`] bit for bit).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn steps_avx2<O: Observer>(
        &self,
        pn: &mut PiecewiseNewmark<8, 8, Piecewise<8, 8>>,
        s: &mut State<8>,
        row: &mut [f64; NCOL],
        observer: &mut O,
    ) -> Result<(), InputError> {
        self.steps(pn, s, row, observer)
    }

    /// One row: the linear row, then each piecewise element's column as it really is.
    #[inline(always)]
    fn fill(
        &self,
        row: &mut [f64; NCOL],
        t: f64,
        s: &State<8>,
        w: &nalgebra::SVector<f64, 8>,
        pieces: &[u8],
    ) {
        let u = [w[0], w[1], w[2], w[3]];
        let ud = [w[4], w[5], w[6], w[7]];
        fill_row(row, t, s, &u, &ud, &self.inertia, &self.forces);
        for (i, e) in self.elements.iter().enumerate() {
            let col = COL_ELEMENT + self.columns[i];
            row[col] = e.column_force(pieces[i], &s.d, row[col]);
        }
    }
}
