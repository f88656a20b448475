//! ISO 2631-1 comfort figures of an acceleration record: weighted r.m.s. a_w, VDV, MTVV,
//! crest factor and the Annex C comfort class, computed on the fly by [`ComfortMeter`] or
//! from a stored record.
//!
//! Conventions (MODEL.md, "ISO 2631-1 comfort"): accelerations in m/s², times in s, VDV in
//! m/s^1.75. The weighted signal a_w comes from a [`WeightingFilter`] starting at rest, i.e.
//! the input is taken as zero before the first sample. Integrals are rectangle-rule sums
//! over the samples.

use crate::analysis::weighting::{Weighting, WeightingFilter};
use crate::error::InputError;
use crate::message::Message;
use crate::msg;

/// Integration time τ (s) of the running r.m.s. behind MTVV (ISO 2631-1 §6.3.1: 1 s).
pub const MTVV_TAU_S: f64 = 1.0;

/// Crest factor above which ISO 2631-1 §6.2.1 says the basic r.m.s. method may understate
/// shocks.
pub const CREST_FACTOR_LIMIT: f64 = 9.0;

/// Comfort reaction bands of ISO 2631-1 Annex C. The bands overlap in the standard; the rule
/// here (MODEL.md) is the most severe class whose lower bound the value reaches. Serialises
/// as its [`label`](ComfortClass::label).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum ComfortClass {
    /// Below 0.315 m/s².
    #[serde(rename = "not uncomfortable")]
    NotUncomfortable,
    /// From 0.315 m/s².
    #[serde(rename = "a little uncomfortable")]
    ALittleUncomfortable,
    /// From 0.5 m/s².
    #[serde(rename = "fairly uncomfortable")]
    FairlyUncomfortable,
    /// From 0.8 m/s².
    #[serde(rename = "uncomfortable")]
    Uncomfortable,
    /// From 1.25 m/s².
    #[serde(rename = "very uncomfortable")]
    VeryUncomfortable,
    /// From 2 m/s².
    #[serde(rename = "extremely uncomfortable")]
    ExtremelyUncomfortable,
}

impl ComfortClass {
    /// Classifies an acceleration `value_m_s2` (m/s²). A NaN value is "not uncomfortable".
    pub fn of(value_m_s2: f64) -> ComfortClass {
        let v = value_m_s2;
        if v >= 2.0 {
            ComfortClass::ExtremelyUncomfortable
        } else if v >= 1.25 {
            ComfortClass::VeryUncomfortable
        } else if v >= 0.8 {
            ComfortClass::Uncomfortable
        } else if v >= 0.5 {
            ComfortClass::FairlyUncomfortable
        } else if v >= 0.315 {
            ComfortClass::ALittleUncomfortable
        } else {
            ComfortClass::NotUncomfortable
        }
    }

    /// The Annex C wording, e.g. "fairly uncomfortable".
    pub fn label(&self) -> &'static str {
        match self {
            ComfortClass::NotUncomfortable => "not uncomfortable",
            ComfortClass::ALittleUncomfortable => "a little uncomfortable",
            ComfortClass::FairlyUncomfortable => "fairly uncomfortable",
            ComfortClass::Uncomfortable => "uncomfortable",
            ComfortClass::VeryUncomfortable => "very uncomfortable",
            ComfortClass::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }
}

/// ISO 2631-1 figures of one acceleration record.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Comfort {
    /// Weighted r.m.s. acceleration a_w over the whole record (m/s²), ISO eq. (1).
    pub aw_rms: f64,
    /// Vibration dose value (∫ a_w⁴ dt)^¼ (m/s^1.75), ISO eq. (5), not divided by the
    /// duration.
    pub vdv: f64,
    /// Maximum transient vibration value (m/s²): the largest 1 s running r.m.s., ISO eqs. (2)
    /// and (3) with linear integration. For a record shorter than 1 s it is `aw_rms`.
    pub mtvv: f64,
    /// Peak |a_w| / a_w (dimensionless); 0 when a_w is 0.
    pub crest_factor: f64,
    /// Comfort class of `aw_rms`.
    pub class: ComfortClass,
    /// Peak |a| of the unweighted record (m/s²).
    pub peak: f64,
    /// Comfort class of the unweighted `peak`: the paper's reading, not ISO 2631-1's.
    pub peak_class: ComfortClass,
}

impl Comfort {
    /// Figures of a record sampled every `dt_s` (s), weighted with Wk. Refuses a bad `dt_s`
    /// (field "dt"), an empty record (field "a") and non-finite samples (field "a[i]").
    pub fn of_record(dt_s: f64, a: &[f64]) -> Result<Comfort, InputError> {
        check_record(a)?;
        let mut meter = ComfortMeter::new(Weighting::Wk, dt_s)?;
        for &x in a {
            meter.push(x);
        }
        Ok(meter.finish())
    }

