//! Integration tests of the road profiles: shapes, placement, slopes, ISO 8608 statistics,
//! CSV parsing and refusals, and the settings interface.

use ridelab::InputError;
use ridelab::pipeline::scenario::Scenario;
use ridelab::road::{IsoClass, Road, RoadKind, RoadSpec, Side};
use ridelab::settings::{Key, Settings};

/// Settings holding `spec` as their road.
fn settings_of(spec: &RoadSpec) -> Settings {
    Settings {
        scenario: Scenario::new(spec.clone(), 60.0),
        ..Settings::default()
    }
}

/// A road setting as text, read through the settings interface (the text edge).
fn get(spec: &RoadSpec, name: &str) -> Option<String> {
    Key::from_name(name).and_then(|k| settings_of(spec).get_text(k))
}

/// Sets a road setting from text through the settings interface; on error `spec` is unchanged.
fn set(spec: &mut RoadSpec, name: &str, text: &str) -> Result<(), InputError> {
    let mut s = settings_of(spec);
    s.set_text(name, text)?;
    *spec = s.scenario.road;
    Ok(())
}

/// The names of a road's settings.
fn names(spec: &RoadSpec) -> Vec<&'static str> {
    spec.settings().iter().map(|p| p.name()).collect()
}

fn build(kind: RoadKind, settings: &[(&str, &str)]) -> Road {
    let mut spec = RoadSpec::new(kind);
    for (n, v) in settings {
        set(&mut spec, n, v).unwrap();
    }
    spec.build().unwrap()
}

