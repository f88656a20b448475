//! Tests of the physical model beyond the paper (`ridelab::model::contact`,
//! `ridelab::model::piecewise`, `ridelab::solver::nonlinear`): tyres that leave the road and
//! end stops, against an independent event-located RK4 reference (tests/common/physical.rs),
//! closed forms (a mass thrown off its tyre flies ballistically, the whole car off a ledge
//! falls at g, energy kept by elastic stops), convergence order across events, the linear
//! model left unchanged, and cycling refused.

mod common;

use common::physical::{self, Physical};
use common::{PAPER, paper1, paper2};
use nalgebra::{SMatrix, SVector};
use ridelab::model::contact::{Contact, TyreContact};
use ridelab::model::element::{Law, PiecewiseElement};
use ridelab::model::piecewise::{AIRBORNE, CONTACT, EndStop, LiftoffTyre, Piecewise};
use ridelab::model::vehicle::Vehicle;
use ridelab::pipeline::response::Response;
use ridelab::pipeline::scenario::Scenario;
use ridelab::pipeline::simulate::{COL_A, COL_ELEMENT, COL_X, COLUMNS};
use ridelab::pipeline::study::simulate;
use ridelab::road::{RoadKind, RoadSpec};
use ridelab::solver::newmark::State;
use ridelab::solver::nonlinear::PiecewiseNewmark;

fn with_contact(c: Contact) -> Vehicle {
    let mut v = Vehicle::paper();
    v.contact = c;
    v
}

fn liftoff() -> Contact {
    Contact {
        tyre_contact: TyreContact::Liftoff,
        ..Contact::paper()
    }
}

fn all_stops() -> Contact {
    Contact {
        susp_stroke: Some(0.03),
        ..seat_stops()
    }
}

fn seat_stops() -> Contact {
    Contact {
        seat_stroke: Some(0.01),
        k_seat_stop: 100_000.0,
        ..liftoff()
    }
}

fn physical_of(c: &Contact) -> Physical {
    Physical {
        liftoff: c.tyre_contact == TyreContact::Liftoff,
        seat_stroke: c.seat_stroke,
        k_seat_stop: c.k_seat_stop,
        susp_stroke: c.susp_stroke,
        k_susp_stop: c.k_susp_stop,
    }
}

fn peak(it: impl Iterator<Item = f64>) -> f64 {
    it.fold(0.0f64, |a, b| a.max(b.abs()))
}

/// (column, which reference quantity: 0 q, 1 q̈, 2 element force, index)
const CHECKS: [(&str, u8, usize); 13] = [
    ("x_seat", 0, 0),
    ("x_body", 0, 1),
    ("x_pitch", 0, 2),
    ("x_wheel_fl", 0, 4),
    ("x_wheel_rl", 0, 5),
    ("a_seat", 1, 0),
    ("a_body", 1, 1),
    ("a_pitch", 1, 2),
    ("force_seat", 2, 0),
    ("force_susp_fl", 2, 1),
    ("force_susp_rl", 2, 2),
    ("force_tire_fl", 2, 5),
    ("force_tire_rl", 2, 6),
];

struct Worst {
    peak: (f64, String),
    air: (f64, String),
}

