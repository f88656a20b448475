//! About the model: a sketch of the 8 DOF, the assembled equations, what each parameter
//! does, the departures from the paper, and why peak and ISO-weighted readings disagree.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, StrokeKind, pos2, vec2};

use crate::app::i18n::tr;
use crate::model::vehicle::PARAMETERS;

/// A short note on what changing each parameter does to the ride.
fn effect(name: &str) -> &'static str {
    match name {
        "k_seat" => tr(
            "softer lowers the seat mode (≈ 1.6 Hz on the paper's car) and the seat's acceleration, but lets the seat travel more",
        ),
        "c_seat" => tr("damps the seat resonance; too much stiffens the cushion against shocks"),
        "m_seat" => tr("a heavier occupant lowers the seat frequency"),
        "k_front" | "k_rear" => tr(
            "sets body bounce and pitch frequencies (≈ 1–1.5 Hz); stiffer passes more road to the body",
        ),
        "c_front" | "c_rear" => {
            tr("damps body bounce and pitch; more damping transmits more above resonance")
        }
        "k_tire_front" | "k_tire_rear" => tr(
            "with the wheel mass sets wheel hop (≈ 10 Hz); stiffer tyres pass more high-frequency road",
        ),
        "c_tire_front" | "c_tire_rear" => tr("small; damps wheel hop a little"),
        "m_body" => tr("a heavier body lowers bounce frequency and is moved less by the road"),
        "m_wheel" => tr("heavier wheels (unsprung mass) lower wheel hop and worsen road holding"),
        "i_pitch" => tr("more inertia lowers the pitch frequency"),
        "i_roll" => tr("more inertia lowers the roll frequency"),
        "l_front" | "l_rear" => {
            tr("where G sits between the axles: couples bounce and pitch, sets the wheelbase delay")
        }
        "l_left" | "l_right" => tr("track width: roll stiffness grows with its square"),
        "seat_from_front" => tr("a seat far from G feels more pitch"),
        "seat_from_left" => tr("a seat off the centre line feels roll"),
        _ => "",
    }
}

/// Draws an arrow from `a` to `b` with a label at the tip.
fn arrow(painter: &egui::Painter, a: Pos2, b: Pos2, label: &str, colour: Color32) {
    painter.arrow(a, b - a, Stroke::new(2.0, colour));
    painter.text(
        b + vec2(4.0, 0.0),
        Align2::LEFT_CENTER,
        label,
        FontId::proportional(13.0),
        colour,
    );
}

/// A curved arrow (rotation) around `c`, radius `r`, from angle a0 to a1 (screen radians).
fn turn(painter: &egui::Painter, c: Pos2, r: f32, a0: f32, a1: f32, label: &str, colour: Color32) {
    let n = 16;
    let pts: Vec<Pos2> = (0..=n)
        .map(|i| {
            let a = a0 + (a1 - a0) * i as f32 / n as f32;
            c + vec2(a.cos(), a.sin()) * r
        })
        .collect();
    let tip = pts[n];
    let prev = pts[n - 2];
    painter.add(egui::Shape::line(pts, Stroke::new(2.0, colour)));
    painter.arrow(prev, (tip - prev) * 1.5, Stroke::new(2.0, colour));
    painter.text(
        tip + vec2(4.0, -4.0),
        Align2::LEFT_BOTTOM,
        label,
        FontId::proportional(13.0),
        colour,
    );
}

/// Colours of the sketch.
struct Pens {
    line: Color32,
    accent: Color32,
}

/// The sketch of the 8 DOF: a side view (seat, body, pitch, front-left and rear-left wheels)
/// and a rear view (roll, rear wheels).
fn sketch(ui: &mut egui::Ui) {
    let width = ui.available_width().clamp(320.0, 900.0);
    let (resp, painter) = ui.allocate_painter(vec2(width, 250.0), Sense::hover());
    let rect = resp.rect;
    let pens = Pens {
        line: ui.visuals().strong_text_color(),
        accent: Color32::from_rgb(220, 90, 60),
    };
    painter.rect_filled(rect, 4.0, ui.visuals().extreme_bg_color);
    let side = Rect::from_min_max(
        rect.min,
        pos2(rect.left() + rect.width() * 0.62, rect.bottom()),
    );
    let rear = Rect::from_min_max(
        pos2(rect.left() + rect.width() * 0.64, rect.top()),
        rect.max,
    );
    side_view(&painter, side, &pens);
    rear_view(&painter, rear, &pens);
    painter.text(
        rect.right_top() + vec2(-6.0, 4.0),
        Align2::RIGHT_TOP,
        tr("front wheels z_flw, z_frw likewise"),
        FontId::proportional(11.0),
        pens.line,
    );
}

