//! One run: the vehicle driven over a road at constant speed, integrated by Newmark.
//!
//! The loop produces one row of [`COLUMNS`] per step and hands it to an [`Observer`]:
//! a [`Response`](crate::pipeline::response::Response) stores rows, a
//! [`Summary`](crate::pipeline::response::Summary) keeps peaks and comfort on the fly, so the
//! paper's study need not store its 600 000 steps.
//!
//! The paper's linear model runs a premultiplied Newmark loop ([`Newmark`]). When the
//! vehicle's [`Contact`] settings switch on tyres that can leave the road or end stops, the
//! run takes the piecewise-linear path ([`PiecewiseNewmark`]): the same rows on the same grid
//! t = n·dt, and every located switch handed to the observer as a [`ContactEvent`].

use nalgebra::SMatrix;

use crate::analysis::modes::Modes;
use crate::error::InputError;
use crate::model::assembly::{Assembly, ElementKind, Vec8};
use crate::model::contact::{Contact, TyreContact};
use crate::model::piecewise::{
    ElementState, Piecewise, element_column, stiffest, stop_rows, vehicle_elements,
};
use crate::model::vehicle::Vehicle;
use crate::pipeline::scenario::{MAX_STEPS, SETTLE_TIME_S, STEPS_PER_PERIOD, Scenario};
use crate::road::Road;
use crate::solver::newmark::{Newmark, State};
use crate::solver::nonlinear::PiecewiseNewmark;

/// Number of columns of a response row.
pub const NCOL: usize = 42;

/// Column names of a response row (the CLI's CSV header). SI units, radians.
///
/// Element forces are tension positive. `force_tire_*` is the tyre's dynamic force relative
/// to static, `k_t(z_w − u) + c_t(ż_w − u̇)` while it touches the road (the paper's linear tyre
/// always); a lift-off tyre off the road reads +its static load (it carries nothing).
/// `force_seat` and `force_susp_*` are the whole force the element transmits, its end stop's
/// force included.
pub const COLUMNS: [&str; NCOL] = [
    "t",
    "x_seat",
    "x_body",
    "x_pitch",
    "x_roll",
    "x_wheel_fl",
    "x_wheel_rl",
    "x_wheel_fr",
    "x_wheel_rr",
    "v_seat",
    "v_body",
    "v_pitch",
    "v_roll",
    "v_wheel_fl",
    "v_wheel_rl",
    "v_wheel_fr",
    "v_wheel_rr",
    "a_seat",
    "a_body",
    "a_pitch",
    "a_roll",
    "a_wheel_fl",
    "a_wheel_rl",
    "a_wheel_fr",
    "a_wheel_rr",
    "road_fl",
    "road_rl",
    "road_fr",
    "road_rr",
    "f_seat",
    "f_body",
    "m_pitch",
    "m_roll",
    "force_seat",
    "force_susp_fl",
    "force_susp_rl",
    "force_susp_fr",
    "force_susp_rr",
    "force_tire_fl",
    "force_tire_rl",
    "force_tire_fr",
    "force_tire_rr",
];

/// Index of the first displacement, velocity and acceleration columns.
pub const COL_X: usize = 1;
/// Index of the first velocity column.
pub const COL_V: usize = 9;
/// Index of the first acceleration column.
pub const COL_A: usize = 17;
/// Index of the first road-height column.
pub const COL_ROAD: usize = 25;
/// Index of the first inertial-force column (`f_seat`).
pub const COL_F: usize = 29;
/// Index of the first element-force column (`force_seat`).
pub const COL_ELEMENT: usize = 33;

/// Index of a column by name.
pub fn column_index(name: &str) -> Option<usize> {
    COLUMNS.iter().position(|c| *c == name)
}

/// A located switch of a tyre's contact or of an end stop, inside a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactEvent {
    /// When (s); between the rows of its step.
    pub t: f64,
    /// The element: a tyre, the seat or a strut.
    pub element: ElementKind,
    /// The state left.
    pub from: ElementState,
    /// The state entered.
    pub to: ElementState,
}

/// Receives the rows of a run, one per step, starting with t = 0.
pub trait Observer {
    /// Called once before the first row, with the resolved plan.
    fn start(&mut self, _plan: &Plan) {}
    /// One row of [`COLUMNS`].
    fn observe(&mut self, row: &[f64; NCOL]);
    /// A located switch (lift-off, landing, an end stop met or left), called before the row
    /// that ends its step. Only runs with non-linear [`Contact`] settings have any.
    fn switch(&mut self, _event: &ContactEvent) {}
}

