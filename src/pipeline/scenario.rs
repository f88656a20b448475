//! A scenario: the road, the speed and the integration settings of one run.

use serde::{Deserialize, Serialize};

use crate::error::{InputError, require_positive};
use crate::road::RoadSpec;

/// The paper's five speeds (km/h).
pub const PAPER_SPEEDS_KMH: [f64; 5] = [60.0, 90.0, 120.0, 150.0, 180.0];

/// Most steps a single run may take; more is refused rather than silently truncated.
pub const MAX_STEPS: u64 = 20_000_000;

/// Steps per shortest natural period and per shortest road feature for the automatic step.
pub const STEPS_PER_PERIOD: f64 = 50.0;

/// Seconds simulated after the rear axle clears the last road feature (default duration).
pub const SETTLE_TIME_S: f64 = 3.0;

/// Road, speed and integrator settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scenario {
    /// The road profile and its settings. Default `paper1`.
    pub road: RoadSpec,
    /// Vehicle speed (km/h), constant. Default 60.
    pub speed_kmh: f64,
    /// Time step (s); `None` = automatic (50 steps per shortest natural period and per
    /// shortest road feature). Default automatic.
    pub dt: Option<f64>,
    /// Simulated time (s); `None` = until the rear axle clears the last road feature,
    /// plus 3 s. Default automatic.
    pub duration: Option<f64>,
    /// Newmark γ (1). Default ½ (average acceleration).
    pub gamma: f64,
    /// Newmark β (1). Default ¼ (average acceleration).
    pub beta: f64,
}

impl Default for Scenario {
    fn default() -> Self {
        Self {
            road: RoadSpec::new(crate::road::RoadKind::Paper1),
            speed_kmh: 60.0,
            dt: None,
            duration: None,
            gamma: 0.5,
            beta: 0.25,
        }
    }
}

/// Highest speed accepted (km/h).
pub const MAX_SPEED_KMH: f64 = 1000.0;

/// Largest time step accepted (s).
pub const MAX_DT_S: f64 = 1.0;

/// Longest simulated time accepted (s): one day.
pub const MAX_DURATION_S: f64 = 86_400.0;

impl Scenario {
    /// Builder: a scenario on `road` at `speed_kmh`.
    pub fn new(road: RoadSpec, speed_kmh: f64) -> Self {
        Self {
            road,
            speed_kmh,
            ..Self::default()
        }
    }

    /// Builder: fixed time step (s).
    #[must_use]
    pub fn with_dt(mut self, dt: f64) -> Self {
        self.dt = Some(dt);
        self
    }

    /// Builder: fixed duration (s).
    #[must_use]
    pub fn with_duration(mut self, duration: f64) -> Self {
        self.duration = Some(duration);
        self
    }

    /// Builder: Newmark parameters.
    #[must_use]
    pub fn with_newmark(mut self, gamma: f64, beta: f64) -> Self {
        self.gamma = gamma;
        self.beta = beta;
        self
    }

    /// Vehicle speed (m/s).
    pub fn speed_m_s(&self) -> f64 {
        self.speed_kmh / 3.6
    }

    /// Checks the settings that do not depend on the vehicle.
    pub fn validate(&self) -> Result<(), InputError> {
        check_speed(self.speed_kmh)?;
        if let Some(dt) = self.dt {
            check_dt(dt)?;
        }
        if let Some(d) = self.duration {
            check_duration(d)?;
        }
        check_newmark(self.gamma, self.beta)
    }
}

fn at_most(field: &str, value: f64, max: f64, unit: &str) -> Result<f64, InputError> {
    require_positive(field, value)?;
    if value > max {
        return Err(InputError::new(
            field,
            format!("must be at most {max} {unit} (got {value:?})"),
        ));
    }
    Ok(value)
}

/// Checks a speed (km/h): finite, in (0, [`MAX_SPEED_KMH`]].
pub fn check_speed(kmh: f64) -> Result<f64, InputError> {
    at_most("speed_kmh", kmh, MAX_SPEED_KMH, "km/h")
}

/// Checks a fixed time step (s): finite, in (0, [`MAX_DT_S`]].
pub fn check_dt(dt: f64) -> Result<f64, InputError> {
    at_most("dt", dt, MAX_DT_S, "s")
}

/// Checks a fixed duration (s): finite, in (0, [`MAX_DURATION_S`]].
pub fn check_duration(d: f64) -> Result<f64, InputError> {
    at_most("duration", d, MAX_DURATION_S, "s")
}

/// Refuses Newmark parameters that are not finite, γ < ½ (which amplifies errors) or
/// β ≤ 0 (the explicit limit, not supported by this implicit form). Members with
/// β < γ/2 are only conditionally stable: the run checks the step against their limit.
pub fn check_newmark(gamma: f64, beta: f64) -> Result<(), InputError> {
    if !gamma.is_finite() || gamma < 0.5 {
        return Err(InputError::new(
            "gamma",
            format!("must be a number ≥ 0.5 (got {gamma}); below it Newmark amplifies errors"),
        ));
    }
    if !beta.is_finite() || beta <= 0.0 {
        return Err(InputError::new(
            "beta",
            format!("must be a number > 0 (got {beta})"),
        ));
    }
    Ok(())
}
