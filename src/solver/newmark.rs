//! The Newmark-β integrator for any linear system `M ẍ + C ẋ + K x = F(t)` of fixed size.
//!
//! Average acceleration (γ = ½, β = ¼) by default: unconditionally stable, no numerical
//! damping, second-order accurate. The effective stiffness `K_eff = K + a0·M + a1·C` is
//! factored (inverted) once per run; each step is then a few fixed-size matrix-vector
//! products, with no allocation. On an x86-64 CPU with AVX2 and FMA (found at run time) the
//! products use fused multiply-adds in four partial sums: about twice as fast (`benches/
//! engine.rs`, `newmark/8dof_step_x10000`), the same figures to round-off.

use nalgebra::{SMatrix, SVector};

use crate::error::{InputError, require_positive};
use crate::msg;

/// The state of the system at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State<const N: usize> {
    /// Displacements (m or rad).
    pub d: SVector<f64, N>,
    /// Velocities (m/s or rad/s).
    pub v: SVector<f64, N>,
    /// Accelerations (m/s² or rad/s²).
    pub a: SVector<f64, N>,
}

impl<const N: usize> State<N> {
    /// At rest at the origin (static equilibrium).
    pub fn rest() -> Self {
        Self {
            d: SVector::zeros(),
            v: SVector::zeros(),
            a: SVector::zeros(),
        }
    }
}

/// The predictors of the next step, `d̃ = d + dt v + (½ − β) dt² a` and `ṽ = v + (1 − γ) dt a`,
/// carried from one step to the next by [`Newmark::step_carried`]: each step then waits on the
/// last one's acceleration for one multiply-add only, where recomputing them from `(d, v, a)`
/// costs three in a row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Predictors<const N: usize> {
    /// d̃ (m or rad).
    dp: [f64; N],
    /// ṽ (m/s or rad/s).
    vp: [f64; N],
}

/// A configured Newmark integrator for an N-DOF system with step `dt`.
///
/// ```
/// use nalgebra::{SMatrix, SVector};
/// use ridelab::solver::newmark::{Newmark, State};
/// // A 1-DOF oscillator, m = 1 kg, k = 4π² N/m (1 Hz), released from 1 m.
/// let m = SMatrix::<f64, 1, 1>::new(1.0);
/// let c = SMatrix::<f64, 1, 1>::new(0.0);
/// let k = SMatrix::<f64, 1, 1>::new(4.0 * std::f64::consts::PI.powi(2));
/// let nm = Newmark::new(m, c, k, 1e-3).unwrap();
/// let mut s = State { d: SVector::from([1.0]), v: SVector::zeros(), a: SVector::zeros() };
/// s.a = nm.initial_acceleration(&SVector::zeros(), &s.d, &s.v).unwrap();
/// for _ in 0..1000 { nm.step(&mut s, &SVector::zeros()); }
/// assert!((s.d[0] - 1.0).abs() < 1e-4); // one full period later
/// ```
#[derive(Debug, Clone)]
pub struct Newmark<const N: usize> {
    /// Time step (s).
    pub dt: f64,
    /// γ (1): ½ for average acceleration.
    pub gamma: f64,
    /// β (1): ¼ for average acceleration.
    pub beta: f64,
    m: SMatrix<f64, N, N>,
    c: SMatrix<f64, N, N>,
    k: SMatrix<f64, N, N>,
    /// (β dt² K_eff)⁻¹ = (M + γ dt C + β dt² K)⁻¹.
    gain: SMatrix<f64, N, N>,
    /// −gain · K and −gain · C: the predictor's share of the new acceleration.
    pk: SMatrix<f64, N, N>,
    pc: SMatrix<f64, N, N>,
    /// Whether this CPU has AVX2 and FMA ([`Newmark::step_premultiplied`] then uses them).
    #[cfg(target_arch = "x86_64")]
    fma: bool,
}

/// Whether the CPU running this has AVX2 and FMA (detected once, cached by std).
#[cfg(target_arch = "x86_64")]
fn has_fma() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

impl<const N: usize> Newmark<N> {
    /// Average acceleration (γ = ½, β = ¼) with step `dt` (s).
    pub fn new(
        m: SMatrix<f64, N, N>,
        c: SMatrix<f64, N, N>,
        k: SMatrix<f64, N, N>,
        dt: f64,
    ) -> Result<Self, InputError> {
        Self::with_parameters(m, c, k, dt, 0.5, 0.25)
    }

