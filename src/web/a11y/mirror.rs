//! The DOM copy of egui's AccessKit tree, kept in step with each frame's `TreeUpdate`:
//! one element per node, keyed by its `NodeId`; an unchanged node costs one comparison, a
//! changed one only the attributes that differ, children are moved only when their order
//! changed, and nodes gone from the tree are removed. The tree is never rebuilt.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use egui::accesskit::{Node, NodeId, Role, TreeUpdate};
use wasm_bindgen::JsCast as _;
use web_sys::{Document, HtmlElement};

use super::aria::{self, Shape};

/// A hasher that passes the key through: AccessKit node ids from egui are already hashes (egui
/// `Id`s), so hashing them again (SipHash) would only cost time on every node of every frame.
#[derive(Default)]
struct IdHasher(u64);

impl Hasher for IdHasher {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = self.0.rotate_left(8) ^ u64::from(b);
        }
    }

    fn write_u64(&mut self, v: u64) {
        self.0 = v;
    }
}

/// A map keyed by node id.
type IdMap<V> = HashMap<u64, V, BuildHasherDefault<IdHasher>>;

/// Whether the children of a node of `role` are shown according to it (a tab list's buttons
/// are tabs, a list box's options, a menu's menu items): only these parents are recorded.
fn shapes_children(role: Role) -> bool {
    matches!(
        role,
        Role::TabList | Role::ListBox | Role::Menu | Role::MenuListPopup
    )
}

/// One mirrored node.
struct Entry {
    /// Its element (`data-ak` = the node id).
    el: HtmlElement,
    /// The node as last applied.
    node: Node,
    /// Its parent's role when last applied, if it shapes its children ([`shapes_children`]: a
    /// button in a list box is an option).
    parent: Option<Role>,
    /// What was last written to the element.
    shape: Shape,
    /// The `style` attribute last written (position of a control), `""` for none.
    style: String,
    /// The frame that last saw the node.
    seen: u64,
    /// For a control with children: the `div` right after it that holds them (an
    /// interactive element may not contain others).
    tail: Option<HtmlElement>,
}

impl Entry {
    /// The element the children's elements go in.
    fn host(&self) -> &HtmlElement {
        self.tail.as_ref().unwrap_or(&self.el)
    }

    /// Removes its element(s) from the page.
    fn remove(&self) {
        self.el.remove();
        if let Some(t) = &self.tail {
            t.remove();
        }
    }
}

/// What one update did (for the per-frame figures).
#[derive(Debug, Clone, Copy, Default)]
pub struct Applied {
    /// Nodes in the tree (mirrored ones).
    pub nodes: usize,
    /// Nodes whose element was created or changed.
    pub changed: usize,
}

/// Where egui's focus went in this update, for the glue to follow.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FocusMove {
    /// No change.
    None,
    /// A mirrored control: its element.
    Control(u64),
    /// A text field (its name): eframe's text agent takes the keyboard.
    Text(String),
    /// Nothing focused (the root).
    Nothing,
}

/// The mirror: the container element and the nodes in it.
pub struct Mirror {
    document: Document,
    container: HtmlElement,
    entries: IdMap<Entry>,
    root: Option<u64>,
    focus: u64,
    frame: u64,
    /// Scratch: the parent role of the nodes of the update whose parent shapes them.
    parents: IdMap<Role>,
    /// Scratch: nodes whose children must be put in order.
    reorder: Vec<u64>,
}

impl Mirror {
    /// A mirror that fills `container` (emptied first).
    pub fn new(document: Document, container: HtmlElement) -> Self {
        container.set_inner_html("");
        Self {
            document,
            container,
            entries: IdMap::default(),
            root: None,
            focus: u64::MAX,
            frame: 0,
            parents: IdMap::default(),
            reorder: Vec::new(),
        }
    }

    /// The node last applied for element id `id`, if mirrored.
    pub fn node(&self, id: u64) -> Option<&Node> {
        self.entries.get(&id).map(|e| &e.node)
    }

    /// The element of node `id`.
    pub fn element(&self, id: u64) -> Option<&HtmlElement> {
        self.entries.get(&id).map(|e| &e.el)
    }

    /// The container element.
    pub fn container(&self) -> &HtmlElement {
        &self.container
    }

