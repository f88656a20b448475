//! The rows' element forces: the seat's, the four struts' and the four tyres' forces, from the
//! stretch rows of the assembled elements, and the filling of one row.

use crate::model::assembly::{Assembly, Vec8};
use crate::pipeline::row::{COL_A, COL_ELEMENT, COL_F, COL_ROAD, COL_V, COL_X, NCOL};
use crate::solver::newmark::State;

/// Fills one row of [`COLUMNS`](crate::pipeline::row::COLUMNS): time, state, road
/// heights, inertial forces and the nine element forces.
#[inline(always)]
pub(crate) fn fill_row(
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
pub(crate) struct ElementForces {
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
    pub(crate) fn new(asm: &Assembly) -> Self {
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
    pub(crate) fn evaluate(
        &self,
        d: &Vec8,
        v: &Vec8,
        u: &[f64; 4],
        ud: &[f64; 4],
        out: &mut [f64],
    ) {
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