impl<A: Observer, B: Observer> Observer for (A, B) {
    fn start(&mut self, plan: &Plan) {
        self.0.start(plan);
        self.1.start(plan);
    }
    fn observe(&mut self, row: &[f64; NCOL]) {
        self.0.observe(row);
        self.1.observe(row);
    }
    fn switch(&mut self, event: &ContactEvent) {
        self.0.switch(event);
        self.1.switch(event);
    }
}

/// The resolved integration plan of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plan {
    /// Time step (s).
    pub dt: f64,
    /// Number of steps (the run has `steps + 1` rows).
    pub steps: u64,
    /// Simulated time (s) = steps · dt.
    pub duration: f64,
    /// Speed (m/s).
    pub speed: f64,
    /// Whether dt was chosen automatically.
    pub auto_dt: bool,
    /// Static tyre loads (N, compression positive), corner order.
    pub static_tyre_loads: [f64; 4],
    /// Stretch row of the seat cushion: seat travel (m) = this · displacements.
    pub seat_stretch: [f64; 8],
    /// Tyre contact and end stops of the run.
    pub contact: Contact,
    /// Stretch rows of the seat and the struts (fl, rl, fr, rr), which may carry end stops.
    pub stop_stretch: [[f64; 8]; 5],
}

/// The automatic step (s): `STEPS_PER_PERIOD` steps per shortest natural period and per
/// shortest road feature passing at `speed` (m/s).
pub fn automatic_dt(modes: &Modes, road: &Road, speed: f64) -> f64 {
    let t_mode = modes.shortest_period();
    let t_road = road.shortest_feature() / speed;
    t_mode.min(t_road) / STEPS_PER_PERIOD
}

/// The default duration (s): until the rear axle clears the last road feature, plus 3 s.
pub fn automatic_duration(vehicle: &Vehicle, road: &Road, speed: f64) -> f64 {
    let (_, end) = road.extent();
    (end.max(0.0) + vehicle.wheelbase()) / speed + SETTLE_TIME_S
}

/// Resolves dt and the duration and checks them (step count within [`MAX_STEPS`], Newmark
/// stability). With end stops the automatic step and the stability limit follow the stiffest
/// state (every stop engaged).
pub fn plan(
    vehicle: &Vehicle,
    scenario: &Scenario,
    asm: &Assembly,
    road: &Road,
) -> Result<Plan, InputError> {
    plan_with_limit(vehicle, scenario, asm, road, MAX_STEPS)
}

/// As [`plan`], with at most `max_steps` steps. A run that would need more is refused naming
/// the setting that makes it long, and the way to change it: a fixed `dt` that is too small
/// (raise it), a fixed `duration` that is too long (shorten it), a speed so high that the
/// automatic step follows the road's narrowest feature (lower it) or so low that the car
/// takes too long to cross the road (raise it).
pub fn plan_with_limit(
    vehicle: &Vehicle,
    scenario: &Scenario,
    asm: &Assembly,
    road: &Road,
    max_steps: u64,
) -> Result<Plan, InputError> {
    scenario.validate()?;
    vehicle.contact.validate()?;
    let speed = scenario.speed_m_s();
    let modes = if vehicle.contact.is_linear() {
        Modes::of(asm)
    } else {
        Modes::of(&stiffest(asm, &vehicle.contact))
    };
    let static_tyre_loads = asm.static_tyre_loads();
    if vehicle.contact.tyre_contact == TyreContact::Liftoff
        && let Some(i) = static_tyre_loads
            .iter()
            .position(|l| l.is_nan() || *l <= 0.0)
    {
        return Err(InputError::new(
            "tyre_contact",
            format!(
                "liftoff needs every tyre loaded at rest; wheel_{} carries {:.1} N",
                crate::model::vehicle::CORNERS[i],
                static_tyre_loads[i]
            ),
        ));
    }
    let dt_modes = modes.shortest_period() / STEPS_PER_PERIOD;
    let dt = match scenario.dt {
        Some(dt) => dt,
        None => automatic_dt(&modes, road, speed),
    };
    let auto_duration = automatic_duration(vehicle, road, speed);
    let duration = scenario.duration.unwrap_or(auto_duration);
    if !(dt.is_finite() && dt > 0.0) {
        return Err(InputError::new("dt", format!("must be > 0 (got {dt})")));
    }
    // A hair below the next whole step is the same step (duration/dt rounding).
    let steps_f = (duration / dt * (1.0 - 1e-12)).ceil();
    if !steps_f.is_finite() || steps_f > max_steps as f64 {
        return Err(too_long(
            scenario, steps_f, dt, duration, dt_modes, max_steps,
        ));
    }
    let steps = (steps_f as u64).max(1);
    // Conditionally stable members of the family: ω_max·dt ≤ 1/√(γ/2 − β).
    let (g, b) = (scenario.gamma, scenario.beta);
    if b < g / 2.0 {
        let w_max = std::f64::consts::TAU / modes.shortest_period();
        let limit = 1.0 / (g / 2.0 - b).sqrt() / w_max;
        if dt > limit {
            return Err(InputError::new(
                "dt",
                format!(
                    "Newmark with γ = {g}, β = {b} is only stable for dt ≤ {limit:.3e} s on this vehicle (got {dt})"
                ),
            ));
        }
    }
    Ok(Plan {
        dt,
        steps,
        duration: steps as f64 * dt,
        speed,
        auto_dt: scenario.dt.is_none(),
        static_tyre_loads,
        seat_stretch: asm.elements[0].b.into(),
        contact: vehicle.contact,
        stop_stretch: stop_rows(asm).map(Into::into),
    })
}

