//! The browser entry point: the panic box, eframe on the canvas and the app restored from
//! localStorage and the URL hash. The rest of the glue is split by concern:
//!
//! | module | what |
//! |--------|------|
//! | `platform` | the platform side of the app's [`PlatformRequest`] outbox: localStorage, URL hash (`replaceState`, `hashchange`), clipboard, downloads, file pickers; reading files dropped on the canvas (eframe's own `drop` listener delivers them in `RawInput::dropped_files`) |
//! | `handle` | the typed JS handle `window.ridelab` (a `#[wasm_bindgen]` class, `RideLab` in the generated `.d.ts`) |
//! | `fonts` | the fonts the page ships: subsets of egui's Ubuntu Light and Hack (`assets/fonts/`) |
//! | `a11y` | accessibility: the DOM mirror of egui's AccessKit tree (`#ridelab_a11y`), the live region (`#ridelab_status`) |
//! | `pool` | the worker pool: the module compiled once, posted to `navigator.hardwareConcurrency` web workers (`web/ridelab-worker.js`) computing rows of the seat-tuning map |
//! | `study` | `window.ridelab.studyAsync(dt, options)`: the study of `study(dt)`, its runs on the pool |
//! | `tune_map` | `window.ridelab.tuneMap(options)`: the map as `ridelab tune --json`, on the pool |
//! | `locator` | `window.ridelab.widgetRect(text)`, the widget locator of the browser tests: only with the cargo feature `test-locator` |
//! | `embed` | embedding in an `<iframe>`: `ridelab:ready` / `ridelab:run` / `ridelab:error` posted to the parent page, its `ridelab:set` messages applied as `window.ridelab.set` |
//! | `heap` | `window.ridelab.heapInUse()`, the test build's count of heap bytes in use (a counting allocator): only with `test-locator` |
//!
//! Compiled for `wasm32` only (see `lib.rs`). `web/index.html` holds the canvas
//! (`#ridelab_canvas`), the loading message (`#ridelab_loading`) and the error box
//! (`#ridelab_error`); Trunk's generated loader calls the `#[wasm_bindgen(start)]` function.
//!
//! The app ([`crate::app::RideLabApp`]) is plain Rust: it never touches the browser. It is
//! shared between eframe's frame callback and the JS handle through `Rc<RefCell<…>>`; both run
//! on the page's one thread and never nest (a handle call is its own JS task), so the borrow
//! cannot collide.
//!
//! [`PlatformRequest`]: crate::app::PlatformRequest

mod a11y;
mod embed;
mod fonts;
mod handle;
#[cfg(feature = "test-locator")]
mod heap;
#[cfg(feature = "test-locator")]
mod locator;
mod platform;
mod pool;
mod study;
mod tune_map;

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use crate::app::RideLabApp;

pub use handle::RideLab;
pub use platform::STORAGE_KEY;

/// Id of the `<canvas>` eframe draws on.
const CANVAS_ID: &str = "ridelab_canvas";
/// Id of the "Loading…" element, removed once the app runs.
const LOADING_ID: &str = "ridelab_loading";
/// Id of the (hidden) error box that receives panic and start-up error messages.
const ERROR_ID: &str = "ridelab_error";

/// What the frame callback, the platform callbacks and the JS handle share.
struct Shared {
    app: RideLabApp,
    /// eframe's context, once the runner created it (to ask for a repaint).
    ctx: Option<egui::Context>,
    /// Files the user picked or dropped (name, text, how to read it), handed to the app on
    /// the next frame.
    opened: Vec<(String, String, OpenAs)>,
    /// `widgetRect` requests, answered after the next `app.ui`.
    #[cfg(feature = "test-locator")]
    locator: locator::Pending,
    /// The web workers of the seat-tuning map (the view's and `tuneMap`'s).
    pool: pool::Pool,
}

type SharedRc = Rc<RefCell<Shared>>;

