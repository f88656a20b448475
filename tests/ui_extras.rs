//! The extras views (seat-tuning map, frequency response, modes, animated car, about) driven
//! headless with egui_kittest: the map's best cell against a brute-force search, a click on a
//! cell, the time scrubber moving the car, the frequency response and mode labels, and every
//! view drawn with a default and an extreme vehicle.
#![cfg(all(feature = "app", not(target_arch = "wasm32")))]

use egui::{Event, Modifiers, PointerButton, Role, vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use proptest::prelude::*;
use ridelab::analysis::tune::TuneSettings;
use ridelab::app::extras::{
    CarView, ContactMarks, Extras, ExtrasAction, car_pose, car_pose::G_HEIGHT, cell_at, cell_rect,
};
use ridelab::model::contact::TyreContact;
use ridelab::model::vehicle::{Param, Vehicle};
use ridelab::pipeline::response::Response;
use ridelab::pipeline::scenario::Scenario;
use ridelab::pipeline::simulate::COL_X;
use ridelab::pipeline::study::{simulate, summarize};
use ridelab::road::{RoadKind, RoadSpec};

struct TuneState {
    extras: Extras,
    vehicle: Vehicle,
    scenario: Scenario,
    actions: Vec<ExtrasAction>,
}

fn tune_harness(state: TuneState) -> Harness<'static, TuneState> {
    Harness::builder()
        .with_size(vec2(1100.0, 900.0))
        .build_ui_state(
            |ui, s: &mut TuneState| {
                let acts = s.extras.tune_ui(ui, &s.vehicle, &s.scenario);
                s.actions.extend(acts);
            },
            state,
        )
}

/// A short scenario (the paper's first road at 120 km/h) to keep debug-build runs quick.
fn quick_scenario() -> Scenario {
    Scenario::new(RoadSpec::new(RoadKind::Paper1), 120.0)
}

/// Steps the harness until its map is complete; the frames it took.
fn complete(h: &mut Harness<'static, TuneState>) -> usize {
    let mut frames = 0;
    while !h.state().extras.tune.is_done() {
        h.step();
        frames += 1;
        assert!(frames < 200, "the map did not complete");
    }
    frames
}

fn small_extras(grid: usize) -> Extras {
    let mut extras = Extras::default();
    extras.tune.settings.grid = grid;
    extras
}

#[test]
fn best_cell_agrees_with_brute_force() {
    let vehicle = Vehicle::paper();
    let scenario = quick_scenario();
    let settings = TuneSettings {
        grid: 6,
        ..TuneSettings::default()
    };
    // Brute force over the same grid, straight from the engine.
    let ks = settings.axis(settings.k_range);
    let cs = settings.axis(settings.c_range);
    let mut cells = Vec::new();
    for &k in &ks {
        for &c in &cs {
            let v = vehicle.clone().with(Param::KSeat, k).with(Param::CSeat, c);
            let r = summarize(&v, &scenario).expect("run");
            cells.push((k, c, r.seat_comfort.vdv, r.seat_travel));
        }
    }
    // A travel limit at the median travel, so that the limit excludes half the cells.
    let mut travels: Vec<f64> = cells.iter().map(|c| c.3).collect();
    travels.sort_by(f64::total_cmp);
    let limit = travels[travels.len() / 2];
    let unconstrained = cells
        .iter()
        .min_by(|a, b| a.2.total_cmp(&b.2))
        .copied()
        .unwrap();
    let expected = cells
        .iter()
        .filter(|c| c.3 <= limit)
        .min_by(|a, b| a.2.total_cmp(&b.2))
        .copied()
        .expect("an allowed cell");

    let mut extras = small_extras(6);
    extras.tune.settings.travel_limit = limit;
    let mut h = tune_harness(TuneState {
        extras,
        vehicle: vehicle.clone(),
        scenario,
        actions: Vec::new(),
    });
    let frames = complete(&mut h);
    assert!(
        frames > 2,
        "the map should be spread over frames, took {frames}"
    );
    h.step();
    let best = h.state().extras.tune.best().expect("a best cell");
    assert_eq!(best.k_seat, expected.0);
    assert_eq!(best.c_seat, expected.1);
    assert!((best.value - expected.2).abs() <= 1e-12 * expected.2.abs());
    assert!(best.travel <= limit);
    // The view must print the best cell's values.
    let text = format!(
        "k_seat = {:.0} N/m, c_seat = {:.0} N·s/m",
        expected.0, expected.1
    );
    assert!(
        h.query_by_label_contains(&text).is_some(),
        "best cell text missing: {text}"
    );
    // The edge warning, from the brute force's indices: shown exactly when the best cell is on
    // the grid's edge, naming the axis and the end to widen.
    let i = ks.iter().position(|&k| k == expected.0).unwrap();
    let j = cs.iter().position(|&c| c == expected.1).unwrap();
    let ends = |at: usize, n: usize| match at {
        0 => Some("low"),
        x if x + 1 == n => Some("high"),
        _ => None,
    };
    let mut named = Vec::new();
    if let Some(e) = ends(i, ks.len()) {
        named.push(format!("k_seat is at the {e} end of its range"));
    }
    if let Some(e) = ends(j, cs.len()) {
        named.push(format!("c_seat is at the {e} end of its range"));
    }
    let warning = h.query_by_label_contains("lies on the edge of the grid");
    assert_eq!(
        warning.is_some(),
        !named.is_empty(),
        "cell ({i}, {j}): {named:?}"
    );
    for n in &named {
        assert!(
            h.query_by_label_contains(n).is_some(),
            "edge warning does not say {n:?}"
        );
    }
    // And report whether the limit mattered (it should with the median as the limit, unless
    // the unconstrained optimum happens to be allowed too).
    if unconstrained.3 > limit {
        assert_ne!(
            (best.k_seat, best.c_seat),
            (unconstrained.0, unconstrained.1)
        );
    }
}

