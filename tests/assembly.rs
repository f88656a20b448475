//! Tests of the element assembly (`ridelab::model::assembly`): M, C, K symmetry and definiteness,
//! every entry of K, C, K_g, C_g against the paper's equations typed in the test (with the
//! MODEL.md corrections), static loads and deflections by hand, and the roll sign.

mod common;

use common::{M8, PAPER, PaperCar};
use ridelab::model::assembly::Assembly;
use ridelab::model::vehicle::{Param, Vehicle};
use ridelab::pipeline::scenario::Scenario;
use ridelab::pipeline::simulate::{COL_ROAD, COL_X};
use ridelab::pipeline::study::simulate;
use ridelab::road::{RoadKind, RoadSpec, Side};

const G: f64 = 9.80665;

fn assert_matrix(name: &str, got: &ridelab::model::assembly::Mat8, want: &M8) {
    let scale = want.iter().flatten().fold(0.0f64, |a, b| a.max(b.abs()));
    for i in 0..8 {
        for j in 0..8 {
            let (g, w) = (got[(i, j)], want[i][j]);
            assert!(
                (g - w).abs() <= 1e-12 * scale,
                "{name}[{i}][{j}] = {g}, the paper's equations give {w}"
            );
        }
    }
}

#[test]
fn m_c_k_are_symmetric_and_k_c_positive_definite() {
    for v in [
        Vehicle::paper(),
        Vehicle::paper()
            .with(Param::SeatFromLeft, 0.0)
            .with(Param::LRight, 0.9)
            .with_wheel_mass(3, 70.0),
    ] {
        let a = Assembly::new(&v);
        for (name, m) in [("M", &a.m), ("C", &a.c), ("K", &a.k)] {
            for i in 0..8 {
                for j in 0..8 {
                    assert_eq!(m[(i, j)], m[(j, i)], "{name} not symmetric at ({i}, {j})");
                }
            }
        }
        assert!(a.k.cholesky().is_some(), "K not positive definite");
        assert!(a.c.cholesky().is_some(), "C not positive definite");
        assert!(a.m.cholesky().is_some(), "M not positive definite");
        // M is the diagonal of the masses
        for i in 0..8 {
            for j in 0..8 {
                if i != j {
                    assert_eq!(a.m[(i, j)], 0.0);
                }
            }
        }
    }
}

#[test]
fn k_of_the_paper_car_matches_the_printed_equations() {
    let a = Assembly::new(&Vehicle::paper());
    let p = PAPER;
    let k = p.k();
    assert_matrix("K", &a.k, &k);
    assert_matrix("C", &a.c, &p.c());
    // a few entries spelled out by hand
    let (kp, kf, kr) = (8000.0, 30000.0, 20000.0);
    let (lf, lr, ll, lpsf, lpsl) = (1.4, 1.1, 0.75, 1.0, 0.4);
    let close = |g: f64, w: f64| assert!((g - w).abs() <= 1e-9 * w.abs().max(1.0), "{g} vs {w}");
    close(a.k[(0, 0)], kp);
    close(a.k[(0, 1)], -kp);
    close(a.k[(1, 1)], kp + 2.0 * kf + 2.0 * kr);
    close(a.k[(0, 2)], kp * (lf - lpsf));
    close(a.k[(0, 3)], -kp * (ll - lpsl));
    close(
        a.k[(2, 2)],
        2.0 * kf * lf * lf + 2.0 * kr * lr * lr + kp * (lf - lpsf).powi(2),
    );
    close(
        a.k[(3, 3)],
        2.0 * kf * ll * ll + 2.0 * kr * ll * ll + kp * (ll - lpsl).powi(2),
    );
    close(
        a.k[(1, 2)],
        -kp * (lf - lpsf) - 2.0 * kf * lf + 2.0 * kr * lr,
    );
    close(a.k[(2, 3)], -kp * (ll - lpsl) * (lf - lpsf));
    close(a.k[(1, 4)], -kf);
    close(a.k[(1, 5)], -kr);
    close(a.k[(4, 4)], kf + 150_000.0);
    close(a.k[(7, 7)], kr + 120_000.0);
    close(a.k[(2, 4)], kf * lf);
    close(a.k[(2, 5)], -kr * lr);
    close(a.k[(3, 4)], -kf * ll);
    close(a.k[(3, 6)], kf * ll);
    close(a.k[(4, 5)], 0.0);
    close(a.k[(0, 4)], 0.0);
}

