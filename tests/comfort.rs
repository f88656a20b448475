//! Integration tests of the ISO 2631-1 weightings (`ridelab::analysis::weighting`) and comfort figures
//! (`ridelab::analysis::comfort`) against published reference values and closed-form results.

use ridelab::analysis::comfort::{Comfort, ComfortClass, ComfortMeter, running_rms, weighted};
use ridelab::analysis::weighting::{Weighting, WeightingFilter, magnitude};

/// ISO 2631-1:1997, Table 3 ("Principal frequency weightings in one-third octaves"), columns
/// Wk and Wd, weighting factors ×1000 at the nominal one-third-octave band frequencies
/// 0.1–80 Hz. Source: the standard's table as reproduced, identically, in independent open
/// implementations found with the code search (an `ISO2631Analyzer` Python class listing
/// "Exact frequency weightings from ISO 2631-1 Tables 3 and 4", and a C# r.m.s. class with
/// `wk`/`wd` arrays for 0.5–80 Hz). These are the standard's numbers, not values computed
/// from this crate. The table evaluates the Annex A formulas at the *nominal* frequencies
/// (e.g. 3.15 Hz, not 10^0.5 Hz), so that is where we evaluate `magnitude`.
const ISO_2631_TABLE_3: [(f64, f64, f64); 30] = [
    // (f Hz, Wk ×1000, Wd ×1000)
    (0.1, 31.2, 62.4),
    (0.125, 48.6, 97.3),
    (0.16, 79.0, 158.0),
    (0.2, 121.0, 243.0),
    (0.25, 182.0, 365.0),
    (0.315, 263.0, 530.0),
    (0.4, 352.0, 713.0),
    (0.5, 418.0, 853.0),
    (0.63, 459.0, 944.0),
    (0.8, 477.0, 992.0),
    (1.0, 482.0, 1011.0),
    (1.25, 484.0, 1008.0),
    (1.6, 494.0, 968.0),
    (2.0, 531.0, 890.0),
    (2.5, 631.0, 776.0),
    (3.15, 804.0, 642.0),
    (4.0, 967.0, 512.0),
    (5.0, 1039.0, 409.0),
    (6.3, 1054.0, 323.0),
    (8.0, 1036.0, 253.0),
    (10.0, 988.0, 212.0),
    (12.5, 902.0, 161.0),
    (16.0, 768.0, 125.0),
    (20.0, 636.0, 100.0),
    (25.0, 513.0, 80.0),
    (31.5, 405.0, 63.2),
    (40.0, 314.0, 49.4),
    (50.0, 246.0, 38.8),
    (63.0, 186.0, 29.5),
    (80.0, 132.0, 21.1),
];

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn analog_magnitude_matches_iso_table_3() {
    for (f, wk, wd) in ISO_2631_TABLE_3 {
        let mk = magnitude(Weighting::Wk, f);
        let md = magnitude(Weighting::Wd, f);
        assert!(rel(mk, wk / 1000.0) < 0.01, "Wk({f}) = {mk}, table {wk}");
        if f == 10.0 {
            // The reproduced table reads 212 for Wd at 10 Hz, off the smooth curve between
            // 253 (8 Hz) and 161 (12.5 Hz); the Annex A formula gives 0.2017, and other
            // transcriptions of the table (e.g. laghbani/Road-Condition-Analysis-Tool-V2,
            // iso_weighting.py) read 0.202. Treated as a misprint: check against 202.
            assert!(rel(md, 0.202) < 0.01, "Wd(10) = {md}");
            continue;
        }
        assert!(rel(md, wd / 1000.0) < 0.01, "Wd({f}) = {md}, table {wd}");
    }
}

/// Largest relative departure of the digital from the analog magnitude on a log grid.
fn departure(w: Weighting, fs: f64, f_lo: f64, f_hi: f64) -> f64 {
    let filt = WeightingFilter::new(w, 1.0 / fs).unwrap();
    (0..=200)
        .map(|i| {
            let f = f_lo * (f_hi / f_lo).powf(i as f64 / 200.0);
            rel(filt.response(f), magnitude(w, f))
        })
        .fold(0.0, f64::max)
}

