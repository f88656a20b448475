//! The platform side of the app's [`PlatformRequest`] outbox: localStorage, the URL hash
//! (`history.replaceState` out, `hashchange` in), the clipboard, downloads, the file pickers and
//! the reading of files dropped on the canvas.

use std::rc::Rc;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use super::{OpenAs, SharedRc};
use crate::app::PlatformRequest;

/// localStorage key of the settings string.
pub const STORAGE_KEY: &str = "ridelab.settings";

/// Accepted by "Open parameters…" / "Open road CSV…": parameter files, road profiles and
/// records (routed by content).
const OPEN_ACCEPT: &str = ".json,.csv,application/json,text/csv";

/// Accepted by "Open record…": CSV (phyphox, Sensor Logger, Physics Toolbox) and text exports.
const RECORD_ACCEPT: &str = ".csv,.txt,text/csv,text/plain";

/// Milliseconds after a download starts before its object URL is revoked.
const REVOKE_AFTER_MS: i32 = 10_000;

pub(super) fn window() -> Option<web_sys::Window> {
    web_sys::window()
}

fn local_storage() -> Option<web_sys::Storage> {
    window().and_then(|w| w.local_storage().ok().flatten())
}

pub(super) fn warn(message: &str) {
    web_sys::console::warn_1(&JsValue::from_str(message));
}

/// `context: message` of a JS exception (an `Error`'s message, a thrown string, or its debug form).
pub(super) fn js_err(context: &str, e: JsValue) -> String {
    let text = e
        .dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| e.as_string())
        .unwrap_or_else(|| format!("{e:?}"));
    format!("{context}: {text}")
}

