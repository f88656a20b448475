//! The paper's study run by parts: `window.ridelab.studyAsync(dt, options)` hands its ten runs
//! to the page's web workers, each rebuilding the study from [`StudyRequest::to_text`] and
//! returning one run's JSON; the report is put together from them exactly as `study(dt)` (and
//! `ridelab report --format json`) gives it.
//!
//! | option | value | default |
//! |--------|-------|---------|
//! | `workers` | how many web workers compute runs, 1–[`MAX_WORKERS`](super::tune_request::MAX_WORKERS) | all (`navigator.hardwareConcurrency`) |
//!
//! Every number crosses as Rust's shortest round-trip text, so a run made from the text is bit
//! for bit the run made from the request.

use serde_json::value::RawValue;

use super::runs::PAGE_BUDGET;
use super::tune_request::parse_workers;
use crate::error::{InputError, parse_number};
use crate::msg;
use crate::pipeline::prepared::Prepared;
use crate::pipeline::scenario::{Scenario, check_dt};
use crate::pipeline::study::{paper_scenarios, report_of, summarize_prepared, summarize_within};
use crate::settings::{Settings, query};

/// The start of every study's text (a map's starts with `settings=` or `floor=1&`).
pub const PREFIX: &str = "study=1&";

/// The option names of `studyAsync(dt, options)`.
pub const OPTIONS: [&str; 1] = ["workers"];

/// The paper's study of a vehicle at a step, checked: its runs can be made anywhere, in any
/// order.
#[derive(Debug, Clone)]
pub struct StudyRequest {
    /// The page's settings; the study uses their vehicle (parameters and contact settings).
    pub settings: Settings,
    /// The step (s), or `None` for each run's automatic step.
    pub dt: Option<f64>,
    /// The runs' scenarios, in the report's order.
    scenarios: Vec<Scenario>,
    /// The runs prepared within the page's budget ([`StudyRequest::new`]), or none (rebuilt
    /// from text in a worker, which prepares only the runs it is given).
    prepared: Vec<Prepared>,
}

impl StudyRequest {
    /// The study of `settings`' vehicle at `dt`, refused as `study(dt)` refuses it: the step
    /// first, then the vehicle as a whole, then each run prepared in turn within the page's
    /// budget (so that a step too small for it is refused here, before any run is made).
    pub fn new(settings: &Settings, dt: Option<f64>) -> Result<Self, InputError> {
        let mut study = Self::unprepared(settings, dt)?;
        study.prepared = study
            .scenarios
            .iter()
            .map(|scenario| Prepared::new(&settings.vehicle, scenario, PAGE_BUDGET))
            .collect::<Result<_, _>>()?;
        Ok(study)
    }

    /// As [`StudyRequest::new`], the runs prepared only when made.
    fn unprepared(settings: &Settings, dt: Option<f64>) -> Result<Self, InputError> {
        if let Some(dt) = dt {
            check_dt(dt)?;
        }
        settings.vehicle.validate()?;
        Ok(Self {
            settings: settings.clone(),
            dt,
            scenarios: paper_scenarios(dt),
            prepared: Vec::new(),
        })
    }

    /// How many runs the study has.
    pub fn runs(&self) -> usize {
        self.scenarios.len()
    }

    /// The runs' indices, the longest (most steps) first: the order to hand them to workers
    /// in, so that the last to finish is a short one. In index order if not prepared here.
    pub fn longest_first(&self) -> Vec<usize> {
        // (Ten runs: inserted in place; a library sort added 7 kB to the bundle.)
        let steps = |i: usize| self.prepared.get(i).map_or(0, |p| p.plan.steps);
        let mut order: Vec<usize> = Vec::with_capacity(self.runs());
        for i in 0..self.runs() {
            let at = order.iter().position(|&j| steps(j) < steps(i));
            order.insert(at.unwrap_or(order.len()), i);
        }
        order
    }

    /// Run `i` (of [`StudyRequest::runs`]) as JSON: one entry of the report's `runs`, within
    /// the page's budget. The error is the engine's `field: message`, as `study(dt)` gives it.
    pub fn run_json(&self, i: usize) -> Result<String, String> {
        let scenario = self
            .scenarios
            .get(i)
            .ok_or_else(|| format!("study: there is no run {i}"))?;
        let run = match self.prepared.get(i) {
            Some(prepared) => summarize_prepared(prepared),
            None => summarize_within(&self.settings.vehicle, scenario, PAGE_BUDGET),
        }
        .map_err(|e| e.to_string())?;
        serde_json::to_string(&run).map_err(|e| format!("study: {e}"))
    }

    /// The report of the runs' results, in order: the first refused run's error, or the JSON
    /// of the whole study, exactly that of `study(dt)`.
    pub fn report_json(&self, runs: &[Result<String, String>]) -> Result<String, String> {
        if runs.len() != self.runs() {
            return Err(format!(
                "study: {} of {} runs came back",
                runs.len(),
                self.runs()
            ));
        }
        let mut raw = Vec::with_capacity(runs.len());
        for run in runs {
            let json = run.as_ref().map_err(Clone::clone)?;
            raw.push(RawValue::from_string(json.clone()).map_err(|e| format!("study: {e}"))?);
        }
        serde_json::to_string(&report_of(&self.settings.vehicle, raw))
            .map_err(|e| format!("study: {e}"))
    }

    /// The request as text (`study=1&settings=…&dt=…`), for a worker.
    pub fn to_text(&self) -> String {
        let dt = self
            .dt
            .map_or_else(|| "auto".to_owned(), |dt| dt.to_string());
        format!(
            "{PREFIX}settings={}&dt={dt}",
            query::encode(&self.settings.to_query())
        )
    }

    /// The request of [`StudyRequest::to_text`], checked again (the step and the vehicle; each
    /// run within the budget when it is made).
    pub fn from_text(text: &str) -> Result<Self, InputError> {
        let rest = text
            .strip_prefix(PREFIX)
            .ok_or_else(|| InputError::new("study", msg!("not a study's text")))?;
        let mut settings = Settings::default();
        let mut dt = None;
        for part in rest.split('&') {
            let (name, value) = part.split_once('=').unwrap_or((part, ""));
            match name {
                "settings" => settings.set_encoded(name, value)?,
                "dt" if value == "auto" => dt = None,
                "dt" => dt = Some(parse_number(name, value)?),
                _ => {
                    return Err(InputError::new(
                        name,
                        msg!("unknown part of a study's text"),
                    ));
                }
            }
        }
        Self::unprepared(&settings, dt)
    }
}

/// `studyAsync`'s options (name, value as text): the `workers` asked for (`None`: all).
/// Anything else is refused naming it.
pub fn workers_option(options: &[(String, String)]) -> Result<Option<usize>, InputError> {
    let mut workers = None;
    for (name, text) in options {
        if name == "workers" {
            workers = Some(parse_workers(text)?);
        } else {
            return Err(InputError::new(
                name,
                msg!(
                    "unknown option (known: {value})",
                    value = OPTIONS.join(", ")
                ),
            ));
        }
    }
    Ok(workers)
}
