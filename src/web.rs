//! The browser entry point: the panic box, eframe on the canvas, the platform side of the
//! app's requests (localStorage, URL hash, clipboard, downloads, file picker) and the JS
//! handle `window.ridelab`.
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
//! `window.ridelab` (set once the first frame can run):
//!
//! | member | what |
//! |--------|------|
//! | `summary()` | JSON string of the run shown (one entry of `ridelab report --format json` runs) |
//! | `params()` | JSON string of the vehicle (as `ridelab params`) |
//! | `settings()` | the settings string (`name=value&…`, non-defaults only) |
//! | `set(name, value)` | applies a setting as the interface does (number or string); throws an `Error` naming the field |
//! | `study(dt)` | JSON string of the paper study computed here (`dt` omitted = automatic) |
//! | `notices()` | JSON array of the notices shown on the page |
//! | `lastRunMs()` | wall time (ms, `performance.now()`) of the last run of the current scenario |
//! | `layout()` | JSON string of the last frame's arrangement: `{mode, present, touch, tab, screen, regions: {controls, plots, readout}}`, each region `{x, y, width, height}` in CSS px or `null` when hidden ([`RideLabApp::layout_json`]) |
//! | `widgetRect(text)` | Promise of the screen rectangle (CSS px) of the widget labelled `text`, from the next frame's layout |
//! | `version` | the crate version |

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use crate::app::{PlatformRequest, RideLabApp};

/// Id of the `<canvas>` eframe draws on.
const CANVAS_ID: &str = "ridelab_canvas";
/// Id of the "Loading…" element, removed once the app runs.
const LOADING_ID: &str = "ridelab_loading";
/// Id of the (hidden) error box that receives panic and start-up error messages.
const ERROR_ID: &str = "ridelab_error";
/// localStorage key of the settings string.
pub const STORAGE_KEY: &str = "ridelab.settings";

/// A `widgetRect` request waiting for the next frame: the label and the Promise's resolve.
struct RectRequest {
    label: String,
    resolve: js_sys::Function,
}

/// What the frame callback and the JS handle share.
struct Shared {
    app: RideLabApp,
    /// eframe's context, once the runner created it (to ask for a repaint).
    ctx: Option<egui::Context>,
    /// A file the user picked (name, text), handed to the app on the next frame.
    opened: Vec<(String, String)>,
    /// `widgetRect` requests answered after the next `app.ui`.
    rect_requests: Vec<RectRequest>,
}

type SharedRc = Rc<RefCell<Shared>>;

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
        if fit_canvas_buffer() {
            ui.ctx().request_repaint();
        }
        let (requests, rect_requests) = {
            let mut sh = self.shared.borrow_mut();
            for (name, text) in std::mem::take(&mut sh.opened) {
                sh.app.file_opened(&name, &text);
            }
            sh.app.ui(ui);
            (sh.app.take_outbox(), std::mem::take(&mut sh.rect_requests))
        };
        // Outside the borrow: the platform calls below may run JS synchronously.
        perform(&self.shared, requests);
        if !rect_requests.is_empty() {
            let layout = Layout::capture(ui.ctx());
            for r in rect_requests {
                let answer = layout.find(&r.label);
                let _ = r.resolve.call1(&JsValue::NULL, &answer);
            }
        }
    }
}

