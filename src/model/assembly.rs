//! Assembly of M, C, K and the road-input matrices from spring-damper elements.
//!
//! Every element joins two points; its stretch is a row vector `B` times the DOF vector
//! `q` (plus, for a tyre, minus the road height under it). Each element adds
//! `k·BᵀB` to K and `c·BᵀB` to C, so both are symmetric by construction, and a tyre adds
//! `k_t`, `c_t` to the road-input matrices K_g, C_g. The equations of motion are
//!
//! ```text
//! M q̈ + C q̇ + K q = K_g u + C_g u̇,      u = road heights under fl, rl, fr, rr
//! ```

use nalgebra::{SMatrix, SVector};

use crate::model::vehicle::{CORNERS, GRAVITY, NDOF, Vehicle};

/// An 8×8 matrix of the model.
pub type Mat8 = SMatrix<f64, NDOF, NDOF>;
/// An 8-vector of DOF values.
pub type Vec8 = SVector<f64, NDOF>;
/// The road-input matrices: 8 DOF × 4 wheel inputs.
pub type Mat8x4 = SMatrix<f64, NDOF, 4>;

/// What an element connects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementKind {
    /// Seat cushion: seat mass to its attachment point on the body.
    Seat,
    /// A suspension strut: body corner to a wheel (corner index 0..4, order fl, rl, fr, rr).
    Suspension(usize),
    /// A tyre: wheel to road (corner index 0..4).
    Tyre(usize),
}

/// A linear spring and a viscous damper in parallel between two points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Element {
    /// What it connects.
    pub kind: ElementKind,
    /// Stiffness (N/m).
    pub k: f64,
    /// Damping (N·s/m).
    pub c: f64,
    /// Stretch row: stretch (m) = `b · q` (− road height for a tyre). Positive = extension.
    pub b: Vec8,
}

impl Element {
    /// Column name of this element's force in the CSV and the summary.
    pub fn force_name(&self) -> String {
        match self.kind {
            ElementKind::Seat => "force_seat".to_owned(),
            ElementKind::Suspension(i) => format!("force_susp_{}", CORNERS[i]),
            ElementKind::Tyre(i) => format!("force_tire_{}", CORNERS[i]),
        }
    }

    /// Element force (N), tension positive: `k·δ + c·δ̇` with δ the stretch.
    pub fn force(&self, q: &Vec8, qd: &Vec8, road: &[f64; 4], road_rate: &[f64; 4]) -> f64 {
        let (mut s, mut sd) = (self.b.dot(q), self.b.dot(qd));
        if let ElementKind::Tyre(i) = self.kind {
            s -= road[i];
            sd -= road_rate[i];
        }
        self.k * s + self.c * sd
    }
}

/// The assembled model: elements, M, C, K and the road-input matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct Assembly {
    /// The nine elements: seat, four suspensions, four tyres (in that order).
    pub elements: Vec<Element>,
    /// Mass matrix, diag(m_seat, m_body, i_pitch, i_roll, m_wheel ×4) (kg, kg·m²).
    pub m: Mat8,
    /// Damping matrix (N·s/m, N·m·s/rad …).
    pub c: Mat8,
    /// Stiffness matrix (N/m, N·m/rad …).
    pub k: Mat8,
    /// Road-input stiffness matrix K_g (N/m): force on each DOF per metre of road height.
    pub kg: Mat8x4,
    /// Road-input damping matrix C_g (N·s/m).
    pub cg: Mat8x4,
}

fn unit(i: usize) -> Vec8 {
    let mut v = Vec8::zeros();
    v[i] = 1.0;
    v
}

/// Stretch row of a link from a body point to another DOF.
///
/// The body point lies `ahead` metres ahead of G and `left` metres left of G; it moves
/// `z_f − ahead·θ + left·φ` (MODEL.md signs). The stretch is `other − body point`
/// with `other_sign = +1` (seat above the body) or `body point − other` with `−1`
/// (suspension: body corner above its wheel).
fn body_link(other: usize, other_sign: f64, ahead: f64, left: f64) -> Vec8 {
    let mut body = Vec8::zeros();
    body[1] = 1.0;
    body[2] = -ahead;
    body[3] = left;
    (unit(other) - body) * other_sign
}

