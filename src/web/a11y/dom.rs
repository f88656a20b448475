//! The page side of the mirror: the listeners on the mirror's container that turn a screen
//! reader's or the keyboard's actions on a node into AccessKit action requests for egui, and
//! egui's focus followed into the DOM (a control's element, or eframe's text agent for a text
//! field).
//!
//! | on the node | to egui |
//! |---|---|
//! | `click` (mouse, Enter/Space on a `<button>`, a screen reader's activation) | `Action::Click` (a text field: `Action::Focus`) |
//! | `focusin` (Tab, a screen reader moving to it) | `Action::Focus` |
//! | ←/↓, →/↑ on a slider or number | `Action::Decrement`, `Action::Increment` |
//! | PageDown / PageUp, Home / End | `Action::SetValue` a tenth of the range down / up, the minimum / maximum |
//! | Escape, `?`, `T` | the key itself (closes sheets and dialogs, opens the shortcuts, the data table) |

use std::cell::Cell;

use egui::accesskit::{Action, ActionData, ActionRequest, NodeId, Role, TreeId};
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;
use web_sys::{Element, HtmlElement, KeyboardEvent};

use super::mirror::FocusMove;
use super::with_state;

thread_local! {
    /// Set while the mirror itself moves the DOM focus (its `focusin` is not a user's action).
    static PROGRAMMATIC: Cell<bool> = const { Cell::new(false) };
    /// The last input was a key (not a pointer): egui's focus is then followed into the DOM.
    static KEYBOARD: Cell<bool> = const { Cell::new(false) };
}

/// `performance.now()` (ms), 0 without it.
pub fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// Installs the listeners: on the container (`click`, `focusin`, `keydown`), on the window
/// (was the last input a key or a pointer), on the canvas (a click on it takes the keyboard
/// back from the mirror).
pub fn listen(container: &HtmlElement, canvas: &HtmlElement) -> Result<(), String> {
    let err = |e: JsValue| format!("a11y listener: {e:?}");
    let on_click = Closure::<dyn FnMut(web_sys::Event)>::new(|e: web_sys::Event| {
        if let Some((id, role)) = target(&e) {
            let action = if is_text(role) {
                Action::Focus
            } else {
                Action::Click
            };
            push_action(id, action, None);
        }
    });
    container
        .add_event_listener_with_callback("click", on_click.as_ref().unchecked_ref())
        .map_err(err)?;
    on_click.forget();

    let on_focus = Closure::<dyn FnMut(web_sys::Event)>::new(|e: web_sys::Event| {
        if PROGRAMMATIC.with(Cell::get) {
            return;
        }
        if let Some((id, _)) = target(&e) {
            push_action(id, Action::Focus, None);
        }
    });
    container
        .add_event_listener_with_callback("focusin", on_focus.as_ref().unchecked_ref())
        .map_err(err)?;
    on_focus.forget();

    let on_key = Closure::<dyn FnMut(KeyboardEvent)>::new(|e: KeyboardEvent| {
        if let Some((id, role)) = target(&e) {
            key_on_node(&e, id, role);
        }
    });
    container
        .add_event_listener_with_callback("keydown", on_key.as_ref().unchecked_ref())
        .map_err(err)?;
    on_key.forget();

    let window = web_sys::window().ok_or("no window")?;
    let options = web_sys::AddEventListenerOptions::new();
    options.set_capture(true);
    let on_any_key = Closure::<dyn FnMut(web_sys::Event)>::new(|_e: web_sys::Event| {
        KEYBOARD.with(|k| k.set(true));
    });
    window
        .add_event_listener_with_callback_and_add_event_listener_options(
            "keydown",
            on_any_key.as_ref().unchecked_ref(),
            &options,
        )
        .map_err(err)?;
    on_any_key.forget();
    let canvas = canvas.clone();
    let container_c = container.clone();
    let on_pointer = Closure::<dyn FnMut(web_sys::Event)>::new(move |_e: web_sys::Event| {
        KEYBOARD.with(|k| k.set(false));
        let in_mirror = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.active_element())
            .is_some_and(|a| container_c.contains(Some(&a)));
        if in_mirror {
            focus_quietly(&canvas);
        }
    });
    window
        .add_event_listener_with_callback_and_add_event_listener_options(
            "pointerdown",
            on_pointer.as_ref().unchecked_ref(),
            &options,
        )
        .map_err(err)?;
    on_pointer.forget();
    Ok(())
}

/// The node (id, role) of the mirror element an event reached.
fn target(e: &web_sys::Event) -> Option<(u64, Role)> {
    let el: Element = e.target()?.dyn_into().ok()?;
    let el = el.closest("[data-ak]").ok()??;
    let id: u64 = el.get_attribute("data-ak")?.parse().ok()?;
    let role = with_state(|s| s.mirror.node(id).map(|n| n.role())).flatten()?;
    Some((id, role))
}

/// A text field's role.
fn is_text(role: Role) -> bool {
    matches!(
        role,
        Role::TextInput | Role::MultilineTextInput | Role::SearchInput | Role::NumberInput
    )
}

