//! The widget locator of the browser tests, `window.ridelab.widgetRect(text)`: where a widget
//! labelled `text` is on the page, read from the next frame's shapes and widget rectangles.
//! Only in the test build (cargo feature `test-locator`); the published bundle has none of it.

use std::rc::Rc;

use wasm_bindgen::prelude::*;

use super::handle::RideLab;
use super::{CANVAS_ID, SharedRc, platform};

/// Widgets beside a label are looked for at most this far from it (egui points).
const MAX_GAP: f32 = 300.0;
/// A widget is on the label's row if it is at most this many label heights tall.
const MAX_ROWS: f32 = 3.0;

#[wasm_bindgen(js_class = RideLab)]
impl RideLab {
    /// Promise of `{text, label, rect, clip, visible}` (CSS pixels of the page) for the widget
    /// labelled `text`, from the next frame's layout, or of `null` if no text matches.
    #[wasm_bindgen(js_name = widgetRect, unchecked_return_type = "Promise<WidgetRect | null>")]
    pub fn widget_rect(&self, text: String) -> js_sys::Promise {
        let sh = Rc::clone(&self.shared);
        js_sys::Promise::new(&mut move |resolve, _reject| {
            let mut s = sh.borrow_mut();
            s.locator.0.push(Request {
                label: text.clone(),
                resolve,
            });
            s.repaint();
        })
    }
}

#[wasm_bindgen(typescript_custom_section)]
const WIDGET_RECT_TS: &str = r#"
/** A rectangle in CSS pixels of the page. */
export interface CssRect { x: number; y: number; width: number; height: number; }
/** `widgetRect(text)`'s answer: the matched text, its rectangle, the widget's (or null), the clip rectangle, and whether the widget lies inside it. */
export interface WidgetRect { text: string; label: CssRect; rect: CssRect | null; clip: CssRect; visible: boolean; }
"#;

/// A `widgetRect` request waiting for the next frame: the label and the Promise's resolve.
struct Request {
    label: String,
    resolve: js_sys::Function,
}

/// The requests waiting for the next frame.
#[derive(Default)]
pub(super) struct Pending(Vec<Request>);

/// Answers the waiting requests from this frame's layout (call right after `app.ui`, before
/// egui drains the frame's shapes).
pub(super) fn answer(shared: &SharedRc, ctx: &egui::Context) {
    let requests = std::mem::take(&mut shared.borrow_mut().locator.0);
    if requests.is_empty() {
        return;
    }
    let layout = Layout::capture(ctx);
    for r in requests {
        let _ = r.resolve.call1(&JsValue::NULL, &layout.find(&r.label));
    }
}

/// One text shape of the frame: the text, its rectangle, its clip rectangle and its layer.
struct Text {
    text: String,
    rect: egui::Rect,
    clip: egui::Rect,
    layer: egui::LayerId,
}

/// The texts and interactive widgets of one frame, in egui points.
struct Layout {
    texts: Vec<Text>,
    widgets: Vec<egui::WidgetRect>,
    /// CSS pixels per egui point (the zoom factor), and the canvas's offset in the page.
    scale: f32,
    offset: (f64, f64),
}

impl Layout {
    fn capture(ctx: &egui::Context) -> Self {
        let widgets: Vec<egui::WidgetRect> = ctx.viewport(|v| {
            v.this_pass
                .widgets
                .layers()
                .flat_map(|(_, list)| list.iter().copied())
                .collect()
        });
        let texts = texts_on_layers(ctx, &widgets);
        let dpr = platform::window().map_or(1.0, |w| w.device_pixel_ratio()) as f32;
        let scale = if dpr > 0.0 {
            ctx.pixels_per_point() / dpr
        } else {
            1.0
        };
        Self {
            texts,
            widgets,
            scale,
            offset: canvas_offset(),
        }
    }

    /// The widget labelled `label`: the text that matches best (equal, then starting with,
    /// then containing it; case-insensitive; visible ones first), and the button under it
    /// (clickable, not draggable, containing the text), else on its row the slider rail or
    /// widest interactive widget (see [`Layout::beside`]). `null` if no text matches.
    ///
    /// Answer: `{text, label, rect, clip, visible}` in CSS pixels of the page; `rect` is
    /// `null` if no widget was found, `visible` says whether it lies inside its clip
    /// rectangle (else scroll first).
    fn find(&self, label: &str) -> JsValue {
        let Some(t) = self.best_text(label) else {
            return JsValue::NULL;
        };
        let widget = self.under(t).or_else(|| self.beside(t));
        let o = js_sys::Object::new();
        put(&o, "text", &JsValue::from_str(&t.text));
        put(&o, "label", &self.css(t.rect));
        put(&o, "clip", &self.css(t.clip));
        put(
            &o,
            "rect",
            &widget.map_or(JsValue::NULL, |w| self.css(w.rect)),
        );
        let visible = widget.is_some_and(|w| t.clip.contains_rect(w.rect));
        put(&o, "visible", &JsValue::from_bool(visible));
        o.into()
    }

