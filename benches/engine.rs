//! Criterion benchmarks of the engine: the bare 8-DOF Newmark step, one run, the paper study;
//! the same run and study with tyres that leave the road (`tyre_contact = liftoff`); the
//! assessment of a phone record; building the ISO 8608 road.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nalgebra::SVector;
use ridelab::model::assembly::Assembly;
use ridelab::model::contact::TyreContact;
use ridelab::model::vehicle::Vehicle;
use ridelab::pipeline::scenario::Scenario;
use ridelab::pipeline::study::{paper_study, summarize};
use ridelab::road::{RoadKind, RoadSpec};
use ridelab::solver::newmark::{Newmark, State};

fn newmark_step(c: &mut Criterion) {
    let asm = Assembly::new(&Vehicle::paper());
    let nm = Newmark::new(asm.m, asm.c, asm.k, 1e-4).expect("valid step");
    let mut g = c.benchmark_group("newmark");
    const STEPS: u64 = 10_000;
    g.throughput(Throughput::Elements(STEPS));
    g.bench_function("8dof_step_x10000", |b| {
        b.iter(|| {
            let mut s = State::<8>::rest();
            s.d[1] = 0.01;
            let f = SVector::<f64, 8>::zeros();
            for _ in 0..STEPS {
                nm.step_premultiplied(&mut s, black_box(&f));
            }
            black_box(s.d[0])
        })
    });
    g.bench_function("8dof_step_carried_x10000", |b| {
        b.iter(|| {
            let mut s = State::<8>::rest();
            s.d[1] = 0.01;
            let mut p = nm.predictors(&s);
            let f = SVector::<f64, 8>::zeros();
            for _ in 0..STEPS {
                nm.step_carried(&mut p, &mut s, black_box(&f));
            }
            black_box(s.d[0])
        })
    });
    g.finish();
}

fn runs(c: &mut Criterion) {
    let v = Vehicle::paper();
    let mut g = c.benchmark_group("run");
    g.sample_size(20);
    let sc = Scenario::new(RoadSpec::new(RoadKind::Paper1), 60.0).with_dt(1e-4);
    g.bench_function("paper1_60kmh_dt1e-4_summary", |b| {
        b.iter(|| summarize(black_box(&v), &sc).map(|r| r.seat_comfort.vdv))
    });
    let auto = Scenario::new(RoadSpec::new(RoadKind::Paper1), 60.0);
    struct Discard(f64);
    impl ridelab::pipeline::simulate::Observer for Discard {
        fn observe(&mut self, row: &[f64; ridelab::pipeline::simulate::NCOL]) {
            self.0 += row[1];
        }
    }
    g.bench_function("paper1_60kmh_dt1e-4_rows_only", |b| {
        b.iter(|| {
            let mut d = Discard(0.0);
            ridelab::pipeline::simulate::run(black_box(&v), &sc, &mut d).map(|_| d.0)
        })
    });
    g.bench_function("paper1_60kmh_auto_summary", |b| {
        b.iter(|| summarize(black_box(&v), &auto).map(|r| r.seat_comfort.vdv))
    });
    g.bench_function("paper_study_dt1e-4", |b| {
        b.iter(|| paper_study(black_box(&v), Some(1e-4)).map(|r| r.runs.len()))
    });
    g.finish();
}

/// The physical model beside the paper's: one run and the study with lift-off tyres.
fn liftoff(c: &mut Criterion) {
    let linear = Vehicle::paper();
    let mut lift = Vehicle::paper();
    lift.contact.tyre_contact = TyreContact::Liftoff;
    let mut g = c.benchmark_group("liftoff");
    g.sample_size(20);
    let sc = Scenario::new(RoadSpec::new(RoadKind::Paper1), 60.0).with_dt(1e-4);
    for (name, v) in [("linear", &linear), ("liftoff", &lift)] {
        g.bench_function(format!("paper1_60kmh_dt1e-4_{name}"), |b| {
            b.iter(|| summarize(black_box(v), &sc).map(|r| r.seat_comfort.vdv))
        });
    }
    let auto = Scenario::new(RoadSpec::new(RoadKind::Paper1), 60.0);
    g.bench_function("paper1_60kmh_auto_liftoff", |b| {
        b.iter(|| summarize(black_box(&lift), &auto).map(|r| r.seat_comfort.vdv))
    });
    g.bench_function("paper_study_dt1e-4_liftoff", |b| {
        b.iter(|| paper_study(black_box(&lift), Some(1e-4)).map(|r| r.runs.len()))
    });
    g.finish();
}

/// A 10-minute phyphox "Raw Data.csv" at 100 Hz with ±5 % timing jitter (60 001 rows):
/// read, resampled, upsampled ×10 and weighted on three axes.
fn records(c: &mut Criterion) {
    use ridelab::analysis::record::{RecordOptions, assess_record};
    let mut text = String::from(
        "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y (m/s^2)\",\"Acceleration z (m/s^2)\",\"Absolute acceleration (m/s^2)\"\n",
    );
    let mut s = 0x2545_f491_4f6c_dd1du64;
    for i in 0..=60_000u32 {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        let jitter = if i == 0 {
            0.0
        } else {
            ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.1
        };
        let t = (f64::from(i) + jitter) * 0.01;
        let w = 2.0 * std::f64::consts::PI * t;
        let (x, y, z) = (
            0.5 * w.sin(),
            0.3 * (2.0 * w).sin(),
            9.81 + 0.8 * (4.0 * w).sin(),
        );
        let a = (x * x + y * y + z * z).sqrt();
        text.push_str(&format!("{t:.9E},{x:.9E},{y:.9E},{z:.9E},{a:.9E}\n"));
    }
    let mut g = c.benchmark_group("record");
    g.sample_size(10);
    g.throughput(Throughput::Elements(60_001));
    g.bench_function("phyphox_10min_100hz_three_axes", |b| {
        b.iter(|| {
            assess_record(black_box(&text), None, &RecordOptions::default())
                .map(|r| r.warnings().len())
        })
    });
    g.finish();
}

/// Building the ISO 8608 road (inverse FFT of both tracks, then Hermite samples): once per run
/// and per seat-tuning-map cell.
fn roads(c: &mut Criterion) {
    let mut g = c.benchmark_group("road");
    for length in [100.0, 1000.0] {
        let spec = RoadSpec {
            road_length: length,
            ..RoadSpec::new(RoadKind::Random)
        };
        g.bench_function(format!("iso8608_build_{length:.0}m"), |b| {
            b.iter(|| black_box(&spec).build().map(|r| r.shortest_feature()))
        });
    }
    g.finish();
}

criterion_group!(benches, newmark_step, runs, liftoff, records, roads);
criterion_main!(benches);
