//! Newmark for piecewise-linear systems: elements whose force is linear on each of a few
//! pieces (a tyre in contact or off the road, a stop free or engaged), with every switch
//! located inside the step.
//!
//! The system is a linear base `M a + C v + K d = G w(t)` (w: the inputs, e.g. road heights
//! and rates) plus elements. Element `e` has a stretch `s = b·d`; on its current piece it adds
//! the tension `Δf = k s + c ṡ + w_law·w + f0` along `b` (a [`Law`](crate::model::element::Law)). So on each combination
//! of pieces (a *state*, one bitmask) the system is linear with
//!
//! ```text
//! K_σ = K + Σ k b bᵀ,   C_σ = C + Σ c b bᵀ,   G_σ = G − Σ b w_lawᵀ,   f_σ = −Σ f0 b
//! ```
//!
//! and Newmark (any γ, β) integrates it exactly as the linear solver does. Each state's
//! effective matrix for the full step is factored once and cached by its bitmask.
//!
//! A step first runs in the state at its start (the fast path: one premultiplied Newmark
//! step and a sign check of every element's *margin*, positive while the element stays on
//! its piece). If a margin ends the step ≤ 0, the switch is located: the margin is followed
//! along the step's cubic Hermite interpolant (ends' displacements and velocities; inputs
//! evaluated exactly) and its first zero found by the Illinois method; a Newmark sub-step of
//! that length reaches it, the element switches piece, the acceleration is made consistent
//! with the new forces, and the rest of the step follows (possibly with further switches).
//! A step whose states do not settle (more than [`MAX_SWITCHES_PER_STEP`] switches) is an
//! [`InputError`], never a silent result.

use nalgebra::{SMatrix, SVector};

use crate::error::InputError;
use crate::model::element::PiecewiseElement;
use crate::msg;
use crate::solver::newmark::{Newmark, State};

/// Most piece switches one step may take before it is refused as cycling.
pub const MAX_SWITCHES_PER_STEP: usize = 32;

/// Most elements a system may have (2 bits each in a 64-bit state mask).
pub const MAX_ELEMENTS: usize = 32;

/// One located switch of an element's piece.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Switch {
    /// When (s), inside the step.
    pub t: f64,
    /// Which element (index into the element list).
    pub element: usize,
    /// Piece left.
    pub from: u8,
    /// Piece entered.
    pub to: u8,
}

/// One state's linear system and its factored full-step Newmark.
#[derive(Debug, Clone)]
struct Linearised<const N: usize, const R: usize> {
    c: SMatrix<f64, N, N>,
    k: SMatrix<f64, N, N>,
    g: SMatrix<f64, N, R>,
    f: SVector<f64, N>,
    /// Newmark for the full step dt, K_eff factored.
    nm: Newmark<N>,
    /// The load gain times G_σ and times f_σ.
    gw: SMatrix<f64, N, R>,
    gf: SVector<f64, N>,
}

/// A stretch row by its non-zero entries (a tyre's is one wheel, a strut's four DOFs), so
/// that the margin check of every step costs what the element touches.
#[derive(Debug, Clone, Copy)]
struct SparseRow<const N: usize> {
    idx: [usize; N],
    val: [f64; N],
    len: usize,
}

impl<const N: usize> SparseRow<N> {
    fn new(b: &SVector<f64, N>) -> Self {
        let mut out = Self {
            idx: [0; N],
            val: [0.0; N],
            len: 0,
        };
        for (j, &x) in b.iter().enumerate() {
            if x != 0.0 {
                out.idx[out.len] = j;
                out.val[out.len] = x;
                out.len += 1;
            }
        }
        out
    }

    /// `b·d` and `b·v`.
    #[inline(always)]
    fn dot2(&self, d: &[f64; N], v: &[f64; N]) -> (f64, f64) {
        let (mut s, mut sd) = (0.0, 0.0);
        for k in 0..self.len.min(N) {
            let j = self.idx[k];
            s += self.val[k] * d[j];
            sd += self.val[k] * v[j];
        }
        (s, sd)
    }
}