#[test]
fn digital_filter_at_10_khz_matches_analog_within_1_percent_to_80_hz() {
    for w in [Weighting::Wk, Weighting::Wd] {
        let e = departure(w, 10_000.0, 0.5, 80.0);
        assert!(e < 0.01, "{w:?}: {e}");
    }
}

#[test]
fn digital_filter_at_500_hz_matches_analog_within_1_1_percent_to_30_hz() {
    // Stated tolerance 1.1 % (measured: Wk 0.84 %, Wd 1.02 %, both at 30 Hz).
    for w in [Weighting::Wk, Weighting::Wd] {
        let e = departure(w, 500.0, 0.5, 30.0);
        assert!(e < 0.011, "{w:?}: {e}");
    }
}

#[test]
fn digital_filter_time_domain_gain_matches_its_response() {
    // Steady-state amplitude of a filtered sine equals `response` (not just the formula).
    let fs = 2000.0;
    let mut filt = WeightingFilter::new(Weighting::Wd, 1.0 / fs).unwrap();
    let f = 6.0;
    let n = (40.0 * fs) as usize;
    let mut peak: f64 = 0.0;
    for i in 0..n {
        let y = filt.process((2.0 * std::f64::consts::PI * f * i as f64 / fs).sin());
        if i > n / 2 {
            peak = peak.max(y.abs());
        }
    }
    assert!(
        rel(peak, filt.response(f)) < 1e-3,
        "{peak} vs {}",
        filt.response(f)
    );
}

fn sine(amp: f64, f: f64, dt: f64, seconds: f64) -> Vec<f64> {
    let n = (seconds / dt).round() as usize;
    (0..n)
        .map(|i| amp * (2.0 * std::f64::consts::PI * f * i as f64 * dt).sin())
        .collect()
}

#[test]
fn sine_figures_match_closed_forms() {
    let dt = 1e-3;
    let amp = 1.3;
    let seconds = 200.0;
    for f in [1.0, 4.0, 16.0] {
        let a = sine(amp, f, dt, seconds);
        let c = Comfort::of_record(dt, &a).unwrap();
        let aw_amp = amp * magnitude(Weighting::Wk, f);
        let aw = aw_amp / 2f64.sqrt();
        assert!(rel(c.aw_rms, aw) < 0.005, "f={f}: a_w {} vs {aw}", c.aw_rms);
        let t = a.len() as f64 * dt;
        let vdv = (3.0 * aw_amp.powi(4) * t / 8.0).powf(0.25);
        assert!(rel(c.vdv, vdv) < 0.01, "f={f}: VDV {} vs {vdv}", c.vdv);
        // Sampled at 1 kHz the sine peak can fall between samples (16 Hz: 0.07 % low).
        assert!(c.peak <= amp && rel(c.peak, amp) < 1e-3, "peak {}", c.peak);
        assert_eq!(c.class, ComfortClass::of(c.aw_rms));
        assert_eq!(c.peak_class, ComfortClass::of(amp));
    }
}

#[test]
fn steady_sine_mtvv_equals_aw_and_crest_is_root_two() {
    // A filter at rest rings when a sine starts abruptly (at 1 Hz the 0.4 Hz high-pass
    // overshoots by ~6 % in the first seconds, which MTVV rightly catches). To see the
    // *steady* sine, fade it in over the first 5 s (raised cosine) of a 400 s record: the
    // fade lowers the overall mean square by 5·(5/8)/400 ≈ 0.8 %, i.e. a_w by ≈ 0.4 %.
    let dt = 1e-3;
    let amp = 0.8;
    let fade = 5.0;
    for f in [1.0, 4.0, 16.0] {
        let mut a = sine(amp, f, dt, 400.0);
        for (i, x) in a.iter_mut().enumerate() {
            let t = i as f64 * dt;
            if t < fade {
                *x *= 0.5 * (1.0 - (std::f64::consts::PI * t / fade).cos());
            }
        }
        let c = Comfort::of_record(dt, &a).unwrap();
        let steady_aw = amp * magnitude(Weighting::Wk, f) / 2f64.sqrt();
        assert!(
            rel(c.mtvv, steady_aw) < 0.01,
            "f={f}: MTVV {} vs {steady_aw}",
            c.mtvv
        );
        assert!(
            rel(c.mtvv, c.aw_rms) < 0.01,
            "f={f}: MTVV {} vs a_w {}",
            c.mtvv,
            c.aw_rms
        );
        assert!(
            rel(c.crest_factor, 2f64.sqrt()) < 0.01,
            "f={f}: crest {}",
            c.crest_factor
        );
        assert!(c.crest_warning().is_none());
    }
}

