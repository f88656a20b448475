//! Tests of the generic Newmark integrator (`ridelab::solver::newmark`) against closed-form
//! solutions: SDOF free and forced vibration, convergence order, energy, period
//! elongation, a 2-DOF system by modal superposition, numerical dissipation, bad inputs.

use nalgebra::{SMatrix, SVector};
use ridelab::solver::newmark::{Newmark, State};
use std::f64::consts::PI;

type M1 = SMatrix<f64, 1, 1>;
type V1 = SVector<f64, 1>;

fn m1(x: f64) -> M1 {
    M1::new(x)
}

/// Runs an SDOF oscillator with load `f(t)` from (x0, v0) for `n` steps of `dt`,
/// returning x at t = 0, dt, … n·dt (and the final state).
fn sdof(
    (m, c, k): (f64, f64, f64),
    (gamma, beta): (f64, f64),
    (x0, v0): (f64, f64),
    dt: f64,
    n: usize,
    f: impl Fn(f64) -> f64,
) -> (Vec<f64>, Vec<f64>) {
    let nm = Newmark::with_parameters(m1(m), m1(c), m1(k), dt, gamma, beta).unwrap();
    let mut s = State::<1> {
        d: V1::new(x0),
        v: V1::new(v0),
        a: V1::zeros(),
    };
    s.a = nm
        .initial_acceleration(&V1::new(f(0.0)), &s.d, &s.v)
        .unwrap();
    let mut xs = vec![x0];
    let mut vs = vec![v0];
    for i in 1..=n {
        nm.step(&mut s, &V1::new(f(i as f64 * dt)));
        xs.push(s.d[0]);
        vs.push(s.v[0]);
    }
    (xs, vs)
}

const AVG: (f64, f64) = (0.5, 0.25);

/// Free vibration of m ẍ + c ẋ + k x = 0 from (x0, 0): the closed form.
fn free_closed_form(m: f64, c: f64, k: f64, x0: f64, t: f64) -> f64 {
    let wn = (k / m).sqrt();
    let z = c / (2.0 * (k * m).sqrt());
    let wd = wn * (1.0 - z * z).sqrt();
    x0 * (-z * wn * t).exp() * ((wd * t).cos() + z * wn / wd * (wd * t).sin())
}

#[test]
fn sdof_undamped_free_vibration_matches_cosine() {
    let (m, k) = (2.0, 2.0 * (2.0 * PI).powi(2)); // 1 Hz
    let dt = 1e-3;
    let n = 3000; // three periods
    let (x, _) = sdof((m, 0.0, k), AVG, (0.05, 0.0), dt, n, |_| 0.0);
    let err = x
        .iter()
        .enumerate()
        .map(|(i, &xi)| (xi - free_closed_form(m, 0.0, k, 0.05, i as f64 * dt)).abs())
        .fold(0.0, f64::max);
    // phase error after 3 periods: 3·2π·(ωΔt)²/12 ≈ 6.2e-5 rad → 3.1e-6 m
    assert!(err < 5e-6, "max error {err}");
    assert!(err > 0.0);
}

#[test]
fn sdof_damped_free_vibration_matches_closed_form() {
    let (m, k) = (1.0, (2.0 * PI * 2.0).powi(2)); // 2 Hz
    let c = 2.0 * 0.05 * (k * m).sqrt(); // ζ = 0.05
    let dt = 5e-4;
    let n = 4000;
    let (x, _) = sdof((m, c, k), AVG, (1.0, 0.0), dt, n, |_| 0.0);
    let err = x
        .iter()
        .enumerate()
        .map(|(i, &xi)| (xi - free_closed_form(m, c, k, 1.0, i as f64 * dt)).abs())
        .fold(0.0, f64::max);
    assert!(err < 2e-4, "max error {err}");
    // decays as e^{−ζωt}: from t = 1.5 s (3 periods) on, the envelope is e^{−0.05·4π·1.5} ≈ 0.39
    let tail = x[3000..].iter().fold(0.0f64, |a, b| a.max(b.abs()));
    assert!(tail < 0.395 && tail > 0.37, "envelope {tail}");
}