/// Sizes the canvas's drawing buffer to its CSS box × `devicePixelRatio` when the two
/// disagree by more than a pixel; returns whether it did. Chromium's device emulation (DevTools'
/// device mode, the headless phone tests) reports `devicePixelContentBoxSize` in CSS px,
/// ignoring the emulated ratio, so eframe would give a 390 px phone at ratio 3 a 390-pixel
/// buffer and egui would lay it out as 130 points, three times too large. A no-op where the
/// browser reports the device pixels.
fn fit_canvas_buffer() -> bool {
    let Some(w) = window() else { return false };
    let Some(canvas) = w
        .document()
        .and_then(|d| d.get_element_by_id(CANVAS_ID))
        .and_then(|c| c.dyn_into::<web_sys::HtmlCanvasElement>().ok())
    else {
        return false;
    };
    let dpr = w.device_pixel_ratio();
    let r = canvas.get_bounding_client_rect();
    let (want_w, want_h) = ((r.width() * dpr).round(), (r.height() * dpr).round());
    if !(want_w >= 1.0 && want_h >= 1.0 && want_w < 1e5 && want_h < 1e5) {
        return false;
    }
    let (want_w, want_h) = (want_w as u32, want_h as u32);
    if canvas.width().abs_diff(want_w) > 1 || canvas.height().abs_diff(want_h) > 1 {
        canvas.set_width(want_w);
        canvas.set_height(want_h);
        true
    } else {
        false
    }
}

// ---- platform requests -----------------------------------------------------------------

fn window() -> Option<web_sys::Window> {
    web_sys::window()
}

fn local_storage() -> Option<web_sys::Storage> {
    window().and_then(|w| w.local_storage().ok().flatten())
}

fn warn(message: &str) {
    web_sys::console::warn_1(&JsValue::from_str(message));
}

/// The page address without the hash (origin + path + query).
fn page_address() -> String {
    let Some(loc) = window().map(|w| w.location()) else {
        return String::new();
    };
    let origin = loc.origin().unwrap_or_default();
    let path = loc.pathname().unwrap_or_default();
    let search = loc.search().unwrap_or_default();
    format!("{origin}{path}{search}")
}

/// Carries out the app's requests, in order.
fn perform(shared: &SharedRc, requests: Vec<PlatformRequest>) {
    for req in requests {
        let result = match req {
            PlatformRequest::SaveSettings(text) => save_settings(&text),
            PlatformRequest::SetHash(hash) => set_hash(&hash),
            PlatformRequest::CopyToClipboard(hash) => {
                copy_to_clipboard(&format!("{}{hash}", page_address()))
            }
            PlatformRequest::Download {
                filename,
                mime,
                contents,
            } => download(&filename, &mime, &contents),
            PlatformRequest::OpenFile => open_file(shared),
            PlatformRequest::SavePicture { filename } => save_picture(shared, filename),
        };
        if let Err(e) = result {
            warn(&format!("RideLab: {e}"));
        }
    }
}

fn js_err(context: &str, e: JsValue) -> String {
    let text = e
        .dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| e.as_string())
        .unwrap_or_else(|| format!("{e:?}"));
    format!("{context}: {text}")
}

/// localStorage, at once (eframe's own persistence saves on a timer and may miss the unload).
fn save_settings(text: &str) -> Result<(), String> {
    let storage = local_storage().ok_or("no localStorage")?;
    storage
        .set_item(STORAGE_KEY, text)
        .map_err(|e| js_err("could not save the settings", e))
}

/// `history.replaceState`: no reload, no `hashchange`, no new history entry per slider drag.
fn set_hash(hash: &str) -> Result<(), String> {
    let w = window().ok_or("no window")?;
    let loc = w.location();
    let current = loc.hash().unwrap_or_default();
    if current == hash || (hash.is_empty() && current.is_empty()) {
        return Ok(());
    }
    let path = loc.pathname().unwrap_or_default();
    let search = loc.search().unwrap_or_default();
    let url = format!("{path}{search}{hash}");
    w.history()
        .and_then(|h| h.replace_state_with_url(&JsValue::NULL, "", Some(&url)))
        .map_err(|e| js_err("could not update the address", e))
}

fn copy_to_clipboard(text: &str) -> Result<(), String> {
    let w = window().ok_or("no window")?;
    let promise = w.navigator().clipboard().write_text(text);
    wasm_bindgen_futures::spawn_local(async move {
        if let Err(e) = wasm_bindgen_futures::JsFuture::from(promise).await {
            warn(&js_err("RideLab: could not copy the link", e));
        }
    });
    Ok(())
}