/// Checks r′ against a central difference of r at many points over [a, b] on both tracks.
fn check_slope(road: &Road, a: f64, b: f64, n: usize, tol: f64) {
    let h = 1e-6;
    for i in 0..=n {
        let x = a + (b - a) * i as f64 / n as f64;
        for track in [Road::left, Road::right] {
            let (_, d) = track(road, x);
            let num = (track(road, x + h).0 - track(road, x - h).0) / (2.0 * h);
            assert!(
                (num - d).abs() <= tol * (1.0 + d.abs()),
                "x = {x}: slope {d}, numerical {num}"
            );
        }
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn paper1_matches_model() {
    let road = RoadSpec::new(RoadKind::Paper1).build().unwrap();
    assert!(close(road.left(5.5).0, 0.10, 1e-12));
    assert!(close(road.left(16.5).0, 0.05, 1e-12));
    assert!(road.left(5.5).1.abs() < 1e-12);
    // edges, between and outside are flat
    for x in [
        -3.0, 0.0, 4.999, 5.0, 6.0, 6.001, 10.0, 15.999, 16.0, 17.0, 17.01, 40.0,
    ] {
        assert!(road.left(x).0.abs() < 1e-12, "x = {x}: {:?}", road.left(x));
    }
    // the second bump really starts at 16 m: rises just after, not just before
    assert_eq!(road.left(15.99), (0.0, 0.0));
    assert!(road.left(16.01).0 > 0.0);
    // quarter points of the first bump: half height, steepest slope πE/G
    assert!(close(road.left(5.25).0, 0.05, 1e-12));
    assert!(close(road.left(5.25).1, std::f64::consts::PI * 0.1, 1e-12));
    check_slope(&road, 4.0, 18.0, 1400, 1e-5);
    assert_eq!(road.extent(), (5.0, 17.0));
    assert_eq!(road.shortest_feature(), 1.0);
    for i in 0..2000 {
        let x = i as f64 * 0.01;
        assert_eq!(road.left(x), road.right(x));
    }
}

#[test]
fn paper2_matches_model() {
    let road = RoadSpec::new(RoadKind::Paper2).build().unwrap();
    assert!(close(road.left(10.15).0, 0.05, 1e-12));
    assert!(close(road.left(13.45).0, 0.05, 1e-12));
    for x in [9.99, 10.0, 10.3, 11.0, 13.0, 13.3, 13.6, 13.7, 20.0] {
        assert!(road.left(x).0.abs() < 1e-12, "x = {x}");
    }
    assert_eq!(road.left(13.29), (0.0, 0.0));
    assert!(road.left(13.31).0 > 0.0);
    check_slope(&road, 9.5, 14.0, 900, 1e-5);
    let (a, b) = road.extent();
    assert!(close(a, 10.0, 1e-12) && close(b, 13.6, 1e-12));
    assert!(close(road.shortest_feature(), 0.3, 1e-15));
    for i in 0..2000 {
        let x = 9.0 + i as f64 * 0.0025;
        assert_eq!(road.left(x), road.right(x));
    }
}

#[test]
fn second_bump_optional_and_moves_with_spacing() {
    let road = build(RoadKind::Paper1, &[("bump2_height", "0")]);
    assert_eq!(road.extent(), (5.0, 6.0));
    assert_eq!(road.left(16.5), (0.0, 0.0));
    let road = build(
        RoadKind::Paper1,
        &[
            ("bump_spacing", "2"),
            ("bump2_width", "0.5"),
            ("road_start", "1"),
        ],
    );
    // second starts at 1 + 1 + 2 = 4, centre at 4.25
    assert!(close(road.left(4.25).0, 0.05, 1e-12));
    assert_eq!(road.extent(), (1.0, 4.5));
    assert_eq!(road.shortest_feature(), 0.5);
}

#[test]
fn one_sided_bump_and_pothole() {
    let road = build(RoadKind::Bump, &[("side", "left")]);
    assert!(close(road.left(5.5).0, 0.1, 1e-12));
    for i in 0..1000 {
        assert_eq!(road.right(i as f64 * 0.01), (0.0, 0.0));
    }
    let road = build(RoadKind::Bump, &[("side", "right")]);
    assert!(close(road.right(5.5).0, 0.1, 1e-12));
    assert_eq!(road.left(5.5), (0.0, 0.0));
    let road = build(RoadKind::Bump, &[]);
    assert_eq!(road.left(5.3), road.right(5.3));
    assert!(road.left(5.3).0 > 0.0);

    let spec = RoadSpec::new(RoadKind::Pothole);
    assert_eq!(spec.side, Side::Left);
    let road = spec.build().unwrap();
    assert!(close(road.left(5.25).0, -0.05, 1e-12));
    assert!(road.left(5.1).0 < 0.0);
    assert_eq!(road.right(5.25), (0.0, 0.0));
    assert_eq!(road.extent(), (5.0, 5.5));
    assert_eq!(road.shortest_feature(), 0.5);
    check_slope(&road, 4.8, 5.7, 300, 1e-5);
}

#[test]
fn step_is_smooth_and_stays_up() {
    let road = RoadSpec::new(RoadKind::Step).build().unwrap();
    assert_eq!(road.left(4.9), (0.0, 0.0));
    assert!(close(road.left(5.05).0, 0.025, 1e-12));
    assert_eq!(road.left(5.2), (0.05, 0.0));
    assert_eq!(road.left(500.0), (0.05, 0.0));
    let max_slope = (0..=1000)
        .map(|i| road.left(4.9 + i as f64 * 3e-4).1)
        .fold(0.0, f64::max);
    assert!(close(max_slope, std::f64::consts::PI * 0.05 / 0.2, 1e-6));
    check_slope(&road, 4.95, 5.15, 200, 1e-5);
    assert!(close(road.shortest_feature(), 0.1, 1e-15));
}

#[test]
fn sine_road() {
    let road = RoadSpec::new(RoadKind::Sine).build().unwrap();
    assert_eq!(road.left(4.0), (0.0, 0.0));
    assert_eq!(road.left(106.0), (0.0, 0.0));
    assert!(close(road.left(5.0 + 1.25).0, 0.02, 1e-12));
    assert!(close(road.left(5.0 + 3.75 + 50.0).0, -0.02, 1e-12));
    assert_eq!(road.extent(), (5.0, 105.0));
    assert_eq!(road.shortest_feature(), 5.0);
    check_slope(&road, 5.01, 104.99, 2000, 1e-5);
}

/// Variance of one track over the interior of the random stretch (away from the fades).
fn interior_variance(road: &Road, left: bool, a: f64, b: f64, n: usize) -> f64 {
    let xs = (0..n).map(|i| a + (b - a) * (i as f64 + 0.5) / n as f64);
    let hs: Vec<f64> = xs
        .map(|x| {
            if left {
                road.left(x).0
            } else {
                road.right(x).0
            }
        })
        .collect();
    let mean = hs.iter().sum::<f64>() / n as f64;
    hs.iter().map(|h| (h - mean).powi(2)).sum::<f64>() / n as f64
}

#[test]
fn iso8608_variance_matches_class_psd() {
    // closed form: ∫ Gd(n0) (n/n0)^-2 dn over [0.011, 2.83] cycles/m, class A Gd(n0) = 16e-6
    let expected_a = 16e-6 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83);
    let mut total = 0.0;
    let mut slope_total = 0.0;
    let mut count = 0;
    for seed in 1..=6 {
        let road = build(
            RoadKind::Random,
            &[
                ("iso_class", "A"),
                ("seed", &seed.to_string()),
                ("road_length", "4000"),
            ],
        );
        for left in [true, false] {
            total += interior_variance(&road, left, 20.0, 3980.0, 40_000);
            count += 1;
        }
        // slope variance weighs the top of the band: ∫ (2πn)² Gd dn = 4π² Gd(n0) n0² Δn
        let n = 40_000;
        let ms: f64 = (0..n)
            .map(|i| {
                road.left(20.0 + 3960.0 * (i as f64 + 0.5) / n as f64)
                    .1
                    .powi(2)
            })
            .sum::<f64>()
            / n as f64;
        slope_total += ms;
    }
    let mean = total / count as f64;
    eprintln!("ISO A variance {mean:e}, closed form {expected_a:e}");
    assert!(
        (mean / expected_a - 1.0).abs() < 0.04,
        "variance {mean}, expected {expected_a}"
    );
    let slope_mean = slope_total / 6.0;
    let pi2 = 4.0 * std::f64::consts::PI.powi(2);
    let expected_slope = pi2 * 16e-6 * 0.01 * (2.83 - 0.011);
    eprintln!("ISO A slope variance {slope_mean:e}, closed form {expected_slope:e}");
    assert!(
        (slope_mean / expected_slope - 1.0).abs() < 0.04,
        "slope variance {slope_mean}, expected {expected_slope}"
    );
}

#[test]
fn iso8608_class_scaling_and_band_power() {
    let spec_a = |class: &str| {
        let mut s = RoadSpec::new(RoadKind::Random);
        set(&mut s, "iso_class", class).unwrap();
        set(&mut s, "seed", "99").unwrap();
        s.build().unwrap()
    };
    let (a, b, d) = (spec_a("A"), spec_a("B"), spec_a("D"));
    let va = interior_variance(&a, true, 10.0, 100.0, 5000);
    let vb = interior_variance(&b, true, 10.0, 100.0, 5000);
    let vd = interior_variance(&d, true, 10.0, 100.0, 5000);
    assert!((vb / va - 4.0).abs() < 1e-9, "B/A = {}", vb / va);
    assert!((vd / va - 64.0).abs() < 1e-7);
    assert_eq!(IsoClass::B.degree_of_roughness(), 64e-6);
    assert_eq!(IsoClass::D.degree_of_roughness(), 1024e-6);
    assert!(close(
        IsoClass::H.degree_of_roughness(),
        16e-6 * 4f64.powi(7),
        1e-18
    ));
    // the shortest wavelength comes from the band's top frequency
    assert!(close(a.shortest_feature(), 1.0 / 2.83, 1e-12));
    assert_eq!(a.extent(), (5.0, 105.0));
}

#[test]
fn iso8608_slope_fades_and_reproducibility() {
    let road = build(RoadKind::Random, &[("seed", "7"), ("road_length", "60")]);
    check_slope(&road, 4.9, 65.1, 3000, 1e-4);
    // fades in and out: zero at both ends and outside
    assert_eq!(road.left(5.0).0, 0.0);
    assert!(road.left(65.0).0.abs() < 1e-12);
    assert_eq!(road.left(4.0), (0.0, 0.0));
    assert_eq!(road.left(66.0), (0.0, 0.0));
    // independent (default): the tracks differ; same seed reproduces; another seed differs
    let again = build(RoadKind::Random, &[("seed", "7"), ("road_length", "60")]);
    let other = build(RoadKind::Random, &[("seed", "8"), ("road_length", "60")]);
    let mut differs_lr = false;
    let mut differs_seed = false;
    for i in 0..600 {
        let x = 5.0 + i as f64 * 0.1;
        assert_eq!(road.left(x), again.left(x));
        assert_eq!(road.right(x), again.right(x));
        differs_lr |= (road.left(x).0 - road.right(x).0).abs() > 1e-6;
        differs_seed |= (road.left(x).0 - other.left(x).0).abs() > 1e-6;
    }
    assert!(differs_lr && differs_seed);
    // coherent: both tracks identical
    let coh = build(
        RoadKind::Random,
        &[("seed", "7"), ("coherence", "coherent")],
    );
    for i in 0..1000 {
        let x = 5.0 + i as f64 * 0.1;
        assert_eq!(coh.left(x), coh.right(x));
    }
    assert!(coh.left(50.0).0 != 0.0);
}

// ---- ISO 8608: spectral estimate, written here (not the engine's FFT) --------------------

/// Radix-2 FFT, recursive, with std's trigonometry: X_k = Σ x_j e^(−2πijk/N). The test's own.
fn fft(x: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let n = x.len();
    if n == 1 {
        return x.to_vec();
    }
    assert!(n.is_power_of_two());
    let even: Vec<(f64, f64)> = x.iter().step_by(2).copied().collect();
    let odd: Vec<(f64, f64)> = x.iter().skip(1).step_by(2).copied().collect();
    let (e, o) = (fft(&even), fft(&odd));
    let mut out = vec![(0.0, 0.0); n];
    for k in 0..n / 2 {
        let (s, c) = (-2.0 * std::f64::consts::PI * k as f64 / n as f64).sin_cos();
        let t = (o[k].0 * c - o[k].1 * s, o[k].0 * s + o[k].1 * c);
        out[k] = (e[k].0 + t.0, e[k].1 + t.1);
        out[k + n / 2] = (e[k].0 - t.0, e[k].1 - t.1);
    }
    out
}

/// Welch's one-sided PSD estimate (m³ for heights in m, sample spacing `ds` m): segments of
/// `seg` samples, Hann window, 50 % overlap, each segment's mean removed; bin k is k/(seg·ds)
/// cycles/m. Normalised so that Σ PSD·Δn is the mean square.
fn welch(x: &[f64], ds: f64, seg: usize) -> Vec<f64> {
    let w: Vec<f64> = (0..seg)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / seg as f64).cos())
        .collect();
    let s2: f64 = w.iter().map(|v| v * v).sum();
    let mut psd = vec![0.0; seg / 2 + 1];
    let mut count = 0;
    let mut start = 0;
    while start + seg <= x.len() {
        let part = &x[start..start + seg];
        let mean = part.iter().sum::<f64>() / seg as f64;
        let buf: Vec<(f64, f64)> = part
            .iter()
            .zip(&w)
            .map(|(v, wi)| ((v - mean) * wi, 0.0))
            .collect();
        let f = fft(&buf);
        for (k, p) in psd.iter_mut().enumerate() {
            let sides = if k == 0 || k == seg / 2 { 1.0 } else { 2.0 };
            *p += sides * ds * (f[k].0 * f[k].0 + f[k].1 * f[k].1) / s2;
        }
        count += 1;
        start += seg / 2;
    }
    assert!(count >= 2, "{} samples make no Welch estimate", x.len());
    psd.iter().map(|p| p / count as f64).collect()
}