/// A body outline with G marked, in `area` (fractions of it: x 0.12–0.88, y 0.3–0.62).
fn body_with_g(painter: &egui::Painter, area: Rect, g_at: f32, pens: &Pens) -> (Rect, Pos2) {
    let x = |f: f32| area.left() + area.width() * f;
    let y = |f: f32| area.top() + area.height() * f;
    let body = Rect::from_min_max(pos2(x(0.12), y(0.3)), pos2(x(0.88), y(0.62)));
    painter.rect_stroke(body, 4.0, Stroke::new(2.0, pens.line), StrokeKind::Middle);
    let g = pos2(x(g_at), y(0.5));
    painter.circle_filled(g, 4.0, pens.line);
    painter.text(
        g + vec2(6.0, 6.0),
        Align2::LEFT_TOP,
        "G",
        FontId::proportional(13.0),
        pens.line,
    );
    (body, g)
}

/// The ground line at height `y` across `area`, and the view's caption.
fn ground_and_caption(painter: &egui::Painter, area: Rect, y: f32, caption: &str, pens: &Pens) {
    painter.line_segment(
        [pos2(area.left() + 8.0, y), pos2(area.right() - 8.0, y)],
        Stroke::new(2.0, pens.line),
    );
    painter.text(
        pos2(area.center().x, area.top() + area.height() * 0.98),
        Align2::CENTER_BOTTOM,
        caption,
        FontId::proportional(11.0),
        pens.line,
    );
}

/// The side view: body, G, bounce and pitch, the seat ahead of G, the left wheels.
fn side_view(painter: &egui::Painter, side: Rect, pens: &Pens) {
    let (line, accent) = (pens.line, pens.accent);
    let st = Stroke::new(1.5, line);
    let x = |f: f32| side.left() + side.width() * f;
    let y = |f: f32| side.top() + side.height() * f;
    let (body, g) = body_with_g(painter, side, 0.52, pens);
    arrow(painter, g, g - vec2(0.0, 55.0), "z_f", accent);
    turn(painter, g, 20.0, 3.6, 5.4, tr("θ (front down +)"), accent);
    // Seat, ahead of G.
    let seat_base = pos2(x(0.66), body.top());
    let seat = Rect::from_center_size(seat_base - vec2(0.0, 38.0), vec2(36.0, 14.0));
    painter.line_segment([seat_base, seat.center_bottom()], st);
    painter.rect_filled(seat, 2.0, Color32::from_rgb(170, 80, 160));
    arrow(
        painter,
        seat.right_center(),
        seat.right_center() - vec2(-10.0, 30.0),
        tr("z_p (seat)"),
        accent,
    );
    painter.text(
        seat_base + vec2(-6.0, -12.0),
        Align2::RIGHT_CENTER,
        "k_seat, c_seat",
        FontId::proportional(11.0),
        line,
    );
    for (fx, name, sus) in [
        (0.8f32, "z_flw", "k_front, c_front"),
        (0.22, "z_rlw", "k_rear, c_rear"),
    ] {
        let c = pos2(x(fx), y(0.8));
        painter.line_segment([pos2(c.x, body.bottom()), c], st);
        painter.circle_stroke(c, 20.0, Stroke::new(2.5, line));
        painter.text(
            pos2(c.x + 6.0, (body.bottom() + c.y) * 0.5 - 10.0),
            Align2::LEFT_CENTER,
            sus,
            FontId::proportional(11.0),
            line,
        );
        arrow(
            painter,
            c + vec2(24.0, 0.0),
            c + vec2(24.0, -24.0),
            name,
            accent,
        );
        painter.line_segment([c + vec2(0.0, 20.0), c + vec2(0.0, 32.0)], st);
        painter.text(
            c + vec2(4.0, 26.0),
            Align2::LEFT_CENTER,
            "k_t, c_t",
            FontId::proportional(11.0),
            line,
        );
    }
    ground_and_caption(
        painter,
        side,
        y(0.8) + 32.0,
        tr("side view (front to the right): L_f ahead of G, L_R behind"),
        pens,
    );
}

