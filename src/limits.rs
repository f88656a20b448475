//! Every bound on what a user can ask of the engine, in one documented place: the smallest and
//! largest step, the longest run, the fastest speed, the budgets of the command line and of the
//! page in steps *and* bytes, the comfort meter's window, the tuning map's budget, and the rule
//! for a fixed step that is too coarse for the road or the vehicle. Every allocation whose size
//! comes from user input is checked here before it is made ([`checked_len`], [`Budget::check`]).
//!
//! Depends only on [`crate::error`]; everything above it (model, road, solver, analysis,
//! pipeline, settings, the command line and the page) reads its bounds from here.

use crate::error::InputError;
use crate::message::Message;
use crate::msg;

/// Smallest fixed time step accepted (s). Below it the ISO 2631-1 weighting filters (bilinear,
/// pre-warped at 0.4–100 Hz) lose their precision and the 1 s comfort window would hold more
/// than [`MAX_COMFORT_WINDOW`] samples; no feature of the model or of a road needs less (the
/// stiffest end stop, 10⁹ N/m on a 50 kg wheel, has a period of 1.4 ms).
pub const MIN_DT_S: f64 = 1e-7;

/// Largest fixed time step accepted (s).
pub const MAX_DT_S: f64 = 1.0;

/// Longest simulated time accepted (s): one day.
pub const MAX_DURATION_S: f64 = 86_400.0;

/// Highest speed accepted (km/h).
pub const MAX_SPEED_KMH: f64 = 1000.0;

/// Steps per shortest natural period and per shortest road feature for the automatic step;
/// a fixed step giving fewer is accepted with a warning (see [`Resolution`]).
pub const STEPS_PER_PERIOD: f64 = 50.0;

/// Fewest steps a fixed step may take over the road's shortest feature: with fewer the
/// feature can fall between two steps and be missed entirely, so the run is refused.
pub const MIN_STEPS_PER_FEATURE: f64 = 2.0;

/// Most samples the comfort meter's 1 s running window may hold (MTVV): 1 s at [`MIN_DT_S`].
/// The window holds at most as many samples as the run has rows (it fills as the run goes).
pub const MAX_COMFORT_WINDOW: u64 = 10_000_000;

/// Bytes of one stored row of a run: 42 columns of f64 (`pipeline::simulate::NCOL`).
pub const ROW_BYTES: u64 = 42 * 8;

/// Bytes of one sample of the comfort meter's running window.
pub const WINDOW_SAMPLE_BYTES: u64 = 8;

/// Largest tuning grid (cells per axis).
pub const MAX_TUNE_GRID: usize = 256;

/// Most web workers a tuning map may use in the page (`window.ridelab.tuneMap`'s `workers`;
/// the pool starts `navigator.hardwareConcurrency` of them, at most this many). Each holds its
/// own instance of the wasm module (a few MB of memory).
pub const MAX_WORKERS: usize = 16;

/// What an edge may ask of one run and of one tuning map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Budget {
    /// Whose budget, for the messages: "the command line", "the page".
    pub name: &'static str,
    /// Most steps of one run.
    pub max_steps: u64,
    /// Most bytes one run may allocate from its settings (stored rows, comfort window).
    pub max_bytes: u64,
    /// Most steps of a whole tuning map: cells × scenarios × steps per run.
    pub max_tune_steps: u64,
    /// Whether this edge stores every row of its runs (the page, for its plots) or streams
    /// and summarises them (the command line): what a run is checked for before it starts.
    pub stores_rows: bool,
}

/// The command line's budget: 20 000 000 steps per run; 1 GiB per run, which `simulate` does
/// not approach since it streams its rows (a stored run of more than 3.2 M rows is refused);
/// 2·10⁹ steps per tuning map (minutes on a few cores).
pub const CLI: Budget = Budget {
    name: "the command line",
    max_steps: 20_000_000,
    max_bytes: 1 << 30,
    max_tune_steps: 2_000_000_000,
    stores_rows: false,
};