#[test]
fn mtvv_picks_out_a_burst() {
    // 10 s of quiet with a 2 s burst of 5 Hz: MTVV is the burst's a_w, far above the overall.
    let dt = 1e-3;
    let burst = sine(2.0, 5.0, dt, 2.0);
    let mut a = vec![0.0; 4000];
    a.extend(&burst);
    a.extend(vec![0.0; 4000]);
    let c = Comfort::of_record(dt, &a).unwrap();
    let burst_aw = 2.0 * magnitude(Weighting::Wk, 5.0) / 2f64.sqrt();
    assert!(rel(c.mtvv, burst_aw) < 0.02, "{} vs {burst_aw}", c.mtvv);
    assert!(c.mtvv > 2.0 * c.aw_rms);
}

#[test]
fn record_shorter_than_one_second_has_mtvv_equal_to_aw() {
    let a = sine(1.0, 8.0, 1e-3, 0.5);
    let c = Comfort::of_record(1e-3, &a).unwrap();
    assert_eq!(c.mtvv, c.aw_rms);
    assert!(c.aw_rms > 0.0);
}

#[test]
fn shock_triggers_crest_warning() {
    let mut a = vec![0.0; 20_000];
    a[10_000] = 50.0;
    let c = Comfort::of_record(1e-3, &a).unwrap();
    assert!(c.crest_factor > 9.0, "{}", c.crest_factor);
    let w = c.crest_warning().expect("warning");
    assert!(w.contains("understates"), "{w}");
}

#[test]
fn class_boundaries() {
    let bounds = [
        (
            0.315,
            ComfortClass::ALittleUncomfortable,
            ComfortClass::NotUncomfortable,
        ),
        (
            0.5,
            ComfortClass::FairlyUncomfortable,
            ComfortClass::ALittleUncomfortable,
        ),
        (
            0.8,
            ComfortClass::Uncomfortable,
            ComfortClass::FairlyUncomfortable,
        ),
        (
            1.25,
            ComfortClass::VeryUncomfortable,
            ComfortClass::Uncomfortable,
        ),
        (
            2.0,
            ComfortClass::ExtremelyUncomfortable,
            ComfortClass::VeryUncomfortable,
        ),
    ];
    for (b, at, below) in bounds {
        assert_eq!(ComfortClass::of(b), at, "at {b}");
        assert_eq!(ComfortClass::of(b.next_down()), below, "just below {b}");
    }
    assert_eq!(ComfortClass::of(0.0), ComfortClass::NotUncomfortable);
    assert_eq!(
        ComfortClass::of(100.0),
        ComfortClass::ExtremelyUncomfortable
    );
}

#[test]
fn labels_and_serialisation() {
    let all = [
        (ComfortClass::NotUncomfortable, "not uncomfortable"),
        (ComfortClass::ALittleUncomfortable, "a little uncomfortable"),
        (ComfortClass::FairlyUncomfortable, "fairly uncomfortable"),
        (ComfortClass::Uncomfortable, "uncomfortable"),
        (ComfortClass::VeryUncomfortable, "very uncomfortable"),
        (
            ComfortClass::ExtremelyUncomfortable,
            "extremely uncomfortable",
        ),
    ];
    for (c, label) in all {
        assert_eq!(c.label(), label);
        assert_eq!(serde_json::to_string(&c).unwrap(), format!("\"{label}\""));
    }
    let c = Comfort::of_record(1e-3, &sine(1.0, 4.0, 1e-3, 3.0)).unwrap();
    let v: serde_json::Value = serde_json::to_value(c).unwrap();
    assert_eq!(v["class"], c.class.label());
    assert!(v["vdv"].as_f64().unwrap() > 0.0);
}

