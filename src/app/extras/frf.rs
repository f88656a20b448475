//! The frequency response view: |z_seat/z_road|, |z_body/z_road|, pitch per metre of road
//! and the seat's Wk-weighted acceleration, 0.1–30 Hz on a log axis, natural frequencies marked;
//! one legend above each plot (none inside one, where it hid the peaks).

use egui_plot::{
    GridInput, GridMark, HoverPosition, Line, LineStyle, Plot, PlotPoints, Text, VLine,
};

use crate::app::plots::{LegendEntry, legend};

use crate::analysis::frf::{FrequencyResponse, frequency_response};
use crate::analysis::modes::Modes;
use crate::analysis::weighting::{Weighting, magnitude};
use crate::model::assembly::Assembly;
use crate::model::vehicle::Vehicle;
use crate::pipeline::scenario::Scenario;

/// Lowest and highest frequency shown (Hz), and the number of points.
pub const F_MIN: f64 = 0.1;
/// Highest frequency shown (Hz).
pub const F_MAX: f64 = 30.0;
const POINTS: usize = 400;

/// The frequency-response view: its options and cached results.
#[derive(Debug, Default)]
pub struct FrfView {
    /// Whether the |Wk| weighting curve is overlaid on the transmissibility plot.
    pub show_wk: bool,
    key: Option<(Vehicle, f64)>,
    data: Option<Result<(FrequencyResponse, Modes), String>>,
}

/// Grid marks at 1…9 × 10ⁿ on a log10 axis (decades thicker).
fn log_axis_marks(input: GridInput) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    let mut out = Vec::new();
    if !(lo.is_finite() && hi.is_finite()) || hi - lo > 12.0 {
        return out;
    }
    for d in (lo.floor() as i32)..=(hi.ceil() as i32) {
        for m in 1..=9 {
            let v = f64::from(d) + f64::from(m).log10();
            if v >= lo && v <= hi {
                out.push(GridMark {
                    value: v,
                    step_size: if m == 1 { 1.0 } else { 0.1 },
                });
            }
        }
    }
    out
}

/// Axis label of log10(f): "0.1 Hz", "2 Hz" at 1, 2, 5 × 10ⁿ, blank elsewhere.
fn hz_label(mark: GridMark) -> String {
    let f = 10f64.powf(mark.value);
    let mantissa = f / 10f64.powf(f.log10().floor());
    let m = mantissa.round();
    if (mantissa - m).abs() > 0.02 || !(m == 1.0 || m == 2.0 || m == 5.0) {
        return String::new();
    }
    if f >= 1.0 {
        format!("{f:.0} Hz")
    } else {
        format!("{f:.1} Hz")
    }
}

/// Hover text: the frequency in Hz (not its log) and the value.
fn hover_label(hover: &HoverPosition<'_>, unit: &str) -> Option<String> {
    Some(match hover {
        HoverPosition::NearDataPoint {
            plot_name,
            position,
            ..
        } => format!(
            "{plot_name}\n{:.3} Hz\n{:.4}{unit}",
            10f64.powf(position.x),
            position.y
        ),
        HoverPosition::Elsewhere { position } => {
            format!("{:.3} Hz\n{:.4}{unit}", 10f64.powf(position.x), position.y)
        }
    })
}

impl FrfView {
    /// The frequency response computed for the last vehicle and speed.
    pub fn data(&self) -> Option<&FrequencyResponse> {
        self.data.as_ref()?.as_ref().ok().map(|d| &d.0)
    }

    /// The modes of the last vehicle (for the marks).
    pub fn modes(&self) -> Option<&Modes> {
        self.data.as_ref()?.as_ref().ok().map(|d| &d.1)
    }

    fn refresh(&mut self, vehicle: &Vehicle, speed_kmh: f64) {
        let key = (vehicle.clone(), speed_kmh);
        if self.key.as_ref() == Some(&key) {
            return;
        }
        self.data = Some(
            frequency_response(vehicle, speed_kmh, F_MIN, F_MAX, POINTS)
                .map(|r| (r, Modes::of(&Assembly::new(vehicle))))
                .map_err(|e| e.to_string()),
        );
        self.key = Some(key);
    }