fn click_at(h: &mut Harness<'_, TuneState>, pos: egui::Pos2) {
    h.event(Event::PointerMoved(pos));
    for pressed in [true, false] {
        h.event(Event::PointerButton {
            pos,
            button: PointerButton::Primary,
            pressed,
            modifiers: Modifiers::default(),
        });
    }
    h.step();
}

#[test]
fn clicking_a_cell_sets_its_k_and_c() {
    let settings = TuneSettings {
        grid: 6,
        ..TuneSettings::default()
    };
    let ks = settings.axis(settings.k_range);
    let cs = settings.axis(settings.c_range);
    let mut h = tune_harness(TuneState {
        extras: small_extras(6),
        vehicle: Vehicle::paper(),
        scenario: quick_scenario(),
        actions: Vec::new(),
    });
    h.step();
    h.step();
    assert!(h.state().actions.is_empty());
    for (i, j) in [(4usize, 1usize), (0, 5)] {
        let rect = h.state().extras.tune.map_rect().expect("map drawn");
        let target = cell_rect(rect, 6, i, j).center();
        h.state_mut().actions.clear();
        click_at(&mut h, target);
        h.step();
        let got = h.state().actions.clone();
        assert_eq!(
            got,
            vec![
                ExtrasAction::SetVehicle {
                    param: Param::KSeat,
                    value: ks[i]
                },
                ExtrasAction::SetVehicle {
                    param: Param::CSeat,
                    value: cs[j]
                },
            ],
            "cell ({i}, {j})"
        );
    }
}

struct CarState {
    extras: Extras,
    vehicle: Vehicle,
    response: Response,
    time_s: f64,
}

/// x_body at time t by linear interpolation of the stored rows (written independently of
/// the view).
fn body_at(r: &Response, t: f64) -> f64 {
    let k = (t / r.dt).floor() as usize;
    let k = k.min(r.len() - 2);
    let f = (t - r.row(k)[0]) / (r.row(k + 1)[0] - r.row(k)[0]);
    r.row(k)[COL_X + 1] * (1.0 - f) + r.row(k + 1)[COL_X + 1] * f
}