/// Runs the engine at its automatic step and the reference on the same grid, compares the
/// peaks and the flights; returns the worst relative peak error and flight-time error (s).
fn compare_with_reference(kind: RoadKind, kmh: f64, contact: Contact, worst: &mut Worst) {
    let vehicle = with_contact(contact);
    let sc = Scenario::new(RoadSpec::new(kind), kmh);
    let (plan, resp, summary) = simulate(&vehicle, &sc).unwrap();
    let road = match kind {
        RoadKind::Paper1 => paper1,
        _ => paper2,
    };
    let sub = ((plan.dt / 5e-5).ceil() as usize).max(4);
    let reference = physical::solve(
        &PAPER,
        &physical_of(&contact),
        road,
        kmh / 3.6,
        plan.dt,
        plan.steps,
        sub,
    );
    assert_eq!(reference.rows.len(), resp.len());
    let tag = format!("{kind:?} {kmh} km/h {contact:?}");
    for &(name, what, i) in &CHECKS {
        let c = COLUMNS.iter().position(|x| *x == name).unwrap();
        let want = peak(reference.rows.iter().map(|r| match what {
            0 => r.q[i],
            1 => r.qdd[i],
            _ => r.force[i],
        }));
        let got = peak(resp.column(c));
        let e = (got / want - 1.0).abs();
        // pointwise, relative to the peak, for the record
        let pointwise = resp
            .column(c)
            .zip(&reference.rows)
            .map(|(g, r)| {
                let w = match what {
                    0 => r.q[i],
                    1 => r.qdd[i],
                    _ => r.force[i],
                };
                (g - w).abs()
            })
            .fold(0.0, f64::max)
            / want;
        eprintln!(
            "{tag} {name}: engine {got:.6e}, reference {want:.6e}: peak {:.4} %, pointwise {:.3} % of the peak",
            e * 100.0,
            pointwise * 100.0
        );
        // README: worst 0.18 % (a_seat with all stops); asserted with a small margin
        assert!(e < 2.5e-3, "{tag}: peak {name} {got} vs reference {want}");
        if e > worst.peak.0 {
            worst.peak = (e, format!("{tag} {name}"));
        }
    }
    // flights: same count, each start and end within 0.2 ms, totals within 0.2 ms (README:
    // worst 0.14 ms)
    for corner in 0..4 {
        let want = reference.flights(corner);
        let got = summary.airborne_intervals.get(corner).clone();
        eprintln!("{tag} wheel {corner}: engine {got:?}, reference {want:?}");
        assert_eq!(got.len(), want.len(), "{tag}: flights of wheel {corner}");
        for ([a, b], (ra, rb)) in got.iter().zip(&want) {
            for (x, y) in [(a, ra), (b, rb)] {
                let e = (x - y).abs();
                assert!(e < 2e-4, "{tag} wheel {corner}: {x} vs {y}");
                if e > worst.air.0 {
                    worst.air = (e, format!("{tag} wheel {corner} event"));
                }
            }
        }
        let total = *summary.airborne_s.get(corner);
        let e = (total - reference.airborne(corner)).abs();
        assert!(
            e < 2e-4,
            "{tag}: airborne {total} vs {}",
            reference.airborne(corner)
        );
        if e > worst.air.0 {
            worst.air = (e, format!("{tag} wheel {corner} total"));
        }
    }
    // end-stop hits counted alike
    let stops = summary.end_stops.to_array();
    for (j, st) in stops.iter().enumerate() {
        assert_eq!(st.hits as usize, reference.hits(j), "{tag}: stop {j} hits");
    }
    eprintln!(
        "{tag}: stop hits {:?}",
        stops.iter().map(|s| s.hits).collect::<Vec<_>>()
    );
}

#[test]
fn engine_matches_an_event_located_rk4_reference() {
    let mut worst = Worst {
        peak: (0.0, String::new()),
        air: (0.0, String::new()),
    };
    for (kmh, contact) in [
        (60.0, liftoff()),
        (120.0, liftoff()),
        (60.0, seat_stops()),
        // at 120 km/h the seat travels less than 10 mm: a shorter stroke to meet the stops
        (
            120.0,
            Contact {
                seat_stroke: Some(0.004),
                ..seat_stops()
            },
        ),
        (60.0, all_stops()),
    ] {
        compare_with_reference(RoadKind::Paper1, kmh, contact, &mut worst);
    }
    eprintln!(
        "worst peak error {:.4} % ({}); worst flight-time error {:.3} ms ({})",
        worst.peak.0 * 100.0,
        worst.peak.1,
        worst.air.0 * 1e3,
        worst.air.1
    );
}

