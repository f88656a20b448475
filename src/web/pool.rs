//! The page's worker pool: the app's own wasm module, compiled once, posted to
//! `navigator.hardwareConcurrency` web workers (`web/ridelab-worker.js`), each computing pieces
//! of a job from the job's text: rows of a seat-tuning map ([`crate::pipeline::tune::TuneJob::row`])
//! or runs of the paper's study ([`StudyRequest::run_json`]).
//!
//! No `SharedArrayBuffer`: a worker gets the `WebAssembly.Module` (structured clone, no
//! cross-origin isolation, so no COOP/COEP headers: any static host, a USB stick, the offline
//! cache) and instantiates its own memory; rows come back as `Float64Array`s, bit for bit. The
//! workers start when the first map asks for them and stay. If one cannot start or fails, the
//! pool says why ([`Pool::failure`]) and the callers compute on the page's thread.
//!
//! On the worker's side the same module runs [`ridelab_worker_job`] (once per job and worker)
//! and [`ridelab_worker_row`] (per row or run); the
//! `#[wasm_bindgen(start)]` entry sees no `window` there and starts nothing (`super::start`).

use std::cell::RefCell;
use std::collections::{HashMap, VecDeque};
use std::rc::Rc;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::JsFuture;

use crate::InputError;
use crate::app::floor_request;
use crate::app::study_request::{self, StudyRequest};
use crate::app::tune_request::{FlatRow, MAX_WORKERS, RowRunner, TuneRequest};
use crate::pipeline::tune::{TuneJob, TuneRow};
use crate::seat::tune::FloorTuneJob;

/// The worker script, beside `index.html` (web/index.html copies it; the service worker
/// precaches it with the other `.js` files).
const WORKER_URL: &str = "./ridelab-worker.js";

#[wasm_bindgen]
extern "C" {
    /// `import.meta` of the wasm-bindgen glue: its `url` is the glue's own address, which a
    /// worker imports to instantiate the module.
    type ImportMeta;
    #[wasm_bindgen(thread_local_v2, js_namespace = import, js_name = meta)]
    static IMPORT_META: ImportMeta;
    #[wasm_bindgen(method, getter)]
    fn url(this: &ImportMeta) -> String;
}

/// One worker and what it is doing.
struct Slot {
    worker: web_sys::Worker,
    ready: bool,
    /// The (job, row) it computes.
    busy: Option<(u64, usize)>,
    /// The job whose text it holds (sent with its first row only: a map on a measured floor
    /// carries the whole record).
    holds: Option<u64>,
    _on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
    _on_error: Closure<dyn FnMut(web_sys::ErrorEvent)>,
}

/// What a worker computed: a map's row, or a study's run (its JSON, or why it was refused).
enum Piece {
    Row(TuneRow),
    Run(Result<String, String>),
}

/// A job's pieces (a map's rows, a study's runs): waiting, being computed, finished.
#[derive(Default)]
struct Job {
    text: String,
    max_workers: usize,
    in_flight: usize,
    queue: VecDeque<usize>,
    done: Vec<(usize, Piece)>,
    /// Resolves the promise a caller awaits ([`Pool::changed`]).
    waker: Option<js_sys::Function>,
    /// Whether a piece's arrival asks the app for a frame (the tuning view's progress); the
    /// handle's jobs change nothing on the page, and a frame drawn per piece (software GL on
    /// a phone) would take the cores the workers compute on.
    repaint: bool,
}

#[derive(Default)]
struct Inner {
    size: usize,
    slots: Vec<Slot>,
    jobs: HashMap<u64, Job>,
    /// Job ids in the order they came (rows are handed out first come, first served).
    order: Vec<u64>,
    next_id: u64,
    failure: Option<String>,
    /// Called when a piece of a job that asks for frames arrives or the pool fails (asks the
    /// app for a frame).
    on_change: Option<Rc<dyn Fn()>>,
}

