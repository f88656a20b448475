//! How one AccessKit node is shown in the page's DOM: the element's tag, its ARIA role and
//! attributes, its text (plain data, computed from the node alone; `mirror` applies it).
//!
//! Controls are native `<button>`s where HTML allows the role (buttons, tabs, check boxes,
//! radio buttons, combo boxes, options, menu items, collapsing headers with `aria-expanded`:
//! Enter, Space and a screen reader's activation all fire `click`),
//! `<div role=slider|spinbutton|textbox tabindex=0>` otherwise. Scroll bars are left out.
//! Names come from the node's `label` (as `aria-label`) or its `labelled_by` (as
//! `aria-labelledby`); labels and headings carry their text as content.

use egui::accesskit::{Action, Node, Role, Toggled};

/// What the element of one node looks like.
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    /// Element tag, e.g. `button`.
    pub tag: &'static str,
    /// Attributes (name, value), besides `id` and `data-ak` which the mirror sets once.
    pub attrs: Vec<(&'static str, String)>,
    /// Text content (labels, headings, a text field's value), `None` for containers.
    pub text: Option<String>,
    /// A positioned control (over its widget on the canvas, focus ring visible), or an
    /// off-screen text or container.
    pub control: bool,
}

/// Element id of the node `id` (targets of `aria-labelledby`).
pub fn element_id(id: u64) -> String {
    format!("ak-{id}")
}

