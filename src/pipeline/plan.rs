//! The plan of a run: the step and the duration resolved from the scenario, and every refusal
//! of a run before it starts — too many steps (naming the setting to change), a step outside the
//! limits, an unstable Newmark member, a fixed step too coarse for the road's shortest feature.

use crate::analysis::comfort::MTVV_TAU_S;
use crate::analysis::modes::Modes;
use crate::analysis::weighting::{Weighting, WeightingFilter};
use crate::error::InputError;
use crate::limits::{self, Budget, Resolution, Shortest};
use crate::message::Message;
use crate::model::assembly::Assembly;
use crate::model::contact::{Contact, TyreContact};
use crate::model::piecewise::{stiffest, stop_rows};
use crate::model::vehicle::Vehicle;
use crate::msg;
use crate::pipeline::scenario::{SETTLE_TIME_S, STEPS_PER_PERIOD, Scenario};
use crate::road::Road;

/// The resolved integration plan of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plan {
    /// Time step (s).
    pub dt: f64,
    /// Number of steps (the run has `steps + 1` rows).
    pub steps: u64,
    /// Simulated time (s) = steps · dt.
    pub duration: f64,
    /// Speed (m/s).
    pub speed: f64,
    /// Whether dt was chosen automatically.
    pub auto_dt: bool,
    /// Static tyre loads (N, compression positive), corner order.
    pub static_tyre_loads: [f64; 4],
    /// Stretch row of the seat cushion: seat travel (m) = this · displacements.
    pub seat_stretch: [f64; 8],
    /// Tyre contact and end stops of the run.
    pub contact: Contact,
    /// Stretch rows of the seat and the struts (fl, rl, fr, rr), which may carry end stops.
    pub stop_stretch: [[f64; 8]; 5],
    /// A fixed step's coarse resolution of the road's shortest feature and of the vehicle's
    /// fastest mode: `Some` where it takes fewer than [`STEPS_PER_PERIOD`] steps (the run's
    /// warnings name them; see [`Resolution::judge`]).
    pub coarse: [Option<Resolution>; 2],
}

impl Plan {
    /// The warnings of the plan: each feature a fixed step resolves coarsely.
    pub fn warnings(&self) -> Vec<Message> {
        self.coarse
            .iter()
            .flatten()
            .filter_map(|r| r.judge().ok().flatten())
            .collect()
    }
}

/// The automatic step (s): `STEPS_PER_PERIOD` steps per shortest natural period and per
/// shortest road feature passing at `speed` (m/s).
pub fn automatic_dt(modes: &Modes, road: &Road, speed: f64) -> f64 {
    let t_mode = modes.shortest_period();
    let t_road = road.shortest_feature() / speed;
    t_mode.min(t_road) / STEPS_PER_PERIOD
}

/// The default duration (s): until the rear axle clears the last road feature, plus 3 s.
pub fn automatic_duration(vehicle: &Vehicle, road: &Road, speed: f64) -> f64 {
    let (_, end) = road.extent();
    (end.max(0.0) + vehicle.wheelbase()) / speed + SETTLE_TIME_S
}

/// Resolves dt and the duration and checks them within the command line's budget
/// ([`limits::CLI`]); see [`plan_within`].
pub fn plan(
    vehicle: &Vehicle,
    scenario: &Scenario,
    asm: &Assembly,
    road: &Road,
) -> Result<Plan, InputError> {
    plan_within(vehicle, scenario, asm, &Modes::of(asm), road, limits::CLI)
}