    /// Applies one frame's tree (egui sends the whole tree each frame); `zoom` converts egui
    /// points to CSS px.
    pub fn apply(&mut self, update: TreeUpdate, zoom: f64) -> (Applied, FocusMove) {
        self.frame += 1;
        let frame = self.frame;
        if let Some(tree) = &update.tree {
            self.root = Some(tree.root.0);
        }
        self.parents.clear();
        for (_, node) in &update.nodes {
            if shapes_children(node.role()) {
                for child in node.children() {
                    self.parents.insert(child.0, node.role());
                }
            }
        }
        let mut applied = Applied::default();
        for (NodeId(id), node) in update.nodes {
            let parent = self.parents.get(&id).copied();
            if let Some(e) = self.entries.get_mut(&id)
                && e.node == node
                && e.parent == parent
            {
                e.seen = frame;
                applied.nodes += 1;
                continue;
            }
            let Some(children_changed) = self.apply_node(id, node, parent, zoom) else {
                continue;
            };
            applied.nodes += 1;
            applied.changed += 1;
            if children_changed {
                self.ensure_tail(id);
                self.reorder.push(id);
            }
        }
        for id in std::mem::take(&mut self.reorder) {
            self.order_children(id);
        }
        self.entries.retain(|_, e| {
            if e.seen != frame {
                e.remove();
            }
            e.seen == frame
        });
        if let Some(root) = self.root.and_then(|r| self.entries.get(&r)) {
            let attached = root
                .el
                .parent_node()
                .is_some_and(|p| &p == self.container.as_ref());
            if !attached {
                let _ = self.container.append_child(&root.el);
                if let Some(t) = &root.tail {
                    let _ = self.container.append_child(t);
                }
            }
        }
        let focus = self.focus_move(update.focus.0);
        (applied, focus)
    }

    /// Writes node `id` (new or changed) to its element; whether its children must be put
    /// in order. `None`: not mirrored.
    fn apply_node(&mut self, id: u64, node: Node, parent: Option<Role>, zoom: f64) -> Option<bool> {
        let frame = self.frame;
        let shape = aria::shape(&node, parent)?;
        let style = if shape.control {
            node.bounds().map_or_else(String::new, |b| {
                format!(
                    "left:{:.1}px;top:{:.1}px;width:{:.1}px;height:{:.1}px",
                    b.x0 * zoom,
                    b.y0 * zoom,
                    (b.x1 - b.x0) * zoom,
                    (b.y1 - b.y0) * zoom
                )
            })
        } else {
            String::new()
        };
        let children_changed = match self.entries.get_mut(&id) {
            Some(e) if e.shape.tag == shape.tag => {
                write(&e.el, &e.shape, &shape, &e.style, &style);
                let changed = e.node.children() != node.children();
                e.shape = shape;
                e.style = style;
                e.node = node;
                e.parent = parent;
                e.seen = frame;
                changed
            }
            _ => {
                let el = create(&self.document, id, &shape, &style)?;
                if let Some(old) = self.entries.get(&id) {
                    // The tag changed (rare): the new element takes the old one's place.
                    let _ = old.el.replace_with_with_node_1(&el);
                    if let Some(t) = &old.tail {
                        t.remove();
                    }
                }
                let has_children = !node.children().is_empty();
                self.entries.insert(
                    id,
                    Entry {
                        el,
                        node,
                        parent,
                        shape,
                        style,
                        seen: frame,
                        tail: None,
                    },
                );
                has_children
            }
        };
        Some(children_changed)
    }

    /// A control with children gets the `div` after it that holds them.
    fn ensure_tail(&mut self, id: u64) {
        let Some(e) = self.entries.get_mut(&id) else {
            return;
        };
        if !e.shape.control || e.tail.is_some() {
            return;
        }
        let Some(tail) = self
            .document
            .create_element("div")
            .ok()
            .and_then(|t| t.dyn_into::<HtmlElement>().ok())
        else {
            return;
        };
        tail.set_class_name("ak-g");
        let _ = e.el.after_with_node_1(&tail);
        e.tail = Some(tail);
    }

