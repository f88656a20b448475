//! The physical model's piecewise-linear elements: a tyre that can leave the road and an end
//! stop, each a [`PiecewiseElement`] of the piecewise Newmark solver
//! ([`crate::solver::nonlinear`]), and the list of them a [`Vehicle`]'s [`Contact`] settings
//! switch on.
//!
//! Both act on top of the linear model of [`crate::model::assembly`] (motion from static
//! equilibrium): a tyre in contact is the linear tyre already in K, C, K_g, C_g; off the road
//! its law cancels that tyre and carries the static load, so that the wheel feels nothing
//! from the road and gravity acts on it. A free stop adds nothing; an engaged one adds its
//! spring beyond the stroke.

use nalgebra::SVector;

use crate::model::assembly::{Assembly, ElementKind, Vec8};
use crate::model::contact::{Contact, TyreContact};
use crate::model::element::{Law, PiecewiseElement};
use crate::model::vehicle::{CORNERS, Vehicle};

/// Piece of a tyre: on the road.
pub const CONTACT: u8 = 0;
/// Piece of a tyre: off the road (carries nothing).
pub const AIRBORNE: u8 = 1;
/// Piece of an end stop: within the stroke.
pub const FREE: u8 = 0;
/// Piece of an end stop: extended beyond +stroke (rebound; the seat risen off its cushion's
/// travel).
pub const EXTENDED: u8 = 1;
/// Piece of an end stop: compressed beyond −stroke (bump).
pub const COMPRESSED: u8 = 2;

/// The piece an element is on, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementState {
    /// A tyre on the road.
    Contact,
    /// A tyre off the road.
    Airborne,
    /// A stop within its stroke.
    Free,
    /// A stop engaged in extension (stretch beyond +stroke).
    Extended,
    /// A stop engaged in compression (stretch beyond −stroke).
    Compressed,
}

impl ElementState {
    /// Lower-case name (`contact`, `airborne`, `free`, `extended`, `compressed`).
    pub fn name(self) -> &'static str {
        match self {
            ElementState::Contact => "contact",
            ElementState::Airborne => "airborne",
            ElementState::Free => "free",
            ElementState::Extended => "extended",
            ElementState::Compressed => "compressed",
        }
    }
}

/// A tyre that pushes only (MODEL.md): deflection δ = δ_static + (u − z_w), in contact while
/// δ > 0 and k δ + c δ̇ > 0, pushing with k δ + c δ̇; off the road it carries nothing.
///
/// The inputs vector holds the road height under the tyre at index `road` and its rate at
/// `road_rate`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiftoffTyre<const N: usize, const R: usize> {
    /// Stretch row: the wheel's displacement z_w = `b·d` (m).
    pub b: SVector<f64, N>,
    /// Tyre stiffness (N/m).
    pub k: f64,
    /// Tyre damping (N·s/m).
    pub c: f64,
    /// Static load (N, compression positive); δ_static = static_load / k.
    pub static_load: f64,
    /// Index of the road height under the tyre in the inputs.
    pub road: usize,
    /// Index of the road height's rate in the inputs.
    pub road_rate: usize,
    /// Name, for messages (`wheel_fl tyre`).
    pub name: &'static str,
}

impl<const N: usize, const R: usize> LiftoffTyre<N, R> {
    /// Deflection δ (m, compression positive) and its rate (m/s) at wheel displacement `s`,
    /// velocity `sd` and inputs `w`.
    pub fn deflection(&self, s: f64, sd: f64, w: &SVector<f64, R>) -> (f64, f64) {
        (
            self.static_load / self.k - s + w[self.road],
            -sd + w[self.road_rate],
        )
    }

    /// The contact function min(k δ, k δ + c δ̇) (N): positive exactly while the tyre is on
    /// the road and pushing.
    fn contact(&self, s: f64, sd: f64, w: &SVector<f64, R>) -> f64 {
        let (d, dd) = self.deflection(s, sd, w);
        let kd = self.k * d;
        kd.min(kd + self.c * dd)
    }

    /// Compression force the tyre carries (N): max(0, k δ + c δ̇) while δ > 0, else 0.
    pub fn normal_force(&self, s: f64, sd: f64, w: &SVector<f64, R>) -> f64 {
        let (d, dd) = self.deflection(s, sd, w);
        if d > 0.0 {
            (self.k * d + self.c * dd).max(0.0)
        } else {
            0.0
        }
    }
}