/// Resolves dt and the duration and checks them: the step count within the budget's
/// [`Budget::max_steps`], the step
/// within [`limits::MIN_DT_S`] … [`limits::MAX_DT_S`], Newmark stability, the comfort meter's
/// filter and window at that step, and a fixed step against the road's shortest feature and
/// the fastest mode ([`Resolution::judge`]: refused when the feature can be stepped over,
/// warned when coarse). `modes` are those of `asm`; with end stops the automatic step and the
/// stability limit follow the stiffest state (every stop engaged).
///
/// A run that would need more steps is refused naming the setting that makes it long, and the
/// way to change it: a fixed `dt` that is too small (raise it), a fixed `duration` that is too
/// long (shorten it), a speed so high that the automatic step follows the road's narrowest
/// feature (lower it) or so low that the car takes too long to cross the road (raise it).
pub fn plan_within(
    vehicle: &Vehicle,
    scenario: &Scenario,
    asm: &Assembly,
    modes: &Modes,
    road: &Road,
    budget: Budget,
) -> Result<Plan, InputError> {
    let max_steps = budget.max_steps;
    scenario.validate()?;
    vehicle.contact.validate()?;
    let speed = scenario.speed_m_s();
    let stiff;
    let modes = if vehicle.contact.is_linear() {
        modes
    } else {
        stiff = Modes::of(&stiffest(asm, &vehicle.contact));
        &stiff
    };
    let static_tyre_loads = asm.static_tyre_loads();
    if vehicle.contact.tyre_contact == TyreContact::Liftoff
        && let Some(i) = static_tyre_loads
            .iter()
            .position(|l| l.is_nan() || *l <= 0.0)
    {
        return Err(InputError::new(
            "tyre_contact",
            msg!(
                "liftoff needs every tyre loaded at rest; wheel_{corner} carries {load} N",
                corner = crate::model::vehicle::CORNERS[i],
                load = format!("{:.1}", static_tyre_loads[i])
            ),
        ));
    }
    let dt_modes = modes.shortest_period() / STEPS_PER_PERIOD;
    let dt = match scenario.dt {
        Some(dt) => dt,
        None => automatic_dt(modes, road, speed),
    };
    let auto_duration = automatic_duration(vehicle, road, speed);
    let duration = scenario.duration.unwrap_or(auto_duration);
    if !(dt.is_finite() && dt > 0.0) {
        return Err(InputError::new(
            "dt",
            msg!("must be > 0 (got {dt})", dt = dt),
        ));
    }
    // A hair below the next whole step is the same step (duration/dt rounding).
    let steps_f = (duration / dt * (1.0 - 1e-12)).ceil();
    if !steps_f.is_finite() || steps_f > max_steps as f64 {
        return Err(too_long(scenario, steps_f, dt, duration, dt_modes, budget));
    }
    if dt < limits::MIN_DT_S {
        // Only the automatic step gets here (a fixed one is checked on its own): the road's
        // narrowest feature passes too fast.
        return Err(InputError::new(
            "speed_kmh",
            msg!(
                "the automatic step would be {dt} s, below the smallest of {value} s: at {speed_kmh} km/h the road's narrowest feature ({shortest_feature} m) passes too fast; lower the speed (or widen the feature, or set dt)",
                dt = format!("{:.3e}", dt),
                value = format!("{:e}", limits::MIN_DT_S),
                speed_kmh = scenario.speed_kmh,
                shortest_feature = road.shortest_feature()
            ),
        ));
    }
    let steps = (steps_f as u64).max(1);
    // Conditionally stable members of the family: ω_max·dt ≤ 1/√(γ/2 − β).
    let (g, b) = (scenario.gamma, scenario.beta);
    if b < g / 2.0 {
        let w_max = std::f64::consts::TAU / modes.shortest_period();
        let limit = 1.0 / (g / 2.0 - b).sqrt() / w_max;
        if dt > limit {
            return Err(InputError::new(
                "dt",
                msg!(
                    "Newmark with γ = {g}, β = {b} is only stable for dt ≤ {limit} s on this vehicle (got {dt})",
                    g = g,
                    b = b,
                    limit = format!("{:.3e}", limit),
                    dt = dt
                ),
            ));
        }
    }
    // The seat's comfort meter at this step: its filter and its window (within limits).
    WeightingFilter::new(Weighting::Wk, dt)?;
    limits::comfort_window(dt, MTVV_TAU_S)?;
    let coarse = match scenario.dt {
        Some(dt) => resolutions(road, modes, speed, dt)?,
        None => [None, None],
    };
    Ok(Plan {
        dt,
        steps,
        duration: steps as f64 * dt,
        speed,
        auto_dt: scenario.dt.is_none(),
        static_tyre_loads,
        seat_stretch: asm.elements[0].b.into(),
        contact: vehicle.contact,
        stop_stretch: stop_rows(asm).map(Into::into),
        coarse,
    })
}

