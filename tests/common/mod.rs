//! Shared helpers of the validation tests: the paper's equations of motion typed as
//! printed (with the MODEL.md typo corrections), a plain Jacobi eigen-solver and the
//! closed-form road profiles; in [`physical`] the model with tyres that leave the road and end
//! stops, with an event-located RK4 reference. Nothing here calls the engine.
#![allow(dead_code)]

pub mod physical;

use std::f64::consts::PI;

/// Geometry of the car (m), in the paper's symbols.
#[derive(Debug, Clone, Copy)]
pub struct Geom {
    /// L_f: G to the front axle.
    pub lf: f64,
    /// L_R: G to the rear axle.
    pub lr: f64,
    /// L_l: G to the left wheels.
    pub ll: f64,
    /// L_r: G to the right wheels.
    pub lrt: f64,
    /// L_psf: seat behind the front axle.
    pub lpsf: f64,
    /// L_psl: seat right of the left wheels.
    pub lpsl: f64,
}

/// Table I of the paper, written out here (not taken from the engine).
#[derive(Debug, Clone, Copy)]
pub struct PaperCar {
    pub m_seat: f64,
    pub m_body: f64,
    pub m_wheel: f64,
    pub i_pitch: f64,
    pub i_roll: f64,
    pub k_seat: f64,
    pub c_seat: f64,
    pub k_front: f64,
    pub c_front: f64,
    pub k_rear: f64,
    pub c_rear: f64,
    pub k_tf: f64,
    pub c_tf: f64,
    pub k_tr: f64,
    pub c_tr: f64,
    pub g: Geom,
}

/// The paper's car (Table I).
pub const PAPER: PaperCar = PaperCar {
    m_seat: 80.0,
    m_body: 1500.0,
    m_wheel: 50.0,
    i_pitch: 1680.0,
    i_roll: 1500.0,
    k_seat: 8000.0,
    c_seat: 600.0,
    k_front: 30000.0,
    c_front: 1200.0,
    k_rear: 20000.0,
    c_rear: 1000.0,
    k_tf: 150_000.0,
    c_tf: 60.0,
    k_tr: 120_000.0,
    c_tr: 50.0,
    g: Geom {
        lf: 1.4,
        lr: 1.1,
        ll: 0.75,
        lrt: 0.75,
        lpsf: 1.0,
        lpsl: 0.4,
    },
};

pub type M8 = [[f64; 8]; 8];

/// The coefficient matrix of the paper's equations (1)–(8), row = equation, column = DOF
/// (z_p, z_f, θ, φ, z_flw, z_rlw, z_frw, z_rrw), typed from the printed equations with
/// the corrections of MODEL.md (eq. 3 and 4: k_p(L_l − L_psl)(L_f − L_psf); eq. 5: +L_l φ).
/// `p` is the seat coefficient, `s` = [fl, rl, fr, rr] the suspensions, `w` the tyres.
/// The same function gives K (springs) and C (dampers): the damper terms have the same
/// structure.
pub fn paper_equations(p: f64, s: [f64; 4], w: [f64; 4], g: &Geom) -> M8 {
    let [fl, rl, fr, rr] = s;
    let Geom {
        lf,
        lr,
        ll,
        lrt,
        lpsf,
        lpsl,
    } = *g;
    let mut k = [[0.0; 8]; 8];
    // (1)
    k[0][0] = p;
    k[0][1] = -p;
    k[0][2] = p * (lf - lpsf);
    k[0][3] = p * (lpsl - ll);
    // (2)
    k[1][0] = -p;
    k[1][1] = p + fl + rl + fr + rr;
    k[1][2] = -p * (lf - lpsf) - fl * lf + rl * lr - fr * lf + rr * lr;
    k[1][3] = -p * (lpsl - ll) + fl * ll + rl * ll - fr * lrt - rr * lrt;
    k[1][4] = -fl;
    k[1][5] = -rl;
    k[1][6] = -fr;
    k[1][7] = -rr;
    // (3)
    k[2][0] = -(p * (lpsf - lf));
    k[2][1] = -((fl + fr) * lf - (rl + rr) * lr + p * (lf - lpsf));
    k[2][2] = (fl + fr) * lf * lf + (rl + rr) * lr * lr + p * (lf - lpsf).powi(2);
    k[2][3] =
        -((fl * ll - fr * lrt) * lf + (rr * lrt - rl * ll) * lr + p * (ll - lpsl) * (lf - lpsf));
    k[2][4] = fl * lf;
    k[2][5] = -rl * lr;
    k[2][6] = fr * lf;
    k[2][7] = -rr * lr;
    // (4)
    k[3][0] = -(p * (ll - lpsl));
    k[3][1] = -((fr + rr) * lrt - (fl + rl) * ll + p * (lpsl - ll));
    k[3][2] =
        -((rr * lr - fr * lf) * lrt + (fl * lf - rl * lr) * ll + p * (lf - lpsf) * (ll - lpsl));
    k[3][3] = (fr + rr) * lrt * lrt + (fl + rl) * ll * ll + p * (lpsl - ll).powi(2);
    k[3][4] = -fl * ll;
    k[3][5] = -rl * ll;
    k[3][6] = fr * lrt;
    k[3][7] = rr * lrt;
    // (5)–(8)
    k[4][1] = -fl;
    k[4][2] = fl * lf;
    k[4][3] = -fl * ll;
    k[4][4] = fl + w[0];
    k[5][1] = -rl;
    k[5][2] = -rl * lr;
    k[5][3] = -rl * ll;
    k[5][5] = rl + w[1];
    k[6][1] = -fr;
    k[6][2] = fr * lf;
    k[6][3] = fr * lrt;
    k[6][6] = fr + w[2];
    k[7][1] = -rr;
    k[7][2] = -rr * lr;
    k[7][3] = rr * lrt;
    k[7][7] = rr + w[3];
    k
}