/// The shape of `node`; `parent` is its parent's role (options of a list box, tabs of a tab
/// list). `None` for nodes that are not mirrored (text runs, scroll bars).
pub fn shape(node: &Node, parent: Option<Role>) -> Option<Shape> {
    let role = node.role();
    let mut attrs: Vec<(&'static str, String)> = Vec::new();
    let mut text = None;
    let mut control = true;
    let tag = match role {
        // Text runs: the field's value is enough. egui's scroll bars carry no value and take
        // no action the mirror could send (a screen reader scrolls by moving through the
        // content).
        Role::TextRun | Role::ScrollBar => return None,
        Role::Button | Role::DefaultButton | Role::Link | Role::MenuItem => {
            button(node, parent, &mut attrs);
            "button"
        }
        Role::DisclosureTriangle => {
            disclosure(node, &mut attrs);
            "button"
        }

        Role::Tab
        | Role::CheckBox
        | Role::RadioButton
        | Role::Switch
        | Role::MenuItemCheckBox
        | Role::ComboBox
        | Role::EditableComboBox => {
            stateful(node, &mut attrs);
            "button"
        }
        Role::Slider | Role::SpinButton | Role::Meter => {
            range(node, &mut attrs);
            "div"
        }
        Role::TextInput
        | Role::MultilineTextInput
        | Role::SearchInput
        | Role::NumberInput
        | Role::EmailInput
        | Role::PasswordInput => {
            attrs.push(("role", "textbox".to_owned()));
            if role == Role::MultilineTextInput {
                attrs.push(("aria-multiline", "true".to_owned()));
            }
            if let Some(p) = node.placeholder() {
                attrs.push(("aria-placeholder", p.to_owned()));
            }
            text = Some(node.value().unwrap_or_default().to_owned());
            focusable(node, &mut attrs);
            "div"
        }
        Role::Label | Role::Paragraph | Role::Strong | Role::Emphasis => {
            control = false;
            text = Some(node.value().or(node.label()).unwrap_or_default().to_owned());
            if role == Role::Paragraph { "p" } else { "span" }
        }
        Role::Heading => {
            control = false;
            text = Some(node.value().or(node.label()).unwrap_or_default().to_owned());
            match node.level().unwrap_or(2) {
                0 | 1 => "h1",
                2 => "h2",
                3 => "h3",
                _ => "h4",
            }
        }
        Role::Image | Role::Canvas | Role::Figure | Role::SvgRoot => {
            control = false;
            attrs.push(("role", "img".to_owned()));
            "div"
        }
        other => {
            control = false;
            let aria = container_role(other);
            if let Some(r) = aria {
                attrs.push(("role", r.to_owned()));
            }
            // A generic `div` may not carry a name (axe: aria-prohibited-attr); only roles may.
            if aria.is_none() {
                return Some(Shape {
                    tag: "div",
                    attrs: disabled(node, attrs),
                    text: None,
                    control,
                });
            }
            "div"
        }
    };
    name(node, &mut attrs);
    if let Some(d) = node.description().filter(|d| !d.is_empty()) {
        attrs.push(("title", d.to_owned()));
    }
    Some(Shape {
        tag,
        attrs: disabled(node, attrs),
        text,
        control,
    })
}

/// `aria-label` from the node's label, else `aria-labelledby` from its `labelled_by`.
fn name(node: &Node, attrs: &mut Vec<(&'static str, String)>) {
    if let Some(label) = node.label().filter(|l| !l.is_empty()) {
        attrs.push(("aria-label", label.to_owned()));
    } else if !node.labelled_by().is_empty() {
        let ids: Vec<String> = node
            .labelled_by()
            .iter()
            .map(|id| element_id(id.0))
            .collect();
        attrs.push(("aria-labelledby", ids.join(" ")));
    }
}

/// A collapsing header: a button that says whether its group is open.
fn disclosure(node: &Node, attrs: &mut Vec<(&'static str, String)>) {
    let open = node.is_expanded().unwrap_or(false);
    attrs.push(("aria-expanded", open.to_string()));
    attrs.push(("type", "button".to_owned()));
}

/// `aria-disabled` for a disabled node.
fn disabled(node: &Node, mut attrs: Vec<(&'static str, String)>) -> Vec<(&'static str, String)> {
    if node.is_disabled() {
        attrs.push(("aria-disabled", "true".to_owned()));
    }
    attrs
}

/// `tabindex=0` for a `div` control egui lets take the focus (`-1` otherwise: still focusable
/// by the mirror, not in the Tab order).
fn focusable(node: &Node, attrs: &mut Vec<(&'static str, String)>) {
    let tab = if node.supports_action(Action::Focus) {
        "0"
    } else {
        "-1"
    };
    attrs.push(("tabindex", tab.to_owned()));
}

/// A number as ARIA wants it: shortest round-trip form, no exponent for ordinary values.
fn number(v: f64) -> String {
    let r = (v * 1e9).round() / 1e9;
    format!("{r}")
}

/// The ARIA role of a container or landmark node, `None` for a plain `div`.
fn container_role(role: Role) -> Option<&'static str> {
    match role {
        Role::TabList => Some("tablist"),
        Role::TabPanel => Some("tabpanel"),
        Role::RadioGroup => Some("radiogroup"),
        Role::ListBox => Some("listbox"),
        Role::Menu | Role::MenuListPopup => Some("menu"),
        Role::MenuBar => Some("menubar"),
        Role::Toolbar => Some("toolbar"),
        Role::Dialog => Some("dialog"),
        Role::AlertDialog => Some("alertdialog"),
        Role::Alert => Some("alert"),
        Role::Status => Some("status"),
        Role::Tooltip => Some("tooltip"),
        Role::Group => Some("group"),
        Role::Region | Role::Section => Some("region"),
        Role::Table | Role::Grid => Some("table"),
        Role::Row => Some("row"),
        Role::Cell | Role::GridCell => Some("cell"),
        Role::ColumnHeader => Some("columnheader"),
        Role::RowHeader => Some("rowheader"),
        Role::List => Some("list"),
        Role::ListItem => Some("listitem"),
        Role::ProgressIndicator => Some("progressbar"),
        _ => None,
    }
}

/// A slider's, number's or scroll bar's role and value attributes.
fn range(node: &Node, attrs: &mut Vec<(&'static str, String)>) {
    let role = node.role();
    let r = match role {
        Role::Slider => "slider",
        Role::SpinButton => "spinbutton",
        _ => "meter",
    };
    attrs.push(("role", r.to_owned()));
    if let Some(v) = node.numeric_value().filter(|v| v.is_finite()) {
        attrs.push(("aria-valuenow", number(v)));
    }
    if let Some(v) = node.min_numeric_value().filter(|v| v.is_finite()) {
        attrs.push(("aria-valuemin", number(v)));
    }
    if let Some(v) = node.max_numeric_value().filter(|v| v.is_finite()) {
        attrs.push(("aria-valuemax", number(v)));
    }
    if let Some(v) = node.value().filter(|v| !v.is_empty()) {
        attrs.push(("aria-valuetext", v.to_owned()));
    }
    focusable(node, attrs);
}

/// A button's role (a tab in a tab list, an option in a list box, a link, a menu item) and
/// state.
fn button(node: &Node, parent: Option<Role>, attrs: &mut Vec<(&'static str, String)>) {
    let role = node.role();
    let aria = match (role, parent) {
        (Role::Link, _) => Some("link"),
        (Role::MenuItem, _) | (_, Some(Role::Menu)) => Some("menuitem"),
        (_, Some(Role::ListBox)) => Some("option"),
        (_, Some(Role::TabList)) => Some("tab"),
        _ => None,
    };
    let on = node.toggled() == Some(Toggled::True) || node.is_selected() == Some(true);
    match aria {
        Some(r @ ("option" | "tab")) => {
            attrs.push(("role", r.to_owned()));
            attrs.push(("aria-selected", on.to_string()));
        }
        Some(r) => attrs.push(("role", r.to_owned())),
        None if node.toggled().is_some() => attrs.push(("aria-pressed", on.to_string())),
        None => {}
    }
    attrs.push(("type", "button".to_owned()));
}

/// A tab's, check box's, radio button's, switch's or combo box's role and state (all
/// `<button>`s).
fn stateful(node: &Node, attrs: &mut Vec<(&'static str, String)>) {
    let role = node.role();
    let checked = |t: Option<Toggled>| match t {
        Some(Toggled::True) => "true",
        Some(Toggled::Mixed) => "mixed",
        _ => "false",
    };
    match role {
        Role::Tab => {
            let on = node.is_selected() == Some(true) || node.toggled() == Some(Toggled::True);
            attrs.push(("role", "tab".to_owned()));
            attrs.push(("aria-selected", on.to_string()));
        }
        Role::CheckBox | Role::RadioButton | Role::Switch | Role::MenuItemCheckBox => {
            let r = match role {
                Role::CheckBox => "checkbox",
                Role::RadioButton => "radio",
                Role::Switch => "switch",
                _ => "menuitemcheckbox",
            };
            attrs.push(("role", r.to_owned()));
            attrs.push(("aria-checked", checked(node.toggled()).to_owned()));
        }
        Role::ComboBox | Role::EditableComboBox => {
            attrs.push(("role", "combobox".to_owned()));
            attrs.push(("aria-haspopup", "listbox".to_owned()));
            attrs.push((
                "aria-expanded",
                node.is_expanded().unwrap_or(false).to_string(),
            ));
        }
        _ => {}
    }
    attrs.push(("type", "button".to_owned()));
}