/// The pool (cheap to clone: a handle on shared state).
#[derive(Clone)]
pub(super) struct Pool {
    inner: Rc<RefCell<Inner>>,
}

impl Pool {
    /// A pool of `navigator.hardwareConcurrency` workers (1 to [`MAX_WORKERS`]), none started
    /// yet; `on_change` is called when a piece of a job started with `repaint` arrives or the
    /// pool fails.
    pub(super) fn new(on_change: Rc<dyn Fn()>) -> Self {
        let cores = web_sys::window()
            .map(|w| w.navigator().hardware_concurrency())
            .filter(|c| c.is_finite() && *c >= 1.0)
            .map_or(1, |c| c as usize);
        Self {
            inner: Rc::new(RefCell::new(Inner {
                size: cores.clamp(1, MAX_WORKERS),
                on_change: Some(on_change),
                ..Inner::default()
            })),
        }
    }

    /// How many workers the pool has (or starts on first use).
    pub(super) fn size(&self) -> usize {
        self.inner.borrow().size
    }

    /// Why the pool stopped working, if it did.
    pub(super) fn failure(&self) -> Option<String> {
        self.inner.borrow().failure.clone()
    }

    /// Starts computing pieces `rows` of the job `text` on at most `workers` workers at once
    /// (the pool grows to `workers` if it is smaller), asking the app for a frame as each
    /// arrives if `repaint`; returns the job's id.
    pub(super) fn start(
        &self,
        text: &str,
        rows: &[usize],
        workers: usize,
        repaint: bool,
    ) -> Result<u64, String> {
        if let Some(f) = self.failure() {
            return Err(f);
        }
        {
            let mut inner = self.inner.borrow_mut();
            inner.size = inner.size.max(workers.min(MAX_WORKERS));
        }
        self.spawn()?;
        let id = {
            let mut inner = self.inner.borrow_mut();
            inner.next_id += 1;
            let id = inner.next_id;
            inner.jobs.insert(
                id,
                Job {
                    text: text.to_owned(),
                    max_workers: workers.max(1),
                    queue: rows.iter().copied().collect(),
                    repaint,
                    ..Job::default()
                },
            );
            inner.order.push(id);
            id
        };
        self.dispatch();
        Ok(id)
    }

    /// Rows of map job `id` finished since the last call.
    pub(super) fn poll(&self, id: u64) -> Vec<(usize, TuneRow)> {
        self.take(id, |p| match p {
            Piece::Row(row) => Some(row),
            Piece::Run(_) => None,
        })
    }

    /// Runs of study job `id` finished since the last call: each its JSON or its refusal.
    pub(super) fn poll_runs(&self, id: u64) -> Vec<(usize, Result<String, String>)> {
        self.take(id, |p| match p {
            Piece::Run(run) => Some(run),
            Piece::Row(_) => None,
        })
    }

    /// The pieces of job `id` finished since the last call, those of the kind `keep` takes.
    fn take<T>(&self, id: u64, keep: impl Fn(Piece) -> Option<T>) -> Vec<(usize, T)> {
        let done = self
            .inner
            .borrow_mut()
            .jobs
            .get_mut(&id)
            .map(|j| std::mem::take(&mut j.done))
            .unwrap_or_default();
        done.into_iter()
            .filter_map(|(i, p)| keep(p).map(|t| (i, t)))
            .collect()
    }

    /// Waits on job `id` until `collect` (which polls the pool) says the job is complete, or
    /// the pool fails: then a warning on the console says that `what` finishes on the page's
    /// thread.
    pub(super) async fn follow(&self, id: u64, what: &str, mut collect: impl FnMut(&Pool) -> bool) {
        while !collect(self) {
            if let Some(reason) = self.failure() {
                web_sys::console::warn_1(
                    &format!("RideLab: {what} finishes on the page's thread: {reason}").into(),
                );
                return;
            }
            let _ = JsFuture::from(self.changed(id)).await;
        }
    }