/// How a file that reached the page is handed to the app.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum OpenAs {
    /// "Open parameters…", "Open road CSV…" or dropped on the page: routed by content
    /// ([`RideLabApp::file_opened`]).
    Content,
    /// "Open record…": read as a record ([`RideLabApp::record_opened`]).
    Record,
    /// "Open seat record…": the seat record of the floor shown
    /// ([`RideLabApp::seat_record_opened`]).
    SeatRecord,
}

impl Shared {
    fn repaint(&self) {
        if let Some(ctx) = &self.ctx {
            ctx.request_repaint();
        }
    }
}

/// The `eframe::App` glue: the interface itself is `crate::app::RideLabApp`, which depends on egui only.
struct WebApp {
    shared: SharedRc,
}

impl eframe::App for WebApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        if platform::fit_canvas_buffer(CANVAS_ID) {
            ui.ctx().request_repaint();
        }
        let requests = {
            let mut sh = self.shared.borrow_mut();
            for (name, text, how) in std::mem::take(&mut sh.opened) {
                match how {
                    OpenAs::Content => sh.app.file_opened(&name, &text),
                    OpenAs::Record => sh.app.record_opened(&name, &text),
                    OpenAs::SeatRecord => sh.app.seat_record_opened(&name, &text),
                }
            }
            sh.app.ui(ui);
            sh.app.take_outbox()
        };
        // Outside the borrow: the platform calls below may run JS synchronously.
        platform::perform(&self.shared, requests);
        // Embedded: the parent page hears of each new run.
        embed::after_frame(&self.shared);
        // Files dropped on the canvas: eframe's `drop` listener puts them in this frame's
        // input (once, even if egui runs the frame twice); read them and hand them over on
        // a later frame, routed by content.
        if ui.ctx().current_pass_index() == 0 {
            for file in ui.ctx().input(|i| i.raw.dropped_files.clone()) {
                platform::read_dropped(&self.shared, file);
            }
        }
        #[cfg(feature = "test-locator")]
        locator::answer(&self.shared, ui.ctx());
    }
}

// ---- the panic box -----------------------------------------------------------------------

/// Show `message` in the page's error box (and hide the canvas and the loading message), so a
/// crash is visible to the user instead of a frozen canvas.
fn show_error(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let Some(loading) = document.get_element_by_id(LOADING_ID) {
        loading.remove();
    }
    if let Some(canvas) = document.get_element_by_id(CANVAS_ID) {
        let _ = canvas.set_attribute("hidden", "");
    }
    if let Some(error_box) = document.get_element_by_id(ERROR_ID) {
        // `text_content` (not inner HTML): the message is shown verbatim, never parsed as markup.
        let text = crate::app::i18n::trf(
            "RideLab stopped with an error. Reload the page to start again.\n\n{message}",
            &[("message", &message)],
        );
        error_box.set_text_content(Some(&text));
        let _ = error_box.remove_attribute("hidden");
    }
}

/// Install the panic hook: log to the console (with a stack trace) and write the message into the page.
fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        show_error(&info.to_string());
    }));
}

/// Deliberately panic. Used by the browser tests on the test build (`tests/browser/run.mjs`,
/// `window.wasmBindings.ridelab_test_panic()`) to check that a panic message reaches the page's
/// error box. Only in the test build (cargo feature `test-locator`, dist-test/): the published
/// bundle has no way to panic on demand.
#[cfg(feature = "test-locator")]
#[wasm_bindgen]
pub fn ridelab_test_panic() {
    panic!("ridelab_test_panic: deliberate panic to test the error box");
}

// ---- start-up ----------------------------------------------------------------------------

/// Entry point, run by Trunk's loader as soon as the wasm module is instantiated.
#[wasm_bindgen(start)]
pub fn start() {
    // The same module runs in the map's web workers (`pool`), which have no window: there is
    // no page to start there, only `pool::ridelab_worker_job` and `ridelab_worker_row` to answer.
    if web_sys::window().is_none() {
        console_error_panic_hook::set_once();
        return;
    }
    install_panic_hook();
    wasm_bindgen_futures::spawn_local(async {
        if let Err(message) = run().await {
            show_error(&message);
        }
    });
}