/// A Blob, an object URL and a temporary `<a download>`.
fn download(filename: &str, mime: &str, contents: &str) -> Result<(), String> {
    let parts = js_sys::Array::of1(&JsValue::from_str(contents));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options)
        .map_err(|e| js_err("could not make the file", e))?;
    offer_blob(&blob, filename)
}

/// Offers `blob` for download as `filename` (an object URL and a temporary `<a download>`).
fn offer_blob(blob: &web_sys::Blob, filename: &str) -> Result<(), String> {
    let w = window().ok_or("no window")?;
    let document = w.document().ok_or("no document")?;
    let url = web_sys::Url::create_object_url_with_blob(blob)
        .map_err(|e| js_err("could not make the file", e))?;
    let a: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|e| js_err("download", e))?
        .dyn_into()
        .map_err(|_| "download: not an <a>")?;
    a.set_href(&url);
    a.set_download(filename);
    a.set_hidden(true);
    let body = document.body().ok_or("no <body>")?;
    body.append_child(&a).map_err(|e| js_err("download", e))?;
    a.click();
    a.remove();
    // Revoke a little later: the download has started by then.
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    let _ = w.set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000);
    Ok(())
}

/// "Save picture": eframe's screenshot of the next frame (read back from WebGL right after it
/// is painted, so the canvas needs no `preserveDrawingBuffer`), drawn into a 2D canvas and
/// offered as a PNG (`canvas.toBlob`: the browser encodes it).
fn save_picture(shared: &SharedRc, filename: String) -> Result<(), String> {
    let ctx = shared.borrow().ctx.clone().ok_or("no egui context yet")?;
    ctx.request_screenshot(move |image| {
        if let Err(e) = offer_png(&image, &filename) {
            warn(&format!("RideLab: could not save the picture: {e}"));
        }
    });
    ctx.request_repaint();
    Ok(())
}

/// Encodes `image` as a PNG through a 2D canvas and offers it as `filename`.
fn offer_png(image: &egui::ColorImage, filename: &str) -> Result<(), String> {
    let [w, h] = image.size;
    let (w, h) = (
        u32::try_from(w).map_err(|_| "picture too wide")?,
        u32::try_from(h).map_err(|_| "picture too high")?,
    );
    let document = window().and_then(|w| w.document()).ok_or("no document")?;
    let canvas: web_sys::HtmlCanvasElement = document
        .create_element("canvas")
        .map_err(|e| js_err("picture", e))?
        .dyn_into()
        .map_err(|_| "picture: not a <canvas>")?;
    canvas.set_width(w);
    canvas.set_height(h);
    let g: web_sys::CanvasRenderingContext2d = canvas
        .get_context("2d")
        .map_err(|e| js_err("picture", e))?
        .ok_or("picture: no 2D context")?
        .dyn_into()
        .map_err(|_| "picture: not a 2D context")?;
    // The frame is opaque, so egui's premultiplied RGBA is the canvas's plain RGBA.
    let data = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
        wasm_bindgen::Clamped(image.as_raw()),
        w,
        h,
    )
    .map_err(|e| js_err("picture", e))?;
    g.put_image_data(&data, 0.0, 0.0)
        .map_err(|e| js_err("picture", e))?;
    let filename = filename.to_owned();
    let on_blob =
        Closure::once_into_js(
            move |blob: JsValue| match blob.dyn_into::<web_sys::Blob>() {
                Ok(blob) => {
                    if let Err(e) = offer_blob(&blob, &filename) {
                        warn(&format!("RideLab: could not save the picture: {e}"));
                    }
                }
                Err(_) => warn("RideLab: could not save the picture: the browser made no PNG"),
            },
        );
    canvas
        .to_blob_with_type(on_blob.unchecked_ref(), "image/png")
        .map_err(|e| js_err("picture", e))
}

/// Whether the screen is a touch screen: `navigator.maxTouchPoints > 0` or a coarse pointer.
fn touch_screen() -> bool {
    let Some(w) = window() else { return false };
    w.navigator().max_touch_points() > 0
        || w.match_media("(pointer: coarse)")
            .ok()
            .flatten()
            .is_some_and(|m| m.matches())
}