/// ISO 8608's band and reference frequency (cycles/m), typed here.
const N_MIN: f64 = 0.011;
const N_MAX: f64 = 2.83;
const N0: f64 = 0.1;

/// Log-mean fit of G_d(n0) with the slope fixed at −2: exp of the mean of
/// ln(G(n)·(n/n0)²) over the bins in [N_MIN, N_MAX].
fn fit_gd_n0(psd: &[f64], dn: f64) -> f64 {
    let logs: Vec<f64> = psd
        .iter()
        .enumerate()
        .map(|(k, p)| (k as f64 * dn, p))
        .filter(|(n, _)| (N_MIN..=N_MAX).contains(n))
        .map(|(n, p)| (p * (n / N0).powi(2)).ln())
        .collect();
    (logs.iter().sum::<f64>() / logs.len() as f64).exp()
}

#[test]
fn welch_estimate_of_a_sine_is_its_mean_square() {
    // the test's estimator on a known signal: 0.02 sin at 0.5 cycles/m + 0.01 cos at 2 cycles/m
    let ds = 1.0 / 16.0;
    let x: Vec<f64> = (0..32_768)
        .map(|i| {
            let s = i as f64 * ds;
            let tau = 2.0 * std::f64::consts::PI;
            0.02 * (tau * 0.5 * s).sin() + 0.01 * (tau * 2.0 * s).cos()
        })
        .collect();
    let psd = welch(&x, ds, 4096);
    let dn = 1.0 / (4096.0 * ds);
    let total: f64 = psd.iter().sum::<f64>() * dn;
    let want = 0.5 * (0.02f64.powi(2) + 0.01f64.powi(2));
    assert!(close(total / want, 1.0, 1e-3), "{total} vs {want}");
    // the peaks sit in their bins (0.5 and 2 cycles/m: bins 128 and 512)
    let peak = |lo: usize, hi: usize| (lo..hi).max_by(|&a, &b| psd[a].total_cmp(&psd[b]));
    assert_eq!(peak(1, 300), Some(128));
    assert_eq!(peak(300, 2048), Some(512));
}

