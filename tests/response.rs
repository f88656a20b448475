//! Tests of a whole run (`ridelab::pipeline::simulate`, `ridelab::pipeline::response`): the 8-DOF response at
//! the automatic step against an independent RK4 solution of the first-order system at a
//! far finer step, the CSV layout, wheel inputs, default duration and step, equilibrium at
//! every row, element forces, the step limit and the memory of a stored response.

mod common;

use common::{PAPER, PaperCar, natural_modes, paper1, paper2, rel};
use ridelab::model::assembly::Assembly;
use ridelab::model::vehicle::Vehicle;
use ridelab::pipeline::response::{Response, Summary};
use ridelab::pipeline::scenario::{MAX_STEPS, Scenario};
use ridelab::pipeline::simulate::{
    COL_A, COL_ELEMENT, COL_F, COL_ROAD, COL_V, COL_X, COLUMNS, NCOL, plan, run,
};
use ridelab::pipeline::study::simulate;
use ridelab::road::{RoadKind, RoadSpec};

type Profile = fn(f64) -> (f64, f64);

fn profile(kind: RoadKind) -> Profile {
    match kind {
        RoadKind::Paper1 => paper1,
        RoadKind::Paper2 => paper2,
        _ => unreachable!(),
    }
}

/// Wheel inputs (fl, rl, fr, rr) and their rates at t: front at x = v t, rear L behind.
fn inputs(r: Profile, car: &PaperCar, v: f64, t: f64) -> ([f64; 4], [f64; 4]) {
    let (hf, sf) = r(v * t);
    let (hr, sr) = r(v * t - car.wheelbase());
    ([hf, hr, hf, hr], [v * sf, v * sr, v * sf, v * sr])
}

/// The independent model: M (diagonal), C, K from the paper's equations, tyre constants.
struct Model {
    m: [f64; 8],
    c: common::M8,
    k: common::M8,
    kt: [f64; 4],
    ct: [f64; 4],
}

impl Model {
    fn paper() -> Self {
        Self {
            m: PAPER.m(),
            c: PAPER.c(),
            k: PAPER.k(),
            kt: PAPER.kt(),
            ct: PAPER.ct(),
        }
    }

    /// q̈ = M⁻¹ (K_g u + C_g u̇ − C q̇ − K q).
    fn accel(&self, q: &[f64; 8], qd: &[f64; 8], u: &[f64; 4], ud: &[f64; 4]) -> [f64; 8] {
        let mut a = [0.0; 8];
        for i in 0..8 {
            let mut f = 0.0;
            for j in 0..8 {
                f -= self.k[i][j] * q[j] + self.c[i][j] * qd[j];
            }
            if i >= 4 {
                f += self.kt[i - 4] * u[i - 4] + self.ct[i - 4] * ud[i - 4];
            }
            a[i] = f / self.m[i];
        }
        a
    }
}

