//! Text alternatives of the plots for screen readers: each plot gets a name (its title) and a
//! description in numbers — each curve's peak and its time, from the engine's run summaries,
//! and the ISO 2631-1 comfort lines where they are drawn; the frequency response's peaks and
//! natural frequencies; the tuning map's ranges, extremes and best cell; the modes; a
//! record's ISO 2631-1 figures — in egui's AccessKit output (an image node), which the page
//! mirrors.

use egui::Ui;

use super::RideLabApp;
use super::format::format_sig;
use super::runs::RunData;
use crate::analysis::comfort::Comfort;
use crate::analysis::frf::FrequencyResponse;
use crate::analysis::modes::Modes;
use crate::analysis::tune::{Best, TuneMap};
use crate::pipeline::response::RunSummary;
use crate::pipeline::simulate::COLUMNS;

/// Names plot `id` `name` and describes it with `description` (a role=img node).
pub(crate) fn expose(ui: &Ui, id: egui::Id, name: &str, description: &str) {
    ui.ctx().accesskit_node_builder(id, |b| {
        b.set_role(egui::accesskit::Role::Image);
        b.set_label(name);
        b.set_description(description);
    });
}

/// Marks the label `r` a heading of `level` (1 the page's title, 2 a panel's).
pub(super) fn heading(r: &egui::Response, level: usize) {
    r.ctx.accesskit_node_builder(r.id, |b| {
        // A label's text is its value; a heading's is its name.
        if let Some(text) = b.value().map(str::to_owned) {
            b.set_label(text);
        }
        b.set_role(egui::accesskit::Role::Heading);
        b.set_level(level);
    });
}

/// "peak 18.1 mm at 0.52 s" for column `col` of `s`, in display units (`scale`, `unit`).
fn peak_text(s: &RunSummary, col: usize, scale: f64, unit: &str) -> Option<String> {
    let p = s.peaks.get(COLUMNS[col])?;
    Some(format!(
        "peak {} {unit} at {} s",
        format_sig(scale * p.value, 3),
        format_sig(p.time, 3)
    ))
}

/// The description of a time-history plot of column `col`: the peak of each curve drawn
/// (the five speeds of the paper study, the run shown, the baseline), then `extra`.
pub(super) fn curves(
    app: &RideLabApp,
    run: &RunData,
    col: usize,
    scale: f64,
    unit: &str,
    extra: &str,
) -> String {
    let mut parts: Vec<String> = Vec::new();
    let now = run.settings.scenario.speed_kmh;
    let study = app.study.as_ref().filter(|_| app.study_mode);
    let mut current_listed = false;
    if let Some(study) = study {
        for (v, r) in &study.runs {
            if let Some(Ok(r)) = r
                && let Some(p) = peak_text(&r.summary, col, scale, unit)
            {
                let mark = if (v - now).abs() < 1e-9 {
                    current_listed = true;
                    " (the run shown)"
                } else {
                    ""
                };
                parts.push(format!("{} km/h{mark}: {p}", format_sig(*v, 4)));
            }
        }
    }
    if !current_listed && let Some(p) = peak_text(&run.summary, col, scale, unit) {
        parts.push(format!("{} km/h (the run shown): {p}", format_sig(now, 4)));
    }
    if let Some(b) = &app.baseline
        && let Some(p) = peak_text(&b.run.summary, col, scale, unit)
    {
        parts.push(format!("baseline ({}): {p}", b.label));
    }
    let mut text = parts.join("; ");
    if !extra.is_empty() {
        text += ". ";
        text += extra;
    }
    text
}

/// The comfort lines drawn on the seat's and body's accelerations: "ISO 2631-1 comfort
/// lines at 0.315, 0.5, … m/s²; the seat's a_w is 0.29 m/s², not uncomfortable".
pub(super) fn comfort_lines(run: &RunData, edges: &[f64]) -> String {
    let list: Vec<String> = edges.iter().map(|e| format_sig(*e, 3)).collect();
    let c = &run.summary.seat_comfort;
    format!(
        "ISO 2631-1 comfort lines at ±{} m/s²; the seat's weighted a_w is {} m/s², {}",
        list.join(", "),
        format_sig(c.aw_rms, 2),
        c.class.label()
    )
}

/// "peaks at 2.31 at 1.52 Hz" for `curve` of `fr`, in `unit`.
fn frf_peak(fr: &FrequencyResponse, curve: &[f64], unit: &str) -> String {
    match fr.peak(curve) {
        Some(p) => format!(
            "peak {}{unit} at {} Hz",
            format_sig(p.value, 3),
            format_sig(p.f_hz, 3)
        ),
        None => "no finite value".to_owned(),
    }
}

/// The natural frequencies marked on the frequency-response plots: "natural frequencies
/// marked at 1.2 Hz (body bounce), …".
fn mode_marks(marks: &[(f64, String)]) -> String {
    if marks.is_empty() {
        return "no natural frequency in the range shown".to_owned();
    }
    let list: Vec<String> = marks
        .iter()
        .map(|(f, label)| format!("{} Hz ({label})", format_sig(*f, 3)))
        .collect();
    format!("natural frequencies marked at {}", list.join(", "))
}

