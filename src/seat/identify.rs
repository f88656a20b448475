//! The seat identified from a floor record and a seat record of the same ride (MODEL.md):
//! H1 = G_fs/G_ff and coherence γ² by Welch ([`crate::analysis::spectrum`]), and the
//! coherence-weighted fit of the 1-DOF base-excitation transmissibility
//! T(f) = (1 + 2jζf/f_n)/(1 − (f/f_n)² + 2jζf/f_n) to complex H1.
//!
//! - Alignment: as for SEAT ([`crate::analysis::record::seat::common_span`]): by timestamps,
//!   else by the starts; the common span only. The floor is put on the seat record's grid
//!   instants by the record pipeline's 8-point Lagrange resampler (two phones' "100 Hz"
//!   differ), both means removed.
//! - Welch: Hann, 50 % overlap, segments of 2^p samples for a resolution near
//!   [`TARGET_RESOLUTION_HZ`], halved (down to [`COARSEST_RESOLUTION_HZ`]) until at least
//!   [`MIN_AVERAGES`] segments fit; fewer is refused as too short.
//! - Fit: over the bins of [`FIT_LOW_HZ`] … min(20 Hz, 0.4·fs) whose γ² ≥ [`MIN_COHERENCE`]
//!   (at least [`MIN_FIT_BINS`] of them, else refused as too little coherence), minimising
//!   Σ w²·|T(f) − H1(f)|² with w = √(γ²/(1 − γ²)) (γ² capped at 0.999): a log-spaced grid
//!   over f_n ∈ [0.2 Hz, the band's top] × ζ ∈ [0.01, 3], then a pattern search on
//!   (ln f_n, ln ζ) from the best node to a relative step of 10⁻⁷.
//! - k_seat = m_seat·(2πf_n)², c_seat = 2ζ·m_seat·2πf_n. Random error of |H1| per bin:
//!   ε = √(1 − γ²)/(|γ|·√(2·n_d)).

use serde::Serialize;

use crate::analysis::record::prepared::{Prepared, mean};
use crate::analysis::record::resample::to_uniform;
use crate::analysis::record::seat::common_span;
use crate::analysis::spectrum::{CrossSpectra, segments, welch};
use crate::error::InputError;
use crate::msg;

/// The resolution aimed at (Hz).
pub const TARGET_RESOLUTION_HZ: f64 = 0.1;
/// The coarsest resolution accepted (Hz).
pub const COARSEST_RESOLUTION_HZ: f64 = 0.4;
/// Fewest Welch segments (averages n_d).
pub const MIN_AVERAGES: usize = 8;
/// Lowest frequency of the fit band (Hz).
pub const FIT_LOW_HZ: f64 = 0.5;
/// Highest frequency of the fit band (Hz), below 0.4·fs.
pub const FIT_HIGH_HZ: f64 = 20.0;
/// Coherence a bin needs to enter the fit.
pub const MIN_COHERENCE: f64 = 0.5;
/// Fewest bins the fit needs.
pub const MIN_FIT_BINS: usize = 10;

/// H1, coherence and the fit over frequency, for a plot (the fit band's bins).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransferSpectrum {
    /// Frequency (Hz).
    pub f_hz: Vec<f64>,
    /// |H1|.
    pub h1_abs: Vec<f64>,
    /// Phase of H1 (degrees).
    pub h1_phase_deg: Vec<f64>,
    /// |H1|·(1 − ε), the random-error band's lower edge.
    pub h1_low: Vec<f64>,
    /// |H1|·(1 + ε), its upper edge.
    pub h1_high: Vec<f64>,
    /// Coherence γ².
    pub coherence: Vec<f64>,
    /// |T| of the fitted seat.
    pub fitted_abs: Vec<f64>,
}

/// The identified seat.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Identified {
    /// Natural frequency f_n (Hz).
    pub f_n_hz: f64,
    /// Damping ratio ζ.
    pub zeta: f64,
    /// m_seat·(2πf_n)² (N/m).
    pub k_seat: f64,
    /// 2ζ·m_seat·2πf_n (N·s/m).
    pub c_seat: f64,
    /// The m_seat used (kg).
    pub m_seat: f64,
    /// Mean γ² over the fit band.
    pub coherence_mean: f64,
    /// Bins fitted (γ² ≥ [`MIN_COHERENCE`]).
    pub bins_fitted: usize,
    /// Welch averages n_d.
    pub averages: usize,
    /// Resolution Δf (Hz).
    pub resolution_hz: f64,
    /// The fit band (Hz).
    pub band_hz: (f64, f64),
    /// The span analysed (s).
    pub duration_s: f64,
    /// The SEAT (%) the fitted seat predicts on the measured floor (set by the report).
    pub seat_percent: f64,
    /// H1, coherence and the fit over frequency.
    pub spectrum: TransferSpectrum,
}

