//! The frequency response view: |z_seat/z_road|, |z_body/z_road|, pitch per metre of road
//! and the seat's Wk-weighted acceleration, 0.1–30 Hz on a log axis, natural frequencies marked;
//! one legend above each plot (none inside one, where it hid the peaks).

use egui_plot::{
    GridInput, GridMark, HoverPosition, Line, LineStyle, Plot, PlotPoints, Text, VLine,
};

use crate::app::i18n::{num, tr, trf};
use crate::app::legend::{LegendEntry, legend};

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
        num(&format!("{f:.1} Hz"))
    }
}

/// Hover text: the frequency in Hz (not its log) and the value (`unit` after it, already in
/// the page's language).
fn hover_label(hover: &HoverPosition<'_>, unit: &str) -> Option<String> {
    let figures = |position: &egui_plot::PlotPoint| {
        num(&format!(
            "{:.3} Hz\n{:.4}",
            10f64.powf(position.x),
            position.y
        ))
    };
    Some(match hover {
        HoverPosition::NearDataPoint {
            plot_name,
            position,
            ..
        } => format!("{plot_name}\n{}{unit}", figures(position)),
        HoverPosition::Elsewhere { position } => format!("{}{unit}", figures(position)),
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
                .map_err(|e| crate::app::i18n::error_text(&e)),
        );
        self.key = Some(key);
    }

    /// Draws the two plots.
    pub fn ui(&mut self, ui: &mut egui::Ui, vehicle: &Vehicle, scenario: &Scenario) {
        self.refresh(vehicle, scenario.speed_kmh);
        ui.horizontal_wrapped(|ui| {
            ui.label(trf(
                "Steady-state response to a sinusoidal road of unit amplitude, both tracks alike, rear axle delayed by the wheelbase at {speed} km/h.",
                &[("speed", &num(&format!("{:.0}", scenario.speed_kmh)))],
            ));
            ui.checkbox(&mut self.show_wk, tr("overlay |Wk|"));
        });
        if !vehicle.contact.is_linear() {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                tr(
                    "The frequency response is that of the linear model (the paper's tyres, no end \
                 stops): lift-off and end stops are not linear, so it leaves them out. The time \
                 histories include them.",
                ),
            );
        }
        let (fr, modes) = match &self.data {
            Some(Ok(d)) => (&d.0, &d.1),
            Some(Err(e)) => {
                ui.colored_label(ui.visuals().error_fg_color, e);
                return;
            }
            None => return,
        };
        let marks: Vec<(f64, String)> = modes
            .modes
            .iter()
            .filter(|m| m.frequency_hz >= F_MIN && m.frequency_hz <= F_MAX)
            .map(|m| (m.frequency_hz, m.label.clone()))
            .collect();
        let h = (ui.available_height() * 0.5 - 30.0).clamp(180.0, 360.0);
        // The mode labels only where there is room for them to stand apart.
        let label_modes = ui.available_width() >= 600.0;
        let marks = Marks {
            modes: &marks,
            labelled: label_modes,
        };
        let (said_t, said_w) = crate::app::describe::frf(fr, marks.modes);
        let t = transmissibility_plot(ui, fr, &marks, h, self.show_wk);
        crate::app::describe::expose(ui, t, tr("Plot of the transmissibility"), &said_t);
        let w = weighted_plot(ui, fr, &marks, h, self.show_wk);
        crate::app::describe::expose(
            ui,
            w,
            tr("Plot of the seat's Wk-weighted acceleration per metre of road"),
            &said_w,
        );
    }
}

/// The log-frequency series of `ys` against `fr`'s frequencies.
fn series(fr: &FrequencyResponse, ys: &[f64]) -> PlotPoints<'static> {
    PlotPoints::new(
        fr.freq_hz
            .iter()
            .zip(ys)
            .map(|(&f, &y)| [f.log10(), y])
            .collect(),
    )
}

/// The natural frequencies to mark, and whether there is room to label them.
struct Marks<'a> {
    modes: &'a [(f64, String)],
    labelled: bool,
}

/// The curves' colours (colour-blind-safe) and the legend entry of one.
fn seat_c() -> egui::Color32 {
    crate::app::theme::speeds()[3]
}
fn body_c() -> egui::Color32 {
    crate::app::theme::live()
}
fn pitch_c() -> egui::Color32 {
    crate::app::theme::speeds()[1]
}
fn wk_c() -> egui::Color32 {
    crate::app::theme::baseline()
}
const MODE_C: egui::Color32 = egui::Color32::GRAY;

fn entry(label: &str, color: egui::Color32, dashed: bool) -> LegendEntry {
    LegendEntry {
        label: label.to_owned(),
        color,
        dashed,
        strong: false,
    }
}

