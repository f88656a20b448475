//! The seat on a measured floor (issue 15), against references written here: the 1-DOF and
//! 2-DOF base-excitation transmissibilities in closed form, the frequency-domain SEAT of a
//! class PSD, an RK4 integration of the seat column (with and without end stops), records
//! synthesised from a known seat for the identification, and a Welch estimate of the
//! standard inputs' PSD. Nothing here is an expected value copied from the engine.

mod common;

use std::f64::consts::PI;

use proptest::prelude::*;
use ridelab::analysis::comfort::ComfortMeter;
use ridelab::analysis::record::RecordOptions;
use ridelab::analysis::weighting::Weighting;
use ridelab::model::occupant::{Occupant, OccupantModel};
use ridelab::model::vehicle::Vehicle;
use ridelab::seat::predict::predict;
use ridelab::seat::{Floor, InputClass, RecordText, SeatColumn, seat_on_floor};

// ---------- small independent tools ----------

type C = (f64, f64);
fn cmul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}
fn cdiv(a: C, b: C) -> C {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}
fn cabs(a: C) -> f64 {
    a.0.hypot(a.1)
}

/// Iterative radix-2 FFT (std trigonometry), X_k = Σ x_j e^(sign·2πijk/N).
fn fft(x: &[C], sign: f64) -> Vec<C> {
    let n = x.len();
    let bits = n.trailing_zeros();
    let mut a: Vec<C> = (0..n)
        .map(|i| {
            x[if n > 1 {
                i.reverse_bits() >> (usize::BITS - bits)
            } else {
                0
            }]
        })
        .collect();
    let mut len = 2;
    while len <= n {
        let ang = sign * 2.0 * PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let w = ((ang * k as f64).cos(), (ang * k as f64).sin());
                let t = cmul(w, a[start + k + len / 2]);
                let u = a[start + k];
                a[start + k] = (u.0 + t.0, u.1 + t.1);
                a[start + k + len / 2] = (u.0 - t.0, u.1 - t.1);
            }
        }
        len *= 2;
    }
    a
}

/// xorshift64* uniform in (0, 1), and Gaussian by Box–Muller.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn gauss(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
    }
}

