//! The car drawn with egui's painter: side and rear views, springs, dampers, seat,
//! passenger, road, on a canvas with one scale for both axes.

use egui::{
    Align2, Color32, FontId, Pos2, Rect, Sense, Shape, Stroke, StrokeKind, Vec2, pos2, vec2,
};

use super::car_pose::{CarPose, FLOOR_BELOW_G, WHEEL_RADIUS};
use crate::app::i18n::tr;
use crate::model::vehicle::Vehicle;

/// World (x right, z up, metres) to screen, same scale on both axes, centred in `rect`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Frame {
    origin: Pos2,
    x0: f64,
    z0: f64,
    scale: f32,
}

impl Frame {
    pub(crate) fn fit(rect: Rect, x: (f64, f64), z: (f64, f64)) -> Self {
        let (w, h) = ((x.1 - x.0) as f32, (z.1 - z.0) as f32);
        let scale = (rect.width() / w).min(rect.height() / h).max(1e-3);
        let pad = vec2(rect.width() - w * scale, rect.height() - h * scale) * 0.5;
        Self {
            origin: pos2(rect.left() + pad.x, rect.bottom() - pad.y),
            x0: x.0,
            z0: z.0,
            scale,
        }
    }

    pub(crate) fn p(&self, x: f64, z: f64) -> Pos2 {
        pos2(
            self.origin.x + ((x - self.x0) as f32) * self.scale,
            self.origin.y - ((z - self.z0) as f32) * self.scale,
        )
    }

    pub(crate) fn len(&self, metres: f64) -> f32 {
        metres as f32 * self.scale
    }
}

/// Marks the centre of gravity G at `g`.
fn mark_g(painter: &egui::Painter, g: Pos2, pal: &Palette) {
    painter.circle_filled(g, 4.0, pal.line);
    painter.text(
        g + vec2(6.0, -2.0),
        Align2::LEFT_BOTTOM,
        "G",
        FontId::proportional(12.0),
        pal.line,
    );
}

/// The drawing area of a car: the side view on the left, the rear view on the right.
pub(crate) struct CarCanvas {
    /// The drawing's widget id (its text alternative goes there).
    pub id: egui::Id,
    pub painter: egui::Painter,
    pub rect: Rect,
    pub side: Rect,
    pub rear: Rect,
    pub pal: Palette,
}

impl CarCanvas {
    /// Allocates the full available width, `aspect` × width high (clamped to
    /// `min_h`..`max_h` points), with the background painted.
    pub fn allocate(ui: &mut egui::Ui, aspect: f32, min_h: f32, max_h: f32) -> Self {
        let width = ui.available_width().max(200.0);
        let height = (width * aspect).clamp(min_h, max_h);
        let (resp, painter) = ui.allocate_painter(vec2(width, height), Sense::hover());
        let rect = resp.rect;
        let pal = Palette::of(ui);
        painter.rect_filled(rect, 4.0, ui.visuals().extreme_bg_color);
        let side = Rect::from_min_max(
            rect.min,
            pos2(rect.left() + rect.width() * 0.64, rect.bottom()),
        )
        .shrink(6.0);
        let rear = Rect::from_min_max(
            pos2(rect.left() + rect.width() * 0.66, rect.top()),
            rect.max,
        )
        .shrink(6.0);
        Self {
            id: resp.id,
            painter,
            rect,
            side,
            rear,
            pal,
        }
    }
}

/// Colours of the drawing, from the current theme.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Palette {
    pub line: Color32,
    pub body: Color32,
    pub road: Color32,
    pub spring: Color32,
    pub damper: Color32,
    pub seat: Color32,
    pub person: Color32,
    /// A wheel in the air, a seat on its stop.
    pub alert: Color32,
}

impl Palette {
    pub(crate) fn of(ui: &egui::Ui) -> Self {
        let dark = ui.visuals().dark_mode;
        let line = ui.visuals().strong_text_color();
        Self {
            line,
            body: if dark {
                Color32::from_rgba_unmultiplied(90, 130, 200, 70)
            } else {
                Color32::from_rgba_unmultiplied(70, 110, 190, 50)
            },
            road: if dark {
                Color32::from_gray(80)
            } else {
                Color32::from_gray(170)
            },
            spring: Color32::from_rgb(220, 120, 40),
            damper: if dark {
                Color32::from_rgb(120, 200, 230)
            } else {
                Color32::from_rgb(30, 110, 160)
            },
            seat: Color32::from_rgb(170, 80, 160),
            alert: Color32::from_rgb(213, 94, 0),
            person: if dark {
                Color32::from_gray(210)
            } else {
                Color32::from_gray(60)
            },
        }
    }
}

