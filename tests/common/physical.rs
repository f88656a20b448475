//! An independent reference for the physical model (MODEL.md, "Beyond the paper"): tyres that
//! leave the road and end stops on the seat and the struts, written here from the paper's
//! equations (`super::paper_equations`) and the attachment geometry, integrated by classical
//! RK4 with the contact state held fixed within each RK4 step and every switch located by
//! bisection on the step length. Nothing here calls the engine.
// Index loops read as the matrix algebra they type out.
#![allow(clippy::needless_range_loop)]

use super::{Geom, M8, PaperCar, paper_equations};

/// Standard gravity (m/s²).
pub const G: f64 = 9.80665;

/// The physical settings, as MODEL.md names them.
#[derive(Debug, Clone, Copy)]
pub struct Physical {
    /// `tyre_contact = liftoff`.
    pub liftoff: bool,
    /// `seat_stroke` (m).
    pub seat_stroke: Option<f64>,
    /// `k_seat_stop` (N/m).
    pub k_seat_stop: f64,
    /// `susp_stroke` (m).
    pub susp_stroke: Option<f64>,
    /// `k_susp_stop` (N/m).
    pub k_susp_stop: f64,
}

impl Physical {
    /// Lift-off tyres, no stops.
    pub fn liftoff() -> Self {
        Self {
            liftoff: true,
            seat_stroke: None,
            k_seat_stop: 100_000.0,
            susp_stroke: None,
            k_susp_stop: 200_000.0,
        }
    }
}

/// One output row of the reference.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// Displacements (DOF order).
    pub q: [f64; 8],
    /// Velocities.
    pub qd: [f64; 8],
    /// Accelerations from the equations of motion at that instant.
    pub qdd: [f64; 8],
    /// Element forces (N, tension positive): seat, struts fl rl fr rr (with their stops),
    /// tyres fl rl fr rr (dynamic, relative to static: +static load when off the road).
    pub force: [f64; 9],
}

/// A located switch: element (0 seat, 1–4 struts, 5–8 tyres), its new mode, time.
#[derive(Debug, Clone, Copy)]
pub struct Switch {
    /// Time (s).
    pub t: f64,
    /// Element index.
    pub element: usize,
    /// New mode: tyres 1 = on the road, 0 = off; stops 0 = free, 1 = extended, 2 = compressed.
    pub mode: u8,
}

/// The reference's result.
#[derive(Debug, Clone)]
pub struct Reference {
    /// One sample per output time.
    pub rows: Vec<Sample>,
    /// Every switch, in time order.
    pub switches: Vec<Switch>,
    /// Static tyre loads (N).
    pub loads: [f64; 4],
}

impl Reference {
    /// Flights of tyre `corner` as (lift-off, landing) pairs; one still going ends at `t_end`.
    pub fn flights(&self, corner: usize) -> Vec<(f64, f64)> {
        let mut out = Vec::new();
        let mut open = None;
        for s in self.switches.iter().filter(|s| s.element == 5 + corner) {
            if s.mode == 0 {
                open = Some(s.t);
            } else if let Some(t0) = open.take() {
                out.push((t0, s.t));
            }
        }
        if let Some(t0) = open {
            out.push((t0, self.rows.last().map_or(t0, |r| r.t)));
        }
        out
    }

    /// Time tyre `corner` spent off the road (s).
    pub fn airborne(&self, corner: usize) -> f64 {
        self.flights(corner).iter().map(|(a, b)| b - a).sum()
    }

    /// Times a stop (0 seat, 1–4 struts) was met from free travel.
    pub fn hits(&self, element: usize) -> usize {
        self.switches
            .iter()
            .filter(|s| s.element == element && s.mode != 0)
            .count()
    }
}