/// A hidden `<input type=file>`; the chosen file's text reaches the app on the next frame.
fn open_file(shared: &SharedRc) -> Result<(), String> {
    let w = window().ok_or("no window")?;
    let document = w.document().ok_or("no document")?;
    let input: web_sys::HtmlInputElement = document
        .create_element("input")
        .map_err(|e| js_err("file picker", e))?
        .dyn_into()
        .map_err(|_| "file picker: not an <input>")?;
    input.set_type("file");
    input.set_accept(".json,.csv,application/json,text/csv");
    input.set_hidden(true);
    let body = document.body().ok_or("no <body>")?;
    body.append_child(&input)
        .map_err(|e| js_err("file picker", e))?;
    let shared = Rc::clone(shared);
    let target = input.clone();
    let on_change = Closure::once_into_js(move || {
        let file = target.files().and_then(|list| list.get(0));
        target.remove();
        let Some(file) = file else { return };
        let name = file.name();
        wasm_bindgen_futures::spawn_local(async move {
            match wasm_bindgen_futures::JsFuture::from(file.text()).await {
                Ok(text) => {
                    let mut sh = shared.borrow_mut();
                    sh.opened.push((name, text.as_string().unwrap_or_default()));
                    sh.repaint();
                }
                Err(e) => warn(&js_err(&format!("RideLab: could not read {name}"), e)),
            }
        });
    });
    input
        .add_event_listener_with_callback("change", on_change.unchecked_ref())
        .map_err(|e| js_err("file picker", e))?;
    input.click();
    Ok(())
}

// ---- widget positions for the browser tests --------------------------------------------

/// The texts and interactive widgets of one frame, in egui points.
struct Layout {
    texts: Vec<(String, egui::Rect, egui::Rect, egui::LayerId)>,
    widgets: Vec<egui::WidgetRect>,
    /// CSS pixels per egui point (the zoom factor), and the canvas's offset in the page.
    scale: f32,
    offset: (f64, f64),
}

