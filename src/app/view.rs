//! What the central plots show: displacements, velocities, accelerations or forces (the view
//! selector), the four panels, and the column and unit each panel reads in each view.

use super::i18n::tr;
use crate::pipeline::simulate::{COL_A, COL_F, COL_V, COL_X};

/// What the central plots show.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum View {
    /// Displacements (mm; pitch and roll in degrees).
    Displacement,
    /// Velocities (mm/s; deg/s).
    Velocity,
    /// Accelerations (m/s²; deg/s²), with the ISO 2631-1 comfort bands.
    Acceleration,
    /// Inertial forces f_seat, f_body (N) and moments m_pitch, m_roll (N·m).
    Force,
}

impl View {
    /// All views, in selector order.
    pub const ALL: [View; 4] = [
        View::Displacement,
        View::Velocity,
        View::Acceleration,
        View::Force,
    ];

    /// The selector label, in the page's language.
    pub fn label(self) -> &'static str {
        match self {
            View::Displacement => tr("Displacement"),
            View::Velocity => tr("Velocity"),
            View::Acceleration => tr("Acceleration"),
            View::Force => tr("Force"),
        }
    }

    /// The view named inside a sentence ("… its time (displacement view)"), in the page's
    /// language.
    pub fn in_sentence(self) -> &'static str {
        match self {
            View::Displacement => tr("displacement"),
            View::Velocity => tr("velocity"),
            View::Acceleration => tr("acceleration"),
            View::Force => tr("force"),
        }
    }
}

/// A panel's title in the page's language.
pub(crate) type Title = fn() -> &'static str;

/// One of the four panels: title, DOF index (0 seat … 3 roll), whether angular.
pub(crate) const PANELS: [(Title, usize, bool); 4] = [
    (|| tr("Seat vertical"), 0, false),
    (|| tr("Body vertical"), 1, false),
    (|| tr("Pitch"), 2, true),
    (|| tr("Roll"), 3, true),
];

/// What panel `dof` shows in `view`, in words ("Seat displacement", "Pitch moment").
pub fn quantity_words(view: View, dof: usize) -> &'static str {
    match (view, dof) {
        (View::Displacement, 0) => tr("Seat displacement"),
        (View::Displacement, 1) => tr("Body displacement"),
        (View::Displacement, 2) => tr("Pitch angle"),
        (View::Displacement, _) => tr("Roll angle"),
        (View::Velocity, 0) => tr("Seat velocity"),
        (View::Velocity, 1) => tr("Body velocity"),
        (View::Velocity, 2) => tr("Pitch rate"),
        (View::Velocity, _) => tr("Roll rate"),
        (View::Acceleration, 0) => tr("Seat acceleration"),
        (View::Acceleration, 1) => tr("Body acceleration"),
        (View::Acceleration, 2) => tr("Pitch acceleration"),
        (View::Acceleration, _) => tr("Roll acceleration"),
        (View::Force, 0) => tr("Seat force"),
        (View::Force, 1) => tr("Body force"),
        (View::Force, 2) => tr("Pitch moment"),
        (View::Force, _) => tr("Roll moment"),
    }
}

/// Column, scale to display units and unit of panel `dof` in `view`.
pub fn column_of(view: View, dof: usize) -> (usize, f64, &'static str) {
    let angular = dof >= 2;
    let deg = 180.0 / std::f64::consts::PI;
    match view {
        View::Displacement if angular => (COL_X + dof, deg, "deg"),
        View::Displacement => (COL_X + dof, 1000.0, "mm"),
        View::Velocity if angular => (COL_V + dof, deg, "deg/s"),
        View::Velocity => (COL_V + dof, 1000.0, "mm/s"),
        View::Acceleration if angular => (COL_A + dof, deg, "deg/s²"),
        View::Acceleration => (COL_A + dof, 1.0, "m/s²"),
        View::Force if angular => (COL_F + dof, 1.0, "N·m"),
        View::Force => (COL_F + dof, 1.0, "N"),
    }
}