#[test]
fn paper1_at_60_flies_the_front_wheels_for_about_a_tenth_of_a_second() {
    let (_, _, lin) = simulate(&Vehicle::paper(), &Scenario::default()).unwrap();
    let (_, _, phys) = simulate(&with_contact(liftoff()), &Scenario::default()).unwrap();
    let seat = |s: &ridelab::pipeline::response::RunSummary| s.peaks.get("x_seat").unwrap().value;
    // the linear tyre holds the seat to 18 mm; a tyre that lets go, to about twice that
    assert!((seat(&lin) - 0.0181).abs() < 2e-4, "{}", seat(&lin));
    assert!((seat(&phys) - 0.035).abs() < 1.5e-3, "{}", seat(&phys));
    for corner in [0, 2] {
        let air = *phys.airborne_s.get(corner);
        assert!((0.08..0.12).contains(&air), "front wheel {corner}: {air} s");
    }
    assert_eq!(phys.tyre_contact, TyreContact::Liftoff);
    let first = phys.first_liftoff_s.unwrap();
    assert!((first - 0.344).abs() < 2e-3, "{first}");
    // no warning calls the physical model's response non-physical
    assert!(phys.warnings.iter().all(|w| !w.contains("not physical")));
    assert!(
        lin.warnings
            .iter()
            .filter(|w| w.contains("leaves the ground"))
            .all(|w| w.contains("set tyre_contact=liftoff")),
        "{:?}",
        lin.warnings
    );
}

/// A 1-DOF mass on a tyre that can leave the road (no damping), launched upward from static
/// equilibrium: x(t) = (v0/ω) sin ωt until δ = δs − x = 0, then free flight at −g for
/// 2 v_lo / g, v_lo = √(v0² − (g/ω)²). Returns (lift-off time, flight time) errors.
fn launched_mass(dt: f64, locate: bool) -> (f64, f64, Vec<(f64, u8)>) {
    let (m, k, g, v0) = (50.0, 150_000.0, 9.80665, 1.5);
    let load = m * g;
    let tyre = Piecewise::<1, 2>::Tyre(LiftoffTyre {
        b: SVector::from([1.0]),
        k,
        c: 0.0,
        static_load: load,
        road: 0,
        road_rate: 1,
        name: "tyre",
    });
    let mm = SMatrix::<f64, 1, 1>::new(m);
    let kk = SMatrix::<f64, 1, 1>::new(k);
    let cc = SMatrix::<f64, 1, 1>::zeros();
    // G w: road inputs under a flat road are zero
    let gg = SMatrix::<f64, 1, 2>::new(k, 0.0);
    let w = SVector::<f64, 2>::zeros();
    let mut s = State {
        d: SVector::zeros(),
        v: SVector::from([v0]),
        a: SVector::zeros(),
    };
    let mut nm =
        PiecewiseNewmark::new(mm, cc, kk, gg, vec![tyre], &s.d, &s.v, &w, dt, 0.5, 0.25).unwrap();
    nm.locate = locate;
    s.a = nm.acceleration(&s.d, &s.v, &w);
    let omega = (k / m).sqrt();
    let t_lo = (g / (omega * v0)).asin() / omega;
    let v_lo = (v0 * v0 - (g / omega).powi(2)).sqrt();
    let flight = 2.0 * v_lo / g;
    let mut events = Vec::new();
    let steps = ((t_lo + flight + 0.05) / dt).ceil() as u64;
    for n in 0..steps {
        nm.step(
            &mut s,
            n as f64 * dt,
            &w,
            |_| w,
            |sw| events.push((sw.t, sw.to)),
        )
        .unwrap();
        // while in flight the acceleration is exactly −g
        if nm.pieces()[0] == AIRBORNE && events.len() == 1 {
            assert!((s.a[0] + g).abs() < 1e-9, "flying at {}", s.a[0]);
        }
    }
    assert!(events.len() >= 2, "{events:?}");
    assert_eq!(events[0].1, AIRBORNE);
    assert_eq!(events[1].1, CONTACT);
    let e_lo = events[0].0 - t_lo;
    let e_fl = (events[1].0 - events[0].0) - flight;
    (e_lo, e_fl, events)
}