/// Welch PSD (Hann, 50 % overlap, one-sided) of `x` at rate `fs`, segments of `n`.
fn welch_psd(x: &[f64], fs: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let w: Vec<f64> = (0..n)
        .map(|i| (PI * i as f64 / n as f64).sin().powi(2))
        .collect();
    let u: f64 = w.iter().map(|v| v * v).sum();
    let mut g = vec![0.0; n / 2 + 1];
    let mut segs = 0;
    let mut start = 0;
    while start + n <= x.len() {
        let seg = &x[start..start + n];
        let m = seg.iter().sum::<f64>() / n as f64;
        let buf: Vec<C> = seg
            .iter()
            .zip(&w)
            .map(|(v, w)| ((v - m) * w, 0.0))
            .collect();
        let spec = fft(&buf, -1.0);
        for k in 0..=n / 2 {
            g[k] += spec[k].0.powi(2) + spec[k].1.powi(2);
        }
        segs += 1;
        start += n / 2;
    }
    for (k, v) in g.iter_mut().enumerate() {
        let one = if k == 0 || k == n / 2 { 1.0 } else { 2.0 };
        *v *= one / (fs * u * segs as f64);
    }
    ((0..=n / 2).map(|k| k as f64 * fs / n as f64).collect(), g)
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// The classes' PSD typed from MODEL.md's table: (name, HP order, HP Hz, LP order, LP Hz,
/// G, target r.m.s., band top).
type Row = (&'static str, i32, f64, i32, f64, f64, f64, f64);
const TABLE: [Row; 13] = [
    ("EM1", 4, 1.5, 4, 2.5, 2.82, 1.71, 11.22),
    ("EM2", 4, 1.5, 4, 3.0, 2.72, 2.05, 11.22),
    ("EM3", 4, 1.5, 4, 3.0, 1.93, 1.73, 11.22),
    ("EM4", 4, 1.5, 4, 3.0, 0.60, 0.96, 11.22),
    ("EM5", 4, 1.5, 1, 3.5, 1.11, 1.94, 17.78),
    ("EM6", 2, 6.5, 2, 9.0, 0.79, 1.65, 17.78),
    ("EM8", 4, 3.0, 2, 3.0, 1.45, 1.05, 17.78),
    ("EM9", 4, 3.5, 2, 4.0, 2.10, 1.63, 17.78),
    ("IT1", 4, 4.5, 2, 5.0, 1.66, 1.58, 17.78),
    ("IT4", 4, 1.5, 4, 3.0, 1.64, 1.59, 17.78),
    ("AG1", 8, 3.0, 8, 3.5, 9.25, 2.26, 11.22),
    ("AG2", 8, 2.1, 8, 2.6, 7.22, 1.94, 11.22),
    ("AG3", 8, 1.95, 8, 2.45, 5.85, 1.74, 11.22),
];

/// The class PSD shape and its band (scaled so its band integral is the target²).
fn class_psd(row: usize) -> impl Fn(f64) -> f64 {
    let (_, nh, fh, nl, fl, g, target, top) = TABLE[row];
    let shape = move |f: f64| {
        let h = (f / fh).powf(2.0 * nh as f64);
        let l = (f / fl).powf(2.0 * nl as f64);
        g * h / (1.0 + h) / (1.0 + l)
    };
    let (lo, n) = (0.89, 200_000);
    let df = (top - lo) / n as f64;
    let power: f64 = (0..n).map(|i| shape(lo + (i as f64 + 0.5) * df) * df).sum();
    let s = target * target / power;
    move |f: f64| {
        if (0.89..=top).contains(&f) {
            s * shape(f)
        } else {
            0.0
        }
    }
}

fn paper_column() -> SeatColumn {
    SeatColumn::of(&Vehicle::paper())
}

fn one_dof_column() -> SeatColumn {
    SeatColumn {
        occupant: Occupant {
            model: OccupantModel::OneDof,
            ..Occupant::default()
        },
        ..paper_column()
    }
}

/// |z_pan/z_floor| of the column in absolute coordinates, solved here: rigid
/// (k + jωc)/(k − mω² + jωc); one_dof the 2×2 complex system by Cramer's rule.
fn transmissibility(col: &SeatColumn, f: f64) -> f64 {
    let w = 2.0 * PI * f;
    let (k, c) = (col.k_seat, col.c_seat);
    let base: C = (k, w * c);
    match col.occupant.model {
        OccupantModel::Rigid => cabs(cdiv(base, (k - col.m_seat * w * w, w * c))),
        OccupantModel::OneDof => {
            // Giacomin's formulas typed here (75 kg).
            let m1 = 0.6949 * 75f64.powf(1.0485);
            let k1 = 6701.58 * 75f64.powf(0.47);
            let c1 = 63.45 * 75f64.powf(0.74);
            let mp = col.m_seat - m1;
            let a11 = (k + k1 - mp * w * w, w * (c + c1));
            let a12 = (-k1, -w * c1);
            let a22 = (k1 - m1 * w * w, w * c1);
            let det = (
                cmul(a11, a22).0 - cmul(a12, a12).0,
                cmul(a11, a22).1 - cmul(a12, a12).1,
            );
            cabs(cdiv(cmul(base, a22), det))
        }
    }
}

/// Amplitude of the f-component of `x` sampled at `fs` (least squares on whole periods).
fn amplitude(x: &[f64], fs: f64, f: f64) -> f64 {
    let (mut s, mut c) = (0.0, 0.0);
    for (i, v) in x.iter().enumerate() {
        let a = 2.0 * PI * f * i as f64 / fs;
        s += v * a.sin();
        c += v * a.cos();
    }
    2.0 * s.hypot(c) / x.len() as f64
}

// ---------- 1. sine floor: |T(f)| ----------

#[test]
fn a_sine_floor_gives_the_transmissibility_rigid_and_one_dof() {
    let fs = 200.0;
    for col in [paper_column(), one_dof_column()] {
        for f in [0.8, 1.6, 2.5, 4.5, 8.0] {
            let n = (40.0 * fs) as usize;
            let x: Vec<f64> = (0..n)
                .map(|i| (2.0 * PI * f * i as f64 / fs).sin())
                .collect();
            let floor = Floor::from_samples(&x, 1.0 / fs, "sine").unwrap();
            let mut seat = Vec::new();
            predict(&col, &floor, |s| {
                if s.index % floor.factor == 0 {
                    seat.push(s.a_seat);
                }
            })
            .unwrap();
            // the last 20 s, a whole number of periods
            let periods = (20.0 * f).floor();
            let len = (periods / f * fs).round() as usize;
            let tail = &seat[seat.len() - 1 - len..seat.len() - 1];
            let xt = &x[x.len() - 1 - len..x.len() - 1];
            let got = amplitude(tail, fs, f) / amplitude(xt, fs, f);
            let want = transmissibility(&col, f);
            eprintln!(
                "sine {:?} {f} Hz: |T| error {:.4} %",
                col.occupant.model,
                100.0 * common::rel(got, want)
            );
            assert!(
                common::rel(got, want) < 0.005,
                "{:?} at {f} Hz: |T| {got} vs {want}",
                col.occupant.model
            );
        }
    }
}

// ---------- 2. SEAT on a class PSD ----------

#[test]
fn seat_of_a_linear_seat_on_a_class_psd_is_the_frequency_domain_integral() {
    for (row, name) in [(0, "EM1"), (6, "EM8"), (12, "AG3")] {
        let class = InputClass::from_name("input", name).unwrap();
        let fs = 200.0;
        let x = class.generate(600.0, fs, 7).unwrap();
        let floor = Floor::from_samples(&x, 1.0 / fs, name).unwrap();
        for col in [paper_column(), one_dof_column()] {
            let p = predict(&col, &floor, |_| {}).unwrap();
            let got = 100.0 * p.seat.aw_rms / floor.comfort.aw_rms;
            let psd = class_psd(row);
            let (mut num, mut den) = (0.0, 0.0);
            let df = 0.001;
            let mut f = 0.5 * df;
            while f < 20.0 {
                let w2 = common::iso_weighting(f, true).powi(2) * psd(f);
                num += transmissibility(&col, f).powi(2) * w2 * df;
                den += w2 * df;
                f += df;
            }
            let want = 100.0 * (num / den).sqrt();
            eprintln!(
                "PSD {name} {:?}: SEAT {got:.2} % vs {want:.2} %",
                col.occupant.model
            );
            assert!(
                common::rel(got, want) < 0.02,
                "{name} {:?}: SEAT {got:.2} % vs {want:.2} %",
                col.occupant.model
            );
        }
    }
}

// ---------- 3. RK4 reference on a random floor ----------

/// RK4 of m·r̈ + c·ṙ + k·r + F_stop(r) = −m·a_f (rigid), `sub` steps per sample, the floor
/// interpolated linearly; the pan acceleration a_f + r̈ at every sample.
fn rk4_seat(col: &SeatColumn, a: &[f64], dt: f64, sub: usize) -> Vec<f64> {
    let (m, k, c) = (col.m_seat, col.k_seat, col.c_seat);
    let stop = |r: f64| match col.seat_stroke {
        Some(s) if r > s => col.k_seat_stop * (r - s),
        Some(s) if r < -s => col.k_seat_stop * (r + s),
        _ => 0.0,
    };
    let acc = |r: f64, v: f64, af: f64| (-c * v - k * r - stop(r)) / m - af;
    let (mut r, mut v) = (0.0, 0.0);
    let h = dt / sub as f64;
    let mut out = vec![a[0] + acc(0.0, 0.0, a[0])];
    for i in 0..a.len() - 1 {
        let at = |u: f64| a[i] + u * (a[i + 1] - a[i]);
        for j in 0..sub {
            let (u0, u1) = (j as f64 / sub as f64, (j + 1) as f64 / sub as f64);
            let um = 0.5 * (u0 + u1);
            let k1 = (v, acc(r, v, at(u0)));
            let k2 = (
                v + 0.5 * h * k1.1,
                acc(r + 0.5 * h * k1.0, v + 0.5 * h * k1.1, at(um)),
            );
            let k3 = (
                v + 0.5 * h * k2.1,
                acc(r + 0.5 * h * k2.0, v + 0.5 * h * k2.1, at(um)),
            );
            let k4 = (v + h * k3.1, acc(r + h * k3.0, v + h * k3.1, at(u1)));
            r += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            v += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
        out.push(a[i + 1] + acc(r, v, a[i + 1]));
    }
    out
}

#[test]
fn newmark_matches_an_rk4_reference_with_and_without_end_stops() {
    // a random floor at 1 kHz (no upsampling: the reference sees the same samples)
    let fs = 1000.0;
    let n = (90.0 * fs) as usize;
    let mut rng = Rng(0x5EA7);
    // white noise through a 2-pole low-pass at 8 Hz (a rough floor)
    let (wc, z) = (2.0 * PI * 8.0, 0.7);
    let (mut y, mut yd) = (0.0, 0.0);
    let dt = 1.0 / fs;
    let x: Vec<f64> = (0..n)
        .map(|_| {
            let u = 25.0 * rng.gauss();
            let ydd = wc * wc * (u - y) - 2.0 * z * wc * yd;
            yd += ydd * dt;
            y += yd * dt;
            y
        })
        .collect();
    let floor = Floor::from_samples(&x, dt, "random").unwrap();
    assert_eq!(floor.factor, 1);
    let mean = x.iter().sum::<f64>() / n as f64;
    let xm: Vec<f64> = x.iter().map(|v| v - mean).collect();
    for stroke in [None, Some(0.012)] {
        let col = SeatColumn {
            seat_stroke: stroke,
            ..paper_column()
        };
        let p = predict(&col, &floor, |_| {}).unwrap();
        if stroke.is_some() {
            assert!(
                p.end_stop_hits > 10,
                "the stops are met: {}",
                p.end_stop_hits
            );
        }
        let reference = rk4_seat(&col, &xm, dt, 20);
        let mut meter = ComfortMeter::new(Weighting::Wk, dt).unwrap();
        reference.iter().for_each(|&v| meter.push(v));
        let r = meter.finish();
        eprintln!(
            "RK4 stroke {stroke:?}: a_w error {:.4} %, VDV error {:.4} %, hits {}",
            100.0 * common::rel(p.seat.aw_rms, r.aw_rms),
            100.0 * common::rel(p.seat.vdv, r.vdv),
            p.end_stop_hits
        );
        assert!(
            common::rel(p.seat.aw_rms, r.aw_rms) < 0.005,
            "stroke {stroke:?}: a_w {} vs RK4 {}",
            p.seat.aw_rms,
            r.aw_rms
        );
        assert!(
            common::rel(p.seat.vdv, r.vdv) < 0.005,
            "stroke {stroke:?}: VDV {} vs RK4 {}",
            p.seat.vdv,
            r.vdv
        );
    }
}

// ---------- 4. identification ----------

/// A flat-PSD multisine floor (0.3–25 Hz) of N = 2^16 samples at 100 Hz and the seat's exact
/// periodic response S_k = T(f_k)·F_k; `seat_seed` ≠ None gives an unrelated seat record.
fn synthesise(f_n: f64, zeta: f64, seed: u64, unrelated: bool) -> (Vec<f64>, Vec<f64>) {
    let n = 1 << 16;
    let fs = 100.0;
    let mut rng = Rng(seed);
    let mut fl = vec![(0.0, 0.0); n];
    let mut se = vec![(0.0, 0.0); n];
    let mut other = Rng(seed ^ 0xABCDEF);
    for k in 1..n / 2 {
        let f = k as f64 * fs / n as f64;
        if !(0.3..=25.0).contains(&f) {
            continue;
        }
        let ph = 2.0 * PI * rng.uniform();
        let z = (ph.cos(), ph.sin());
        let r = f / f_n;
        let t = cdiv((1.0, 2.0 * zeta * r), (1.0 - r * r, 2.0 * zeta * r));
        let s = if unrelated {
            let p2 = 2.0 * PI * other.uniform();
            cmul((p2.cos(), p2.sin()), t)
        } else {
            cmul(z, t)
        };
        fl[k] = z;
        fl[n - k] = (z.0, -z.1);
        se[k] = s;
        se[n - k] = (s.0, -s.1);
    }
    let f: Vec<f64> = fft(&fl, 1.0).iter().map(|c| c.0).collect();
    let s: Vec<f64> = fft(&se, 1.0).iter().map(|c| c.0).collect();
    let len = 60_000; // 10 min at 100 Hz
    let (fr, sr) = (rms(&f[..len]), rms(&s[..len]));
    let mut noise = Rng(seed.wrapping_mul(31) + 1);
    let f: Vec<f64> = f[..len]
        .iter()
        .map(|v| v + 0.05 * fr * noise.gauss())
        .collect();
    let s: Vec<f64> = s[..len]
        .iter()
        .map(|v| v + 0.05 * sr * noise.gauss())
        .collect();
    (f, s)
}

fn csv(x: &[f64], fs: f64) -> String {
    let mut out = String::from("t,a\n");
    for (i, v) in x.iter().enumerate() {
        out.push_str(&format!("{},{}\n", i as f64 / fs, v));
    }
    out
}

#[test]
fn identification_recovers_a_known_seat_from_noisy_records() {
    let (f_n, zeta) = (1.8, 0.30);
    let (f, s) = synthesise(f_n, zeta, 11, false);
    let (ft, st) = (csv(&f, 100.0), csv(&s, 100.0));
    let v = Vehicle::paper();
    let r = seat_on_floor(
        RecordText {
            text: &ft,
            name: Some("floor.csv"),
        },
        Some(RecordText {
            text: &st,
            name: Some("seat.csv"),
        }),
        &v,
        &RecordOptions::default(),
    )
    .unwrap();
    let id = r.identified.as_ref().unwrap();
    eprintln!(
        "identified f_n {:.4} Hz ({:.2} %), ζ {:.4} ({:.2} %), coherence {:.3}, SEAT measured {:.2} % predicted {:.2} %",
        id.f_n_hz,
        100.0 * common::rel(id.f_n_hz, f_n),
        id.zeta,
        100.0 * common::rel(id.zeta, zeta),
        id.coherence_mean,
        r.measured.as_ref().unwrap().seat_percent,
        id.seat_percent
    );
    assert!(
        common::rel(id.f_n_hz, f_n) < 0.02,
        "f_n {} vs {f_n}",
        id.f_n_hz
    );
    assert!(common::rel(id.zeta, zeta) < 0.10, "ζ {} vs {zeta}", id.zeta);
    let w = 2.0 * PI * id.f_n_hz;
    assert!(common::rel(id.k_seat, v.m_seat * w * w) < 1e-9);
    assert!(common::rel(id.c_seat, 2.0 * id.zeta * v.m_seat * w) < 1e-9);
    assert!(id.coherence_mean > 0.5, "{}", id.coherence_mean);
    // the error band holds |H1| inside it and brackets the true |T| in most bins
    let sp = &id.spectrum;
    let inside = sp
        .f_hz
        .iter()
        .enumerate()
        .filter(|&(i, &fk)| {
            let r = fk / f_n;
            let t = cabs(cdiv((1.0, 2.0 * zeta * r), (1.0 - r * r, 2.0 * zeta * r)));
            let (lo, hi) = (sp.h1_low[i], sp.h1_high[i]);
            let pad = 3.0 * (hi - lo) / 2.0; // ±3 ε
            t >= sp.h1_abs[i] - pad && t <= sp.h1_abs[i] + pad
        })
        .count();
    assert!(
        inside * 10 >= sp.f_hz.len() * 9,
        "{inside} of {}",
        sp.f_hz.len()
    );
    // measured SEAT (the records) and the identified seat's prediction agree
    let m = r.measured.as_ref().unwrap();
    assert!(
        common::rel(id.seat_percent, m.seat_percent) < 0.05,
        "{} vs {}",
        id.seat_percent,
        m.seat_percent
    );
}

#[test]
fn an_unrelated_pair_is_refused_not_fitted() {
    let (f, s) = synthesise(1.8, 0.3, 5, true);
    let (ft, st) = (csv(&f, 100.0), csv(&s, 100.0));
    let e = seat_on_floor(
        RecordText {
            text: &ft,
            name: Some("floor.csv"),
        },
        Some(RecordText {
            text: &st,
            name: Some("seat.csv"),
        }),
        &Vehicle::paper(),
        &RecordOptions::default(),
    )
    .unwrap_err();
    assert!(e.message.contains("too little coherence"), "{e}");
    assert!(e.field.contains("seat.csv"), "{e}");
}

#[test]
fn a_short_pair_is_refused_as_too_short() {
    let (f, s) = synthesise(1.8, 0.3, 5, false);
    let (ft, st) = (csv(&f[..800], 100.0), csv(&s[..800], 100.0));
    let e = seat_on_floor(
        RecordText {
            text: &ft,
            name: Some("floor.csv"),
        },
        Some(RecordText {
            text: &st,
            name: Some("seat.csv"),
        }),
        &Vehicle::paper(),
        &RecordOptions::default(),
    )
    .unwrap_err();
    assert!(e.message.contains("too short"), "{e}");
}

#[test]
fn records_that_do_not_overlap_in_time_are_refused() {
    // Sensor Logger files: epoch times in ns, the seat's starting 100 s after the floor's end.
    let logger = |x: &[f64], epoch_ns: i64| {
        let mut out = String::from("time,seconds_elapsed,z,y,x\n");
        for (i, v) in x.iter().enumerate() {
            let t = i as f64 / 100.0;
            out.push_str(&format!(
                "{},{t},{},0.01,0.02\n",
                epoch_ns + (t * 1e9).round() as i64,
                9.81 + v
            ));
        }
        out
    };
    let (f, s) = synthesise(1.8, 0.3, 5, false);
    let ft = logger(&f[..6000], 1_700_000_000_000_000_000);
    let st = logger(&s[..6000], 1_700_000_160_000_000_000);
    let e = seat_on_floor(
        RecordText {
            text: &ft,
            name: Some("floor.csv"),
        },
        Some(RecordText {
            text: &st,
            name: Some("seat.csv"),
        }),
        &Vehicle::paper(),
        &RecordOptions::default(),
    )
    .unwrap_err();
    assert!(e.message.contains("share"), "{e}");
}

// ---------- 5. standard inputs ----------

#[test]
fn standard_inputs_have_their_class_psd_and_rms() {
    let fs = 200.0;
    for (row, spec) in TABLE.iter().enumerate() {
        let class = InputClass::from_name("input", spec.0).unwrap();
        let x = class.generate(400.0, fs, 3).unwrap();
        assert_eq!(x.len(), 80_001);
        let mut worst: f64 = 0.0;
        eprintln!(
            "{}: r.m.s. error {:.4} %",
            spec.0,
            100.0 * common::rel(rms(&x), spec.6)
        );
        assert!(
            common::rel(rms(&x), spec.6) < 0.02,
            "{}: r.m.s. {}",
            spec.0,
            rms(&x)
        );
        let (f, g) = welch_psd(&x, fs, 8192);
        let psd = class_psd(row);
        // octaves from 0.89 Hz up to the band's top
        let mut lo = 0.89;
        while lo < spec.7 - 1e-9 {
            let hi = (2.0 * lo).min(spec.7);
            let bins: Vec<usize> = (0..f.len()).filter(|&k| f[k] > lo && f[k] < hi).collect();
            let got = bins.iter().map(|&k| g[k]).sum::<f64>() / bins.len() as f64;
            let want = bins.iter().map(|&k| psd(f[k])).sum::<f64>() / bins.len() as f64;
            // octaves holding under 1 % of the power are judged on the band's total
            let total = spec.6 * spec.6 / (spec.7 - 0.89);
            if want > 0.01 * total {
                worst = worst.max(common::rel(got, want));
                assert!(
                    common::rel(got, want) < 0.10,
                    "{} {lo:.2}–{hi:.2} Hz: Welch {got:.4e} vs class {want:.4e}",
                    spec.0
                );
            } else {
                assert!(
                    (got - want).abs() < 0.001 * total,
                    "{} {lo:.2}–{hi:.2} Hz",
                    spec.0
                );
            }
            lo = hi;
        }
        eprintln!("{}: worst octave PSD error {:.2} %", spec.0, 100.0 * worst);
        // the class's PSD function is the one typed here
        for fk in [1.0, 2.0, 3.3, 7.0, 10.0] {
            assert!(
                common::rel(class.psd(fk), psd(fk)) < 1e-3,
                "{} at {fk}",
                spec.0
            );
        }
    }
}

#[test]
fn standard_inputs_repeat_for_a_seed_and_change_with_it() {
    let c = InputClass::from_name("input", "em1").unwrap();
    let a = c.generate(30.0, 200.0, 1).unwrap();
    let b = c.generate(30.0, 200.0, 1).unwrap();
    let d = c.generate(30.0, 200.0, 2).unwrap();
    assert_eq!(a, b);
    assert_ne!(a, d);
    assert_eq!(a.len(), 6001);
    // aliases and refusals
    assert_eq!(
        InputClass::from_name("input", "IT3").unwrap().spec.name,
        "EM4"
    );
    assert!(InputClass::from_name("input", "EM7").is_err());
    assert_eq!(c.generate(30.0, 20.0, 1).unwrap_err().field, "--rate");
    assert_eq!(c.generate(1e9, 200.0, 1).unwrap_err().field, "--duration");
}

// ---------- 6. the command line ----------

fn cli(args: &[&str]) -> Result<String, ridelab::InputError> {
    let mut out = Vec::new();
    let mut all = vec!["ridelab"];
    all.extend_from_slice(args);
    ridelab::cli::run(all, &mut out).map(|()| String::from_utf8(out).unwrap())
}

/// A minute of EM1 at 200 Hz (seed 1) written by the command line into `dir`.
fn em1_minute(dir: &std::path::Path) -> std::path::PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let floor = dir.join("floor.csv");
    cli(&[
        "seat",
        "--input",
        "EM1",
        "--duration",
        "60",
        "--seed",
        "1",
        "--rate",
        "200",
        "--out",
        floor.to_str().unwrap(),
    ])
    .unwrap();
    floor
}

#[test]
fn the_command_line_writes_an_input_and_reports_the_contract_fields() {
    let dir = std::env::temp_dir().join(format!("ridelab-seat-{}", std::process::id()));
    let floor = em1_minute(&dir);
    let fp = floor.to_str().unwrap();
    let text = std::fs::read_to_string(&floor).unwrap();
    assert!(text.starts_with("t,a\n"));
    assert_eq!(text.lines().count(), 1 + 12_001);
    let j: serde_json::Value =
        serde_json::from_str(&cli(&["seat", "--floor", fp, "--json"]).unwrap()).unwrap();
    for path in [
        "/floor/aw_rms",
        "/seat/aw_rms",
        "/seat/vdv",
        "/seat_percent",
        "/vdv_seat_percent",
        "/travel_max_m",
        "/end_stop_hits",
    ] {
        assert!(
            j.pointer(path).is_some_and(|v| v.is_number()),
            "{path} in {j}"
        );
    }
    // the page's seatOnFloor(floorCsv) is the same JSON
    let page = ridelab::seat::seat_on_floor_json(&text, None, &Vehicle::paper()).unwrap();
    assert_eq!(
        page.trim(),
        cli(&["seat", "--floor", fp, "--json"]).unwrap().trim()
    );
    let bad = ridelab::seat::seat_on_floor_json("t,a\n0,1\n0.01,x\n", None, &Vehicle::paper())
        .unwrap_err();
    assert!(bad.field.contains("line 3"), "{bad}");
    let seat = j["seat_percent"].as_f64().unwrap();
    assert!(
        common::rel(
            seat,
            100.0 * j["seat"]["aw_rms"].as_f64().unwrap() / j["floor"]["aw_rms"].as_f64().unwrap()
        ) < 1e-12
    );
    // a softer seat isolates better on EM1 (its energy is above √2·f_n of the softer seat)
    let soft: serde_json::Value = serde_json::from_str(
        &cli(&["seat", "--floor", fp, "--json", "--set", "k_seat=3000"]).unwrap(),
    )
    .unwrap();
    assert!(soft["seat_percent"].as_f64().unwrap() < seat);
    // the predicted history
    let hist = dir.join("hist.csv");
    cli(&["seat", "--floor", fp, "--out", hist.to_str().unwrap()]).unwrap();
    let h = std::fs::read_to_string(&hist).unwrap();
    assert!(h.starts_with("t,a_floor,a_seat,travel\n"));
    assert_eq!(h.lines().count(), 1 + 12_001);
    // the tuning map
    let t: serde_json::Value = serde_json::from_str(
        &cli(&[
            "seat", "--floor", fp, "--tune", "--grid", "4", "--metric", "seat", "--json",
        ])
        .unwrap(),
    )
    .unwrap();
    assert_eq!(t["shown"], "seat");
    assert_eq!(t["map"]["values"].as_array().unwrap().len(), 4);
    // refusals name the option
    assert_eq!(cli(&["seat"]).unwrap_err().field, "--floor");
    assert_eq!(
        cli(&["seat", "--input", "EM7"]).unwrap_err().field,
        "--input"
    );
    assert_eq!(
        cli(&["seat", "--floor", fp, "--set", "occupant=two"])
            .unwrap_err()
            .field,
        "--set"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn the_command_line_identifies_the_seat_from_a_pair() {
    let dir = std::env::temp_dir().join(format!("ridelab-seat-id-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (f, s) = synthesise(1.8, 0.3, 9, false);
    let (fpath, spath) = (dir.join("f.csv"), dir.join("s.csv"));
    std::fs::write(&fpath, csv(&f, 100.0)).unwrap();
    std::fs::write(&spath, csv(&s, 100.0)).unwrap();
    let j: serde_json::Value = serde_json::from_str(
        &cli(&[
            "seat",
            "--floor",
            fpath.to_str().unwrap(),
            "--seat",
            spath.to_str().unwrap(),
            "--json",
        ])
        .unwrap(),
    )
    .unwrap();
    for path in [
        "/identified/f_n_hz",
        "/identified/zeta",
        "/identified/k_seat",
        "/identified/c_seat",
        "/identified/coherence_mean",
        "/measured/seat_percent",
        "/identified/seat_percent",
    ] {
        assert!(j.pointer(path).is_some_and(|v| v.is_number()), "{path}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn occupant_settings_work_as_settings() {
    use ridelab::settings::Settings;
    let mut s = Settings::default();
    s.set_text("occupant", "one_dof").unwrap();
    s.set_text("occupant_mass", "90").unwrap();
    let o = s.vehicle.occupant;
    assert!(common::rel(o.m1(), 0.6949 * 90f64.powf(1.0485)) < 1e-12);
    s.set_text("occupant_k1", "60000").unwrap();
    assert_eq!(s.vehicle.occupant.k1(), 60000.0);
    s.set_text("occupant_k1", "auto").unwrap();
    assert!(common::rel(s.vehicle.occupant.k1(), 6701.58 * 90f64.powf(0.47)) < 1e-12);
    // the pan must keep a mass
    let e = s.set_text("m_seat", "50").unwrap_err();
    assert_eq!(e.field, "occupant_m1");
    assert_eq!(
        s.set_text("occupant_c1", "-1").unwrap_err().field,
        "occupant_c1"
    );
    // links and parameter files round-trip
    let q = s.to_query();
    let mut back = Settings::default();
    assert!(back.apply_query(&q, ridelab::limits::CLI).is_empty(), "{q}");
    assert_eq!(back, s);
    let json = s.vehicle.to_json();
    assert_eq!(Vehicle::from_json(&json).unwrap(), s.vehicle);
}

// ---------- 7. random text never panics ----------

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn random_text_as_a_floor_record_never_panics(text in "\\PC{0,300}", lines in proptest::collection::vec("[-0-9.,eE;t a]{0,20}", 0..40)) {
        let mut t = text;
        for l in &lines {
            t.push('\n');
            t.push_str(l);
        }
        let v = Vehicle::paper();
        let _ = seat_on_floor(RecordText { text: &t, name: Some("f.csv") }, None, &v, &RecordOptions::default());
        let _ = seat_on_floor(RecordText { text: &t, name: Some("f.csv") }, Some(RecordText { text: &t, name: Some("s.csv") }), &v, &RecordOptions::default());
        let headed = format!("t,a\n{}", lines.join("\n"));
        let _ = seat_on_floor(RecordText { text: &headed, name: None }, None, &v, &RecordOptions::default());
    }
}

#[test]
fn the_command_line_map_on_a_floor_picks_its_domain() {
    let dir = std::env::temp_dir().join(format!("ridelab-seat-domain-{}", std::process::id()));
    let floor = em1_minute(&dir);
    let fp = floor.to_str().unwrap();
    let t: serde_json::Value = serde_json::from_str(
        &cli(&[
            "seat", "--floor", fp, "--tune", "--grid", "4", "--metric", "seat", "--json",
        ])
        .unwrap(),
    )
    .unwrap();
    // A linear seat's SEAT map is computed in the frequency domain (Parseval on the floor's
    // transform); the time domain's Newmark + digital Wk gives the same cells to 0.5 %.
    assert_eq!(t["domain"], "frequency");
    let time: serde_json::Value = serde_json::from_str(
        &cli(&[
            "seat", "--floor", fp, "--tune", "--grid", "4", "--metric", "seat", "--domain", "time",
            "--json",
        ])
        .unwrap(),
    )
    .unwrap();
    assert_eq!(time["domain"], "time");
    let cells = |j: &serde_json::Value| -> Vec<f64> {
        j["map"]["values"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|r| r.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()))
            .collect()
    };
    for (f, t) in cells(&t).iter().zip(cells(&time)) {
        assert!((f - t).abs() <= 5e-3 * t, "frequency {f} vs time {t}");
    }
    // VDV and end stops are the time domain's; asking the frequency domain for them is refused.
    let vdv: serde_json::Value = serde_json::from_str(
        &cli(&[
            "seat", "--floor", fp, "--tune", "--grid", "2", "--metric", "vdv", "--json",
        ])
        .unwrap(),
    )
    .unwrap();
    assert_eq!(vdv["domain"], "time");
    let refused = cli(&[
        "seat",
        "--floor",
        fp,
        "--tune",
        "--grid",
        "2",
        "--metric",
        "vdv",
        "--domain",
        "frequency",
    ])
    .unwrap_err();
    assert_eq!(refused.field, "--domain");
    let _ = std::fs::remove_dir_all(dir);
}
