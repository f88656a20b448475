//! `window.ridelab.tuneMap(options)`: the seat-tuning map of the page's settings as a Promise of
//! the JSON of `ridelab tune --json` with the same options (`crate::app::tune_request`), its rows
//! computed on the page's worker pool (`pool`), or on the page's thread, a few cells per task,
//! where the workers are not available (a warning on the console says why).

use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::JsFuture;

use super::SharedRc;
use crate::app::RideLabApp;

/// Cells computed on the page's thread between two yields to the event loop.
const CELLS_PER_TASK: usize = 4;

/// The options object as (name, value as text) pairs: numbers in Rust's shortest round-trip
/// text, booleans `true`/`false`, strings as they are, `[min, max]` as `min:max`. `undefined` or
/// `null`: no options. Refused naming the option (a non-object naming the call, `call`, with an
/// `example` of its options).
pub(super) fn options(
    options: &JsValue,
    call: &str,
    example: &str,
) -> Result<Vec<(String, String)>, String> {
    if options.is_undefined() || options.is_null() {
        return Ok(Vec::new());
    }
    if !options.is_object() || js_sys::Array::is_array(options) {
        return Err(format!("{call}: options must be an object, e.g. {example}"));
    }
    let mut out = Vec::new();
    for key in js_sys::Object::keys(options.unchecked_ref::<js_sys::Object>()).iter() {
        let name = key.as_string().unwrap_or_default();
        let value = js_sys::Reflect::get(options, &key).unwrap_or(JsValue::UNDEFINED);
        let text = if let Some(v) = value.as_f64() {
            v.to_string()
        } else if let Some(b) = value.as_bool() {
            b.to_string()
        } else if let Some(s) = value.as_string() {
            s
        } else if js_sys::Array::is_array(&value) {
            let a = js_sys::Array::from(&value);
            match (a.length(), a.get(0).as_f64(), a.get(1).as_f64()) {
                (2, Some(lo), Some(hi)) => format!("{lo}:{hi}"),
                _ => return Err(format!("{name}: must be [min, max], two numbers")),
            }
        } else {
            return Err(format!(
                "{name}: must be a number, a string, true/false or [min, max]"
            ));
        };
        out.push((name, text));
    }
    Ok(out)
}

/// The promise behind `tuneMap(options)`.
pub(super) fn tune_map(shared: &SharedRc, options_js: &JsValue) -> js_sys::Promise {
    let prepared = options(options_js, "tuneMap(options)", "{grid: 16}").and_then(|o| {
        let sh = shared.borrow();
        sh.app
            .handle_tune_job(&o)
            .map(|(request, job, workers)| (request, job, workers, sh.pool.clone()))
    });
    wasm_bindgen_futures::future_to_promise(async move {
        let (request, mut job, workers, pool) =
            prepared.map_err(|e| JsValue::from(JsError::new(&e)))?;
        let workers = workers.unwrap_or_else(|| pool.size());
        let rows: Vec<usize> = (0..job.grid()).collect();
        let started = match request.to_text() {
            Some(text) => pool.start(&text, &rows, workers, false),
            None => Err("a measured road's profile is not sent to workers".to_owned()),
        };
        match started {
            Ok(id) => {
                pool.follow(id, "tuneMap", |pool| {
                    for (i, row) in pool.poll(id) {
                        let _ = job.put_row(i, row);
                    }
                    job.is_done()
                })
                .await;
                pool.cancel(id);
            }
            Err(reason) => web_sys::console::warn_1(
                &format!("RideLab: tuneMap on the page's thread: {reason}").into(),
            ),
        }
        // Whatever the workers did not compute (all of it without them).
        while !job.is_done() {
            for _ in 0..CELLS_PER_TASK {
                job.step();
            }
            next_task().await;
        }
        RideLabApp::tune_map_json(&job.into_map())
            .map(JsValue::from)
            .map_err(|e| JsError::new(&e).into())
    })
}

/// Yields to the event loop (a `setTimeout(0)` task), so the page draws between cells.
pub(super) async fn next_task() {
    let promise = js_sys::Promise::new(&mut |resolve, _reject| {
        if let Some(w) = web_sys::window() {
            let _ = w.set_timeout_with_callback(&resolve);
        } else {
            let _ = resolve.call0(&JsValue::NULL);
        }
    });
    let _ = JsFuture::from(promise).await;
}
