//! A scenario: the road, the speed and the integration settings of one run.

use serde::{Deserialize, Serialize};

use crate::error::{InputError, parse_number, require_positive};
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

/// The scenario settings that are not road settings.
pub const SCENARIO_NAMES: [&str; 6] = ["road", "speed_kmh", "dt", "duration", "gamma", "beta"];

fn parse_auto(field: &str, text: &str) -> Result<Option<f64>, InputError> {
    if text.trim().eq_ignore_ascii_case("auto") {
        Ok(None)
    } else {
        Ok(Some(require_positive(field, parse_number(field, text)?)?))
    }
}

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

    /// Whether `name` is a scenario or road setting of this scenario.
    pub fn is_setting(&self, name: &str) -> bool {
        SCENARIO_NAMES.contains(&name) || self.road.setting_names().contains(&name)
    }

    /// The value of a setting as text (`dt` and `duration` may be `auto`).
    pub fn get(&self, name: &str) -> Option<String> {
        let auto = |v: Option<f64>| v.map_or_else(|| "auto".to_owned(), |x| x.to_string());
        match name {
            "road" => Some(self.road.name().to_owned()),
            "speed_kmh" => Some(self.speed_kmh.to_string()),
            "dt" => Some(auto(self.dt)),
            "duration" => Some(auto(self.duration)),
            "gamma" => Some(self.gamma.to_string()),
            "beta" => Some(self.beta.to_string()),
            _ => self.road.get(name),
        }
    }

    /// Sets a scenario or road setting from text. Unknown names and bad values are refused
    /// naming the field; on error nothing changes. Setting `road` to another profile
    /// starts that profile from its own defaults.
    pub fn set(&mut self, name: &str, value: &str) -> Result<(), InputError> {
        match name {
            "road" => {
                if value.trim() != self.road.name() {
                    self.road = RoadSpec::from_name(value.trim())?;
                }
            }
            "speed_kmh" => {
                self.speed_kmh = require_positive(name, parse_number(name, value)?)?;
            }
            "dt" => self.dt = parse_auto(name, value)?,
            "duration" => self.duration = parse_auto(name, value)?,
            "gamma" => {
                let g = parse_number(name, value)?;
                check_newmark(g, self.beta)?;
                self.gamma = g;
            }
            "beta" => {
                let b = parse_number(name, value)?;
                check_newmark(self.gamma, b)?;
                self.beta = b;
            }
            _ => self.road.set(name, value)?,
        }
        Ok(())
    }

    /// Checks the settings that do not depend on the vehicle.
    pub fn validate(&self) -> Result<(), InputError> {
        require_positive("speed_kmh", self.speed_kmh)?;
        if let Some(dt) = self.dt {
            require_positive("dt", dt)?;
        }
        if let Some(d) = self.duration {
            require_positive("duration", d)?;
        }
        check_newmark(self.gamma, self.beta)
    }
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
