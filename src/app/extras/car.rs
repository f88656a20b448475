//! The animated car: the drawing ([`super::car_drawing`]) of the pose ([`super::car_pose`])
//! at a time of a [`Response`], with play, rate, exaggeration and a time scrubber.

use egui::{Align2, FontId, Rect, vec2};

use super::car_drawing::{CarCanvas, Palette, draw_rear, draw_side};
use super::car_pose::{CarPose, ContactMarks, car_pose};
use crate::app::i18n::{num, tr, trf};
use crate::model::vehicle::Vehicle;
use crate::pipeline::response::Response;
use crate::pipeline::simulate::COL_ROAD;

/// The animated car view's settings.
#[derive(Debug, Clone)]
pub struct CarView {
    /// Whether the animation advances the time.
    pub playing: bool,
    /// Playback rate (1, 0.25 or 0.1).
    pub rate: f64,
    /// Factor applied to every motion in the drawing.
    pub exaggeration: f64,
    /// The last drawn pose (for tests and the caller).
    last_pose: Option<CarPose>,
    /// Lift-offs and seat end-stop contacts of the run shown (set by the caller).
    pub marks: ContactMarks,
}

impl Default for CarView {
    fn default() -> Self {
        Self {
            playing: false,
            rate: 1.0,
            exaggeration: 10.0,
            last_pose: None,
            marks: ContactMarks::default(),
        }
    }
}

impl CarView {
    /// The pose drawn in the last frame.
    pub fn last_pose(&self) -> Option<CarPose> {
        self.last_pose
    }

    /// Draws the controls and the car at `*time_s`.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        vehicle: &Vehicle,
        response: &Response,
        time_s: &mut f64,
    ) {
        if response.is_empty() {
            ui.label(tr("No response yet: run a simulation to animate the car."));
            self.last_pose = None;
            return;
        }
        let duration = (response.len() - 1) as f64 * response.dt.max(0.0);
        if !time_s.is_finite() {
            *time_s = 0.0;
        }
        *time_s = time_s.clamp(0.0, duration);
        ui.horizontal_wrapped(|ui| {
            let label = if self.playing {
                tr("Pause")
            } else {
                tr("Play")
            };
            if ui.button(label).clicked() {
                self.playing = !self.playing;
                if self.playing && *time_s >= duration {
                    *time_s = 0.0;
                }
            }
            ui.label(tr("speed:"));
            for (rate, text) in [(1.0, "×1"), (0.25, "×0.25"), (0.1, "×0.1")] {
                ui.selectable_value(&mut self.rate, rate, num(text));
            }
        });
        // The sliders on their own lines, their rails as long as a phone's width allows.
        ui.scope(|ui| {
            ui.spacing_mut().slider_width = (ui.available_width() - 170.0).clamp(80.0, 150.0);
            ui.add(
                egui::Slider::new(&mut self.exaggeration, 1.0..=100.0)
                    .logarithmic(true)
                    .text(tr("exaggeration")),
            );
            ui.add(
                egui::Slider::new(time_s, 0.0..=duration)
                    .text(tr("time (s)"))
                    .max_decimals(3),
            );
        });
        if self.playing {
            let dt = f64::from(ui.input(|i| i.stable_dt)).min(0.1);
            *time_s += dt * self.rate;
            if *time_s > duration {
                *time_s = 0.0;
            }
            ui.ctx().request_repaint();
        }

        let mut pose = car_pose(vehicle, response, *time_s, self.exaggeration);
        self.marks.apply(&mut pose);
        self.last_pose = Some(pose);
        let speed = (response.speed > 0.0).then_some(response.speed);

        let CarCanvas {
            id,
            painter,
            rect,
            side,
            rear,
            pal,
        } = CarCanvas::allocate(ui, 0.36, 180.0, 380.0);
        let said = crate::app::describe::car(&pose, speed.map(|v| v * 3.6));
        crate::app::describe::expose(ui, id, tr("Drawing of the car"), &said);

        let e = self.exaggeration;
        let t = *time_s;
        let wheelbase = vehicle.wheelbase();
        let l_front = vehicle.l_front;
        let road = |x: f64| -> f64 {
            let Some(v) = speed else {
                // Flat road (or speed unknown): the heights under the wheels only.
                return 0.0;
            };
            let s = x - l_front; // ahead of the front wheels
            let tf = t + s / v;
            if let Some(h) = response.value_at(COL_ROAD, tf) {
                return h * e;
            }
            let t_rear = t + (s + wheelbase) / v;
            response
                .value_at(COL_ROAD + 1, t_rear)
                .map_or(0.0, |h| h * e)
        };
        draw_side(&painter, side, vehicle, &pose, &road, &pal);
        draw_rear(&painter, rear, vehicle, &pose, &pal);

        view_labels(&painter, rect, side, rear, &pal, e, t, speed);
    }
}

/// The factor, the time and speed, and the views' titles.
#[allow(clippy::too_many_arguments)]
fn view_labels(
    painter: &egui::Painter,
    rect: Rect,
    side: Rect,
    rear: Rect,
    pal: &Palette,
    e: f64,
    t: f64,
    speed: Option<f64>,
) {
    let font = FontId::proportional(13.0);
    painter.text(
        rect.left_top() + vec2(8.0, 6.0),
        Align2::LEFT_TOP,
        trf("motions × {factor}", &[("factor", &num(&fmt_factor(e)))]),
        font.clone(),
        pal.line,
    );
    let speed_txt = speed.map_or_else(String::new, |v| format!("   ≈ {:.0} km/h", v * 3.6));
    painter.text(
        rect.left_top() + vec2(8.0, 24.0),
        Align2::LEFT_TOP,
        num(&format!("t = {t:.3} s{speed_txt}")),
        font.clone(),
        pal.line,
    );
    painter.text(
        side.center_top() + vec2(0.0, 2.0),
        Align2::CENTER_TOP,
        tr("side (from the left)"),
        FontId::proportional(11.0),
        pal.line,
    );
    painter.text(
        rear.center_top() + vec2(0.0, 2.0),
        Align2::CENTER_TOP,
        tr("rear (rear axle)"),
        FontId::proportional(11.0),
        pal.line,
    );
}

/// The exaggeration as written on screen: "10", "2.5".
pub(crate) fn fmt_factor(e: f64) -> String {
    if (e - e.round()).abs() < 0.05 {
        format!("{:.0}", e.round())
    } else {
        format!("{e:.1}")
    }
}