    /// Any Newmark family member (γ, β): finite, γ ≥ 0, β > 0. Unconditional stability
    /// needs 2β ≥ γ ≥ ½; γ > ½ adds numerical damping.
    pub fn with_parameters(
        m: SMatrix<f64, N, N>,
        c: SMatrix<f64, N, N>,
        k: SMatrix<f64, N, N>,
        dt: f64,
        gamma: f64,
        beta: f64,
    ) -> Result<Self, InputError> {
        require_positive("dt", dt)?;
        require_positive("beta", beta)?;
        if !gamma.is_finite() || gamma < 0.0 {
            return Err(InputError::new(
                "gamma",
                msg!("must be a finite number ≥ 0 (got {gamma})", gamma = gamma),
            ));
        }
        // K_eff = K + a0 M + a1 C with a0 = 1/(β dt²), a1 = γ/(β dt) (MODEL.md); factored
        // once, here scaled by β dt² to M + γ dt C + β dt² K.
        let a0 = 1.0 / (beta * dt * dt);
        let a1 = gamma / (beta * dt);
        let keff = k + m * a0 + c * a1;
        let keff_inv = keff.try_inverse().ok_or_else(|| {
            InputError::new(
                "dt",
                msg!("the effective stiffness K + a0·M + a1·C is singular"),
            )
        })?;
        let gain = keff_inv * a0;
        if !gain.iter().all(|x| x.is_finite()) {
            return Err(InputError::new(
                "dt",
                msg!("the effective stiffness is not invertible"),
            ));
        }
        Ok(Self {
            dt,
            gamma,
            beta,
            m,
            c,
            k,
            gain,
            pk: -(gain * k),
            pc: -(gain * c),
            #[cfg(target_arch = "x86_64")]
            fma: has_fma(),
        })
    }

    /// The same integrator without the CPU's fused multiply-adds: the arithmetic of every
    /// other target (wasm32, CPUs without FMA), for comparisons.
    #[must_use]
    pub fn portable(self) -> Self {
        Self {
            #[cfg(target_arch = "x86_64")]
            fma: false,
            ..self
        }
    }

