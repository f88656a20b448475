//! What the central plots show: displacements, velocities, accelerations or forces (the view
//! selector).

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

    /// The selector label.
    pub fn label(self) -> &'static str {
        match self {
            View::Displacement => "Displacement",
            View::Velocity => "Velocity",
            View::Acceleration => "Acceleration",
            View::Force => "Force",
        }
    }
}
