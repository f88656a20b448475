//! Tests of the paper's findings and of the study report (`ridelab::pipeline::study`, `ridelab::analysis::modes`):
//! seat isolation, small pitch, trends with speed, natural frequencies against a Jacobi
//! eigen-solve written here, mode labels, damping ratios and the report's JSON schema.

mod common;

use std::sync::OnceLock;

use common::{PAPER, natural_modes, rel};
use nalgebra::{Complex, SMatrix};
use ridelab::analysis::modes::Modes;
use ridelab::model::assembly::Assembly;
use ridelab::model::vehicle::Vehicle;
use ridelab::pipeline::study::{Report, paper_study};

fn report() -> &'static Report {
    static R: OnceLock<Report> = OnceLock::new();
    R.get_or_init(|| paper_study(&Vehicle::paper(), None).unwrap())
}

fn peak(road: &str, kmh: f64, col: &str) -> f64 {
    report()
        .runs
        .iter()
        .find(|r| r.road == road && r.speed_kmh == kmh)
        .unwrap_or_else(|| panic!("no run {road} {kmh}"))
        .peaks
        .get(col)
        .unwrap()
        .value
}

const SPEEDS: [f64; 5] = [60.0, 90.0, 120.0, 150.0, 180.0];

#[test]
fn more_than_80_percent_of_the_bump_is_isolated_at_the_seat() {
    let seat = peak("paper1", 60.0, "x_seat");
    eprintln!("paper1 60 km/h: peak seat displacement {seat:.5} m for a 0.1 m bump");
    assert!(seat < 0.02, "{seat}");
    assert!(seat > 0.005, "the seat does move: {seat}");
}

#[test]
fn pitch_stays_below_one_degree() {
    for road in ["paper1", "paper2"] {
        for v in SPEEDS {
            let p = peak(road, v, "x_pitch");
            assert!(
                p < 1f64.to_radians(),
                "{road} {v}: pitch {}°",
                p.to_degrees()
            );
            assert!(p > 0.0);
            // roll (from the off-centre seat only) is far smaller than pitch
            assert!(peak(road, v, "x_roll") < 0.1 * p, "{road} {v}");
        }
    }
}

#[test]
fn seat_displacement_falls_with_speed_on_both_roads() {
    for road in ["paper1", "paper2"] {
        let seat: Vec<f64> = SPEEDS.iter().map(|&v| peak(road, v, "x_seat")).collect();
        eprintln!("{road}: seat peaks {seat:?}");
        for w in seat.windows(2) {
            assert!(w[1] < w[0], "{road}: {seat:?}");
        }
    }
}

#[test]
fn the_seat_moves_more_than_the_body() {
    for road in ["paper1", "paper2"] {
        for v in SPEEDS {
            let (s, b) = (peak(road, v, "x_seat"), peak(road, v, "x_body"));
            assert!(s > b, "{road} {v}: seat {s} body {b}");
        }
    }
}

#[test]
fn natural_frequencies_match_an_independent_jacobi_solve() {
    let (want, _) = natural_modes(&PAPER.m(), &PAPER.k());
    let got = &report().natural_frequencies_hz;
    assert_eq!(got.len(), 8);
    eprintln!("natural frequencies (Hz): {want:?}");
    for i in 0..8 {
        assert!(
            rel(got[i], want[i]) < 1e-9,
            "mode {i}: {} vs {}",
            got[i],
            want[i]
        );
    }
    // as a sanity check of the Jacobi solve itself: body modes near 1 Hz, wheel hop near 9 Hz
    assert!(want[0] > 0.7 && want[0] < 1.5);
    assert!(want[7] > 8.0 && want[7] < 11.0);
}

#[test]
fn mode_labels_of_the_paper_car() {
    let expected = [
        "roll",
        "body bounce",
        "pitch",
        "seat",
        "wheel tramp rear",
        "wheel hop rear",
        "wheel tramp front",
        "wheel hop front",
    ];
    // Check the expectation on the Jacobi shapes: kinetic-energy share of each DOF, and
    // for the wheel modes the axle and whether its two wheels move together.
    let (_, shapes) = natural_modes(&PAPER.m(), &PAPER.k());
    let m = PAPER.m();
    for (c, want) in expected.iter().enumerate() {
        let e: Vec<f64> = (0..8).map(|i| m[i] * shapes[i][c].powi(2)).collect();
        let total: f64 = e.iter().sum();
        let share = |i: usize| e[i] / total;
        match *want {
            "seat" => assert!(share(0) > 0.5, "mode {c}"),
            "body bounce" => assert!(share(1) > 0.5, "mode {c}"),
            "pitch" => assert!(share(2) > 0.5, "mode {c}"),
            "roll" => assert!(share(3) > 0.9, "mode {c}"),
            w => {
                let (l, r) = if w.ends_with("front") { (4, 6) } else { (5, 7) };
                assert!(share(l) + share(r) > 0.95, "mode {c}");
                let together = shapes[l][c] * shapes[r][c] > 0.0;
                assert_eq!(together, w.starts_with("wheel hop"), "mode {c}");
            }
        }
    }
    let modes = Modes::of(&Assembly::new(&Vehicle::paper()));
    let labels: Vec<&str> = modes.modes.iter().map(|m| m.label.as_str()).collect();
    assert_eq!(labels, expected);
}