/// The page's budget: 250 000 steps per run (the page stores every row for its plots:
/// 250 001 rows × 336 bytes = 84 MB), 96 MiB per run, and 2.56·10⁸ steps per tuning map
/// (1024 cells of 250 000 steps; computed one cell per frame).
pub const PAGE: Budget = Budget {
    name: "the page",
    max_steps: 250_000,
    max_bytes: 96 << 20,
    max_tune_steps: 256_000_000,
    stores_rows: true,
};

/// What a run would allocate from its settings, before it is made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Footprint {
    /// Rows stored (0 when streamed or summarised).
    pub rows_stored: u64,
    /// Samples of comfort windows (each meter's, together).
    pub window_samples: u64,
}

impl Footprint {
    /// The bytes: rows × [`ROW_BYTES`] + window samples × [`WINDOW_SAMPLE_BYTES`]
    /// (saturating: a size beyond u64 is beyond any budget).
    pub fn bytes(&self) -> u64 {
        self.rows_stored
            .saturating_mul(ROW_BYTES)
            .saturating_add(self.window_samples.saturating_mul(WINDOW_SAMPLE_BYTES))
    }

    /// Both together.
    #[must_use]
    pub fn plus(self, other: Footprint) -> Footprint {
        Footprint {
            rows_stored: self.rows_stored.saturating_add(other.rows_stored),
            window_samples: self.window_samples.saturating_add(other.window_samples),
        }
    }
}

impl Budget {
    /// Whose budget, as a message: "the command line", "the page".
    pub fn said(&self) -> crate::message::Message {
        if self.stores_rows {
            msg!("the page")
        } else {
            msg!("the command line")
        }
    }

    /// Refuses a run whose footprint exceeds [`Budget::max_bytes`], naming `dt` (a smaller
    /// footprint needs fewer rows: a larger step or a shorter run).
    pub fn check(&self, f: &Footprint) -> Result<(), InputError> {
        let bytes = f.bytes();
        if bytes > self.max_bytes {
            return Err(InputError::new(
                "dt",
                msg!(
                    "the run would allocate {bytes} ({rows_stored} rows stored, {window_samples} comfort-window samples), more than {name}'s {budget}: raise dt or shorten the duration",
                    bytes = megabytes(bytes),
                    rows_stored = f.rows_stored,
                    window_samples = f.window_samples,
                    name => self.said(),
                    budget = megabytes(self.max_bytes)
                ),
            ));
        }
        Ok(())
    }

    /// Refuses a tuning map of `cells` cells whose runs take `steps` steps in all per cell
    /// (over its scenarios) when the total exceeds [`Budget::max_tune_steps`].
    pub fn check_tune(&self, cells: u64, steps: u64) -> Result<(), InputError> {
        let total = cells.saturating_mul(steps);
        if total > self.max_tune_steps {
            let field = if cells > 1024 { "grid" } else { "dt" };
            return Err(InputError::new(
                field,
                msg!(
                    "the map would take {cells} cells × {steps} steps = {total} steps, more than {name}'s {max_tune_steps}: use a smaller grid, a larger dt or a shorter run",
                    cells = cells,
                    steps = steps,
                    total = total,
                    name => self.said(),
                    max_tune_steps = self.max_tune_steps
                ),
            ));
        }
        Ok(())
    }
}

/// A size as "84.0 MB" (10⁶ bytes).
pub fn megabytes(bytes: u64) -> String {
    format!("{:.1} MB", bytes as f64 / 1e6)
}

/// The comfort meter's running window (samples) for a step `dt_s` (s) over `tau_s` (s):
/// round(τ/dt), at least 1. Refused (field `dt`) for a non-finite or non-positive step or a
/// window above [`MAX_COMFORT_WINDOW`] — never a capacity overflow.
pub fn comfort_window(dt_s: f64, tau_s: f64) -> Result<usize, InputError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(InputError::new(
            "dt",
            msg!("must be a finite number > 0 (got {dt_s})", dt_s = dt_s),
        ));
    }
    let n = (tau_s / dt_s).round();
    if n.is_nan() || n > MAX_COMFORT_WINDOW as f64 {
        return Err(InputError::new(
            "dt",
            msg!(
                "a step of {dt_s} s puts {n} samples in the {tau_s} s comfort window, more than {MAX_COMFORT_WINDOW}; use dt ≥ {MIN_DT_S} s",
                dt_s = format!("{:e}", dt_s),
                n = format!("{:e}", n),
                tau_s = tau_s,
                MAX_COMFORT_WINDOW = MAX_COMFORT_WINDOW,
                MIN_DT_S = format!("{:e}", MIN_DT_S)
            ),
        ));
    }
    Ok((n as usize).max(1))
}