#[test]
fn scrubber_moves_the_car() {
    let vehicle = Vehicle::paper();
    let (_, response, _) = simulate(&vehicle, &Scenario::default()).expect("run");
    // The time of the largest body motion, between two rows.
    let (imax, _) = response
        .column(COL_X + 1)
        .enumerate()
        .fold(
            (0, 0.0f64),
            |a, (i, x)| if x.abs() > a.1 { (i, x.abs()) } else { a },
        );
    let t1 = (imax as f64 + 0.4) * response.dt;
    let mut h = Harness::builder()
        .with_size(vec2(1100.0, 700.0))
        .build_ui_state(
            |ui, s: &mut CarState| {
                let mut t = s.time_s;
                s.extras.car_ui(ui, &s.vehicle, &s.response, &mut t);
                s.time_s = t;
            },
            CarState {
                extras: Extras::default(),
                vehicle: vehicle.clone(),
                response,
                time_s: 0.0,
            },
        );
    h.step();
    let rest = h.state().extras.car.last_pose().expect("drawn");
    assert_eq!(rest.body_z, G_HEIGHT);
    let e = h.state().extras.car.exaggeration;
    assert!(
        h.query_by_label_contains(&format!("motions × {e:.0}"))
            .is_none(),
        "the factor is painted, not a widget"
    );

    h.get_by_role_and_label(Role::Slider, "time (s)")
        .set_value_accesskit(t1);
    h.step();
    h.step();
    let s = h.state();
    // The slider writes the time (to its display resolution of 1 ms).
    assert!(
        (s.time_s - t1).abs() < 1e-3,
        "time_s = {} want {t1}",
        s.time_s
    );
    let t1 = s.time_s;
    let pose = s.extras.car.last_pose().expect("drawn");
    let want = G_HEIGHT + e * body_at(&s.response, t1);
    assert!(
        (pose.body_z - want).abs() < 1e-9,
        "drawn body at {} m, response says {want} m",
        pose.body_z
    );
    assert!(
        (pose.body_z - rest.body_z).abs() > 1e-3,
        "the car did not move"
    );
    // The pub geometry function agrees with what was drawn.
    assert_eq!(car_pose(&s.vehicle, &s.response, t1, e), pose);
    // The drawing says the same in numbers: the body's real motion (not the exaggerated one)
    // at that time, in mm to 3 significant digits.
    let node = h.get_by_role_and_label(Role::Image, "Drawing of the car");
    let said = node.accesskit_node().description().unwrap_or_default();
    let body = said
        .split_once("body ")
        .and_then(|(_, r)| r.split(' ').next())
        .and_then(|v| v.parse::<f64>().ok())
        .unwrap_or_else(|| panic!("no body figure in {said}"));
    let want_mm = body_at(&h.state().response, t1) * 1000.0;
    assert!(
        (body - want_mm).abs() <= 5e-3 * want_mm.abs(),
        "{said} vs {want_mm} mm"
    );
    assert!(said.contains("Every wheel on the road."), "{said}");
}

#[test]
fn frequency_response_and_mode_labels() {
    struct S {
        extras: Extras,
        vehicle: Vehicle,
        scenario: Scenario,
    }
    let mut h = Harness::builder()
        .with_size(vec2(1100.0, 1400.0))
        .build_ui_state(
            |ui, s: &mut S| {
                s.extras.frf_ui(ui, &s.vehicle, &s.scenario);
                s.extras.modes_ui(ui, &s.vehicle);
            },
            S {
                extras: Extras::default(),
                vehicle: Vehicle::paper(),
                scenario: Scenario::default(),
            },
        );
    h.step();
    let fr = h.state().extras.frf.data().expect("computed");
    assert!((fr.freq_hz[0] - 0.1).abs() < 1e-12);
    assert!((fr.seat[0] - 1.0).abs() < 0.02, "seat {}", fr.seat[0]);
    assert!((fr.body[0] - 1.0).abs() < 0.02, "body {}", fr.body[0]);
    assert!((fr.freq_hz.last().unwrap() - 30.0).abs() < 1e-9);
    let modes = h.state().extras.modes.modes().expect("computed");
    let labels: Vec<&str> = modes.modes.iter().map(|m| m.label.as_str()).collect();
    assert_eq!(labels.len(), 8);
    for want in ["body bounce", "pitch", "roll", "seat"] {
        assert!(labels.contains(&want), "{want} missing from {labels:?}");
        assert!(
            h.query_by_label(want).is_some(),
            "{want} not shown in the table"
        );
    }
    assert!(
        labels.iter().any(|l| l.starts_with("wheel hop")),
        "no wheel hop in {labels:?}"
    );
    // Selecting a row animates: the view asks for repaints.
    h.get_by_label("pitch").click();
    h.step();
    let sel = h.state().extras.modes.selected.expect("selected");
    assert_eq!(modes_label(&h.state().extras, sel), "pitch");
}

fn modes_label(extras: &Extras, i: usize) -> String {
    extras.modes.modes().unwrap().modes[i].label.clone()
}

