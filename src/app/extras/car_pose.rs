//! The car's pose as drawn: the displacements of a response row (or a mode shape) times the
//! exaggeration, the heights of the drawn parts, and the run's lift-offs and seat stops at
//! that time.

use crate::model::contact::TyreContact;
use crate::model::vehicle::{NDOF, Vehicle};
use crate::pipeline::response::{Response, RunSummary};
use crate::pipeline::simulate::{COL_ROAD, COL_X, NCOL};

/// Wheel radius of the drawing (m).
pub const WHEEL_RADIUS: f64 = 0.31;
/// Height of the centre of gravity G in the drawing at static equilibrium (m).
pub const G_HEIGHT: f64 = 0.75;
/// Body floor (suspension tops, seat base) below G (m).
pub const FLOOR_BELOW_G: f64 = 0.25;
/// Static height of the seat mass (cushion) above the floor (m).
pub const CUSHION_ABOVE_FLOOR: f64 = 0.3;
/// Static height of the seat mass in the drawing (m).
pub const SEAT_HEIGHT: f64 = G_HEIGHT - FLOOR_BELOW_G + CUSHION_ABOVE_FLOOR;

/// One pose of the car as drawn: displacements from the response (or a mode shape) already
/// multiplied by the exaggeration factor, and the heights (m) of the drawn parts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarPose {
    /// Time of the pose (s).
    pub time_s: f64,
    /// Factor applied to every displacement and road height.
    pub exaggeration: f64,
    /// Exaggerated DOF displacements (m, rad), DOF order.
    pub q: [f64; NDOF],
    /// Exaggerated road heights under fl, rl, fr, rr (m).
    pub road: [f64; 4],
    /// Drawn height of G (m): [`G_HEIGHT`] + exaggerated body displacement.
    pub body_z: f64,
    /// Drawn height of the seat mass (m): [`SEAT_HEIGHT`] + exaggerated seat displacement.
    pub seat_z: f64,
    /// Drawn heights of the wheel centres (m), corner order fl, rl, fr, rr.
    pub wheel_z: [f64; 4],
    /// Whether each wheel is off the road at this time (lift-off tyres), corner order.
    pub airborne: [bool; 4],
    /// Whether the seat is on one of its end stops at this time.
    pub seat_at_stop: bool,
}

impl CarPose {
    /// The pose of displacements `q` and road heights `road` (not yet exaggerated).
    pub fn from_dofs(q: &[f64; NDOF], road: &[f64; 4], exaggeration: f64, time_s: f64) -> Self {
        let q = q.map(|x| x * exaggeration);
        let road = road.map(|x| x * exaggeration);
        Self {
            time_s,
            exaggeration,
            q,
            road,
            body_z: G_HEIGHT + q[1],
            seat_z: SEAT_HEIGHT + q[0],
            wheel_z: [0, 1, 2, 3].map(|i| WHEEL_RADIUS + q[4 + i]),
            airborne: [false; 4],
            seat_at_stop: false,
        }
    }

    /// Drawn height (m) of the body point `ahead` m ahead of G and `left` m left of it, `dz`
    /// above G at rest (MODEL.md signs: z_f − ahead·θ + left·φ).
    pub fn body_point(&self, ahead: f64, left: f64, dz: f64) -> f64 {
        self.body_z + dz - ahead * self.q[2] + left * self.q[3]
    }
}

/// When the run's wheels were off the road and its seat on its stops: the engine's located
/// intervals ([`RunSummary::airborne_intervals`], [`RunSummary::end_stop_intervals`]), for the
/// animation to show.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ContactMarks {
    /// Each wheel's [start, end] times off the road (s), corner order.
    pub airborne: [Vec<[f64; 2]>; 4],
    /// The seat's [start, end] times on its end stops (s).
    pub seat_stop: Vec<[f64; 2]>,
}

impl ContactMarks {
    /// The marks of a run. With the paper's linear tyre the wheels never leave the road
    /// (their "airborne" intervals are where a real tyre would have), so none are marked.
    pub fn of(summary: &RunSummary) -> Self {
        let airborne = if summary.tyre_contact == TyreContact::Liftoff {
            [0, 1, 2, 3].map(|i| summary.airborne_intervals.get(i).clone())
        } else {
            Default::default()
        };
        Self {
            airborne,
            seat_stop: summary.end_stop_intervals.seat.clone(),
        }
    }

    /// Marks `pose` (at its time) with what is off the road or on a stop.
    pub fn apply(&self, pose: &mut CarPose) {
        let t = pose.time_s;
        let within = |spans: &[[f64; 2]]| spans.iter().any(|[a, b]| *a <= t && t <= *b);
        pose.airborne = [0, 1, 2, 3].map(|i| within(&self.airborne[i]));
        pose.seat_at_stop = within(&self.seat_stop);
    }
}

/// The response row at time `t` (s) ([`Response::row_at`]).
pub fn interpolate_row(response: &Response, t: f64) -> Option<[f64; NCOL]> {
    response.row_at(t)
}

/// The drawing geometry of the car at time `time_s` of `response`, motions multiplied by
/// `exaggeration` (what [`CarView`] draws). An empty response gives the car at rest.
pub fn car_pose(
    _vehicle: &Vehicle,
    response: &Response,
    time_s: f64,
    exaggeration: f64,
) -> CarPose {
    let row = interpolate_row(response, time_s).unwrap_or([0.0; NCOL]);
    let mut q = [0.0; NDOF];
    q.copy_from_slice(&row[COL_X..COL_X + NDOF]);
    let mut road = [0.0; 4];
    road.copy_from_slice(&row[COL_ROAD..COL_ROAD + 4]);
    CarPose::from_dofs(&q, &road, exaggeration, time_s)
}
