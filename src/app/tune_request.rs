//! A seat-tuning map asked for in words: the options of `window.ridelab.tuneMap(options)`
//! (those of `ridelab tune`), and the text a web worker rebuilds the same job from.
//!
//! | option | `ridelab tune` flag | value | default |
//! |--------|---------------------|-------|---------|
//! | `grid` | `--grid` | cells per axis, 2–256 | 32 |
//! | `metric` | `--metric` | `vdv`, `aw`, `mtvv`, `peak` | `vdv` |
//! | `k_seat_range` | `--k-seat-range` | `MIN:MAX` or `[min, max]` (N/m) | 2000:40000 |
//! | `c_seat_range` | `--c-seat-range` | `MIN:MAX` or `[min, max]` (N·s/m) | 100:4000 |
//! | `travel_limit` | `--travel-limit` | largest allowed seat travel (m) | 0.05 |
//! | `paper_speeds` | `--paper-speeds` | the paper's five speeds instead of the scenario's one | false |
//! | `combine` | `--combine` | `worst` or `mean` over the speeds | `worst` |
//! | `workers` | — | how many web workers compute rows, 1–[`MAX_WORKERS`] | all (`navigator.hardwareConcurrency`) |
//!
//! Every number crosses as Rust's shortest round-trip text (`f64` `Display` and `parse`), so a
//! job rebuilt from [`TuneRequest::to_text`] computes bit for bit the cells of the original.

use crate::analysis::tune::{Combine, Metric, TuneSettings, parse_range};
use crate::error::{InputError, parse_number};
use crate::limits;
use crate::message::Message;
use crate::msg;
use crate::pipeline::scenario::{PAPER_SPEEDS_KMH, Scenario};
use crate::pipeline::tune::{TuneJob, TuneRow};
use crate::road::RoadKind;
use crate::settings::{Settings, query};

/// Most web workers a map may use (`workers`): [`limits::MAX_WORKERS`].
pub const MAX_WORKERS: usize = limits::MAX_WORKERS;

/// The option names, in the order of the table above.
pub const OPTIONS: [&str; 8] = [
    "grid",
    "metric",
    "k_seat_range",
    "c_seat_range",
    "travel_limit",
    "paper_speeds",
    "combine",
    "workers",
];

/// A map to compute: the vehicle and scenario, which speeds, and the map's settings.
#[derive(Debug, Clone, PartialEq)]
pub struct TuneRequest {
    /// The vehicle and the scenario (the page's settings).
    pub settings: Settings,
    /// The paper's five speeds on the scenario's road instead of its own speed.
    pub paper_speeds: bool,
    /// Ranges, grid, metric, travel limit (m), how speeds combine.
    pub tune: TuneSettings,
}

impl TuneRequest {
    /// `ridelab tune`'s defaults for `settings`.
    pub fn new(settings: Settings) -> Self {
        Self {
            settings,
            paper_speeds: false,
            tune: TuneSettings::default(),
        }
    }

