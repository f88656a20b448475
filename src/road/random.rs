//! ISO 8608 random road: a seeded random-phase profile sampled on a fine grid by an inverse FFT,
//! whose one-sided PSD is the class's displacement PSD G_d(n) = G_d(n0)·(n/n0)^(−2) on the band
//! [`ISO_N_MIN`, `ISO_N_MAX`], interpolated by cubic Hermite with an analytic slope.
//!
//! # How a track is made
//!
//! - Grid: M intervals of h = L/M ≤ 1/(8·[`ISO_N_MAX`]) (≈ 0.044 m, 8 samples per shortest
//!   wavelength) over the stretch's length L, so that both ends are samples. The FFT has
//!   N = 2^p ≥ M points, with N·h ≥ 2/[`ISO_N_MIN`] (≈ 182 m): the profile is one period
//!   P = N·h ≥ L of a periodic process, of which the road uses [0, L]. Spatial frequencies are
//!   n_k = k/P, equally spaced by Δn = 1/P.
//! - Spectrum: every bin k whose interval [n_k − Δn/2, n_k + Δn/2] meets the band gets the
//!   variance σ_k² = ∫ G_d dn over that interval ∩ band, i.e. G_d(n_k)·Δn/(1 − x),
//!   x = (Δn/2n_k)² (under 7 % in the lowest bins of the shortest period, 0.02 % at n0), and
//!   exactly the band integral in total: a cosine a_k cos(2πn_k x + φ_k)
//!   with a_k = √(2σ_k²) (a deterministic amplitude, so the periodogram over the period is
//!   G_d(n_k) in every bin) and a phase φ_k = 2π·u, u uniform from the seeded xoshiro256**.
//! - One complex inverse FFT gives the height p and the slope p′ at every sample together: the
//!   spectrum Z_k = c_k(1 − ω_k)/2, Z_(N−k) = c̄_k(1 + ω_k)/2 (c_k = a_k e^(iφ_k),
//!   ω_k = 2πn_k) transforms to p_j + i·p′_j.
//! - The fade-in/out window w (half-cosine tapers over T = min(5 m, L/4) at each end) is applied
//!   to the samples: r_j = w_j p_j, r′_j = w′_j p_j + w_j p′_j. Between samples, [`RandomProfile::eval`]
//!   evaluates the cubic Hermite interpolant of (r_j, r′_j) and its exact derivative, so the
//!   slope is the derivative of the height (C¹, second derivative piecewise linear). Its error
//!   is below 10⁻³ of each component's amplitude (h⁴ ω⁴/384 at ω = 2π·[`ISO_N_MAX`]).
//!
//! # Identical on every platform
//!
//! std's `sin`/`cos` call the system libm natively and a Rust port in wasm32; they need not
//! agree to the last bit. Here the only transcendental functions are `libm::sincos` (the
//! `libm` crate: pure Rust, the same code on every target), for the FFT's twiddle factors
//! ([`super::fft`]), the phases and the taper; everything else — the spectrum, the FFT's
//! butterflies, the window products, the Hermite evaluation — is IEEE + − × ÷ and √, which
//! are correctly rounded and never contracted into FMAs by Rust. So one seed gives a
//! bit-identical road natively and in wasm32 (`tests/road.rs` pins a few samples' bits).
//!
//! # Cost
//!
//! Building is one twiddle table plus one N-point FFT per independent track. Measured natively
//! with criterion (release, on a shared and loaded 2-core machine): 0.65 ms for the default
//! 100 m road (N = 8192, two tracks; 0.26 ms coherent), 3.9 ms for 1 km, 190 ms for 20 km.
//! Sampling costs one cubic Hermite evaluation, ~30 ns a call. Memory: 16 bytes per sample,
//! M + 1 samples per track (36 kB for 100 m; 7 MB at [`ISO_MAX_LENGTH`], plus transient
//! 8 MB FFT buffer and 4 MB twiddle table while building).

use super::fft::{Complex, Fft};
use std::f64::consts::PI;
use std::fmt;