#[test]
fn a_mass_thrown_off_its_tyre_flies_2v_over_g() {
    let (e_lo, e_fl, ev) = launched_mass(1e-4, true);
    eprintln!("dt 1e-4: lift-off error {e_lo:.3e} s, flight-time error {e_fl:.3e} s ({ev:?})");
    assert!(e_lo.abs() < 1e-7 && e_fl.abs() < 1e-9);
    // The lift-off instant carries Newmark's phase error of the spring phase: second order
    // with located switches. Without location a switch waits for the step's end: first
    // order, errors up to a step.
    let dts = [2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4];
    let mut errs = [Vec::new(), Vec::new()];
    for (k, locate) in [true, false].into_iter().enumerate() {
        for &dt in &dts {
            let (e_lo, e_fl, _) = launched_mass(dt, locate);
            errs[k].push(e_lo.abs().max(e_fl.abs()));
        }
    }
    let orders: Vec<f64> = errs[0].windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    eprintln!(
        "located: lift-off/flight errors {:?}, orders {orders:.2?}",
        errs[0]
    );
    eprintln!("not located: errors {:?} (dt {dts:?})", errs[1]);
    assert!(orders.iter().all(|&p| p > 1.9 && p < 2.1), "{orders:?}");
    let fit = (errs[1][0] / errs[1][4]).log2() / 4.0;
    eprintln!("not located: order over the sweep {fit:.2}");
    assert!(fit > 0.5 && fit < 1.5, "{fit}");
    for (a, b) in errs[0].iter().zip(&errs[1]) {
        assert!(
            b > &(100.0 * a),
            "location gains two orders of magnitude: {a} vs {b}"
        );
    }
}

#[test]
fn the_whole_car_off_a_ledge_falls_at_g() {
    // A 0.5 m step down at 60 km/h: the front wheels drop, the rear follow before the front
    // land, so for a while nothing touches the road: the momentum of the masses changes
    // only by their weight, Σ m a = −m_total g; each flying wheel feels only its strut and
    // its weight, m_w a_w = force_susp − static load.
    let mut road = RoadSpec::new(RoadKind::Step);
    road.bump_height = -0.5;
    let sc = Scenario::new(road, 60.0).with_dt(1e-4);
    let (_, resp, summary) = simulate(&with_contact(liftoff()), &sc).unwrap();
    let m = PAPER.m();
    let total = m[0] + m[1] + 4.0 * m[4];
    let loads = physical::Model::new(&PAPER, &Physical::liftoff()).loads;
    let flying = |t: f64, c: usize| {
        summary
            .airborne_intervals
            .get(c)
            .iter()
            .any(|[a, b]| t > a + 1e-9 && t < b - 1e-9)
    };
    let (mut all_four, mut worst_mom, mut worst_wheel) = (0, 0.0f64, 0.0f64);
    for i in 0..resp.len() {
        let r = resp.row(i);
        let t = r[0];
        for c in 0..4 {
            if flying(t, c) {
                let want = (r[COL_ELEMENT + 1 + c] - loads[c]) / m[4 + c];
                let e = (r[COL_A + 4 + c] - want).abs() / 9.80665;
                worst_wheel = worst_wheel.max(e);
                assert!((r[COL_ELEMENT + 5 + c] - loads[c]).abs() < 1e-9 * loads[c]);
            }
        }
        if (0..4).all(|c| flying(t, c)) {
            all_four += 1;
            let mom: f64 = [0, 1, 4, 5, 6, 7]
                .iter()
                .map(|&d| m[d] * r[COL_A + d])
                .sum();
            worst_mom = worst_mom.max((mom / total + 9.80665).abs() / 9.80665);
        }
    }
    eprintln!(
        "{all_four} rows with all four wheels off; Σ m a / m g + 1: {worst_mom:.2e}; wheel law: {worst_wheel:.2e} g"
    );
    assert!(all_four > 100, "{all_four} rows with the car in the air");
    assert!(worst_mom < 1e-9 && worst_wheel < 1e-9);
}