impl Assembly {
    /// Assembles the model of `v`, element by element.
    pub fn new(v: &Vehicle) -> Self {
        let mut elements = Vec::with_capacity(9);
        // Seat: attachment L_f − L_psf ahead of G and L_l − L_psl left of G. Its stretch is
        // z_p − z_f + (L_f − L_psf)θ − (L_l − L_psl)φ, the row of MODEL.md.
        elements.push(Element {
            kind: ElementKind::Seat,
            k: v.k_seat,
            c: v.c_seat,
            b: body_link(
                0,
                1.0,
                v.l_front - v.seat_from_front,
                v.l_left - v.seat_from_left,
            ),
        });
        // Corner positions relative to G: (ahead, left) for fl, rl, fr, rr.
        let corners = [
            (v.l_front, v.l_left),
            (-v.l_rear, v.l_left),
            (v.l_front, -v.l_right),
            (-v.l_rear, -v.l_right),
        ];
        for (i, &(ahead, left)) in corners.iter().enumerate() {
            let front = i % 2 == 0;
            let (k, c) = if front {
                (v.k_front, v.c_front)
            } else {
                (v.k_rear, v.c_rear)
            };
            elements.push(Element {
                kind: ElementKind::Suspension(i),
                k,
                c,
                b: body_link(4 + i, -1.0, ahead, left),
            });
        }
        for i in 0..4 {
            let front = i % 2 == 0;
            let (k, c) = if front {
                (v.k_tire_front, v.c_tire_front)
            } else {
                (v.k_tire_rear, v.c_tire_rear)
            };
            elements.push(Element {
                kind: ElementKind::Tyre(i),
                k,
                c,
                b: unit(4 + i),
            });
        }

        let masses = [
            v.m_seat,
            v.m_body,
            v.i_pitch,
            v.i_roll,
            v.wheel_mass(0),
            v.wheel_mass(1),
            v.wheel_mass(2),
            v.wheel_mass(3),
        ];
        let m = Mat8::from_diagonal(&Vec8::from_column_slice(&masses));
        let mut k = Mat8::zeros();
        let mut c = Mat8::zeros();
        let mut kg = Mat8x4::zeros();
        let mut cg = Mat8x4::zeros();
        for e in &elements {
            let bbt = e.b * e.b.transpose();
            k += bbt * e.k;
            c += bbt * e.c;
            if let ElementKind::Tyre(i) = e.kind {
                // Tyre stretch z_w − u: the road term moves to the right-hand side.
                kg[(4 + i, i)] += e.k;
                cg[(4 + i, i)] += e.c;
            }
        }
        Self {
            elements,
            m,
            c,
            k,
            kg,
            cg,
        }
    }

    /// Gravity load vector (N, N·m): weights of the seat, the body and the wheels, acting
    /// down; the body's weight acts at G so it adds no moment.
    pub fn gravity_load(&self) -> Vec8 {
        let mut f = Vec8::zeros();
        for i in [0, 1, 4, 5, 6, 7] {
            f[i] = -GRAVITY * self.m[(i, i)];
        }
        f
    }

    /// Static deflection under gravity, `K q = f_gravity` (m, rad). Zero if K is singular.
    pub fn static_deflection(&self) -> Vec8 {
        self.k
            .cholesky()
            .map(|ch| ch.solve(&self.gravity_load()))
            .unwrap_or_else(Vec8::zeros)
    }

    /// Static tyre loads (N, compression positive), corner order fl, rl, fr, rr.
    pub fn static_tyre_loads(&self) -> [f64; 4] {
        let q = self.static_deflection();
        let zero = [0.0; 4];
        let mut out = [0.0; 4];
        for e in &self.elements {
            if let ElementKind::Tyre(i) = e.kind {
                out[i] = -e.force(&q, &Vec8::zeros(), &zero, &zero);
            }
        }
        out
    }
}
