//! The arrangement chosen from the page's width: phone, tablet, laptop, projector, with the
//! breakpoints and each arrangement's side panels (the table in [`super::layout`]).

/// The arrangement for a width; see [`super::layout`]'s table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Mode {
    /// Narrower than [`Mode::TABLET_FROM`]: one column, controls in a sheet.
    Phone,
    /// From [`Mode::TABLET_FROM`]: side panels hidden until asked for, readout strip.
    Tablet,
    /// From [`Mode::LAPTOP_FROM`]: both side panels, narrow, hideable.
    Laptop,
    /// From [`Mode::PROJECTOR_FROM`]: both side panels at full width.
    Projector,
}

impl Mode {
    /// Smallest width (CSS px) of the tablet arrangement.
    pub const TABLET_FROM: f32 = 700.0;
    /// Smallest width (CSS px) of the laptop arrangement.
    pub const LAPTOP_FROM: f32 = 1100.0;
    /// Smallest width (CSS px) of the projector arrangement.
    pub const PROJECTOR_FROM: f32 = 1600.0;

    /// The arrangement for a screen `width` CSS px wide.
    pub fn of_width(width: f32) -> Self {
        if width < Self::TABLET_FROM {
            Mode::Phone
        } else if width < Self::LAPTOP_FROM {
            Mode::Tablet
        } else if width < Self::PROJECTOR_FROM {
            Mode::Laptop
        } else {
            Mode::Projector
        }
    }

    /// `phone`, `tablet`, `laptop` or `projector`.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Phone => "phone",
            Mode::Tablet => "tablet",
            Mode::Laptop => "laptop",
            Mode::Projector => "projector",
        }
    }

    /// Whether the controls are shown before the user asks.
    pub fn controls_by_default(self) -> bool {
        matches!(self, Mode::Laptop | Mode::Projector)
    }

    /// Whether the full readout panel is shown before the user asks (else the strip).
    pub fn readout_by_default(self) -> bool {
        matches!(self, Mode::Laptop | Mode::Projector)
    }

    /// Default and smallest width (CSS px) of the controls' side panel.
    pub fn controls_width(self) -> (f32, f32) {
        match self {
            Mode::Phone | Mode::Tablet => (340.0, 300.0),
            Mode::Laptop => (320.0, 290.0),
            Mode::Projector => (500.0, 360.0),
        }
    }

    /// Default and smallest width (CSS px) of the readout's side panel.
    pub fn readout_width(self) -> (f32, f32) {
        match self {
            Mode::Phone | Mode::Tablet => (300.0, 260.0),
            Mode::Laptop => (270.0, 240.0),
            Mode::Projector => (380.0, 300.0),
        }
    }
}