/// Exact response of m ẍ + c ẋ + k x = F0 sin Ωt from rest: steady state + transient.
fn forced_closed_form(m: f64, c: f64, k: f64, f0: f64, w: f64, t: f64) -> f64 {
    let wn = (k / m).sqrt();
    let z = c / (2.0 * (k * m).sqrt());
    let wd = wn * (1.0 - z * z).sqrt();
    let d = (k - m * w * w).powi(2) + (c * w).powi(2);
    let p = f0 * (k - m * w * w) / d; // x_p = P sin Ωt + Q cos Ωt
    let q = -f0 * c * w / d;
    let xp = p * (w * t).sin() + q * (w * t).cos();
    // transient e^{−ζωt}(A cos ω_d t + B sin ω_d t) with x(0) = 0, ẋ(0) = 0
    let a = -q;
    let b = (z * wn * a - p * w) / wd;
    xp + (-z * wn * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin())
}

#[test]
fn sdof_harmonic_forcing_matches_steady_state_plus_transient() {
    let (m, k) = (10.0, 10.0 * (2.0 * PI * 1.5).powi(2));
    let c = 2.0 * 0.1 * (k * m).sqrt();
    let (f0, w) = (100.0, 2.0 * PI * 2.2);
    let dt = 2e-4;
    let n = 40_000; // 8 s: transient and steady state
    let (x, _) = sdof((m, c, k), AVG, (0.0, 0.0), dt, n, |t| f0 * (w * t).sin());
    let amp = x.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let err = x
        .iter()
        .enumerate()
        .map(|(i, &xi)| (xi - forced_closed_form(m, c, k, f0, w, i as f64 * dt)).abs())
        .fold(0.0, f64::max);
    assert!(err < 1e-4 * amp, "max error {err} of amplitude {amp}");
    // the steady-state amplitude F0/√((k−mΩ²)² + (cΩ)²) is reached at the end
    let xs = f0 / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt();
    let last = x[35_000..].iter().fold(0.0f64, |a, b| a.max(b.abs()));
    assert!((last / xs - 1.0).abs() < 2e-3, "{last} vs {xs}");
}

#[test]
fn average_acceleration_is_second_order() {
    let (m, k) = (1.0, (2.0 * PI).powi(2));
    let c = 2.0 * 0.05 * (k * m).sqrt();
    let (f0, w) = (5.0, 2.0 * PI * 0.7);
    let t_end = 3.0;
    let err = |dt: f64| {
        let n = (t_end / dt).round() as usize;
        let (x, _) = sdof((m, c, k), AVG, (0.2, 0.0), dt, n, |t| f0 * (w * t).sin());
        x.iter()
            .enumerate()
            .map(|(i, &xi)| {
                let t = i as f64 * dt;
                // superpose the free response from x0 = 0.2 and the forced one from rest
                let exact =
                    free_closed_form(m, c, k, 0.2, t) + forced_closed_form(m, c, k, f0, w, t);
                (xi - exact).abs()
            })
            .fold(0.0, f64::max)
    };
    let dt = 0.01;
    let (e1, e2, e3) = (err(dt), err(dt / 2.0), err(dt / 4.0));
    let p1 = (e1 / e2).log2();
    let p2 = (e2 / e3).log2();
    eprintln!("errors {e1:.3e} {e2:.3e} {e3:.3e}: orders {p1:.4} {p2:.4}");
    assert!((p1 - 2.0).abs() < 0.1, "order {p1}");
    assert!((p2 - 2.0).abs() < 0.1, "order {p2}");
}