/// The rear view: body, G, roll, the rear wheels.
fn rear_view(painter: &egui::Painter, rear: Rect, pens: &Pens) {
    let st = Stroke::new(1.5, pens.line);
    let rx = |f: f32| rear.left() + rear.width() * f;
    let ry = |f: f32| rear.top() + rear.height() * f;
    let (rbody, rg) = body_with_g(painter, rear, 0.5, pens);
    turn(
        painter,
        rg,
        20.0,
        5.8,
        3.7,
        tr("φ (left up +)"),
        pens.accent,
    );
    for (fx, name) in [(0.2f32, "z_rlw"), (0.8, "z_rrw")] {
        let c = pos2(rx(fx), ry(0.8));
        painter.line_segment([pos2(c.x, rbody.bottom()), c], st);
        painter.rect_stroke(
            Rect::from_center_size(c, vec2(14.0, 40.0)),
            3.0,
            Stroke::new(2.5, pens.line),
            StrokeKind::Middle,
        );
        arrow(
            painter,
            c + vec2(12.0, 0.0),
            c + vec2(12.0, -24.0),
            name,
            pens.accent,
        );
    }
    ground_and_caption(
        painter,
        rear,
        ry(0.8) + 20.0,
        tr("rear view: left on the left; L_l, L_r to the wheels"),
        pens,
    );
}

/// Monospaced block of text.
fn code(ui: &mut egui::Ui, text: &str) {
    let text = egui::RichText::new(text).monospace();
    // Lines kept whole where they fit; wrapped on a narrow screen (a phone) rather than cut.
    let width = egui::WidgetText::from(text.clone())
        .into_galley(
            ui,
            Some(egui::TextWrapMode::Extend),
            f32::INFINITY,
            egui::TextStyle::Monospace,
        )
        .size()
        .x;
    let mode = if width <= ui.available_width() {
        egui::TextWrapMode::Extend
    } else {
        egui::TextWrapMode::Wrap
    };
    ui.add(egui::Label::new(text).wrap_mode(mode));
}