fn draw_everything(vehicle: Vehicle, scenario: Scenario, response: Response) {
    struct S {
        extras: Extras,
        vehicle: Vehicle,
        scenario: Scenario,
        response: Response,
        time_s: f64,
    }
    let mut h = Harness::builder()
        .with_size(vec2(1000.0, 4000.0))
        .build_ui_state(
            |ui, s: &mut S| {
                let _ = s.extras.tune_ui(ui, &s.vehicle, &s.scenario);
                s.extras.frf_ui(ui, &s.vehicle, &s.scenario);
                s.extras.modes_ui(ui, &s.vehicle);
                let mut t = s.time_s;
                s.extras.car_ui(ui, &s.vehicle, &s.response, &mut t);
                s.time_s = t + 0.01;
                s.extras.about_ui(ui);
            },
            S {
                extras: small_extras(4),
                vehicle,
                scenario,
                response,
                time_s: 0.0,
            },
        );
    h.state_mut().extras.car.playing = true;
    for _ in 0..4 {
        h.step();
    }
}

#[test]
fn every_view_draws_without_panic() {
    let v = Vehicle::paper();
    let s = quick_scenario();
    let (_, r, _) = simulate(&v, &s).expect("run");
    draw_everything(v.clone(), s.clone(), r);
    // An extreme car: no damping anywhere, a very stiff seat, a light body, geometry at its
    // limits; with an empty response.
    let extreme = Vehicle::paper()
        .with(Param::KSeat, 100_000.0)
        .with(Param::CSeat, 0.0)
        .with(Param::CFront, 0.0)
        .with(Param::CRear, 0.0)
        .with(Param::CTireFront, 0.0)
        .with(Param::CTireRear, 0.0)
        .with(Param::MBody, 300.0)
        .with(Param::MWheel, 200.0)
        .with(Param::LFront, 0.3)
        .with(Param::LRear, 3.0)
        .with(Param::SeatFromFront, 0.0)
        .with(Param::SeatFromLeft, 0.0)
        .with(Param::KTireFront, 1_000_000.0);
    draw_everything(
        extreme.clone(),
        Scenario::new(RoadSpec::new(RoadKind::Paper2), 180.0),
        Response::default(),
    );
    let (_, r, _) = simulate(&extreme, &s).expect("run");
    draw_everything(extreme, s, r);
}

proptest! {
    #[test]
    fn cell_at_inverts_cell_rect(
        x in 0.0f32..500.0, y in 0.0f32..500.0, w in 50.0f32..900.0, h in 50.0f32..900.0,
        grid in 2usize..64, a in 0usize..64, b in 0usize..64,
    ) {
        let (i, j) = (a % grid, b % grid);
        let rect = egui::Rect::from_min_size(egui::pos2(x, y), vec2(w, h));
        let c = cell_rect(rect, grid, i, j);
        prop_assert!(rect.expand(1e-3).contains_rect(c));
        prop_assert_eq!(cell_at(rect, grid, c.center()), Some((i, j)));
    }
}

#[test]
fn the_animation_shows_a_wheel_in_the_air_and_the_seat_on_its_stop() {
    let mut vehicle = Vehicle::paper();
    vehicle.contact.tyre_contact = TyreContact::Liftoff;
    vehicle.contact.seat_stroke = Some(0.01);
    let (_, response, summary) = simulate(&vehicle, &Scenario::default()).expect("run");
    let flight = summary.airborne_intervals.wheel_fl[0];
    let stop = summary.end_stop_intervals.seat[0];
    let marks = ContactMarks::of(&summary);
    let mut h = Harness::builder()
        .with_size(vec2(1100.0, 700.0))
        .build_ui_state(
            |ui, s: &mut CarState| {
                let mut t = s.time_s;
                s.extras.car_ui(ui, &s.vehicle, &s.response, &mut t);
                s.time_s = t;
            },
            CarState {
                extras: {
                    let mut car = CarView::default();
                    car.marks = marks;
                    Extras {
                        car,
                        ..Extras::default()
                    }
                },
                vehicle,
                response,
                time_s: 0.5 * (flight[0] + flight[1]),
            },
        );
    h.step();
    let pose = h.state().extras.car.last_pose().expect("drawn");
    assert!(pose.airborne[0], "wheel_fl flies during {flight:?}");
    h.state_mut().time_s = 0.5 * (stop[0] + stop[1]);
    h.step();
    let pose = h.state().extras.car.last_pose().expect("drawn");
    assert!(pose.seat_at_stop, "the seat is on its stop during {stop:?}");
    // Before the bump: on the road, off the stops.
    h.state_mut().time_s = 0.05;
    h.step();
    let pose = h.state().extras.car.last_pose().expect("drawn");
    assert!(!pose.airborne.iter().any(|a| *a) && !pose.seat_at_stop);
}