/// A key pressed on the element of node `id`.
fn key_on_node(e: &KeyboardEvent, id: u64, role: Role) {
    let key = e.key();
    if matches!(role, Role::Slider | Role::SpinButton) {
        let (value, min, max) = with_state(|s| {
            s.mirror.node(id).map(|n| {
                (
                    n.numeric_value(),
                    n.min_numeric_value(),
                    n.max_numeric_value(),
                )
            })
        })
        .flatten()
        .unwrap_or((None, None, None));
        let tenth = match (min, max) {
            (Some(lo), Some(hi)) => Some((hi - lo) / 10.0),
            _ => None,
        };
        let request = match key.as_str() {
            "ArrowRight" | "ArrowUp" => Some((Action::Increment, None)),
            "ArrowLeft" | "ArrowDown" => Some((Action::Decrement, None)),
            "PageUp" => value.zip(tenth).map(|(v, t)| {
                let to = max.map_or(v + t, |hi| (v + t).min(hi));
                (Action::SetValue, Some(to))
            }),
            "PageDown" => value.zip(tenth).map(|(v, t)| {
                let to = min.map_or(v - t, |lo| (v - t).max(lo));
                (Action::SetValue, Some(to))
            }),
            "Home" => min.map(|lo| (Action::SetValue, Some(lo))),
            "End" => max.map(|hi| (Action::SetValue, Some(hi))),
            _ => None,
        };
        if let Some((action, to)) = request {
            e.prevent_default();
            push_action(id, action, to.map(ActionData::NumericValue));
            return;
        }
    }
    if is_text(role) && key == "Enter" {
        e.prevent_default();
        push_action(id, Action::Focus, None);
        return;
    }
    // The seat-tuning map: the arrows (and Home, End) choose its cell in egui.
    let keyboard_map = with_state(|s| {
        s.mirror
            .node(id)
            .map(|n| n.class_name() == Some(crate::app::extras::heatmap::KEYBOARD_MAP_CLASS))
    })
    .flatten()
    .unwrap_or(false);
    if keyboard_map {
        let arrow = match key.as_str() {
            "ArrowLeft" => Some(egui::Key::ArrowLeft),
            "ArrowRight" => Some(egui::Key::ArrowRight),
            "ArrowUp" => Some(egui::Key::ArrowUp),
            "ArrowDown" => Some(egui::Key::ArrowDown),
            "Home" => Some(egui::Key::Home),
            "End" => Some(egui::Key::End),
            _ => None,
        };
        if let Some(k) = arrow {
            e.prevent_default();
            forward_key(k, None);
            return;
        }
    }
    let forwarded = match key.as_str() {
        "Escape" => Some((egui::Key::Escape, None)),
        "?" => Some((egui::Key::Questionmark, Some("?"))),
        "t" | "T" if !e.ctrl_key() && !e.alt_key() && !e.meta_key() => {
            Some((egui::Key::T, Some("t")))
        }
        _ => None,
    };
    if let Some((k, text)) = forwarded {
        e.prevent_default();
        forward_key(k, text);
    }
}

/// Queues an action request for node `id` and asks egui for a frame.
fn push_action(id: u64, action: Action, data: Option<ActionData>) {
    push(egui::Event::AccessKitActionRequest(ActionRequest {
        action,
        target_tree: TreeId::ROOT,
        target_node: NodeId(id),
        data,
    }));
}

/// Queues a key press and release (and its text) for egui.
fn forward_key(key: egui::Key, text: Option<&str>) {
    for pressed in [true, false] {
        push(egui::Event::Key {
            key,
            physical_key: None,
            pressed,
            repeat: false,
            modifiers: egui::Modifiers::NONE,
        });
        if pressed && let Some(t) = text {
            push(egui::Event::Text(t.to_owned()));
        }
    }
}

/// Queues an event for the next frame's input.
fn push(event: egui::Event) {
    with_state(|s| {
        s.events.push(event);
        s.ctx.request_repaint();
    });
}

/// Focus `el` without scrolling, without reporting it back to egui.
fn focus_quietly(el: &HtmlElement) {
    PROGRAMMATIC.with(|p| p.set(true));
    let options = web_sys::FocusOptions::new();
    options.set_prevent_scroll(true);
    let _ = el.focus_with_options(&options);
    PROGRAMMATIC.with(|p| p.set(false));
}

/// Follows egui's focus into the DOM when the user works with the keyboard or is already in
/// the mirror (a pointer user keeps the keyboard on the canvas).
pub fn follow_focus(focus: FocusMove) {
    if focus == FocusMove::None {
        return;
    }
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let Some((el, agent, label)) = with_state(|s| {
        let el = match &focus {
            FocusMove::Control(id) => s.mirror.element(*id).cloned(),
            _ => None,
        };
        let in_mirror = document
            .active_element()
            .is_some_and(|a| s.mirror.container().contains(Some(&a)));
        let follow = in_mirror || KEYBOARD.with(Cell::get);
        (
            el.filter(|_| follow),
            follow.then(|| s.text_agent.clone()).flatten(),
            s.text_agent.clone(),
        )
    }) else {
        return;
    };
    match focus {
        FocusMove::Control(_) => {
            if let Some(el) = el {
                focus_quietly(&el);
            }
        }
        FocusMove::Text(name) => {
            if let Some(input) = label {
                let _ = input.set_attribute("aria-label", &name);
            }
            if let Some(input) = agent {
                focus_quietly(&input);
            }
        }
        FocusMove::None | FocusMove::Nothing => {}
    }
}
