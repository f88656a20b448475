//! Natural frequencies and mode shapes: undamped (K φ = ω² M φ) and damped (state space).

use nalgebra::{SMatrix, SymmetricEigen};
use serde::Serialize;

use crate::model::assembly::{Assembly, Mat8, Vec8};
use crate::model::vehicle::{DOF_NAMES, NDOF};

/// One mode of the vehicle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Undamped natural frequency (Hz).
    pub frequency_hz: f64,
    /// Damped natural frequency (Hz); 0 for an overdamped mode.
    pub damped_frequency_hz: f64,
    /// Damping ratio ζ (1).
    pub damping_ratio: f64,
    /// Mass-normalised mode shape (φᵀ M φ = 1), in DOF order (m or rad per √kg).
    pub shape: [f64; NDOF],
    /// The dominant motion in words ("body bounce", "pitch", "roll", "seat", "wheel hop front" …).
    pub label: String,
}

/// The eight modes of a vehicle, lowest frequency first.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Modes {
    /// Modes sorted by undamped frequency.
    pub modes: Vec<Mode>,
}

/// Solves the symmetric generalised eigenproblem K φ = ω² M φ for a diagonal, positive
/// M, through A = M^{-½} K M^{-½}. Returns (ω² (rad²/s²), mass-normalised shapes as
/// columns), sorted by ω².
pub fn undamped(m: &Mat8, k: &Mat8) -> (Vec8, Mat8) {
    let mut s = Vec8::zeros();
    for i in 0..NDOF {
        s[i] = 1.0 / m[(i, i)].sqrt();
    }
    let sm = Mat8::from_diagonal(&s);
    let a = sm * k * sm;
    let a = (a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..NDOF).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let mut w2 = Vec8::zeros();
    let mut shapes = Mat8::zeros();
    for (c, &i) in order.iter().enumerate() {
        w2[c] = eig.eigenvalues[i];
        let mut phi = sm * eig.eigenvectors.column(i);
        // Sign convention: the largest component positive.
        let imax = phi.iamax();
        if phi[imax] < 0.0 {
            phi = -phi;
        }
        shapes.set_column(c, &phi);
    }
    (w2, shapes)
}

/// Eigenvalues λ of the first-order system ẋ = A x, x = (q, q̇), with
/// A = [[0, I], [−M⁻¹K, −M⁻¹C]]: pairs λ = −ζω ± jω√(1−ζ²).
pub fn state_space_eigenvalues(m: &Mat8, c: &Mat8, k: &Mat8) -> Vec<(f64, f64)> {
    let minv = m.try_inverse().unwrap_or_else(Mat8::zeros);
    let mut a = SMatrix::<f64, 16, 16>::zeros();
    for i in 0..NDOF {
        a[(i, NDOF + i)] = 1.0;
    }
    let mk = -(minv * k);
    let mc = -(minv * c);
    for i in 0..NDOF {
        for j in 0..NDOF {
            a[(NDOF + i, j)] = mk[(i, j)];
            a[(NDOF + i, NDOF + j)] = mc[(i, j)];
        }
    }
    a.complex_eigenvalues()
        .iter()
        .map(|z| (z.re, z.im))
        .collect()
}

/// Names the dominant motion of a mass-normalised mode shape by where its kinetic
/// energy (½ m φᵢ² per unit ω²) sits.
pub fn label(m: &Mat8, shape: &[f64; NDOF]) -> String {
    let e: Vec<f64> = (0..NDOF).map(|i| m[(i, i)] * shape[i] * shape[i]).collect();
    let total: f64 = e.iter().sum();
    let (imax, _) = e.iter().enumerate().fold(
        (0, f64::MIN),
        |acc, (i, &x)| if x > acc.1 { (i, x) } else { acc },
    );
    let front = e[4] + e[6];
    let rear = e[5] + e[7];
    if front + rear > 0.5 * total {
        // A wheel mode: front or rear axle, in phase (hop) or out of phase (tramp).
        let (l, r) = if front >= rear { (4, 6) } else { (5, 7) };
        let axle = if front >= rear { "front" } else { "rear" };
        let same = shape[l] * shape[r] >= 0.0;
        let kind = if same { "wheel hop" } else { "wheel tramp" };
        return format!("{kind} {axle}");
    }
    match DOF_NAMES[imax] {
        "seat" => "seat".to_owned(),
        "body" => "body bounce".to_owned(),
        "pitch" => "pitch".to_owned(),
        "roll" => "roll".to_owned(),
        other => other.to_owned(),
    }
}

impl Modes {
    /// The modes of an assembled vehicle.
    pub fn of(asm: &Assembly) -> Self {
        let (w2, shapes) = undamped(&asm.m, &asm.k);
        // Damped poles with Im > 0 (one of each conjugate pair), and real (overdamped) poles.
        let poles = state_space_eigenvalues(&asm.m, &asm.c, &asm.k);
        let mut osc: Vec<(f64, f64)> = poles.iter().copied().filter(|p| p.1 > 1e-9).collect();
        osc.sort_by(|a, b| a.0.hypot(a.1).total_cmp(&b.0.hypot(b.1)));
        let modes = (0..NDOF)
            .map(|i| {
                let w = w2[i].max(0.0).sqrt();
                let mut shape = [0.0; NDOF];
                for (j, s) in shape.iter_mut().enumerate() {
                    *s = shapes[(j, i)];
                }
                // Match the damped pole whose magnitude (≈ undamped ω) is nearest.
                let best = osc
                    .iter()
                    .enumerate()
                    .min_by(|a, b| {
                        let da = (a.1.0.hypot(a.1.1) - w).abs();
                        let db = (b.1.0.hypot(b.1.1) - w).abs();
                        da.total_cmp(&db)
                    })
                    .map(|(j, p)| (j, *p));
                let (wd, zeta) = match best {
                    Some((j, p)) if (p.0.hypot(p.1) - w).abs() < 0.5 * w => {
                        osc.remove(j);
                        let mag = p.0.hypot(p.1);
                        (p.1, -p.0 / mag)
                    }
                    _ => (0.0, 1.0),
                };
                Mode {
                    frequency_hz: w / std::f64::consts::TAU,
                    damped_frequency_hz: wd / std::f64::consts::TAU,
                    damping_ratio: zeta,
                    label: label(&asm.m, &shape),
                    shape,
                }
            })
            .collect();
        Self { modes }
    }

    /// Undamped natural frequencies (Hz), lowest first.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.frequency_hz).collect()
    }

    /// Shortest undamped natural period (s).
    pub fn shortest_period(&self) -> f64 {
        let fmax = self
            .modes
            .iter()
            .map(|m| m.frequency_hz)
            .fold(0.0, f64::max);
        1.0 / fmax
    }
}