/// A zig-zag spring from `a` to `b`, `width` px wide.
pub(crate) fn spring(painter: &egui::Painter, a: Pos2, b: Pos2, width: f32, stroke: Stroke) {
    let d = b - a;
    let len = d.length();
    if len < 1.0 {
        painter.line_segment([a, b], stroke);
        return;
    }
    let n = d / len;
    let perp = vec2(-n.y, n.x) * (width * 0.5);
    let coils = 6;
    let mut pts = vec![a, a + d * 0.12];
    for i in 0..(2 * coils) {
        let f = 0.12 + 0.76 * (i as f32 + 0.5) / (2 * coils) as f32;
        let side = if i % 2 == 0 { 1.0 } else { -1.0 };
        pts.push(a + d * f + perp * side);
    }
    pts.push(a + d * 0.88);
    pts.push(b);
    painter.add(Shape::line(pts, stroke));
}

/// A damper from `a` (rod end) to `b` (cylinder end), `width` px wide.
pub(crate) fn damper(painter: &egui::Painter, a: Pos2, b: Pos2, width: f32, stroke: Stroke) {
    let d = b - a;
    let len = d.length();
    if len < 1.0 {
        painter.line_segment([a, b], stroke);
        return;
    }
    let n = d / len;
    let perp = vec2(-n.y, n.x) * (width * 0.5);
    // Cylinder: the half nearest b, open towards a.
    let c0 = a + d * 0.4;
    let c1 = b - d * 0.1;
    painter.line_segment([c0 + perp, c1 + perp], stroke);
    painter.line_segment([c0 - perp, c1 - perp], stroke);
    painter.line_segment([c1 + perp, c1 - perp], stroke);
    painter.line_segment([c1, b], stroke);
    // Rod and piston.
    let piston = a + d * 0.55;
    painter.line_segment([a, piston], stroke);
    painter.line_segment([piston + perp * 0.8, piston - perp * 0.8], stroke);
}

/// The side view (seen from the left): body pitching about G, seat and passenger, front and
/// rear suspensions, wheels, and the road given by `road(x)` (exaggerated height at x m
/// ahead of G).
pub(crate) fn draw_side(
    painter: &egui::Painter,
    rect: Rect,
    v: &Vehicle,
    pose: &CarPose,
    road: &dyn Fn(f64) -> f64,
    pal: &Palette,
) -> Frame {
    let (f, r) = (v.l_front, v.l_rear);
    let xr = (-(r + 1.1), f + 1.2);
    let fr = Frame::fit(rect, xr, (-0.25, 1.75));
    side_road(painter, &fr, xr, road, pal);
    side_body(painter, &fr, v, pose, pal);
    let spring_w = fr.len(0.09).max(6.0);
    for (corner, x) in [(0usize, f), (1usize, -r)] {
        side_wheel(painter, &fr, v, pose, pal, corner, x, spring_w);
    }
    side_seat(painter, &fr, v, pose, pal, spring_w);
    fr
}

/// The road profile over `xr` (m ahead of G), filled below.
fn side_road(
    painter: &egui::Painter,
    fr: &Frame,
    xr: (f64, f64),
    road: &dyn Fn(f64) -> f64,
    pal: &Palette,
) {
    let n = 160;
    let xs: Vec<f64> = (0..=n)
        .map(|i| xr.0 + (xr.1 - xr.0) * i as f64 / n as f64)
        .collect();
    let zs: Vec<f64> = xs.iter().map(|&x| road(x)).collect();
    for i in 0..n {
        let pts = vec![
            fr.p(xs[i], zs[i]),
            fr.p(xs[i + 1], zs[i + 1]),
            fr.p(xs[i + 1], -0.25),
            fr.p(xs[i], -0.25),
        ];
        painter.add(Shape::convex_polygon(pts, pal.road, Stroke::NONE));
    }
    let profile: Vec<Pos2> = xs.iter().zip(&zs).map(|(&x, &z)| fr.p(x, z)).collect();
    painter.add(Shape::line(profile, Stroke::new(2.0, pal.line)));
}

/// The body (lower box and cabin, each convex, filled, then outlined) and G.
fn side_body(painter: &egui::Painter, fr: &Frame, v: &Vehicle, pose: &CarPose, pal: &Palette) {
    let (f, r) = (v.l_front, v.l_rear);
    let thin = Stroke::new(1.5, pal.line);
    let bp = |x: f64, dz: f64| fr.p(x, pose.body_point(x, v.l_left, dz));
    let lower = [
        (-r - 0.8, -0.32),
        (f + 0.9, -0.32),
        (f + 0.95, 0.02),
        (f + 0.4, 0.18),
        (-r - 0.75, 0.2),
    ];
    let cabin = [
        (f + 0.35, 0.18),
        (f - 0.35, 0.78),
        (-r + 0.05, 0.8),
        (-r - 0.7, 0.2),
    ];
    for shape in [&lower[..], &cabin[..]] {
        let pts: Vec<Pos2> = shape.iter().map(|&(x, dz)| bp(x, dz)).collect();
        painter.add(Shape::convex_polygon(pts.clone(), pal.body, Stroke::NONE));
        painter.add(Shape::closed_line(pts, thin));
    }
    mark_g(painter, fr.p(0.0, pose.body_point(0.0, v.l_left, 0.0)), pal);
}