#[test]
fn iso8608_welch_psd_is_continuous_and_on_class() {
    // 2048 m roads, sampled every 1/16 m away from the 5 m fades; Welch segments of 256 m (L/8)
    let (length, ds, seg) = (2048.0, 1.0 / 16.0, 4096);
    let dn = 1.0 / (seg as f64 * ds);
    for (k, class) in ["A", "B", "C", "D", "E", "F", "G", "H"].iter().enumerate() {
        let seed = (100 + k).to_string();
        let road = build(
            RoadKind::Random,
            &[
                ("iso_class", class),
                ("seed", &seed),
                ("road_length", "2048"),
            ],
        );
        let (a, b) = road.extent();
        assert_eq!((a, b), (5.0, 5.0 + length));
        let count = ((b - a - 10.0) / ds) as usize;
        let mut psd = vec![0.0; seg / 2 + 1];
        for track in [Road::left, Road::right] {
            let x: Vec<f64> = (0..count)
                .map(|i| track(&road, a + 5.0 + i as f64 * ds).0)
                .collect();
            for (p, q) in psd.iter_mut().zip(welch(&x, ds, seg)) {
                *p += 0.5 * q;
            }
        }
        // the class's geometric mean G_d(n0) = 16e-6 · 4^k m³
        let gd = 16e-6 * 4f64.powi(k as i32);
        let fit = fit_gd_n0(&psd, dn);
        // continuous: (nearly) every bin of the band lies near the class line; a line
        // spectrum leaves most bins orders of magnitude below it
        let band: Vec<f64> = (0..psd.len())
            .map(|i| (i as f64 * dn, psd[i]))
            .filter(|(n, _)| (N_MIN..=N_MAX).contains(n))
            .map(|(n, p)| p / (gd * (N0 / n).powi(2)))
            .collect();
        let near = band
            .iter()
            .filter(|r| (1.0 / 3.0..3.0).contains(*r))
            .count();
        // above the band (4 to 7.5 cycles/m) only the interpolation's residue is left
        let above = (0..psd.len())
            .map(|i| (i as f64 * dn, psd[i]))
            .filter(|(n, _)| (4.0..7.5).contains(n))
            .map(|(n, p)| p / (gd * (N0 / n).powi(2)))
            .fold(0.0, f64::max);
        eprintln!(
            "class {class}: fitted G_d(n0) = {fit:.4e} m³, class {gd:.4e}, ratio {:.4}; \
             {near}/{} bins within ×3; above the band ≤ {above:.1e} of the line",
            fit / gd,
            band.len()
        );
        assert!(
            // README: the Welch fit within 2 % for A–H (worst 1.6 %, class H)
            (fit / gd - 1.0).abs() < 0.02,
            "class {class}: fitted {fit:e}, class {gd:e}"
        );
        assert!(
            near as f64 >= 0.98 * band.len() as f64,
            "class {class}: {near}/{}",
            band.len()
        );
        assert!(above < 1e-3, "class {class}: {above:e} above the band");
    }
}

