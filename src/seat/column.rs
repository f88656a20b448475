//! The seat column on a floor: the seat suspension (k_seat, c_seat, optional end stops)
//! between the floor and everything above it, in the relative coordinate r = z − z_floor.
//!
//! MODEL.md, "The seat on a measured floor": with the floor's vertical acceleration a_f(t),
//!
//! ```text
//! rigid:   m_seat·r̈ + c_seat·ṙ + k_seat·r + F_stop(r) = −m_seat·a_f
//! one_dof: (m_seat − m1)·r̈ + c_seat·ṙ + k_seat·r + F_stop(r) − c1·(ṙ1 − ṙ) − k1·(r1 − r) = −(m_seat − m1)·a_f
//!          m1·r̈1 + c1·(ṙ1 − ṙ) + k1·(r1 − r) = −m1·a_f
//! ```
//!
//! r is the pan's travel over the floor (the end stop acts on it), r1 the occupant's moving
//! mass over the floor; the pan's acceleration is a_s = a_f + r̈. So M r̈ + C ṙ + K r = G·a_f
//! with G = −M·1: only the floor's acceleration enters, never its displacement.

use nalgebra::{SMatrix, SVector};
use serde::Serialize;

use crate::error::{InputError, require_non_negative, require_positive};
use crate::model::occupant::{Occupant, OccupantModel};
use crate::model::vehicle::Vehicle;

/// The seat column's physical parameters. SI units; defaults are the paper's seat.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SeatColumn {
    /// Seat and occupant mass m_seat (kg). Default 80.
    pub m_seat: f64,
    /// Seat suspension stiffness k_seat (N/m). Default 8000.
    pub k_seat: f64,
    /// Seat suspension damping c_seat (N·s/m). Default 600.
    pub c_seat: f64,
    /// Travel r from static, each way, before the end stop (m); `None` = unlimited. Default
    /// `None`.
    pub seat_stroke: Option<f64>,
    /// End-stop stiffness k_seat_stop (N/m). Default 100 000.
    pub k_seat_stop: f64,
    /// The occupant on the pan. Default rigid.
    pub occupant: Occupant,
}

impl Default for SeatColumn {
    fn default() -> Self {
        Self::of(&Vehicle::paper())
    }
}

impl SeatColumn {
    /// The seat column of `v`: its seat, end stop and occupant settings.
    pub fn of(v: &Vehicle) -> Self {
        Self {
            m_seat: v.m_seat,
            k_seat: v.k_seat,
            c_seat: v.c_seat,
            seat_stroke: v.contact.seat_stroke,
            k_seat_stop: v.contact.k_seat_stop,
            occupant: v.occupant,
        }
    }

    /// Checks the numbers; the error names the setting.
    pub fn validate(&self) -> Result<(), InputError> {
        require_positive("m_seat", self.m_seat)?;
        require_positive("k_seat", self.k_seat)?;
        require_non_negative("c_seat", self.c_seat)?;
        if let Some(s) = self.seat_stroke {
            require_positive("seat_stroke", s)?;
        }
        require_positive("k_seat_stop", self.k_seat_stop)?;
        self.occupant.validate(self.m_seat)
    }

    /// Degrees of freedom: 1 (rigid) or 2 (one_dof).
    pub fn dofs(&self) -> usize {
        match self.occupant.model {
            OccupantModel::Rigid => 1,
            OccupantModel::OneDof => 2,
        }
    }

    /// The pan's mass (kg): m_seat, or m_seat − m1 with a `one_dof` occupant.
    pub fn pan_mass(&self) -> f64 {
        match self.occupant.model {
            OccupantModel::Rigid => self.m_seat,
            OccupantModel::OneDof => self.m_seat - self.occupant.m1(),
        }
    }

    /// Natural frequency √(k_seat/m_seat)/2π (Hz) of the seat as a rigid 1-DOF column.
    pub fn natural_frequency_hz(&self) -> f64 {
        (self.k_seat / self.m_seat).sqrt() / (2.0 * std::f64::consts::PI)
    }

    /// Damping ratio c_seat/(2√(k_seat·m_seat)) of the seat as a rigid 1-DOF column.
    pub fn damping_ratio(&self) -> f64 {
        self.c_seat / (2.0 * (self.k_seat * self.m_seat).sqrt())
    }

    /// M, C, K of the 1-DOF (rigid) column, stop free (`extra_k` adds to the pan's spring).
    pub fn matrices1(&self, extra_k: f64) -> [SMatrix<f64, 1, 1>; 3] {
        [
            SMatrix::<f64, 1, 1>::new(self.m_seat),
            SMatrix::<f64, 1, 1>::new(self.c_seat),
            SMatrix::<f64, 1, 1>::new(self.k_seat + extra_k),
        ]
    }

    /// M, C, K of the 2-DOF (one_dof) column in (r, r1), stop free (`extra_k` adds to the
    /// pan's spring).
    pub fn matrices2(&self, extra_k: f64) -> [SMatrix<f64, 2, 2>; 3] {
        let o = &self.occupant;
        let (m1, k1, c1) = (o.m1(), o.k1(), o.c1());
        let (k, c) = (self.k_seat + extra_k, self.c_seat);
        [
            SMatrix::<f64, 2, 2>::new(self.m_seat - m1, 0.0, 0.0, m1),
            SMatrix::<f64, 2, 2>::new(c + c1, -c1, -c1, c1),
            SMatrix::<f64, 2, 2>::new(k + k1, -k1, -k1, k1),
        ]
    }

    /// The shortest undamped period (s) of the column, its end stop engaged if it has one.
    pub fn shortest_period(&self) -> f64 {
        let extra = self.seat_stroke.map_or(0.0, |_| self.k_seat_stop);
        let w2 = match self.occupant.model {
            OccupantModel::Rigid => (self.k_seat + extra) / self.m_seat,
            OccupantModel::OneDof => {
                let [m, _, k] = self.matrices2(extra);
                // eigenvalues of M⁻¹K (M diagonal)
                let (a, b) = (k[(0, 0)] / m[(0, 0)], k[(0, 1)] / m[(0, 0)]);
                let (c, d) = (k[(1, 0)] / m[(1, 1)], k[(1, 1)] / m[(1, 1)]);
                let tr = a + d;
                let det = a * d - b * c;
                0.5 * (tr + (tr * tr - 4.0 * det).max(0.0).sqrt())
            }
        };
        2.0 * std::f64::consts::PI / w2.sqrt()
    }

    /// The load column G = −M·1 of the N-DOF system (N·s²/m per m/s² of floor).
    pub fn load<const N: usize>(m: &SMatrix<f64, N, N>) -> SVector<f64, N> {
        -(m * SVector::<f64, N>::repeat(1.0))
    }
}
