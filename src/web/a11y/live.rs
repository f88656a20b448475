//! The page's live region (`#ridelab_status`, `role=status`, polite): the app's announcements
//! ([`crate::app::PlatformRequest::Announce`]) are written into it for screen readers.

use std::cell::Cell;

thread_local! {
    /// Alternates a trailing no-break space so that the same sentence twice is read twice.
    static FLIP: Cell<bool> = const { Cell::new(false) };
}

/// Id of the live region in `web/index.html`.
pub const STATUS_ID: &str = "ridelab_status";

/// Says `text` through the live region.
pub fn announce(text: &str) {
    let Some(el) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id(STATUS_ID))
    else {
        return;
    };
    let flip = FLIP.with(|f| {
        f.set(!f.get());
        f.get()
    });
    let text = if flip {
        format!("{text}\u{a0}")
    } else {
        text.to_owned()
    };
    el.set_text_content(Some(&text));
}