/// Reference spatial frequency n0 of ISO 8608 (cycles/m).
pub const ISO_N0: f64 = 0.1;
/// Lowest spatial frequency of the generated band (cycles/m), a wavelength of about 91 m.
pub const ISO_N_MIN: f64 = 0.011;
/// Highest spatial frequency of the generated band (cycles/m), a wavelength of about 0.35 m.
pub const ISO_N_MAX: f64 = 2.83;
/// Shortest random stretch accepted (m): below it the road is shorter than ~3 of its shortest
/// wavelengths and its fades (L/4 each) are shorter than that wavelength.
pub const ISO_MIN_LENGTH: f64 = 1.0;
/// Longest random stretch accepted (m): the sampled profile costs 16 bytes per 0.044 m per
/// track (7 MB per track at this length).
pub const ISO_MAX_LENGTH: f64 = 20_000.0;
/// Largest sample spacing (m): 8 samples per shortest wavelength 1/[`ISO_N_MAX`].
const MAX_SPACING: f64 = 1.0 / (8.0 * ISO_N_MAX);
/// Shortest period of the generated process (m): two of the longest wavelengths 1/[`ISO_N_MIN`],
/// so that the bottom of the band is resolved however short the road.
const MIN_PERIOD: f64 = 2.0 / ISO_N_MIN;
/// Longest fade-in / fade-out at each end of the random stretch (m).
const TAPER_MAX: f64 = 5.0;

/// SplitMix64, used to seed [`Xoshiro256`].
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// xoshiro256** (Blackman & Vigna): integer-only, so identical on every target.
#[derive(Clone, Debug)]
pub(crate) struct Xoshiro256 {
    s: [u64; 4],
}

impl Xoshiro256 {
    /// Seeds the generator through SplitMix64 (any seed, including 0, is fine).
    pub(crate) fn new(seed: u64) -> Self {
        let mut sm = seed;
        let s = [
            splitmix64(&mut sm),
            splitmix64(&mut sm),
            splitmix64(&mut sm),
            splitmix64(&mut sm),
        ];
        Self { s }
    }

    pub(crate) fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// Uniform in [0, 1), 53 random bits.
    pub(crate) fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// The sampling grid and FFT plan of a random stretch of one length (shared by its tracks).
#[derive(Clone, Debug)]
pub(crate) struct Grid {
    /// Length L of the stretch (m).
    length: f64,
    /// Number M of sample intervals over L.
    intervals: usize,
    /// Sample spacing h = L/M (m).
    spacing: f64,
    /// The N-point transform, N = 2^p ≥ M, N·h ≥ [`MIN_PERIOD`].
    fft: Fft,
}

impl Grid {
    /// The grid for a stretch of `length` m, [`ISO_MIN_LENGTH`] ≤ length ≤ [`ISO_MAX_LENGTH`]
    /// (checked by the road's validation).
    pub(crate) fn new(length: f64) -> Self {
        debug_assert!((ISO_MIN_LENGTH..=ISO_MAX_LENGTH).contains(&length));
        let intervals = ((length / MAX_SPACING).ceil() as usize).max(1);
        let spacing = length / intervals as f64;
        let points = intervals.max((MIN_PERIOD / spacing).ceil() as usize);
        Self {
            length,
            intervals,
            spacing,
            fft: Fft::new(points.next_power_of_two()),
        }
    }

    /// Period P = N·h (m) of the generated process; the bins are spaced by 1/P.
    pub(crate) fn period(&self) -> f64 {
        self.fft.len() as f64 * self.spacing
    }

    /// The spectrum Z (module docs) of one track: each band bin's cosine with its seeded phase,
    /// arranged so that the inverse FFT gives height + i·slope.
    fn spectrum(&self, rng: &mut Xoshiro256, gd_n0: f64) -> Vec<Complex> {
        let n = self.fft.len();
        let period = self.period();
        let dn = 1.0 / period;
        let mut z = vec![Complex::default(); n];
        let k_lo = ((ISO_N_MIN * period + 0.5).floor() as usize).max(1);
        let k_hi = (ISO_N_MAX * period + 0.5).floor() as usize;
        debug_assert!(k_hi < n / 2, "band above the grid's Nyquist frequency");
        for k in k_lo..=k_hi {
            let kf = k as f64;
            let a = ISO_N_MIN.max((kf - 0.5) * dn);
            let b = ISO_N_MAX.min((kf + 0.5) * dn);
            let variance = if b > a {
                band_variance(gd_n0, a, b)
            } else {
                0.0
            };
            let amplitude = (2.0 * variance).sqrt();
            let (s, c) = libm::sincos(2.0 * PI * rng.next_f64());
            let (cr, ci) = (0.5 * amplitude * c, 0.5 * amplitude * s);
            let omega = 2.0 * PI * kf * dn;
            z[k] = Complex::new((1.0 - omega) * cr, (1.0 - omega) * ci);
            z[n - k] = Complex::new((1.0 + omega) * cr, -(1.0 + omega) * ci);
        }
        z
    }
}

/// One random track on start ≤ x ≤ start + L: heights and slopes at the grid's samples, faded
/// in and out, evaluated between them by cubic Hermite interpolation (module docs).
#[derive(Clone, PartialEq)]
pub(crate) struct RandomProfile {
    pub(crate) start: f64,
    pub(crate) length: f64,
    /// Sample spacing h (m) and its inverse (1/m).
    spacing: f64,
    inv_spacing: f64,
    /// Fade length T (m) at each end.
    taper: f64,
    /// (height r_j (m), slope r′_j (m/m)) at x = start + j·h, j = 0..=M.
    samples: Vec<[f64; 2]>,
}

impl fmt::Debug for RandomProfile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("RandomProfile")
            .field("start", &self.start)
            .field("length", &self.length)
            .field("spacing", &self.spacing)
            .field("taper", &self.taper)
            .field("samples", &self.samples.len())
            .finish()
    }
}