/// An elastic end stop on an element's stretch s (from static): beyond |s| > `stroke` it
/// adds `k·(|s| − stroke)` against the motion, in parallel with the element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EndStop<const N: usize> {
    /// Stretch row of the element it limits: s = `b·d` (m).
    pub b: SVector<f64, N>,
    /// Travel from static, each way, before the stop (m).
    pub stroke: f64,
    /// Stop stiffness (N/m).
    pub k: f64,
    /// Name, for messages (`seat end stop`).
    pub name: &'static str,
}

impl<const N: usize> EndStop<N> {
    /// A stop on stretch row `b` with `stroke` (m) and stiffness `k` (N/m).
    pub fn new(b: SVector<f64, N>, stroke: f64, k: f64, name: &'static str) -> Self {
        Self { b, stroke, k, name }
    }

    /// The stop's own force (N, tension positive) at stretch `s`: k(s − stroke) beyond
    /// +stroke, k(s + stroke) beyond −stroke, 0 between.
    pub fn force(&self, s: f64) -> f64 {
        if s > self.stroke {
            self.k * (s - self.stroke)
        } else if s < -self.stroke {
            self.k * (s + self.stroke)
        } else {
            0.0
        }
    }
}

/// One piecewise-linear element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Piecewise<const N: usize, const R: usize> {
    /// A tyre that can leave the road (pieces [`CONTACT`], [`AIRBORNE`]).
    Tyre(LiftoffTyre<N, R>),
    /// An end stop (pieces [`FREE`], [`EXTENDED`], [`COMPRESSED`]).
    Stop(EndStop<N>),
}

impl<const N: usize, const R: usize> Piecewise<N, R> {
    /// The named state of `piece`.
    pub fn state(&self, piece: u8) -> ElementState {
        match (self, piece) {
            (Piecewise::Tyre(_), CONTACT) => ElementState::Contact,
            (Piecewise::Tyre(_), _) => ElementState::Airborne,
            (Piecewise::Stop(_), FREE) => ElementState::Free,
            (Piecewise::Stop(_), EXTENDED) => ElementState::Extended,
            (Piecewise::Stop(_), _) => ElementState::Compressed,
        }
    }

    /// The force the element's column reports (N, tension positive) at displacements `d`,
    /// given the linear element's force `linear` at the same instant: a tyre off the road
    /// reports its static load (it carries nothing: the dynamic force relative to static is
    /// +static load); a stop adds its own force to the element it limits.
    #[inline(always)]
    pub fn column_force(&self, piece: u8, d: &SVector<f64, N>, linear: f64) -> f64 {
        match self {
            Piecewise::Tyre(t) if piece == AIRBORNE => t.static_load,
            Piecewise::Tyre(_) => linear,
            Piecewise::Stop(st) => {
                let (b, d) = (&st.b.data.0[0], &d.data.0[0]);
                let s = b.iter().zip(d).fold(0.0, |acc, (x, y)| acc + x * y);
                linear + st.force(s)
            }
        }
    }
}

impl<const N: usize, const R: usize> PiecewiseElement<N, R> for Piecewise<N, R> {
    fn row(&self) -> SVector<f64, N> {
        match self {
            Piecewise::Tyre(t) => t.b,
            Piecewise::Stop(s) => s.b,
        }
    }

    fn piece_at(&self, s: f64, sd: f64, w: &SVector<f64, R>) -> u8 {
        match self {
            Piecewise::Tyre(t) => {
                if t.contact(s, sd, w) > 0.0 {
                    CONTACT
                } else {
                    AIRBORNE
                }
            }
            Piecewise::Stop(st) => {
                if s > st.stroke {
                    EXTENDED
                } else if s < -st.stroke {
                    COMPRESSED
                } else {
                    FREE
                }
            }
        }
    }

    #[inline(always)]
    fn margin(&self, piece: u8, s: f64, sd: f64, w: &SVector<f64, R>) -> f64 {
        match self {
            Piecewise::Tyre(t) => {
                let g = t.contact(s, sd, w);
                if piece == CONTACT { g } else { -g }
            }
            Piecewise::Stop(st) => match piece {
                FREE => st.stroke - s.abs(),
                EXTENDED => s - st.stroke,
                _ => -s - st.stroke,
            },
        }
    }

    fn next_piece(&self, piece: u8, s: f64, _sd: f64, _w: &SVector<f64, R>) -> u8 {
        match self {
            Piecewise::Tyre(_) => {
                if piece == CONTACT {
                    AIRBORNE
                } else {
                    CONTACT
                }
            }
            Piecewise::Stop(_) => match piece {
                FREE if s >= 0.0 => EXTENDED,
                FREE => COMPRESSED,
                _ => FREE,
            },
        }
    }

