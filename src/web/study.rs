//! `window.ridelab.studyAsync(dt, options)`: the paper's study of `study(dt)` as a Promise of
//! the same JSON, its ten runs spread over the page's worker pool (`pool`; option `workers`,
//! default all), or made on the page's thread, one run per task, where the workers are not
//! available (a warning on the console says why).

use wasm_bindgen::prelude::*;

use super::SharedRc;
use super::tune_map::{next_task, options};
use crate::app::study_request::workers_option;

/// The promise behind `studyAsync(dt, options)`: refused (an `Error` naming the field or the
/// option) before any run if `study(dt)` would refuse it.
pub(super) fn study_async(
    shared: &SharedRc,
    dt: Option<f64>,
    options_js: &JsValue,
) -> js_sys::Promise {
    let prepared = options(options_js, "studyAsync(dt, options)", "{workers: 2}")
        .and_then(|o| workers_option(&o).map_err(|e| e.to_string()))
        .and_then(|workers| {
            let sh = shared.borrow();
            sh.app
                .handle_study_request(dt)
                .map(|request| (request, workers, sh.pool.clone()))
        });
    wasm_bindgen_futures::future_to_promise(async move {
        let (request, workers, pool) = prepared.map_err(|e| JsValue::from(JsError::new(&e)))?;
        let mut runs: Vec<Option<Result<String, String>>> = vec![None; request.runs()];
        let workers = workers.unwrap_or_else(|| pool.size());
        match pool.start(&request.to_text(), &request.longest_first(), workers, false) {
            Ok(id) => {
                pool.follow(id, "studyAsync", |pool| {
                    for (i, run) in pool.poll_runs(id) {
                        if let Some(slot) = runs.get_mut(i) {
                            *slot = Some(run);
                        }
                    }
                    runs.iter().all(Option::is_some)
                })
                .await;
                pool.cancel(id);
            }
            Err(reason) => web_sys::console::warn_1(
                &format!("RideLab: studyAsync on the page's thread: {reason}").into(),
            ),
        }
        // Whatever the workers did not make (all of it without them).
        for (i, run) in runs.iter_mut().enumerate() {
            if run.is_none() {
                *run = Some(request.run_json(i));
                next_task().await;
            }
        }
        let runs: Vec<Result<String, String>> = runs.into_iter().flatten().collect();
        request
            .report_json(&runs)
            .map(JsValue::from)
            .map_err(|e| JsError::new(&e).into())
    })
}
