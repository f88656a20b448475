//! The interface of a piecewise-linear element (a tyre that leaves the road, an end stop): its
//! stretch row, its pieces and the linear law on each. The elements are model; the solver that
//! integrates them (`solver::nonlinear`) uses this interface from below.

use nalgebra::SVector;

/// The linear law of one piece, as a tension added to the base system along the element's
/// stretch row `b`: `Δf = k·s + c·ṡ + w·inputs + f0` with `s = b·d`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Law<const R: usize> {
    /// Added stiffness (N/m along the stretch).
    pub k: f64,
    /// Added damping (N·s/m along the stretch).
    pub c: f64,
    /// Coefficients of the inputs (N per unit of each input).
    pub w: SVector<f64, R>,
    /// Constant tension (N).
    pub f0: f64,
}

impl<const R: usize> Law<R> {
    /// No force beyond the base system's.
    pub fn zero() -> Self {
        Self {
            k: 0.0,
            c: 0.0,
            w: SVector::zeros(),
            f0: 0.0,
        }
    }

    /// The tension `Δf` at stretch `s`, rate `sd`, inputs `w`.
    pub fn tension(&self, s: f64, sd: f64, w: &SVector<f64, R>) -> f64 {
        self.k * s + self.c * sd + self.w.dot(w) + self.f0
    }
}

/// An element whose force is piecewise linear in its stretch, its rate and the inputs.
///
/// Pieces are numbered 0..4. The margin is a continuous function that is positive while the
/// element stays on its piece and crosses zero where it leaves it.
pub trait PiecewiseElement<const N: usize, const R: usize> {
    /// The stretch row: stretch `s = b·d` (m, rad).
    fn row(&self) -> SVector<f64, N>;
    /// The piece the element is on at stretch `s`, rate `sd` and inputs `w`.
    fn piece_at(&self, s: f64, sd: f64, w: &SVector<f64, R>) -> u8;
    /// Positive while `(s, sd, w)` lies inside `piece`; zero on its boundary.
    fn margin(&self, piece: u8, s: f64, sd: f64, w: &SVector<f64, R>) -> f64;
    /// The piece entered when leaving `piece` at `(s, sd, w)` (on its boundary).
    fn next_piece(&self, piece: u8, s: f64, sd: f64, w: &SVector<f64, R>) -> u8;
    /// The linear law on `piece`, relative to the base system.
    fn law(&self, piece: u8) -> Law<R>;
    /// What the element is, for error messages.
    fn name(&self) -> &str;
}