/// The app from localStorage, with the URL hash on top (a deep link wins).
fn restore_app() -> RideLabApp {
    // One run at start-up, timed (lastRunMs() is real from the first frame).
    let mut app = RideLabApp::restore(
        platform::saved_settings().as_deref(),
        Some(platform::now_ms),
    );
    // The class link's QR code starts with the page's own address.
    app.set_page_address(&platform::page_address());
    app.set_touch_screen(platform::touch_screen());
    app.set_reduced_motion(platform::reduced_motion());
    // Runs, notices and refusals are said in the live region (`a11y`), the link's own too.
    app.set_announcements(true);
    // A first visit speaks the browser's language; a saved or linked `lang` wins.
    app.set_browser_language(&platform::browser_language());
    app.apply_hash(&platform::current_hash());
    app
}

/// The `<canvas>` eframe draws on.
fn canvas(document: &web_sys::Document) -> Result<web_sys::HtmlCanvasElement, String> {
    document
        .get_element_by_id(CANVAS_ID)
        .ok_or_else(|| format!("no element #{CANVAS_ID} in the page"))?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .map_err(|_| format!("#{CANVAS_ID} is not a <canvas>"))
}

/// Start eframe on the canvas; on success, set `window.ridelab`, listen for `hashchange` and
/// remove the loading message.
async fn run() -> Result<(), String> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no window.document")?;
    let canvas = canvas(&document)?;
    let canvas_el: web_sys::HtmlElement = canvas.clone().into();
    // The pool asks for a frame when a row arrives; it never borrows `Shared` (it may be
    // called from inside the app's frame).
    let repaint: Rc<RefCell<Option<egui::Context>>> = Rc::default();
    let for_pool = Rc::clone(&repaint);
    let pool = pool::Pool::new(Rc::new(move || {
        if let Some(ctx) = for_pool.borrow().as_ref() {
            ctx.request_repaint();
        }
    }));
    let mut app = restore_app();
    app.set_tune_runner(Box::new(pool::Runner(pool.clone())));
    let shared: SharedRc = Rc::new(RefCell::new(Shared {
        app,
        ctx: None,
        opened: Vec::new(),
        #[cfg(feature = "test-locator")]
        locator: locator::Pending::default(),
        pool,
    }));
    let for_app = Rc::clone(&shared);
    let hinting = fonts::hinting_at(web_sys::window().map_or(1.0, |w| w.device_pixel_ratio()));
    // `WebRunner::new` installs eframe's own panic hook, which chains to ours above.
    eframe::WebRunner::new()
        .start(
            canvas,
            eframe::WebOptions::default(),
            Box::new(move |cc| {
                cc.egui_ctx.set_fonts(fonts::definitions(hinting));
                for_app.borrow_mut().ctx = Some(cc.egui_ctx.clone());
                *repaint.borrow_mut() = Some(cc.egui_ctx.clone());
                Ok(Box::new(WebApp { shared: for_app }))
            }),
        )
        .await
        .map_err(|err| format!("could not start the app: {err:?}"))?;
    handle::install(&shared)?;
    if let Err(e) = embed::install(&shared) {
        // The page works on its own; say why the parent page hears nothing.
        web_sys::console::warn_1(&format!("RideLab: no messages to the parent page: {e}").into());
    }
    platform::listen_for_hash(&shared)?;
    let ctx = shared.borrow().ctx.clone();
    if let Some(ctx) = ctx
        && let Err(e) = a11y::install(&ctx, &canvas_el)
    {
        // The app works without the mirror; say why a screen reader finds nothing.
        web_sys::console::warn_1(&format!("RideLab: no accessibility mirror: {e}").into());
    }
    if let Some(loading) = document.get_element_by_id(LOADING_ID) {
        loading.remove();
    }
    Ok(())
}