/// Pearson correlation of two equally long series.
fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

#[test]
fn iso8608_tracks_independent_or_coherent() {
    for seed in 1..=4 {
        let s = seed.to_string();
        let road = build(RoadKind::Random, &[("seed", &s), ("road_length", "4000")]);
        let xs: Vec<f64> = (0..79_000).map(|i| 10.0 + i as f64 * 0.05).collect();
        let l: Vec<(f64, f64)> = xs.iter().map(|&x| road.left(x)).collect();
        let r: Vec<(f64, f64)> = xs.iter().map(|&x| road.right(x)).collect();
        let part = |v: &[(f64, f64)], slope: bool| -> Vec<f64> {
            v.iter().map(|p| if slope { p.1 } else { p.0 }).collect()
        };
        // heights are dominated by a few long wavelengths (sampling spread ~0.07); slopes
        // have a flat spectrum, so thousands of independent components (spread ~0.01)
        let rho_h = correlation(&part(&l, false), &part(&r, false));
        let rho_s = correlation(&part(&l, true), &part(&r, true));
        eprintln!("seed {seed}: left/right correlation of heights {rho_h:.4}, slopes {rho_s:.4}");
        assert!(rho_h.abs() < 0.3, "seed {seed}: heights correlate {rho_h}");
        assert!(rho_s.abs() < 0.05, "seed {seed}: slopes correlate {rho_s}");
        // coherent: the same profile under both tracks, bit for bit, and the left track is
        // the independent road's left track (the first drawn)
        let coh = build(
            RoadKind::Random,
            &[
                ("seed", &s),
                ("road_length", "4000"),
                ("coherence", "coherent"),
            ],
        );
        for &x in xs.iter().step_by(7) {
            assert_eq!(coh.left(x), coh.right(x));
            assert_eq!(coh.left(x), road.left(x));
        }
    }
}

#[test]
fn iso8608_slope_is_the_derivative_of_height() {
    // class H (slopes ~0.5 r.m.s.), at arbitrary points including the fades and the samples
    let road = build(
        RoadKind::Random,
        &[("iso_class", "H"), ("seed", "3"), ("road_length", "150")],
    );
    check_slope(&road, 5.0 + 1e-5, 155.0 - 1e-5, 20_011, 2e-6);
    // and its integral: r(b) − r(a) = ∫ r′ (Simpson, 0.005 m steps)
    for (a, b) in [(5.0, 20.0), (17.3, 91.1), (100.0, 155.0)] {
        let n = ((b - a) / 0.005f64).round() as usize * 2;
        let h = (b - a) / n as f64;
        let s: f64 = (0..=n)
            .map(|i| {
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * road.left(a + i as f64 * h).1
            })
            .sum::<f64>()
            * h
            / 3.0;
        let dr = road.left(b).0 - road.left(a).0;
        eprintln!("[{a}, {b}]: ∫r′ − Δr = {:.2e}", s - dr);
        assert!(close(s, dr, 1e-6), "[{a}, {b}]: ∫r′ = {s}, Δr = {dr}");
    }
}

