//! Text alternatives of the plots for screen readers: each plot gets a name (its title) and a
//! description in numbers — each curve's peak and its time, from the engine's run summaries,
//! and the ISO 2631-1 comfort lines where they are drawn; the frequency response's peaks and
//! natural frequencies; the tuning map's ranges, extremes and best cell; the modes; a
//! record's ISO 2631-1 figures — in egui's AccessKit output (an image node), which the page
//! mirrors.

use egui::Ui;

use super::RideLabApp;
use super::format::format_sig;
use super::i18n::{num, tr, trf};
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

/// `v` to `sig` significant digits with the page's decimal mark.
fn n(v: f64, sig: usize) -> String {
    num(&format_sig(v, sig))
}

/// "peak 18.1 mm at 0.52 s" for column `col` of `s`, in display units (`scale`, `unit`).
fn peak_text(s: &RunSummary, col: usize, scale: f64, unit: &str) -> Option<String> {
    let p = s.peaks.get(COLUMNS[col])?;
    Some(trf(
        "peak {value} {unit} at {time} s",
        &[
            ("value", &n(scale * p.value, 3)),
            ("unit", &unit),
            ("time", &n(p.time, 3)),
        ],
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
                let args: &[(&str, &dyn std::fmt::Display)] = &[("speed", &n(*v, 4)), ("peak", &p)];
                parts.push(if (v - now).abs() < 1e-9 {
                    current_listed = true;
                    trf("{speed} km/h (the run shown): {peak}", args)
                } else {
                    trf("{speed} km/h: {peak}", args)
                });
            }
        }
    }
    if !current_listed && let Some(p) = peak_text(&run.summary, col, scale, unit) {
        parts.push(trf(
            "{speed} km/h (the run shown): {peak}",
            &[("speed", &n(now, 4)), ("peak", &p)],
        ));
    }
    if let Some(b) = &app.baseline
        && let Some(p) = peak_text(&b.run.summary, col, scale, unit)
    {
        parts.push(trf(
            "baseline ({label}): {peak}",
            &[("label", &b.label), ("peak", &p)],
        ));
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
    let list: Vec<String> = edges.iter().map(|e| n(*e, 3)).collect();
    let c = &run.summary.seat_comfort;
    trf(
        "ISO 2631-1 comfort lines at ±{edges} m/s²; the seat's weighted a_w is {aw} m/s², \
         {class}",
        &[
            ("edges", &list.join(", ")),
            ("aw", &n(c.aw_rms, 2)),
            ("class", &tr(c.class.label())),
        ],
    )
}

/// "peak 2.31 at 1.52 Hz" for `curve` of `fr`, in `unit` (`""`: a ratio).
fn frf_peak(fr: &FrequencyResponse, curve: &[f64], unit: &str) -> String {
    match fr.peak(curve) {
        Some(p) if unit.is_empty() => trf(
            "peak {value} at {freq} Hz",
            &[("value", &n(p.value, 3)), ("freq", &n(p.f_hz, 3))],
        ),
        Some(p) => trf(
            "peak {value} {unit} at {freq} Hz",
            &[
                ("value", &n(p.value, 3)),
                ("unit", &unit),
                ("freq", &n(p.f_hz, 3)),
            ],
        ),
        None => tr("no finite value").to_owned(),
    }
}

/// The natural frequencies marked on the frequency-response plots: "natural frequencies
/// marked at 1.2 Hz (body bounce), …".
fn mode_marks(marks: &[(f64, String)]) -> String {
    if marks.is_empty() {
        return tr("no natural frequency in the range shown").to_owned();
    }
    let list: Vec<String> = marks
        .iter()
        .map(|(f, label)| format!("{} Hz ({label})", n(*f, 3)))
        .collect();
    trf(
        "natural frequencies marked at {list}",
        &[("list", &list.join(", "))],
    )
}