type C8 = SMatrix<Complex<f64>, 8, 8>;

/// det(λ²M + λC + K) for complex λ.
fn characteristic(lambda: Complex<f64>) -> Complex<f64> {
    let (m, c, k) = (PAPER.m(), PAPER.c(), PAPER.k());
    let a = C8::from_fn(|i, j| {
        let mm = if i == j { m[i] } else { 0.0 };
        lambda * lambda * mm + lambda * c[i][j] + Complex::new(k[i][j], 0.0)
    });
    a.determinant()
}

/// The null vector of λ²M + λC + K near a root λ: one step of inverse iteration.
fn pole_shape(lambda: Complex<f64>) -> nalgebra::SVector<Complex<f64>, 8> {
    let (m, c, k) = (PAPER.m(), PAPER.c(), PAPER.k());
    let a = C8::from_fn(|i, j| {
        let mm = if i == j { m[i] } else { 0.0 };
        lambda * lambda * mm + lambda * c[i][j] + Complex::new(k[i][j], 0.0)
    });
    let b = nalgebra::SVector::<Complex<f64>, 8>::from_fn(|i, _| {
        Complex::new(1.0 + 0.1 * i as f64, 0.3)
    });
    let x = a.lu().solve(&b).unwrap();
    let x = a.lu().solve(&x).unwrap();
    x.unscale(x.norm())
}

#[test]
fn damping_ratios_are_between_zero_and_one_and_the_poles_are_roots() {
    let modes = Modes::of(&Assembly::new(&Vehicle::paper()));
    assert_eq!(modes.modes.len(), 8);
    for (i, md) in modes.modes.iter().enumerate() {
        let z = md.damping_ratio;
        assert!(z > 0.0 && z < 1.0, "mode {i}: ζ = {z}");
        // the damped pole λ = −ζ|λ| + jω_d must be a root of det(λ²M + λC + K)
        let wd = 2.0 * std::f64::consts::PI * md.damped_frequency_hz;
        let mag = wd / (1.0 - z * z).sqrt();
        let lambda = Complex::new(-z * mag, wd);
        let at = characteristic(lambda).norm();
        let near = characteristic(lambda * (1.0 + 1e-5)).norm();
        assert!(
            at < 1e-3 * near,
            "mode {i}: |det| {at:.3e} at the pole, {near:.3e} next to it"
        );
        // the pole's own (complex) shape, by inverse iteration next to it: a wheel hop pole
        // moves its axle's wheels together, a tramp pole in opposition
        if md.label.starts_with("wheel") {
            let (l, r) = if md.label.ends_with("front") {
                (4, 6)
            } else {
                (5, 7)
            };
            let shape = pole_shape(lambda * (1.0 + 1e-9));
            let ratio = shape[l] / shape[r];
            assert!(
                (ratio.norm() - 1.0).abs() < 0.2,
                "mode {i}: |ratio| {}",
                ratio.norm()
            );
            assert_eq!(
                ratio.re > 0.0,
                md.label.starts_with("wheel hop"),
                "mode {i} {}: ratio {ratio}",
                md.label
            );
        }
        eprintln!(
            "mode {i} {}: ζ = {z:.4}, f_d = {:.4} Hz, |det| ratio {:.1e}",
            md.label,
            md.damped_frequency_hz,
            at / near
        );
    }
    // the body modes of this car are lightly damped, well under critical
    assert!(modes.modes[1].damping_ratio < 0.5);
}

#[test]
fn report_json_schema() {
    let v = serde_json::to_value(report()).unwrap();
    let freqs = v["natural_frequencies_hz"].as_array().unwrap();
    assert_eq!(freqs.len(), 8);
    assert!(freqs.iter().all(|f| f.as_f64().is_some_and(|x| x > 0.0)));
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 10);
    let columns = ridelab::pipeline::simulate::COLUMNS;
    for (i, run) in runs.iter().enumerate() {
        let road = if i < 5 { "paper1" } else { "paper2" };
        assert_eq!(run["road"], road);
        assert_eq!(run["speed_kmh"].as_f64().unwrap(), SPEEDS[i % 5]);
        assert!(run["dt"].as_f64().unwrap() > 0.0);
        let peaks = run["peaks"].as_object().unwrap();
        assert_eq!(peaks.len(), columns.len() - 1);
        for c in &columns[1..] {
            assert!(peaks[*c].as_f64().is_some_and(|x| x >= 0.0), "peak {c}");
        }
        assert!(!peaks.contains_key("t"));
        let sc = run["seat_comfort"].as_object().unwrap();
        for key in ["aw_rms", "vdv", "mtvv", "crest_factor", "peak"] {
            assert!(sc[key].as_f64().is_some_and(|x| x >= 0.0), "{key}");
        }
        for key in ["class", "peak_class"] {
            assert!(sc[key].is_string(), "{key}");
        }
        assert!(run["warnings"].is_array());
        // the seat's unweighted peak is the peak of a_seat
        assert_eq!(sc["peak"], peaks["a_seat"]);
    }
}
