//! Embedding in another page (an `<iframe>`): when `window.parent !== window` the page posts
//! to its parent (targetOrigin `"*"`) `{type: "ridelab:ready", version}` once at start,
//! `{type: "ridelab:run", summary}` after each new run (`summary` the object of
//! `JSON.parse(window.ridelab.summary())`), and `{type: "ridelab:error", message}` when a
//! message is refused; it accepts `{type: "ridelab:set", name, value}` from its parent only
//! (`event.source === window.parent`), checked exactly as `window.ridelab.set(name, value)`.
//! Messages whose `type` does not start with `ridelab:` are ignored (they are someone else's).

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use super::{SharedRc, platform};

thread_local! {
    /// The parent window, when the page is embedded.
    static PARENT: RefCell<Option<web_sys::Window>> = const { RefCell::new(None) };
    /// The id of the last run posted.
    static POSTED: Cell<Option<u64>> = const { Cell::new(None) };
}

fn parent() -> Option<web_sys::Window> {
    PARENT.with(|p| p.borrow().clone())
}

/// `{type, …fields}` as a JS object.
fn message(kind: &str, fields: &[(&str, JsValue)]) -> JsValue {
    let obj = js_sys::Object::new();
    let _ = js_sys::Reflect::set(&obj, &"type".into(), &kind.into());
    for (name, value) in fields {
        let _ = js_sys::Reflect::set(&obj, &(*name).into(), value);
    }
    obj.into()
}

fn post(message: &JsValue) {
    if let Some(parent) = parent()
        && let Err(e) = parent.post_message(message, "*")
    {
        platform::warn(&platform::js_err(
            "RideLab: postMessage to the parent page",
            e,
        ));
    }
}

fn post_error(text: &str) {
    post(&message("ridelab:error", &[("message", text.into())]));
}

/// When the page is embedded: posts `ridelab:ready` and the first run, and listens for the
/// parent's messages. Nothing otherwise.
pub(super) fn install(shared: &SharedRc) -> Result<(), String> {
    let w = platform::window().ok_or("no window")?;
    let Some(parent) = w
        .parent()
        .map_err(|e| platform::js_err("window.parent", e))?
    else {
        return Ok(());
    };
    if js_sys::Object::is(&parent, &w) {
        return Ok(());
    }
    PARENT.with(|p| *p.borrow_mut() = Some(parent));
    post(&message(
        "ridelab:ready",
        &[("version", env!("CARGO_PKG_VERSION").into())],
    ));
    after_frame(shared);
    let sh = Rc::clone(shared);
    let listener =
        Closure::<dyn Fn(web_sys::MessageEvent)>::new(move |ev: web_sys::MessageEvent| {
            on_message(&sh, &ev);
        });
    w.add_event_listener_with_callback("message", listener.as_ref().unchecked_ref())
        .map_err(|e| platform::js_err("message listener", e))?;
    // The listener lives as long as the page.
    listener.forget();
    Ok(())
}

/// Posts `ridelab:run` if the run shown is not the one posted last (after each frame and
/// after a `ridelab:set`).
pub(super) fn after_frame(shared: &SharedRc) {
    if parent().is_none() {
        return;
    }
    let (id, text) = {
        let s = shared.borrow();
        (s.app.run_id(), s.app.handle_summary())
    };
    if id.is_none() || id == POSTED.get() {
        return;
    }
    POSTED.set(id);
    match js_sys::JSON::parse(&text) {
        Ok(summary) => post(&message("ridelab:run", &[("summary", summary)])),
        Err(e) => post_error(&platform::js_err("summary", e)),
    }
}

/// A message event: the parent's `ridelab:*` messages are answered, the rest ignored.
fn on_message(shared: &SharedRc, ev: &web_sys::MessageEvent) {
    let Some(parent) = parent() else {
        return;
    };
    if !ev.source().is_some_and(|s| js_sys::Object::is(&s, &parent)) {
        return;
    }
    let data = ev.data();
    let kind = if data.is_object() {
        js_sys::Reflect::get(&data, &"type".into())
            .ok()
            .and_then(|t| t.as_string())
    } else {
        None
    };
    let Some(kind) = kind.filter(|t| t.starts_with("ridelab:")) else {
        return;
    };
    let result = match kind.as_str() {
        "ridelab:set" => set(shared, &data),
        other => Err(format!(
            "{other}: unknown message type (RideLab accepts ridelab:set)"
        )),
    };
    if let Err(text) = result {
        post_error(&text);
    }
    after_frame(shared);
}

/// `{type: "ridelab:set", name, value}`: exactly `window.ridelab.set(name, value)`.
fn set(shared: &SharedRc, data: &JsValue) -> Result<(), String> {
    let field = |name: &str| js_sys::Reflect::get(data, &name.into()).unwrap_or(JsValue::UNDEFINED);
    let name = field("name")
        .as_string()
        .ok_or("ridelab:set: name must be a string (a setting's name, e.g. \"k_seat\")")?;
    let value = super::handle::value_text(&field("value"))
        .ok_or("ridelab:set: value must be a number or a string")?;
    let (result, requests) = {
        let mut s = shared.borrow_mut();
        let result = s.app.handle_set(&name, &value);
        s.repaint();
        (result, s.app.take_outbox())
    };
    // Saved now, as the handle's set does.
    platform::perform(shared, requests);
    result
}
