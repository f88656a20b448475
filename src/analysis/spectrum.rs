//! Welch auto- and cross-spectra of two records on one uniform grid: Hann-windowed segments
//! of N = 2^p samples overlapping by 50 %, each segment's mean removed, one-sided densities
//! averaged over the segments.
//!
//! With X_k, Y_k the segments' DFTs, w the window and fs = 1/h:
//! G_xx(f_k) = (2/(fs·Σw²))·⟨|X_k|²⟩, G_xy = (2/(fs·Σw²))·⟨X̄_k·Y_k⟩ (the factor 2 not at DC
//! and Nyquist), so that Σ G_xx·Δf is the mean square. H1 = G_xy/G_xx (x the input),
//! coherence γ² = |G_xy|²/(G_xx·G_yy). The FFT is the random road's ([`crate::road`]).

use crate::error::InputError;
use crate::msg;
use crate::road::fft::{Complex, Fft};

/// Auto- and cross-spectral densities of x (input) and y (output).
#[derive(Debug, Clone, PartialEq)]
pub struct CrossSpectra {
    /// Frequencies f_k = k·fs/N, k = 0 … N/2 (Hz).
    pub f: Vec<f64>,
    /// G_xx (unit²/Hz).
    pub gxx: Vec<f64>,
    /// G_yy (unit²/Hz).
    pub gyy: Vec<f64>,
    /// G_xy, real part.
    pub gxy_re: Vec<f64>,
    /// G_xy, imaginary part.
    pub gxy_im: Vec<f64>,
    /// Segments averaged n_d.
    pub averages: usize,
    /// Resolution Δf = fs/N (Hz).
    pub df: f64,
}

impl CrossSpectra {
    /// H1 = G_xy/G_xx at bin k, as (re, im); (0, 0) where G_xx is 0.
    pub fn h1(&self, k: usize) -> (f64, f64) {
        let g = self.gxx[k];
        if g > 0.0 {
            (self.gxy_re[k] / g, self.gxy_im[k] / g)
        } else {
            (0.0, 0.0)
        }
    }

    /// Coherence γ² at bin k (0 where a density is 0).
    pub fn coherence(&self, k: usize) -> f64 {
        let d = self.gxx[k] * self.gyy[k];
        if d > 0.0 {
            ((self.gxy_re[k].powi(2) + self.gxy_im[k].powi(2)) / d).min(1.0)
        } else {
            0.0
        }
    }
}

/// The Hann window of `n` points (periodic form, for spectral averaging).
pub fn hann(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let s = libm::sin(std::f64::consts::PI * i as f64 / n as f64);
            s * s
        })
        .collect()
}

/// Segments of `nfft` overlapping by half that fit in `len` samples.
pub fn segments(len: usize, nfft: usize) -> usize {
    if nfft < 2 || len < nfft {
        0
    } else {
        (len - nfft) / (nfft / 2) + 1
    }
}

/// Welch spectra of `x` and `y` (same length, step `h` s) with segments of `nfft` samples
/// (a power of two ≥ 8); refused when the lengths differ or no segment fits.
pub fn welch(x: &[f64], y: &[f64], h: f64, nfft: usize) -> Result<CrossSpectra, InputError> {
    if x.len() != y.len() {
        return Err(InputError::new(
            "spectrum",
            msg!(
                "the records have {x_len} and {y_len} samples",
                x_len = x.len(),
                y_len = y.len()
            ),
        ));
    }
    if !nfft.is_power_of_two() || nfft < 8 {
        return Err(InputError::new(
            "spectrum",
            msg!(
                "segment length {nfft} is not a power of two ≥ 8",
                nfft = nfft
            ),
        ));
    }
    let nd = segments(x.len(), nfft);
    if nd == 0 {
        return Err(InputError::new(
            "spectrum",
            msg!(
                "{x_len} samples hold no segment of {nfft}",
                x_len = x.len(),
                nfft = nfft
            ),
        ));
    }
    let w = hann(nfft);
    let u: f64 = w.iter().map(|v| v * v).sum();
    let fs = 1.0 / h;
    let fft = Fft::new(nfft);
    let half = nfft / 2;
    let mut out = CrossSpectra {
        f: (0..=half).map(|k| k as f64 * fs / nfft as f64).collect(),
        gxx: vec![0.0; half + 1],
        gyy: vec![0.0; half + 1],
        gxy_re: vec![0.0; half + 1],
        gxy_im: vec![0.0; half + 1],
        averages: nd,
        df: fs / nfft as f64,
    };
    let mut bx = vec![Complex::default(); nfft];
    let mut by = vec![Complex::default(); nfft];
    for s in 0..nd {
        let (xs, ys) = (&x[s * half..s * half + nfft], &y[s * half..s * half + nfft]);
        let (mx, my) = (
            xs.iter().sum::<f64>() / nfft as f64,
            ys.iter().sum::<f64>() / nfft as f64,
        );
        for i in 0..nfft {
            bx[i] = Complex::new((xs[i] - mx) * w[i], 0.0);
            by[i] = Complex::new((ys[i] - my) * w[i], 0.0);
        }
        fft.transform(&mut bx, false);
        fft.transform(&mut by, false);
        for k in 0..=half {
            let (a, b) = (bx[k], by[k]);
            out.gxx[k] += a.re * a.re + a.im * a.im;
            out.gyy[k] += b.re * b.re + b.im * b.im;
            // conj(a)·b
            out.gxy_re[k] += a.re * b.re + a.im * b.im;
            out.gxy_im[k] += a.re * b.im - a.im * b.re;
        }
    }
    for k in 0..=half {
        let one_sided = if k == 0 || k == half { 1.0 } else { 2.0 };
        let g = one_sided / (fs * u * nd as f64);
        out.gxx[k] *= g;
        out.gyy[k] *= g;
        out.gxy_re[k] *= g;
        out.gxy_im[k] *= g;
    }
    Ok(out)
}

/// The Welch PSD of one record (unit²/Hz) at f_k = k·fs/N, k = 0 … N/2.
pub fn psd(x: &[f64], h: f64, nfft: usize) -> Result<(Vec<f64>, Vec<f64>), InputError> {
    let s = welch(x, x, h, nfft)?;
    Ok((s.f, s.gxx))
}
