//! The paper's linear model: a premultiplied Newmark loop, the effective stiffness factored
//! once (in the prepared run), each step a few fixed-size products and one row (the
//! predictors carried from step to step with the fused kernel, [`Newmark::step_carried`]).

use nalgebra::SMatrix;

use crate::error::InputError;
use crate::model::assembly::Assembly;
use crate::pipeline::forces::{ElementForces, fill_row};
use crate::pipeline::plan::Plan;
use crate::pipeline::row::{NCOL, Observer, wheel_inputs};
use crate::road::Road;
use crate::solver::newmark::{Newmark, State};

/// Runs the linear model `asm` over `road` by `plan` (front-to-rear axle distance
/// `wheelbase`, m) with its factored integrator `nm`, handing each row to `observer`.
pub(crate) fn run<O: Observer>(
    asm: &Assembly,
    road: &Road,
    plan: &Plan,
    wheelbase: f64,
    nm: &Newmark<8>,
    observer: &mut O,
) -> Result<(), InputError> {
    // The load is K_g u + C_g u̇; premultiply by the Newmark load gain once.
    let gk: SMatrix<f64, 8, 4> = nm.load_gain() * asm.kg;
    let gc: SMatrix<f64, 8, 4> = nm.load_gain() * asm.cg;
    let speed = plan.speed;
    let inertia = [asm.m[(0, 0)], asm.m[(1, 1)], asm.m[(2, 2)], asm.m[(3, 3)]];
    let forces = ElementForces::new(asm);

    let (u0, ud0) = wheel_inputs(road, 0.0, wheelbase, speed);
    let f0 = asm.kg * nalgebra::Vector4::from(u0) + asm.cg * nalgebra::Vector4::from(ud0);
    let mut s = State::<8>::rest();
    s.a = nm.initial_acceleration(&f0, &s.d, &s.v)?;

    observer.start(plan);
    let mut row = [0.0; NCOL];
    fill_row(&mut row, 0.0, &s, &u0, &ud0, &inertia, &forces);
    observer.observe(&row);
    let lp = Loop {
        nm,
        road,
        gk: &gk,
        gc: &gc,
        wheelbase,
        inertia: &inertia,
        forces: &forces,
        plan,
    };
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU was just found to support AVX2 and FMA, the only requirements of
        // `steps_avx2` beyond those of `steps`.
        unsafe { lp.steps_avx2(&mut s, &mut row, observer) };
        return Ok(());
    }
    lp.steps(&mut s, &mut row, observer);
    Ok(())
}

/// What the step loop reads: everything is fixed for the run.
struct Loop<'a> {
    nm: &'a Newmark<8>,
    road: &'a Road,
    gk: &'a SMatrix<f64, 8, 4>,
    gc: &'a SMatrix<f64, 8, 4>,
    wheelbase: f64,
    inertia: &'a [f64; 4],
    forces: &'a ElementForces,
    plan: &'a Plan,
}

impl Loop<'_> {
    /// Steps 1 ..= plan.steps: one Newmark step and one row each. With the fused kernel
    /// ([`Newmark::is_fused`]) the predictors are carried from step to step
    /// ([`Newmark::step_carried`]: 1.29× the steps per second); without it (wasm32) each step
    /// recomputes them, which measured faster there.
    #[inline(always)]
    fn steps<O: Observer>(&self, s: &mut State<8>, row: &mut [f64; NCOL], observer: &mut O) {
        if self.nm.is_fused() {
            let mut p = self.nm.predictors(s);
            self.each_step(s, row, observer, |nm, s, g| nm.step_carried(&mut p, s, g));
        } else {
            self.each_step(s, row, observer, |nm, s, g| nm.step_premultiplied(s, g));
        }
    }

    /// The loop of [`Loop::steps`], `step` advancing the state by one step under the
    /// premultiplied load.
    #[inline(always)]
    fn each_step<O: Observer>(
        &self,
        s: &mut State<8>,
        row: &mut [f64; NCOL],
        observer: &mut O,
        mut step: impl FnMut(&Newmark<8>, &mut State<8>, &nalgebra::SVector<f64, 8>),
    ) {
        let speed = self.plan.speed;
        for n in 1..=self.plan.steps {
            let t = n as f64 * self.plan.dt;
            let (u, ud) = wheel_inputs(self.road, speed * t, self.wheelbase, speed);
            let g = self.gk * nalgebra::Vector4::from(u) + self.gc * nalgebra::Vector4::from(ud);
            step(self.nm, s, &g);
            fill_row(row, t, s, &u, &ud, self.inertia, self.forces);
            observer.observe(row);
        }
    }

    /// The same loop compiled for AVX2 and FMA: wider vectors for the matrix-vector products
    /// and the row, and the Newmark step's fused kernel inlined (it takes it on such a CPU
    /// anyway). Rust never fuses a multiply and an add by itself, so every other result is
    /// bit-for-bit that of [`Loop::steps`].
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn steps_avx2<O: Observer>(&self, s: &mut State<8>, row: &mut [f64; NCOL], observer: &mut O) {
        self.steps(s, row, observer);
    }
}