/// The refusal of a run of `steps` steps of `dt` over `duration` (more than `max_steps`),
/// naming the setting to change (see [`plan_with_limit`]).
fn too_long(
    scenario: &Scenario,
    steps: f64,
    dt: f64,
    duration: f64,
    dt_modes: f64,
    max_steps: u64,
) -> InputError {
    let need = format!(
        "the run would need {steps:.4e} steps of {dt:.3e} s for {duration:.4e} s, more than the limit of {max_steps}"
    );
    let longest = max_steps as f64 * dt;
    let kmh = scenario.speed_kmh;
    let raise_dt = || {
        InputError::new(
            "dt",
            format!(
                "{need}: raise dt (at least {:.3e} s for this duration)",
                duration / max_steps as f64
            ),
        )
    };
    let shorten = || {
        InputError::new(
            "duration",
            format!("{need}: shorten the duration (at most {longest:.4e} s at this dt)"),
        )
    };
    let slow = || {
        InputError::new(
            "speed_kmh",
            format!(
                "{need}: at {kmh} km/h the car takes {duration:.4e} s to cross the road; raise the speed (or shorten the road, or set a duration)"
            ),
        )
    };
    let fast = || {
        InputError::new(
            "speed_kmh",
            format!(
                "{need}: at {kmh} km/h the automatic step follows the road's narrowest feature; lower the speed (or widen the feature, or set dt)"
            ),
        )
    };
    // Would the run fit at the vehicle's own automatic step (50 per shortest period)?
    let fits_at_modes = duration / dt_modes <= max_steps as f64;
    let slow_crossing = scenario.duration.is_none() && !fits_at_modes;
    match (scenario.dt, scenario.duration) {
        (Some(_), Some(_)) if !fits_at_modes => shorten(),
        (Some(_), _) if slow_crossing => slow(),
        (Some(_), _) => raise_dt(),
        (None, _) if dt < dt_modes && fits_at_modes => fast(),
        (None, Some(_)) => shorten(),
        (None, None) if slow_crossing => slow(),
        (None, None) => InputError::new(
            "dt",
            format!(
                "{need}: the vehicle's fastest mode sets the automatic step; set a larger dt (at least {:.3e} s)",
                duration / max_steps as f64
            ),
        ),
    }
}

/// Wheel inputs at time t: heights (m) and rates (m/s), corner order fl, rl, fr, rr.
#[inline(always)]
pub fn wheel_inputs(road: &Road, x_front: f64, wheelbase: f64, speed: f64) -> ([f64; 4], [f64; 4]) {
    let x_rear = x_front - wheelbase;
    let (fl, dfl) = road.left(x_front);
    let (rl, drl) = road.left(x_rear);
    let (fr, dfr) = road.right(x_front);
    let (rr, drr) = road.right(x_rear);
    (
        [fl, rl, fr, rr],
        [dfl * speed, drl * speed, dfr * speed, drr * speed],
    )
}

