//! The egui side of the mirror: an [`egui::Plugin`] whose `output_hook` hands each frame's
//! AccessKit update to the DOM mirror (eframe 0.37's web backend would drop it) and whose
//! `input_hook` feeds the actions taken on the DOM (clicks, focus, slider keys) back to egui as
//! `Event::AccessKitActionRequest`.

use egui::{Context, FullOutput, RawInput};

use super::{dom, stats, with_state};

/// The mirror plugin (its state lives in the page's thread: DOM handles are not `Send`).
pub struct MirrorPlugin;

impl egui::Plugin for MirrorPlugin {
    fn debug_name(&self) -> &'static str {
        "ridelab_a11y_mirror"
    }

    fn input_hook(&mut self, _ctx: &Context, input: &mut RawInput) {
        with_state(|s| input.events.append(&mut s.events));
    }

    fn output_hook(&mut self, ctx: &Context, output: &mut FullOutput) {
        let Some(update) = output.platform_output.accesskit_update.take() else {
            return;
        };
        let t0 = dom::now_ms();
        let zoom = f64::from(ctx.zoom_factor());
        let moved = with_state(|s| s.mirror.apply(update, zoom));
        if let Some((applied, focus)) = moved {
            dom::follow_focus(focus);
            stats::record(dom::now_ms() - t0, applied);
        }
    }
}
