//! One run: the vehicle driven over a road at constant speed, integrated by Newmark.
//!
//! The loop produces one row of [`COLUMNS`] per step and hands it to an [`Observer`]:
//! a [`Response`](crate::pipeline::response::Response) stores rows, a
//! [`Summary`](crate::pipeline::response::Summary) keeps peaks and comfort on the fly, so the
//! paper's study need not store its 600 000 steps.
//!
//! The paper's linear model runs a premultiplied Newmark loop (`pipeline/linear.rs`). When
//! the vehicle's contact settings switch on tyres that can leave the road or end stops, the
//! run takes the piecewise-linear path (`pipeline/piecewise.rs`): the same rows on the same
//! grid t = n·dt, and every located switch handed to the observer as a [`ContactEvent`]. The
//! plan and its refusals are in `pipeline/plan.rs`, the element forces of a row in
//! `pipeline/forces.rs`, what is built once per run in [`Prepared`].

use crate::error::InputError;
use crate::model::vehicle::Vehicle;
use crate::pipeline::prepared::Prepared;
use crate::pipeline::scenario::Scenario;

pub use crate::pipeline::plan::{Plan, automatic_dt, automatic_duration, plan, plan_within};
pub use crate::pipeline::row::{
    COL_A, COL_ELEMENT, COL_F, COL_ROAD, COL_V, COL_X, COLUMNS, ContactEvent, NCOL, Observer,
    column_index, row_displacements, wheel_inputs,
};

/// Runs `scenario` with `vehicle`, handing each row to `observer`, within the command line's
/// budget ([`limits::CLI`](crate::limits::CLI)). Returns the plan used. To run the same road
/// and vehicle again, or check first and run after, build a [`Prepared`] once.
pub fn run<O: Observer>(
    vehicle: &Vehicle,
    scenario: &Scenario,
    observer: &mut O,
) -> Result<Plan, InputError> {
    Prepared::new(vehicle, scenario, crate::limits::CLI)?.run(observer)
}
