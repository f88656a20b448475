//! The one check every edge goes through (issue: a bad link or a bad stored setting never
//! breaks the page): typed keys, values refused on their own range, runs the engine refuses,
//! messages that point the right way, and the lenient apply of links and stored settings —
//! with a property test over random hashes and stored strings.

#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use ridelab::app::{PlatformRequest, RideLabApp, UI_MAX_STEPS};
use ridelab::limits::CLI;
use ridelab::model::vehicle::Vehicle;
use ridelab::settings::{Key, Settings, Value, query};

/// The links of the issue, each with the entry its notice must name.
const BAD_LINKS: [(&str, &str); 5] = [
    ("#speed_kmh=1e308", "speed_kmh"),
    ("#k_seat=1e308", "k_seat"),
    ("#dt=1e-300", "dt"),
    ("#duration=1e300", "duration"),
    ("#=paper9", "=paper9"),
];

fn saved(out: &[PlatformRequest]) -> Option<&str> {
    out.iter().rev().find_map(|r| match r {
        PlatformRequest::SaveSettings(s) => Some(s.as_str()),
        _ => None,
    })
}

#[test]
fn every_bad_link_of_the_issue_leaves_a_run_and_a_notice_naming_it() {
    for (link, field) in BAD_LINKS {
        let mut app = RideLabApp::from_settings(None);
        app.apply_hash(link);
        assert!(
            app.summary().is_some(),
            "{link}: no run ({:?})",
            app.run_error()
        );
        assert_eq!(app.settings(), &Settings::default(), "{link}");
        let notices = app.notices().join("\n");
        assert!(
            notices.contains(&format!("Link: ignored {field}")),
            "{link}: {notices}"
        );
        // The bad entry is neither saved nor left in the address.
        let out = app.take_outbox();
        assert_eq!(saved(&out), Some(""), "{link}: {out:?}");
        assert!(
            out.contains(&PlatformRequest::SetHash(String::new())),
            "{link}"
        );
        // A later plain visit restores what was saved: the paper's run.
        let later = RideLabApp::from_settings(saved(&out));
        assert!(
            later.summary().is_some() && later.notices().is_empty(),
            "{link}"
        );
    }
}

#[test]
fn a_link_keeps_its_good_entries_beside_the_bad_ones() {
    let mut app = RideLabApp::default();
    app.apply_hash("#k_seat=9000&speed_kmh=1e308&road=paper2&dt=1e-300&side=left&nonsense=1");
    let s = app.settings();
    assert_eq!(s.vehicle.k_seat, 9000.0);
    assert_eq!(s.scenario.road.kind, ridelab::road::RoadKind::Paper2);
    assert_eq!(s.scenario.road.side, ridelab::road::Side::Left);
    assert_eq!(s.scenario.speed_kmh, 60.0);
    assert_eq!(s.scenario.dt, None);
    let n = app.notices().join("\n");
    for name in ["speed_kmh", "dt", "nonsense"] {
        assert!(n.contains(&format!("Link: ignored {name}")), "{name}: {n}");
    }
    assert!(app.summary().is_some());
    let out = app.take_outbox();
    assert_eq!(saved(&out), Some("k_seat=9000&road=paper2&side=left"));
}

#[test]
fn a_mistyped_name_in_a_link_is_answered_with_the_name_it_means() {
    let mut app = RideLabApp::default();
    app.apply_hash("#k_seet=9000&speed=90");
    let n = app.notices().join("\n");
    assert!(
        n.contains("Link: ignored k_seet: unknown setting; did you mean k_seat?"),
        "{n}"
    );
    assert!(
        n.contains("Link: ignored speed: unknown setting; did you mean speed_kmh?"),
        "{n}"
    );
    assert_eq!(
        app.settings().vehicle.k_seat,
        8000.0,
        "not applied on a guess"
    );
}

