//! The paper's study: both bump roads at the five speeds, and single-run helpers.

use serde::Serialize;

use crate::analysis::modes::Modes;
use crate::error::InputError;
use crate::limits::{self, Budget};
use crate::model::assembly::Assembly;
use crate::model::contact::Contact;
use crate::model::vehicle::Vehicle;
use crate::msg;
use crate::pipeline::prepared::Prepared;
use crate::pipeline::response::{Response, RunSummary, Summary};
use crate::pipeline::scenario::{PAPER_SPEEDS_KMH, Scenario};
use crate::pipeline::simulate::Plan;
use crate::road::{RoadKind, RoadSpec};

/// Runs `scenario` keeping only the summary (peaks, comfort, warnings): memory O(1) in
/// the number of steps. Within the command line's budget.
pub fn summarize(vehicle: &Vehicle, scenario: &Scenario) -> Result<RunSummary, InputError> {
    summarize_within(vehicle, scenario, limits::CLI)
}

/// As [`summarize`], within `budget`.
pub fn summarize_within(
    vehicle: &Vehicle,
    scenario: &Scenario,
    budget: Budget,
) -> Result<RunSummary, InputError> {
    summarize_prepared(&Prepared::new(vehicle, scenario, budget)?)
}

/// As [`summarize`], the run already prepared (within its own budget).
pub fn summarize_prepared(prepared: &Prepared) -> Result<RunSummary, InputError> {
    let mut summary = Summary::new();
    let plan = prepared.run(&mut summary)?;
    let scenario = &prepared.scenario;
    RunSummary::new(scenario.road.name(), scenario.speed_kmh, &plan, &summary)
}

/// Runs `scenario` storing every row as well as the summary, within the command line's
/// budget (whose bytes allow about 3.2 M stored rows; `ridelab simulate` streams instead).
pub fn simulate(
    vehicle: &Vehicle,
    scenario: &Scenario,
) -> Result<(Plan, Response, RunSummary), InputError> {
    let mut obs = (Response::default(), Summary::new());
    let plan = Prepared::new(vehicle, scenario, limits::CLI)?.run(&mut obs)?;
    let summary = RunSummary::new(scenario.road.name(), scenario.speed_kmh, &plan, &obs.1)?;
    Ok((plan, obs.0, summary))
}

/// The whole study, as `ridelab report --format json` prints it. (`R`, the runs' type, is
/// [`RunSummary`] but where the runs were made elsewhere, e.g. their JSON from web workers.)
#[derive(Debug, Clone, Serialize)]
pub struct Report<R = RunSummary> {
    /// Undamped natural frequencies (Hz), lowest first.
    pub natural_frequencies_hz: Vec<f64>,
    /// One entry per road and speed: paper1 at the five speeds, then paper2.
    pub runs: Vec<R>,
    /// The tyre contact and end-stop settings of the runs (beyond the paper).
    pub contact: Contact,
}

/// The scenarios of the paper's study (paper1 then paper2, each at 60 … 180 km/h), with
/// the step `dt` (s) or the automatic step when `None`.
pub fn paper_scenarios(dt: Option<f64>) -> Vec<Scenario> {
    let mut out = Vec::new();
    for kind in [RoadKind::Paper1, RoadKind::Paper2] {
        for v in PAPER_SPEEDS_KMH {
            let mut s = Scenario::new(RoadSpec::new(kind), v);
            s.dt = dt;
            out.push(s);
        }
    }
    out
}

/// Runs the paper's study with `vehicle`. Natively the runs are shared between threads;
/// in the browser they run one after the other.
pub fn paper_study(vehicle: &Vehicle, dt: Option<f64>) -> Result<Report, InputError> {
    run_study(vehicle, &paper_scenarios(dt))
}

/// As [`paper_study`], each run within `budget` (the page's `study(dt)` uses
/// [`limits::PAGE`], so a small dt is refused instead of freezing the tab).
pub fn paper_study_within(
    vehicle: &Vehicle,
    dt: Option<f64>,
    budget: Budget,
) -> Result<Report, InputError> {
    run_study_within(vehicle, &paper_scenarios(dt), budget)
}

/// Runs a list of scenarios and collects the report, within the command line's budget.
pub fn run_study(vehicle: &Vehicle, scenarios: &[Scenario]) -> Result<Report, InputError> {
    run_study_within(vehicle, scenarios, limits::CLI)
}

/// As [`run_study`], each run within `budget`.
pub fn run_study_within(
    vehicle: &Vehicle,
    scenarios: &[Scenario],
    budget: Budget,
) -> Result<Report, InputError> {
    vehicle.validate()?;
    Ok(report_of(vehicle, run_all(vehicle, scenarios, budget)?))
}

/// The report of `runs` made with `vehicle` (already validated): its natural frequencies and
/// contact settings beside the runs.
pub fn report_of<R>(vehicle: &Vehicle, runs: Vec<R>) -> Report<R> {
    Report {
        natural_frequencies_hz: Modes::of(&Assembly::new(vehicle)).frequencies_hz(),
        runs,
        contact: vehicle.contact,
    }
}

fn run_all(
    vehicle: &Vehicle,
    scenarios: &[Scenario],
    budget: Budget,
) -> Result<Vec<RunSummary>, InputError> {
    crate::pipeline::parallel::map(scenarios.len(), |i| {
        summarize_within(vehicle, &scenarios[i], budget)
    })
    .into_iter()
    .map(|r| r.unwrap_or_else(|| Err(InputError::new("study", msg!("a run failed unexpectedly")))))
    .collect()
}