#[test]
fn iso8608_pinned_bits() {
    // A cross-platform determinism guard, not an accuracy oracle: the generator uses only
    // libm's sin/cos and IEEE basic arithmetic, so these bits must be the same natively and
    // in wasm32, and any change to the generator shows here. Recorded once natively (debug);
    // the same 20 values came out of a wasm32 release build (+simd128, run in node) and a
    // native release build.
    let road = build(RoadKind::Random, &[("seed", "1"), ("iso_class", "C")]);
    let got: Vec<(u64, u64)> = [7.5, 31.41, 50.0, 77.77, 103.2]
        .iter()
        .flat_map(|&x| [road.left(x), road.right(x)])
        .map(|(h, d)| (h.to_bits(), d.to_bits()))
        .collect();
    let want: [(u64, u64); 10] = [
        (0xbf68991ee609f33c, 0x3f61bfa860f06204),
        (0xbf800d4d0bf7caa4, 0xbf690823fdd6ad9b),
        (0x3fa38ce57ff6630a, 0x3f6cf7df9f2e2992),
        (0xbf81dfabec8136d2, 0x3f9084e2107796d9),
        (0x3f8d68bedbbf3d95, 0xbf83f9f776c8829d),
        (0x3f9b369e618e1f00, 0xbf8647e6fd3d0e8d),
        (0x3f5d7bc516da0fb6, 0xbf93772123be7f27),
        (0xbf4e90b4448da99c, 0x3f5dde2f41872df7),
        (0x3f7745519f0a75ba, 0xbf7dd74adeebffa0),
        (0xbf6bb6592fe37af2, 0x3f7509fa85341caa),
    ];
    assert_eq!(got, want, "{got:#x?}");
}

#[test]
fn iso8608_length_limits() {
    let mut spec = RoadSpec::new(RoadKind::Random);
    for bad in ["0.5", "20000.5", "1e9"] {
        let e = set(&mut spec, "road_length", bad).unwrap_err();
        assert_eq!(e.field, "road_length", "{bad}");
        assert!(e.message.contains("20000"), "{}", e.message);
    }
    for good in ["1", "20000"] {
        set(&mut spec, "road_length", good).unwrap();
        assert!(spec.build().is_ok(), "{good}");
    }
    // set directly, build refuses it too; the sine road has no such limit
    spec.road_length = 5e4;
    assert_eq!(spec.build().unwrap_err().field, "road_length");
    let mut sine = RoadSpec::new(RoadKind::Sine);
    set(&mut sine, "road_length", "50000").unwrap();
    assert!(sine.build().is_ok());
}

const GOOD_CSV: &str = "# measured on test track\nx,z_left,z_right\n0.0,0.0,0.0\n0.5,0.01,-0.01\n1.5,0.03,0.0 # crest\n\n2.0,0.0,0.02\n";

#[test]
fn csv_parses_and_interpolates() {
    let spec = RoadSpec::with_csv(GOOD_CSV).unwrap();
    assert_eq!(spec.kind, RoadKind::Measured);
    assert_eq!(spec.name(), "measured");
    let road = spec.build().unwrap();
    // exact at nodes
    assert_eq!(road.left(0.5).0, 0.01);
    assert_eq!(road.left(1.5).0, 0.03);
    assert_eq!(road.right(0.5).0, -0.01);
    assert_eq!(road.right(2.0).0, 0.02);
    // midpoints and segment slopes
    assert!(close(road.left(0.25).0, 0.005, 1e-15));
    assert!(close(road.left(1.0).0, 0.02, 1e-15));
    assert!(close(road.left(1.0).1, 0.02, 1e-12));
    assert!(close(road.left(1.75).0, 0.015, 1e-15));
    assert!(close(road.left(1.75).1, -0.06, 1e-12));
    assert!(close(road.right(1.75).0, 0.01, 1e-15));
    // zero outside
    assert_eq!(road.left(-0.1), (0.0, 0.0));
    assert_eq!(road.right(2.1), (0.0, 0.0));
    assert_eq!(road.extent(), (0.0, 2.0));
    assert_eq!(road.shortest_feature(), 0.5);

    // two columns, no header: right = left exactly
    let road = RoadSpec::with_csv("1,0\n2,0.1\n4,0.1\n5,0")
        .unwrap()
        .build()
        .unwrap();
    for i in 0..600 {
        let x = i as f64 * 0.01;
        assert_eq!(road.left(x), road.right(x));
    }
    assert!(close(road.left(1.5).0, 0.05, 1e-15));
    // CRLF line ends are fine
    assert!(RoadSpec::with_csv("x,z\r\n0,0\r\n1,1\r\n").is_ok());
}

#[test]
fn csv_refusals_name_the_line() {
    let cases: &[(&str, &str)] = &[
        ("x,z\n0,0\n1,abc\n", "csv line 3"),
        ("0,0\n1,0.1\n2\n", "csv line 3"),
        ("0,0\n1,0.1\n2,\n", "csv line 3"),
        ("0,0\n1,0.1\n1,0.2\n", "csv line 3"),
        ("0,0\n1,0.1\n0.5,0.2\n", "csv line 3"),
        ("0,0,0\n1,0.1\n", "csv line 2"),
        ("0,0\n1,NaN\n", "csv line 2"),
        ("0,0\n1,inf\n", "csv line 2"),
        ("# c\n\n0,0,0,0\n1,1,1,1\n", "csv line 3"),
        ("x,z\n# nothing\n\n0,0\n", "csv"),
        ("", "csv"),
        ("x,z_left\n", "csv"),
        ("0,0\n1,0\n2,0\n3,0\n4,0\n5,0\n6,0x\n", "csv line 7"),
    ];
    for (text, field) in cases {
        let e = RoadSpec::with_csv(text).unwrap_err();
        assert_eq!(e.field, *field, "{text:?}: {e}");
        assert!(!e.message.is_empty());
    }
    // measured without a profile refuses to build
    let e = RoadSpec::new(RoadKind::Measured).build().unwrap_err();
    assert_eq!(e.field, "csv");
}