impl Layout {
    /// Called right after `app.ui`, before egui drains the frame's shapes.
    fn capture(ctx: &egui::Context) -> Self {
        let widgets: Vec<egui::WidgetRect> = ctx.viewport(|v| {
            v.this_pass
                .widgets
                .layers()
                .flat_map(|(_, list)| list.iter().copied())
                .collect()
        });
        let mut layers: Vec<egui::LayerId> = widgets.iter().map(|w| w.layer_id).collect();
        layers.sort_by_key(|l| (l.order as u8, l.id.value()));
        layers.dedup();
        let mut texts = Vec::new();
        ctx.graphics(|g| {
            for layer in &layers {
                if let Some(list) = g.get(*layer) {
                    for cs in list.all_entries() {
                        collect_texts(&cs.shape, cs.clip_rect, *layer, &mut texts);
                    }
                }
            }
        });
        let dpr = window().map_or(1.0, |w| w.device_pixel_ratio()) as f32;
        let scale = if dpr > 0.0 {
            ctx.pixels_per_point() / dpr
        } else {
            1.0
        };
        let offset = window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id(CANVAS_ID))
            .map(|c| {
                let r = c.get_bounding_client_rect();
                (r.left(), r.top())
            })
            .unwrap_or((0.0, 0.0));
        Self {
            texts,
            widgets,
            scale,
            offset,
        }
    }

    fn css(&self, r: egui::Rect) -> JsValue {
        let s = f64::from(self.scale);
        let o = js_sys::Object::new();
        let put = |k: &str, v: f64| {
            let _ = js_sys::Reflect::set(&o, &JsValue::from_str(k), &JsValue::from_f64(v));
        };
        put("x", self.offset.0 + f64::from(r.min.x) * s);
        put("y", self.offset.1 + f64::from(r.min.y) * s);
        put("width", f64::from(r.width()) * s);
        put("height", f64::from(r.height()) * s);
        o.into()
    }

    /// The widget labelled `label`: the text that matches best (equal, then starting with,
    /// then containing it; case-insensitive; visible ones first), and the button under it
    /// (clickable, not draggable, containing the text), else on its row (same layer
    /// and clip rectangle, at most 300 points away, at most three text lines high, not the
    /// text's own widget) the interactive widget that senses drags but not clicks (a
    /// slider's rail), else the widest interactive one. `null` if no text matches.
    ///
    /// Answer: `{text, label, rect, clip, visible}` in CSS pixels of the page; `rect` is
    /// `null` if no widget was found, `visible` says whether it lies inside its clip
    /// rectangle (else scroll first).
    fn find(&self, label: &str) -> JsValue {
        let want = label.trim().to_lowercase();
        let rank = |t: &str| {
            let t = t.trim().to_lowercase();
            if t == want {
                Some(0)
            } else if t.starts_with(&want) {
                Some(1)
            } else if t.contains(&want) {
                Some(2)
            } else {
                None
            }
        };
        let best = self
            .texts
            .iter()
            .filter_map(|t| rank(&t.0).map(|r| (r, !t.2.intersects(t.1), t)))
            .min_by_key(|(r, hidden, _)| (*hidden, *r));
        let Some((_, _, (text, rect, clip, layer))) = best else {
            return JsValue::NULL;
        };
        let cy = rect.center().y;
        let row_h = rect.height().max(1.0);
        // A button (or tab, checkbox) under its own text: clickable, not draggable.
        let under = self.widgets.iter().find(|w| {
            w.layer_id == *layer
                && w.enabled
                && w.sense.senses_click()
                && !w.sense.senses_drag()
                && w.rect.contains(rect.center())
                && w.rect.height() <= 3.0 * row_h
        });
        let beside = self
            .widgets
            .iter()
            .filter(|w| {
                w.layer_id == *layer
                    && w.enabled
                    && (w.sense.senses_drag() || w.sense.senses_click())
                    && w.rect.min.y <= cy
                    && cy <= w.rect.max.y
                    && w.rect.height() <= 3.0 * row_h
                    && !w.rect.contains(rect.center())
                    && clip.intersects(w.rect)
            })
            .filter(|w| {
                let gap = if w.rect.max.x < rect.min.x {
                    rect.min.x - w.rect.max.x
                } else if w.rect.min.x > rect.max.x {
                    w.rect.min.x - rect.max.x
                } else {
                    0.0
                };
                gap <= 300.0
            })
            .max_by(|a, b| {
                let slider =
                    |w: &egui::WidgetRect| w.sense.senses_drag() && !w.sense.senses_click();
                slider(a)
                    .cmp(&slider(b))
                    .then(a.rect.width().total_cmp(&b.rect.width()))
            });
        let widget = under.or(beside);
        let o = js_sys::Object::new();
        put(&o, "text", &JsValue::from_str(text));
        put(&o, "label", &self.css(*rect));
        put(&o, "clip", &self.css(*clip));
        put(
            &o,
            "rect",
            &widget.map_or(JsValue::NULL, |w| self.css(w.rect)),
        );
        let visible = widget.is_some_and(|w| clip.contains_rect(w.rect));
        put(&o, "visible", &JsValue::from_bool(visible));
        o.into()
    }
}

fn collect_texts(
    shape: &egui::Shape,
    clip: egui::Rect,
    layer: egui::LayerId,
    out: &mut Vec<(String, egui::Rect, egui::Rect, egui::LayerId)>,
) {
    match shape {
        egui::Shape::Text(t) => {
            let rect = t.galley.rect.translate(t.pos.to_vec2());
            out.push((t.galley.text().to_owned(), rect, clip, layer));
        }
        egui::Shape::Vec(list) => {
            for s in list {
                collect_texts(s, clip, layer, out);
            }
        }
        _ => {}
    }
}

// ---- the JS handle ---------------------------------------------------------------------