/// Classical RK4 on (q, q̇) with `sub` sub-steps per output step `dt`; returns for each
/// output time (q, q̈) (accelerations from the equations at that instant).
fn rk4_reference(
    road: Profile,
    v: f64,
    dt: f64,
    steps: u64,
    sub: usize,
) -> Vec<([f64; 8], [f64; 8])> {
    let md = Model::paper();
    let h = dt / sub as f64;
    let deriv = |t: f64, y: &[f64; 16]| -> [f64; 16] {
        let (u, ud) = inputs(road, &PAPER, v, t);
        let q: [f64; 8] = y[..8].try_into().unwrap();
        let qd: [f64; 8] = y[8..].try_into().unwrap();
        let a = md.accel(&q, &qd, &u, &ud);
        let mut out = [0.0; 16];
        out[..8].copy_from_slice(&qd);
        out[8..].copy_from_slice(&a);
        out
    };
    let axpy = |y: &[f64; 16], k: &[f64; 16], s: f64| {
        let mut o = *y;
        for i in 0..16 {
            o[i] += s * k[i];
        }
        o
    };
    let mut y = [0.0; 16];
    let sample = |t: f64, y: &[f64; 16]| {
        let d = deriv(t, y);
        (y[..8].try_into().unwrap(), d[8..].try_into().unwrap())
    };
    let mut out = vec![sample(0.0, &y)];
    for n in 0..steps {
        for s in 0..sub {
            let t = n as f64 * dt + s as f64 * h;
            let k1 = deriv(t, &y);
            let k2 = deriv(t + h / 2.0, &axpy(&y, &k1, h / 2.0));
            let k3 = deriv(t + h / 2.0, &axpy(&y, &k2, h / 2.0));
            let k4 = deriv(t + h, &axpy(&y, &k3, h));
            for i in 0..16 {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        out.push(sample((n + 1) as f64 * dt, &y));
    }
    out
}

#[test]
fn whole_response_matches_a_fine_rk4_solution_within_half_a_percent() {
    let mut worst = (0.0f64, String::new());
    for kind in [RoadKind::Paper1, RoadKind::Paper2] {
        for kmh in [60.0, 180.0] {
            let sc = Scenario::new(RoadSpec::new(kind), kmh);
            let (plan, resp, summary) = simulate(&Vehicle::paper(), &sc).unwrap();
            let v = kmh / 3.6;
            // far finer: at most 25 µs, at least 4 sub-steps per engine step
            let sub = ((plan.dt / 2.5e-5).ceil() as usize).max(4);
            let reference = rk4_reference(profile(kind), v, plan.dt, plan.steps, sub);
            assert_eq!(reference.len(), resp.len());
            let masses = PAPER.m();
            // (column, acceleration?, DOF, factor) of the reference rows (q, q̈)
            let checks = [
                ("x_seat", false, 0, 1.0),
                ("x_body", false, 1, 1.0),
                ("x_pitch", false, 2, 1.0),
                ("x_roll", false, 3, 1.0),
                ("a_seat", true, 0, 1.0),
                ("a_body", true, 1, 1.0),
                ("a_pitch", true, 2, 1.0),
                ("a_roll", true, 3, 1.0),
                ("f_seat", true, 0, masses[0]),
                ("f_body", true, 1, masses[1]),
            ];
            for &(name, accel, dof, factor) in &checks {
                let c = COLUMNS.iter().position(|x| *x == name).unwrap();
                let want = reference
                    .iter()
                    .map(|r| factor * if accel { r.1[dof] } else { r.0[dof] })
                    .fold(0.0f64, |a, b| a.max(b.abs()));
                let got = resp.column(c).fold(0.0f64, |a, b| a.max(b.abs()));
                let e = rel(got, want);
                eprintln!(
                    "{kind:?} {kmh} km/h {name}: engine {got:.6e}, RK4 {want:.6e}, {:.4} %",
                    e * 100.0
                );
                assert!(
                    e < 5e-3,
                    "{kind:?} {kmh} km/h: peak {name} {got} vs RK4 {want}"
                );
                assert_eq!(summary.peaks.get(name).unwrap().value, got);
                if e > worst.0 {
                    worst = (e, format!("{kind:?} {kmh} {name}"));
                }
            }
        }
    }
    eprintln!(
        "largest relative peak error: {:.4} % ({})",
        worst.0 * 100.0,
        worst.1
    );
}

#[test]
fn csv_header_and_rows() {
    let dofs = [
        "seat", "body", "pitch", "roll", "wheel_fl", "wheel_rl", "wheel_fr", "wheel_rr",
    ];
    let mut want: Vec<String> = vec!["t".into()];
    for p in ["x", "v", "a"] {
        want.extend(dofs.iter().map(|d| format!("{p}_{d}")));
    }
    want.extend(["road_fl", "road_rl", "road_fr", "road_rr"].map(String::from));
    want.extend(["f_seat", "f_body", "m_pitch", "m_roll"].map(String::from));
    want.push("force_seat".into());
    for e in ["susp", "tire"] {
        want.extend(["fl", "rl", "fr", "rr"].map(|c| format!("force_{e}_{c}")));
    }
    assert_eq!(COLUMNS.to_vec(), want);
    assert_eq!(NCOL, want.len());
    let sc = Scenario::default().with_duration(0.5).with_dt(1e-3);
    let (plan, resp, _) = simulate(&Vehicle::paper(), &sc).unwrap();
    let csv = resp.to_csv();
    let mut lines = csv.lines();
    assert_eq!(lines.next().unwrap(), want.join(","));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len() as u64, plan.steps + 1);
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), NCOL);
        assert_eq!(r.as_slice(), resp.row(i), "row {i} does not round-trip");
        assert!((r[0] - i as f64 * 1e-3).abs() < 1e-12);
    }
}