#[test]
fn csv_garbage_never_panics() {
    let mut s = 0x1234_5678_9abc_def0u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    let alphabet = b"0123456789.,-+eE#\n\r xzNna\xff";
    for _ in 0..3000 {
        let len = (next() % 80) as usize;
        let bytes: Vec<u8> = (0..len)
            .map(|_| {
                let r = next();
                if r % 4 == 0 {
                    (r >> 8) as u8
                } else {
                    alphabet[(r >> 8) as usize % alphabet.len()]
                }
            })
            .collect();
        let text = String::from_utf8_lossy(&bytes);
        if let Ok(spec) = RoadSpec::with_csv(&text) {
            let road = spec.build().unwrap();
            let (a, b) = road.extent();
            for x in [a, b, 0.5 * (a + b), a - 1.0, b + 1.0] {
                let (h, d) = road.left(x);
                assert!(h.is_finite() && d.is_finite());
            }
        }
    }
}

#[test]
fn names_round_trip() {
    for kind in RoadKind::ALL {
        let spec = RoadSpec::from_name(kind.name()).unwrap();
        assert_eq!(spec.kind, kind);
        assert_eq!(spec.name(), kind.name());
        assert_eq!(spec, RoadSpec::new(kind));
    }
    assert_eq!(
        RoadSpec::from_name("ISO8608").unwrap().kind,
        RoadKind::Random
    );
    let e = RoadSpec::from_name("gravel").unwrap_err();
    assert_eq!(e.field, "road");
    for name in [
        "paper1", "paper2", "bump", "pothole", "step", "sine", "iso8608", "measured",
    ] {
        assert!(e.message.contains(name), "{}", e.message);
    }
}

#[test]
fn defaults_are_documented_values() {
    let p = RoadSpec::new(RoadKind::Paper1);
    let want = [
        ("road_start", "5"),
        ("bump_height", "0.1"),
        ("bump_width", "1"),
        ("bump2_height", "0.05"),
        ("bump2_width", "1"),
        ("bump_spacing", "10"),
        ("side", "both"),
    ];
    for (n, v) in want {
        assert_eq!(get(&p, n).as_deref(), Some(v), "{n}");
    }
    let p = RoadSpec::new(RoadKind::Paper2);
    for (n, v) in [
        ("road_start", "10"),
        ("bump_height", "0.05"),
        ("bump_width", "0.3"),
        ("bump2_height", "0.05"),
        ("bump2_width", "0.3"),
        ("bump_spacing", "3"),
    ] {
        assert_eq!(get(&p, n).as_deref(), Some(v), "{n}");
    }
    let p = RoadSpec::new(RoadKind::Random);
    assert_eq!(get(&p, "road_length").as_deref(), Some("100"));
    assert_eq!(get(&p, "iso_class").as_deref(), Some("C"));
    assert_eq!(get(&p, "seed").as_deref(), Some("1"));
    assert_eq!(get(&p, "coherence").as_deref(), Some("independent"));
    let p = RoadSpec::new(RoadKind::Sine);
    assert_eq!(get(&p, "amplitude").as_deref(), Some("0.02"));
    assert_eq!(get(&p, "wavelength").as_deref(), Some("5"));
    assert_eq!(get(&p, "road_length").as_deref(), Some("100"));
    assert_eq!(RoadSpec::new(RoadKind::Measured).settings().len(), 0);
}