/// One suspension and its wheel at `x` m ahead of G; a wheel off the road is marked.
#[allow(clippy::too_many_arguments)]
fn side_wheel(
    painter: &egui::Painter,
    fr: &Frame,
    v: &Vehicle,
    pose: &CarPose,
    pal: &Palette,
    corner: usize,
    x: f64,
    spring_w: f32,
) {
    let thin = Stroke::new(1.5, pal.line);
    let wz = pose.wheel_z[corner];
    let top = pose.body_point(x, v.l_left, -FLOOR_BELOW_G);
    spring(
        painter,
        fr.p(x - 0.08, top),
        fr.p(x - 0.08, wz),
        spring_w,
        Stroke::new(1.5, pal.spring),
    );
    damper(
        painter,
        fr.p(x + 0.08, top),
        fr.p(x + 0.08, wz),
        spring_w * 0.8,
        Stroke::new(1.5, pal.damper),
    );
    let c = fr.p(x, wz);
    let tyre = if pose.airborne[corner] {
        pal.alert
    } else {
        pal.line
    };
    painter.circle_stroke(c, fr.len(WHEEL_RADIUS), Stroke::new(3.0, tyre));
    painter.circle_stroke(c, fr.len(WHEEL_RADIUS * 0.55), thin);
    painter.circle_filled(c, 3.0, pal.line);
    if pose.airborne[corner] {
        painter.text(
            c + vec2(0.0, fr.len(WHEEL_RADIUS) + 4.0),
            Align2::CENTER_TOP,
            tr("in the air"),
            FontId::proportional(12.0),
            pal.alert,
        );
    }
}

/// The seat: base on the floor, cushion spring and damper, cushion, backrest, passenger; a
/// seat on its stop is marked.
fn side_seat(
    painter: &egui::Painter,
    fr: &Frame,
    v: &Vehicle,
    pose: &CarPose,
    pal: &Palette,
    spring_w: f32,
) {
    let xs_ = v.l_front - v.seat_from_front;
    let ys_ = v.l_left - v.seat_from_left;
    let base = pose.body_point(xs_, ys_, -FLOOR_BELOW_G);
    let cushion = pose.seat_z;
    spring(
        painter,
        fr.p(xs_ - 0.07, base),
        fr.p(xs_ - 0.07, cushion),
        spring_w * 0.8,
        Stroke::new(1.5, pal.spring),
    );
    damper(
        painter,
        fr.p(xs_ + 0.07, cushion),
        fr.p(xs_ + 0.07, base),
        spring_w * 0.6,
        Stroke::new(1.5, pal.damper),
    );
    painter.line_segment(
        [fr.p(xs_ - 0.2, base), fr.p(xs_ + 0.2, base)],
        Stroke::new(2.5, pal.line),
    );
    let cushion_rect =
        Rect::from_two_pos(fr.p(xs_ - 0.22, cushion), fr.p(xs_ + 0.22, cushion + 0.06));
    painter.rect_filled(cushion_rect, 2.0, pal.seat);
    if pose.seat_at_stop {
        painter.rect_stroke(
            cushion_rect,
            2.0,
            Stroke::new(3.0, pal.alert),
            StrokeKind::Outside,
        );
        painter.text(
            cushion_rect.right_center() + vec2(6.0, 0.0),
            Align2::LEFT_CENTER,
            tr("seat at its stop"),
            FontId::proportional(12.0),
            pal.alert,
        );
    }
    let back0 = fr.p(xs_ - 0.22, cushion + 0.06);
    let back1 = fr.p(xs_ - 0.3, cushion + 0.6);
    painter.line_segment([back0, back1], Stroke::new(fr.len(0.05).max(3.0), pal.seat));
    draw_person_side(painter, fr, xs_, cushion + 0.06, pal.person);
}

/// A seated passenger seen from the side, hips at (x, z), facing +x.
fn draw_person_side(painter: &egui::Painter, fr: &Frame, x: f64, z: f64, colour: Color32) {
    let st = Stroke::new(fr.len(0.06).max(2.0), colour);
    let hip = fr.p(x - 0.1, z + 0.05);
    let shoulder = fr.p(x - 0.16, z + 0.55);
    let knee = fr.p(x + 0.3, z + 0.08);
    let foot = fr.p(x + 0.33, z - 0.3);
    painter.line_segment([hip, shoulder], st);
    painter.line_segment([hip, knee], st);
    painter.line_segment([knee, foot], st);
    painter.line_segment([shoulder, fr.p(x + 0.2, z + 0.3)], st);
    painter.circle_filled(fr.p(x - 0.12, z + 0.7), fr.len(0.1).max(3.0), colour);
}