#[test]
fn an_asymmetric_car_matches_the_printed_equations() {
    // Unequal corners and an off-centre seat exercise every term of eqs. (1)–(8).
    let v = Vehicle::paper()
        .with(Param::LFront, 1.3)
        .with(Param::LRear, 1.6)
        .with(Param::LLeft, 0.7)
        .with(Param::LRight, 0.85)
        .with(Param::SeatFromFront, 0.9)
        .with(Param::SeatFromLeft, 0.35)
        .with(Param::KSeat, 9000.0)
        .with(Param::CSeat, 700.0)
        .with(Param::KFront, 33000.0)
        .with(Param::KRear, 21000.0)
        .with(Param::CFront, 1500.0)
        .with(Param::CRear, 900.0)
        .with(Param::KTireFront, 160_000.0)
        .with(Param::KTireRear, 110_000.0)
        .with(Param::CTireFront, 70.0)
        .with(Param::CTireRear, 40.0);
    let a = Assembly::new(&v);
    let car = PaperCar {
        k_seat: 9000.0,
        c_seat: 700.0,
        k_front: 33000.0,
        k_rear: 21000.0,
        c_front: 1500.0,
        c_rear: 900.0,
        k_tf: 160_000.0,
        k_tr: 110_000.0,
        c_tf: 70.0,
        c_tr: 40.0,
        g: common::Geom {
            lf: 1.3,
            lr: 1.6,
            ll: 0.7,
            lrt: 0.85,
            lpsf: 0.9,
            lpsl: 0.35,
        },
        ..PAPER
    };
    assert_matrix("K", &a.k, &car.k());
    assert_matrix("C", &a.c, &car.c());
    // K_g, C_g: tyre constants on the wheel rows, corner order fl, rl, fr, rr
    for i in 0..8 {
        for j in 0..4 {
            let (kw, cw) = if i == 4 + j {
                (car.kt()[j], car.ct()[j])
            } else {
                (0.0, 0.0)
            };
            assert_eq!(a.kg[(i, j)], kw, "K_g[{i}][{j}]");
            assert_eq!(a.cg[(i, j)], cw, "C_g[{i}][{j}]");
        }
    }
}

/// Static tyre loads by statics (N): a left-right symmetric car with the seat on the
/// centre line, front/rear split by the lever rule.
fn lever_rule_loads(car: &PaperCar) -> [f64; 4] {
    let l = car.wheelbase();
    let front_sprung = car.m_body * G * car.g.lr / l + car.m_seat * G * (l - car.g.lpsf) / l;
    let rear_sprung = car.m_body * G * car.g.lf / l + car.m_seat * G * car.g.lpsf / l;
    let f = front_sprung / 2.0 + car.m_wheel * G;
    let r = rear_sprung / 2.0 + car.m_wheel * G;
    [f, r, f, r]
}

#[test]
fn static_loads_and_deflections_match_a_hand_calculation() {
    let v = Vehicle::paper().with(Param::SeatFromLeft, 0.75);
    let car = PaperCar {
        g: common::Geom {
            lpsl: 0.75,
            ..PAPER.g
        },
        ..PAPER
    };
    let a = Assembly::new(&v);
    let loads = a.static_tyre_loads();
    let want = lever_rule_loads(&car);
    let total = (80.0 + 1500.0 + 4.0 * 50.0) * G;
    assert!((loads.iter().sum::<f64>() / total - 1.0).abs() < 1e-12);
    for i in 0..4 {
        assert!(
            (loads[i] / want[i] - 1.0).abs() < 1e-10,
            "tyre {i}: {} vs {}",
            loads[i],
            want[i]
        );
    }
    // deflections: tyres compress F/k_t, suspensions (F − m_w g)/k_s, the seat m_s g/k_p
    let kt = car.kt();
    let ks = [car.k_front, car.k_rear, car.k_front, car.k_rear];
    let zw: Vec<f64> = (0..4).map(|i| -want[i] / kt[i]).collect();
    let corner: Vec<f64> = (0..4)
        .map(|i| zw[i] - (want[i] - car.m_wheel * G) / ks[i])
        .collect();
    let theta = (corner[1] - corner[0]) / car.wheelbase();
    let zf = corner[0] + car.g.lf * theta;
    let zp = zf - (car.g.lf - car.g.lpsf) * theta - car.m_seat * G / car.k_seat;
    let want_q = [zp, zf, theta, 0.0, zw[0], zw[1], zw[2], zw[3]];
    let q = a.static_deflection();
    for i in 0..8 {
        assert!(
            (q[i] - want_q[i]).abs() <= 1e-10 * want_q[1].abs(),
            "q[{i}] = {} vs {}",
            q[i],
            want_q[i]
        );
    }
    assert!(zf < 0.0 && theta != 0.0);
}