/// Runs `scenario` with `vehicle`, handing each row to `observer`. Returns the plan used.
pub fn run<O: Observer>(
    vehicle: &Vehicle,
    scenario: &Scenario,
    observer: &mut O,
) -> Result<Plan, InputError> {
    vehicle.validate()?;
    let road = scenario.road.build()?;
    let asm = Assembly::new(vehicle);
    let plan = plan(vehicle, scenario, &asm, &road)?;
    if !vehicle.contact.is_linear() {
        run_piecewise(vehicle, scenario, &asm, &road, &plan, observer)?;
        return Ok(plan);
    }
    let nm = Newmark::with_parameters(asm.m, asm.c, asm.k, plan.dt, scenario.gamma, scenario.beta)?;
    // The load is K_g u + C_g u̇; premultiply by the Newmark load gain once.
    let gk: SMatrix<f64, 8, 4> = nm.load_gain() * asm.kg;
    let gc: SMatrix<f64, 8, 4> = nm.load_gain() * asm.cg;
    let wheelbase = vehicle.wheelbase();
    let speed = plan.speed;
    let inertia = [asm.m[(0, 0)], asm.m[(1, 1)], asm.m[(2, 2)], asm.m[(3, 3)]];
    let forces = ElementForces::new(&asm);

    let (u0, ud0) = wheel_inputs(&road, 0.0, wheelbase, speed);
    let f0 = asm.kg * nalgebra::Vector4::from(u0) + asm.cg * nalgebra::Vector4::from(ud0);
    let mut s = State::<8>::rest();
    s.a = nm.initial_acceleration(&f0, &s.d, &s.v)?;

    observer.start(&plan);
    let mut row = [0.0; NCOL];
    fill_row(&mut row, 0.0, &s, &u0, &ud0, &inertia, &forces);
    observer.observe(&row);
    let lp = Loop {
        nm: &nm,
        road: &road,
        gk: &gk,
        gc: &gc,
        wheelbase,
        inertia: &inertia,
        forces: &forces,
        plan: &plan,
    };
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU was just found to support AVX2, the only requirement of
        // `steps_avx2` beyond those of `steps`.
        unsafe { lp.steps_avx2(&mut s, &mut row, observer) };
        return Ok(plan);
    }
    lp.steps(&mut s, &mut row, observer);
    Ok(plan)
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
    /// Steps 1 ..= plan.steps: one Newmark step and one row each.
    #[inline(always)]
    fn steps<O: Observer>(&self, s: &mut State<8>, row: &mut [f64; NCOL], observer: &mut O) {
        let speed = self.plan.speed;
        for n in 1..=self.plan.steps {
            let t = n as f64 * self.plan.dt;
            let (u, ud) = wheel_inputs(self.road, speed * t, self.wheelbase, speed);
            let g = self.gk * nalgebra::Vector4::from(u) + self.gc * nalgebra::Vector4::from(ud);
            self.nm.step_premultiplied(s, &g);
            fill_row(row, t, s, &u, &ud, self.inertia, self.forces);
            observer.observe(row);
        }
    }

    /// The same loop compiled for AVX2: wider vectors for the matrix-vector products and
    /// the row. No fused multiply-add is enabled, so every result is bit-for-bit that of
    /// [`Loop::steps`].
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn steps_avx2<O: Observer>(&self, s: &mut State<8>, row: &mut [f64; NCOL], observer: &mut O) {
        self.steps(s, row, observer);
    }
}

/// Road heights and rates at time `t`, stacked (fl, rl, fr, rr, then their rates): the
/// inputs of the piecewise solver.
#[inline(always)]
fn stacked_inputs(road: &Road, t: f64, wheelbase: f64, speed: f64) -> nalgebra::SVector<f64, 8> {
    let (u, ud) = wheel_inputs(road, speed * t, wheelbase, speed);
    nalgebra::SVector::<f64, 8>::from([u[0], u[1], u[2], u[3], ud[0], ud[1], ud[2], ud[3]])
}