impl PaperCar {
    /// Stiffness matrix from the equations.
    pub fn k(&self) -> M8 {
        let (f, r) = (self.k_front, self.k_rear);
        paper_equations(
            self.k_seat,
            [f, r, f, r],
            [self.k_tf, self.k_tr, self.k_tf, self.k_tr],
            &self.g,
        )
    }
    /// Damping matrix from the equations.
    pub fn c(&self) -> M8 {
        let (f, r) = (self.c_front, self.c_rear);
        paper_equations(
            self.c_seat,
            [f, r, f, r],
            [self.c_tf, self.c_tr, self.c_tf, self.c_tr],
            &self.g,
        )
    }
    /// Diagonal of the mass matrix.
    pub fn m(&self) -> [f64; 8] {
        let w = self.m_wheel;
        [
            self.m_seat,
            self.m_body,
            self.i_pitch,
            self.i_roll,
            w,
            w,
            w,
            w,
        ]
    }
    /// Tyre stiffnesses, corner order fl, rl, fr, rr (K_g's non-zeros).
    pub fn kt(&self) -> [f64; 4] {
        [self.k_tf, self.k_tr, self.k_tf, self.k_tr]
    }
    /// Tyre dampings, corner order (C_g's non-zeros).
    pub fn ct(&self) -> [f64; 4] {
        [self.c_tf, self.c_tr, self.c_tf, self.c_tr]
    }
    /// Wheelbase (m).
    pub fn wheelbase(&self) -> f64 {
        self.g.lf + self.g.lr
    }
}

