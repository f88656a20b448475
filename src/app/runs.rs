//! Runs of the engine behind the interface: the current run (recomputed only when the
//! settings change), the pinned baseline, and the paper-study overlay (five speeds),
//! computed one run per frame so the interface never freezes.

use std::sync::Arc;

use crate::InputError;
use crate::analysis::modes::Modes;
use crate::model::assembly::Assembly;
use crate::pipeline::response::{Response, RunSummary};
use crate::pipeline::scenario::PAPER_SPEEDS_KMH;
use crate::pipeline::simulate::Plan;
use crate::pipeline::study::simulate;
use crate::settings::Settings;

/// One finished run and what the interface shows of it.
#[derive(Debug, Clone)]
pub struct RunData {
    /// A number unique to this run (keys the plot cache).
    pub id: u64,
    /// The settings it ran with.
    pub settings: Settings,
    /// The resolved plan (dt, steps).
    pub plan: Plan,
    /// Every row.
    pub response: Response,
    /// Peaks, comfort, warnings (`ridelab report` schema).
    pub summary: RunSummary,
    /// Natural frequencies and mode shapes of the vehicle.
    pub modes: Modes,
    /// Wall time of the run (ms), 0 without a clock.
    pub ms: f64,
}

/// A run, or why the engine refused it.
pub type RunResult = Result<Arc<RunData>, InputError>;

/// Runs the engine once with `settings`.
pub fn compute(id: u64, settings: &Settings, clock: Option<fn() -> f64>) -> RunResult {
    let t0 = clock.map(|c| c());
    check_size(settings)?;
    let (plan, response, summary) = simulate(&settings.vehicle, &settings.scenario)?;
    let modes = Modes::of(&Assembly::new(&settings.vehicle));
    let ms = match (clock, t0) {
        (Some(c), Some(t0)) => (c() - t0).max(0.0),
        _ => 0.0,
    };
    Ok(Arc::new(RunData {
        id,
        settings: settings.clone(),
        plan,
        response,
        summary,
        modes,
        ms,
    }))
}

/// Most rows the interface stores for one run (each row is 42 numbers: 336 bytes).
/// The command line has no such limit.
pub const UI_MAX_STEPS: u64 = 250_000;

/// Refuses, before running, a run the engine refuses or that would store more than
/// [`UI_MAX_STEPS`] rows.
fn check_size(settings: &Settings) -> Result<(), InputError> {
    settings
        .check_run(UI_MAX_STEPS)
        .map(drop)
        .map_err(page_limit_note)
}

/// Adds to a refusal for the step count that the limit is the page's (the command line
/// allows more).
pub fn page_limit_note(e: InputError) -> InputError {
    let limit = format!("limit of {UI_MAX_STEPS}");
    if e.message.contains(&limit) {
        InputError::new(
            e.field,
            format!(
                "{} (the page keeps at most {UI_MAX_STEPS} steps per run; the command line allows {})",
                e.message,
                crate::pipeline::scenario::MAX_STEPS
            ),
        )
    } else {
        e
    }
}

/// The paper's five speeds on the current road, filled in one run per frame.
#[derive(Debug, Clone)]
pub struct Study {
    /// The settings the study belongs to, with the speed set to 0 (the speed is what varies).
    pub key: Settings,
    /// (speed km/h, run once computed).
    pub runs: Vec<(f64, Option<RunResult>)>,
}

impl Study {
    /// The key of `settings`: the same settings at speed 0.
    pub fn key_of(settings: &Settings) -> Settings {
        let mut k = settings.clone();
        k.scenario.speed_kmh = 0.0;
        k
    }

    /// A study of `settings`, nothing computed yet.
    pub fn new(settings: &Settings) -> Self {
        Self {
            key: Self::key_of(settings),
            runs: PAPER_SPEEDS_KMH.iter().map(|&v| (v, None)).collect(),
        }
    }

    /// Computes the next missing run; returns whether one was computed.
    pub fn step(&mut self, next_id: &mut u64, clock: Option<fn() -> f64>) -> bool {
        let key = self.key.clone();
        if let Some((v, slot)) = self.runs.iter_mut().find(|(_, r)| r.is_none()) {
            let mut s = key;
            s.scenario.speed_kmh = *v;
            *next_id += 1;
            *slot = Some(compute(*next_id, &s, clock));
            true
        } else {
            false
        }
    }

    /// How many of the five runs are done.
    pub fn done(&self) -> usize {
        self.runs.iter().filter(|(_, r)| r.is_some()).count()
    }
}

/// A pinned run, drawn dashed under the live one, with the readout showing the changes.
#[derive(Debug, Clone)]
pub struct Baseline {
    /// The run.
    pub run: Arc<RunData>,
    /// What differed from the defaults when it was pinned (for the legend).
    pub label: String,
}