    /// A warning when the crest factor exceeds 9, where ISO 2631-1 says the r.m.s. method
    /// understates shocks; `None` otherwise.
    pub fn crest_warning(&self) -> Option<Message> {
        (self.crest_factor > CREST_FACTOR_LIMIT).then(|| {
            msg!(
                "crest factor {crest_factor} exceeds {CREST_FACTOR_LIMIT}: the r.m.s. method \
                 (a_w = {aw_rms} m/s²) understates shocks; judge by VDV ({vdv} m/s^1.75) and \
                 MTVV ({mtvv} m/s²) instead (ISO 2631-1 §6.3)",
                crest_factor = format!("{:.1}", self.crest_factor),
                CREST_FACTOR_LIMIT = CREST_FACTOR_LIMIT,
                aw_rms = format!("{:.3}", self.aw_rms),
                vdv = format!("{:.3}", self.vdv),
                mtvv = format!("{:.3}", self.mtvv)
            )
        })
    }
}

fn check_record(a: &[f64]) -> Result<(), InputError> {
    if a.is_empty() {
        return Err(InputError::new("a", msg!("the record has no samples")));
    }
    if let Some(i) = a.iter().position(|v| !v.is_finite()) {
        return Err(InputError::new(
            format!("a[{i}]"),
            msg!("{value} is not a finite number", value = a[i]),
        ));
    }
    Ok(())
}

/// The Wk-weighted record a_w (m/s²) of accelerations `a` (m/s²) sampled every `dt_s` (s),
/// from a filter at rest. Refuses what [`Comfort::of_record`] refuses, except an empty
/// record (which gives an empty result).
pub fn weighted(dt_s: f64, a: &[f64]) -> Result<Vec<f64>, InputError> {
    let mut f = WeightingFilter::new(Weighting::Wk, dt_s)?;
    if !a.is_empty() {
        check_record(a)?;
    }
    Ok(a.iter().map(|&x| f.process(x)).collect())
}

/// Running r.m.s. (m/s²) of a weighted record `aw` sampled every `dt_s` (s) over the last
/// τ = 1 s (ISO 2631-1 eq. (2), linear integration, window of round(τ/dt) samples, at least
/// one). Entry i covers samples up to i; during the first second the signal is taken as zero
/// before the record, as for a filter at rest. A non-positive or non-finite `dt_s` gives a
/// window of one sample (|aw|). The window holds at most `aw.len()` samples, whatever `dt_s`.
pub fn running_rms(dt_s: f64, aw: &[f64]) -> Vec<f64> {
    let mut window = RunningWindow::new(window_len(dt_s), aw.len());
    aw.iter()
        .map(|&x| (window.push(x * x) / window.len() as f64).max(0.0).sqrt())
        .collect()
}

/// The window (samples) of a step `dt_s`: round(τ/dt) within
/// [`MAX_COMFORT_WINDOW`](crate::limits::MAX_COMFORT_WINDOW), at least 1; a step it refuses
/// gives 1 (a bad step is refused by the filter first).
fn window_len(dt_s: f64) -> usize {
    crate::limits::comfort_window(dt_s, MTVV_TAU_S).unwrap_or(1)
}

/// Sliding sum of the last `len` values: updated in O(1), re-summed exactly each time the
/// ring wraps (O(1) amortised) so that rounding errors do not accumulate. The ring fills as
/// values come (the values before the first are zero), so it never holds more samples than
/// were pushed or reserved.
#[derive(Debug, Clone)]
struct RunningWindow {
    ring: Vec<f64>,
    len: usize,
    next: usize,
    sum: f64,
}

impl RunningWindow {
    /// A window of `len` values, `expected` of them reserved (at most `len`).
    fn new(len: usize, expected: usize) -> Self {
        let len = len.max(1);
        Self {
            ring: Vec::with_capacity(len.min(expected)),
            len,
            next: 0,
            sum: 0.0,
        }
    }

    fn len(&self) -> usize {
        self.len
    }

    /// Adds `v`, drops the oldest value and returns the sum of the window.
    #[inline]
    fn push(&mut self, v: f64) -> f64 {
        if self.ring.len() < self.len {
            // Filling: the value dropped is one of the zeros before the record.
            self.sum += v;
            self.ring.push(v);
        } else {
            self.sum += v - self.ring[self.next];
            self.ring[self.next] = v;
        }
        self.next += 1;
        if self.next == self.len {
            self.next = 0;
            self.sum = self.ring.iter().sum();
        }
        self.sum
    }
}

/// Streaming ISO 2631-1 meter: push one acceleration sample (m/s²) per time step, read the
/// figures at any time with [`finish`](ComfortMeter::finish). Nothing is stored but the 1 s
/// window of squared weighted values (round(1/dt) samples, refused above
/// [`MAX_COMFORT_WINDOW`](crate::limits::MAX_COMFORT_WINDOW)), which fills as samples come:
/// at most as many as were pushed, or as [`for_run`](ComfortMeter::for_run) reserved.
#[derive(Debug, Clone)]
pub struct ComfortMeter {
    filter: WeightingFilter,
    dt_s: f64,
    window: RunningWindow,
    n: u64,
    sum_sq: f64,
    sum_4: f64,
    max_window_sum: f64,
    peak_weighted: f64,
    peak_raw: f64,
}