/// The equations of motion, written out: linear part without tyres, tyre and stop laws.
pub struct Model {
    m: [f64; 8],
    k: M8,
    c: M8,
    kt: [f64; 4],
    ct: [f64; 4],
    /// Static tyre loads (N), compression positive.
    pub loads: [f64; 4],
    /// Stretch rows: seat, struts fl rl fr rr.
    rows: [[f64; 8]; 5],
    ke: [f64; 5],
    ce: [f64; 5],
    stroke: [Option<f64>; 5],
    kstop: [f64; 5],
    liftoff: bool,
}

fn solve8(a: &M8, b: &[f64; 8]) -> [f64; 8] {
    // Gaussian elimination with partial pivoting.
    let mut m = *a;
    let mut x = *b;
    for col in 0..8 {
        let p = (col..8)
            .max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))
            .unwrap();
        m.swap(col, p);
        x.swap(col, p);
        for r in col + 1..8 {
            let f = m[r][col] / m[col][col];
            for c in col..8 {
                m[r][c] -= f * m[col][c];
            }
            x[r] -= f * x[col];
        }
    }
    for col in (0..8).rev() {
        let mut s = x[col];
        for c in col + 1..8 {
            s -= m[col][c] * x[c];
        }
        x[col] = s / m[col][col];
    }
    x
}