#[test]
fn the_keyboard_chooses_a_cell_and_enter_uses_it() {
    let settings = TuneSettings {
        grid: 6,
        ..TuneSettings::default()
    };
    let (ks, cs) = (
        settings.axis(settings.k_range),
        settings.axis(settings.c_range),
    );
    let vehicle = Vehicle::paper();
    // The first chosen cell: the one nearest the current setting on the log axes.
    let nearest = |v: f64, axis: &[f64]| {
        let u = (v / axis[0]).ln() / (axis[5] / axis[0]).ln() * 5.0;
        u.round().clamp(0.0, 5.0) as usize
    };
    let (i0, j0) = (nearest(vehicle.k_seat, &ks), nearest(vehicle.c_seat, &cs));
    assert!(
        i0 + 2 <= 5 && j0 < 5,
        "the test moves right twice and up once"
    );
    let mut h = tune_harness(TuneState {
        extras: small_extras(6),
        vehicle,
        scenario: quick_scenario(),
        actions: Vec::new(),
    });
    for _ in 0..4 {
        h.step();
    }
    let map = || "Seat tuning map: ";
    h.get_by_label_contains(map()).focus();
    h.step();
    for key in [
        egui::Key::ArrowRight,
        egui::Key::ArrowRight,
        egui::Key::ArrowUp,
    ] {
        h.key_press(key);
        h.step();
    }
    // The map's name says the chosen cell.
    let name = h
        .get_by_label_contains(map())
        .accesskit_node()
        .label()
        .unwrap_or_default();
    assert!(
        name.contains(&format!(
            "k_seat {:.0} N/m, c_seat {:.0} N·s/m",
            ks[i0 + 2],
            cs[j0 + 1]
        )),
        "{name}"
    );
    assert_eq!(
        h.get_by_label_contains(map()).accesskit_node().role(),
        Role::Button
    );
    assert!(h.state().actions.is_empty(), "choosing is not using");
    h.key_press(egui::Key::Enter);
    h.step();
    assert_eq!(
        h.state().actions,
        vec![
            ExtrasAction::SetVehicle {
                param: Param::KSeat,
                value: ks[i0 + 2]
            },
            ExtrasAction::SetVehicle {
                param: Param::CSeat,
                value: cs[j0 + 1]
            },
        ]
    );
    // Home and End: the softest and the stiffest seat of the map, the damping kept.
    for (key, i) in [(egui::Key::Home, 0), (egui::Key::End, 5)] {
        h.state_mut().actions.clear();
        h.key_press(key);
        h.step();
        h.key_press(egui::Key::Enter);
        h.step();
        assert_eq!(
            h.state().actions.first(),
            Some(&ExtrasAction::SetVehicle {
                param: Param::KSeat,
                value: ks[i]
            }),
            "{key:?}"
        );
    }
}

#[test]
fn the_tuning_tab_says_how_many_cells_were_refused_and_why() {
    // A conditionally stable Newmark member (β < γ/2) at a fixed step: the stiffest seats
    // make the fastest mode too fast for the step, and their cells are refused. The tab must
    // say so, not leave the blank cells unexplained.
    let vehicle = Vehicle::paper();
    let mut scenario = Scenario::default().with_dt(0.02).with_newmark(0.5, 0.01);
    scenario.duration = Some(2.0);
    let mut extras = small_extras(4);
    extras.tune.settings.k_range = (2000.0, 2e6);
    extras.tune.settings.c_range = (100.0, 4000.0);
    // Which cells the engine refuses, one run each.
    let s = &extras.tune.settings;
    let refused = s
        .axis(s.k_range)
        .iter()
        .flat_map(|&k| s.axis(s.c_range).into_iter().map(move |c| (k, c)))
        .filter(|&(k, c)| {
            let v = vehicle.clone().with(Param::KSeat, k).with(Param::CSeat, c);
            summarize(&v, &scenario).is_err()
        })
        .count();
    assert!(refused > 0 && refused < 16, "{refused} refused");
    let mut h = tune_harness(TuneState {
        extras,
        vehicle,
        scenario,
        actions: Vec::new(),
    });
    complete(&mut h);
    h.step();
    let node = h.get_by_label_contains("cells refused (left blank)");
    let ak = node.accesskit_node();
    let line = ak.label().or_else(|| ak.value()).unwrap_or_default();
    assert!(
        line.starts_with(&format!(
            "{refused} of 16 cells refused (left blank); the first: dt: "
        )),
        "{line}"
    );
    assert!(line.contains("only stable for dt"), "{line}");
}