/// A length `n` (count of elements of `elem_bytes` bytes each) checked against `max_bytes`
/// before anything is allocated: refused, naming `field`, when not a finite non-negative count
/// or when it would take more bytes. Returns it as a `usize` ready for `Vec::with_capacity`.
pub fn checked_len(
    field: &str,
    n: f64,
    elem_bytes: u64,
    max_bytes: u64,
) -> Result<usize, InputError> {
    let bytes = n * elem_bytes as f64;
    let fits = n.is_finite() && n >= 0.0 && bytes <= max_bytes as f64 && n <= usize::MAX as f64;
    if !fits {
        return Err(InputError::new(
            field,
            msg!(
                "would allocate {n} elements of {elem_bytes} bytes, more than the limit of {value}",
                n = format!("{:e}", n),
                elem_bytes = elem_bytes,
                value = megabytes(max_bytes)
            ),
        ));
    }
    Ok(n as usize)
}

/// What a fixed step must resolve: the road's shortest feature (by kind) or the vehicle's
/// fastest mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shortest {
    /// A pothole's width.
    Pothole,
    /// A bump's width.
    Bump,
    /// A step's ramp.
    StepRamp,
    /// A sine road's wavelength.
    SineWavelength,
    /// The ISO 8608 road's shortest wavelength.
    IsoWavelength,
    /// A measured profile's sample spacing.
    ProfileSpacing,
    /// A road without features.
    AnyFeature,
    /// The vehicle's fastest natural mode.
    FastestMode,
}

impl Shortest {
    /// In words ("the road's narrowest bump").
    pub fn said(self) -> Message {
        match self {
            Shortest::Pothole => msg!("the road's narrowest pothole"),
            Shortest::Bump => msg!("the road's narrowest bump"),
            Shortest::StepRamp => msg!("the road's shortest step ramp"),
            Shortest::SineWavelength => msg!("the road's sine wavelength"),
            Shortest::IsoWavelength => msg!("the ISO road's shortest wavelength"),
            Shortest::ProfileSpacing => msg!("the measured profile's smallest sample spacing"),
            Shortest::AnyFeature => msg!("the road's shortest feature"),
            Shortest::FastestMode => msg!("the vehicle's fastest mode"),
        }
    }
}

/// A feature of the road or of the vehicle that a fixed step must resolve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resolution {
    /// What it is (the road's narrowest bump, the vehicle's fastest mode, …).
    pub what: Shortest,
    /// Its length (m) for a road feature, or its frequency (Hz) for a mode.
    pub size: f64,
    /// The time (s) it takes: the feature passing under a wheel, or the mode's period.
    pub period_s: f64,
    /// The fixed step (s).
    pub dt: f64,
    /// Whether it is a road feature (else a natural mode).
    pub road: bool,
}

impl Resolution {
    /// Steps over the feature: period / dt.
    pub fn steps(&self) -> f64 {
        self.period_s / self.dt
    }

    /// The largest step that resolves it as the automatic step does ([`STEPS_PER_PERIOD`]).
    pub fn largest_dt(&self) -> f64 {
        self.period_s / STEPS_PER_PERIOD
    }

    fn describe(&self) -> Message {
        if self.road {
            msg!(
                "{what} ({size} m, passing under a wheel in {period_s} s)",
                what => self.what.said(),
                size = self.size,
                period_s = format!("{:.3e}", self.period_s)
            )
        } else {
            msg!(
                "{what} ({frequency} Hz, period {period_s} s)",
                what => self.what.said(),
                frequency = format!("{:.3}", self.size),
                period_s = format!("{:.3e}", self.period_s)
            )
        }
    }