/// The natural frequencies as dashed lines with their labels (where there is room), near
/// `y_top`.
fn mode_items(plot: &mut egui_plot::PlotUi<'_>, marks: &Marks<'_>, y_top: f64) {
    for (n, (f, label)) in marks.modes.iter().enumerate() {
        let x = f.log10();
        plot.vline(
            VLine::new(tr("natural frequencies"), x)
                .style(LineStyle::dashed_loose())
                .color(MODE_C),
        );
        if !marks.labelled {
            continue;
        }
        let y = y_top * (1.0 - 0.07 * (n % 4) as f64);
        plot.text(Text::new(
            tr("natural frequencies"),
            egui_plot::PlotPoint::new(x, y),
            format!(
                "{} {}",
                super::modes::mode_label(label),
                num(&format!("{f:.2} Hz"))
            ),
        ));
    }
}

/// |Wk| at `fr`'s frequencies, times `scale`.
fn wk_line(fr: &FrequencyResponse, scale: f64) -> Vec<f64> {
    fr.freq_hz
        .iter()
        .map(|&f| magnitude(Weighting::Wk, f) * scale)
        .collect()
}

/// Seat, body and pitch transmissibility; the plot's id.
fn transmissibility_plot(
    ui: &mut egui::Ui,
    fr: &FrequencyResponse,
    marks: &Marks<'_>,
    h: f32,
    show_wk: bool,
) -> egui::Id {
    let top = fr
        .seat
        .iter()
        .chain(&fr.body)
        .chain(&fr.pitch_rad_per_m)
        .copied()
        .filter(|v| v.is_finite())
        .fold(1.0f64, f64::max);
    ui.label(tr("Transmissibility"));
    let mut entries = vec![
        entry(tr("seat |z_seat/z_road|"), seat_c(), false),
        entry(tr("body |z_body/z_road|"), body_c(), false),
        entry(tr("pitch |θ/z_road| (rad/m)"), pitch_c(), false),
    ];
    if show_wk {
        entries.push(entry("|Wk| (1)", wk_c(), true));
    }
    entries.push(entry(tr("natural frequencies"), MODE_C, true));
    legend(ui, &entries);
    Plot::new("extras_frf_transmissibility")
        .height(h)
        .x_grid_spacer(log_axis_marks)
        .x_axis_formatter(|m, _| hz_label(m))
        .x_axis_label(tr("frequency"))
        .y_axis_label(tr("|z / z_road| (1), pitch (rad/m)"))
        .include_y(0.0)
        .include_y(top * 1.15)
        .label_formatter(|hover| hover_label(hover, ""))
        .show(ui, |plot| {
            plot.line(Line::new(tr("seat |z_seat/z_road|"), series(fr, &fr.seat)).color(seat_c()));
            plot.line(Line::new(tr("body |z_body/z_road|"), series(fr, &fr.body)).color(body_c()));
            plot.line(
                Line::new(
                    tr("pitch |θ/z_road| (rad/m)"),
                    series(fr, &fr.pitch_rad_per_m),
                )
                .color(pitch_c()),
            );
            if show_wk {
                plot.line(
                    Line::new("|Wk| (1)", series(fr, &wk_line(fr, 1.0)))
                        .style(LineStyle::dashed_dense())
                        .color(wk_c()),
                );
            }
            mode_items(plot, marks, top * 1.12);
        })
        .response
        .id
}

/// The seat's Wk-weighted acceleration per metre of road; the plot's id.
fn weighted_plot(
    ui: &mut egui::Ui,
    fr: &FrequencyResponse,
    marks: &Marks<'_>,
    h: f32,
    show_wk: bool,
) -> egui::Id {
    let peak_w = fr
        .seat_weighted_accel
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    ui.label(tr(
        "Seat acceleration, Wk-weighted: |Wk|·ω²·|z_seat/z_road| (m/s² per m of road)",
    ));
    let mut entries = vec![entry(tr("seat, Wk-weighted acceleration"), seat_c(), false)];
    if show_wk && peak_w > 0.0 {
        entries.push(entry(tr("|Wk| (scaled to the peak)"), wk_c(), true));
    }
    entries.push(entry(tr("natural frequencies"), MODE_C, true));
    legend(ui, &entries);
    Plot::new("extras_frf_weighted")
        .height(h)
        .x_grid_spacer(log_axis_marks)
        .x_axis_formatter(|m, _| hz_label(m))
        .x_axis_label(tr("frequency"))
        .y_axis_label(tr("m/s² per m"))
        .include_y(0.0)
        .include_y(peak_w * 1.15)
        .label_formatter(|hover| hover_label(hover, &format!(" {}", tr("m/s² per m"))))
        .show(ui, |plot| {
            plot.line(
                Line::new(
                    tr("seat, Wk-weighted acceleration"),
                    series(fr, &fr.seat_weighted_accel),
                )
                .color(seat_c()),
            );
            if show_wk && peak_w > 0.0 {
                plot.line(
                    Line::new(
                        tr("|Wk| (scaled to the peak)"),
                        series(fr, &wk_line(fr, peak_w)),
                    )
                    .style(LineStyle::dashed_dense())
                    .color(wk_c()),
                );
            }
            mode_items(plot, marks, peak_w * 1.12);
        })
        .response
        .id
}