#[test]
fn undamped_energy_is_conserved_over_10000_steps() {
    let (m, k) = (3.0, 1200.0);
    let dt = 0.013; // ωΔt = 0.26: coarse on purpose
    let (x, v) = sdof((m, 0.0, k), AVG, (0.1, -0.4), dt, 10_000, |_| 0.0);
    let e = |i: usize| 0.5 * k * x[i] * x[i] + 0.5 * m * v[i] * v[i];
    let e0 = e(0);
    let worst = (0..x.len())
        .map(|i| (e(i) / e0 - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-10, "energy drift {worst}");
}

/// Period of a sampled oscillation from its zero up-crossings (linear interpolation, which
/// is exact to O(Δt³) at a crossing since the curvature vanishes there).
fn measured_period(x: &[f64], dt: f64) -> f64 {
    let mut crossings = Vec::new();
    for i in 1..x.len() {
        if x[i - 1] < 0.0 && x[i] >= 0.0 {
            crossings.push((i as f64 - 1.0 + x[i - 1] / (x[i - 1] - x[i])) * dt);
        }
    }
    let n = crossings.len() - 1;
    (crossings[n] - crossings[0]) / n as f64
}

#[test]
fn period_elongation_matches_the_known_formula() {
    let (m, k) = (1.0, (2.0 * PI).powi(2));
    let w = (k / m).sqrt();
    for steps_per_period in [20.0, 40.0, 80.0] {
        let t = 2.0 * PI / w;
        let dt = t / steps_per_period;
        let (x, _) = sdof(
            (m, 0.0, k),
            AVG,
            (1.0, 0.0),
            dt,
            (600.0 * steps_per_period) as usize,
            |_| 0.0,
        );
        let elong = measured_period(&x, dt) / t - 1.0;
        let wdt = w * dt;
        let approx = wdt * wdt / 12.0;
        // exact for the trapezoidal rule: ω̄Δt = 2 atan(ωΔt/2)
        let exact = wdt / (2.0 * (wdt / 2.0).atan()) - 1.0;
        eprintln!(
            "N = {steps_per_period}: ΔT/T = {elong:.6e}, (ωΔt)²/12 = {approx:.6e}, exact {exact:.6e}"
        );
        assert!((elong / approx - 1.0).abs() < 0.02, "{elong} vs {approx}");
        assert!((elong / exact - 1.0).abs() < 1e-4, "{elong} vs {exact}");
    }
}

#[test]
fn two_dof_matches_modal_superposition() {
    // M = diag(m1, m2), K = [[k1 + k2, −k2], [−k2, k2]], Rayleigh damping C = αM + βK.
    let (ma, mb, k1, k2) = (2.0, 1.0, 400.0, 200.0);
    let (alpha, beta) = (0.3, 0.002);
    let m = SMatrix::<f64, 2, 2>::new(ma, 0.0, 0.0, mb);
    let k = SMatrix::<f64, 2, 2>::new(k1 + k2, -k2, -k2, k2);
    let x0 = [0.01, -0.02];
    // Eigenvalues of det(K − λM) = 0: ma·mb λ² − (ma k2 + mb(k1+k2)) λ + k1 k2 = 0.
    let qa = ma * mb;
    let qb = -(ma * k2 + mb * (k1 + k2));
    let qc = k1 * k2;
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    let lams = [(-qb - disc) / (2.0 * qa), (-qb + disc) / (2.0 * qa)];
    // shape: (k1 + k2 − λ ma) φ1 = k2 φ2 → φ = (k2, k1 + k2 − λ ma), mass-normalised
    let modes: Vec<(f64, [f64; 2])> = lams
        .iter()
        .map(|&l| {
            let p = [k2, k1 + k2 - l * ma];
            let n = (ma * p[0] * p[0] + mb * p[1] * p[1]).sqrt();
            (l, [p[0] / n, p[1] / n])
        })
        .collect();
    for damped in [false, true] {
        let (al, be) = if damped { (alpha, beta) } else { (0.0, 0.0) };
        let c = m * al + k * be;
        let exact = |t: f64| -> [f64; 2] {
            let mut x = [0.0; 2];
            for &(l, p) in &modes {
                let w = l.sqrt();
                let z = (al / w + be * w) / 2.0;
                let wd = w * (1.0 - z * z).sqrt();
                let q0 = p[0] * ma * x0[0] + p[1] * mb * x0[1];
                let q = q0 * (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin());
                x[0] += p[0] * q;
                x[1] += p[1] * q;
            }
            x
        };
        let dt = 2e-4;
        let nm = Newmark::new(m, c, k, dt).unwrap();
        let mut s = State::<2> {
            d: SVector::from(x0),
            v: SVector::zeros(),
            a: SVector::zeros(),
        };
        s.a = nm
            .initial_acceleration(&SVector::zeros(), &s.d, &s.v)
            .unwrap();
        let mut worst = 0.0f64;
        for i in 1..=10_000 {
            nm.step(&mut s, &SVector::zeros());
            let e = exact(i as f64 * dt);
            worst = worst.max((s.d[0] - e[0]).abs()).max((s.d[1] - e[1]).abs());
        }
        assert!(worst < 2e-6, "damped {damped}: max error {worst}");
    }
}

#[test]
fn gamma_above_half_dissipates_energy_and_half_does_not() {
    let (m, k) = (1.0, (2.0 * PI * 5.0).powi(2));
    let dt = 0.01; // ωΔt ≈ 0.31
    let energy = |gamma: f64, beta: f64| {
        let (x, v) = sdof((m, 0.0, k), (gamma, beta), (1.0, 0.0), dt, 2000, |_| 0.0);
        let e = |i: usize| 0.5 * k * x[i] * x[i] + 0.5 * m * v[i] * v[i];
        e(x.len() - 1) / e(0)
    };
    let kept = energy(0.5, 0.25);
    let damped = energy(0.6, 0.3025);
    assert!((kept - 1.0).abs() < 1e-10, "γ = ½ keeps {kept}");
    // numerical damping ratio ≈ (γ − ½)ωΔt/2 ≈ 0.016: energy ∝ e^{−2ξωt}, t = 20 s
    assert!(damped < 1e-3, "γ = 0.6 keeps {damped}");
    assert!(damped > 0.0);
}

#[test]
fn bad_dt_is_refused_naming_dt() {
    for dt in [0.0, -1e-3, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let r = Newmark::new(m1(1.0), m1(0.0), m1(1.0), dt);
        let e = r.expect_err(&format!("dt = {dt} accepted"));
        assert_eq!(e.field, "dt", "dt = {dt}: {e}");
    }
    let e = Newmark::with_parameters(m1(1.0), m1(0.0), m1(1.0), f64::NAN, 0.5, 0.25).unwrap_err();
    assert_eq!(e.field, "dt");
    let e = Newmark::with_parameters(m1(1.0), m1(0.0), m1(1.0), 1e-3, 0.5, f64::NAN).unwrap_err();
    assert_eq!(e.field, "beta");
    let e = Newmark::with_parameters(m1(1.0), m1(0.0), m1(1.0), 1e-3, f64::NAN, 0.25).unwrap_err();
    assert_eq!(e.field, "gamma");
}

/// The 8-DOF paper vehicle released from a body displacement under a harmonic road load: the
/// step with the CPU's fused multiply-adds (where it has them) and the portable arithmetic
/// (wasm32's) agree to round-off over 40 000 steps, and both conserve the equations of motion.
#[test]
fn fused_and_portable_steps_agree_to_round_off() {
    use ridelab::model::assembly::Assembly;
    use ridelab::model::vehicle::Vehicle;
    let asm = Assembly::new(&Vehicle::paper());
    let dt = 1e-4;
    let fused = Newmark::new(asm.m, asm.c, asm.k, dt).unwrap();
    let portable = fused.clone().portable();
    let mut s = [State::<8>::rest(), State::<8>::rest()];
    for st in &mut s {
        st.d[1] = 0.01;
        st.a = fused
            .initial_acceleration(&SVector::zeros(), &st.d, &st.v)
            .unwrap();
    }
    let (mut worst, mut scale) = (0.0_f64, 0.0_f64);
    for n in 1..=40_000 {
        let t = n as f64 * dt;
        let mut f = SVector::<f64, 8>::zeros();
        f[4] = 500.0 * (2.0 * PI * 3.0 * t).sin();
        f[7] = 300.0 * (2.0 * PI * 7.0 * t).cos();
        fused.step(&mut s[0], &f);
        portable.step(&mut s[1], &f);
        for i in 0..8 {
            worst = worst.max((s[0].d[i] - s[1].d[i]).abs());
            scale = scale.max(s[1].d[i].abs());
        }
    }
    assert!(scale > 1e-3, "the vehicle moved ({scale} m)");
    assert!(worst <= 1e-12 * scale, "{worst:e} m apart on {scale:e} m");
    // Equilibrium M a + C v + K d = F holds to round-off in both.
    let t = 40_000.0 * dt;
    let mut f = SVector::<f64, 8>::zeros();
    f[4] = 500.0 * (2.0 * PI * 3.0 * t).sin();
    f[7] = 300.0 * (2.0 * PI * 7.0 * t).cos();
    for st in &s {
        let r = asm.m * st.a + asm.c * st.v + asm.k * st.d - f;
        assert!(r.amax() < 1e-6, "residual {:e} N", r.amax());
    }
}

/// The carried-predictor step (the linear run's loop) against the step that recomputes the
/// predictors from (d, v, a): the same trajectory to round-off over 40 000 steps of the 8-DOF
/// vehicle under harmonic wheel loads, for average acceleration and for a damped member
/// (γ = 0.6, β = 0.3), with and without fused multiply-adds, and the equations of motion hold
/// at the end.
#[test]
fn carried_predictors_follow_the_plain_step() {
    use ridelab::model::assembly::Assembly;
    use ridelab::model::vehicle::Vehicle;
    let asm = Assembly::new(&Vehicle::paper());
    let dt = 1e-4;
    for (gamma, beta, portable) in [
        (0.5, 0.25, false),
        (0.6, 0.3, false),
        (0.5, 0.25, true),
        (0.6, 0.3, true),
    ] {
        let nm = Newmark::with_parameters(asm.m, asm.c, asm.k, dt, gamma, beta).unwrap();
        // Both kernels: the fused one (where the CPU has FMA) and wasm32's arithmetic.
        let nm = if portable { nm.portable() } else { nm };
        let load = |t: f64| {
            let mut f = SVector::<f64, 8>::zeros();
            f[4] = 500.0 * (2.0 * PI * 3.0 * t).sin();
            f[7] = 300.0 * (2.0 * PI * 7.0 * t).cos();
            f
        };
        let mut plain = State::<8>::rest();
        plain.d[1] = 0.01;
        plain.a = nm
            .initial_acceleration(&load(0.0), &plain.d, &plain.v)
            .unwrap();
        let mut carried = plain;
        let mut p = nm.predictors(&carried);
        let (mut worst, mut scale) = (0.0_f64, 0.0_f64);
        for n in 1..=40_000 {
            let f = load(n as f64 * dt);
            nm.step(&mut plain, &f);
            nm.step_carried(&mut p, &mut carried, &(nm.load_gain() * f));
            for i in 0..8 {
                worst = worst.max((plain.d[i] - carried.d[i]).abs());
                worst = worst.max(dt * (plain.v[i] - carried.v[i]).abs());
                scale = scale.max(plain.d[i].abs());
            }
        }
        assert!(scale > 1e-3, "γ = {gamma}: the vehicle moved ({scale} m)");
        assert!(
            worst <= 1e-11 * scale,
            "γ = {gamma}: {worst:e} apart on {scale:e} m"
        );
        let f = load(40_000.0 * dt);
        let r = asm.m * carried.a + asm.c * carried.v + asm.k * carried.d - f;
        assert!(r.amax() < 1e-6, "γ = {gamma}: residual {:e} N", r.amax());
    }
}
