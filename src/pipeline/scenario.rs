//! A scenario: the road, the speed and the integration settings of one run.

use serde::{Deserialize, Serialize};

use crate::error::{InputError, require_positive};
use crate::limits;
use crate::msg;
use crate::road::RoadSpec;

/// The paper's five speeds (km/h).
pub const PAPER_SPEEDS_KMH: [f64; 5] = [60.0, 90.0, 120.0, 150.0, 180.0];

/// Most steps a single run may take on the command line ([`limits::CLI`]); more is refused
/// rather than silently truncated.
pub const MAX_STEPS: u64 = limits::CLI.max_steps;

/// Steps per shortest natural period and per shortest road feature for the automatic step
/// ([`limits::STEPS_PER_PERIOD`]).
pub const STEPS_PER_PERIOD: f64 = limits::STEPS_PER_PERIOD;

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

/// Highest speed accepted (km/h) ([`limits::MAX_SPEED_KMH`]).
pub const MAX_SPEED_KMH: f64 = limits::MAX_SPEED_KMH;

/// Largest time step accepted (s) ([`limits::MAX_DT_S`]).
pub const MAX_DT_S: f64 = limits::MAX_DT_S;

/// Longest simulated time accepted (s): one day ([`limits::MAX_DURATION_S`]).
pub const MAX_DURATION_S: f64 = limits::MAX_DURATION_S;

/// Newmark γ accepted: from ½ (below, Newmark amplifies errors) to 1.
pub const GAMMA_RANGE: (f64, f64) = (0.5, 1.0);

/// Newmark β accepted: above 0 (0 is the explicit limit, not supported by this implicit
/// form) to 1.
pub const BETA_RANGE: (f64, f64) = (0.0, 1.0);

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
            msg!(
                "must be at most {max} {unit} (got {value})",
                max = max,
                unit = unit,
                value = format!("{:?}", value)
            ),
        ));
    }
    Ok(value)
}

/// Checks a speed (km/h): finite, in (0, [`MAX_SPEED_KMH`]].
pub fn check_speed(kmh: f64) -> Result<f64, InputError> {
    at_most("speed_kmh", kmh, MAX_SPEED_KMH, "km/h")
}

/// Checks a fixed time step (s): finite, in [[`limits::MIN_DT_S`], [`MAX_DT_S`]].
pub fn check_dt(dt: f64) -> Result<f64, InputError> {
    at_most("dt", dt, MAX_DT_S, "s")?;
    if dt < limits::MIN_DT_S {
        return Err(InputError::new(
            "dt",
            msg!(
                "must be at least {value} s (got {dt}): no feature of the model needs less, and the comfort filters lose their precision below it",
                value = format!("{:e}", limits::MIN_DT_S),
                dt = format!("{:e}", dt)
            ),
        ));
    }
    Ok(dt)
}

/// Checks a fixed duration (s): finite, in (0, [`MAX_DURATION_S`]].
pub fn check_duration(d: f64) -> Result<f64, InputError> {
    at_most("duration", d, MAX_DURATION_S, "s")
}

/// Checks Newmark γ: a number in [`GAMMA_RANGE`] (from ½ to 1).
pub fn check_gamma(gamma: f64) -> Result<f64, InputError> {
    let (lo, hi) = GAMMA_RANGE;
    if !(gamma.is_finite() && (lo..=hi).contains(&gamma)) {
        return Err(InputError::new(
            "gamma",
            msg!(
                "must be a number from {lo} to {hi} (got {gamma}); below 0.5 Newmark amplifies errors",
                lo = lo,
                hi = hi,
                gamma = format!("{:?}", gamma)
            ),
        ));
    }
    Ok(gamma)
}

/// Checks Newmark β: a number in [`BETA_RANGE`] (above 0, at most 1).
pub fn check_beta(beta: f64) -> Result<f64, InputError> {
    let (lo, hi) = BETA_RANGE;
    if !(beta.is_finite() && beta > lo && beta <= hi) {
        return Err(InputError::new(
            "beta",
            msg!(
                "must be a number above {lo} and at most {hi} (got {beta}); 0 is the explicit limit, not supported by this implicit form",
                lo = lo,
                hi = hi,
                beta = format!("{:?}", beta)
            ),
        ));
    }
    Ok(beta)
}

/// Refuses Newmark parameters outside [`GAMMA_RANGE`] and [`BETA_RANGE`] — the one set of
/// ranges, shared with the settings. Members with β < γ/2 are only conditionally stable: the
/// run checks the step against their limit.
pub fn check_newmark(gamma: f64, beta: f64) -> Result<(), InputError> {
    check_gamma(gamma)?;
    check_beta(beta).map(drop)
}
