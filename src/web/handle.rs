//! The JS handle `window.ridelab`: a typed `#[wasm_bindgen]` class (`RideLab` in the generated
//! `.d.ts`) over the app's `handle_*` methods, set on `window` once the first frame can run.
//!
//! | member | what |
//! |--------|------|
//! | `summary()` | JSON string of the run shown (one entry of `ridelab report --format json` runs) |
//! | `params()` | JSON string of the vehicle (as `ridelab params`) |
//! | `settings()` | the settings string (`name=value&…`, non-defaults only) |
//! | `set(name, value)` | applies a setting as the interface does (number or string); throws an `Error` naming the field |
//! | `study(dt)` | JSON string of the paper study computed here (`dt` a number, `"auto"` or omitted = automatic) |
//! | `notices()` | JSON array of the notices shown on the page |
//! | `lastRunMs()` | wall time (ms, `performance.now()`) of the last run of the current scenario |
//! | `studyAsync(dt, options)` | a Promise of the JSON of `study(dt)`, its ten runs on the page's web workers (`workers`, default all; see `study`); rejected with an `Error` as `study(dt)` throws |
//! | `tuneProgress()` | progress of the seat-tuning map, 0 to 1 |
//! | `tuneMap(options)` | a Promise of the JSON of `ridelab tune --json` for the page's settings with the same options (`grid`, `metric`, `k_seat_range`, `c_seat_range`, `travel_limit`, `paper_speeds`, `combine`) and `workers` (how many web workers, default all; see `tune_map`); rejected with an `Error` naming the option |
//! | `layout()` | JSON string of the last frame's arrangement: `{mode, present, touch, tab, embed, reveal, controls, screen, regions: {controls, plots, readout}}`, each region `{x, y, width, height}` in CSS px or `null` when hidden ([`crate::app::RideLabApp::layout_json`]) |
//! | `assessRecord(csvText)` | JSON string of the ISO 2631-1 report of an accelerometer record, exactly `ridelab comfort FILE --json`; throws an `Error` naming the line and column; changes nothing on the page |
//! | `seatOnFloor(floorCsv, seatCsv?)` | JSON string of the seat of the page's vehicle on the floor record (and, with `seatCsv`, the seat identified from the pair), exactly `ridelab seat --floor FLOOR [--seat SEAT] --json` with the page's settings; throws an `Error` naming the file (`floorCsv` / `seatCsv`), the line and the column; changes nothing on the page |
//! | `recordSummary()` | JSON string of the record open in the Record tab (`{name, shown, report}`), or `null` |
//! | `version` | the crate version (read-only property) |
//! | `widgetRect(text)` | test build only (feature `test-locator`, see `locator`) |

use std::rc::Rc;

use wasm_bindgen::prelude::*;

use super::{SharedRc, platform};

/// `window.ridelab`: the app seen from JavaScript (course pages, the browser tests).
#[wasm_bindgen(js_name = RideLab)]
pub struct RideLab {
    pub(super) shared: SharedRc,
}

#[wasm_bindgen(js_class = RideLab)]
impl RideLab {
    /// JSON of the run shown: one entry of `ridelab report --format json` runs, or
    /// `{"error": "field: message"}` if the settings were refused.
    pub fn summary(&self) -> String {
        self.shared.borrow().app.handle_summary()
    }

    /// JSON of the vehicle's parameters, as `ridelab params` prints them.
    pub fn params(&self) -> String {
        self.shared.borrow().app.handle_params()
    }

    /// The non-default settings as `name=value&…` (the deep link without its `#`).
    pub fn settings(&self) -> String {
        self.shared.borrow().app.settings_string()
    }

    /// JSON array of the notices shown on the page.
    pub fn notices(&self) -> String {
        serde_json::to_string(self.shared.borrow().app.notices())
            .unwrap_or_else(|_| "[]".to_owned())
    }

    /// JSON of the last frame's arrangement: `{mode, present, touch, tab, screen, regions:
    /// {controls, plots, readout}}`, each region `{x, y, width, height}` in CSS px, or `null`
    /// when hidden.
    pub fn layout(&self) -> String {
        self.shared.borrow().app.layout_json()
    }