#[test]
fn rear_input_is_the_front_input_delayed_by_wheelbase_over_speed() {
    // 90 km/h = 25 m/s: the wheelbase 2.5 m takes 0.1 s = 100 steps of 1 ms
    let sc = Scenario::new(RoadSpec::new(RoadKind::Paper1), 90.0).with_dt(1e-3);
    let (_, resp, _) = simulate(&Vehicle::paper(), &sc).unwrap();
    let v = 90.0 / 3.6;
    let mut seen = 0;
    for i in 0..resp.len() {
        let r = resp.row(i);
        let (u, _) = inputs(paper1, &PAPER, v, r[0]);
        for c in 0..4 {
            assert!(
                (r[COL_ROAD + c] - u[c]).abs() < 1e-12,
                "t = {}, corner {c}",
                r[0]
            );
        }
        if i >= 100 {
            let front_before = resp.row(i - 100)[COL_ROAD];
            assert!(
                (r[COL_ROAD + 1] - front_before).abs() < 1e-9,
                "t = {}",
                r[0]
            );
            assert!((r[COL_ROAD + 3] - resp.row(i - 100)[COL_ROAD + 2]).abs() < 1e-9);
            if front_before > 0.0 {
                seen += 1;
            }
        }
    }
    assert!(seen > 50, "the bumps reached the rear wheels");
}

#[test]
fn default_duration_and_automatic_step() {
    let (f, _) = natural_modes(&PAPER.m(), &PAPER.k());
    let t_min = 1.0 / f[7];
    for (kind, end, width) in [(RoadKind::Paper1, 17.0, 1.0), (RoadKind::Paper2, 13.6, 0.3)] {
        for kmh in [60.0, 90.0, 120.0, 150.0, 180.0] {
            let v = kmh / 3.6;
            let vehicle = Vehicle::paper();
            let sc = Scenario::new(RoadSpec::new(kind), kmh);
            let asm = Assembly::new(&vehicle);
            let road = sc.road.build().unwrap();
            let p = plan(&vehicle, &sc, &asm, &road).unwrap();
            let duration = (end + 2.5) / v + 3.0;
            assert!(
                p.duration >= duration - 1e-9 && p.duration <= duration + p.dt * (1.0 + 1e-9),
                "{kind:?} {kmh}: {} vs {duration} (dt {})",
                p.duration,
                p.dt
            );
            assert_eq!(p.duration, p.steps as f64 * p.dt);
            let shortest = t_min.min(width / v);
            assert!(
                shortest / p.dt >= 50.0 * (1.0 - 1e-9),
                "{kind:?} {kmh}: {} steps",
                shortest / p.dt
            );
            assert!(shortest / p.dt <= 50.0 * (1.0 + 1e-6), "needlessly fine");
            assert!(p.auto_dt);
        }
    }
}

/// Largest equilibrium residual |M a + C v + K d − K_g u − C_g u̇| of a run, per DOF,
/// relative to (a) the sum of the |terms| of the same row and DOF, (b) the largest such
/// sum of that DOF over the run.
fn equilibrium_residual(kind: RoadKind, kmh: f64, dt: Option<f64>) -> (f64, f64) {
    let md = Model::paper();
    let mut sc = Scenario::new(RoadSpec::new(kind), kmh);
    sc.dt = dt;
    let (_, resp, _) = simulate(&Vehicle::paper(), &sc).unwrap();
    let v = kmh / 3.6;
    let mut per_row = 0.0f64;
    let mut res_max = [0.0f64; 8];
    let mut scale_max = [0.0f64; 8];
    for i in 0..resp.len() {
        let r = resp.row(i);
        let (u, ud) = inputs(profile(kind), &PAPER, v, r[0]);
        for d in 0..8 {
            let mut terms = vec![md.m[d] * r[COL_A + d]];
            for j in 0..8 {
                terms.push(md.c[d][j] * r[COL_V + j]);
                terms.push(md.k[d][j] * r[COL_X + j]);
            }
            if d >= 4 {
                terms.push(-md.kt[d - 4] * u[d - 4]);
                terms.push(-md.ct[d - 4] * ud[d - 4]);
            }
            let res: f64 = terms.iter().sum::<f64>().abs();
            let scale: f64 = terms.iter().map(|x| x.abs()).sum();
            if scale > 0.0 {
                per_row = per_row.max(res / scale);
            }
            res_max[d] = res_max[d].max(res);
            scale_max[d] = scale_max[d].max(scale);
        }
    }
    let per_run = (0..8)
        .map(|d| res_max[d] / scale_max[d])
        .fold(0.0, f64::max);
    (per_row, per_run)
}