/// Stretch and rate of one element at both ends of a (sub-)step, for the Hermite interpolant.
#[derive(Debug, Clone, Copy, Default)]
struct Ends {
    s0: f64,
    sd0: f64,
    s1: f64,
    sd1: f64,
}

impl Ends {
    /// Stretch and rate at fraction θ of a step of length h (cubic Hermite).
    fn at(&self, theta: f64, h: f64) -> (f64, f64) {
        let (t, t2, t3) = (theta, theta * theta, theta * theta * theta);
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        let d00 = 6.0 * t2 - 6.0 * t;
        let d10 = 3.0 * t2 - 4.0 * t + 1.0;
        let d01 = -d00;
        let d11 = 3.0 * t2 - 2.0 * t;
        let s = h00 * self.s0 + h10 * h * self.sd0 + h01 * self.s1 + h11 * h * self.sd1;
        let sd = (d00 * self.s0 + d01 * self.s1) / h + d10 * self.sd0 + d11 * self.sd1;
        (s, sd)
    }
}

/// Newmark-β for a linear base system with piecewise-linear elements, switches located.
///
/// ```
/// use nalgebra::{SMatrix, SVector};
/// use ridelab::model::piecewise::{EndStop, Piecewise};
/// use ridelab::solver::newmark::State;
/// use ridelab::solver::nonlinear::PiecewiseNewmark;
/// // 1 kg on a 1 N/m spring with elastic stops 100 N/m beyond ±0.5 m, released from 1 m.
/// let stop = Piecewise::<1, 1>::Stop(EndStop::new(SVector::from([1.0]), 0.5, 100.0, "stop"));
/// let one = SMatrix::<f64, 1, 1>::new(1.0);
/// let w = SVector::<f64, 1>::zeros();
/// let mut nm = PiecewiseNewmark::new(one, one * 0.0, one, SMatrix::zeros(),
///     vec![stop], &SVector::from([1.0]), &SVector::zeros(), &w, 1e-3, 0.5, 0.25).unwrap();
/// let mut s = State { d: SVector::from([1.0]), v: SVector::zeros(), a: SVector::zeros() };
/// s.a = nm.acceleration(&s.d, &s.v, &w);
/// let mut hits = 0;
/// for n in 0..2000 {
///     nm.step(&mut s, n as f64 * 1e-3, &w, |_| w, |sw| hits += (sw.from == 0) as usize).unwrap();
/// }
/// assert!(hits >= 2); // it bounces off both stops
/// ```
#[derive(Debug, Clone)]
pub struct PiecewiseNewmark<const N: usize, const R: usize, E> {
    /// Time step (s).
    pub dt: f64,
    /// γ (1).
    pub gamma: f64,
    /// β (1).
    pub beta: f64,
    /// Whether switches are located inside the step (default). Without location a switch
    /// found at a step's end takes effect from there (first-order accurate; for tests).
    pub locate: bool,
    m: SMatrix<f64, N, N>,
    m_inv: SMatrix<f64, N, N>,
    c: SMatrix<f64, N, N>,
    k: SMatrix<f64, N, N>,
    g: SMatrix<f64, N, R>,
    elements: Vec<E>,
    rows: Vec<SVector<f64, N>>,
    sparse: Vec<SparseRow<N>>,
    pieces: Vec<u8>,
    cache: Vec<(u64, Linearised<N, R>)>,
    current: usize,
}