/// The rear view (seen from behind: the car's left on the left): body rolling about G at the
/// rear axle, rear suspensions and wheels on their own road heights, seat and passenger.
pub(crate) fn draw_rear(
    painter: &egui::Painter,
    rect: Rect,
    v: &Vehicle,
    pose: &CarPose,
    pal: &Palette,
) -> Frame {
    let (wl, wr) = (v.l_left, v.l_right);
    // Screen x = −y (y positive to the left of G).
    let fr = Frame::fit(rect, (-(wl + 0.6), wr + 0.6), (-0.25, 1.75));
    let thin = Stroke::new(1.5, pal.line);
    let x_rear = -v.l_rear;
    let bp = |y: f64, dz: f64| fr.p(-y, pose.body_point(x_rear, y, dz));

    // Ground under each rear wheel.
    for (corner, y) in [(1usize, wl), (3usize, -wr)] {
        let z = pose.road[corner];
        let a = fr.p(-y - 0.3, z);
        let b = fr.p(-y + 0.3, z);
        painter.rect_filled(Rect::from_two_pos(a, fr.p(-y + 0.3, -0.25)), 0.0, pal.road);
        painter.line_segment([a, b], Stroke::new(2.0, pal.line));
    }

    let body = [
        (wl + 0.2, -0.32),
        (-wr - 0.2, -0.32),
        (-wr - 0.2, 0.2),
        (-wr + 0.1, 0.8),
        (wl - 0.1, 0.8),
        (wl + 0.2, 0.2),
    ];
    let pts: Vec<Pos2> = body.iter().map(|&(y, dz)| bp(y, dz)).collect();
    painter.add(Shape::convex_polygon(pts.clone(), pal.body, Stroke::NONE));
    painter.add(Shape::closed_line(pts, thin));
    mark_g(painter, bp(0.0, 0.0), pal);

    let spring_w = fr.len(0.09).max(6.0);
    for (corner, y) in [(1usize, wl), (3usize, -wr)] {
        let wz = pose.wheel_z[corner];
        let inner = if y > 0.0 { -0.12 } else { 0.12 };
        let top = pose.body_point(x_rear, y + inner, -FLOOR_BELOW_G);
        spring(
            painter,
            fr.p(-(y + inner), top),
            fr.p(-(y + inner), wz),
            spring_w,
            Stroke::new(1.5, pal.spring),
        );
        let rect = Rect::from_center_size(
            fr.p(-y, wz),
            Vec2::new(fr.len(0.22), fr.len(2.0 * WHEEL_RADIUS)),
        );
        let tyre = if pose.airborne[corner] {
            pal.alert
        } else {
            pal.line
        };
        painter.rect_filled(rect, 3.0, tyre.gamma_multiply(0.6));
        painter.rect_stroke(rect, 3.0, Stroke::new(2.0, tyre), StrokeKind::Middle);
    }

    // Seat and passenger at the seat's lateral position.
    let xs_ = v.l_front - v.seat_from_front;
    let ys_ = v.l_left - v.seat_from_left;
    let base = pose.body_point(xs_, ys_, -FLOOR_BELOW_G);
    let cushion = pose.seat_z;
    spring(
        painter,
        fr.p(-ys_, base),
        fr.p(-ys_, cushion),
        spring_w * 0.8,
        Stroke::new(1.5, pal.spring),
    );
    painter.line_segment(
        [fr.p(-ys_ - 0.2, base), fr.p(-ys_ + 0.2, base)],
        Stroke::new(2.5, pal.line),
    );
    let cushion_rect = Rect::from_two_pos(
        fr.p(-ys_ - 0.22, cushion),
        fr.p(-ys_ + 0.22, cushion + 0.06),
    );
    painter.rect_filled(cushion_rect, 2.0, pal.seat);
    let st = Stroke::new(fr.len(0.06).max(2.0), pal.person);
    let hip = fr.p(-ys_, cushion + 0.1);
    let neck = fr.p(-ys_, cushion + 0.55);
    painter.line_segment([hip, neck], st);
    painter.line_segment(
        [
            fr.p(-ys_ - 0.18, cushion + 0.5),
            fr.p(-ys_ + 0.18, cushion + 0.5),
        ],
        st,
    );
    painter.circle_filled(fr.p(-ys_, cushion + 0.7), fr.len(0.1).max(3.0), pal.person);
    fr
}
