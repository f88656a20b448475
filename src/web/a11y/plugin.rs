//! The egui side of the mirror: an [`egui::Plugin`] whose `output_hook` hands each frame's
//! AccessKit update to the DOM mirror (eframe 0.37's web backend would drop it) and whose
//! `input_hook` feeds the actions taken on the DOM (clicks, focus, slider keys) back to egui as
//! `Event::AccessKitActionRequest`. egui builds its tree only in the frames whose tree is
//! applied: at most every [`INTERVAL_MS`], unless the user acts in the mirror or egui's focus
//! moves; in the other frames AccessKit is off and the mirror costs one comparison.

use egui::{Context, FullOutput, RawInput};

use super::{dom, stats, with_state};

/// Least time between two trees built and applied (ms) while nothing happens in the mirror:
/// egui would build its whole tree every frame (60 a second while anything moves), a screen
/// reader needs it far less often. An action from the DOM is applied in its own frame, a move
/// of egui's focus in the next one, and a frame is asked for when the interval ends.
pub const INTERVAL_MS: f64 = 100.0;

/// The mirror plugin (its state lives in the page's thread: DOM handles are not `Send`).
pub struct MirrorPlugin;

/// egui's focus, as an `Id`'s value.
fn egui_focus(ctx: &Context) -> Option<u64> {
    ctx.memory(|m| m.focused()).map(|id| id.value())
}

impl egui::Plugin for MirrorPlugin {
    fn debug_name(&self) -> &'static str {
        "ridelab_a11y_mirror"
    }

    fn input_hook(&mut self, ctx: &Context, input: &mut RawInput) {
        with_state(|s| {
            s.acted |= !s.events.is_empty();
            input.events.append(&mut s.events);
            let due = s.acted || s.want_tree || dom::now_ms() - s.applied_at >= INTERVAL_MS;
            if due != s.building {
                if due {
                    ctx.enable_accesskit();
                } else {
                    ctx.disable_accesskit();
                }
                s.building = due;
            }
        });
    }

    fn output_hook(&mut self, ctx: &Context, output: &mut FullOutput) {
        let t0 = dom::now_ms();
        let Some(update) = output.platform_output.accesskit_update.take() else {
            // No tree in this frame: one comes when the interval ends, or in the next frame
            // if egui's focus moved (the mirror's focus follows it).
            let held = with_state(|s| {
                if egui_focus(ctx) != s.egui_focus {
                    s.want_tree = true;
                    ctx.request_repaint();
                } else {
                    let wait = (INTERVAL_MS - (t0 - s.applied_at)).max(0.0);
                    ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait / 1000.0));
                }
            });
            if held.is_some() {
                stats::record(dom::now_ms() - t0, None);
            }
            return;
        };
        let zoom = f64::from(ctx.zoom_factor());
        let moved = with_state(|s| {
            s.applied_at = t0;
            s.acted = false;
            s.want_tree = false;
            s.egui_focus = egui_focus(ctx);
            s.name_text_agent();
            s.mirror.apply(update, zoom)
        });
        if let Some((applied, focus)) = moved {
            dom::follow_focus(focus);
            stats::record(dom::now_ms() - t0, Some(applied));
        }
    }
}