/// The descriptions of the frequency-response plots (transmissibility, the seat's weighted
/// acceleration), from `fr` and the natural frequencies `marks` (Hz, name) drawn on them.
pub(crate) fn frf(fr: &FrequencyResponse, marks: &[(f64, String)]) -> (String, String) {
    let (lo, hi) = (
        fr.freq_hz.first().copied().unwrap_or(0.0),
        fr.freq_hz.last().copied().unwrap_or(0.0),
    );
    let range = trf(
        "{lo} to {hi} Hz, log axis",
        &[("lo", &n(lo, 3)), ("hi", &n(hi, 3))],
    );
    let modes = mode_marks(marks);
    let transmissibility = trf(
        "{range}. Seat |z_seat/z_road|: {seat}; body |z_body/z_road|: {body}; pitch: {pitch}; \
         {modes}.",
        &[
            ("range", &range),
            ("seat", &frf_peak(fr, &fr.seat, "")),
            ("body", &frf_peak(fr, &fr.body, "")),
            ("pitch", &frf_peak(fr, &fr.pitch_rad_per_m, "rad/m")),
            ("modes", &modes),
        ],
    );
    let weighted = trf(
        "{range}. Seat Wk-weighted acceleration: {peak}; {modes}.",
        &[
            ("range", &range),
            (
                "peak",
                &frf_peak(fr, &fr.seat_weighted_accel, tr("m/s² per m")),
            ),
            ("modes", &modes),
        ],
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
    let (rows, cols) = (map.k_seat.len(), map.c_seat.len());
    let axis = |a: &[f64]| {
        trf(
            "{lo} to {hi}",
            &[
                ("lo", &n(a.first().copied().unwrap_or(0.0), 3)),
                ("hi", &n(a.last().copied().unwrap_or(0.0), 3)),
            ],
        )
    };
    let cells = map.values.iter().flatten().filter(|v| v.is_finite());
    let done = cells.clone().count();
    let (k_axis, c_axis) = (axis(&map.k_seat), axis(&map.c_seat));
    let args: &[(&str, &dyn std::fmt::Display)] = &[
        ("metric", &metric),
        ("unit", &unit),
        ("k", &k_axis),
        ("c", &c_axis),
        ("n", &rows),
        ("m", &cols),
        ("done", &done),
    ];
    let mut text = if done < rows * cols {
        trf(
            "{metric} ({unit}) over k_seat {k} N/m (across, log) and c_seat {c} N·s/m (up, log), \
             {n} × {m} cells, {done} computed so far",
            args,
        )
    } else {
        trf(
            "{metric} ({unit}) over k_seat {k} N/m (across, log) and c_seat {c} N·s/m (up, log), \
             {n} × {m} cells",
            args,
        )
    };
    let cell_text = |k: f64, c: f64, v: f64| {
        trf(
            "{value} {unit} at k_seat {k} N/m, c_seat {c} N·s/m",
            &[
                ("value", &n(v, 3)),
                ("unit", &unit),
                ("k", &n(k, 3)),
                ("c", &n(c, 3)),
            ],
        )
    };
    if let Some(lowest) = map.best_within(f64::INFINITY) {
        text += ". ";
        text += &trf(
            "Lowest {cell}",
            &[(
                "cell",
                &cell_text(lowest.k_seat, lowest.c_seat, lowest.value),
            )],
        );
    }
    if let Some(highest) = cells
        .copied()
        .fold(None, |h: Option<f64>, v| Some(h.map_or(v, |h| h.max(v))))
    {
        text += "; ";
        text += &trf(
            "highest {value} {unit}",
            &[("value", &n(highest, 3)), ("unit", &unit)],
        );
    }
    let limit_mm = n(1000.0 * map.travel_limit, 3);
    match best {
        Some(b) => {
            text += ". ";
            text += &trf(
                "Best within {limit} mm of seat travel (the star): {cell}, travel {travel} mm",
                &[
                    ("limit", &limit_mm),
                    ("cell", &cell_text(b.k_seat, b.c_seat, b.value)),
                    ("travel", &n(1000.0 * b.travel, 3)),
                ],
            );
        }
        None if done == rows * cols => {
            text += ". ";
            text += &trf(
                "No cell keeps the seat travel within {limit} mm",
                &[("limit", &limit_mm)],
            );
        }
        None => {}
    }
    text += ". ";
    text += &trf(
        "The seat now (the cross): k_seat {k} N/m, c_seat {c} N·s/m.",
        &[("k", &n(seat.0, 3)), ("c", &n(seat.1, 3))],
    );
    text
}

/// The description of the modes view's drawing: the mode drawn, then all eight.
pub(crate) fn modes(modes: &Modes, selected: Option<usize>, animate: bool) -> String {
    let shown = match selected.and_then(|i| modes.modes.get(i).map(|m| (i, m))) {
        Some((i, m)) => {
            let args: &[(&str, &dyn std::fmt::Display)] = &[
                ("n", &(i + 1)),
                ("label", &super::i18n::labels::mode_label(&m.label)),
                ("freq", &n(m.frequency_hz, 3)),
                ("zeta", &n(m.damping_ratio, 2)),
            ];
            if animate {
                trf(
                    "Mode {n} drawn (oscillating, slowed): {label}, at {freq} Hz, ζ {zeta}.",
                    args,
                )
            } else {
                trf(
                    "Mode {n} drawn (still, at its extreme): {label}, at {freq} Hz, ζ {zeta}.",
                    args,
                )
            }
        }
        None => tr("No mode selected: the car at rest.").to_owned(),
    };
    let list: Vec<String> = modes
        .modes
        .iter()
        .enumerate()
        .map(|(i, m)| {
            format!(
                "{} {} {} Hz ζ {}",
                i + 1,
                super::i18n::labels::mode_label(&m.label),
                n(m.frequency_hz, 3),
                n(m.damping_ratio, 2)
            )
        })
        .collect();
    let all = trf(
        "The {n} modes: {list}.",
        &[("n", &list.len()), ("list", &list.join("; "))],
    );
    format!("{shown} {all}")
}

/// The description of a Record tab plot of one axis: its ISO 2631-1 figures (the engine's
/// report of the record) and, when drawn, the model's seat beside it.
pub(crate) fn record_axis(c: &Comfort, model: Option<(f64, &Comfort)>) -> String {
    let mut text = trf(
        "Weighted r.m.s. a_w {aw} m/s², {class}; peak |a| {peak} m/s²; MTVV (largest 1 s running \
         r.m.s.) {mtvv} m/s²; VDV {vdv} m/s^1.75; ISO 2631-1 comfort bands drawn from 0.315 m/s²",
        &[
            ("aw", &n(c.aw_rms, 3)),
            ("class", &tr(c.class.label())),
            ("peak", &n(c.peak, 3)),
            ("mtvv", &n(c.mtvv, 3)),
            ("vdv", &n(c.vdv, 3)),
        ],
    );
    if let Some((speed, m)) = model {
        text += ". ";
        text += &trf(
            "The model's seat at {speed} km/h: a_w {aw} m/s², MTVV {mtvv} m/s², {class}",
            &[
                ("speed", &n(speed, 4)),
                ("aw", &n(m.aw_rms, 3)),
                ("mtvv", &n(m.mtvv, 3)),
                ("class", &tr(m.class.label())),
            ],
        );
    }
    text + "."
}

/// The animated car's drawing in numbers at its time: the seat's, the body's, pitch and roll
/// (real, not exaggerated), the wheels in the air and the seat on its stop, the factor drawn.
pub(crate) fn car(pose: &crate::app::extras::car_pose::CarPose, speed_kmh: Option<f64>) -> String {
    let e = if pose.exaggeration > 0.0 {
        pose.exaggeration
    } else {
        1.0
    };
    let mm = |q: f64| n(q / e * 1000.0, 3);
    let deg = |q: f64| n((q / e).to_degrees(), 3);
    let mut s = trf(
        "The car at t = {t} s: seat {seat} mm, body {body} mm, pitch {pitch}°, roll {roll}° (from rest; drawn with motions × {factor}).",
        &[
            ("t", &num(&format!("{:.3}", pose.time_s))),
            ("seat", &mm(pose.q[0])),
            ("body", &mm(pose.q[1])),
            ("pitch", &deg(pose.q[2])),
            ("roll", &deg(pose.q[3])),
            ("factor", &n(e, 3)),
        ],
    );
    if let Some(v) = speed_kmh {
        s.push(' ');
        s.push_str(&trf("Speed {speed} km/h.", &[("speed", &n(v, 3))]));
    }
    let up: Vec<String> = crate::model::vehicle::CORNERS
        .iter()
        .zip(pose.airborne)
        .filter(|(_, a)| *a)
        .map(|(c, _)| format!("wheel_{c}"))
        .collect();
    s.push(' ');
    if up.is_empty() {
        s.push_str(tr("Every wheel on the road."));
    } else {
        s.push_str(&trf(
            "Off the road: {wheels}.",
            &[("wheels", &up.join(", "))],
        ));
    }
    if pose.seat_at_stop {
        s.push(' ');
        s.push_str(tr("The seat is on its end stop."));
    }
    s
}