    /// Acceleration consistent with the equations of motion: `M a = F − C v − K d`.
    pub fn initial_acceleration(
        &self,
        f: &SVector<f64, N>,
        d: &SVector<f64, N>,
        v: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, InputError> {
        let rhs = f - self.c * v - self.k * d;
        self.m
            .try_inverse()
            .map(|minv| minv * rhs)
            .ok_or_else(|| InputError::new("mass", msg!("the mass matrix is singular")))
    }

    /// Advances `s` by one step, `f1` being the load vector at the end of the step.
    #[inline]
    pub fn step(&self, s: &mut State<N>, f1: &SVector<f64, N>) {
        self.step_premultiplied(s, &(self.gain * f1));
    }

    /// The load gain `(M + γ dt C + β dt² K)⁻¹ = (β dt² K_eff)⁻¹`, for callers that
    /// premultiply a constant load matrix once (see [`Newmark::step_premultiplied`]).
    pub fn load_gain(&self) -> &SMatrix<f64, N, N> {
        &self.gain
    }

    /// As [`Newmark::step`], with the load already premultiplied: `g1 = load_gain · F₁`.
    ///
    /// This is MODEL.md's update written for the acceleration, which is algebraically the
    /// same (K_eff d₁ = F₁ + M(a0 d + a2 v + a3 a) + C(a1 d + a4 v + a5 a) rearranges to it)
    /// but keeps each row's equilibrium M a + C v + K d = F to round-off, where recovering
    /// a₁ = a0(d₁ − d) − … multiplies the rounding of d by 1/(β dt²):
    ///
    /// ```text
    /// d̃ = d + dt v + (½ − β) dt² a,   ṽ = v + (1 − γ) dt a          (predictors)
    /// (M + γ dt C + β dt² K) a₁ = F₁ − C ṽ − K d̃
    /// d₁ = d̃ + β dt² a₁,              v₁ = ṽ + γ dt a₁
    /// ```
    ///
    /// The loops run over the column-major storage so that they vectorise. With AVX2 and FMA
    /// (see [`Newmark::with_parameters`]) the products are fused multiply-adds over four
    /// partial sums, which changes the rounding of a₁, never more.
    #[inline(always)]
    pub fn step_premultiplied(&self, s: &mut State<N>, g1: &SVector<f64, N>) {
        #[cfg(target_arch = "x86_64")]
        if self.fma {
            // SAFETY: `fma` is true only when the CPU was found to support AVX2 and FMA
            // (`has_fma`), the only requirements of `step_fma`.
            unsafe { self.step_fma(s, g1) };
            return;
        }
        self.kernel::<false>(s, g1);
    }

    /// The predictors of the step after state `s` (to start [`Newmark::step_carried`]).
    pub fn predictors(&self, s: &State<N>) -> Predictors<N> {
        let (dt, g, b) = (self.dt, self.gamma, self.beta);
        let mut p = Predictors {
            dp: [0.0; N],
            vp: [0.0; N],
        };
        for i in 0..N {
            p.dp[i] = s.d[i] + dt * s.v[i] + (0.5 - b) * dt * dt * s.a[i];
            p.vp[i] = s.v[i] + (1.0 - g) * dt * s.a[i];
        }
        p
    }

    /// As [`Newmark::step_premultiplied`], the predictors carried in `p` (from
    /// [`Newmark::predictors`] of the state before the first step, then from the last step):
    /// the same update, with the next predictors written in terms of this step's
    ///
    /// ```text
    /// a₁ = g₁ − gain·(K d̃ + C ṽ),   d₁ = d̃ + β dt² a₁,   v₁ = ṽ + γ dt a₁
    /// d̃₁ = d₁ + dt v₁ + (½ − β) dt² a₁ = (d̃ + dt ṽ) + (½ + γ) dt² a₁,   ṽ₁ = ṽ + dt a₁
    /// ```
    ///
    /// so that only the last multiply-add waits on a₁; with fused multiply-adds a₁'s products
    /// go into eight partial sums added pairwise. `s` receives (d₁, v₁, a₁): the same figures to round-off, and the
    /// same equilibrium M a₁ + C v₁ + K d₁ = F₁ (a₁ still solves the step's equation for d̃, ṽ).
    /// `s` is only written: the state goes on in `p`.
    #[inline(always)]
    pub fn step_carried(&self, p: &mut Predictors<N>, s: &mut State<N>, g1: &SVector<f64, N>) {
        #[cfg(target_arch = "x86_64")]
        if self.fma {
            // SAFETY: `fma` is true only when the CPU was found to support AVX2 and FMA
            // (`has_fma`), the only requirements of `carried_fma`.
            unsafe { self.carried_fma(p, s, g1) };
            return;
        }
        self.kernel_carried::<false>(p, s, g1);
    }

    /// Whether [`Newmark::step_carried`] and [`Newmark::step_premultiplied`] take the fused
    /// kernel (an x86-64 CPU with AVX2 and FMA, and not [`Newmark::portable`]).
    pub fn is_fused(&self) -> bool {
        #[cfg(target_arch = "x86_64")]
        return self.fma;
        #[cfg(not(target_arch = "x86_64"))]
        false
    }

    /// [`Newmark::step_carried`] compiled for AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn carried_fma(&self, p: &mut Predictors<N>, s: &mut State<N>, g1: &SVector<f64, N>) {
        self.kernel_carried::<true>(p, s, g1);
    }

    /// The carried step; `FUSED` as in [`Newmark::kernel`].
    #[inline(always)]
    fn kernel_carried<const FUSED: bool>(
        &self,
        p: &mut Predictors<N>,
        s: &mut State<N>,
        g1: &SVector<f64, N>,
    ) {
        let madd = |x: f64, y: f64, z: f64| if FUSED { x.mul_add(y, z) } else { x * y + z };
        let (dt, g, b) = (self.dt, self.gamma, self.beta);
        let (pk, pc) = (&self.pk.data.0, &self.pc.data.0);
        let (dp, vp) = (p.dp, p.vp);
        let mut a1 = g1.data.0[0];
        let mut base = [0.0; N];
        if FUSED {
            // Four partial sums (pk's even and odd columns, pc's even and odd), two columns at
            // a time so that every sum's index is fixed: a sum picked by a computed index is
            // kept in memory, not in a register (the run's step took twice as long).
            let mut sums = [a1, [0.0; N], [0.0; N], [0.0; N]];
            let mut j = 0;
            while j + 2 <= N {
                for i in 0..N {
                    sums[0][i] = pk[j][i].mul_add(dp[j], sums[0][i]);
                    sums[1][i] = pc[j][i].mul_add(vp[j], sums[1][i]);
                    sums[2][i] = pk[j + 1][i].mul_add(dp[j + 1], sums[2][i]);
                    sums[3][i] = pc[j + 1][i].mul_add(vp[j + 1], sums[3][i]);
                }
                j += 2;
            }
            if j < N {
                for i in 0..N {
                    sums[0][i] = pk[j][i].mul_add(dp[j], sums[0][i]);
                    sums[1][i] = pc[j][i].mul_add(vp[j], sums[1][i]);
                }
            }
            for i in 0..N {
                let s = &sums;
                a1[i] = (s[0][i] + s[2][i]) + (s[1][i] + s[3][i]);
            }
        } else {
            // One sum per row, as in [`Newmark::kernel`]. (Without fused multiply-adds the
            // linear run takes `step_premultiplied`: in wasm32 the carried step, with either
            // sum, made `study(1e-4)` slower, best 45–49 ms against 42–43 ms.)
            for j in 0..N {
                for i in 0..N {
                    a1[i] += pk[j][i] * dp[j] + pc[j][i] * vp[j];
                }
            }
        }
        for i in 0..N {
            // Off the chain: the part of the next predictor known before a₁.
            base[i] = madd(dt, vp[i], dp[i]);
        }
        let (cd, cv, cn) = (b * dt * dt, g * dt, (0.5 + g) * dt * dt);
        let mut d1 = [0.0; N];
        let mut v1 = [0.0; N];
        for i in 0..N {
            d1[i] = madd(cd, a1[i], dp[i]);
            v1[i] = madd(cv, a1[i], vp[i]);
            p.dp[i] = madd(cn, a1[i], base[i]);
            p.vp[i] = madd(dt, a1[i], vp[i]);
        }
        s.d = SVector::from(d1);
        s.v = SVector::from(v1);
        s.a = SVector::from(a1);
    }