    /// Draws the two plots.
    pub fn ui(&mut self, ui: &mut egui::Ui, vehicle: &Vehicle, scenario: &Scenario) {
        self.refresh(vehicle, scenario.speed_kmh);
        ui.horizontal_wrapped(|ui| {
            ui.label(format!(
                "Steady-state response to a sinusoidal road of unit amplitude, both tracks alike, rear axle delayed by the wheelbase at {:.0} km/h.",
                scenario.speed_kmh
            ));
            ui.checkbox(&mut self.show_wk, "overlay |Wk|");
        });
        let (fr, modes) = match &self.data {
            Some(Ok(d)) => (&d.0, &d.1),
            Some(Err(e)) => {
                ui.colored_label(ui.visuals().error_fg_color, e);
                return;
            }
            None => return,
        };
        let lx: Vec<f64> = fr.freq_hz.iter().map(|f| f.log10()).collect();
        let series =
            |ys: &[f64]| -> Vec<[f64; 2]> { lx.iter().zip(ys).map(|(&x, &y)| [x, y]).collect() };
        let top = fr
            .seat
            .iter()
            .chain(&fr.body)
            .chain(&fr.pitch_rad_per_m)
            .copied()
            .filter(|v| v.is_finite())
            .fold(1.0f64, f64::max);
        let peak_w = fr
            .seat_weighted_accel
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(0.0f64, f64::max);
        let h = (ui.available_height() * 0.5 - 30.0).clamp(180.0, 360.0);
        let marks: Vec<(f64, String)> = modes
            .modes
            .iter()
            .filter(|m| m.frequency_hz >= F_MIN && m.frequency_hz <= F_MAX)
            .map(|m| (m.frequency_hz, m.label.clone()))
            .collect();
        let label_modes = ui.available_width() >= 600.0;
        let mode_items = |plot: &mut egui_plot::PlotUi<'_>, y_top: f64| {
            for (n, (f, label)) in marks.iter().enumerate() {
                let x = f.log10();
                plot.vline(
                    VLine::new("natural frequencies", x)
                        .style(LineStyle::dashed_loose())
                        .color(egui::Color32::GRAY),
                );
                if !label_modes {
                    continue;
                }
                let y = y_top * (1.0 - 0.07 * (n % 4) as f64);
                plot.text(Text::new(
                    "natural frequencies",
                    egui_plot::PlotPoint::new(x, y),
                    format!("{label} {f:.2} Hz"),
                ));
            }
        };
        let show_wk = self.show_wk;
        // One legend above each plot, none inside (they hid the peaks); the mode labels only
        // where there is room for them to stand apart.
        let (seat_c, body_c, pitch_c, wk_c, mode_c) = (
            egui::Color32::from_rgb(213, 94, 0),
            egui::Color32::from_rgb(0, 114, 178),
            egui::Color32::from_rgb(0, 158, 115),
            egui::Color32::from_rgb(110, 110, 110),
            egui::Color32::GRAY,
        );
        let entry = |label: &str, color, dashed| LegendEntry {
            label: label.to_owned(),
            color,
            dashed,
            strong: false,
        };
        ui.label("Transmissibility");
        let mut entries = vec![
            entry("seat |z_seat/z_road|", seat_c, false),
            entry("body |z_body/z_road|", body_c, false),
            entry("pitch |θ/z_road| (rad/m)", pitch_c, false),
        ];
        if show_wk {
            entries.push(entry("|Wk| (1)", wk_c, true));
        }
        entries.push(entry("natural frequencies", mode_c, true));
        legend(ui, &entries);
        Plot::new("extras_frf_transmissibility")
            .height(h)
            .x_grid_spacer(log_axis_marks)
            .x_axis_formatter(|m, _| hz_label(m))
            .x_axis_label("frequency")
            .y_axis_label("|z / z_road| (1), pitch (rad/m)")
            .include_y(0.0)
            .include_y(top * 1.15)
            .label_formatter(|hover| hover_label(hover, ""))
            .show(ui, |plot| {
                plot.line(
                    Line::new("seat |z_seat/z_road|", PlotPoints::new(series(&fr.seat)))
                        .color(seat_c),
                );
                plot.line(
                    Line::new("body |z_body/z_road|", PlotPoints::new(series(&fr.body)))
                        .color(body_c),
                );
                plot.line(
                    Line::new(
                        "pitch |θ/z_road| (rad/m)",
                        PlotPoints::new(series(&fr.pitch_rad_per_m)),
                    )
                    .color(pitch_c),
                );
                if show_wk {
                    let wk: Vec<f64> = fr
                        .freq_hz
                        .iter()
                        .map(|&f| magnitude(Weighting::Wk, f))
                        .collect();
                    plot.line(
                        Line::new("|Wk| (1)", PlotPoints::new(series(&wk)))
                            .style(LineStyle::dashed_dense())
                            .color(wk_c),
                    );
                }
                mode_items(plot, top * 1.12);
            });
        ui.label("Seat acceleration, Wk-weighted: |Wk|·ω²·|z_seat/z_road| (m/s² per m of road)");
        let mut entries = vec![entry("seat, Wk-weighted acceleration", seat_c, false)];
        if show_wk && peak_w > 0.0 {
            entries.push(entry("|Wk| (scaled to the peak)", wk_c, true));
        }
        entries.push(entry("natural frequencies", mode_c, true));
        legend(ui, &entries);
        Plot::new("extras_frf_weighted")
            .height(h)
            .x_grid_spacer(log_axis_marks)
            .x_axis_formatter(|m, _| hz_label(m))
            .x_axis_label("frequency")
            .y_axis_label("m/s² per m")
            .include_y(0.0)
            .include_y(peak_w * 1.15)
            .label_formatter(|hover| hover_label(hover, " m/s² per m"))
            .show(ui, |plot| {
                plot.line(
                    Line::new(
                        "seat, Wk-weighted acceleration",
                        PlotPoints::new(series(&fr.seat_weighted_accel)),
                    )
                    .color(seat_c),
                );
                if show_wk && peak_w > 0.0 {
                    let wk: Vec<f64> = fr
                        .freq_hz
                        .iter()
                        .map(|&f| magnitude(Weighting::Wk, f) * peak_w)
                        .collect();
                    plot.line(
                        Line::new("|Wk| (scaled to the peak)", PlotPoints::new(series(&wk)))
                            .style(LineStyle::dashed_dense())
                            .color(wk_c),
                    );
                }
                mode_items(plot, peak_w * 1.12);
            });
    }
}
