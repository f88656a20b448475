//! The text of a tuning map on a floor, for the page's web workers: the seat's settings, the
//! map's ranges, grid, metric and domain, and where the floor comes from (a standard input by
//! its class, length, rate and seed, or the record's CSV text itself), so that a worker builds
//! the same floor and the same [`FloorTuneJob`] as the page and computes rows of it
//! ([`FloorTuneJob::row`]) bit for bit.
//!
//! `floor=1&settings=…&metric=seat&domain=frequency&grid=32&k_seat_range=a:b&c_seat_range=c:d&travel_limit=…`
//! then `&input=EM1&duration=120&rate=200&seed=1`, or `&name=…&csv=` followed by the record's
//! text to the end (the last entry, so it needs no escaping).

use crate::analysis::record::RecordOptions;
use crate::analysis::tune::TuneSettings;
use crate::error::InputError;
use crate::message::Message;
use crate::msg;
use crate::seat::inputs::{self, CLASSES, InputClass};
use crate::seat::tune::{Domain, FloorMetric, FloorTuneJob};
use crate::seat::{Floor, SeatColumn};
use crate::settings::{Settings, query};

/// A standard input: class, length, seed and rate, with `ridelab seat --input`'s defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputChoice {
    /// Index into [`CLASSES`]. Default 0 (EM1).
    pub class: usize,
    /// Length (s). Default [`inputs::DEFAULT_DURATION_S`] (120).
    pub duration_s: f64,
    /// Seed of the random phases. Default [`inputs::DEFAULT_SEED`] (1).
    pub seed: u64,
    /// Sample rate (Hz). Default [`inputs::DEFAULT_RATE_HZ`] (200).
    pub rate_hz: f64,
}

impl Default for InputChoice {
    fn default() -> Self {
        Self {
            class: 0,
            duration_s: inputs::DEFAULT_DURATION_S,
            seed: inputs::DEFAULT_SEED,
            rate_hz: inputs::DEFAULT_RATE_HZ,
        }
    }
}

impl InputChoice {
    /// The class's name (`EM1`, …).
    pub fn name(&self) -> &'static str {
        CLASSES[self.class.min(CLASSES.len() - 1)].name
    }

    /// The floor record of this choice, made by the engine ([`InputClass::generate`]).
    pub(crate) fn floor(&self) -> Result<Floor, String> {
        let class = InputClass::of(CLASSES[self.class.min(CLASSES.len() - 1)]);
        let x = class
            .generate(self.duration_s, self.rate_hz, self.seed)
            .map_err(|e| crate::app::i18n::error_text(&e))?;
        let mut floor = Floor::from_samples(&x, 1.0 / self.rate_hz, "standard input")
            .map_err(|e| crate::app::i18n::error_text(&e))?;
        floor.channel = class.spec.name.to_owned();
        Ok(floor)
    }
}

/// The start of every floor map's text (a paper-road map's text starts with `settings=`).
pub const PREFIX: &str = "floor=1&";

/// Where a map's floor comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum FloorText {
    /// A standard input, made again from its choice.
    Standard(InputChoice),
    /// A record: its file name and CSV text.
    Record {
        /// The file's name (in messages).
        name: String,
        /// The whole CSV text.
        text: String,
    },
}

impl FloorText {
    /// The floor, made as the page makes it.
    pub fn floor(&self) -> Result<Floor, InputError> {
        match self {
            FloorText::Standard(choice) => choice
                .floor()
                .map_err(|e| InputError::new("floor", Message::verbatim(e))),
            FloorText::Record { name, text } => {
                Floor::from_text(text, Some(name), &RecordOptions::default())
            }
        }
    }
}

/// A map on a floor to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct FloorMapRequest {
    /// The vehicle whose seat column is tuned (its k_seat and c_seat are swept).
    pub settings: Settings,
    /// Ranges and grid (the travel limit only selects among the cells).
    pub tune: TuneSettings,
    /// The figure.
    pub metric: FloorMetric,
    /// How the cells are computed.
    pub domain: Domain,
    /// The floor.
    pub floor: FloorText,
}

impl FloorMapRequest {
    /// The seat column of the map: the settings' seat with k_seat and c_seat neutral (the
    /// map sets them per cell), as the page keys its map.
    pub fn column(settings: &Settings) -> SeatColumn {
        let mut column = SeatColumn::of(&settings.vehicle);
        column.k_seat = 1.0;
        column.c_seat = 0.0;
        column
    }

    /// The job, on the floor this request names.
    pub fn job(&self) -> Result<FloorTuneJob, InputError> {
        let floor = self.floor.floor()?;
        FloorTuneJob::in_domain(
            Self::column(&self.settings),
            floor,
            &self.tune,
            self.metric,
            self.domain,
        )
    }

    /// The text a worker rebuilds the request from ([`FloorMapRequest::from_text`]).
    pub fn to_text(&self) -> String {
        let t = &self.tune;
        let mut s = format!(
            "{PREFIX}settings={}&metric={}&domain={}&grid={}&k_seat_range={}:{}&c_seat_range={}:{}&travel_limit={}",
            query::encode(&self.settings.to_query()),
            self.metric.name(),
            self.domain.name(),
            t.grid,
            t.k_range.0,
            t.k_range.1,
            t.c_range.0,
            t.c_range.1,
            t.travel_limit,
        );
        match &self.floor {
            FloorText::Standard(c) => s.push_str(&format!(
                "&input={}&duration={}&rate={}&seed={}",
                c.name(),
                c.duration_s,
                c.rate_hz,
                c.seed
            )),
            FloorText::Record { name, text } => {
                s.push_str(&format!("&name={}&csv=", query::encode(name)));
                s.push_str(text);
            }
        }
        s
    }

