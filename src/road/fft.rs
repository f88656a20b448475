//! A small in-place radix-2 complex FFT whose results are bit-identical on every target.
//!
//! The twiddle factors e^(−2πik/N) come from the `libm` crate (pure Rust, the same code natively
//! and in wasm32; std's `sin`/`cos` call the platform's libm natively and a port of it in wasm32,
//! which need not agree to the last bit). Only k ≤ N/8 is evaluated; the other octants follow by
//! exact swaps and sign changes. Everything else is IEEE basic arithmetic (+ − ×), which Rust
//! never contracts or reorders, so one input gives the same bits everywhere.

/// A complex number (re, im).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Complex {
    pub(crate) re: f64,
    pub(crate) im: f64,
}

impl Complex {
    pub(crate) const fn new(re: f64, im: f64) -> Self {
        Self { re, im }
    }

    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}

/// (cos, sin) of 2πk/N for k in [0, N/2), N a power of two: `libm` on the first octant
/// (8k ≤ N), the rest by exact symmetries (so the quarter point is exactly (0, 1)).
fn cos_sin(k: usize, n: usize) -> (f64, f64) {
    let angle = |j: usize| 2.0 * std::f64::consts::PI * j as f64 / n as f64;
    if 8 * k <= n {
        let (s, c) = libm::sincos(angle(k));
        (c, s)
    } else if 4 * k <= n {
        // 2πk/N = π/2 − α with α = 2π(N/4 − k)/N in the first octant
        let (s, c) = libm::sincos(angle(n / 4 - k));
        (s, c)
    } else {
        // 2πk/N = π − α with α = 2π(N/2 − k)/N in (0, π/2)
        let (c, s) = cos_sin(n / 2 - k, n);
        (-c, s)
    }
}

/// The twiddle table of one transform size N (a power of two).
#[derive(Clone, Debug)]
pub(crate) struct Fft {
    n: usize,
    /// e^(−2πik/N) for k in 0..N/2.
    twiddles: Vec<Complex>,
}

impl Fft {
    /// Plans a transform of `n` points; `n` must be a power of two (1 included).
    pub(crate) fn new(n: usize) -> Self {
        assert!(n.is_power_of_two(), "FFT size {n} is not a power of two");
        let twiddles = (0..n / 2)
            .map(|k| {
                let (c, s) = cos_sin(k, n);
                Complex::new(c, -s)
            })
            .collect();
        Self { n, twiddles }
    }

    /// The transform size N.
    pub(crate) fn len(&self) -> usize {
        self.n
    }

    /// In place: X_k = Σ_j x_j e^(∓2πijk/N) (− forward, + `inverse`), unnormalised.
    pub(crate) fn transform(&self, data: &mut [Complex], inverse: bool) {
        let n = self.n;
        assert_eq!(data.len(), n, "FFT buffer length");
        if n < 2 {
            return;
        }
        // bit-reversal permutation
        let bits = n.trailing_zeros();
        for i in 0..n {
            let j = i.reverse_bits() >> (usize::BITS - bits);
            if j > i {
                data.swap(i, j);
            }
        }
        let mut len = 2;
        while len <= n {
            let half = len / 2;
            let stride = n / len;
            for block in data.chunks_exact_mut(len) {
                let (lo, hi) = block.split_at_mut(half);
                let ws = self.twiddles.iter().step_by(stride);
                for ((a, b), w) in lo.iter_mut().zip(hi.iter_mut()).zip(ws) {
                    let w = if inverse {
                        Complex::new(w.re, -w.im)
                    } else {
                        *w
                    };
                    let t = b.mul(w);
                    *b = Complex::new(a.re - t.re, a.im - t.im);
                    *a = Complex::new(a.re + t.re, a.im + t.im);
                }
            }
            len *= 2;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The direct O(N²) DFT, with std's trigonometry (an independent reference).
    fn direct(x: &[Complex], inverse: bool) -> Vec<Complex> {
        let n = x.len();
        let sign = if inverse { 1.0 } else { -1.0 };
        (0..n)
            .map(|k| {
                x.iter()
                    .enumerate()
                    .fold(Complex::default(), |acc, (j, v)| {
                        let phi =
                            sign * 2.0 * std::f64::consts::PI * ((j * k) % n) as f64 / n as f64;
                        let (s, c) = phi.sin_cos();
                        Complex::new(acc.re + v.re * c - v.im * s, acc.im + v.re * s + v.im * c)
                    })
            })
            .collect()
    }

    fn signal(n: usize, seed: u64) -> Vec<Complex> {
        let mut rng = super::super::random::Xoshiro256::new(seed);
        (0..n)
            .map(|_| Complex::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5))
            .collect()
    }

    #[test]
    fn matches_direct_dft() {
        for (n, seed) in [
            (1, 1),
            (2, 2),
            (4, 3),
            (8, 4),
            (16, 5),
            (64, 6),
            (512, 7),
            (1024, 8),
        ] {
            let x = signal(n, seed);
            for inverse in [false, true] {
                let want = direct(&x, inverse);
                let mut got = x.clone();
                Fft::new(n).transform(&mut got, inverse);
                let scale = (n as f64).sqrt();
                for (k, (g, w)) in got.iter().zip(&want).enumerate() {
                    let err = (g.re - w.re).hypot(g.im - w.im);
                    assert!(
                        err < 1e-13 * scale * (n as f64).log2().max(1.0),
                        "N = {n}, k = {k}: {err}"
                    );
                }
            }
        }
    }

    #[test]
    fn twiddles_are_accurate_and_round_trip() {
        let n = 4096;
        let f = Fft::new(n);
        assert_eq!(f.len(), n);
        for (k, w) in f.twiddles.iter().enumerate() {
            let phi = -2.0 * std::f64::consts::PI * k as f64 / n as f64;
            assert!(
                (w.re - phi.cos()).abs() < 4e-16 && (w.im - phi.sin()).abs() < 4e-16,
                "k = {k}"
            );
        }
        // the exact quarter points
        assert_eq!(f.twiddles[0], Complex::new(1.0, -0.0));
        assert_eq!(f.twiddles[n / 4], Complex::new(0.0, -1.0));
        // forward then inverse gives N·x back
        let x = signal(n, 11);
        let mut y = x.clone();
        f.transform(&mut y, false);
        f.transform(&mut y, true);
        for (a, b) in x.iter().zip(&y) {
            assert!(
                (b.re / n as f64 - a.re).abs() < 1e-14 && (b.im / n as f64 - a.im).abs() < 1e-14
            );
        }
    }
}