/// The run with tyres that can leave the road and end stops: the piecewise-linear Newmark
/// solver, switches located inside each step and handed to the observer; rows on the grid.
fn run_piecewise<O: Observer>(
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

#[inline(always)]
fn fill_row(
    row: &mut [f64; NCOL],
    t: f64,
    s: &State<8>,
    u: &[f64; 4],
    ud: &[f64; 4],
    inertia: &[f64; 4],
    forces: &ElementForces,
) {
    row[0] = t;
    row[COL_X..COL_X + 8].copy_from_slice(s.d.as_slice());
    row[COL_V..COL_V + 8].copy_from_slice(s.v.as_slice());
    row[COL_A..COL_A + 8].copy_from_slice(s.a.as_slice());
    row[COL_ROAD..COL_ROAD + 4].copy_from_slice(u);
    for i in 0..4 {
        row[COL_F + i] = inertia[i] * s.a[i];
    }
    forces.evaluate(&s.d, &s.v, u, ud, &mut row[COL_ELEMENT..]);
}

/// The nine element forces, using where their stretch rows can be non-zero: the seat
/// joins DOFs 0–3 (seat, body, pitch, roll), suspension `i` joins 1–3 and wheel `4 + i`, tyre
/// `i` joins wheel `4 + i` and the road. The coefficients (`k·b`, `c·b`) are read from the
/// assembled elements; [`ElementForces::new`] checks that nothing lies outside that pattern.
struct ElementForces {
    /// Seat: k·b and c·b at DOFs 0..4.
    seat_k: [f64; 4],
    seat_c: [f64; 4],
    /// Suspensions: k·b and c·b at DOFs 1, 2, 3 and 4 + i.
    susp_k: [[f64; 4]; 4],
    susp_c: [[f64; 4]; 4],
    /// Tyres: k and c.
    tyre_k: [f64; 4],
    tyre_c: [f64; 4],
}

impl ElementForces {
    fn new(asm: &Assembly) -> Self {
        use crate::model::assembly::ElementKind;
        let mut out = Self {
            seat_k: [0.0; 4],
            seat_c: [0.0; 4],
            susp_k: [[0.0; 4]; 4],
            susp_c: [[0.0; 4]; 4],
            tyre_k: [0.0; 4],
            tyre_c: [0.0; 4],
        };
        for el in &asm.elements {
            let dofs: [usize; 4] = match el.kind {
                ElementKind::Seat => [0, 1, 2, 3],
                ElementKind::Suspension(i) => [1, 2, 3, 4 + i],
                ElementKind::Tyre(i) => [4 + i, 4 + i, 4 + i, 4 + i],
            };
            debug_assert!(
                (0..8).all(|j| dofs.contains(&j) || el.b[j] == 0.0),
                "element {:?} has a stretch row outside its pattern",
                el.kind
            );
            match el.kind {
                ElementKind::Seat => {
                    for (n, &j) in dofs.iter().enumerate() {
                        out.seat_k[n] = el.k * el.b[j];
                        out.seat_c[n] = el.c * el.b[j];
                    }
                }
                ElementKind::Suspension(i) => {
                    for (n, &j) in dofs.iter().enumerate() {
                        out.susp_k[i][n] = el.k * el.b[j];
                        out.susp_c[i][n] = el.c * el.b[j];
                    }
                }
                ElementKind::Tyre(i) => {
                    out.tyre_k[i] = el.k * el.b[4 + i];
                    out.tyre_c[i] = el.c * el.b[4 + i];
                }
            }
        }
        out
    }

    /// Forces (N, tension positive) in element order: seat, suspensions, tyres.
    #[inline(always)]
    fn evaluate(&self, d: &Vec8, v: &Vec8, u: &[f64; 4], ud: &[f64; 4], out: &mut [f64]) {
        let (d, v) = (&d.data.0[0], &v.data.0[0]);
        let out = &mut out[..9];
        let mut f = 0.0;
        for n in 0..4 {
            f += self.seat_k[n] * d[n] + self.seat_c[n] * v[n];
        }
        out[0] = f;
        for i in 0..4 {
            let (k, c) = (&self.susp_k[i], &self.susp_c[i]);
            out[1 + i] = k[0] * d[1]
                + k[1] * d[2]
                + k[2] * d[3]
                + k[3] * d[4 + i]
                + c[0] * v[1]
                + c[1] * v[2]
                + c[2] * v[3]
                + c[3] * v[4 + i];
            out[5 + i] = self.tyre_k[i] * (d[4 + i] - u[i]) + self.tyre_c[i] * (v[4 + i] - ud[i]);
        }
    }
}

/// The DOF vector of a row's displacements (for tests and the UI).
pub fn row_displacements(row: &[f64]) -> Vec8 {
    Vec8::from_column_slice(&row[COL_X..COL_X + 8])
}