/// The 1-DOF base-excitation transmissibility at `f` for (f_n, ζ), as (re, im).
pub fn transmissibility(f: f64, f_n: f64, zeta: f64) -> (f64, f64) {
    let r = f / f_n;
    let (nr, ni) = (1.0, 2.0 * zeta * r);
    let (dr, di) = (1.0 - r * r, 2.0 * zeta * r);
    let d = dr * dr + di * di;
    ((nr * dr + ni * di) / d, (ni * dr - nr * di) / d)
}

/// The aligned pair on the seat record's grid over the common span: (floor, seat, h, span s).
pub fn aligned_pair(
    seat: &Prepared,
    seat_ch: usize,
    floor: &Prepared,
    floor_ch: usize,
) -> Result<(Vec<f64>, Vec<f64>, f64), InputError> {
    let span = common_span(seat, floor)?;
    let h = seat.h;
    let g = &seat.grid[seat_ch];
    let k0 = ((span.lo / h) - 1e-9).ceil().max(0.0) as usize;
    let k1 = (((span.hi / h) + 1e-9).floor() as usize).min(g.len() - 1);
    let s: Vec<f64> = g[k0.min(k1)..=k1].to_vec();
    // floor samples on the seat's clock, relative to the first seat instant kept
    let tau0 = k0 as f64 * h - span.shift;
    let fg = &floor.grid[floor_ch];
    let j0 = ((tau0 / floor.h).floor().max(0.0) as usize).min(fg.len() - 1);
    let t: Vec<f64> = (j0..fg.len()).map(|j| j as f64 * floor.h - tau0).collect();
    let f = if t.len() >= 2 {
        to_uniform(&t, &[&fg[j0..]], h).remove(0)
    } else {
        vec![fg[j0]]
    };
    let n = s.len().min(f.len());
    let (mut f, mut s) = (f[..n].to_vec(), s[..n].to_vec());
    let (mf, ms) = (mean(&f), mean(&s));
    f.iter_mut().for_each(|v| *v -= mf);
    s.iter_mut().for_each(|v| *v -= ms);
    Ok((f, s, h))
}

/// Identifies the seat from the aligned pair; `m_seat` (kg) turns f_n, ζ into k, c;
/// refusals name `field` (the seat file).
pub fn identify(
    floor: &[f64],
    seat: &[f64],
    h: f64,
    m_seat: f64,
    field: &str,
) -> Result<Identified, InputError> {
    let fs = 1.0 / h;
    let duration = floor.len().saturating_sub(1) as f64 * h;
    let mut nfft = ((fs / TARGET_RESOLUTION_HZ).ceil() as usize)
        .next_power_of_two()
        .max(8);
    while segments(floor.len(), nfft) < MIN_AVERAGES
        && fs / (nfft as f64 / 2.0) <= COARSEST_RESOLUTION_HZ * 1.0001
    {
        nfft /= 2;
    }
    let nd = segments(floor.len(), nfft);
    if nd < MIN_AVERAGES {
        let need = (MIN_AVERAGES + 1) as f64 * (nfft / 2) as f64 * h;
        return Err(InputError::new(
            field,
            msg!(
                "too short to identify the seat: {duration} s in common give {nd} Welch \
                 averages at {df_hz} Hz resolution; needs at least {MIN_AVERAGES} (about \
                 {need} s)",
                duration = format!("{:.1}", duration),
                nd = nd,
                df_hz = format!("{:.2}", fs / nfft as f64),
                MIN_AVERAGES = MIN_AVERAGES,
                need = format!("{:.0}", need)
            ),
        ));
    }
    let sp = welch(floor, seat, h, nfft)?;
    let hi = FIT_HIGH_HZ.min(0.4 * fs);
    let band: Vec<usize> = (0..sp.f.len())
        .filter(|&k| sp.f[k] >= FIT_LOW_HZ && sp.f[k] <= hi)
        .collect();
    let coh: Vec<f64> = band.iter().map(|&k| sp.coherence(k)).collect();
    let coherence_mean = coh.iter().sum::<f64>() / coh.len().max(1) as f64;
    let fit: Vec<(f64, (f64, f64), f64)> = band
        .iter()
        .zip(&coh)
        .filter(|(_, g)| **g >= MIN_COHERENCE)
        .map(|(&k, &g)| {
            let g = g.min(0.999);
            (sp.f[k], sp.h1(k), g / (1.0 - g))
        })
        .collect();
    if fit.len() < MIN_FIT_BINS {
        return Err(InputError::new(
            field,
            msg!(
                "too little coherence between the floor and seat records to identify the \
                 seat: {fit_len} of {band_len} bins from {FIT_LOW_HZ} to {hi} Hz have γ² ≥ \
                 {MIN_COHERENCE} (mean γ² {coherence_mean}; needs {MIN_FIT_BINS}): are \
                 they the same ride, and is the seat record on the seat pan above that floor?",
                fit_len = fit.len(),
                band_len = band.len(),
                FIT_LOW_HZ = FIT_LOW_HZ,
                hi = format!("{:.1}", hi),
                MIN_COHERENCE = MIN_COHERENCE,
                coherence_mean = format!("{:.2}", coherence_mean),
                MIN_FIT_BINS = MIN_FIT_BINS
            ),
        ));
    }
    let (f_n, zeta) = fit_seat(&fit, hi);
    let w = 2.0 * std::f64::consts::PI * f_n;
    Ok(Identified {
        f_n_hz: f_n,
        zeta,
        k_seat: m_seat * w * w,
        c_seat: 2.0 * zeta * m_seat * w,
        m_seat,
        coherence_mean,
        bins_fitted: fit.len(),
        averages: nd,
        resolution_hz: sp.df,
        band_hz: (FIT_LOW_HZ, hi),
        duration_s: duration,
        seat_percent: f64::NAN,
        spectrum: spectrum(&sp, &band, f_n, zeta),
    })
}