/// A record with some broadband content: sum of sines plus a step and a spike.
fn rough_record(dt: f64, seconds: f64) -> Vec<f64> {
    let n = (seconds / dt) as usize;
    (0..n)
        .map(|i| {
            let t = i as f64 * dt;
            let pi2 = 2.0 * std::f64::consts::PI;
            0.7 * (pi2 * 1.3 * t).sin()
                + 0.4 * (pi2 * 7.9 * t + 0.3).sin()
                + 0.2 * (pi2 * 23.0 * t).cos()
                + if t > 2.5 { 0.3 } else { 0.0 }
                + if i == n / 3 { 4.0 } else { 0.0 }
        })
        .collect()
}

#[test]
fn streaming_meter_equals_offline_figures() {
    let dt = 1.0 / 1024.0;
    let a = rough_record(dt, 7.3);
    let offline = Comfort::of_record(dt, &a).unwrap();
    let mut meter = ComfortMeter::new(Weighting::Wk, dt).unwrap();
    for &x in &a {
        meter.push(x);
    }
    assert_eq!(meter.finish(), offline);
    assert_eq!(meter.samples(), a.len() as u64);

    // Independently from the stored weighted record.
    let aw = weighted(dt, &a).unwrap();
    assert_eq!(aw.len(), a.len());
    let n = aw.len() as f64;
    let rms = (aw.iter().map(|x| x * x).sum::<f64>() / n).sqrt();
    let vdv = (aw.iter().map(|x| x.powi(4)).sum::<f64>() * dt).powf(0.25);
    let peak = aw.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let run = running_rms(dt, &aw);
    let mtvv = run.iter().cloned().fold(0.0, f64::max);
    // Direct (non-sliding) 1 s window at the end, to check `running_rms` itself.
    let win = 1024;
    let last = (aw[aw.len() - win..].iter().map(|x| x * x).sum::<f64>() / win as f64).sqrt();
    assert!(rel(run[run.len() - 1], last) < 1e-12);
    assert!(rel(offline.aw_rms, rms) < 1e-12);
    assert!(rel(offline.vdv, vdv) < 1e-12);
    assert!(rel(offline.mtvv, mtvv) < 1e-12);
    assert!(rel(offline.crest_factor, peak / rms) < 1e-12);
    let raw_peak = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert_eq!(offline.peak, raw_peak);

    // `step` gives, sample by sample, the weighted value and the running r.m.s. ending at it:
    // the stored record's, and the direct window's at the end.
    let mut stepped = ComfortMeter::new(Weighting::Wk, dt).unwrap();
    let traced: Vec<(f64, f64)> = a.iter().map(|&x| stepped.step(x)).collect();
    for (i, &(w, r)) in traced.iter().enumerate() {
        assert_eq!(w, aw[i], "a_w at {i}");
        assert!(
            (r - run[i]).abs() <= 1e-12 * run[i].max(1e-9),
            "running r.m.s. at {i}"
        );
    }
    assert!(rel(traced[traced.len() - 1].1, last) < 1e-12);
    assert_eq!(stepped.finish(), offline);
}

#[test]
fn bad_input_is_refused_with_the_field_named() {
    let field = |r: Result<Comfort, ridelab::InputError>| r.unwrap_err().field;
    assert_eq!(field(Comfort::of_record(0.0, &[1.0, 2.0])), "dt");
    assert_eq!(field(Comfort::of_record(f64::NAN, &[1.0])), "dt");
    assert_eq!(field(Comfort::of_record(1e-3, &[])), "a");
    assert_eq!(
        field(Comfort::of_record(1e-3, &[0.0, f64::NAN, 1.0])),
        "a[1]"
    );
    assert_eq!(
        ComfortMeter::new(Weighting::Wd, -1.0).unwrap_err().field,
        "dt"
    );
    assert_eq!(
        WeightingFilter::new(Weighting::Wk, 0.0).unwrap_err().field,
        "dt"
    );
    assert_eq!(weighted(f64::INFINITY, &[1.0]).unwrap_err().field, "dt");
}