    /// Hands out no more rows of job `id`, and forgets it once its rows in flight are back.
    pub(super) fn cancel(&self, id: u64) {
        let mut inner = self.inner.borrow_mut();
        inner.jobs.remove(&id);
        inner.order.retain(|&j| j != id);
    }

    /// A promise resolved when a row of job `id` arrives or the pool fails.
    pub(super) fn changed(&self, id: u64) -> js_sys::Promise {
        let inner = Rc::clone(&self.inner);
        js_sys::Promise::new(&mut |resolve, _reject| {
            let mut inner = inner.borrow_mut();
            let ready = inner.failure.is_some();
            match inner.jobs.get_mut(&id) {
                Some(job) if !ready && job.done.is_empty() => job.waker = Some(resolve),
                _ => {
                    let _ = resolve.call0(&JsValue::NULL);
                }
            }
        })
    }

    /// Starts the workers not yet started: each gets the module and the glue's address.
    fn spawn(&self) -> Result<(), String> {
        let (have, want) = {
            let inner = self.inner.borrow();
            (inner.slots.len(), inner.size)
        };
        if have >= want {
            return Ok(());
        }
        let glue = IMPORT_META.with(ImportMeta::url);
        let init = js_sys::Object::new();
        set(&init, "type", &"init".into());
        set(&init, "module", &wasm_bindgen::module());
        set(&init, "glue", &glue.into());
        for index in have..want {
            let slot = self.worker(index, &init).inspect_err(|e| self.fail(e))?;
            self.inner.borrow_mut().slots.push(slot);
        }
        Ok(())
    }

