//! Accessibility of the page: a DOM mirror of egui's AccessKit tree (eframe 0.37's web
//! backend builds the tree and drops it), the live region and the label of eframe's text
//! agent.
//!
//! | module | what |
//! |--------|------|
//! | `plugin` | the [`egui::Plugin`]: each frame's `accesskit_update` to the mirror, the DOM's actions back into egui's input |
//! | `mirror` | the DOM tree under `#ridelab_a11y`, one element per AccessKit node, updated in place |
//! | `aria` | one node's element: tag, ARIA role and attributes, text |
//! | `dom` | listeners on the mirror (click, focus, slider keys → AccessKit actions), egui's focus → DOM focus |
//! | `live` | `#ridelab_status`, the polite live region the app's announcements go to |
//! | `stats` | the mirror's cost per frame (`window.wasmBindings.ridelab_a11y_stats`) |
//!
//! egui's own AccessKit output is the only source: every widget egui names is mirrored
//! with its role, name, value and state, and nothing else is.

mod aria;
mod dom;
mod live;
mod mirror;
mod plugin;
mod stats;

use std::cell::RefCell;

use wasm_bindgen::JsCast as _;
use web_sys::HtmlElement;

pub use live::announce;

/// Id of the mirror's container in `web/index.html`.
const CONTAINER_ID: &str = "ridelab_a11y";

/// The mirror's state, on the page's one thread.
struct State {
    mirror: mirror::Mirror,
    /// Events for egui's next input (action requests, forwarded keys).
    events: Vec<egui::Event>,
    /// egui's context (to ask for a frame when an action arrives).
    ctx: egui::Context,
    /// eframe's hidden text agent `<input>`, which takes the keyboard in a text field.
    text_agent: Option<HtmlElement>,
    /// The language its label was last said in.
    text_agent_lang: Option<crate::app::i18n::Lang>,
    /// When the mirror last applied a tree (`performance.now()`, ms).
    applied_at: f64,
    /// An action from the DOM went into this frame's input: its result is applied at once.
    acted: bool,
    /// The next frame builds and applies a tree whatever the interval (egui's focus moved on
    /// a frame without one).
    want_tree: bool,
    /// Whether egui builds its AccessKit tree in this frame (`plugin`: only when it will be
    /// applied).
    building: bool,
    /// egui's focus (an `Id`'s value) when the mirror last applied a tree.
    egui_focus: Option<u64>,
}

thread_local! {
    static STATE: RefCell<Option<State>> = const { RefCell::new(None) };
}

/// Runs `f` on the state, if installed and not in use (an event fired while the mirror
/// applies an update is dropped rather than colliding with it).
fn with_state<R>(f: impl FnOnce(&mut State) -> R) -> Option<R> {
    STATE.with(|s| s.try_borrow_mut().ok()?.as_mut().map(f))
}

/// Turns on egui's AccessKit output, installs the mirror plugin and its listeners, and names
/// eframe's text agent. Call once, after eframe started on `canvas`.
pub fn install(ctx: &egui::Context, canvas: &HtmlElement) -> Result<(), String> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no window.document")?;
    let container: HtmlElement = document
        .get_element_by_id(CONTAINER_ID)
        .ok_or_else(|| format!("no element #{CONTAINER_ID} in the page"))?
        .dyn_into()
        .map_err(|_| format!("#{CONTAINER_ID} is not an HTML element"))?;
    let text_agent = text_agent(&document, &container);
    // The canvas is a picture of what the mirror says: out of the Tab order and hidden from
    // screen readers (a click still focuses it, for egui's own keyboard handling).
    canvas.set_tab_index(-1);
    canvas
        .set_attribute("aria-hidden", "true")
        .map_err(|e| format!("canvas: {e:?}"))?;
    dom::listen(&container, canvas)?;
    STATE.with(|s| {
        *s.borrow_mut() = Some(State {
            mirror: mirror::Mirror::new(document, container),
            events: Vec::new(),
            ctx: ctx.clone(),
            text_agent,
            text_agent_lang: None,
            applied_at: f64::NEG_INFINITY,
            acted: false,
            want_tree: true,
            building: true,
            egui_focus: None,
        });
    });
    ctx.enable_accesskit();
    ctx.add_plugin(plugin::MirrorPlugin);
    ctx.request_repaint();
    Ok(())
}

impl State {
    /// Names eframe's text agent ("Text entry") in the page's language, again after the
    /// language changed.
    fn name_text_agent(&mut self) {
        let lang = crate::app::i18n::current();
        if self.text_agent_lang == Some(lang) {
            return;
        }
        if let Some(input) = &self.text_agent {
            // A failure leaves the previous label; the next frame tries again.
            if input
                .set_attribute("aria-label", crate::app::i18n::tr("Text entry"))
                .is_ok()
            {
                self.text_agent_lang = Some(lang);
            }
        }
    }
}

/// eframe's text agent: the page's one `<input>` outside the mirror.
fn text_agent(document: &web_sys::Document, container: &HtmlElement) -> Option<HtmlElement> {
    let inputs = document.get_elements_by_tag_name("input");
    (0..inputs.length())
        .filter_map(|i| inputs.item(i))
        .find(|el| !container.contains(Some(el)))
        .and_then(|el| el.dyn_into().ok())
}