#[test]
fn equilibrium_holds_at_every_row() {
    for (kind, kmh) in [(RoadKind::Paper1, 60.0), (RoadKind::Paper2, 180.0)] {
        let (per_row, per_run) = equilibrium_residual(kind, kmh, None);
        eprintln!(
            "{kind:?} {kmh}: residual {per_row:.2e} of the row's terms, {per_run:.2e} of the run's"
        );
        assert!(per_run < 1e-9, "{kind:?} {kmh}: residual {per_run}");
        assert!(per_row < 1e-8, "{kind:?} {kmh}: residual {per_row}");
    }
}

#[test]
fn equilibrium_holds_at_every_row_relative_to_its_own_terms() {
    let (per_row, _) = equilibrium_residual(RoadKind::Paper2, 180.0, None);
    assert!(per_row < 1e-9, "residual {per_row} of the row's terms");
    let (per_row, _) = equilibrium_residual(RoadKind::Paper1, 180.0, Some(2e-5));
    assert!(
        per_row < 1e-9,
        "dt = 2e-5 s: residual {per_row} of the row's terms"
    );
}

#[test]
fn element_and_inertial_forces_are_consistent_with_the_rows() {
    let sc = Scenario::new(RoadSpec::new(RoadKind::Paper1), 120.0);
    let (_, resp, summary) = simulate(&Vehicle::paper(), &sc).unwrap();
    let g = PAPER.g;
    let ahead = [g.lf, -g.lr, g.lf, -g.lr];
    let left = [g.ll, g.ll, -g.lrt, -g.lrt];
    let ks = [PAPER.k_front, PAPER.k_rear, PAPER.k_front, PAPER.k_rear];
    let cs = [PAPER.c_front, PAPER.c_rear, PAPER.c_front, PAPER.c_rear];
    let v = 120.0 / 3.6;
    for i in 0..resp.len() {
        let r = resp.row(i);
        let x = |d: usize| r[COL_X + d];
        let xd = |d: usize| r[COL_V + d];
        let (u, ud) = inputs(paper1, &PAPER, v, r[0]);
        let close = |got: f64, want: f64, what: &str| {
            assert!(
                (got - want).abs() <= 1e-9 * want.abs() + 1e-9,
                "t = {}: {what} {got} vs {want}",
                r[0]
            );
        };
        // seat: z_p − (z_f − (L_f − L_psf)θ + (L_l − L_psl)φ)
        let seat = |y: &dyn Fn(usize) -> f64| {
            y(0) - (y(1) - (g.lf - g.lpsf) * y(2) + (g.ll - g.lpsl) * y(3))
        };
        close(
            r[COL_ELEMENT],
            PAPER.k_seat * seat(&x) + PAPER.c_seat * seat(&xd),
            "force_seat",
        );
        for c in 0..4 {
            let s = |y: &dyn Fn(usize) -> f64| y(1) - ahead[c] * y(2) + left[c] * y(3) - y(4 + c);
            close(
                r[COL_ELEMENT + 1 + c],
                ks[c] * s(&x) + cs[c] * s(&xd),
                "suspension",
            );
            let tyre = PAPER.kt()[c] * (x(4 + c) - u[c]) + PAPER.ct()[c] * (xd(4 + c) - ud[c]);
            close(r[COL_ELEMENT + 5 + c], tyre, "tyre");
        }
        for d in 0..4 {
            close(r[COL_F + d], PAPER.m()[d] * r[COL_A + d], "inertial force");
        }
    }
    // the summary's peaks and their times are those of the stored rows, every column
    for (c, name) in COLUMNS.iter().enumerate().skip(1) {
        let (mut best, mut when) = (0.0f64, 0.0);
        for i in 0..resp.len() {
            let a = resp.row(i)[c].abs();
            if a > best {
                best = a;
                when = resp.row(i)[0];
            }
        }
        let p = summary.peaks.get(name).unwrap();
        assert_eq!(p.value, best, "{name}");
        assert_eq!(summary.peak_times[name].as_f64().unwrap(), when, "{name}");
    }
    assert!(summary.peaks.get("force_tire_fl").unwrap().value > 1000.0);
    // lift-off warnings: a tyre whose tension exceeds its static load, first time and
    // time airborne, as read from the rows
    let loads = Assembly::new(&Vehicle::paper()).static_tyre_loads();
    let mut expected = Vec::new();
    for (c, corner) in ["fl", "rl", "fr", "rr"].iter().enumerate() {
        let lifted: Vec<f64> = (0..resp.len())
            .map(|i| resp.row(i))
            .filter(|r| r[COL_ELEMENT + 5 + c] > loads[c])
            .map(|r| r[0])
            .collect();
        if let Some(first) = lifted.first() {
            expected.push(format!(
                "wheel_{corner} leaves the ground at t = {first:.4} s ({:.4} s",
                lifted.len() as f64 * summary.dt
            ));
        }
    }
    let lift: Vec<&ridelab::message::Message> = summary
        .warnings
        .iter()
        .filter(|w| w.contains("leaves the ground"))
        .collect();
    assert_eq!(lift.len(), expected.len(), "{:?}", summary.warnings);
    assert!(
        !expected.is_empty(),
        "the 0.1 m bump at 120 km/h throws the wheels"
    );
    for (w, e) in lift.iter().zip(&expected) {
        assert!(w.starts_with(e.as_str()), "{w} vs {e}");
    }
}

