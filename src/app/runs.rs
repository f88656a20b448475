//! Runs of the engine behind the interface: the current run (recomputed only when the
//! settings change), the pinned baseline, and the paper-study overlay (five speeds),
//! computed one run per frame so the interface never freezes.

use std::sync::Arc;

use crate::InputError;
use crate::analysis::modes::Modes;
use crate::limits::{self, Budget};
use crate::model::assembly::Assembly;
use crate::pipeline::prepared::Prepared;
use crate::pipeline::response::{Response, RunSummary, Summary};
use crate::pipeline::scenario::PAPER_SPEEDS_KMH;
use crate::pipeline::simulate::Plan;
use crate::road::Road;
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

/// Runs the engine once with `settings`: prepared once (road, assembly, modes, plan, factored
/// integrator) within the page's budget, then run, storing every row.
pub fn compute(id: u64, settings: &Settings, clock: Option<fn() -> f64>) -> RunResult {
    let t0 = clock.map(|c| c());
    let prepared = settings.prepare(PAGE_BUDGET)?;
    finish(id, settings, &prepared, clock, t0)
}

/// Runs `prepared` (the run of `settings`) storing every row, and what the interface shows.
fn finish(
    id: u64,
    settings: &Settings,
    prepared: &Prepared,
    clock: Option<fn() -> f64>,
    t0: Option<f64>,
) -> RunResult {
    let mut obs = (Response::default(), Summary::new());
    let plan = prepared.run(&mut obs)?;
    let sc = &settings.scenario;
    let summary = RunSummary::new(sc.road.name(), sc.speed_kmh, &plan, &obs.1)?;
    let ms = match (clock, t0) {
        (Some(c), Some(t0)) => (c() - t0).max(0.0),
        _ => 0.0,
    };
    Ok(Arc::new(RunData {
        id,
        settings: settings.clone(),
        plan,
        response: obs.0,
        summary,
        modes: prepared.modes.clone(),
        ms,
    }))
}

/// The page's budget for one run ([`limits::PAGE`]): 250 000 steps, every row stored (each
/// row is 42 numbers: 336 bytes), 96 MiB. The command line's is [`limits::CLI`].
pub const PAGE_BUDGET: Budget = limits::PAGE;

/// The page's budget under its former name (the page's callers pass it to
/// [`Settings::check_run`] and [`Settings::apply_query`]); its steps are
/// `UI_MAX_STEPS.max_steps`.
pub const UI_MAX_STEPS: Budget = PAGE_BUDGET;

/// A refusal as the page shows it. The engine's refusals already name whose limit they
/// exceed ("more than the page's limit of 250000 steps per run (the command line allows
/// 20000000)"), so this is the identity; kept for the page's callers.
pub fn page_limit_note(e: InputError) -> InputError {
    e
}

/// The paper's five speeds on the current road, filled in one run per frame. The road, the
/// assembly and the modes are built once, with the first run, and shared by the five.
#[derive(Debug, Clone)]
pub struct Study {
    /// The settings the study belongs to, with the speed set to 0 (the speed is what varies).
    pub key: Settings,
    /// (speed km/h, run once computed).
    pub runs: Vec<(f64, Option<RunResult>)>,
    /// What the five runs share, once built.
    shared: Option<(Road, Assembly, Modes)>,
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
            shared: None,
        }
    }

    /// Computes the next missing run; returns whether one was computed.
    pub fn step(&mut self, next_id: &mut u64, clock: Option<fn() -> f64>) -> bool {
        let key = self.key.clone();
        if let Some((v, slot)) = self.runs.iter_mut().find(|(_, r)| r.is_none()) {
            let mut s = key;
            s.scenario.speed_kmh = *v;
            *next_id += 1;
            let t0 = clock.map(|c| c());
            let shared = match self.shared.take() {
                Some(sh) => Ok(sh),
                None => s.validate().and_then(|()| {
                    let asm = Assembly::new(&s.vehicle);
                    let modes = Modes::of(&asm);
                    Ok((s.scenario.road.build()?, asm, modes))
                }),
            };
            *slot = Some(shared.and_then(|(road, asm, modes)| {
                let prepared = Prepared::with_parts(
                    &s.vehicle,
                    &s.scenario,
                    road.clone(),
                    asm.clone(),
                    modes.clone(),
                    PAGE_BUDGET,
                );
                self.shared = Some((road, asm, modes));
                finish(*next_id, &s, &prepared?, clock, t0)
            }));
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