#[test]
fn corrupt_stored_settings_are_dropped_with_notices_keeping_the_valid_entries() {
    let app = RideLabApp::from_settings(Some("speed_kmh=1e308&k_seat=-4&%%%&c_seat=700&=x&dt"));
    assert!(app.summary().is_some());
    assert_eq!(app.vehicle().c_seat, 700.0);
    assert_eq!(app.vehicle().k_seat, 8000.0);
    assert_eq!(app.scenario().speed_kmh, 60.0);
    let n = app.notices().join("\n");
    for name in ["speed_kmh", "k_seat", "%%%", "=x", "dt"] {
        assert!(
            n.contains(&format!("Saved settings: ignored {name}")),
            "{name}: {n}"
        );
    }
    let mut app = app;
    assert_eq!(saved(&app.take_outbox()), Some("c_seat=700"));
}

#[test]
fn a_combination_the_engine_refuses_is_left_out_naming_the_entry() {
    // Each value is valid on its own; together the run would need ~4e9 steps.
    let mut app = RideLabApp::default();
    app.apply_hash("#dt=1e-6&duration=4000&k_seat=9000");
    assert!(app.summary().is_some());
    assert_eq!(app.vehicle().k_seat, 9000.0);
    let n = app.notices().join("\n");
    assert!(n.contains("Link: ignored"), "{n}");
    let plan = app.settings().check_run(UI_MAX_STEPS).unwrap();
    assert!(plan.steps <= UI_MAX_STEPS.max_steps);
}

#[test]
fn refused_sets_keep_the_run() {
    let mut app = RideLabApp::default();
    app.set_value("k_seat", "9000").unwrap();
    let before = app.settings().clone();
    let summary = app.handle_summary();
    for (name, value) in [
        ("speed_kmh", "1e308"),
        ("k_seat", "1e308"),
        ("dt", "1e-300"),
        ("duration", "1e300"),
        ("road", "paper9"),
        ("", "paper9"),
        ("tyre_contact", "sometimes"),
        ("seat_stroke", "-0.01"),
    ] {
        let e = app.handle_set(name, value).unwrap_err();
        let shown = if name.is_empty() {
            "(empty name)"
        } else {
            name
        };
        assert!(e.contains(shown), "{name}={value}: {e}");
        assert_eq!(app.settings(), &before, "{name}={value}");
        assert_eq!(app.handle_summary(), summary, "{name}={value}");
    }
    let out = app.take_outbox();
    assert_eq!(saved(&out), Some("k_seat=9000"));
}

#[test]
fn step_limit_messages_point_the_right_way() {
    let refusal = |text: &str, limit: ridelab::limits::Budget| {
        let mut s = Settings::default();
        for e in text.split('&') {
            let (k, v) = query::parse_entry(e).unwrap();
            s.set(k, v).unwrap();
        }
        s.check_run(limit).unwrap_err()
    };
    // A high speed makes the automatic step follow the narrowest feature: lower the speed.
    let e = refusal("speed_kmh=900&bump_width=0.001", CLI);
    assert_eq!(e.field, "speed_kmh", "{e}");
    assert!(e.message.contains("lower the speed"), "{e}");
    // A tiny fixed step: raise dt.
    let e = refusal("dt=1e-7", CLI);
    assert_eq!(e.field, "dt", "{e}");
    assert!(e.message.contains("raise dt"), "{e}");
    // A long fixed duration at an ordinary step: shorten it.
    let e = refusal("duration=86000&dt=0.002", UI_MAX_STEPS);
    assert_eq!(e.field, "duration", "{e}");
    assert!(e.message.contains("shorten the duration"), "{e}");
    // A crawl: the car takes ages to cross the road; raise the speed.
    let e = refusal("speed_kmh=0.001", CLI);
    assert_eq!(e.field, "speed_kmh", "{e}");
    assert!(e.message.contains("raise the speed"), "{e}");
}