impl ComfortMeter {
    /// A meter for weighting `w` and sampling interval `dt_s` (s); refuses a bad `dt_s`
    /// (field "dt"): not finite and positive, a degenerate filter, or a window of more than
    /// [`MAX_COMFORT_WINDOW`](crate::limits::MAX_COMFORT_WINDOW) samples.
    pub fn new(w: Weighting, dt_s: f64) -> Result<Self, InputError> {
        Self::for_run(w, dt_s, 0)
    }

    /// As [`ComfortMeter::new`], with room reserved for `samples` samples (a run's rows): the
    /// window's [`window_samples`](ComfortMeter::window_samples) are allocated at once.
    pub fn for_run(w: Weighting, dt_s: f64, samples: u64) -> Result<Self, InputError> {
        let filter = WeightingFilter::new(w, dt_s)?;
        let len = crate::limits::comfort_window(dt_s, MTVV_TAU_S)?;
        let expected = usize::try_from(samples).unwrap_or(usize::MAX);
        Ok(Self {
            filter,
            dt_s,
            window: RunningWindow::new(len, expected),
            n: 0,
            sum_sq: 0.0,
            sum_4: 0.0,
            max_window_sum: 0.0,
            peak_weighted: 0.0,
            peak_raw: 0.0,
        })
    }

    /// Adds one acceleration sample `a` (m/s², unweighted).
    #[inline(always)]
    pub fn push(&mut self, a: f64) {
        self.step(a);
    }

    /// Adds one acceleration sample `a` (m/s², unweighted) like [`push`](Self::push) and
    /// returns its weighted value a_w (m/s²) and the 1 s running r.m.s. ending at it (m/s²):
    /// entry by entry what [`weighted`] and [`running_rms`] give for the record so far.
    #[inline(always)]
    pub fn step(&mut self, a: f64) -> (f64, f64) {
        let aw = self.filter.process(a);
        let sq = aw * aw;
        self.n += 1;
        self.sum_sq += sq;
        self.sum_4 += sq * sq;
        let window_sum = self.window.push(sq);
        if window_sum > self.max_window_sum {
            self.max_window_sum = window_sum;
        }
        self.peak_weighted = self.peak_weighted.max(aw.abs());
        self.peak_raw = self.peak_raw.max(a.abs());
        (aw, (window_sum / self.window.len() as f64).max(0.0).sqrt())
    }

    /// Samples of the window a run of `samples` samples at step `dt_s` (s) allocates: the
    /// smaller of round(1/dt) and `samples` (0 for a step the meter refuses).
    pub fn window_samples(dt_s: f64, samples: u64) -> u64 {
        crate::limits::comfort_window(dt_s, MTVV_TAU_S).map_or(0, |n| (n as u64).min(samples))
    }

    /// Number of samples pushed.
    pub fn samples(&self) -> u64 {
        self.n
    }

    /// The figures of everything pushed so far (all zero before the first sample).
    pub fn finish(&self) -> Comfort {
        let aw_rms = if self.n == 0 {
            0.0
        } else {
            (self.sum_sq / self.n as f64).sqrt()
        };
        let vdv = (self.sum_4 * self.dt_s).powf(0.25);
        let mtvv = if self.n < self.window.len() as u64 {
            aw_rms
        } else {
            (self.max_window_sum / self.window.len() as f64).sqrt()
        };
        let crest_factor = if aw_rms > 0.0 {
            self.peak_weighted / aw_rms
        } else {
            0.0
        };
        Comfort {
            aw_rms,
            vdv,
            mtvv,
            crest_factor,
            class: ComfortClass::of(aw_rms),
            peak: self.peak_raw,
            peak_class: ComfortClass::of(self.peak_raw),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_resum_matches_direct_sum() {
        let mut w = RunningWindow::new(7, 0);
        let vals: Vec<f64> = (0..100).map(|i| ((i * 37) % 11) as f64 * 0.1).collect();
        for (i, &v) in vals.iter().enumerate() {
            let s = w.push(v);
            let lo = (i + 1).saturating_sub(7);
            let direct: f64 = vals[lo..=i].iter().sum();
            assert!((s - direct).abs() < 1e-12, "{i}: {s} vs {direct}");
        }
    }

    #[test]
    fn empty_meter_is_zero() {
        let m = ComfortMeter::new(Weighting::Wk, 1e-3).unwrap();
        let c = m.finish();
        assert_eq!(c.aw_rms, 0.0);
        assert_eq!(c.crest_factor, 0.0);
        assert_eq!(c.class, ComfortClass::NotUncomfortable);
    }
}