    /// Rebuilds a request from [`FloorMapRequest::to_text`]; a text that is not one is
    /// refused naming the entry.
    pub fn from_text(text: &str) -> Result<Self, InputError> {
        let body = text
            .strip_prefix(PREFIX)
            .ok_or_else(|| InputError::new("floor", msg!("not the text of a map on a floor")))?;
        let (head, csv) = match body.split_once("&csv=") {
            Some((h, c)) => (h, Some(c)),
            None => (body, None),
        };
        let mut r = Self {
            settings: Settings::default(),
            tune: TuneSettings::default(),
            metric: FloorMetric::Seat,
            domain: Domain::Time,
            floor: FloorText::Standard(InputChoice::default()),
        };
        let (mut name, mut choice) = (None, InputChoice::default());
        let number = |k: &str, v: &str| crate::error::parse_number(k, v);
        let range = |k: &str, v: &str| crate::analysis::tune::parse_range(k, v);
        for part in head.split('&') {
            let (k, v) = part.split_once('=').unwrap_or((part, ""));
            match k {
                "settings" => r.settings.set_encoded(k, v)?,
                "metric" => r.metric = FloorMetric::from_name(v)?,
                "domain" => {
                    r.domain = match v {
                        "time" => Domain::Time,
                        "frequency" => Domain::Frequency,
                        _ => return Err(unknown(part)),
                    }
                }
                "grid" => r.tune.grid = whole(k, v)?,
                "k_seat_range" => r.tune.k_range = range(k, v)?,
                "c_seat_range" => r.tune.c_range = range(k, v)?,
                "travel_limit" => r.tune.travel_limit = number(k, v)?,
                "input" => {
                    choice.class = CLASSES
                        .iter()
                        .position(|c| c.name == v)
                        .ok_or_else(|| unknown(part))?;
                }
                "duration" => choice.duration_s = number(k, v)?,
                "rate" => choice.rate_hz = number(k, v)?,
                "seed" => choice.seed = v.parse().map_err(|_| unknown(part))?,
                "name" => name = Some(query::decode(v).map_err(|e| InputError::new(k, e))?),
                _ => return Err(unknown(part)),
            }
        }
        r.floor = match (name, csv) {
            (Some(name), Some(text)) => FloorText::Record {
                name,
                text: text.to_owned(),
            },
            (None, None) => FloorText::Standard(choice),
            _ => return Err(unknown("name/csv")),
        };
        Ok(r)
    }
}

fn unknown(part: &str) -> InputError {
    InputError::new(
        "floor",
        msg!(
            "'{entry}' is not an entry of a map on a floor",
            entry = part
        ),
    )
}

fn whole(k: &str, v: &str) -> Result<usize, InputError> {
    v.parse()
        .map_err(|_| InputError::new(k, msg!("'{text}' is not a whole number", text = v)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_text_rebuilds_the_request_and_its_job_gives_the_same_rows() {
        let mut settings = Settings::default();
        settings.set_text("m_seat", "76.54321").unwrap();
        settings.set_text("occupant", "one_dof").unwrap();
        let tune = TuneSettings {
            grid: 3,
            k_range: (2500.5, 30000.0),
            travel_limit: 1.0,
            ..TuneSettings::default()
        };
        let standard = FloorMapRequest {
            settings: settings.clone(),
            tune: tune.clone(),
            metric: FloorMetric::Aw,
            domain: Domain::Frequency,
            floor: FloorText::Standard(InputChoice {
                class: 2,
                duration_s: 12.5,
                seed: 7,
                rate_hz: 150.0,
            }),
        };
        let csv: String = std::iter::once("t,a\n".to_owned())
            .chain((0..2000).map(|i| {
                let t = f64::from(i) / 100.0;
                format!("{t},{}\n", (7.0 * t).sin() + 0.3 * (23.0 * t).cos())
            }))
            .collect();
        let record = FloorMapRequest {
            metric: FloorMetric::Vdv,
            domain: Domain::Time,
            floor: FloorText::Record {
                name: "ride & floor.csv".to_owned(),
                text: csv,
            },
            ..standard.clone()
        };
        for r in [standard, record] {
            let text = r.to_text();
            assert!(text.starts_with(PREFIX));
            let back = FloorMapRequest::from_text(&text).unwrap();
            assert_eq!(back, r);
            let (a, b) = (r.job().unwrap(), back.job().unwrap());
            for i in 0..a.grid() {
                let (ra, rb) = (a.row(i), b.row(i));
                assert_eq!(ra.len(), 3);
                for (x, y) in ra.iter().zip(&rb) {
                    let (x, y) = (x.as_ref().unwrap(), y.as_ref().unwrap());
                    assert_eq!(x.0.to_bits(), y.0.to_bits());
                    assert_eq!(x.1.to_bits(), y.1.to_bits());
                }
            }
        }
        for bad in [
            "settings=",
            "floor=1&grid=x",
            "floor=1&input=EM99",
            "floor=1&what=1",
        ] {
            assert!(FloorMapRequest::from_text(bad).is_err(), "{bad}");
        }
    }
}