#[test]
fn step_limit_is_enforced() {
    let vehicle = Vehicle::paper();
    let asm = Assembly::new(&vehicle);
    let dt = 1.0 / 1024.0; // exact in binary
    let at_limit = MAX_STEPS as f64 * dt;
    let sc = Scenario::default().with_dt(dt).with_duration(at_limit);
    let road = sc.road.build().unwrap();
    let p = plan(&vehicle, &sc, &asm, &road).unwrap();
    assert_eq!(p.steps, 20_000_000);
    let over = sc.clone().with_duration(at_limit + dt);
    let e = plan(&vehicle, &over, &asm, &road).unwrap_err();
    assert_eq!(e.field, "dt");
    // the smallest step with the default duration is refused before anything is allocated
    let e = simulate(&vehicle, &Scenario::default().with_dt(1e-7)).unwrap_err();
    assert_eq!(e.field, "dt");
    assert!(e.message.contains("20000000"), "{e}");
    // and a step below the smallest is refused on its own
    let e = simulate(&vehicle, &Scenario::default().with_dt(1e-9)).unwrap_err();
    assert_eq!(e.field, "dt");
    assert!(e.message.contains("at least 1e-7"), "{e}");
    // a stored run is refused for its bytes: 20 M rows would be 6.7 GB
    let e = simulate(&vehicle, &sc).unwrap_err();
    assert_eq!(e.field, "dt");
    assert!(e.message.contains("rows stored"), "{e}");
}

#[test]
fn stored_response_memory_is_rows_times_columns() {
    let sc = Scenario::new(RoadSpec::new(RoadKind::Paper2), 150.0);
    let mut obs = (Response::default(), Summary::new());
    let p = run(&Vehicle::paper(), &sc, &mut obs).unwrap();
    let rows = p.steps as usize + 1;
    assert_eq!(obs.0.len(), rows);
    assert_eq!(obs.0.data.len(), rows * NCOL);
    assert_eq!(
        obs.0.data.capacity(),
        rows * NCOL,
        "reserved more than needed"
    );
    assert_eq!(obs.0.dt, p.dt);
    // a second run with the same observer clears and reuses it
    let p2 = run(&Vehicle::paper(), &sc.clone().with_duration(1.0), &mut obs).unwrap();
    assert_eq!(obs.0.len(), p2.steps as usize + 1);
    assert_eq!(obs.0.row(0)[0], 0.0);
}

#[test]
fn rows_and_values_between_the_stored_rows_are_linear() {
    // Three rows, every column k of row i holding i·10 + k, dt = 0.5 s.
    let mut data = Vec::new();
    for i in 0..3 {
        for k in 0..NCOL {
            data.push((i * 10 + k) as f64);
        }
    }
    let r = Response {
        dt: 0.5,
        speed: 1.0,
        data,
    };
    let row = r.row_at(0.625).unwrap(); // a quarter of the way from row 1 to row 2
    for (k, v) in row.iter().enumerate() {
        assert!((v - (12.5 + k as f64)).abs() < 1e-12, "column {k}: {v}");
    }
    assert_eq!(r.row_at(-3.0).unwrap()[5], 5.0, "clamped to the start");
    assert_eq!(r.row_at(99.0).unwrap()[5], 25.0, "clamped to the end");
    assert_eq!(r.value_at(7, 0.25), Some(12.0));
    assert_eq!(r.value_at(7, -0.1), None, "outside the run");
    assert_eq!(r.value_at(7, 1.01), None, "outside the run");
    assert_eq!(r.value_at(NCOL, 0.25), None, "no such column");
    assert!(Response::default().row_at(0.0).is_none());
}
