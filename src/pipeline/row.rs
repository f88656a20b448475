//! One row of a run: its 42 columns ([`COLUMNS`]), the [`Observer`] that receives the rows
//! (with what it will allocate, its [`Footprint`]), the located [`ContactEvent`]s, and the wheel
//! inputs of a row. Everything the run loops and the observers share, below both.

use crate::limits::Footprint;
use crate::model::assembly::{ElementKind, Vec8};
use crate::model::piecewise::ElementState;
use crate::pipeline::plan::Plan;
use crate::road::Road;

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
    /// What the observer will allocate for a run of `plan` (rows it stores, comfort-window
    /// samples), checked against the budget before the run starts. Nothing by default.
    fn footprint(&self, _plan: &Plan) -> Footprint {
        Footprint::default()
    }
    /// Called once before the first row, with the resolved plan.
    fn start(&mut self, _plan: &Plan) {}
    /// One row of [`COLUMNS`].
    fn observe(&mut self, row: &[f64; NCOL]);
    /// A located switch (lift-off, landing, an end stop met or left), called before the row
    /// that ends its step. Only runs with non-linear [`Contact`] settings have any.
    fn switch(&mut self, _event: &ContactEvent) {}
}

impl<A: Observer, B: Observer> Observer for (A, B) {
    fn footprint(&self, plan: &Plan) -> Footprint {
        self.0.footprint(plan).plus(self.1.footprint(plan))
    }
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

/// The DOF vector of a row's displacements (for tests and the UI).
pub fn row_displacements(row: &[f64]) -> Vec8 {
    Vec8::from_column_slice(&row[COL_X..COL_X + 8])
}
