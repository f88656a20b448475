//! The egui side of the mirror: an [`egui::Plugin`] whose `output_hook` hands each frame's
//! AccessKit update to the DOM mirror (eframe 0.37's web backend would drop it) and whose
//! `input_hook` feeds the actions taken on the DOM (clicks, focus, slider keys) back to egui as
//! `Event::AccessKitActionRequest`. Trees are applied at most every [`INTERVAL_MS`] unless the
//! user acts in the mirror or egui's focus moves.

use egui::{Context, FullOutput, RawInput};

use super::{dom, stats, with_state};

/// Least time between two trees applied (ms) while nothing happens in the mirror: egui sends
/// its whole tree every frame (60 a second while anything moves), a screen reader needs it far
/// less often. An action from the DOM or a move of egui's focus is applied at once, and a tree
/// held back is applied by the frame asked for when the interval ends.
pub const INTERVAL_MS: f64 = 100.0;

/// The mirror plugin (its state lives in the page's thread: DOM handles are not `Send`).
pub struct MirrorPlugin;

impl egui::Plugin for MirrorPlugin {
    fn debug_name(&self) -> &'static str {
        "ridelab_a11y_mirror"
    }

    fn input_hook(&mut self, _ctx: &Context, input: &mut RawInput) {
        with_state(|s| {
            s.acted |= !s.events.is_empty();
            input.events.append(&mut s.events);
        });
    }

    fn output_hook(&mut self, ctx: &Context, output: &mut FullOutput) {
        let Some(update) = output.platform_output.accesskit_update.take() else {
            return;
        };
        let t0 = dom::now_ms();
        let zoom = f64::from(ctx.zoom_factor());
        let moved = with_state(|s| {
            let wait = INTERVAL_MS - (t0 - s.applied_at);
            if wait > 0.0 && !s.acted && !s.mirror.focus_differs(&update) {
                let ms = std::time::Duration::from_secs_f64(wait / 1000.0);
                ctx.request_repaint_after(ms);
                return None;
            }
            s.applied_at = t0;
            s.acted = false;
            s.name_text_agent();
            Some(s.mirror.apply(update, zoom))
        });
        match moved {
            Some(Some((applied, focus))) => {
                dom::follow_focus(focus);
                stats::record(dom::now_ms() - t0, Some(applied));
            }
            Some(None) => stats::record(dom::now_ms() - t0, None),
            None => {}
        }
    }
}
