//! Tyre contact in the interface: the linear tyre's notice above the plots with its one-click
//! switch to lift-off (and the compare variant that pins the linear run first), the choice in
//! the controls, and the airborne figures the page shows against the engine's own run.

#![cfg(not(target_arch = "wasm32"))]

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use ridelab::app::RideLabApp;
use ridelab::model::contact::TyreContact;
use ridelab::model::vehicle::Vehicle;
use ridelab::pipeline::scenario::Scenario;
use ridelab::pipeline::study::summarize;

fn harness() -> Harness<'static, RideLabApp> {
    let mut app = RideLabApp::default();
    app.set_study_mode(false);
    Harness::builder()
        .with_size(egui::vec2(1800.0, 1400.0))
        .build_ui_state(|ui, app: &mut RideLabApp| app.ui(ui), app)
}

#[test]
fn the_linear_tyres_notice_switches_to_lift_off_in_one_click() {
    let mut h = harness();
    h.run();
    assert_eq!(
        h.state().vehicle().contact.tyre_contact,
        TyreContact::Linear
    );
    h.get_by_label_contains("The paper's linear tyre pulls the wheels back onto the road");
    h.get_by_label("Let the wheels leave the road").click();
    h.run();
    let app = h.state();
    assert_eq!(app.vehicle().contact.tyre_contact, TyreContact::Liftoff);
    assert!(app.baseline_summary().is_none());
    // What the page shows is the engine's own lift-off run.
    let mut v = Vehicle::paper();
    v.contact.tyre_contact = TyreContact::Liftoff;
    let want = summarize(&v, &Scenario::default()).unwrap();
    let got = app.summary().unwrap();
    assert_eq!(got.airborne_s, want.airborne_s);
    assert!(want.airborne_s.wheel_fl > 0.05, "{:?}", want.airborne_s);
    assert!(
        h.query_by_label_contains("The paper's linear tyre pulls")
            .is_none(),
        "the notice is for the linear tyre only"
    );
    h.get_by_label_contains("Lift-off model: a wheel first leaves the road");
    // The link carries the setting.
    assert_eq!(h.state().settings_string(), "tyre_contact=liftoff");
}

#[test]
fn compare_pins_the_linear_run_then_switches() {
    let mut h = harness();
    h.run();
    let linear_seat = h
        .state()
        .summary()
        .unwrap()
        .peaks
        .get("x_seat")
        .unwrap()
        .value;
    h.get_by_label("Compare: pin this run, then switch").click();
    h.run();
    let app = h.state();
    assert_eq!(app.vehicle().contact.tyre_contact, TyreContact::Liftoff);
    let base = app.baseline_summary().expect("the linear run pinned");
    assert_eq!(base.tyre_contact, TyreContact::Linear);
    assert_eq!(base.peaks.get("x_seat").unwrap().value, linear_seat);
    let seat = app.summary().unwrap().peaks.get("x_seat").unwrap().value;
    assert!(
        seat > 1.5 * linear_seat,
        "lift-off seat {seat} vs linear {linear_seat}"
    );
}

#[test]
fn the_controls_offer_both_tyre_models() {
    let mut h = harness();
    h.run();
    h.get_by_label_contains("lift-off (the wheel may leave the road)")
        .click();
    h.run();
    assert_eq!(
        h.state().vehicle().contact.tyre_contact,
        TyreContact::Liftoff
    );
    h.get_by_label_contains("paper (linear: the tyre may pull)")
        .click();
    h.run();
    assert_eq!(
        h.state().vehicle().contact.tyre_contact,
        TyreContact::Linear
    );
}