/// The road's shortest feature at `speed` (m/s) and the fastest of `modes` against a fixed
/// step `dt` (s): refused when the feature can be stepped over, `Some` where coarse.
fn resolutions(
    road: &Road,
    modes: &Modes,
    speed: f64,
    dt: f64,
) -> Result<[Option<Resolution>; 2], InputError> {
    let feature = Resolution {
        what: road.shortest_feature_name(),
        size: road.shortest_feature(),
        period_s: road.shortest_feature() / speed,
        dt,
        road: true,
    };
    let period = modes.shortest_period();
    let mode = Resolution {
        what: Shortest::FastestMode,
        size: 1.0 / period,
        period_s: period,
        dt,
        road: false,
    };
    let mut out = [None, None];
    for (slot, r) in out.iter_mut().zip([feature, mode]) {
        if r.judge()?.is_some() {
            *slot = Some(r);
        }
    }
    Ok(out)
}

/// The refusal of a run of `steps` steps of `dt` over `duration` (more than `max_steps`),
/// naming the setting to change (see [`plan_within`]).
fn too_long(
    scenario: &Scenario,
    steps: f64,
    dt: f64,
    duration: f64,
    dt_modes: f64,
    budget: Budget,
) -> InputError {
    let max_steps = budget.max_steps;
    let cli = if budget.max_steps < limits::CLI.max_steps {
        msg!(
            " (the command line allows {max})",
            max = limits::CLI.max_steps
        )
    } else {
        Message::verbatim("")
    };
    let need = msg!(
        "the run would need {steps} steps of {dt} s for {duration} s, more than {name}'s limit of {max_steps} steps per run{cli}",
        steps = format!("{steps:.4e}"),
        dt = format!("{dt:.3e}"),
        duration = format!("{duration:.4e}"),
        name => budget.said(),
        max_steps = max_steps,
        cli => cli
    );
    let longest = max_steps as f64 * dt;
    let kmh = scenario.speed_kmh;
    let raise_dt = || {
        InputError::new(
            "dt",
            msg!(
                "{need}: raise dt (at least {value} s for this duration)",
                need => need.clone(),
                value = format!("{:.3e}", duration / max_steps as f64)
            ),
        )
    };
    let shorten = || {
        InputError::new(
            "duration",
            msg!(
                "{need}: shorten the duration (at most {longest} s at this dt)",
                need => need.clone(),
                longest = format!("{:.4e}", longest)
            ),
        )
    };
    let slow = || {
        InputError::new(
            "speed_kmh",
            msg!(
                "{need}: at {kmh} km/h the car takes {duration} s to cross the road; raise the speed (or shorten the road, or set a duration)",
                need => need.clone(),
                kmh = kmh,
                duration = format!("{:.4e}", duration)
            ),
        )
    };
    let fast = || {
        InputError::new(
            "speed_kmh",
            msg!(
                "{need}: at {kmh} km/h the automatic step follows the road's narrowest feature; lower the speed (or widen the feature, or set dt)",
                need => need.clone(),
                kmh = kmh
            ),
        )
    };
    // Would the run fit at the vehicle's own automatic step (50 per shortest period)?
    let fits_at_modes = duration / dt_modes <= max_steps as f64;
    let slow_crossing = scenario.duration.is_none() && !fits_at_modes;
    match (scenario.dt, scenario.duration) {
        (Some(_), Some(_)) if !fits_at_modes => shorten(),
        (Some(_), _) if slow_crossing => slow(),
        (Some(_), _) => raise_dt(),
        (None, _) if dt < dt_modes && fits_at_modes => fast(),
        (None, Some(_)) => shorten(),
        (None, None) if slow_crossing => slow(),
        (None, None) => InputError::new(
            "dt",
            msg!(
                "{need}: the vehicle's fastest mode sets the automatic step; set a larger dt (at least {value} s)",
                need => need.clone(),
                value = format!("{:.3e}", duration / max_steps as f64)
            ),
        ),
    }
}