    /// Puts the elements of node `id`'s children in the node's order, moving only those
    /// out of place (moving an element would drop its focus).
    fn order_children(&self, id: u64) {
        let Some(parent) = self.entries.get(&id) else {
            return;
        };
        let host = parent.host();
        let mut prev: Option<&HtmlElement> = None;
        for child in parent.node.children() {
            let Some(c) = self.entries.get(&child.0) else {
                continue;
            };
            for el in std::iter::once(&c.el).chain(c.tail.as_ref()) {
                let in_place = match prev {
                    None => host.first_child().is_some_and(|f| &f == el.as_ref()),
                    Some(p) => el.previous_sibling().is_some_and(|s| &s == p.as_ref()),
                };
                if !in_place {
                    let next = match prev {
                        None => host.first_child(),
                        Some(p) => p.next_sibling(),
                    };
                    let _ = host.insert_before(el, next.as_ref());
                }
                prev = Some(el);
            }
        }
    }

    /// Where egui's focus moved, if it did.
    fn focus_move(&mut self, focus: u64) -> FocusMove {
        if focus == self.focus {
            return FocusMove::None;
        }
        self.focus = focus;
        if Some(focus) == self.root {
            return FocusMove::Nothing;
        }
        let Some(e) = self.entries.get(&focus) else {
            return FocusMove::Nothing;
        };
        if e.shape
            .attrs
            .iter()
            .any(|(k, v)| *k == "role" && v == "textbox")
        {
            let name = e
                .node
                .label()
                .map(str::to_owned)
                .or_else(|| self.labelled_text(&e.node))
                .unwrap_or_else(|| crate::app::i18n::tr("Text field").to_owned());
            return FocusMove::Text(name);
        }
        FocusMove::Control(focus)
    }

    /// The text of the labels naming `node`.
    fn labelled_text(&self, node: &Node) -> Option<String> {
        let parts: Vec<&str> = node
            .labelled_by()
            .iter()
            .filter_map(|id| self.entries.get(&id.0))
            .filter_map(|e| e.node.value().or(e.node.label()))
            .collect();
        (!parts.is_empty()).then(|| parts.join(" "))
    }
}

/// Writes the difference between `old` and `new` (attributes, text, position) to `el`.
fn write(el: &HtmlElement, old: &Shape, new: &Shape, old_style: &str, style: &str) {
    for (k, v) in &new.attrs {
        if !old.attrs.iter().any(|(ok, ov)| ok == k && ov == v) {
            let _ = el.set_attribute(k, v);
        }
    }
    for (k, _) in &old.attrs {
        if !new.attrs.iter().any(|(nk, _)| nk == k) {
            let _ = el.remove_attribute(k);
        }
    }
    if old.text != new.text {
        if new.control {
            // A control's text (a field's value) is read, not drawn: an off-screen span.
            let span = el
                .first_element_child()
                .filter(|c| c.class_name() == "ak-t");
            match (span, new.text.as_deref()) {
                (Some(span), text) => span.set_text_content(text),
                (None, Some(text)) => {
                    if let Some(doc) = el.owner_document()
                        && let Ok(span) = doc.create_element("span")
                    {
                        span.set_class_name("ak-t");
                        span.set_text_content(Some(text));
                        let _ = el.prepend_with_node_1(&span);
                    }
                }
                (None, None) => {}
            }
        } else {
            el.set_text_content(new.text.as_deref());
        }
    }
    if old_style != style {
        if style.is_empty() {
            let _ = el.remove_attribute("style");
        } else {
            let _ = el.set_attribute("style", style);
        }
    }
}

/// A new element for node `id`.
fn create(document: &Document, id: u64, shape: &Shape, style: &str) -> Option<HtmlElement> {
    let el: HtmlElement = document.create_element(shape.tag).ok()?.dyn_into().ok()?;

    el.set_id(&aria::element_id(id));
    let _ = el.set_attribute("data-ak", &id.to_string());
    el.set_class_name(if shape.control {
        "ak-c"
    } else if shape.text.is_some() {
        "ak-t"
    } else {
        "ak-g"
    });
    let empty = Shape {
        tag: shape.tag,
        attrs: Vec::new(),
        text: None,
        control: shape.control,
    };
    write(&el, &empty, shape, "", style);
    Some(el)
}
