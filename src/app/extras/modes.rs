//! The modes view: the eight natural frequencies, damped frequencies and damping ratios with
//! the dominant motion named; the selected mode's shape animated on the wireframe car.

use egui::{Align2, FontId, vec2};

use super::car_drawing::{CarCanvas, draw_rear, draw_side};
use super::car_pose::CarPose;
use crate::analysis::modes::Modes;
use crate::app::i18n::{num, tr, trf};
use crate::model::assembly::Assembly;
use crate::model::vehicle::{NDOF, Vehicle};

/// Cycles per second of the animation (all modes are shown at this slowed rate).
const ANIMATION_HZ: f64 = 0.8;

/// The modes view: selection, drawn amplitude and the cached modes.
#[derive(Debug)]
pub struct ModesView {
    /// The animated mode (index into the sorted modes).
    pub selected: Option<usize>,
    /// Largest drawn motion of a point of the car (m), exaggerated.
    pub amplitude: f64,
    /// Whether the selected mode oscillates (otherwise drawn at its extreme).
    pub animate: bool,
    key: Option<Vehicle>,
    modes: Option<Modes>,
}

impl Default for ModesView {
    fn default() -> Self {
        Self {
            selected: Some(0),
            amplitude: 0.15,
            animate: true,
            key: None,
            modes: None,
        }
    }
}

pub use crate::app::i18n::labels::mode_label;

/// The mode shape scaled so that the largest motion of a drawn point (seat, G, a body corner,
/// a wheel) is 1 m.
pub fn normalised_shape(vehicle: &Vehicle, shape: &[f64; NDOF]) -> [f64; NDOF] {
    let reach_x = vehicle.l_front.max(vehicle.l_rear) + 0.9;
    let reach_y = vehicle.l_left.max(vehicle.l_right) + 0.2;
    let mut biggest = 0.0f64;
    for (i, s) in shape.iter().enumerate() {
        let m = match i {
            2 => s.abs() * reach_x,
            3 => s.abs() * reach_y,
            _ => s.abs(),
        };
        biggest = biggest.max(m);
    }
    if biggest > 0.0 && biggest.is_finite() {
        shape.map(|s| s / biggest)
    } else {
        [0.0; NDOF]
    }
}

impl ModesView {
    /// The modes of the last vehicle.
    pub fn modes(&self) -> Option<&Modes> {
        self.modes.as_ref()
    }

    fn refresh(&mut self, vehicle: &Vehicle) {
        if self.key.as_ref() == Some(vehicle) {
            return;
        }
        self.modes = Some(Modes::of(&Assembly::new(vehicle)));
        self.key = Some(vehicle.clone());
    }

    /// Draws the table and the animated shape.
    pub fn ui(&mut self, ui: &mut egui::Ui, vehicle: &Vehicle) {
        self.refresh(vehicle);
        let Some(modes) = self.modes.as_ref() else {
            return;
        };
        ui.label(tr("Undamped modes (K φ = ω² M φ) and damped poles of the full model. Click a row to animate its shape."));
        let mut clicked = None;
        egui::Grid::new("extras_modes_table")
            .striped(true)
            .num_columns(5)
            .show(ui, |ui| {
                for h in ["#", tr("motion"), "f (Hz)", "f_d (Hz)", "ζ"] {
                    ui.strong(h);
                }
                ui.end_row();
                for (i, m) in modes.modes.iter().enumerate() {
                    let sel = self.selected == Some(i);
                    if ui.selectable_label(sel, format!("{}", i + 1)).clicked() {
                        clicked = Some(i);
                    }
                    if ui.selectable_label(sel, mode_label(&m.label)).clicked() {
                        clicked = Some(i);
                    }
                    ui.label(num(&format!("{:.3}", m.frequency_hz)));
                    ui.label(if m.damped_frequency_hz > 0.0 {
                        num(&format!("{:.3}", m.damped_frequency_hz))
                    } else {
                        tr("overdamped").to_owned()
                    });
                    ui.label(num(&format!("{:.3}", m.damping_ratio)));
                    ui.end_row();
                }
            });
        if let Some(i) = clicked {
            self.selected = if self.selected == Some(i) {
                None
            } else {
                Some(i)
            };
        }
        ui.horizontal_wrapped(|ui| {
            ui.add(
                egui::Slider::new(&mut self.amplitude, 0.02..=0.5)
                    .text(tr("drawn amplitude (m)"))
                    .max_decimals(2),
            );
            ui.checkbox(&mut self.animate, tr("animate"));
        });

        let sel = self.selected.filter(|&i| i < modes.modes.len());
        let (q, title) = match sel {
            Some(i) => {
                let m = &modes.modes[i];
                let phase = if self.animate {
                    ui.ctx().request_repaint();
                    (std::f64::consts::TAU * ANIMATION_HZ * ui.input(|i| i.time)).sin()
                } else {
                    1.0
                };
                let s = normalised_shape(vehicle, &m.shape);
                (
                    s.map(|x| x * self.amplitude * phase),
                    trf(
                        "mode {n}: {motion} at {f} Hz (ζ = {zeta}), shown slowed to {rate} cycles/s",
                        &[
                            ("n", &(i + 1)),
                            ("motion", &mode_label(&m.label)),
                            ("f", &num(&format!("{:.2}", m.frequency_hz))),
                            ("zeta", &num(&format!("{:.2}", m.damping_ratio))),
                            ("rate", &num(&ANIMATION_HZ.to_string())),
                        ],
                    ),
                )
            }
            None => (
                [0.0; NDOF],
                tr("no mode selected: the car at rest").to_owned(),
            ),
        };
        let pose = CarPose::from_dofs(&q, &[0.0; 4], 1.0, 0.0);
        let CarCanvas {
            id,
            painter,
            rect,
            side,
            rear,
            pal,
        } = CarCanvas::allocate(ui, 0.34, 160.0, 340.0);
        let said = crate::app::describe::modes(modes, sel, self.animate);
        crate::app::describe::expose(ui, id, tr("Drawing of the mode shape"), &said);
        draw_side(&painter, side, vehicle, &pose, &|_| 0.0, &pal);
        draw_rear(&painter, rear, vehicle, &pose, &pal);
        painter.text(
            rect.left_top() + vec2(8.0, 6.0),
            Align2::LEFT_TOP,
            title,
            FontId::proportional(13.0),
            pal.line,
        );
    }
}
