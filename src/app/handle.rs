//! The logic behind the JS handle (`window.ridelab.*` in the browser): plain Rust on
//! [`RideLabApp`], so it is tested natively and behaves exactly like the interface.

use super::RideLabApp;
use super::study_request::StudyRequest;
use super::tune_request::{TuneRequest, from_options};
use crate::analysis::record::{RecordOptions, assess_record};
use crate::analysis::tune::TuneMap;
use crate::model::vehicle::Vehicle;
use crate::pipeline::study::paper_study_within;
use crate::pipeline::tune::TuneJob;

impl RideLabApp {
    /// JSON of the run shown: exactly `serde_json::to_string(&RunSummary)` (one entry of
    /// `ridelab report --format json` runs). If the engine refused the settings:
    /// `{"error": "field: message"}`.
    pub fn handle_summary(&self) -> String {
        match &self.run {
            Ok(r) => {
                serde_json::to_string(&r.summary).unwrap_or_else(|e| error_json(&e.to_string()))
            }
            Err(e) => error_json(&e.to_string()),
        }
    }

    /// The vehicle as JSON, as `ridelab params` prints it.
    pub fn handle_params(&self) -> String {
        self.settings.vehicle.to_json()
    }

    /// Applies a vehicle parameter or scenario / road setting exactly as the interface does
    /// (same validation, a re-run, a `SaveSettings` request). The error names the field.
    pub fn handle_set(&mut self, name: &str, value: &str) -> Result<(), String> {
        let name = name.trim();
        self.set_value(name, value).map_err(|e| {
            if e.field == name {
                e.to_string()
            } else {
                format!("{name} = {value} refused: {e}")
            }
        })
    }

    /// JSON of the paper's study (both bump roads at the five speeds) with the current
    /// vehicle, same schema as `ridelab report --format json`; `dt` `None` = automatic. Each
    /// run within the page's budget ([`crate::limits::PAGE`]): a dt so small that a run
    /// would freeze the tab is refused, naming the page's limit.
    pub fn handle_study(&self, dt: Option<f64>) -> Result<String, String> {
        Self::study_json(dt, &self.settings.vehicle)
    }

    /// JSON of the paper's study for `vehicle` (see [`RideLabApp::handle_study`]).
    pub fn study_json(dt: Option<f64>, vehicle: &Vehicle) -> Result<String, String> {
        if let Some(dt) = dt {
            crate::pipeline::scenario::check_dt(dt).map_err(|e| e.to_string())?;
        }
        let report =
            paper_study_within(vehicle, dt, super::runs::PAGE_BUDGET).map_err(|e| e.to_string())?;
        serde_json::to_string(&report).map_err(|e| format!("study: {e}"))
    }

    /// `window.ridelab.studyAsync(dt, options)`: the study of [`RideLabApp::handle_study`],
    /// checked here (the same refusals, before any run) and made by parts elsewhere.
    pub fn handle_study_request(&self, dt: Option<f64>) -> Result<StudyRequest, String> {
        StudyRequest::new(&self.settings, dt).map_err(|e| e.to_string())
    }
}

impl RideLabApp {
    /// `window.ridelab.tuneMap(options)`: the map asked for, on the current vehicle and
    /// scenario with `options` (name, value as text; see [`super::tune_request`]), and the
    /// `workers` asked for (`None`: all). The job is built here, so every refusal (an option,
    /// the map's size within the page's budget) comes before any row is computed; the error
    /// names the option or the setting.
    pub fn handle_tune_job(
        &self,
        options: &[(String, String)],
    ) -> Result<(TuneRequest, TuneJob, Option<usize>), String> {
        let (request, workers) =
            from_options(&self.settings, options).map_err(|e| e.to_string())?;
        let job = request.job().map_err(|e| e.to_string())?;
        Ok((request, job, workers))
    }

    /// The map's JSON: exactly `ridelab tune --json`.
    pub fn tune_map_json(map: &TuneMap) -> Result<String, String> {
        serde_json::to_string(map).map_err(|e| format!("tune: {e}"))
    }
}

impl RideLabApp {
    /// `window.ridelab.assessRecord(csvText)`: the ISO 2631-1 report of the record `text`,
    /// exactly `assess_record(text, None, &RecordOptions::default())?.to_json()` — what
    /// `ridelab comfort FILE --json` prints. A pure function: the page's state is not touched
    /// (hence no `self`). The error is the engine's `field: message`, naming the line and the
    /// column.
    pub fn handle_assess_record(text: &str) -> Result<String, String> {
        assess_record(text, None, &RecordOptions::default())
            .map(|r| r.to_json())
            .map_err(|e| e.to_string())
    }

    /// `window.ridelab.seatOnFloor(floorCsv, seatCsv?)`: the seat of the page's vehicle (its
    /// seat column and occupant settings) on the floor record `floor`, with `seat` the seat
    /// identified from the pair: exactly [`crate::seat::seat_on_floor_json`], what
    /// `ridelab seat --floor FLOOR [--seat SEAT] --json` prints with the same settings. Pure:
    /// nothing on the page changes. The error is the engine's `field: message`, naming the
    /// file (`floorCsv`, `seatCsv`), the line and the column.
    pub fn handle_seat_on_floor(&self, floor: &str, seat: Option<&str>) -> Result<String, String> {
        crate::seat::seat_on_floor_json(floor, seat, &self.settings.vehicle)
            .map_err(|e| e.to_string())
    }

    /// `window.ridelab.recordSummary()`: JSON of the record open in the Record tab,
    /// `{"name": file name, "shown": the Record tab is the central tab, "report": the report
    /// (as [`RideLabApp::handle_assess_record`])}`, or `null` when no record is open.
    pub fn handle_record_summary(&self) -> String {
        let (Some(name), Some(report)) = (self.record_name(), self.record_report()) else {
            return "null".to_owned();
        };
        serde_json::json!({
            "name": name,
            "shown": self.tab == super::Tab::Record,
            "report": report,
        })
        .to_string()
    }
}

fn error_json(message: &str) -> String {
    serde_json::json!({ "error": message }).to_string()
}