fn spectrum(sp: &CrossSpectra, band: &[usize], f_n: f64, zeta: f64) -> TransferSpectrum {
    let mut out = TransferSpectrum {
        f_hz: Vec::new(),
        h1_abs: Vec::new(),
        h1_phase_deg: Vec::new(),
        h1_low: Vec::new(),
        h1_high: Vec::new(),
        coherence: Vec::new(),
        fitted_abs: Vec::new(),
    };
    for &k in band {
        let (re, im) = sp.h1(k);
        let mag = re.hypot(im);
        let g = sp.coherence(k);
        let eps = if g > 0.0 {
            (1.0 - g).sqrt() / (g.sqrt() * (2.0 * sp.averages as f64).sqrt())
        } else {
            f64::INFINITY
        };
        let (tr, ti) = transmissibility(sp.f[k], f_n, zeta);
        out.f_hz.push(sp.f[k]);
        out.h1_abs.push(mag);
        out.h1_phase_deg.push(im.atan2(re).to_degrees());
        out.h1_low.push((mag * (1.0 - eps)).max(0.0));
        out.h1_high.push(mag * (1.0 + eps));
        out.coherence.push(g);
        out.fitted_abs.push(tr.hypot(ti));
    }
    out
}

/// Σ w²·|T − H1|² over the bins (f, H1, w²).
fn cost(fit: &[(f64, (f64, f64), f64)], f_n: f64, zeta: f64) -> f64 {
    fit.iter()
        .map(|&(f, (hr, hi), w2)| {
            let (tr, ti) = transmissibility(f, f_n, zeta);
            w2 * ((tr - hr).powi(2) + (ti - hi).powi(2))
        })
        .sum()
}

/// The (f_n, ζ) minimising the weighted misfit: grid, then pattern search in logs.
fn fit_seat(fit: &[(f64, (f64, f64), f64)], f_top: f64) -> (f64, f64) {
    let (nf, nz) = (120usize, 80usize);
    let (lf0, lf1) = (0.2f64.ln(), f_top.max(0.5).ln());
    let (lz0, lz1) = (0.01f64.ln(), 3.0f64.ln());
    let mut best = (f64::INFINITY, 0.0, 0.0);
    for i in 0..nf {
        let lf = lf0 + (lf1 - lf0) * i as f64 / (nf - 1) as f64;
        for j in 0..nz {
            let lz = lz0 + (lz1 - lz0) * j as f64 / (nz - 1) as f64;
            let c = cost(fit, lf.exp(), lz.exp());
            if c < best.0 {
                best = (c, lf, lz);
            }
        }
    }
    let (mut c, mut x, mut y) = best;
    let (mut sx, mut sy) = ((lf1 - lf0) / (nf - 1) as f64, (lz1 - lz0) / (nz - 1) as f64);
    let mut rounds = 0;
    while (sx > 1e-7 || sy > 1e-7) && rounds < 10_000 {
        rounds += 1;
        let mut moved = false;
        for (dx, dy) in [(sx, 0.0), (-sx, 0.0), (0.0, sy), (0.0, -sy)] {
            let t = cost(fit, (x + dx).exp(), (y + dy).exp());
            if t < c {
                (c, x, y) = (t, x + dx, y + dy);
                moved = true;
            }
        }
        if !moved {
            sx *= 0.5;
            sy *= 0.5;
        }
    }
    (x.exp(), y.exp())
}