/// Energy of two masses joined by a spring with elastic stops (no damping):
/// ½ Σ m v² + ½ k s² + ½ k_s (|s| − stroke)₊², s = x1 − x0; the lower mass also on a spring
/// to ground. Returns the largest relative energy drift over 20 s.
fn stop_energy_drift(dt: f64, locate: bool) -> (f64, usize) {
    let (m0, m1, k0, k, ks, stroke) = (10.0, 2.0, 400.0, 100.0, 5000.0, 0.05);
    let m = SMatrix::<f64, 2, 2>::new(m0, 0.0, 0.0, m1);
    let kk = SMatrix::<f64, 2, 2>::new(k0 + k, -k, -k, k);
    let c = SMatrix::<f64, 2, 2>::zeros();
    let b = SVector::from([-1.0, 1.0]);
    let stop = Piecewise::<2, 1>::Stop(EndStop::new(b, stroke, ks, "stop"));
    let w = SVector::<f64, 1>::zeros();
    let mut s = State {
        d: SVector::from([0.0, 0.12]),
        v: SVector::from([0.3, 0.0]),
        a: SVector::zeros(),
    };
    let mut nm = PiecewiseNewmark::new(
        m,
        c,
        kk,
        SMatrix::zeros(),
        vec![stop],
        &s.d,
        &s.v,
        &w,
        dt,
        0.5,
        0.25,
    )
    .unwrap();
    nm.locate = locate;
    s.a = nm.acceleration(&s.d, &s.v, &w);
    let energy = |s: &State<2>| {
        let r = b.dot(&s.d);
        0.5 * (m0 * s.v[0].powi(2) + m1 * s.v[1].powi(2))
            + 0.5 * k0 * s.d[0].powi(2)
            + 0.5 * k * r * r
            + 0.5 * ks * (r.abs() - stroke).max(0.0).powi(2)
    };
    let e0 = energy(&s);
    let (mut drift, mut hits) = (0.0f64, 0);
    for n in 0..(20.0 / dt) as u64 {
        nm.step(
            &mut s,
            n as f64 * dt,
            &w,
            |_| w,
            |sw| hits += (sw.from == 0) as usize,
        )
        .unwrap();
        drift = drift.max((energy(&s) / e0 - 1.0).abs());
    }
    (drift, hits)
}

#[test]
fn elastic_stops_keep_the_energy_of_an_undamped_system() {
    // Newmark's average acceleration keeps the energy of each linear piece exactly, and the
    // stop's potential is continuous where a located switch happens: the drift is round-off.
    // Switching at the step's end instead loses or gains energy at each hit, less with dt.
    let mut last = f64::INFINITY;
    for dt in [2e-3, 1e-3, 5e-4] {
        let (drift, hits) = stop_energy_drift(dt, true);
        let (crude, _) = stop_energy_drift(dt, false);
        eprintln!("dt {dt}: {hits} stop hits, energy drift {drift:.3e} (not located: {crude:.3e})");
        assert!(hits > 100, "{hits}");
        assert!(drift < 1e-12, "dt {dt}: {drift}");
        assert!(crude > 1e6 * drift, "{crude} vs {drift}");
        assert!(
            crude < last / 2.0,
            "unlocated drift does not shrink with dt: {crude} after {last}"
        );
        last = crude;
    }
}

#[test]
fn full_car_converges_at_second_order_across_lift_off() {
    // The engine at dt, dt/2, dt/4 against the event-located reference (sampled every 5e-4 s).
    let contact = seat_stops();
    let sc = |dt: f64| Scenario::new(RoadSpec::new(RoadKind::Paper1), 60.0).with_dt(dt);
    let vehicle = with_contact(contact);
    let (plan, _, _) = simulate(&vehicle, &sc(2e-3)).unwrap();
    let reference = physical::solve(
        &PAPER,
        &physical_of(&contact),
        paper1,
        60.0 / 3.6,
        5e-4,
        plan.steps * 4,
        10,
    );
    let mut errs = Vec::new();
    for (dt, every) in [(2e-3, 4usize), (1e-3, 2), (5e-4, 1)] {
        let (_, resp, _) = simulate(&vehicle, &sc(dt)).unwrap();
        let mut e = 0.0f64;
        for (i, r) in reference.rows.iter().enumerate().step_by(every) {
            let row = resp.row(i / every);
            assert!((row[0] - r.t).abs() < 1e-9);
            e = e.max((row[COL_X] - r.q[0]).abs());
        }
        errs.push(e);
    }
    let orders: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    eprintln!("x_seat max errors {errs:?}, orders {orders:.2?}");
    assert!(orders.iter().all(|&p| p > 1.7), "{orders:?}");
}