    fn worker(&self, index: usize, init: &js_sys::Object) -> Result<Slot, String> {
        let options = web_sys::WorkerOptions::new();
        options.set_type(web_sys::WorkerType::Module);
        options.set_name(&format!("ridelab-map-{index}"));
        let worker = web_sys::Worker::new_with_options(WORKER_URL, &options)
            .map_err(|e| super::platform::js_err("could not start a web worker", e))?;
        let pool = self.clone();
        let on_message =
            Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
                pool.message(index, &e.data())
            });
        let pool = self.clone();
        let on_error =
            Closure::<dyn FnMut(web_sys::ErrorEvent)>::new(move |e: web_sys::ErrorEvent| {
                e.prevent_default();
                let what = e.message();
                pool.fail(&format!(
                    "worker {index}: {}",
                    if what.is_empty() {
                        "the worker script did not load"
                    } else {
                        &what
                    }
                ));
            });
        worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
        worker
            .post_message(init)
            .map_err(|e| super::platform::js_err("could not send the module to a worker", e))?;
        Ok(Slot {
            worker,
            ready: false,
            busy: None,
            holds: None,
            _on_message: on_message,
            _on_error: on_error,
        })
    }

    /// A worker's message: `{type: "ready"}`, `{type: "row", job, row, cells, errors}` (a map's
    /// row), `{type: "row", job, row, json}` or `{…, error}` (a study's run), or
    /// `{type: "failed", reason}`.
    fn message(&self, index: usize, data: &JsValue) {
        let kind = get(data, "type").as_string().unwrap_or_default();
        match kind.as_str() {
            "ready" => {
                if let Some(slot) = self.inner.borrow_mut().slots.get_mut(index) {
                    slot.ready = true;
                }
            }
            "row" => {
                let piece = piece(data);
                let row = get(data, "row").as_f64().unwrap_or(-1.0) as usize;
                let (waker, repaint) = {
                    let mut inner = self.inner.borrow_mut();
                    let busy = inner.slots.get_mut(index).and_then(|s| s.busy.take());
                    match busy.and_then(|(id, _)| inner.jobs.get_mut(&id)) {
                        Some(job) => {
                            job.in_flight = job.in_flight.saturating_sub(1);
                            job.done.push((row, piece));
                            (job.waker.take(), job.repaint)
                        }
                        None => (None, false),
                    }
                };
                self.notify(waker.into_iter().collect(), repaint);
            }
            _ => {
                let reason = get(data, "reason")
                    .as_string()
                    .unwrap_or_else(|| format!("unexpected message '{kind}'"));
                self.fail(&format!("worker {index}: {reason}"));
                return;
            }
        }
        self.dispatch();
    }

    /// Hands rows to the ready, idle workers, first job first, each job on at most its
    /// `max_workers` workers.
    fn dispatch(&self) {
        let mut inner = self.inner.borrow_mut();
        if inner.failure.is_some() {
            return;
        }
        let Inner {
            slots, jobs, order, ..
        } = &mut *inner;
        for slot in slots.iter_mut().filter(|s| s.ready && s.busy.is_none()) {
            let Some(id) = order.iter().copied().find(|id| {
                jobs.get(id)
                    .is_some_and(|j| j.in_flight < j.max_workers && !j.queue.is_empty())
            }) else {
                break;
            };
            let Some(job) = jobs.get_mut(&id) else { break };
            let Some(row) = job.queue.pop_front() else {
                break;
            };
            let msg = js_sys::Object::new();
            set(&msg, "type", &"row".into());
            set(&msg, "job", &(id as f64).into());
            set(&msg, "row", &(row as f64).into());
            if slot.holds != Some(id) {
                set(&msg, "text", &job.text.as_str().into());
            }
            if slot.worker.post_message(&msg).is_ok() {
                job.in_flight += 1;
                slot.busy = Some((id, row));
                slot.holds = Some(id);
            } else {
                job.queue.push_front(row);
            }
        }
    }

    /// The pool stops: every worker is ended, every waiting caller woken.
    fn fail(&self, reason: &str) {
        let wakers = {
            let mut inner = self.inner.borrow_mut();
            if inner.failure.is_some() {
                return;
            }
            web_sys::console::warn_1(
                &format!("RideLab: the map's workers stopped: {reason}").into(),
            );
            inner.failure = Some(reason.to_owned());
            for slot in &inner.slots {
                slot.worker.terminate();
            }
            inner
                .jobs
                .values_mut()
                .filter_map(|j| j.waker.take())
                .collect()
        };
        self.notify(wakers, true);
    }

    /// Wakes `wakers` and, if `repaint`, asks the app for a frame, outside the pool's borrow.
    fn notify(&self, wakers: Vec<js_sys::Function>, repaint: bool) {
        for w in wakers {
            let _ = w.call0(&JsValue::NULL);
        }
        let on_change = self.inner.borrow().on_change.clone();
        if let Some(f) = on_change.filter(|_| repaint) {
            f();
        }
    }
}

/// The pool as the tuning view's [`RowRunner`].
pub(super) struct Runner(pub(super) Pool);

impl RowRunner for Runner {
    fn start(&mut self, text: &str, rows: &[usize], workers: usize) -> Result<u64, String> {
        self.0.start(text, rows, workers, true)
    }
    fn poll(&mut self, id: u64) -> Vec<(usize, TuneRow)> {
        self.0.poll(id)
    }
    fn cancel(&mut self, id: u64) {
        self.0.cancel(id);
    }
    fn failure(&self) -> Option<String> {
        self.0.failure()
    }
    fn workers(&self) -> usize {
        self.0.size()
    }
}

/// The piece in a worker's `row` message: a study's run (`json` or `error`, a string) or a
/// map's row (`cells`, `errors`).
fn piece(data: &JsValue) -> Piece {
    if let Some(json) = get(data, "json").as_string() {
        return Piece::Run(Ok(json));
    }
    if let Some(error) = get(data, "error").as_string() {
        return Piece::Run(Err(error));
    }
    let flat = FlatRow {
        cells: get(data, "cells")
            .dyn_into::<js_sys::Float64Array>()
            .map(|a| a.to_vec())
            .unwrap_or_default(),
        errors: js_sys::Array::from(&get(data, "errors"))
            .iter()
            .map(|e| {
                let e = js_sys::Array::from(&e);
                (
                    e.get(0).as_f64().unwrap_or(0.0) as usize,
                    e.get(1).as_string().unwrap_or_default(),
                    e.get(2).as_string().unwrap_or_default(),
                )
            })
            .collect(),
    };
    Piece::Row(flat.row())
}