    /// The ISO 2631-1 report of the accelerometer record `csvText` (phyphox, Sensor Logger,
    /// Physics Toolbox, `t,x,y,z`, `t,a`) as a JSON string: exactly what
    /// `ridelab comfort FILE --json` prints. A pure function: nothing on the page changes.
    /// Throws an `Error` whose message names the line and the column of bad input.
    #[wasm_bindgen(js_name = assessRecord)]
    pub fn assess_record(
        &self,
        #[wasm_bindgen(js_name = csvText)] csv_text: &str,
    ) -> Result<String, JsError> {
        crate::app::RideLabApp::handle_assess_record(csv_text).map_err(|e| JsError::new(&e))
    }

    /// The seat of the page's vehicle (seat column, end stops, occupant) on the floor record
    /// `floorCsv` as a JSON string; with `seatCsv` (a seat-pan record of the same ride) also
    /// the seat identified from the pair and SEAT measured: exactly what
    /// `ridelab seat --floor FLOOR [--seat SEAT] --json` prints with the same settings. A pure
    /// function: nothing on the page changes. Throws an `Error` whose message names the file
    /// (`floorCsv` or `seatCsv`), the line and the column of bad input, or the reason a pair
    /// is refused.
    #[wasm_bindgen(js_name = seatOnFloor)]
    pub fn seat_on_floor(
        &self,
        #[wasm_bindgen(js_name = floorCsv)] floor_csv: &str,
        #[wasm_bindgen(js_name = seatCsv)] seat_csv: Option<String>,
    ) -> Result<String, JsError> {
        self.shared
            .borrow()
            .app
            .handle_seat_on_floor(floor_csv, seat_csv.as_deref())
            .map_err(|e| JsError::new(&e))
    }

    /// JSON of the record open in the Record tab: `{"name", "shown" (the tab is in front),
    /// "report" (as `assessRecord`)}`, or `null` when no record is open.
    #[wasm_bindgen(js_name = recordSummary)]
    pub fn record_summary(&self) -> String {
        self.shared.borrow().app.handle_record_summary()
    }

    /// Progress of the seat-tuning map, from 0 to 1.
    #[wasm_bindgen(js_name = tuneProgress)]
    pub fn tune_progress(&self) -> f64 {
        self.shared.borrow().app.tune_progress()
    }