fn max_rel_diff(a: &Response, b: &Response) -> f64 {
    assert_eq!(a.len(), b.len());
    let mut worst = 0.0f64;
    for c in 1..COLUMNS.len() {
        let scale = peak(a.column(c)).max(1e-300);
        let d = a
            .column(c)
            .zip(b.column(c))
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        worst = worst.max(d / scale);
    }
    worst
}

#[test]
fn where_nothing_lifts_or_stops_the_physical_model_is_the_linear_one() {
    let sc = Scenario::new(RoadSpec::new(RoadKind::Paper2), 60.0);
    let (_, lin, lin_s) = simulate(&Vehicle::paper(), &sc).unwrap();
    assert!(
        lin_s.airborne_s.get(0) + lin_s.airborne_s.get(2) == 0.0,
        "paper2 60 never lifts"
    );
    let roomy = Contact {
        seat_stroke: Some(0.5),
        susp_stroke: Some(0.5),
        ..liftoff()
    };
    for c in [liftoff(), roomy] {
        let (_, phys, s) = simulate(&with_contact(c), &sc).unwrap();
        let d = max_rel_diff(&lin, &phys);
        eprintln!("{c:?}: largest difference {d:.2e} of each column's peak");
        assert!(d < 1e-12, "{d}");
        assert_eq!(s.first_liftoff_s, None);
        assert_eq!(s.end_stop_hits, 0);
        assert_eq!(
            s.peaks.get("x_seat").unwrap().value,
            phys_peak(&phys, "x_seat")
        );
    }
}

fn phys_peak(r: &Response, name: &str) -> f64 {
    peak(r.column(COLUMNS.iter().position(|c| *c == name).unwrap()))
}

#[test]
fn the_linear_tyres_airborne_time_is_what_the_warnings_said() {
    let (plan, resp, s) = simulate(&Vehicle::paper(), &Scenario::default()).unwrap();
    assert_eq!(s.tyre_contact, TyreContact::Linear);
    let loads = physical::Model::new(&PAPER, &Physical::liftoff()).loads;
    for (c, load) in loads.iter().enumerate() {
        let lifted = (0..resp.len())
            .filter(|&i| resp.row(i)[COL_ELEMENT + 5 + c] > load * (1.0 + 1e-12))
            .count();
        let air = *s.airborne_s.get(c);
        assert!(
            (air - lifted as f64 * s.dt).abs() < 1e-12,
            "{air} vs {lifted} rows"
        );
        let sum: f64 = s.airborne_intervals.get(c).iter().map(|[a, b]| b - a).sum();
        assert!((sum - air).abs() < 1e-9);
    }
    // The first lift-off, against the independent RK4 reference of the paper's linear model
    // (the tyre may pull) on the same grid: the first instant any tyre's dynamic tension
    // exceeds its static load, located between the reference's rows. The engine counts rows,
    // so its first lift-off is the first row at or after that instant: within one step.
    let linear = Physical {
        liftoff: false,
        ..Physical::liftoff()
    };
    let sub = ((plan.dt / 5e-5).ceil() as usize).max(4);
    let reference = physical::solve(
        &PAPER,
        &linear,
        paper1,
        60.0 / 3.6,
        plan.dt,
        plan.steps,
        sub,
    );
    let over = |r: &physical::Sample, c: usize| r.force[5 + c] - loads[c];
    let crossing = (0..4)
        .filter_map(|c| {
            reference.rows.windows(2).find_map(|w| {
                let (a, b) = (over(&w[0], c), over(&w[1], c));
                (a <= 0.0 && b > 0.0).then(|| w[0].t + (w[1].t - w[0].t) * a / (a - b))
            })
        })
        .fold(f64::INFINITY, f64::min);
    let first = s.first_liftoff_s.unwrap();
    eprintln!(
        "first lift-off: engine row {first} s, reference crossing {crossing} s, dt {}",
        plan.dt
    );
    assert!(
        crossing <= first + 0.05 * plan.dt && first < crossing + 1.05 * plan.dt,
        "engine {first} s vs reference {crossing} s (dt {})",
        plan.dt
    );
}