impl RandomProfile {
    /// Draws one track of class degree of roughness `gd_n0` (m³) on `grid`, starting at
    /// `start` (m): one phase per band bin from `rng`, in increasing frequency.
    pub(crate) fn generate(grid: &Grid, rng: &mut Xoshiro256, gd_n0: f64, start: f64) -> Self {
        let mut z = grid.spectrum(rng, gd_n0);
        grid.fft.transform(&mut z, true);
        let (m, h, length) = (grid.intervals, grid.spacing, grid.length);
        let taper = TAPER_MAX.min(length / 4.0);
        let n = z.len();
        let samples = (0..=m)
            .map(|j| {
                let p = z[j % n];
                let (w, dw) = window(j as f64 * h, (m - j) as f64 * h, taper);
                [w * p.re, dw * p.re + w * p.im]
            })
            .collect();
        Self {
            start,
            length,
            spacing: h,
            inv_spacing: 1.0 / h,
            taper,
            samples,
        }
    }

    /// Height (m) and slope (m/m) at x (m), zero outside the stretch: the cubic Hermite
    /// interpolant of the samples and its derivative.
    #[inline]
    pub(crate) fn eval(&self, x: f64) -> (f64, f64) {
        let u = x - self.start;
        if !(0.0..=self.length).contains(&u) {
            return (0.0, 0.0);
        }
        let t = u * self.inv_spacing;
        let i = (t as usize).min(self.samples.len() - 2);
        let q = t - i as f64;
        let [r0, s0] = self.samples[i];
        let [r1, s1] = self.samples[i + 1];
        let h = self.spacing;
        let p = 1.0 - q;
        let height = (1.0 + 2.0 * q) * p * p * r0
            + q * q * (3.0 - 2.0 * q) * r1
            + h * q * (p * p * s0 - q * p * s1);
        let slope = 6.0 * q * p * (r1 - r0) * self.inv_spacing
            + p * (1.0 - 3.0 * q) * s0
            + q * (3.0 * q - 2.0) * s1;
        (height, slope)
    }

    /// The shortest wavelength in the profile (m): 1/[`ISO_N_MAX`].
    pub(crate) fn shortest_wavelength(&self) -> f64 {
        1.0 / ISO_N_MAX
    }
}

/// Fade window w and dw/du (1/m) at u (m) from the start and v (m) from the end of a stretch
/// with fades of length t (m): ½(1 − cos(π·u/t)) in the first t, mirrored in the last.
fn window(u: f64, v: f64, t: f64) -> (f64, f64) {
    let ramp = |d: f64| {
        let (s, c) = libm::sincos(PI * d / t);
        (0.5 * (1.0 - c), 0.5 * PI / t * s)
    };
    if u < t {
        ramp(u)
    } else if v < t {
        let (w, dw) = ramp(v);
        (w, -dw)
    } else {
        (1.0, 0.0)
    }
}