/// Draws the whole page.
pub fn ui(ui: &mut egui::Ui) {
    egui::ScrollArea::vertical()
        .id_salt("extras_about_scroll")
        .auto_shrink([false, false])
        .show(ui, |ui| {
            ui.heading(tr("The 8-degree-of-freedom model"));
            ui.label(tr("Seat z_p, body bounce z_f at the centre of gravity G, pitch θ (front down positive), roll φ (left up positive) and the four wheels z_flw, z_rlw, z_frw, z_rrw — in this order everywhere. Motion is measured from static equilibrium."));
            sketch(ui);

            ui.heading(tr("Equations, as assembled"));
            code(ui, tr("M q'' + C q' + K q = K_g u + C_g u'       q = (z_p, z_f, θ, φ, z_flw, z_rlw, z_frw, z_rrw)\n                                           u = road heights under fl, rl, fr, rr\nM = diag(m_seat, m_body, i_pitch, i_roll, m_wheel, m_wheel, m_wheel, m_wheel)\nK = Σ_e k_e B_e^T B_e,   C = Σ_e c_e B_e^T B_e   (each spring-damper e stretches by B_e q; ' = d/dt)"));
            ui.label(tr("The stretch rows B (one per element):"));
            code(ui, tr("seat:                 [ 1, −1,  (L_f − L_psf), −(L_l − L_psl), 0, 0, 0, 0 ]\nfront-left strut:     z_f − L_f θ + L_l φ − z_flw\nrear-left strut:      z_f + L_R θ + L_l φ − z_rlw\nfront-right strut:    z_f − L_f θ − L_r φ − z_frw\nrear-right strut:     z_f + L_R θ − L_r φ − z_rrw\ntyre (each corner):   z_w − u   → adds k_t, c_t to its wheel's diagonal and to K_g, C_g"));
            ui.label(tr("M, C and K come out symmetric by construction; the paper's equations (1)–(8) are recovered term by term. Front wheels meet the road at x = v·t, the rear ones L_f + L_R later. Integration: Newmark average acceleration (γ = ½, β = ¼), unconditionally stable, no numerical damping."));

            ui.heading(tr("The parameters"));
            if ui.available_width() >= 600.0 {
                egui::Grid::new("extras_about_params").striped(true).num_columns(4).show(ui, |ui| {
                    for h in [tr("name"), tr("unit"), tr("what it is"), tr("effect")] {
                        ui.strong(h);
                    }
                    ui.end_row();
                    for p in PARAMETERS {
                        ui.monospace(p.name);
                        ui.label(p.unit);
                        ui.label(tr(p.meaning));
                        ui.add(egui::Label::new(effect(p.name)).wrap());
                        ui.end_row();
                    }
                });
            } else {
                // A phone: one parameter after the other instead of a four-column table.
                for p in PARAMETERS {
                    ui.horizontal_wrapped(|ui| {
                        ui.monospace(egui::RichText::new(p.name).strong());
                        ui.label(format!("[{}]", p.unit));
                        ui.label(tr(p.meaning));
                    });
                    ui.add(egui::Label::new(egui::RichText::new(effect(p.name)).small()).wrap());
                    ui.add_space(4.0);
                }
            }

            ui.heading(tr("Where RideLab departs from the paper"));
            for item in [
                tr("The matrices are assembled from the geometry, not typed from the printed equations, which carry typos: eq. (2) has L_l φ where L_l φ' is meant in the c_fl term; eq. (3) reads k_p(L_l − L_psf) where the assembly gives k_p(L_l − L_psl)(L_f − L_psf), and its last subscript is garbled; eq. (4) likewise has k_p(L_f − L_psl) for k_p(L_f − L_psf)(L_l − L_psl); eq. (5) has − L_l φ in the spring term but + L_l φ' in the damper term — the geometry says + for both."),
                tr("Road paper2 (eq. 10): two equal bumps 0.3 m wide and 0.05 m high, the first at 10 m and the second 3 m after the first ends (13.3 m), following eq. (9)'s pattern; the paper's text only says the amplitudes are equal and closer together."),
                tr("Table I gives the rear tyre values as \"rear left\": they apply to both rear tyres."),
                tr("The paper's force figures are inertial forces: f_seat = m_seat·z_p'', f_body = m_body·z_f'', and the moments i_pitch·θ'', i_roll·φ'' (' = d/dt). RideLab also reports each element's force and warns when a tyre would leave the ground (which the linear model cannot follow)."),
                tr("Both wheel tracks see the same profile in the paper, so roll comes only from the off-centre seat; RideLab adds one-sided bumps, potholes, steps, sines, ISO 8608 random roads and measured profiles."),
            ] {
                ui.horizontal_wrapped(|ui| {
                    ui.label("•");
                    ui.label(item);
                });
            }

            ui.heading(tr("Why the paper's comfort reading and the ISO figures disagree"));
            ui.label(tr("The paper takes the peak of the unweighted seat acceleration during a bump and reads it against the ISO 2631-1 comfort bands. Those bands are defined for a_w: the r.m.s. of the acceleration after the Wk frequency weighting, taken over the exposure. The two differ on both counts:"));
            for item in [
                tr("Weighting: Wk keeps the 4–8 Hz band where people are most sensitive and attenuates the rest, so a shock whose energy sits elsewhere (body bounce near 1 Hz, wheel hop near 10 Hz) weighs less than its raw peak suggests."),
                tr("Peak versus r.m.s.: a single bump lasts a fraction of a second; the r.m.s. over the whole run averages it with the quiet road around it, so a_w is several times smaller than the peak — and it shrinks further the longer the exposure."),
                tr("For shocks, ISO 2631-1 itself says the r.m.s. method understates the discomfort when the crest factor (peak |a_w| / a_w) exceeds 9, and asks for the vibration dose value VDV = (∫ a_w⁴ dt)^¼ (or the MTVV, the largest 1 s running r.m.s.) instead. A bump road has a high crest factor, so VDV is the figure to read — which is why the tuning map defaults to it."),
            ] {
                ui.horizontal_wrapped(|ui| {
                    ui.label("•");
                    ui.label(item);
                });
            }
            ui.label(tr("RideLab shows the paper's peak-based class (labelled as the paper's reading) beside the proper weighted figures: a_w, MTVV, crest factor, VDV and the class of a_w."));
        });
}