    /// Sets option `name` (any of [`OPTIONS`] but `workers`, which the caller keeps) from its
    /// text; refused naming the option. Checked as a whole by [`TuneRequest::job`].
    pub fn set_option(&mut self, name: &str, text: &str) -> Result<(), InputError> {
        let t = &mut self.tune;
        match name {
            "grid" => t.grid = parse_count(name, text)?,
            "metric" => t.metric = Metric::from_name(text).map_err(|e| rename(e, name))?,
            "k_seat_range" => t.k_range = parse_range(name, text)?,
            "c_seat_range" => t.c_range = parse_range(name, text)?,
            "travel_limit" => t.travel_limit = parse_number(name, text)?,
            "combine" => t.combine = Combine::from_name(text).map_err(|e| rename(e, name))?,
            "paper_speeds" => {
                self.paper_speeds = match text.trim() {
                    "true" | "1" => true,
                    "false" | "0" => false,
                    other => {
                        return Err(InputError::new(
                            name,
                            msg!("must be true or false (got '{other}')", other = other),
                        ));
                    }
                }
            }
            _ => {
                return Err(InputError::new(
                    name,
                    msg!(
                        "unknown option (known: {value})",
                        value = OPTIONS.join(", ")
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The scenarios: the paper's five speeds, or the scenario alone.
    pub fn scenarios(&self) -> Vec<Scenario> {
        let s = &self.settings.scenario;
        if self.paper_speeds {
            PAPER_SPEEDS_KMH
                .iter()
                .map(|&v| Scenario {
                    speed_kmh: v,
                    ..s.clone()
                })
                .collect()
        } else {
            vec![s.clone()]
        }
    }

    /// The job within the page's budget ([`limits::PAGE`]): the settings checked as a whole,
    /// the roads built, the map's size checked. The map ranges' refusals name the option.
    pub fn job(&self) -> Result<TuneJob, InputError> {
        TuneJob::within(
            &self.settings.vehicle,
            self.scenarios(),
            self.tune.clone(),
            limits::PAGE,
        )
        .map_err(|e| match e.field.as_str() {
            "k_seat" if e.message.starts_with("range") => rename(e, "k_seat_range"),
            "c_seat" if e.message.starts_with("range") => rename(e, "c_seat_range"),
            _ => e,
        })
    }

    /// The request as text (`settings=…&grid=…&…`, every option explicit), for a worker to
    /// rebuild it with [`TuneRequest::from_text`]; `None` on a measured road, whose profile
    /// is a file and not a setting.
    pub fn to_text(&self) -> Option<String> {
        if self.settings.scenario.road.kind == RoadKind::Measured {
            return None;
        }
        let t = &self.tune;
        Some(format!(
            "settings={}&grid={}&metric={}&k_seat_range={}:{}&c_seat_range={}:{}&travel_limit={}&paper_speeds={}&combine={}",
            query::encode(&self.settings.to_query()),
            t.grid,
            t.metric.name(),
            t.k_range.0,
            t.k_range.1,
            t.c_range.0,
            t.c_range.1,
            t.travel_limit,
            self.paper_speeds,
            t.combine.name()
        ))
    }

    /// Rebuilds a request from [`TuneRequest::to_text`]: the settings applied strictly (a
    /// refused entry refuses the request, never drops it).
    pub fn from_text(text: &str) -> Result<Self, InputError> {
        let mut request = Self::new(Settings::default());
        for part in text.split('&') {
            let (name, value) = part.split_once('=').unwrap_or((part, ""));
            if name == "settings" {
                request.settings.set_encoded(name, value)?;
            } else {
                request.set_option(name, value)?;
            }
        }
        Ok(request)
    }
}

/// The `workers` option: a whole number from 1 to [`MAX_WORKERS`].
pub fn parse_workers(text: &str) -> Result<usize, InputError> {
    let n = parse_count("workers", text)?;
    if !(1..=MAX_WORKERS).contains(&n) {
        return Err(InputError::new(
            "workers",
            msg!(
                "must be between 1 and {max} (got {n})",
                max = MAX_WORKERS,
                n = n
            ),
        ));
    }
    Ok(n)
}

/// A row of a map flattened for a worker's message: `cells` holds value and travel per cell
/// (NaN for a refused cell), `errors` the refused cells' (column, field, message).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FlatRow {
    /// `[value₀, travel₀, value₁, travel₁, …]`.
    pub cells: Vec<f64>,
    /// The refused cells: column, error field, error message.
    pub errors: Vec<(usize, String, String)>,
}

impl FlatRow {
    /// Flattens a computed row.
    pub fn of(row: &TuneRow) -> Self {
        let mut flat = FlatRow::default();
        for (j, r) in row.iter().enumerate() {
            match r {
                Ok((v, t)) => flat.cells.extend([*v, *t]),
                Err(e) => {
                    flat.cells.extend([f64::NAN, f64::NAN]);
                    flat.errors
                        .push((j, e.field.clone(), e.message.to_string()));
                }
            }
        }
        flat
    }

    /// The row back, exactly as it was computed.
    pub fn row(&self) -> TuneRow {
        let mut row: TuneRow = self.cells.chunks(2).map(|c| Ok((c[0], c[1]))).collect();
        for (j, field, message) in &self.errors {
            if let Some(cell) = row.get_mut(*j) {
                *cell = Err(InputError::new(
                    field.clone(),
                    Message::verbatim(message.clone()),
                ));
            }
        }
        row
    }
}

fn rename(e: InputError, name: &str) -> InputError {
    if e.field == name {
        e
    } else {
        InputError::new(name, e.message)
    }
}

/// A whole number ≥ 0 for option `name` (`32`, `32.0`; not `32.5`, `-1`, `x`).
fn parse_count(name: &str, text: &str) -> Result<usize, InputError> {
    let v = parse_number(name, text)?;
    if v < 0.0 || v.fract() != 0.0 || v > u32::MAX as f64 {
        return Err(InputError::new(
            name,
            msg!("must be a whole number (got {text})", text = text),
        ));
    }
    Ok(v as usize)
}

/// `tuneMap(options)`'s request: `settings` with `options` (name, value as text) applied in
/// order, and the `workers` asked for (`None`: all). Refused naming the option.
pub fn from_options(
    settings: &Settings,
    options: &[(String, String)],
) -> Result<(TuneRequest, Option<usize>), InputError> {
    let mut request = TuneRequest::new(settings.clone());
    let mut workers = None;
    for (name, text) in options {
        if name == "workers" {
            workers = Some(parse_workers(text)?);
        } else {
            request.set_option(name, text)?;
        }
    }
    Ok((request, workers))
}

/// Somewhere other than the frame loop that computes rows of a map: the page's web workers
/// (`src/web/pool.rs`). The interface hands it rows and collects them; it never waits.
pub trait RowRunner {
    /// Starts computing `rows` of the map `text` ([`TuneRequest::to_text`]) on at most
    /// `workers` workers at once; returns the job's id. `Err(reason)` if it cannot (then the
    /// caller computes the rows itself).
    fn start(&mut self, text: &str, rows: &[usize], workers: usize) -> Result<u64, String>;
    /// Rows of job `id` finished since the last call.
    fn poll(&mut self, id: u64) -> Vec<(usize, TuneRow)>;
    /// Hands out no more rows of job `id` (rows already being computed still arrive).
    fn cancel(&mut self, id: u64);
    /// Why the runner stopped working, if it did (the caller then computes what is left).
    fn failure(&self) -> Option<String>;
    /// How many workers it has (or would start).
    fn workers(&self) -> usize;
}

impl std::fmt::Debug for dyn RowRunner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "RowRunner({} workers)", self.workers())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_text_rebuilds_the_same_request() {
        let mut settings = Settings::default();
        settings.set_text("k_front", "31234.567891234").unwrap();
        settings.set_text("speed_kmh", "77.1").unwrap();
        let options: Vec<(String, String)> = [
            ("grid", "5"),
            ("metric", "aw"),
            ("k_seat_range", "1000.1:30000.3"),
            ("c_seat_range", "0.1:3000"),
            ("travel_limit", "0.0333"),
            ("paper_speeds", "true"),
            ("combine", "mean"),
            ("workers", "3"),
        ]
        .iter()
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .collect();
        let (request, workers) = from_options(&settings, &options).unwrap();
        assert_eq!(workers, Some(3));
        assert_eq!(request.tune.k_range, (1000.1, 30000.3));
        assert_eq!(request.tune.grid, 5);
        let back = TuneRequest::from_text(&request.to_text().unwrap()).unwrap();
        assert_eq!(back, request);
    }

    #[test]
    fn bad_options_name_the_option() {
        let s = Settings::default();
        for (name, text) in [
            ("grid", "2.5"),
            ("grid", "-3"),
            ("metric", "loud"),
            ("k_seat_range", "1000"),
            ("c_seat_range", "a:b"),
            ("travel_limit", "x"),
            ("paper_speeds", "maybe"),
            ("combine", "best"),
            ("workers", "0"),
            ("workers", "17"),
            ("speed", "60"),
        ] {
            let e = from_options(&s, &[(name.to_owned(), text.to_owned())]).unwrap_err();
            assert_eq!(e.field, name, "{name} = {text}: {e}");
        }
        // Ranges are checked as ranges when the job is built.
        let (r, _) = from_options(&s, &[("k_seat_range".into(), "5000:100".into())]).unwrap();
        assert_eq!(r.job().unwrap_err().field, "k_seat_range");
        let (r, _) = from_options(&s, &[("grid".into(), "1".into())]).unwrap();
        assert_eq!(r.job().unwrap_err().field, "grid");
    }

    #[test]
    fn flat_rows_come_back_exactly() {
        let row: TuneRow = vec![
            Ok((0.1 + 0.2, 1e-300)),
            Err(InputError::new("dt", Message::verbatim("too coarse"))),
            Ok((f64::MAX, -0.0)),
        ];
        let back = FlatRow::of(&row).row();
        assert_eq!(back.len(), 3);
        assert_eq!(back[0], Ok((0.1 + 0.2, 1e-300)));
        let e = back[1].as_ref().unwrap_err();
        assert_eq!(
            (e.field.as_str(), e.message.english()),
            ("dt", "too coarse".to_owned())
        );
        assert_eq!(back[2].as_ref().unwrap().0, f64::MAX);
    }
}