/// The descriptions of the frequency-response plots (transmissibility, the seat's weighted
/// acceleration), from `fr` and the natural frequencies `marks` (Hz, name) drawn on them.
pub(crate) fn frf(fr: &FrequencyResponse, marks: &[(f64, String)]) -> (String, String) {
    let (lo, hi) = (
        fr.freq_hz.first().copied().unwrap_or(0.0),
        fr.freq_hz.last().copied().unwrap_or(0.0),
    );
    let range = format!(
        "{} to {} Hz, log axis",
        format_sig(lo, 3),
        format_sig(hi, 3)
    );
    let modes = mode_marks(marks);
    let transmissibility = format!(
        "{range}. Seat |z_seat/z_road|: {}; body |z_body/z_road|: {}; pitch: {}; {modes}.",
        frf_peak(fr, &fr.seat, ""),
        frf_peak(fr, &fr.body, ""),
        frf_peak(fr, &fr.pitch_rad_per_m, " rad/m"),
    );
    let weighted = format!(
        "{range}. Seat Wk-weighted acceleration: {}; {modes}.",
        frf_peak(fr, &fr.seat_weighted_accel, " m/s² per m"),
    );
    (transmissibility, weighted)
}

/// The description of the seat-tuning map: what it shows and over which ranges, how much is
/// computed, its lowest and highest cells, the best within the travel limit, the seat's own
/// values (the cross).
pub(crate) fn tune_map(
    map: &TuneMap,
    metric: &str,
    unit: &str,
    best: Option<&Best>,
    seat: (f64, f64),
) -> String {
    let (n, m) = (map.k_seat.len(), map.c_seat.len());
    let axis = |a: &[f64]| {
        format!(
            "{} to {}",
            format_sig(a.first().copied().unwrap_or(0.0), 3),
            format_sig(a.last().copied().unwrap_or(0.0), 3)
        )
    };
    let mut text = format!(
        "{metric} ({unit}) over k_seat {} N/m (across, log) and c_seat {} N·s/m (up, log), \
         {n} × {m} cells",
        axis(&map.k_seat),
        axis(&map.c_seat)
    );
    let cells = map.values.iter().flatten().filter(|v| v.is_finite());
    let done = cells.clone().count();
    if done < n * m {
        text += &format!(", {done} computed so far");
    }
    let cell_text = |k: f64, c: f64, v: f64| {
        format!(
            "{} {unit} at k_seat {} N/m, c_seat {} N·s/m",
            format_sig(v, 3),
            format_sig(k, 3),
            format_sig(c, 3)
        )
    };
    if let Some(lowest) = map.best_within(f64::INFINITY) {
        text += &format!(
            ". Lowest {}",
            cell_text(lowest.k_seat, lowest.c_seat, lowest.value)
        );
    }
    if let Some(highest) = cells
        .copied()
        .fold(None, |h: Option<f64>, v| Some(h.map_or(v, |h| h.max(v))))
    {
        text += &format!("; highest {} {unit}", format_sig(highest, 3));
    }
    let limit_mm = format_sig(1000.0 * map.travel_limit, 3);
    text += &match best {
        Some(b) => format!(
            ". Best within {limit_mm} mm of seat travel (the star): {}, travel {} mm",
            cell_text(b.k_seat, b.c_seat, b.value),
            format_sig(1000.0 * b.travel, 3)
        ),
        None if done == n * m => format!(". No cell keeps the seat travel within {limit_mm} mm"),
        None => String::new(),
    };
    text += &format!(
        ". The seat now (the cross): k_seat {} N/m, c_seat {} N·s/m.",
        format_sig(seat.0, 3),
        format_sig(seat.1, 3)
    );
    text
}

/// The description of the modes view's drawing: the mode drawn, then all eight.
pub(crate) fn modes(modes: &Modes, selected: Option<usize>, animate: bool) -> String {
    let shown = match selected.and_then(|i| modes.modes.get(i).map(|m| (i, m))) {
        Some((i, m)) => format!(
            "Mode {} drawn ({}): {}, at {} Hz, ζ {}. ",
            i + 1,
            if animate {
                "oscillating, slowed"
            } else {
                "still, at its extreme"
            },
            m.label,
            format_sig(m.frequency_hz, 3),
            format_sig(m.damping_ratio, 2)
        ),
        None => "No mode selected: the car at rest. ".to_owned(),
    };
    let list: Vec<String> = modes
        .modes
        .iter()
        .enumerate()
        .map(|(i, m)| {
            format!(
                "{} {} {} Hz ζ {}",
                i + 1,
                m.label,
                format_sig(m.frequency_hz, 3),
                format_sig(m.damping_ratio, 2)
            )
        })
        .collect();
    format!("{shown}The {} modes: {}.", list.len(), list.join("; "))
}

/// The description of a Record tab plot of one axis: its ISO 2631-1 figures (the engine's
/// report of the record) and, when drawn, the model's seat beside it.
pub(crate) fn record_axis(c: &Comfort, model: Option<(f64, &Comfort)>) -> String {
    let mut text = format!(
        "Weighted r.m.s. a_w {} m/s², {}; peak |a| {} m/s²; MTVV (largest 1 s running r.m.s.) {} \
         m/s²; VDV {} m/s^1.75; ISO 2631-1 comfort bands drawn from 0.315 m/s²",
        format_sig(c.aw_rms, 3),
        c.class.label(),
        format_sig(c.peak, 3),
        format_sig(c.mtvv, 3),
        format_sig(c.vdv, 3)
    );
    if let Some((speed, m)) = model {
        text += &format!(
            ". The model's seat at {} km/h: a_w {} m/s², MTVV {} m/s², {}",
            format_sig(speed, 4),
            format_sig(m.aw_rms, 3),
            format_sig(m.mtvv, 3),
            m.class.label()
        );
    }
    text + "."
}