#[test]
fn set_many_validates_once_so_the_order_does_not_matter() {
    // Moving both axles in and the seat forward: one by one, the second axle puts the seat
    // (1 m behind the front axle) behind the rear one and is refused; as a batch it is fine.
    let key = |n: &str| Key::from_name(n).unwrap();
    let entries = [
        (key("l_rear"), Value::Number(0.3)),
        (key("l_front"), Value::Number(0.5)),
        (key("seat_from_front"), Value::Number(0.6)),
    ];
    let mut one_by_one = Settings::default();
    one_by_one.set(entries[0].0, entries[0].1).unwrap();
    let e = one_by_one.set(entries[1].0, entries[1].1).unwrap_err();
    assert_eq!(e.field, "seat_from_front", "{e}");
    let mut s = Settings::default();
    s.set_many(&entries).unwrap();
    assert!((s.vehicle.wheelbase() - 0.8).abs() < 1e-12);
    assert_eq!(s.vehicle.seat_from_front, 0.6);
    // All or nothing.
    let mut t = Settings::default();
    let bad = [entries[0], (key("k_seat"), Value::Number(-1.0))];
    assert_eq!(t.set_many(&bad).unwrap_err().field, "k_seat");
    assert_eq!(t, Settings::default());
}

#[test]
fn parameter_files_carry_the_contact_settings_and_validate() {
    let v = Vehicle::from_json(
        r#"{"tyre_contact": "liftoff", "seat_stroke": 0.01, "k_seat_stop": 5e4}"#,
    )
    .unwrap();
    assert_eq!(v.contact.tyre_contact.name(), "liftoff");
    assert_eq!(v.contact.seat_stroke, Some(0.01));
    let back = Vehicle::from_json(&v.to_json()).unwrap();
    assert_eq!(back, v);
    let json: serde_json::Value = serde_json::from_str(&Vehicle::paper().to_json()).unwrap();
    assert_eq!(json["tyre_contact"], "linear");
    assert!(json["seat_stroke"].is_null());
    for (text, field) in [
        (r#"{"tyre_contact": "sometimes"}"#, "tyre_contact"),
        (r#"{"seat_stroke": -1}"#, "seat_stroke"),
        (r#"{"speed_kmh": 90}"#, "speed_kmh"),
        (r#"{"k_seat": "8000"}"#, "k_seat"),
    ] {
        assert_eq!(Vehicle::from_json(text).unwrap_err().field, field, "{text}");
    }
    // What the messages say: a typo gets the parameter it most likely means (a vehicle one
    // only), a scenario setting where to give it.
    let message = |text: &str| Vehicle::from_json(text).unwrap_err().message;
    assert_eq!(
        message(r#"{"k_seet": 9000}"#),
        "unknown parameter; did you mean k_seat?"
    );
    assert_eq!(
        message(r#"{"seat_strok": 0.01}"#),
        "unknown parameter; did you mean seat_stroke?"
    );
    assert_eq!(message(r#"{"colour": 1}"#), "unknown parameter");
    assert!(message(r#"{"speed_kmh": 90}"#).contains("scenario setting"));
    // (`speed` most likely means speed_kmh, a scenario setting: no vehicle name is offered.)
    assert_eq!(message(r#"{"speed": 90}"#), "unknown parameter");
    // Deserialising validates: a seat behind the rear axle does not come out of serde.
    let bad: Result<Vehicle, _> = serde_json::from_str(r#"{"seat_from_front": 2.6}"#);
    assert!(bad.unwrap_err().to_string().contains("seat_from_front"));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Random hashes and stored strings, made of real names and random values as well as
    /// garbage: the page always has a run, and never panics.
    #[test]
    fn random_links_and_stored_strings_always_leave_a_run(
        pieces in proptest::collection::vec(
            (0usize..80, "[-+.eE0-9a-zA-Z%]{0,12}", any::<bool>()), 0..8),
        garbage in "\\PC{0,40}",
    ) {
        let names: Vec<&str> = Key::all().map(Key::name).collect();
        let mut text = garbage;
        for (i, value, named) in &pieces {
            text.push('&');
            if *named {
                text.push_str(names[i % names.len()]);
            } else {
                text.push_str(&format!("x{i}"));
            }
            text.push('=');
            text.push_str(value);
        }
        let stored = RideLabApp::from_settings(Some(&text));
        prop_assert!(stored.summary().is_some(), "stored {text:?}: {:?}", stored.run_error());
        let mut linked = RideLabApp::default();
        linked.apply_hash(&format!("#{text}"));
        prop_assert!(linked.summary().is_some(), "link {text:?}: {:?}", linked.run_error());
        prop_assert!(linked.settings().check_run(UI_MAX_STEPS).is_ok());
    }
}