impl<const N: usize, const R: usize, E: PiecewiseElement<N, R>> PiecewiseNewmark<N, R, E> {
    /// The base system `M a + C v + K d = G w`, its `elements`, the step `dt` and (γ, β);
    /// the elements start on the pieces of the state `(d, v)` under inputs `w`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        m: SMatrix<f64, N, N>,
        c: SMatrix<f64, N, N>,
        k: SMatrix<f64, N, N>,
        g: SMatrix<f64, N, R>,
        elements: Vec<E>,
        d: &SVector<f64, N>,
        v: &SVector<f64, N>,
        w: &SVector<f64, R>,
        dt: f64,
        gamma: f64,
        beta: f64,
    ) -> Result<Self, InputError> {
        if elements.len() > MAX_ELEMENTS {
            return Err(InputError::new(
                "elements",
                msg!(
                    "{elements_len} piecewise elements, more than {MAX_ELEMENTS}",
                    elements_len = elements.len(),
                    MAX_ELEMENTS = MAX_ELEMENTS
                ),
            ));
        }
        let m_inv = m
            .try_inverse()
            .ok_or_else(|| InputError::new("mass", msg!("the mass matrix is singular")))?;
        let rows: Vec<SVector<f64, N>> = elements.iter().map(|e| e.row()).collect();
        let pieces = elements
            .iter()
            .zip(&rows)
            .map(|(e, b)| e.piece_at(b.dot(d), b.dot(v), w))
            .collect();
        let sparse = rows.iter().map(SparseRow::new).collect();
        let mut out = Self {
            dt,
            gamma,
            beta,
            locate: true,
            sparse,
            m,
            m_inv,
            c,
            k,
            g,
            elements,
            rows,
            pieces,
            cache: Vec::with_capacity(64),
            current: 0,
        };
        out.current = out.select()?;
        Ok(out)
    }

    /// The elements.
    pub fn elements(&self) -> &[E] {
        &self.elements
    }

    /// The current piece of every element.
    pub fn pieces(&self) -> &[u8] {
        &self.pieces
    }

    /// How many states have been met (and factored) so far.
    pub fn states_met(&self) -> usize {
        self.cache.len()
    }

    /// The state bitmask: 2 bits per element.
    fn mask(&self) -> u64 {
        self.pieces
            .iter()
            .enumerate()
            .fold(0, |m, (i, &p)| m | (u64::from(p & 3) << (2 * i)))
    }

    /// The cache index of the current state, factoring it on first use.
    fn select(&mut self) -> Result<usize, InputError> {
        let mask = self.mask();
        if let Some(i) = self.cache.iter().position(|(m, _)| *m == mask) {
            return Ok(i);
        }
        let (mut c, mut k, mut g, mut f) = (self.c, self.k, self.g, SVector::<f64, N>::zeros());
        for ((e, b), &p) in self.elements.iter().zip(&self.rows).zip(&self.pieces) {
            let law = e.law(p);
            if law.k != 0.0 {
                k += b * b.transpose() * law.k;
            }
            if law.c != 0.0 {
                c += b * b.transpose() * law.c;
            }
            if law.w.iter().any(|x| *x != 0.0) {
                g -= b * law.w.transpose();
            }
            if law.f0 != 0.0 {
                f -= b * law.f0;
            }
        }
        let nm = Newmark::with_parameters(self.m, c, k, self.dt, self.gamma, self.beta)?;
        let gw = nm.load_gain() * g;
        let gf = nm.load_gain() * f;
        self.cache.push((
            mask,
            Linearised {
                c,
                k,
                g,
                f,
                nm,
                gw,
                gf,
            },
        ));
        Ok(self.cache.len() - 1)
    }

    /// The acceleration consistent with the current state's forces:
    /// `M a = G_σ w + f_σ − C_σ v − K_σ d`.
    pub fn acceleration(
        &self,
        d: &SVector<f64, N>,
        v: &SVector<f64, N>,
        w: &SVector<f64, R>,
    ) -> SVector<f64, N> {
        let lin = &self.cache[self.current].1;
        self.m_inv * (lin.g * w + lin.f - lin.c * v - lin.k * d)
    }

    /// Advances `s` by one step from `t0` to `t0 + dt`; `w1` are the inputs at the step's end
    /// and `inputs(t)` gives them at any instant inside it. Each located switch is handed to
    /// `on_switch`, in time order, once the step has succeeded. Refused when the pieces do not
    /// settle within [`MAX_SWITCHES_PER_STEP`] switches, when a state met cannot be factored, or
    /// when a sub-step is singular; any refusal leaves `s`, every element's piece and the
    /// solver's current state as they were at the step's start, with no switch reported.
    ///
    /// The fast path is inlined into the caller's loop (compiled for its target features);
    /// the path with switches is not.
    #[inline(always)]
    pub fn step<W, S>(
        &mut self,
        s: &mut State<N>,
        t0: f64,
        w1: &SVector<f64, R>,
        mut inputs: W,
        mut on_switch: S,
    ) -> Result<(), InputError>
    where
        W: FnMut(f64) -> SVector<f64, R>,
        S: FnMut(&Switch),
    {
        // Fast path: the whole step on the current state.
        let mut trial = *s;
        {
            let lin = &self.cache[self.current].1;
            lin.nm
                .step_premultiplied(&mut trial, &affine(&lin.gw, w1, &lin.gf));
        }
        if self.all_inside(&trial, w1) {
            *s = trial;
            return Ok(());
        }
        self.step_with_switches(s, trial, t0, w1, &mut inputs, &mut on_switch)
    }

    /// Whether every element ends the trial on its piece.
    #[inline(always)]
    fn all_inside(&self, trial: &State<N>, w1: &SVector<f64, R>) -> bool {
        let (d, v) = (&trial.d.data.0[0], &trial.v.data.0[0]);
        let mut inside = true;
        for ((e, row), &p) in self.elements.iter().zip(&self.sparse).zip(&self.pieces) {
            let (s, sd) = row.dot2(d, v);
            inside &= e.margin(p, s, sd, w1) > 0.0;
        }
        inside
    }

    /// The slow path, transactional: the switches of the step are handed to `on_switch` only
    /// once the step has succeeded; on any error every element's piece, the current state and
    /// `s` are left as they were at the step's start, and no switch is reported.
    #[inline(never)]
    fn step_with_switches<W, S>(
        &mut self,
        s: &mut State<N>,
        trial: State<N>,
        t0: f64,
        w1: &SVector<f64, R>,
        inputs: &mut W,
        on_switch: &mut S,
    ) -> Result<(), InputError>
    where
        W: FnMut(f64) -> SVector<f64, R>,
        S: FnMut(&Switch),
    {
        let (start_current, start_mask) = (self.current, self.mask());
        let mut switched = Vec::new();
        match self.switching(s, trial, t0, w1, inputs, &mut switched) {
            Ok(()) => {
                for sw in &switched {
                    on_switch(sw);
                }
                Ok(())
            }
            Err(e) => {
                self.current = start_current;
                for (i, p) in self.pieces.iter_mut().enumerate() {
                    *p = ((start_mask >> (2 * i)) & 3) as u8;
                }
                Err(e)
            }
        }
    }

    /// Locate, sub-step, switch, go on, until the step's end; the switches are collected in
    /// `switched`. Writes `s` only on success; on error the caller restores the pieces.
    fn switching<W>(
        &mut self,
        s: &mut State<N>,
        mut trial: State<N>,
        t0: f64,
        w1: &SVector<f64, R>,
        inputs: &mut W,
        switched: &mut Vec<Switch>,
    ) -> Result<(), InputError>
    where
        W: FnMut(f64) -> SVector<f64, R>,
    {
        let t_end = t0 + self.dt;
        let mut cur = *s;
        let mut t = t0;
        let mut switches = 0usize;
        loop {
            let h = t_end - t;
            // The element leaving its piece first, by the Hermite interpolant.
            let mut first: Option<(usize, f64)> = None;
            for (i, (e, b)) in self.elements.iter().zip(&self.rows).enumerate() {
                let p = self.pieces[i];
                let (s1, sd1) = (b.dot(&trial.d), b.dot(&trial.v));
                if e.margin(p, s1, sd1, w1) > 0.0 {
                    continue;
                }
                let theta = if self.locate {
                    let ends = Ends {
                        s0: b.dot(&cur.d),
                        sd0: b.dot(&cur.v),
                        s1,
                        sd1,
                    };
                    hermite_zero(e, p, &ends, t, h, inputs)
                } else {
                    1.0
                };
                if first.is_none_or(|(_, f)| theta < f) {
                    first = Some((i, theta));
                }
            }
            let Some((which, guess)) = first else {
                *s = trial;
                return Ok(());
            };
            // Reach it on the exact sub-step family: the state where its margin turns ≤ 0.
            let (theta, w_ev, mut at) = if self.locate {
                self.exact_zero(which, &cur, &trial, t, h, w1, guess, inputs)?
            } else {
                (1.0, *w1, trial)
            };
            let t_ev = if theta >= 1.0 { t_end } else { t + theta * h };
            // Every element off its piece there switches (the located one among them).
            let mut last = which;
            for (i, (e, b)) in self.elements.iter().zip(&self.rows).enumerate() {
                let p = self.pieces[i];
                let (si, sdi) = (b.dot(&at.d), b.dot(&at.v));
                if e.margin(p, si, sdi, &w_ev) <= 0.0 {
                    let to = e.next_piece(p, si, sdi, &w_ev);
                    if to != p {
                        self.pieces[i] = to;
                        switched.push(Switch {
                            t: t_ev,
                            element: i,
                            from: p,
                            to,
                        });
                        switches += 1;
                        last = i;
                    }
                }
            }
            if switches > MAX_SWITCHES_PER_STEP {
                // (the caller puts the pieces back as they were at the step's start)
                return Err(InputError::new(
                    "dt",
                    msg!(
                        "the contact and end-stop states do not settle in the step from t = {t0} s: pieces switched {switches} times (last: {value}), cycling without a consistent state; try another dt",
                        t0 = format!("{:.6}", t0),
                        switches = switches,
                        value = self.elements[last].name()
                    ),
                ));
            }
            self.current = self.select()?;
            at.a = self.acceleration(&at.d, &at.v, &w_ev);
            cur = at;
            t = t_ev;
            if t_ev >= t_end || !self.locate {
                *s = cur;
                return Ok(());
            }
            // The rest of the step on the new state.
            trial = self.sub_step(&cur, t_end - t, w1)?;
        }
    }

    /// Where element `which`'s margin first turns ≤ 0 between `cur` (at `t`) and `trial`
    /// (at `t + h`), on the exact family of Newmark sub-steps from `cur`: the Illinois method
    /// started at the Hermite `guess`, to 1e-10 of the step. Returns the time, the inputs and
    /// the state there (on the side where the margin is ≤ 0), θ being the fraction of `h`.
    #[allow(clippy::too_many_arguments)]
    fn exact_zero<W>(
        &self,
        which: usize,
        cur: &State<N>,
        trial: &State<N>,
        t: f64,
        h: f64,
        w1: &SVector<f64, R>,
        guess: f64,
        inputs: &mut W,
    ) -> Result<(f64, SVector<f64, R>, State<N>), InputError>
    where
        W: FnMut(f64) -> SVector<f64, R>,
    {
        let e = &self.elements[which];
        let b = &self.rows[which];
        let p = self.pieces[which];
        let margin = |s: &State<N>, w: &SVector<f64, R>| e.margin(p, b.dot(&s.d), b.dot(&s.v), w);
        let w0 = inputs(t);
        let fa0 = margin(cur, &w0);
        if fa0 <= 0.0 {
            return Ok((0.0, w0, *cur));
        }
        if guess >= 1.0 - 1e-9 {
            return Ok((1.0, *w1, *trial));
        }
        let (mut a, mut fa) = (0.0, fa0);
        let (mut b_, mut fb, mut sb, mut wb) = (1.0, margin(trial, w1), *trial, *w1);
        let mut c = guess;
        let mut side = 0i8;
        for _ in 0..60 {
            if b_ - a <= 1e-10 {
                break;
            }
            if !(c > a && c < b_) {
                c = 0.5 * (a + b_);
            }
            let wc = inputs(t + c * h);
            let sc = self.sub_step(cur, c * h, &wc)?;
            let fc = margin(&sc, &wc);
            if fc > 0.0 {
                (a, fa) = (c, fc);
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            } else {
                (b_, fb, sb, wb) = (c, fc, sc, wc);
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
                if fc == 0.0 {
                    break;
                }
            }
            c = (a * fb - b_ * fa) / (fb - fa);
        }
        Ok((b_, wb, sb))
    }

    /// One Newmark step of length `h` from `s` on the current state, `w` the inputs at its
    /// end (solved directly: no factor is kept).
    fn sub_step(&self, s: &State<N>, h: f64, w: &SVector<f64, R>) -> Result<State<N>, InputError> {
        let lin = &self.cache[self.current].1;
        let (g, b) = (self.gamma, self.beta);
        let dp = s.d + s.v * h + s.a * ((0.5 - b) * h * h);
        let vp = s.v + s.a * ((1.0 - g) * h);
        let a_eff = self.m + lin.c * (g * h) + lin.k * (b * h * h);
        let rhs = lin.g * w + lin.f - lin.c * vp - lin.k * dp;
        let a1 = a_eff.try_inverse().map(|inv| inv * rhs).ok_or_else(|| {
            InputError::new(
                "dt",
                msg!("the effective mass M + γhC + βh²K of a sub-step is singular"),
            )
        })?;
        Ok(State {
            d: dp + a1 * (b * h * h),
            v: vp + a1 * (g * h),
            a: a1,
        })
    }
}