fn set(o: &js_sys::Object, key: &str, value: &JsValue) {
    let _ = js_sys::Reflect::set(o, &JsValue::from_str(key), value);
}

fn get(o: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(o, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

// ---- the worker's side ------------------------------------------------------------------

/// A worker's job: a map on the paper's roads or on a floor, or the paper's study.
enum WorkerJob {
    Road(Box<TuneJob>),
    Floor(Box<FloorTuneJob>),
    Study(Box<StudyRequest>),
}

impl WorkerJob {
    /// The job of `text`: a study's ([`study_request::PREFIX`]), a floor map's
    /// ([`floor_request::PREFIX`]) or a road map's.
    fn of(text: &str) -> Result<Self, InputError> {
        if text.starts_with(study_request::PREFIX) {
            Ok(WorkerJob::Study(Box::new(StudyRequest::from_text(text)?)))
        } else if text.starts_with(floor_request::PREFIX) {
            Ok(WorkerJob::Floor(Box::new(
                floor_request::FloorMapRequest::from_text(text)?.job()?,
            )))
        } else {
            Ok(WorkerJob::Road(Box::new(
                TuneRequest::from_text(text)?.job()?,
            )))
        }
    }

    fn piece(&self, i: usize) -> Piece {
        match self {
            WorkerJob::Road(job) => Piece::Row(job.row(i)),
            WorkerJob::Floor(job) => Piece::Row(job.row(i)),
            WorkerJob::Study(study) => Piece::Run(study.run_json(i)),
        }
    }
}

thread_local! {
    /// The job a worker was last given ([`ridelab_worker_job`]); its rows follow.
    static JOB: RefCell<Option<WorkerJob>> = const { RefCell::new(None) };
}

/// Makes `text` the worker's job (a map: `TuneRequest::to_text`, a map on a floor:
/// `FloorMapRequest::to_text`, or the study: `StudyRequest::to_text`), built once for all the
/// rows or runs that follow.
/// Throws an `Error` (`field: message`) if the text is refused.
#[wasm_bindgen]
pub fn ridelab_worker_job(text: &str) -> Result<(), JsError> {
    let job = WorkerJob::of(text).map_err(|e| JsError::new(&e.to_string()))?;
    JOB.with(|cell| *cell.borrow_mut() = Some(job));
    Ok(())
}

/// Computes piece `row` of the worker's job ([`ridelab_worker_job`]) in a web worker: a map's
/// row `{cells: Float64Array [value, travel, …], errors: [[column, field, message], …]}`, or a
/// study's run `{json}` (its JSON) or `{error}` (`field: message`).
#[wasm_bindgen]
pub fn ridelab_worker_row(row: u32) -> Result<JsValue, JsError> {
    JOB.with(|cell| {
        let cell = cell.borrow();
        let job = cell
            .as_ref()
            .ok_or_else(|| JsError::new("no job: ridelab_worker_job first"))?;
        let out = js_sys::Object::new();
        match job.piece(row as usize) {
            Piece::Run(Ok(json)) => set(&out, "json", &json.into()),
            Piece::Run(Err(error)) => set(&out, "error", &error.into()),
            Piece::Row(r) => {
                let flat = FlatRow::of(&r);
                set(
                    &out,
                    "cells",
                    &js_sys::Float64Array::from(flat.cells.as_slice()).into(),
                );
                let errors = js_sys::Array::new();
                for (j, field, message) in flat.errors {
                    errors.push(
                        &js_sys::Array::of3(&(j as f64).into(), &field.into(), &message.into())
                            .into(),
                    );
                }
                set(&out, "errors", &errors.into());
            }
        }
        Ok(out.into())
    })
}