/// ∫ₐᵇ G_d(n0)(n/n0)^(−2) dn (m²).
pub(crate) fn band_variance(gd_n0: f64, a: f64, b: f64) -> f64 {
    gd_n0 * ISO_N0 * ISO_N0 * (1.0 / a - 1.0 / b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xoshiro_matches_the_published_reference_vectors() {
        // xoshiro256** from the state {1, 2, 3, 4}: the first ten outputs of Blackman and
        // Vigna's reference implementation (prng.di.unimi.it/xoshiro256starstar.c; the vector
        // the rand_xoshiro crate tests against).
        let mut x = Xoshiro256 { s: [1, 2, 3, 4] };
        let expected: [u64; 10] = [
            11520,
            0,
            1509978240,
            1215971899390074240,
            1216172134540287360,
            607988272756665600,
            16172922978634559625,
            8476171486693032832,
            10595114339597558777,
            2904607092377533576,
        ];
        for want in expected {
            assert_eq!(x.next_u64(), want);
        }
        // SplitMix64 (Vigna's splitmix64.c), the seeding: the published first five outputs
        // from the seed 1234567, and the first three from 0.
        let mut sm = 1234567u64;
        for want in [
            6457827717110365317u64,
            3203168211198807973,
            9817491932198370423,
            4593380528125082431,
            16408922859458223821,
        ] {
            assert_eq!(splitmix64(&mut sm), want);
        }
        let mut sm = 0u64;
        for want in [
            0xE220_A839_7B1D_CDAFu64,
            0x6E78_9E6A_A1B9_65F4,
            0x06C4_5D18_8009_454F,
        ] {
            assert_eq!(splitmix64(&mut sm), want);
        }
        // Seeding: the state is SplitMix64's first four outputs from the seed.
        let mut sm = 1234567u64;
        let seeded = Xoshiro256::new(1234567);
        assert_eq!(seeded.s, [0; 4].map(|_| splitmix64(&mut sm)));
        assert_eq!(seeded.s[..2], [6457827717110365317, 3203168211198807973]);
    }

    #[test]
    fn xoshiro_reference_and_range() {
        // reference: SplitMix64 from state 0 gives 0xE220A8397B1DCDAF first
        let mut s = 0u64;
        assert_eq!(splitmix64(&mut s), 0xE220_A839_7B1D_CDAF);
        let mut a = Xoshiro256::new(7);
        let mut b = Xoshiro256::new(7);
        let mut c = Xoshiro256::new(8);
        let xs: Vec<u64> = (0..10).map(|_| a.next_u64()).collect();
        let ys: Vec<u64> = (0..10).map(|_| b.next_u64()).collect();
        let zs: Vec<u64> = (0..10).map(|_| c.next_u64()).collect();
        assert_eq!(xs, ys);
        assert_ne!(xs, zs);
        let mut r = Xoshiro256::new(1);
        let mean = (0..100_000).map(|_| r.next_f64()).inspect(|u| {
            assert!((0.0..1.0).contains(u));
        });
        let m: f64 = mean.sum::<f64>() / 100_000.0;
        assert!((m - 0.5).abs() < 0.01, "mean {m}");
    }

    #[test]
    fn grid_spacing_period_and_band() {
        for length in [
            ISO_MIN_LENGTH,
            1.5,
            60.0,
            100.0,
            181.0,
            1000.0,
            4000.0,
            ISO_MAX_LENGTH,
        ] {
            let g = Grid::new(length);
            assert!(
                g.spacing <= MAX_SPACING && g.spacing > 0.5 * MAX_SPACING,
                "{length}"
            );
            assert!((g.spacing * g.intervals as f64 / length - 1.0).abs() < 1e-15);
            let n = g.fft.len();
            assert!(n.is_power_of_two() && n >= g.intervals);
            assert!(g.period() >= MIN_PERIOD && g.period() >= length);
            // not needlessly large: half the points would miss one of the two bounds
            assert!(n / 2 < g.intervals || (n / 2) as f64 * g.spacing < MIN_PERIOD);
            // the band lies well below the grid's Nyquist frequency 1/(2h)
            assert!(ISO_N_MAX * g.period() <= (n / 8) as f64 * (1.0 + 1e-12));
        }
        // the default 100 m road: N = 8192
        assert_eq!(Grid::new(100.0).fft.len(), 8192);
    }

    #[test]
    fn bin_variances_sum_to_band_integral() {
        let g = Grid::new(100.0);
        let mut rng = Xoshiro256::new(3);
        let z = g.spectrum(&mut rng, 16e-6);
        let n = z.len();
        let dn = 1.0 / g.period();
        // height part of bin k: (Z_k + conj Z_(N−k))/2 = c_k/2 for the height cosine a_k
        let mut total = 0.0;
        let mut interior = 0;
        for k in 1..n / 2 {
            let (zk, zm) = (z[k], z[n - k]);
            let c = Complex::new(zk.re + zm.re, zk.im - zm.im);
            let a2 = c.re * c.re + c.im * c.im; // a_k²
            total += 0.5 * a2;
            let nk = k as f64 * dn;
            if a2 > 0.0 {
                assert!(
                    (ISO_N_MIN - dn / 2.0..=ISO_N_MAX + dn / 2.0).contains(&nk),
                    "bin {k}"
                );
            }
            // interior bins: one-sided PSD a_k²/2/Δn = G_d(n_k)/(1 − x), x = (Δn/2n_k)²
            if nk - dn / 2.0 > ISO_N_MIN && nk + dn / 2.0 < ISO_N_MAX {
                let gd = 16e-6 * (ISO_N0 / nk).powi(2);
                let x = (dn / (2.0 * nk)).powi(2);
                let rel = 0.5 * a2 / dn / gd - 1.0;
                assert!((rel - x / (1.0 - x)).abs() < 1e-12, "bin {k}: {rel}");
                interior += 1;
            }
        }
        assert!(interior > 1000, "{interior} interior bins");
        let exact = band_variance(16e-6, ISO_N_MIN, ISO_N_MAX);
        assert!((total / exact - 1.0).abs() < 1e-12, "{total} vs {exact}");
    }

    #[test]
    fn window_is_smooth_and_fades() {
        let t = 3.0;
        assert_eq!(window(0.0, 12.0, t), (0.0, 0.0));
        assert_eq!(window(12.0, 0.0, t), (0.0, -0.0));
        assert_eq!(window(6.0, 6.0, t), (1.0, 0.0));
        assert!((window(1.5, 10.5, t).0 - 0.5).abs() < 1e-15);
        for u in [0.3, 1.7, 2.9, 9.5, 11.2] {
            let d = 1e-6;
            let num =
                (window(u + d, 12.0 - u - d, t).0 - window(u - d, 12.0 - u + d, t).0) / (2.0 * d);
            assert!((num - window(u, 12.0 - u, t).1).abs() < 1e-6);
        }
        // the generated track starts and ends at exactly zero height and slope
        let g = Grid::new(12.0);
        let p = RandomProfile::generate(&g, &mut Xoshiro256::new(3), 256e-6, 10.0);
        assert_eq!(p.taper, 3.0);
        assert_eq!(p.eval(10.0), (0.0, 0.0));
        assert_eq!(p.samples[0], [0.0, 0.0]);
        assert_eq!(p.samples.last().unwrap()[0], 0.0);
        assert!(p.eval(22.0).0.abs() < 1e-15);
        assert_eq!(p.eval(9.99), (0.0, 0.0));
        assert_eq!(p.eval(22.01), (0.0, 0.0));
    }

    #[test]
    fn hermite_reproduces_samples_and_cubics() {
        // at the samples the interpolant returns the stored height and slope
        let g = Grid::new(30.0);
        let p = RandomProfile::generate(&g, &mut Xoshiro256::new(5), 1024e-6, 2.0);
        for j in [0, 1, 7, 100, 339, p.samples.len() - 1] {
            let (h, s) = p.eval(2.0 + j as f64 * p.spacing);
            assert!((h - p.samples[j][0]).abs() < 1e-15, "j = {j}");
            assert!((s - p.samples[j][1]).abs() < 1e-12, "j = {j}");
        }
        // a cubic sampled with its exact slope is reproduced exactly (up to rounding)
        let f = |x: f64| {
            (
                0.3 * x * x * x - 0.5 * x * x + 0.2 * x - 0.1,
                0.9 * x * x - x + 0.2,
            )
        };
        let cubic = RandomProfile {
            start: 0.0,
            length: 2.0,
            spacing: 0.5,
            inv_spacing: 2.0,
            taper: 0.5,
            samples: (0..=4)
                .map(|j| {
                    let (h, s) = f(0.5 * j as f64);
                    [h, s]
                })
                .collect(),
        };
        for i in 0..=200 {
            let x = i as f64 * 0.01;
            let (h, s) = cubic.eval(x);
            assert!(
                (h - f(x).0).abs() < 1e-14 && (s - f(x).1).abs() < 1e-13,
                "x = {x}"
            );
        }
    }
}