/// `a·x + b`, written over the column-major storage so that it inlines and vectorises.
#[inline(always)]
fn affine<const N: usize, const R: usize>(
    a: &SMatrix<f64, N, R>,
    x: &SVector<f64, R>,
    b: &SVector<f64, N>,
) -> SVector<f64, N> {
    let mut y = b.data.0[0];
    for (col, xj) in a.data.0.iter().zip(&x.data.0[0]) {
        for (yi, aij) in y.iter_mut().zip(col) {
            *yi += aij * xj;
        }
    }
    SVector::from(y)
}

/// The fraction θ ∈ [0, 1] of a step of length `h` from `t` at which element `e` leaves
/// `piece` along the cubic Hermite interpolant of its stretch (Illinois method; the margin
/// is ≤ 0 at θ = 1). A first guess for [`PiecewiseNewmark::exact_zero`].
fn hermite_zero<const N: usize, const R: usize, E: PiecewiseElement<N, R>, W>(
    e: &E,
    piece: u8,
    ends: &Ends,
    t: f64,
    h: f64,
    inputs: &mut W,
) -> f64
where
    W: FnMut(f64) -> SVector<f64, R>,
{
    let mut g = |theta: f64| {
        let (s, sd) = ends.at(theta, h);
        e.margin(piece, s, sd, &inputs(t + theta * h))
    };
    let (mut a, mut fa, mut b, mut fb) = (0.0, g(0.0), 1.0, g(1.0));
    if fa <= 0.0 {
        return 0.0;
    }
    let mut side = 0i8;
    for _ in 0..60 {
        if b - a <= 1e-9 {
            break;
        }
        let mut c = (a * fb - b * fa) / (fb - fa);
        if !(c > a && c < b) {
            c = 0.5 * (a + b);
        }
        let fc = g(c);
        if fc > 0.0 {
            (a, fa) = (c, fc);
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        } else {
            (b, fb) = (c, fc);
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
            if fc == 0.0 {
                break;
            }
        }
    }
    b
}