fn dot(a: &[f64; 8], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl Model {
    /// The car and its physical settings.
    pub fn new(car: &PaperCar, ph: &Physical) -> Self {
        let Geom {
            lf,
            lr,
            ll,
            lrt,
            lpsf,
            lpsl,
        } = car.g;
        let (kf, kr, cf, cr) = (car.k_front, car.k_rear, car.c_front, car.c_rear);
        let k = paper_equations(car.k_seat, [kf, kr, kf, kr], [0.0; 4], &car.g);
        let c = paper_equations(car.c_seat, [cf, cr, cf, cr], [0.0; 4], &car.g);
        let kt = car.kt();
        let ct = car.ct();
        // Static equilibrium with the tyres: K_full q = gravity loads.
        let mut kfull = k;
        for i in 0..4 {
            kfull[4 + i][4 + i] += kt[i];
        }
        let m = car.m();
        let grav = [
            -m[0] * G,
            -m[1] * G,
            0.0,
            0.0,
            -m[4] * G,
            -m[5] * G,
            -m[6] * G,
            -m[7] * G,
        ];
        let qs = solve8(&kfull, &grav);
        let loads = [0, 1, 2, 3].map(|i| -kt[i] * qs[4 + i]);
        // Seat: z_p − (z_f − (L_f − L_psf)θ + (L_l − L_psl)φ); strut: body corner − wheel.
        let mut rows = [[0.0; 8]; 5];
        rows[0] = [1.0, -1.0, lf - lpsf, -(ll - lpsl), 0.0, 0.0, 0.0, 0.0];
        let corner = [(lf, ll), (-lr, ll), (lf, -lrt), (-lr, -lrt)];
        for (i, (ahead, left)) in corner.iter().enumerate() {
            rows[1 + i][1] = 1.0;
            rows[1 + i][2] = -ahead;
            rows[1 + i][3] = *left;
            rows[1 + i][4 + i] = -1.0;
        }
        Self {
            m,
            k,
            c,
            kt,
            ct,
            loads,
            rows,
            ke: [car.k_seat, kf, kr, kf, kr],
            ce: [car.c_seat, cf, cr, cf, cr],
            stroke: [
                ph.seat_stroke,
                ph.susp_stroke,
                ph.susp_stroke,
                ph.susp_stroke,
                ph.susp_stroke,
            ],
            kstop: [
                ph.k_seat_stop,
                ph.k_susp_stop,
                ph.k_susp_stop,
                ph.k_susp_stop,
                ph.k_susp_stop,
            ],
            liftoff: ph.liftoff,
        }
    }

    /// Tyre deflection δ = δ_static + u − z_w and its rate.
    fn deflection(&self, i: usize, y: &[f64; 16], u: &[f64; 4], ud: &[f64; 4]) -> (f64, f64) {
        (
            self.loads[i] / self.kt[i] + u[i] - y[4 + i],
            ud[i] - y[12 + i],
        )
    }

    /// The stop's own tension at stretch s in mode `mode`.
    fn stop_force(&self, j: usize, s: f64, mode: u8) -> f64 {
        let stroke = self.stroke[j].unwrap_or(f64::INFINITY);
        match mode {
            1 => self.kstop[j] * (s - stroke),
            2 => self.kstop[j] * (s + stroke),
            _ => 0.0,
        }
    }

    /// Normal force of tyre i (compression positive) with the mode held: the linear law when
    /// on (also continued past its boundary inside an RK4 step), 0 when off.
    fn normal(&self, i: usize, on: bool, y: &[f64; 16], u: &[f64; 4], ud: &[f64; 4]) -> f64 {
        let (d, dd) = self.deflection(i, y, u, ud);
        if on {
            self.kt[i] * d + self.ct[i] * dd
        } else {
            0.0
        }
    }

    /// ẏ for y = (q, q̇) in `mode` (tyres 0..4 then stops 4..9).
    fn deriv(&self, y: &[f64; 16], mode: &[u8; 9], u: &[f64; 4], ud: &[f64; 4]) -> [f64; 16] {
        let mut f = [0.0; 8];
        for i in 0..8 {
            for j in 0..8 {
                f[i] -= self.k[i][j] * y[j] + self.c[i][j] * y[8 + j];
            }
        }
        for i in 0..4 {
            // The tyre's force on its wheel beyond static: N − static load.
            f[4 + i] += self.normal(i, mode[i] == 1, y, u, ud) - self.loads[i];
        }
        for j in 0..5 {
            if self.stroke[j].is_some() {
                let s = dot(&self.rows[j], &y[..8]);
                let fs = self.stop_force(j, s, mode[4 + j]);
                for (fi, b) in f.iter_mut().zip(&self.rows[j]) {
                    *fi -= b * fs;
                }
            }
        }
        let mut out = [0.0; 16];
        out[..8].copy_from_slice(&y[8..]);
        for i in 0..8 {
            out[8 + i] = f[i] / self.m[i];
        }
        out
    }

    /// Signed distance of element e (tyres 0..4, stops 4..9) from leaving `mode`.
    fn margin(&self, e: usize, mode: u8, y: &[f64; 16], u: &[f64; 4], ud: &[f64; 4]) -> f64 {
        if e < 4 {
            if !self.liftoff {
                return 1.0;
            }
            let (d, dd) = self.deflection(e, y, u, ud);
            let g = (self.kt[e] * d).min(self.kt[e] * d + self.ct[e] * dd);
            if mode == 1 { g } else { -g }
        } else {
            let j = e - 4;
            let Some(stroke) = self.stroke[j] else {
                return 1.0;
            };
            let s = dot(&self.rows[j], &y[..8]);
            match mode {
                0 => stroke - s.abs(),
                1 => s - stroke,
                _ => -s - stroke,
            }
        }
    }

    fn flip(&self, e: usize, mode: u8, y: &[f64; 16]) -> u8 {
        if e < 4 {
            1 - mode
        } else if mode != 0 {
            0
        } else if dot(&self.rows[e - 4], &y[..8]) >= 0.0 {
            1
        } else {
            2
        }
    }

    fn sample(&self, t: f64, y: &[f64; 16], mode: &[u8; 9], u: &[f64; 4], ud: &[f64; 4]) -> Sample {
        let d = self.deriv(y, mode, u, ud);
        let mut force = [0.0; 9];
        for j in 0..5 {
            let s = dot(&self.rows[j], &y[..8]);
            let sd = dot(&self.rows[j], &y[8..]);
            force[j] = self.ke[j] * s + self.ce[j] * sd;
            if self.stroke[j].is_some() {
                force[j] += self.stop_force(j, s, mode[4 + j]);
            }
        }
        for i in 0..4 {
            force[5 + i] = self.loads[i] - self.normal(i, mode[i] == 1, y, u, ud);
        }
        Sample {
            t,
            q: y[..8].try_into().unwrap(),
            qd: y[8..].try_into().unwrap(),
            qdd: d[8..].try_into().unwrap(),
            force,
        }
    }
}

/// Integrates `car` with `ph` over `road` (height and slope at x; both tracks alike) at `v`
/// (m/s), samples every `dt` for `steps` steps, `sub` RK4 steps per sample; switches located
/// to 1e-13 s.
pub fn solve(
    car: &PaperCar,
    ph: &Physical,
    road: fn(f64) -> (f64, f64),
    v: f64,
    dt: f64,
    steps: u64,
    sub: usize,
) -> Reference {
    let md = Model::new(car, ph);
    let wb = car.wheelbase();
    let inputs = |t: f64| {
        let (hf, sf) = road(v * t);
        let (hr, sr) = road(v * t - wb);
        ([hf, hr, hf, hr], [v * sf, v * sr, v * sf, v * sr])
    };
    let rk4 = |y: &[f64; 16], t: f64, h: f64, mode: &[u8; 9]| {
        let f = |t: f64, y: &[f64; 16]| {
            let (u, ud) = inputs(t);
            md.deriv(y, mode, &u, &ud)
        };
        let axpy = |y: &[f64; 16], k: &[f64; 16], s: f64| {
            let mut o = *y;
            for i in 0..16 {
                o[i] += s * k[i];
            }
            o
        };
        let k1 = f(t, y);
        let k2 = f(t + h / 2.0, &axpy(y, &k1, h / 2.0));
        let k3 = f(t + h / 2.0, &axpy(y, &k2, h / 2.0));
        let k4 = f(t + h, &axpy(y, &k3, h));
        let mut o = *y;
        for i in 0..16 {
            o[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        o
    };
    let leaving = |y: &[f64; 16], t: f64, mode: &[u8; 9]| {
        let (u, ud) = inputs(t);
        (0..9).any(|e| md.margin(e, mode[e], y, &u, &ud) <= 0.0)
    };
    let mut y = [0.0; 16];
    // At rest on the road, stops free.
    let mut mode = [1, 1, 1, 1, 0, 0, 0, 0, 0];
    let mut switches = Vec::new();
    let (u0, ud0) = inputs(0.0);
    let mut rows = vec![md.sample(0.0, &y, &mode, &u0, &ud0)];
    for n in 0..steps {
        for k in 0..sub {
            let mut ta = n as f64 * dt + k as f64 * dt / sub as f64;
            let tb = if k + 1 == sub {
                (n + 1) as f64 * dt
            } else {
                n as f64 * dt + (k + 1) as f64 * dt / sub as f64
            };
            loop {
                let y1 = rk4(&y, ta, tb - ta, &mode);
                if !leaving(&y1, tb, &mode) {
                    y = y1;
                    break;
                }
                // Bisection on the step length for the first switch.
                let (mut lo, mut hi) = (0.0, tb - ta);
                while hi - lo > 1e-13 {
                    let mid = 0.5 * (lo + hi);
                    if leaving(&rk4(&y, ta, mid, &mode), ta + mid, &mode) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                let full = tb - ta;
                y = rk4(&y, ta, hi, &mode);
                ta = if hi >= full { tb } else { ta + hi };
                let (u, ud) = inputs(ta);
                for e in 0..9 {
                    if md.margin(e, mode[e], &y, &u, &ud) <= 0.0 {
                        mode[e] = md.flip(e, mode[e], &y);
                        let element = if e < 4 { 5 + e } else { e - 4 };
                        switches.push(Switch {
                            t: ta,
                            element,
                            mode: mode[e],
                        });
                    }
                }
                if ta >= tb {
                    break;
                }
            }
        }
        let t = (n + 1) as f64 * dt;
        let (u, ud) = inputs(t);
        rows.push(md.sample(t, &y, &mode, &u, &ud));
    }
    Reference {
        rows,
        switches,
        loads: md.loads,
    }
}