    /// The rule: refused (field `dt`) when a road feature gets fewer than
    /// [`MIN_STEPS_PER_FEATURE`] steps (it can be stepped over entirely); `Some(warning)` when
    /// the feature or mode gets fewer than [`STEPS_PER_PERIOD`] steps; `None` when resolved.
    /// A mode is never refused: Newmark's average acceleration stays stable and filters it.
    pub fn judge(&self) -> Result<Option<Message>, InputError> {
        let steps = self.steps();
        if !steps.is_finite() || steps >= STEPS_PER_PERIOD {
            return Ok(None);
        }
        if self.road && steps < MIN_STEPS_PER_FEATURE {
            return Err(InputError::new(
                "dt",
                msg!(
                    "{dt} s steps over {describe} in {steps} steps, so the run can miss it entirely; use dt ≤ {largest_dt} s ({STEPS_PER_PERIOD} steps over it) or dt=auto",
                    dt = self.dt,
                    describe => self.describe(),
                    steps = format!("{:.2}", steps),
                    largest_dt = format!("{:.3e}", self.largest_dt()),
                    STEPS_PER_PERIOD = STEPS_PER_PERIOD
                ),
            ));
        }
        let what = if self.road {
            msg!("the response to it")
        } else {
            msg!("that mode's response")
        };
        Ok(Some(msg!(
            "dt = {dt} s takes only {steps} steps over {describe} (the automatic step takes {per_period}): {what} may be inaccurate; dt ≤ {largest_dt} s resolves it",
            dt = self.dt,
            steps = format!("{steps:.1}"),
            describe => self.describe(),
            per_period = STEPS_PER_PERIOD,
            what => what,
            largest_dt = format!("{:.3e}", self.largest_dt())
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_is_refused_not_overflowed() {
        assert_eq!(comfort_window(1e-3, 1.0).unwrap(), 1000);
        assert_eq!(comfort_window(10.0, 1.0).unwrap(), 1);
        assert_eq!(comfort_window(1e-100, 1.0).unwrap_err().field, "dt");
        assert_eq!(comfort_window(0.0, 1.0).unwrap_err().field, "dt");
        assert_eq!(comfort_window(f64::NAN, 1.0).unwrap_err().field, "dt");
        assert_eq!(comfort_window(MIN_DT_S, 1.0).unwrap(), 10_000_000);
    }

    #[test]
    fn lengths_are_checked_before_allocating() {
        assert_eq!(checked_len("x", 10.0, 8, 80).unwrap(), 10);
        assert!(checked_len("x", 11.0, 8, 80).is_err());
        assert!(checked_len("x", f64::INFINITY, 8, 80).is_err());
        assert!(checked_len("x", f64::NAN, 8, 80).is_err());
        assert!(checked_len("x", -1.0, 8, 80).is_err());
    }

    #[test]
    fn budgets_count_rows_and_windows() {
        let f = Footprint {
            rows_stored: PAGE.max_steps + 1,
            window_samples: 1000,
        };
        assert_eq!(f.bytes(), 250_001 * 336 + 8000);
        assert!(PAGE.check(&f).is_ok());
        let huge = Footprint {
            rows_stored: u64::MAX,
            window_samples: 1,
        };
        assert_eq!(PAGE.check(&huge).unwrap_err().field, "dt");
        assert!(CLI.check_tune(1024, 1_000_000).is_ok());
        assert!(CLI.check_tune(1024, 10_000_000).is_err());
    }

    #[test]
    fn a_feature_stepped_over_is_refused_a_coarse_one_warned() {
        let r = |dt| Resolution {
            what: Shortest::Bump,
            size: 0.1,
            period_s: 0.002,
            dt,
            road: true,
        };
        let e = r(0.01).judge().unwrap_err();
        assert_eq!(e.field, "dt");
        assert!(e.message.contains("4.000e-5"), "{e}");
        let w = r(1e-4).judge().unwrap().unwrap();
        assert!(
            w.contains("narrowest bump") && w.contains("4.000e-5"),
            "{w}"
        );
        assert_eq!(r(4e-5).judge().unwrap(), None);
        let mode = Resolution {
            road: false,
            ..r(0.01)
        };
        assert!(mode.judge().unwrap().is_some());
    }
}