#[test]
fn set_get_round_trip_every_setting() {
    let values = |name: &str| -> &'static str {
        match name {
            "road_start" => "7.25",
            "bump_height" => "0.125",
            "bump_width" => "0.75",
            "bump2_height" => "0.0625",
            "bump2_width" => "0.5",
            "bump_spacing" => "4.5",
            "side" => "right",
            "amplitude" => "0.03",
            "wavelength" => "2.5",
            "road_length" => "250",
            "iso_class" => "E",
            "seed" => "18446744073709551615",
            "coherence" => "coherent",
            other => panic!("untested setting {other}"),
        }
    };
    for kind in RoadKind::ALL {
        let mut spec = RoadSpec::new(kind);
        for name in names(&spec) {
            let before = spec.clone();
            let v = values(name);
            set(&mut spec, name, v).unwrap();
            assert_eq!(get(&spec, name).as_deref(), Some(v), "{kind:?} {name}");
            // setting one thing changes nothing else
            for other in names(&spec) {
                if other != name {
                    assert_eq!(
                        get(&spec, other),
                        get(&before, other),
                        "{name} changed {other}"
                    );
                }
            }
            // writing back the text form leaves the spec identical
            let copy = spec.clone();
            let text = get(&spec, name).unwrap();
            set(&mut spec, name, &text).unwrap();
            assert_eq!(spec, copy);
        }
        if kind != RoadKind::Measured {
            spec.build().unwrap();
        }
        // serde round trip
        let json = serde_json::to_string(&spec).unwrap();
        let back: RoadSpec = serde_json::from_str(&json).unwrap();
        assert_eq!(back, spec);
    }
    let spec = RoadSpec::with_csv(GOOD_CSV).unwrap();
    let back: RoadSpec = serde_json::from_str(&serde_json::to_string(&spec).unwrap()).unwrap();
    assert_eq!(back, spec);
    // case and spaces in enumerated values are forgiven
    let mut spec = RoadSpec::new(RoadKind::Random);
    set(&mut spec, "iso_class", " b ").unwrap();
    assert_eq!(get(&spec, "iso_class").as_deref(), Some("B"));
}

#[test]
fn bad_settings_are_refused_and_leave_spec_unchanged() {
    let cases: &[(RoadKind, &str, &str)] = &[
        (RoadKind::Paper1, "bump_width", "-1"),
        (RoadKind::Paper1, "bump_width", "0"),
        (RoadKind::Paper1, "bump_width", "NaN"),
        (RoadKind::Paper1, "bump_width", "1e-9"),
        (RoadKind::Paper1, "bump2_width", "-0.3"),
        (RoadKind::Paper1, "bump_height", "abc"),
        (RoadKind::Paper1, "bump_height", "inf"),
        (RoadKind::Paper1, "bump2_height", "NaN"),
        (RoadKind::Paper1, "bump_height", "1e308"),
        (RoadKind::Paper1, "bump2_height", "-1.5"),
        (RoadKind::Step, "bump_height", "2"),
        (RoadKind::Pothole, "bump_height", "1.2"),
        (RoadKind::Sine, "amplitude", "1e9"),
        (RoadKind::Paper1, "bump_spacing", "-2"),
        (RoadKind::Paper1, "road_start", "-5"),
        (RoadKind::Paper1, "road_start", ""),
        (RoadKind::Paper1, "side", "up"),
        (RoadKind::Pothole, "bump_height", "-0.05"),
        (RoadKind::Sine, "wavelength", "0"),
        (RoadKind::Sine, "amplitude", "-0.1"),
        (RoadKind::Sine, "road_length", "-100"),
        (RoadKind::Random, "iso_class", "Z"),
        (RoadKind::Random, "iso_class", "AB"),
        (RoadKind::Random, "seed", "-1"),
        (RoadKind::Random, "seed", "1.5"),
        (RoadKind::Random, "seed", "abc"),
        (RoadKind::Random, "coherence", "maybe"),
        (RoadKind::Random, "road_length", "0"),
    ];
    for &(kind, name, value) in cases {
        let mut spec = RoadSpec::new(kind);
        let before = spec.clone();
        let e = set(&mut spec, name, value).unwrap_err();
        assert_eq!(e.field, name, "{kind:?} {name}={value}: {e}");
        assert_eq!(spec, before, "{name}={value} changed the spec");
    }
    // unknown names, and names of other roads' settings, are refused naming them
    for (kind, name) in [
        (RoadKind::Paper1, "bump3_height"),
        (RoadKind::Paper1, "amplitude"),
        (RoadKind::Bump, "bump2_height"),
        (RoadKind::Random, "side"),
        (RoadKind::Measured, "road_start"),
    ] {
        let mut spec = RoadSpec::new(kind);
        let before = spec.clone();
        let e = set(&mut spec, name, "1").unwrap_err();
        assert_eq!(e.field, name);
        assert_eq!(spec, before);
        assert_eq!(get(&spec, name), None);
    }
}

#[test]
fn build_validates_fields_set_directly() {
    let mut spec = RoadSpec::new(RoadKind::Paper1);
    spec.bump2_width = f64::NAN;
    assert_eq!(spec.build().unwrap_err().field, "bump2_width");
    let mut spec = RoadSpec::new(RoadKind::Sine);
    spec.wavelength = -1.0;
    assert_eq!(spec.build().unwrap_err().field, "wavelength");
    let mut spec = RoadSpec::new(RoadKind::Bump);
    spec.road_start = f64::INFINITY;
    assert_eq!(spec.build().unwrap_err().field, "road_start");
    // a setting the kind does not use does not block it
    let mut spec = RoadSpec::new(RoadKind::Bump);
    spec.wavelength = f64::NAN;
    assert!(spec.build().is_ok());
}