    fn law(&self, piece: u8) -> Law<R> {
        match (self, piece) {
            (Piecewise::Tyre(t), AIRBORNE) => {
                // Cancel the linear tyre k(s − u) + c(ṡ − u̇) and carry the static load.
                let mut w = SVector::zeros();
                w[t.road] = t.k;
                w[t.road_rate] = t.c;
                Law {
                    k: -t.k,
                    c: -t.c,
                    w,
                    f0: t.static_load,
                }
            }
            (Piecewise::Stop(st), EXTENDED) => Law {
                k: st.k,
                f0: -st.k * st.stroke,
                ..Law::zero()
            },
            (Piecewise::Stop(st), COMPRESSED) => Law {
                k: st.k,
                f0: st.k * st.stroke,
                ..Law::zero()
            },
            _ => Law::zero(),
        }
    }

    fn name(&self) -> &str {
        match self {
            Piecewise::Tyre(t) => t.name,
            Piecewise::Stop(s) => s.name,
        }
    }
}

/// Index of an element's force column among the nine element forces (seat, suspensions
/// fl, rl, fr, rr, tyres fl, rl, fr, rr).
pub fn element_column(kind: ElementKind) -> usize {
    match kind {
        ElementKind::Seat => 0,
        ElementKind::Suspension(i) => 1 + i,
        ElementKind::Tyre(i) => 5 + i,
    }
}

const TYRE_NAMES: [&str; 4] = [
    "wheel_fl tyre",
    "wheel_rl tyre",
    "wheel_fr tyre",
    "wheel_rr tyre",
];
const STRUT_NAMES: [&str; 4] = [
    "susp_fl bump stop",
    "susp_rl bump stop",
    "susp_fr bump stop",
    "susp_rr bump stop",
];

/// The piecewise elements that `vehicle.contact` switches on, each with the element it acts
/// on: the four lift-off tyres (with `liftoff`), the seat's end stop (with a `seat_stroke`),
/// the four struts' stops (with a `susp_stroke`). Empty for the paper's linear model. The
/// inputs are the road heights under fl, rl, fr, rr then their rates.
pub fn vehicle_elements(vehicle: &Vehicle, asm: &Assembly) -> Vec<(ElementKind, Piecewise<8, 8>)> {
    let c = &vehicle.contact;
    let loads = asm.static_tyre_loads();
    let mut out = Vec::with_capacity(9);
    for el in &asm.elements {
        match el.kind {
            ElementKind::Tyre(i) if c.tyre_contact == TyreContact::Liftoff => {
                out.push((
                    el.kind,
                    Piecewise::Tyre(LiftoffTyre {
                        b: el.b,
                        k: el.k,
                        c: el.c,
                        static_load: loads[i],
                        road: i,
                        road_rate: 4 + i,
                        name: TYRE_NAMES[i],
                    }),
                ));
            }
            ElementKind::Seat => {
                if let Some(stroke) = c.seat_stroke {
                    let stop = EndStop::new(el.b, stroke, c.k_seat_stop, "seat end stop");
                    out.push((el.kind, Piecewise::Stop(stop)));
                }
            }
            ElementKind::Suspension(i) => {
                if let Some(stroke) = c.susp_stroke {
                    let stop = EndStop::new(el.b, stroke, c.k_susp_stop, STRUT_NAMES[i]);
                    out.push((el.kind, Piecewise::Stop(stop)));
                }
            }
            ElementKind::Tyre(_) => {}
        }
    }
    out
}

/// The assembly with every end stop engaged (its stiffest state), for the automatic step
/// and the stability limit; the assembly itself when no stroke is set.
pub fn stiffest(asm: &Assembly, contact: &Contact) -> Assembly {
    let mut out = asm.clone();
    for el in &asm.elements {
        let k = match el.kind {
            ElementKind::Seat => contact.seat_stroke.map(|_| contact.k_seat_stop),
            ElementKind::Suspension(_) => contact.susp_stroke.map(|_| contact.k_susp_stop),
            ElementKind::Tyre(_) => None,
        };
        if let Some(k) = k {
            out.k += el.b * el.b.transpose() * k;
        }
    }
    out
}

/// Stretch rows of the elements that may carry an end stop, in the order seat, susp_fl,
/// susp_rl, susp_fr, susp_rr (names [`STOP_NAMES`]).
pub fn stop_rows(asm: &Assembly) -> [Vec8; 5] {
    let mut rows = [Vec8::zeros(); 5];
    for el in &asm.elements {
        match el.kind {
            ElementKind::Seat => rows[0] = el.b,
            ElementKind::Suspension(i) => rows[1 + i] = el.b,
            ElementKind::Tyre(_) => {}
        }
    }
    rows
}