    /// The text that matches `label` best, visible ones first.
    fn best_text(&self, label: &str) -> Option<&Text> {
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
        self.texts
            .iter()
            .filter_map(|t| rank(&t.text).map(|r| (!t.clip.intersects(t.rect), r, t)))
            .min_by_key(|(hidden, r, _)| (*hidden, *r))
            .map(|(_, _, t)| t)
    }

    /// A button (or tab, checkbox) under its own text: clickable, not draggable.
    fn under(&self, t: &Text) -> Option<&egui::WidgetRect> {
        let row_h = t.rect.height().max(1.0);
        self.widgets.iter().find(|w| {
            w.layer_id == t.layer
                && w.enabled
                && w.sense.senses_click()
                && !w.sense.senses_drag()
                && w.rect.contains(t.rect.center())
                && w.rect.height() <= MAX_ROWS * row_h
        })
    }

    /// On the text's row (same layer and clip rectangle, at most [`MAX_GAP`] points away, at
    /// most [`MAX_ROWS`] text lines high, not the text's own widget): the interactive widget
    /// that senses drags but not clicks (a slider's rail), else the widest interactive one.
    fn beside(&self, t: &Text) -> Option<&egui::WidgetRect> {
        let row_h = t.rect.height().max(1.0);
        let slider = |w: &egui::WidgetRect| w.sense.senses_drag() && !w.sense.senses_click();
        self.widgets
            .iter()
            .filter(|w| {
                w.layer_id == t.layer
                    && w.enabled
                    && (w.sense.senses_drag() || w.sense.senses_click())
                    // On the text's row: overlapping it vertically (a control's name may be a
                    // second, smaller line beside a slider centred on both).
                    && w.rect.min.y < t.rect.max.y
                    && t.rect.min.y < w.rect.max.y
                    && w.rect.height() <= MAX_ROWS * row_h
                    && !w.rect.contains(t.rect.center())
                    && t.clip.intersects(w.rect)
                    && gap(t.rect, w.rect) <= MAX_GAP
            })
            .max_by(|a, b| {
                slider(a)
                    .cmp(&slider(b))
                    .then(a.rect.width().total_cmp(&b.rect.width()))
            })
    }

    /// `{x, y, width, height}` of `r` in CSS pixels of the page.
    fn css(&self, r: egui::Rect) -> JsValue {
        let s = f64::from(self.scale);
        let o = js_sys::Object::new();
        let num = |v: f64| JsValue::from_f64(v);
        put(&o, "x", &num(self.offset.0 + f64::from(r.min.x) * s));
        put(&o, "y", &num(self.offset.1 + f64::from(r.min.y) * s));
        put(&o, "width", &num(f64::from(r.width()) * s));
        put(&o, "height", &num(f64::from(r.height()) * s));
        o.into()
    }
}

/// Horizontal distance between two rectangles (0 if they overlap in x).
fn gap(a: egui::Rect, b: egui::Rect) -> f32 {
    if b.max.x < a.min.x {
        a.min.x - b.max.x
    } else if b.min.x > a.max.x {
        b.min.x - a.max.x
    } else {
        0.0
    }
}

/// The canvas's top-left corner in the page (CSS pixels).
fn canvas_offset() -> (f64, f64) {
    platform::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id(CANVAS_ID))
        .map_or((0.0, 0.0), |c| {
            let r = c.get_bounding_client_rect();
            (r.left(), r.top())
        })
}

/// The text shapes on the layers that hold the frame's widgets.
fn texts_on_layers(ctx: &egui::Context, widgets: &[egui::WidgetRect]) -> Vec<Text> {
    let mut layers: Vec<egui::LayerId> = widgets.iter().map(|w| w.layer_id).collect();
    layers.sort_by_key(|l| (l.order as u8, l.id.value()));
    layers.dedup();
    let mut texts = Vec::new();
    ctx.graphics(|g| {
        for layer in &layers {
            for cs in g
                .get(*layer)
                .into_iter()
                .flat_map(|list| list.all_entries())
            {
                collect_texts(&cs.shape, cs.clip_rect, *layer, &mut texts);
            }
        }
    });
    texts
}

fn collect_texts(shape: &egui::Shape, clip: egui::Rect, layer: egui::LayerId, out: &mut Vec<Text>) {
    match shape {
        egui::Shape::Text(t) => out.push(Text {
            text: t.galley.text().to_owned(),
            rect: t.galley.rect.translate(t.pos.to_vec2()),
            clip,
            layer,
        }),
        egui::Shape::Vec(list) => {
            for s in list {
                collect_texts(s, clip, layer, out);
            }
        }
        _ => {}
    }
}

fn put(obj: &js_sys::Object, name: &str, value: &JsValue) {
    let _ = js_sys::Reflect::set(obj, &JsValue::from_str(name), value);
}