/// `performance.now()` in milliseconds (0 without a `performance` object).
pub(super) fn now_ms() -> f64 {
    window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// The settings string saved in localStorage, if any.
pub(super) fn saved_settings() -> Option<String> {
    local_storage().and_then(|s| s.get_item(STORAGE_KEY).ok().flatten())
}

/// The page's URL hash (`#…`, or `""`).
pub(super) fn current_hash() -> String {
    window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default()
}

/// The page address without the hash (origin + path + query).
pub(super) fn page_address() -> String {
    let Some(loc) = window().map(|w| w.location()) else {
        return String::new();
    };
    let origin = loc.origin().unwrap_or_default();
    let path = loc.pathname().unwrap_or_default();
    let search = loc.search().unwrap_or_default();
    format!("{origin}{path}{search}")
}

/// Carries out the app's requests, in order; a failure is a console warning.
pub(super) fn perform(shared: &SharedRc, requests: Vec<PlatformRequest>) {
    for req in requests {
        if let Err(e) = perform_one(shared, req) {
            warn(&format!("RideLab: {e}"));
        }
    }
}

fn perform_one(shared: &SharedRc, req: PlatformRequest) -> Result<(), String> {
    match req {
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
        PlatformRequest::OpenFile => open_file(shared, OPEN_ACCEPT, OpenAs::Content),
        PlatformRequest::OpenRecord => open_file(shared, RECORD_ACCEPT, OpenAs::Record),
        PlatformRequest::OpenSeatRecord => open_file(shared, RECORD_ACCEPT, OpenAs::SeatRecord),
        PlatformRequest::SavePicture { filename } => save_picture(shared, filename),
        PlatformRequest::Announce(text) => {
            super::a11y::announce(&text);
            Ok(())
        }
        PlatformRequest::LoadLanguage { code, url } => {
            load_language(shared, code, url);
            Ok(())
        }
    }
}

/// Fetches a language table (the service worker keeps it for offline use) and hands its text,
/// or why it failed, to the app.
fn load_language(shared: &SharedRc, code: String, url: String) {
    let shared = Rc::clone(shared);
    wasm_bindgen_futures::spawn_local(async move {
        let text = fetch_text(&url).await;
        let mut s = shared.borrow_mut();
        s.app
            .language_loaded(&code, text.as_deref().map_err(Clone::clone));
        s.repaint();
    });
}

/// The text at `url` (relative to the page), or why not.
async fn fetch_text(url: &str) -> Result<String, String> {
    let w = window().ok_or("no window")?;
    let response = wasm_bindgen_futures::JsFuture::from(w.fetch_with_str(url))
        .await
        .map_err(|e| js_err(url, e))?;
    let response: web_sys::Response = response
        .dyn_into()
        .map_err(|_| format!("{url}: no response"))?;
    if !response.ok() {
        return Err(format!("{url}: HTTP {}", response.status()));
    }
    let text = response.text().map_err(|e| js_err(url, e))?;
    let text = wasm_bindgen_futures::JsFuture::from(text)
        .await
        .map_err(|e| js_err(url, e))?;
    text.as_string().ok_or_else(|| format!("{url}: not text"))
}

/// The browser's language (`navigator.language`, e.g. `de-AT`), or `""`.
pub(super) fn browser_language() -> String {
    window()
        .and_then(|w| w.navigator().language())
        .unwrap_or_default()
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
    if loc.hash().unwrap_or_default() == hash {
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

/// A new hidden element of type `T` (`tag`), appended to `<body>`.
fn hidden_element<T: JsCast>(tag: &str, context: &str) -> Result<T, String> {
    let document = window().and_then(|w| w.document()).ok_or("no document")?;
    let element = document
        .create_element(tag)
        .map_err(|e| js_err(context, e))?;
    element
        .set_attribute("hidden", "")
        .map_err(|e| js_err(context, e))?;
    document
        .body()
        .ok_or("no <body>")?
        .append_child(&element)
        .map_err(|e| js_err(context, e))?;
    element
        .dyn_into()
        .map_err(|_| format!("{context}: not a <{tag}>"))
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
    let url = web_sys::Url::create_object_url_with_blob(blob)
        .map_err(|e| js_err("could not make the file", e))?;
    let a: web_sys::HtmlAnchorElement = hidden_element("a", "download")?;
    a.set_href(&url);
    a.set_download(filename);
    a.click();
    a.remove();
    // Revoke a little later: the download has started by then.
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    let _ = w.set_timeout_with_callback_and_timeout_and_arguments_0(
        revoke.unchecked_ref(),
        REVOKE_AFTER_MS,
    );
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
pub(super) fn touch_screen() -> bool {
    let Some(w) = window() else { return false };
    w.navigator().max_touch_points() > 0
        || w.match_media("(pointer: coarse)")
            .ok()
            .flatten()
            .is_some_and(|m| m.matches())
}

/// Whether the user asked for less motion (`prefers-reduced-motion: reduce`).
pub(super) fn reduced_motion() -> bool {
    window()
        .and_then(|w| {
            w.match_media("(prefers-reduced-motion: reduce)")
                .ok()
                .flatten()
        })
        .is_some_and(|m| m.matches())
}

/// Sizes the canvas's drawing buffer to its CSS box × `devicePixelRatio` when the two
/// disagree by more than a pixel; returns whether it did. Chromium's device emulation (DevTools'
/// device mode, the headless phone tests) reports `devicePixelContentBoxSize` in CSS px,
/// ignoring the emulated ratio, so eframe would give a 390 px phone at ratio 3 a 390-pixel
/// buffer and egui would lay it out as 130 points, three times too large. A no-op where the
/// browser reports the device pixels.
pub(super) fn fit_canvas_buffer(canvas_id: &str) -> bool {
    let Some(w) = window() else { return false };
    let Some(canvas) = w
        .document()
        .and_then(|d| d.get_element_by_id(canvas_id))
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

/// A hidden `<input type=file>` (`accept`: its filter); the chosen file's text reaches the
/// app on the next frame, to be read `how`.
fn open_file(shared: &SharedRc, accept: &str, how: OpenAs) -> Result<(), String> {
    let input: web_sys::HtmlInputElement = hidden_element("input", "file picker")?;
    input.set_type("file");
    input.set_accept(accept);
    let shared = Rc::clone(shared);
    let target = input.clone();
    let on_change = Closure::once_into_js(move || {
        let file = target.files().and_then(|list| list.get(0));
        target.remove();
        if let Some(file) = file {
            wasm_bindgen_futures::spawn_local(read_file(shared, file, how));
        }
    });
    input
        .add_event_listener_with_callback("change", on_change.unchecked_ref())
        .map_err(|e| js_err("file picker", e))?;
    input.click();
    Ok(())
}

/// Reads a picked file's text and queues it for the app.
async fn read_file(shared: SharedRc, file: web_sys::File, how: OpenAs) {
    let name = file.name();
    match wasm_bindgen_futures::JsFuture::from(file.text()).await {
        Ok(text) => queue(&shared, name, text.as_string().unwrap_or_default(), how),
        Err(e) => warn(&js_err(&format!("RideLab: could not read {name}"), e)),
    }
}

/// Hands a file's text to the app on the next frame.
fn queue(shared: &SharedRc, name: String, text: String, how: OpenAs) {
    let mut sh = shared.borrow_mut();
    sh.opened.push((name, text, how));
    sh.repaint();
}

/// Reads a file dropped on the canvas (eframe's `drop` listener filled
/// `RawInput::dropped_files`) and queues it for the app, routed by content. Text is decoded
/// as UTF-8, invalid bytes replaced (as `File.text()` does for a picked file), so a binary
/// file is refused by the readers with the line and the column.
pub(super) fn read_dropped(shared: &SharedRc, file: egui::DroppedFileHandle) {
    let shared = Rc::clone(shared);
    wasm_bindgen_futures::spawn_local(async move {
        let name = file.path().display().to_string();
        match file.bytes_async().await {
            Ok(bytes) => {
                let text = String::from_utf8_lossy(&bytes).into_owned();
                queue(&shared, name, text, OpenAs::Content);
            }
            Err(e) => warn(&format!("RideLab: could not read the dropped {name}: {e}")),
        }
    });
}

/// A link pasted into the address bar of the open page (`hashchange`) is applied like a deep link.
pub(super) fn listen_for_hash(shared: &SharedRc) -> Result<(), String> {
    let w = window().ok_or("no window")?;
    let sh = Rc::clone(shared);
    let on_hash = Closure::<dyn Fn()>::new(move || {
        let requests = {
            let mut s = sh.borrow_mut();
            s.app.apply_hash(&current_hash());
            s.repaint();
            s.app.take_outbox()
        };
        perform(&sh, requests);
    });
    w.add_event_listener_with_callback("hashchange", on_hash.as_ref().unchecked_ref())
        .map_err(|e| js_err("hashchange", e))?;
    // The listener lives as long as the page.
    on_hash.forget();
    Ok(())
}