/// Names of the elements that may carry an end stop (keys of `end_stops` in a run summary).
pub const STOP_NAMES: [&str; 5] = ["seat", "susp_fl", "susp_rl", "susp_fr", "susp_rr"];

/// Index into [`STOP_NAMES`] of an element that may carry a stop.
pub fn stop_index(kind: ElementKind) -> Option<usize> {
    match kind {
        ElementKind::Seat => Some(0),
        ElementKind::Suspension(i) => Some(1 + i),
        ElementKind::Tyre(_) => None,
    }
}

/// The wheel names by corner (`wheel_fl` …), keys of `airborne_s`.
pub fn wheel_name(corner: usize) -> String {
    format!("wheel_{}", CORNERS[corner])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tyre() -> LiftoffTyre<1, 2> {
        LiftoffTyre {
            b: SVector::from([1.0]),
            k: 1000.0,
            c: 10.0,
            static_load: 100.0,
            road: 0,
            road_rate: 1,
            name: "tyre",
        }
    }

    #[test]
    fn tyre_law_off_the_road_carries_nothing() {
        let t = tyre();
        let e = Piecewise::Tyre(t);
        let w = SVector::from([0.02, 0.3]);
        for (s, sd) in [(0.2, 1.0), (0.05, -0.4), (0.0, 0.0)] {
            let linear = t.k * (s - w[0]) + t.c * (sd - w[1]);
            let off = e.law(AIRBORNE).tension(s, sd, &w);
            // linear tension + law = static load: the compression carried is zero
            assert!((linear + off - t.static_load).abs() < 1e-12);
            assert_eq!(e.law(CONTACT), Law::zero());
        }
        // δ = 0.1 − s + u: at s = 0.12, u = 0.02 the tyre just touches
        assert!(e.margin(CONTACT, 0.1199, 0.0, &SVector::from([0.02, 0.0])) > 0.0);
        assert!(e.margin(CONTACT, 0.1201, 0.0, &SVector::from([0.02, 0.0])) < 0.0);
        // in contact but rebounding fast enough to stop pushing: off
        let w0 = SVector::zeros();
        assert!(t.normal_force(0.09, 2.0, &w0) == 0.0);
        assert_eq!(e.piece_at(0.09, 2.0, &w0), AIRBORNE);
        assert_eq!(e.piece_at(0.0, 0.0, &w0), CONTACT);
        assert!((t.normal_force(0.0, 0.0, &w0) - 100.0).abs() < 1e-12);
    }

    #[test]
    fn stop_pieces_margins_and_laws() {
        let st = EndStop::new(SVector::<f64, 1>::from([1.0]), 0.01, 5000.0, "stop");
        let e = Piecewise::<1, 1>::Stop(st);
        let w = SVector::zeros();
        assert_eq!(e.piece_at(0.0, 0.0, &w), FREE);
        assert_eq!(e.piece_at(0.02, 0.0, &w), EXTENDED);
        assert_eq!(e.piece_at(-0.02, 0.0, &w), COMPRESSED);
        assert_eq!(e.next_piece(FREE, 0.01, 1.0, &w), EXTENDED);
        assert_eq!(e.next_piece(FREE, -0.01, -1.0, &w), COMPRESSED);
        assert_eq!(e.next_piece(EXTENDED, 0.01, -1.0, &w), FREE);
        for s in [-0.03, -0.01, 0.0, 0.005, 0.012, 0.03] {
            let p = e.piece_at(s, 0.0, &w);
            assert!(
                (e.law(p).tension(s, 0.0, &w) - st.force(s)).abs() < 1e-12,
                "{s}"
            );
            assert!(e.margin(p, s, 0.0, &w) >= 0.0, "{s}");
        }
        assert!((st.force(0.03) - 100.0).abs() < 1e-9);
        assert!((st.force(-0.03) + 100.0).abs() < 1e-9);
    }

    #[test]
    fn the_paper_switches_nothing_on() {
        let v = Vehicle::paper();
        assert!(vehicle_elements(&v, &Assembly::new(&v)).is_empty());
        let mut v = Vehicle::paper();
        v.contact.tyre_contact = TyreContact::Liftoff;
        v.contact.seat_stroke = Some(0.01);
        v.contact.susp_stroke = Some(0.05);
        let els = vehicle_elements(&v, &Assembly::new(&v));
        assert_eq!(els.len(), 9);
        let stops = els
            .iter()
            .filter(|(_, e)| matches!(e, Piecewise::Stop(_)))
            .count();
        assert_eq!(stops, 5);
    }
}