/// An element whose every piece is left at once: the states never settle.
struct Restless;

impl PiecewiseElement<1, 1> for Restless {
    fn row(&self) -> SVector<f64, 1> {
        SVector::from([1.0])
    }
    fn piece_at(&self, _: f64, _: f64, _: &SVector<f64, 1>) -> u8 {
        0
    }
    fn margin(&self, _: u8, _: f64, _: f64, _: &SVector<f64, 1>) -> f64 {
        -1.0
    }
    fn next_piece(&self, p: u8, _: f64, _: f64, _: &SVector<f64, 1>) -> u8 {
        1 - p
    }
    fn law(&self, p: u8) -> Law<1> {
        Law {
            k: 10.0 * f64::from(p),
            ..Law::zero()
        }
    }
    fn name(&self) -> &str {
        "restless"
    }
}

#[test]
fn a_step_whose_states_cycle_is_refused() {
    let one = SMatrix::<f64, 1, 1>::new(1.0);
    let w = SVector::<f64, 1>::zeros();
    let d = SVector::from([0.1]);
    let mut nm = PiecewiseNewmark::new(
        one,
        one * 0.0,
        one,
        SMatrix::zeros(),
        vec![Restless],
        &d,
        &SVector::zeros(),
        &w,
        1e-3,
        0.5,
        0.25,
    )
    .unwrap();
    let mut s = State {
        d,
        v: SVector::zeros(),
        a: SVector::zeros(),
    };
    let before = s;
    let mut seen = 0;
    let e = nm.step(&mut s, 0.0, &w, |_| w, |_| seen += 1).unwrap_err();
    eprintln!("{e}");
    assert_eq!(e.field, "dt");
    assert!(
        e.message.contains("restless") && e.message.contains("cycling"),
        "{e}"
    );
    assert_eq!(seen, 0, "no switch of a refused step is reported");
    assert_eq!(s, before, "the state is left at the step's start");
    assert_eq!(nm.pieces(), &[0]);
}

/// An element that leaves piece 0 when its input `w` turns negative, onto a piece whose law
/// cannot be factored (a NaN stiffness).
struct Poisoned;

impl PiecewiseElement<1, 1> for Poisoned {
    fn row(&self) -> SVector<f64, 1> {
        SVector::from([1.0])
    }
    fn piece_at(&self, _: f64, _: f64, w: &SVector<f64, 1>) -> u8 {
        u8::from(w[0] <= 0.0)
    }
    fn margin(&self, p: u8, _: f64, _: f64, w: &SVector<f64, 1>) -> f64 {
        if p == 0 { w[0] } else { -w[0] }
    }
    fn next_piece(&self, p: u8, _: f64, _: f64, _: &SVector<f64, 1>) -> u8 {
        1 - p
    }
    fn law(&self, p: u8) -> Law<1> {
        Law {
            k: if p == 0 { 0.0 } else { f64::NAN },
            ..Law::zero()
        }
    }
    fn name(&self) -> &str {
        "poisoned"
    }
}

#[test]
fn a_step_whose_new_state_cannot_be_factored_leaves_everything_as_it_was() {
    let one = SMatrix::<f64, 1, 1>::new(1.0);
    let dt = 1e-3;
    let w_start = SVector::<f64, 1>::from([1.0]);
    let d = SVector::from([0.1]);
    let mut nm = PiecewiseNewmark::new(
        one,
        one * 0.0,
        one,
        SMatrix::zeros(),
        vec![Poisoned],
        &d,
        &SVector::zeros(),
        &w_start,
        dt,
        0.5,
        0.25,
    )
    .unwrap();
    let mut s = State {
        d,
        v: SVector::zeros(),
        a: SVector::zeros(),
    };
    s.a = nm.acceleration(&s.d, &s.v, &w_start);
    let before = s;
    // The input turns negative half-way through the step: the element switches there, onto
    // its NaN piece, which the solver cannot factor.
    let ramp = |t: f64| SVector::<f64, 1>::from([1.0 - t / (0.5 * dt)]);
    let mut seen = 0;
    let e = nm
        .step(&mut s, 0.0, &ramp(dt), ramp, |_| seen += 1)
        .unwrap_err();
    assert_eq!(e.field, "dt", "{e}");
    assert_eq!(seen, 0, "no switch of a refused step is reported");
    assert_eq!(s, before, "the state is left at the step's start");
    assert_eq!(nm.pieces(), &[0], "the element is back on its piece");
    // The solver's own state is the step's start too: a step that stays on piece 0 runs,
    // exactly as a fresh solver's does.
    let mut fresh = PiecewiseNewmark::new(
        one,
        one * 0.0,
        one,
        SMatrix::zeros(),
        vec![Poisoned],
        &d,
        &SVector::zeros(),
        &w_start,
        dt,
        0.5,
        0.25,
    )
    .unwrap();
    let mut s_fresh = before;
    nm.step(&mut s, 0.0, &w_start, |_| w_start, |_| seen += 1)
        .unwrap();
    fresh
        .step(&mut s_fresh, 0.0, &w_start, |_| w_start, |_| seen += 1)
        .unwrap();
    assert_eq!(s, s_fresh);
    assert_eq!(seen, 0);
}