    /// [`Newmark::step_premultiplied`] compiled for AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn step_fma(&self, s: &mut State<N>, g1: &SVector<f64, N>) {
        self.kernel::<true>(s, g1);
    }

    /// The step. `FUSED`: every multiply-add is fused (`mul_add`), and the products go into
    /// four partial sums (pk and pc, even and odd columns; the first starting from g₁): four
    /// short chains of dependent additions instead of one long one, since each step waits on
    /// the last. Only for code compiled with FMA (elsewhere `mul_add` is a slow library call).
    #[inline(always)]
    fn kernel<const FUSED: bool>(&self, s: &mut State<N>, g1: &SVector<f64, N>) {
        let (dt, g, b) = (self.dt, self.gamma, self.beta);
        let (d, v, a) = (&s.d.data.0[0], &s.v.data.0[0], &s.a.data.0[0]);
        let (pk, pc) = (&self.pk.data.0, &self.pc.data.0);
        let mut dp = [0.0; N];
        let mut vp = [0.0; N];
        let mut a1 = g1.data.0[0];
        if FUSED {
            let (ca, cv) = ((0.5 - b) * dt * dt, (1.0 - g) * dt);
            for i in 0..N {
                dp[i] = ca.mul_add(a[i], dt.mul_add(v[i], d[i]));
                vp[i] = cv.mul_add(a[i], v[i]);
            }
            let mut sums = [a1, [0.0; N], [0.0; N], [0.0; N]];
            for j in (0..N).step_by(2) {
                let (dj, vj) = (dp[j], vp[j]);
                for i in 0..N {
                    sums[0][i] = pk[j][i].mul_add(dj, sums[0][i]);
                    sums[1][i] = pc[j][i].mul_add(vj, sums[1][i]);
                }
                if j + 1 < N {
                    let (dj, vj) = (dp[j + 1], vp[j + 1]);
                    for i in 0..N {
                        sums[2][i] = pk[j + 1][i].mul_add(dj, sums[2][i]);
                        sums[3][i] = pc[j + 1][i].mul_add(vj, sums[3][i]);
                    }
                }
            }
            let (cd, cv) = (b * dt * dt, g * dt);
            for i in 0..N {
                a1[i] = (sums[0][i] + sums[2][i]) + (sums[1][i] + sums[3][i]);
                dp[i] = cd.mul_add(a1[i], dp[i]);
                vp[i] = cv.mul_add(a1[i], vp[i]);
            }
        } else {
            for i in 0..N {
                dp[i] = d[i] + dt * v[i] + (0.5 - b) * dt * dt * a[i];
                vp[i] = v[i] + (1.0 - g) * dt * a[i];
            }
            for j in 0..N {
                let (dj, vj) = (dp[j], vp[j]);
                for i in 0..N {
                    a1[i] += pk[j][i] * dj + pc[j][i] * vj;
                }
            }
            for i in 0..N {
                dp[i] += b * dt * dt * a1[i];
                vp[i] += g * dt * a1[i];
            }
        }
        s.d = SVector::from(dp);
        s.v = SVector::from(vp);
        s.a = SVector::from(a1);
    }
}