/// Eigenvalues (ascending) and eigenvectors (columns, same order) of a symmetric matrix by
/// the cyclic Jacobi method.
#[allow(clippy::needless_range_loop)]
pub fn jacobi(a: &M8) -> ([f64; 8], M8) {
    let mut a = *a;
    let mut v = [[0.0; 8]; 8];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    let norm: f64 = a.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
    for _sweep in 0..100 {
        let off: f64 = (0..8)
            .flat_map(|i| (0..8).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i][j] * a[i][j])
            .sum::<f64>()
            .sqrt();
        if off < 1e-15 * norm {
            break;
        }
        for p in 0..8 {
            for q in p + 1..8 {
                if a[p][q] == 0.0 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..8 {
                    let (akp, akq) = (a[k][p], a[k][q]);
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..8 {
                    let (apk, aqk) = (a[p][k], a[q][k]);
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for row in v.iter_mut() {
                    let (vkp, vkq) = (row[p], row[q]);
                    row[p] = c * vkp - s * vkq;
                    row[q] = s * vkp + c * vkq;
                }
            }
        }
    }
    let mut order: Vec<usize> = (0..8).collect();
    order.sort_by(|&i, &j| a[i][i].total_cmp(&a[j][j]));
    let mut vals = [0.0; 8];
    let mut vecs = [[0.0; 8]; 8];
    for (c, &i) in order.iter().enumerate() {
        vals[c] = a[i][i];
        for r in 0..8 {
            vecs[r][c] = v[r][i];
        }
    }
    (vals, vecs)
}

/// Undamped natural frequencies (Hz, ascending) and mass-normalised shapes (columns) of
/// K φ = ω² M φ with M diagonal, via M^{-½} K M^{-½} and Jacobi.
pub fn natural_modes(m: &[f64; 8], k: &M8) -> ([f64; 8], M8) {
    let mut a = [[0.0; 8]; 8];
    for i in 0..8 {
        for j in 0..8 {
            a[i][j] = k[i][j] / (m[i] * m[j]).sqrt();
        }
    }
    let (w2, v) = jacobi(&a);
    let mut f = [0.0; 8];
    let mut shapes = [[0.0; 8]; 8];
    for c in 0..8 {
        f[c] = w2[c].sqrt() / (2.0 * PI);
        for r in 0..8 {
            shapes[r][c] = v[r][c] / m[r].sqrt();
        }
    }
    (f, shapes)
}

/// Raised-cosine bump ½E(1 − cos(2π(x − s)/G)) on s ≤ x ≤ s + G: (height, slope).
pub fn cosine_bump(x: f64, s: f64, g: f64, e: f64) -> (f64, f64) {
    let u = x - s;
    if !(0.0..=g).contains(&u) {
        return (0.0, 0.0);
    }
    let ph = 2.0 * PI * u / g;
    (0.5 * e * (1.0 - ph.cos()), PI * e / g * ph.sin())
}

/// The paper's road 1 (MODEL.md): 0.10 m × 1 m at 5 m, 0.05 m × 1 m at 16 m.
pub fn paper1(x: f64) -> (f64, f64) {
    let a = cosine_bump(x, 5.0, 1.0, 0.10);
    let b = cosine_bump(x, 16.0, 1.0, 0.05);
    (a.0 + b.0, a.1 + b.1)
}

/// The paper's road 2 (MODEL.md): two 0.05 m × 0.3 m bumps at 10 m and 13.3 m.
pub fn paper2(x: f64) -> (f64, f64) {
    let a = cosine_bump(x, 10.0, 0.3, 0.05);
    let b = cosine_bump(x, 13.3, 0.3, 0.05);
    (a.0 + b.0, a.1 + b.1)
}

/// |a/b − 1|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// ISO 2631-1 Annex A weighting |W(j2πf)| typed from the standard's formulas (band-limiting
/// high-pass f1 = 0.4 Hz and low-pass f2 = 100 Hz, Q = 1/√2; a-v transition f3 = f4, Q4 =
/// 0.63; upward step f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91), with plain complex
/// arithmetic on (re, im) pairs. `vertical`: Wk (f3 = f4 = 12.5 Hz, with the upward step),
/// else Wd (f3 = f4 = 2 Hz, no step).
pub fn iso_weighting(f: f64, vertical: bool) -> f64 {
    type C = (f64, f64);
    let mul = |a: C, b: C| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let div = |a: C, b: C| {
        let d = b.0 * b.0 + b.1 * b.1;
        ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
    };
    let w = 2.0 * PI * f;
    // s = jω; a quadratic c2 s² + c1 s + c0 at s = jω is (c0 − c2 ω², c1 ω)
    let quad = |c2: f64, c1: f64, c0: f64| (c0 - c2 * w * w, c1 * w);
    let q = std::f64::consts::FRAC_1_SQRT_2;
    let (w1, w2) = (2.0 * PI * 0.4, 2.0 * PI * 100.0);
    let hh = div(quad(1.0, 0.0, 0.0), quad(1.0, w1 / q, w1 * w1));
    let hl = div((w2 * w2, 0.0), quad(1.0, w2 / q, w2 * w2));
    let (f34, q4) = (if vertical { 12.5 } else { 2.0 }, 0.63);
    let (w3, w4) = (2.0 * PI * f34, 2.0 * PI * f34);
    let ht = div(
        quad(0.0, 1.0 / w3, 1.0),
        quad(1.0 / (w4 * w4), 1.0 / (q4 * w4), 1.0),
    );
    let mut h = mul(mul(hh, hl), ht);
    if vertical {
        let (w5, q5, w6, q6) = (2.0 * PI * 2.37, 0.91, 2.0 * PI * 3.35, 0.91);
        let hs = div(quad(1.0, w5 / q5, w5 * w5), quad(1.0, w6 / q6, w6 * w6));
        h = mul(h, hs);
    }
    (h.0 * h.0 + h.1 * h.1).sqrt()
}