#[test]
fn contact_settings_are_validated_by_the_vehicle_and_the_run() {
    let mut v = Vehicle::paper();
    v.contact.seat_stroke = Some(-0.01);
    assert_eq!(v.validate().unwrap_err().field, "seat_stroke");
    let e = simulate(&v, &Scenario::default()).unwrap_err();
    assert_eq!(e.field, "seat_stroke");
    v.contact.seat_stroke = Some(0.01);
    v.contact.k_seat_stop = f64::NAN;
    assert_eq!(v.validate().unwrap_err().field, "k_seat_stop");
    // parameter JSON keeps the settings
    let mut v = with_contact(seat_stops());
    v.k_seat = 9000.0;
    let back = Vehicle::from_json(&v.to_json()).unwrap();
    assert_eq!(back, v);
    // flat, by canonical name, in the default file too (the paper's values)
    let paper: serde_json::Value = serde_json::from_str(&Vehicle::paper().to_json()).unwrap();
    assert_eq!(paper["tyre_contact"], "linear");
    assert!(paper["seat_stroke"].is_null() && paper["susp_stroke"].is_null());
    assert_eq!(paper["k_seat_stop"], 100_000.0);
}

#[test]
fn end_stop_intervals_bracket_the_rows_beyond_the_stroke() {
    let c = seat_stops();
    let stroke = c.seat_stroke.unwrap();
    let v = with_contact(c);
    let sc = Scenario::new(RoadSpec::new(RoadKind::Paper1), 60.0);
    let (_, resp, summary) = simulate(&v, &sc).unwrap();
    let spans = &summary.end_stop_intervals.seat;
    assert_eq!(spans.len() as u32, summary.end_stops.seat.hits);
    assert!(
        !spans.is_empty(),
        "the 0.1 m bump at 60 km/h drives the seat onto its stops"
    );
    for w in spans.windows(2) {
        assert!(w[0][1] <= w[1][0], "intervals in order, apart: {spans:?}");
    }
    // The seat's travel, from MODEL.md's stretch row typed with the paper's geometry:
    // z_p − z_f + (L_f − L_psf) θ − (L_l − L_psl) φ.
    let g = PAPER.g;
    let travel = |r: &[f64]| {
        r[COL_X] - r[COL_X + 1] + (g.lf - g.lpsf) * r[COL_X + 2] - (g.ll - g.lpsl) * r[COL_X + 3]
    };
    let tol = 1e-6;
    for i in 0..resp.len() {
        let r = resp.row(i);
        let (t, s) = (r[0], travel(r).abs());
        let inside = spans.iter().any(|[a, b]| *a < t && t < *b);
        let near = spans
            .iter()
            .any(|[a, b]| (t - a).abs() < summary.dt || (t - b).abs() < summary.dt);
        if inside {
            assert!(
                s >= stroke - tol,
                "t = {t}: travel {s} inside a stop interval"
            );
        } else if !near {
            assert!(
                s <= stroke + tol,
                "t = {t}: travel {s} beyond the stroke outside one"
            );
        }
    }
}