fn now_ms() -> f64 {
    window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

fn error(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

/// A setting's value from JS: a number (shortest round-trip text) or a string.
fn value_text(value: &JsValue) -> Result<String, JsValue> {
    if let Some(v) = value.as_f64() {
        Ok(v.to_string())
    } else if let Some(s) = value.as_string() {
        Ok(s)
    } else {
        Err(error(
            "ridelab.set(name, value): value must be a number or a string",
        ))
    }
}

fn put(obj: &js_sys::Object, name: &str, value: &JsValue) {
    let _ = js_sys::Reflect::set(obj, &JsValue::from_str(name), value);
}

fn put_fn<F: ?Sized + wasm_bindgen::closure::WasmClosure>(
    obj: &js_sys::Object,
    name: &str,
    f: Closure<F>,
) {
    put(obj, name, f.as_ref());
    // The handle lives as long as the page.
    f.forget();
}

/// Builds `window.ridelab`.
fn install_handle(shared: &SharedRc) -> Result<(), String> {
    let w = window().ok_or("no window")?;
    let h = js_sys::Object::new();
    put(&h, "version", &JsValue::from_str(env!("CARGO_PKG_VERSION")));

    let sh = Rc::clone(shared);
    put_fn(
        &h,
        "summary",
        Closure::<dyn Fn() -> String>::new(move || sh.borrow().app.handle_summary()),
    );

    let sh = Rc::clone(shared);
    put_fn(
        &h,
        "params",
        Closure::<dyn Fn() -> String>::new(move || sh.borrow().app.handle_params()),
    );

    let sh = Rc::clone(shared);
    put_fn(
        &h,
        "settings",
        Closure::<dyn Fn() -> String>::new(move || sh.borrow().app.settings_string()),
    );

    let sh = Rc::clone(shared);
    put_fn(
        &h,
        "notices",
        Closure::<dyn Fn() -> String>::new(move || {
            serde_json::to_string(sh.borrow().app.notices()).unwrap_or_else(|_| "[]".to_owned())
        }),
    );

    let sh = Rc::clone(shared);
    put_fn(
        &h,
        "layout",
        Closure::<dyn Fn() -> String>::new(move || sh.borrow().app.layout_json()),
    );

    let sh = Rc::clone(shared);
    put_fn(
        &h,
        "tuneProgress",
        Closure::<dyn Fn() -> f64>::new(move || sh.borrow().app.tune_progress()),
    );

    let sh = Rc::clone(shared);
    put_fn(
        &h,
        "lastRunMs",
        Closure::<dyn Fn() -> f64>::new(move || sh.borrow().app.last_run_ms()),
    );

    let sh = Rc::clone(shared);
    put_fn(
        &h,
        "set",
        Closure::<dyn Fn(JsValue, JsValue) -> Result<(), JsValue>>::new(
            move |name: JsValue, value: JsValue| {
                let name = name
                    .as_string()
                    .ok_or_else(|| error("ridelab.set(name, value): name must be a string"))?;
                let value = value_text(&value)?;
                let (result, requests) = {
                    let mut s = sh.borrow_mut();
                    let result = s.app.handle_set(&name, &value);
                    s.repaint();
                    (result, s.app.take_outbox())
                };
                // Saved now, not at the next frame: a reload right after set() keeps it.
                perform(&sh, requests);
                result.map_err(|e| error(&e))
            },
        ),
    );

    let sh = Rc::clone(shared);
    put_fn(
        &h,
        "study",
        Closure::<dyn Fn(JsValue) -> Result<String, JsValue>>::new(move |dt: JsValue| {
            let dt = if dt.is_undefined() || dt.is_null() {
                None
            } else if let Some(v) = dt.as_f64() {
                Some(v)
            } else if let Some(s) = dt.as_string() {
                if s.trim().eq_ignore_ascii_case("auto") {
                    None
                } else {
                    Some(
                        s.trim()
                            .parse::<f64>()
                            .map_err(|_| error(&format!("dt: '{s}' is not a number")))?,
                    )
                }
            } else {
                return Err(error(
                    "ridelab.study(dt): dt must be a number, \"auto\" or undefined",
                ));
            };
            sh.borrow().app.handle_study(dt).map_err(|e| error(&e))
        }),
    );

    let sh = Rc::clone(shared);
    put_fn(
        &h,
        "widgetRect",
        Closure::<dyn Fn(String) -> js_sys::Promise>::new(move |label: String| {
            let sh = Rc::clone(&sh);
            js_sys::Promise::new(&mut move |resolve, _reject| {
                let mut s = sh.borrow_mut();
                s.rect_requests.push(RectRequest {
                    label: label.clone(),
                    resolve,
                });
                s.repaint();
            })
        }),
    );

    js_sys::Reflect::set(&w, &JsValue::from_str("ridelab"), &h)
        .map_err(|e| js_err("could not set window.ridelab", e))?;
    Ok(())
}

/// A link pasted into the address bar of the open page (`hashchange`) is applied like a deep link.
fn listen_for_hash(shared: &SharedRc) -> Result<(), String> {
    let w = window().ok_or("no window")?;
    let sh = Rc::clone(shared);
    let on_hash = Closure::<dyn Fn()>::new(move || {
        let hash = window()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        let requests = {
            let mut s = sh.borrow_mut();
            s.app.apply_hash(&hash);
            s.repaint();
            s.app.take_outbox()
        };
        perform(&sh, requests);
    });
    w.add_event_listener_with_callback("hashchange", on_hash.as_ref().unchecked_ref())
        .map_err(|e| js_err("hashchange", e))?;
    on_hash.forget();
    Ok(())
}

// ---- start-up and the panic box ----------------------------------------------------------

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
        let text =
            format!("RideLab stopped with an error. Reload the page to start again.\n\n{message}");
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

/// Entry point, run by Trunk's loader as soon as the wasm module is instantiated.
#[wasm_bindgen(start)]
pub fn start() {
    install_panic_hook();
    wasm_bindgen_futures::spawn_local(async {
        if let Err(message) = run().await {
            show_error(&message);
        }
    });
}

/// The app from localStorage, with the URL hash on top (a deep link wins).
fn restore_app() -> RideLabApp {
    let saved = local_storage().and_then(|s| s.get_item(STORAGE_KEY).ok().flatten());
    let mut app = RideLabApp::from_settings(saved.as_deref());
    app.set_clock(now_ms);
    app.set_touch_screen(touch_screen());
    let hash = window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default();
    app.apply_hash(&hash);
    app
}

/// Start eframe on the canvas; on success, remove the loading message and set `window.ridelab`.
async fn run() -> Result<(), String> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no window.document")?;
    let canvas = document
        .get_element_by_id(CANVAS_ID)
        .ok_or_else(|| format!("no element #{CANVAS_ID} in the page"))?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .map_err(|_| format!("#{CANVAS_ID} is not a <canvas>"))?;
    let shared: SharedRc = Rc::new(RefCell::new(Shared {
        app: restore_app(),
        ctx: None,
        opened: Vec::new(),
        rect_requests: Vec::new(),
    }));
    let for_app = Rc::clone(&shared);
    // `WebRunner::new` installs eframe's own panic hook, which chains to ours above.
    eframe::WebRunner::new()
        .start(
            canvas,
            eframe::WebOptions::default(),
            Box::new(move |cc| {
                for_app.borrow_mut().ctx = Some(cc.egui_ctx.clone());
                Ok(Box::new(WebApp { shared: for_app }))
            }),
        )
        .await
        .map_err(|err| format!("could not start the app: {err:?}"))?;
    install_handle(&shared)?;
    listen_for_hash(&shared)?;
    if let Some(loading) = document.get_element_by_id(LOADING_ID) {
        loading.remove();
    }
    Ok(())
}

/// Deliberately panic. Used by the browser smoke test (`window.wasmBindings.ridelab_test_panic()`)
/// to check that a panic message reaches the page's error box.
#[wasm_bindgen]
pub fn ridelab_test_panic() {
    panic!("ridelab_test_panic: deliberate panic to test the error box");
}
