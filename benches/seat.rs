//! Criterion benchmarks of the seat on a floor (issue 15): the prediction on a 10-minute
//! floor at 100 Hz (read and upsampled once, then the seat alone; and from the CSV text),
//! a 32 × 32 a_w map on a 2-minute floor (time domain on every core; the page's frequency
//! domain on one), one slider move of the page on a 2-minute floor, the identification of a
//! 10-minute pair.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use ridelab::analysis::record::RecordOptions;
use ridelab::analysis::tune::TuneSettings;
use ridelab::model::vehicle::Vehicle;
use ridelab::seat::predict::predict;
use ridelab::seat::tune::{Domain, FloorMetric, FloorTuneJob, tune_on_floor};
use ridelab::seat::{Floor, InputClass, RecordText, SeatColumn, SeatReport, seat_on_floor};

fn floor_csv(seconds: f64, rate: f64, seed: u64) -> String {
    let c = InputClass::from_name("input", "EM1").expect("EM1");
    c.csv(seconds, rate, seed).expect("input")
}

fn prediction(c: &mut Criterion) {
    let text = floor_csv(600.0, 100.0, 1);
    let floor = Floor::from_text(&text, None, &RecordOptions::default()).expect("floor");
    let column = SeatColumn::of(&Vehicle::paper());
    let stops = SeatColumn {
        seat_stroke: Some(0.02),
        ..column
    };
    let mut g = c.benchmark_group("seat");
    g.sample_size(10);
    g.bench_function("predict_10min_100Hz_prepared", |b| {
        b.iter(|| predict(black_box(&column), &floor, |_| {}).map(|p| p.seat.aw_rms))
    });
    g.bench_function("predict_10min_100Hz_prepared_end_stops", |b| {
        b.iter(|| predict(black_box(&stops), &floor, |_| {}).map(|p| p.seat.aw_rms))
    });
    let v = Vehicle::paper();
    g.bench_function("seat_on_floor_10min_100Hz_from_csv", |b| {
        b.iter(|| {
            seat_on_floor(
                RecordText {
                    text: black_box(&text),
                    name: None,
                },
                None,
                &v,
                &RecordOptions::default(),
            )
            .map(|r| r.seat_percent)
        })
    });
    let seat = {
        // the seat record of the same ride: the predicted pan acceleration, as CSV
        let rows = ridelab::seat::report::history(&column, &floor).expect("history");
        let mut s = String::from("t,a\n");
        for r in rows {
            s.push_str(&format!("{},{}\n", r[0], r[2]));
        }
        s
    };
    g.bench_function("identify_10min_100Hz_pair", |b| {
        b.iter(|| {
            seat_on_floor(
                RecordText {
                    text: black_box(&text),
                    name: None,
                },
                Some(RecordText {
                    text: &seat,
                    name: None,
                }),
                &v,
                &RecordOptions::default(),
            )
            .map(|r| r.identified.map(|i| i.f_n_hz))
        })
    });
    let short = Floor::from_text(&floor_csv(120.0, 100.0, 2), None, &RecordOptions::default())
        .expect("floor");
    let settings = TuneSettings::default();
    g.bench_function("map_32x32_aw_2min_100Hz", |b| {
        b.iter(|| {
            tune_on_floor(
                black_box(&column),
                &short,
                &settings,
                FloorMetric::Aw,
                |n, f| ridelab::pipeline::parallel::map(n, f),
            )
            .map(|m| m.map.best)
        })
    });
    // The page: one thread, cells one after the other ("Tuning map on this floor"), the
    // linear seat's a_w in the frequency domain; and one slider move (the prediction with
    // the history kept on the record's grid, as `app::record::seat_floor` does).
    let page = Floor::from_text(&floor_csv(120.0, 200.0, 1), None, &RecordOptions::default())
        .expect("floor");
    g.bench_function("page_map_32x32_aw_2min_200Hz_frequency_one_core", |b| {
        b.iter(|| {
            let mut job = FloorTuneJob::in_domain(
                column,
                page.clone(),
                &settings,
                FloorMetric::Aw,
                Domain::Frequency,
            )
            .expect("job");
            while job.step() {}
            job.map().map.best
        })
    });
    g.bench_function("page_slider_move_2min_200Hz", |b| {
        b.iter(|| {
            let mut kept = Vec::with_capacity(page.grid_len());
            let r = SeatReport::predict_with(black_box(&column), &page, |s| {
                if s.index.is_multiple_of(page.factor) {
                    kept.push(s.a_seat);
                }
            });
            (r.map(|r| r.seat_percent), kept.len())
        })
    });
    g.finish();
}

criterion_group!(benches, prediction);
criterion_main!(benches);