#[test]
fn static_loads_of_the_off_centre_seat_balance_forces_and_moments() {
    let a = Assembly::new(&Vehicle::paper());
    let f = a.static_tyre_loads();
    let g = PAPER.g;
    let (ms, mw) = (80.0, 50.0);
    let total = (ms + 1500.0 + 4.0 * mw) * G;
    assert!((f.iter().sum::<f64>() / total - 1.0).abs() < 1e-12);
    // positions ahead of G and left of G, corner order fl, rl, fr, rr
    let ahead = [g.lf, -g.lr, g.lf, -g.lr];
    let left = [g.ll, g.ll, -g.lrt, -g.lrt];
    let (seat_ahead, seat_left) = (g.lf - g.lpsf, g.ll - g.lpsl);
    let m_pitch: f64 = (0..4).map(|i| (f[i] - mw * G) * ahead[i]).sum();
    let m_roll: f64 = (0..4).map(|i| (f[i] - mw * G) * left[i]).sum();
    assert!(
        (m_pitch - ms * G * seat_ahead).abs() < 1e-9 * total,
        "{m_pitch}"
    );
    assert!(
        (m_roll - ms * G * seat_left).abs() < 1e-9 * total,
        "{m_roll}"
    );
    // the seat sits left of G: the left tyres carry more
    assert!(f[0] > f[2] && f[1] > f[3]);
}

fn column_max(resp: &ridelab::pipeline::response::Response, c: usize) -> f64 {
    resp.column(c).fold(0.0, |a, b| a.max(b.abs()))
}

#[test]
fn centred_seat_on_a_symmetric_road_gives_zero_roll() {
    let v = Vehicle::paper().with(Param::SeatFromLeft, 0.75);
    for road in [RoadKind::Paper1, RoadKind::Paper2] {
        let (_, resp, _) = simulate(&v, &Scenario::new(RoadSpec::new(road), 60.0)).unwrap();
        let roll = column_max(&resp, COL_X + 3);
        assert!(roll < 1e-12, "{road:?}: roll {roll}");
        assert!(column_max(&resp, ridelab::pipeline::simulate::COL_A + 3) < 1e-12);
        assert!(column_max(&resp, COL_X + 1) > 1e-3, "the body moves");
    }
}

#[test]
fn off_centre_seat_of_the_paper_gives_roll() {
    let (_, resp, _) = simulate(&Vehicle::paper(), &Scenario::default()).unwrap();
    let roll = column_max(&resp, COL_X + 3);
    assert!(roll > 1e-5, "roll {roll}");
}

#[test]
fn one_sided_bump_rolls_the_car_left_side_up() {
    let v = Vehicle::paper().with(Param::SeatFromLeft, 0.75);
    let mut roll = Vec::new();
    for side in [Side::Left, Side::Right] {
        let sc = Scenario::new(
            RoadSpec {
                side,
                ..RoadSpec::new(RoadKind::Bump)
            },
            60.0,
        );
        let (_, resp, _) = simulate(&v, &sc).unwrap();
        let mut on_bump = 0;
        for i in 0..resp.len() {
            let r = resp.row(i);
            let (fl, rl, fr, rr) = (
                r[COL_ROAD],
                r[COL_ROAD + 1],
                r[COL_ROAD + 2],
                r[COL_ROAD + 3],
            );
            let phi = r[COL_X + 3];
            if side == Side::Left {
                assert_eq!(fr + rr, 0.0, "bump on the right track");
                if fl > 0.05 || rl > 0.05 {
                    on_bump += 1;
                    assert!(phi > 0.0, "t = {}: left on the bump but φ = {phi}", r[0]);
                }
            } else {
                assert_eq!(fl + rl, 0.0, "bump on the left track");
                if fr > 0.05 || rr > 0.05 {
                    on_bump += 1;
                    assert!(phi < 0.0, "t = {}: right on the bump but φ = {phi}", r[0]);
                }
            }
        }
        assert!(on_bump > 10);
        roll.push(resp.column(COL_X + 3).collect::<Vec<_>>());
    }
    // a centred seat makes the car mirror-symmetric: right = −left
    let peak = roll[0].iter().fold(0.0f64, |a, b| a.max(b.abs()));
    assert!(peak > 1e-3);
    for (l, r) in roll[0].iter().zip(&roll[1]) {
        assert!((l + r).abs() < 1e-12 * peak, "{l} vs {r}");
    }
}