    /// A Promise of the seat-tuning map of the page's settings: exactly the JSON that
    /// `ridelab tune --json` prints with the same options, computed on `workers` web workers
    /// (default all); rejected with an `Error` naming a bad option. Changes nothing on the page.
    #[wasm_bindgen(js_name = tuneMap, unchecked_return_type = "Promise<string>")]
    pub fn tune_map(
        &self,
        #[wasm_bindgen(
            unchecked_optional_param_type = "{grid?: number, metric?: string, k_seat_range?: [number, number] | string, c_seat_range?: [number, number] | string, travel_limit?: number, paper_speeds?: boolean, combine?: string, workers?: number}"
        )]
        options: Option<JsValue>,
    ) -> js_sys::Promise {
        super::tune_map::tune_map(&self.shared, &options.unwrap_or(JsValue::UNDEFINED))
    }

    /// A Promise of the paper's study with the current vehicle: exactly the JSON of
    /// `study(dt)`, its ten runs made on `workers` web workers (default all; on the page's
    /// thread where there are none); rejected with an `Error` naming the field or the option,
    /// as `study(dt)` would throw. Changes nothing on the page.
    #[wasm_bindgen(js_name = studyAsync, unchecked_return_type = "Promise<string>")]
    pub fn study_async(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "number | \"auto\"")] dt: Option<JsValue>,
        #[wasm_bindgen(unchecked_optional_param_type = "{workers?: number}")] options: Option<
            JsValue,
        >,
    ) -> js_sys::Promise {
        match dt.map_or(Ok(None), |dt| step(&dt)) {
            Ok(dt) => {
                super::study::study_async(&self.shared, dt, &options.unwrap_or(JsValue::UNDEFINED))
            }
            Err(e) => js_sys::Promise::reject(&e.into()),
        }
    }

    /// Wall time (ms) of the last run of the current scenario.
    #[wasm_bindgen(js_name = lastRunMs)]
    pub fn last_run_ms(&self) -> f64 {
        self.shared.borrow().app.last_run_ms()
    }

    /// The current language's table as a JSON string `{key: text}`: every text of the page,
    /// keyed by its English text (English where the language has no entry).
    pub fn strings(&self) -> String {
        crate::app::i18n::strings_json()
    }

    /// The code of the language the page speaks (`en`, `tr`, `de`, `es`, `fr`); the chosen
    /// one while its table is still on its way.
    pub fn language(&self) -> String {
        self.shared.borrow().app.language().code().to_owned()
    }

    /// The crate version.
    #[wasm_bindgen(getter)]
    pub fn version(&self) -> String {
        env!("CARGO_PKG_VERSION").to_owned()
    }

    /// Applies a setting as the interface does and saves it at once (a reload right after
    /// keeps it). Throws an `Error` whose message names the field.
    pub fn set(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number | string")] value: JsValue,
    ) -> Result<(), JsError> {
        let name = name
            .as_string()
            .ok_or_else(|| JsError::new("ridelab.set(name, value): name must be a string"))?;
        let value = value_text(&value).ok_or_else(|| {
            JsError::new("ridelab.set(name, value): value must be a number or a string")
        })?;
        let (result, requests) = {
            let mut s = self.shared.borrow_mut();
            let result = s.app.handle_set(&name, &value);
            s.repaint();
            (result, s.app.take_outbox())
        };
        // Saved now, not at the next frame.
        platform::perform(&self.shared, requests);
        result.map_err(|e| JsError::new(&e))
    }

    /// JSON of the paper's study with the current vehicle (same schema as `ridelab report
    /// --format json`) at the step `dt` (s), or the automatic step (`"auto"` or omitted).
    pub fn study(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "number | \"auto\"")] dt: Option<JsValue>,
    ) -> Result<String, JsError> {
        let dt = dt.map_or(Ok(None), |dt| step(&dt))?;
        self.shared
            .borrow()
            .app
            .handle_study(dt)
            .map_err(|e| JsError::new(&e))
    }
}

/// A setting's value from JS: a number (shortest round-trip text) or a string; `None` for
/// anything else (also the rule of the embedding's `ridelab:set`, `embed`).
pub(super) fn value_text(value: &JsValue) -> Option<String> {
    value
        .as_f64()
        .map(|v| v.to_string())
        .or_else(|| value.as_string())
}

/// `study`'s step: a number, a numeric string, `"auto"`, or `null` / `undefined` (automatic).
fn step(dt: &JsValue) -> Result<Option<f64>, JsError> {
    if dt.is_undefined() || dt.is_null() {
        return Ok(None);
    }
    if let Some(v) = dt.as_f64() {
        return Ok(Some(v));
    }
    let Some(s) = dt.as_string() else {
        return Err(JsError::new(
            "ridelab.study(dt): dt must be a number, \"auto\" or undefined",
        ));
    };
    let s = s.trim();
    if s.eq_ignore_ascii_case("auto") {
        return Ok(None);
    }
    s.parse::<f64>()
        .map(Some)
        .map_err(|_| JsError::new(&format!("dt: '{s}' is not a number")))
}

/// Sets `window.ridelab` to a new handle on `shared`.
pub(super) fn install(shared: &SharedRc) -> Result<(), String> {
    let w = platform::window().ok_or("no window")?;
    let handle = JsValue::from(RideLab {
        shared: Rc::clone(shared),
    });
    js_sys::Reflect::set(&w, &JsValue::from_str("ridelab"), &handle)
        .map_err(|e| platform::js_err("could not set window.ridelab", e))?;
    Ok(())
}
