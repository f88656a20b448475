//! Road specifications: kind, settings by canonical name (get/set as text), defaults, and
//! validation into a built [`Road`].

use super::measured::{MeasuredProfile, Table};
use super::random::{Grid, ISO_MAX_LENGTH, ISO_MIN_LENGTH, RandomProfile, Xoshiro256};
use super::{Feature, Road, Side, Track};
use crate::error::{InputError, require_non_negative, require_positive};
use crate::msg;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Narrowest bump, step ramp or sine wavelength accepted (m): a tyre cannot follow less.
const MIN_WIDTH: f64 = 1e-3;

/// Largest road height, depth or amplitude accepted (m).
pub const MAX_HEIGHT: f64 = 1.0;

/// Longest road length, start, width or spacing accepted (m): 100 km.
pub const MAX_LENGTH: f64 = 100_000.0;

/// The kind of road.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum RoadKind {
    /// `paper1`: the paper's eq. (9): two raised-cosine bumps, 0.10 m then 0.05 m.
    #[serde(rename = "paper1")]
    Paper1,
    /// `paper2`: the paper's eq. (10): two equal 0.05 m bumps, 0.3 m wide, 3 m apart.
    #[serde(rename = "paper2")]
    Paper2,
    /// `bump`: a single raised-cosine bump, on both tracks or one side.
    #[serde(rename = "bump")]
    Bump,
    /// `pothole`: a raised-cosine dip, on the left track by default.
    #[serde(rename = "pothole")]
    Pothole,
    /// `step`: a smooth (half-cosine) step up that stays up.
    #[serde(rename = "step")]
    Step,
    /// `sine`: a sinusoidal stretch.
    #[serde(rename = "sine")]
    Sine,
    /// `iso8608`: a random road of an ISO 8608 roughness class.
    #[serde(rename = "iso8608")]
    Random,
    /// `measured`: a profile read from CSV.
    #[serde(rename = "measured")]
    Measured,
}

impl RoadKind {
    /// All kinds, in the order the UI lists them.
    pub const ALL: [RoadKind; 8] = [
        RoadKind::Paper1,
        RoadKind::Paper2,
        RoadKind::Bump,
        RoadKind::Pothole,
        RoadKind::Step,
        RoadKind::Sine,
        RoadKind::Random,
        RoadKind::Measured,
    ];

    /// The canonical name (`paper1`, `paper2`, `bump`, `pothole`, `step`, `sine`, `iso8608`,
    /// `measured`).
    pub fn name(self) -> &'static str {
        match self {
            RoadKind::Paper1 => "paper1",
            RoadKind::Paper2 => "paper2",
            RoadKind::Bump => "bump",
            RoadKind::Pothole => "pothole",
            RoadKind::Step => "step",
            RoadKind::Sine => "sine",
            RoadKind::Random => "iso8608",
            RoadKind::Measured => "measured",
        }
    }

    /// A short human description, for the UI.
    pub fn description(self) -> &'static str {
        match self {
            RoadKind::Paper1 => "paper road 1: bumps of 0.10 m and 0.05 m",
            RoadKind::Paper2 => "paper road 2: two equal 0.05 m bumps",
            RoadKind::Bump => "single raised-cosine bump",
            RoadKind::Pothole => "raised-cosine pothole",
            RoadKind::Step => "smooth step up",
            RoadKind::Sine => "sinusoidal road",
            RoadKind::Random => "ISO 8608 random road",
            RoadKind::Measured => "measured profile (CSV)",
        }
    }

    /// Parses a canonical name (case-insensitive); refusals name the field `road` and list
    /// the valid names.
    pub fn from_name(name: &str) -> Result<Self, InputError> {
        let t = name.trim().to_ascii_lowercase();
        RoadKind::ALL
            .into_iter()
            .find(|k| k.name() == t)
            .ok_or_else(|| {
                let names: Vec<&str> = RoadKind::ALL.iter().map(|k| k.name()).collect();
                InputError::new(
                    "road",
                    msg!(
                        "'{name}' is not a road; choose one of: {value}",
                        name = name,
                        value = names.join(", ")
                    ),
                )
            })
    }

    /// This kind's settings, in the order the interface lists them.
    pub fn settings(self) -> &'static [RoadParam] {
        use RoadParam::*;
        match self {
            RoadKind::Paper1 | RoadKind::Paper2 => &[
                RoadStart,
                BumpHeight,
                BumpWidth,
                Bump2Height,
                Bump2Width,
                BumpSpacing,
                Side,
            ],
            RoadKind::Bump | RoadKind::Pothole | RoadKind::Step => {
                &[RoadStart, BumpHeight, BumpWidth, Side]
            }
            RoadKind::Sine => &[RoadStart, Amplitude, Wavelength, RoadLength, Side],
            RoadKind::Random => &[RoadStart, RoadLength, IsoClass, Seed, Coherence],
            RoadKind::Measured => &[],
        }
    }
}

/// A road setting: a field of [`RoadSpec`]. Which ones a road uses: [`RoadKind::settings`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RoadParam {
    /// `road_start` (m, ≥ 0): where the first feature begins.
    RoadStart,
    /// `bump_height` (m, within ±1): first bump's height, pothole depth, step height.
    BumpHeight,
    /// `bump_width` (m, ≥ 0.001): first bump's width, pothole width, step ramp.
    BumpWidth,
    /// `bump2_height` (m, within ±1): second bump's height (0 = none).
    Bump2Height,
    /// `bump2_width` (m, ≥ 0.001): second bump's width.
    Bump2Width,
    /// `bump_spacing` (m, ≥ 0): gap between the bumps.
    BumpSpacing,
    /// `side`: which track the features lie on (both, left, right).
    Side,
    /// `amplitude` (m, 0 … 1): sine amplitude.
    Amplitude,
    /// `wavelength` (m, ≥ 0.001): sine wavelength.
    Wavelength,
    /// `road_length` (m, > 0): length of the sine or random stretch.
    RoadLength,
    /// `iso_class`: ISO 8608 class A … H.
    IsoClass,
    /// `seed`: random road seed (unsigned integer).
    Seed,
    /// `coherence`: coherent or independent random tracks.
    Coherence,
}

impl RoadParam {
    /// Every road setting.
    pub const ALL: [RoadParam; 13] = [
        RoadParam::RoadStart,
        RoadParam::BumpHeight,
        RoadParam::BumpWidth,
        RoadParam::Bump2Height,
        RoadParam::Bump2Width,
        RoadParam::BumpSpacing,
        RoadParam::Side,
        RoadParam::Amplitude,
        RoadParam::Wavelength,
        RoadParam::RoadLength,
        RoadParam::IsoClass,
        RoadParam::Seed,
        RoadParam::Coherence,
    ];

    /// The canonical name, e.g. `bump_height`.
    pub fn name(self) -> &'static str {
        match self {
            RoadParam::RoadStart => "road_start",
            RoadParam::BumpHeight => "bump_height",
            RoadParam::BumpWidth => "bump_width",
            RoadParam::Bump2Height => "bump2_height",
            RoadParam::Bump2Width => "bump2_width",
            RoadParam::BumpSpacing => "bump_spacing",
            RoadParam::Side => "side",
            RoadParam::Amplitude => "amplitude",
            RoadParam::Wavelength => "wavelength",
            RoadParam::RoadLength => "road_length",
            RoadParam::IsoClass => "iso_class",
            RoadParam::Seed => "seed",
            RoadParam::Coherence => "coherence",
        }
    }

    /// Whether the setting is a length in metres (the others are choices or the seed).
    pub fn is_number(self) -> bool {
        !matches!(
            self,
            RoadParam::Side | RoadParam::IsoClass | RoadParam::Seed | RoadParam::Coherence
        )
    }
}

/// ISO 8608 road class, A (very good) to H (very poor).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum IsoClass {
    /// G_d(n0) = 16·10⁻⁶ m³.
    A,
    /// G_d(n0) = 64·10⁻⁶ m³.
    B,
    /// G_d(n0) = 256·10⁻⁶ m³.
    C,
    /// G_d(n0) = 1024·10⁻⁶ m³.
    D,
    /// G_d(n0) = 4096·10⁻⁶ m³.
    E,
    /// G_d(n0) = 16384·10⁻⁶ m³.
    F,
    /// G_d(n0) = 65536·10⁻⁶ m³.
    G,
    /// G_d(n0) = 262144·10⁻⁶ m³.
    H,
}

impl IsoClass {
    /// All classes, A to H.
    pub const ALL: [IsoClass; 8] = [
        IsoClass::A,
        IsoClass::B,
        IsoClass::C,
        IsoClass::D,
        IsoClass::E,
        IsoClass::F,
        IsoClass::G,
        IsoClass::H,
    ];

    /// The class letter, `A` to `H`.
    pub fn name(self) -> &'static str {
        ["A", "B", "C", "D", "E", "F", "G", "H"][self as usize]
    }

    /// Parses a class letter (case-insensitive); refusals name the field `iso_class`.
    pub fn from_name(text: &str) -> Result<Self, InputError> {
        let t = text.trim().to_ascii_uppercase();
        IsoClass::ALL
            .into_iter()
            .find(|c| c.name() == t)
            .ok_or_else(|| {
                InputError::new(
                    "iso_class",
                    msg!(
                        "'{text}' is not an ISO 8608 class: use A, B, C, D, E, F, G or H",
                        text = text
                    ),
                )
            })
    }

    /// Degree of roughness G_d(n0) (m³) at n0 = 0.1 cycles/m: the class's geometric mean,
    /// 16·10⁻⁶ · 4^k for class index k (A = 0).
    pub fn degree_of_roughness(self) -> f64 {
        16e-6 * 4f64.powi(self as i32)
    }
}

/// Whether the left and right tracks of a random road are the same profile.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Coherence {
    /// Both tracks the same profile: no roll input from the road.
    Coherent,
    /// Each track drawn independently (same class, other phases and frequencies).
    #[default]
    Independent,
}

impl Coherence {
    /// `coherent` or `independent`.
    pub fn name(self) -> &'static str {
        match self {
            Coherence::Coherent => "coherent",
            Coherence::Independent => "independent",
        }
    }

    /// Parses `coherent` or `independent` (case-insensitive); field `coherence`.
    pub fn from_name(text: &str) -> Result<Self, InputError> {
        match text.trim().to_ascii_lowercase().as_str() {
            "coherent" => Ok(Coherence::Coherent),
            "independent" => Ok(Coherence::Independent),
            _ => Err(InputError::new(
                "coherence",
                msg!(
                    "'{text}' is not a coherence: use coherent or independent",
                    text = text
                ),
            )),
        }
    }
}

/// A road's kind and all its settings. Settings that the kind does not use keep neutral
/// values and are ignored; [`RoadSpec::settings`] lists the ones that apply.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoadSpec {
    /// The kind of road.
    pub kind: RoadKind,
    /// `road_start` (m, ≥ 0): where the first feature begins. Default 5 (paper2: 10).
    pub road_start: f64,
    /// `bump_height` (m): first bump's height E1, or the only bump's; the pothole's depth as
    /// a positive number; the step's height (negative = step down). Default 0.10 (paper1,
    /// bump), 0.05 (paper2, pothole, step).
    pub bump_height: f64,
    /// `bump_width` (m, ≥ 0.001): first bump's width G1 (paper2: D), the pothole's width, the
    /// step's ramp length. Default 1 (paper1, bump), 0.3 (paper2), 0.5 (pothole), 0.1 (step).
    pub bump_width: f64,
    /// `bump2_height` (m): second bump's height E2; 0 = no second bump. Default 0.05.
    pub bump2_height: f64,
    /// `bump2_width` (m, ≥ 0.001): second bump's width G2. Default 1 (paper2: 0.3).
    pub bump2_width: f64,
    /// `bump_spacing` (m, ≥ 0): gap A from the end of the first bump to the start of the
    /// second. Default 10 (paper2: 3).
    pub bump_spacing: f64,
    /// `side`: which track the features lie on. Default both (pothole: left).
    pub side: Side,
    /// `amplitude` (m, ≥ 0): sine amplitude. Default 0.02.
    pub amplitude: f64,
    /// `wavelength` (m, ≥ 0.001): sine wavelength. Default 5.
    pub wavelength: f64,
    /// `road_length` (m, > 0): length of the sine or random stretch (random: 1 to 20 000, see
    /// [`super::ISO_MAX_LENGTH`]). Default 100.
    pub road_length: f64,
    /// `iso_class`: ISO 8608 class of the random road. Default C.
    pub iso_class: IsoClass,
    /// `seed`: random road seed (unsigned integer). Default 1.
    pub seed: u64,
    /// `coherence`: whether the random road's tracks are the same profile. Default independent.
    pub coherence: Coherence,
    /// The measured profile (kind `measured`), from [`RoadSpec::with_csv`].
    pub measured: Option<MeasuredProfile>,
}

impl Default for RoadSpec {
    /// The paper's first road.
    fn default() -> Self {
        Self::new(RoadKind::Paper1)
    }
}

impl RoadSpec {
    /// The kind's defaults.
    pub fn new(kind: RoadKind) -> Self {
        let base = Self {
            kind,
            road_start: 5.0,
            bump_height: 0.10,
            bump_width: 1.0,
            bump2_height: 0.05,
            bump2_width: 1.0,
            bump_spacing: 10.0,
            side: Side::Both,
            amplitude: 0.02,
            wavelength: 5.0,
            road_length: 100.0,
            iso_class: IsoClass::C,
            seed: 1,
            coherence: Coherence::Independent,
            measured: None,
        };
        match kind {
            RoadKind::Paper1 => base,
            RoadKind::Paper2 => Self {
                road_start: 10.0,
                bump_height: 0.05,
                bump_width: 0.3,
                bump2_height: 0.05,
                bump2_width: 0.3,
                bump_spacing: 3.0,
                ..base
            },
            RoadKind::Bump => Self {
                bump2_height: 0.0,
                ..base
            },
            RoadKind::Pothole => Self {
                bump_height: 0.05,
                bump_width: 0.5,
                bump2_height: 0.0,
                side: Side::Left,
                ..base
            },
            RoadKind::Step => Self {
                bump_height: 0.05,
                bump_width: 0.1,
                bump2_height: 0.0,
                ..base
            },
            RoadKind::Sine | RoadKind::Random | RoadKind::Measured => Self {
                bump2_height: 0.0,
                ..base
            },
        }
    }

    /// The kind's defaults, by road name; refusals name the field `road` and list the names.
    pub fn from_name(name: &str) -> Result<Self, InputError> {
        RoadKind::from_name(name).map(Self::new)
    }

    /// A `measured` road from CSV text `x,z_left[,z_right]` (see
    /// [`MeasuredProfile::parse_csv`]); refusals name the line, e.g. field `csv line 7`.
    pub fn with_csv(csv_text: &str) -> Result<Self, InputError> {
        let profile = MeasuredProfile::parse_csv(csv_text)?;
        Ok(Self {
            measured: Some(profile),
            ..Self::new(RoadKind::Measured)
        })
    }

    /// The road's canonical name.
    pub fn name(&self) -> &'static str {
        self.kind.name()
    }

    /// This road's settings (see [`RoadKind::settings`]).
    pub fn settings(&self) -> &'static [RoadParam] {
        self.kind.settings()
    }

    /// Whether this road uses setting `p`.
    pub fn has(&self, p: RoadParam) -> bool {
        self.settings().contains(&p)
    }

    /// The value (m) of a length setting, or `None` for a choice or the seed.
    pub fn number(&self, p: RoadParam) -> Option<f64> {
        Some(match p {
            RoadParam::RoadStart => self.road_start,
            RoadParam::BumpHeight => self.bump_height,
            RoadParam::BumpWidth => self.bump_width,
            RoadParam::Bump2Height => self.bump2_height,
            RoadParam::Bump2Width => self.bump2_width,
            RoadParam::BumpSpacing => self.bump_spacing,
            RoadParam::Amplitude => self.amplitude,
            RoadParam::Wavelength => self.wavelength,
            RoadParam::RoadLength => self.road_length,
            RoadParam::Side | RoadParam::IsoClass | RoadParam::Seed | RoadParam::Coherence => {
                return None;
            }
        })
    }

    /// The field of a length setting, to write (no check: see [`RoadSpec::check`]).
    pub fn number_mut(&mut self, p: RoadParam) -> Option<&mut f64> {
        Some(match p {
            RoadParam::RoadStart => &mut self.road_start,
            RoadParam::BumpHeight => &mut self.bump_height,
            RoadParam::BumpWidth => &mut self.bump_width,
            RoadParam::Bump2Height => &mut self.bump2_height,
            RoadParam::Bump2Width => &mut self.bump2_width,
            RoadParam::BumpSpacing => &mut self.bump_spacing,
            RoadParam::Amplitude => &mut self.amplitude,
            RoadParam::Wavelength => &mut self.wavelength,
            RoadParam::RoadLength => &mut self.road_length,
            RoadParam::Side | RoadParam::IsoClass | RoadParam::Seed | RoadParam::Coherence => {
                return None;
            }
        })
    }

    /// The refusal for a setting this road does not have.
    pub fn not_a_setting(&self, p: RoadParam) -> InputError {
        let list: Vec<&str> = self.settings().iter().map(|s| s.name()).collect();
        let list = if list.is_empty() {
            "none".to_owned()
        } else {
            list.join(", ")
        };
        InputError::new(
            p.name(),
            msg!(
                "not a setting of the {name} road (its settings: {list})",
                name = self.name(),
                list = list
            ),
        )
    }

    /// Checks one setting's current value against its own range; the error names it.
    pub fn check(&self, p: RoadParam) -> Result<(), InputError> {
        let name = p.name();
        let width = |v: f64| {
            require_positive(name, v)?;
            if v < MIN_WIDTH {
                return Err(InputError::new(
                    name,
                    msg!(
                        "must be at least {MIN_WIDTH} m (got {v})",
                        MIN_WIDTH = MIN_WIDTH,
                        v = format!("{:?}", v)
                    ),
                ));
            }
            Ok(())
        };
        // Heights: finite, and no taller than MAX_HEIGHT — beyond it a "bump" is a wall the
        // tyre models cannot describe, and the numbers would overflow long before.
        let finite = |v: f64| {
            if !v.is_finite() {
                Err(InputError::new(
                    name,
                    msg!("{v} is not a finite number", v = v),
                ))
            } else if v.abs() > MAX_HEIGHT {
                Err(InputError::new(
                    name,
                    msg!(
                        "must be within ±{MAX_HEIGHT} m (got {v} m)",
                        MAX_HEIGHT = MAX_HEIGHT,
                        v = format!("{:?}", v)
                    ),
                ))
            } else {
                Ok(())
            }
        };
        let length = |v: f64| {
            if v > MAX_LENGTH {
                Err(InputError::new(
                    name,
                    msg!(
                        "must be at most {MAX_LENGTH} m (got {v} m)",
                        MAX_LENGTH = MAX_LENGTH,
                        v = format!("{:?}", v)
                    ),
                ))
            } else {
                Ok(())
            }
        };
        match p {
            RoadParam::RoadStart => require_non_negative(name, self.road_start).and_then(length),
            RoadParam::BumpHeight if self.kind == RoadKind::Pothole => {
                require_non_negative(name, self.bump_height)
                    .and_then(finite)
                    .map_err(|e| {
                        InputError::new(name, msg!("pothole depth {why}", why => e.message))
                    })
            }
            RoadParam::BumpHeight => finite(self.bump_height),
            RoadParam::BumpWidth => width(self.bump_width).and_then(|()| length(self.bump_width)),
            RoadParam::Bump2Height => finite(self.bump2_height),
            RoadParam::Bump2Width => {
                width(self.bump2_width).and_then(|()| length(self.bump2_width))
            }
            RoadParam::BumpSpacing => {
                require_non_negative(name, self.bump_spacing).and_then(length)
            }
            RoadParam::Amplitude => require_non_negative(name, self.amplitude).and_then(finite),
            RoadParam::Wavelength => width(self.wavelength).and_then(|()| length(self.wavelength)),
            RoadParam::RoadLength => {
                let v = require_positive(name, self.road_length)?;
                if self.kind == RoadKind::Random && !(ISO_MIN_LENGTH..=ISO_MAX_LENGTH).contains(&v)
                {
                    return Err(InputError::new(
                        name,
                        msg!(
                            "the ISO 8608 road must be {ISO_MIN_LENGTH} to {ISO_MAX_LENGTH} m long \
                             (got {v} m): it is sampled every 0.044 m",
                            ISO_MIN_LENGTH = ISO_MIN_LENGTH,
                            ISO_MAX_LENGTH = ISO_MAX_LENGTH,
                            v = format!("{:?}", v)
                        ),
                    ));
                }
                length(v)
            }
            RoadParam::Side | RoadParam::IsoClass | RoadParam::Seed | RoadParam::Coherence => {
                Ok(())
            }
        }
    }

    /// Validates the settings and builds the road. A refusal names the offending setting
    /// (or `csv` for a missing or bad measured profile).
    pub fn build(&self) -> Result<Road, InputError> {
        for p in self.settings() {
            self.check(*p)?;
        }
        let mut left = Track::default();
        let mut right = Track::default();
        let mut add = |side: Side, f: Feature| {
            if side.on_left() {
                left.0.push(f.clone());
            }
            if side.on_right() {
                right.0.push(f);
            }
        };
        let s = self.road_start;
        match self.kind {
            RoadKind::Paper1 | RoadKind::Paper2 => {
                add(
                    self.side,
                    Feature::Cosine {
                        start: s,
                        width: self.bump_width,
                        height: self.bump_height,
                    },
                );
                if self.bump2_height != 0.0 {
                    add(
                        self.side,
                        Feature::Cosine {
                            start: s + self.bump_width + self.bump_spacing,
                            width: self.bump2_width,
                            height: self.bump2_height,
                        },
                    );
                }
            }
            RoadKind::Bump | RoadKind::Pothole => {
                let sign = if self.kind == RoadKind::Pothole {
                    -1.0
                } else {
                    1.0
                };
                add(
                    self.side,
                    Feature::Cosine {
                        start: s,
                        width: self.bump_width,
                        height: sign * self.bump_height,
                    },
                );
            }
            RoadKind::Step => add(
                self.side,
                Feature::Step {
                    start: s,
                    width: self.bump_width,
                    height: self.bump_height,
                },
            ),
            RoadKind::Sine => add(
                self.side,
                Feature::Sine {
                    start: s,
                    length: self.road_length,
                    amplitude: self.amplitude,
                    wavelength: self.wavelength,
                },
            ),
            RoadKind::Random => {
                let gd = self.iso_class.degree_of_roughness();
                let mut rng = Xoshiro256::new(self.seed);
                let grid = Grid::new(self.road_length);
                let l = Arc::new(RandomProfile::generate(&grid, &mut rng, gd, s));
                let r = match self.coherence {
                    Coherence::Coherent => Arc::clone(&l),
                    Coherence::Independent => {
                        Arc::new(RandomProfile::generate(&grid, &mut rng, gd, s))
                    }
                };
                left.0.push(Feature::Random(l));
                right.0.push(Feature::Random(r));
            }
            RoadKind::Measured => {
                let p = self.measured.as_ref().ok_or_else(|| {
                    InputError::new("csv", msg!("no measured profile loaded: give a CSV file"))
                })?;
                p.validate()?;
                let l = Arc::new(Table::new(p.x.clone(), p.left.clone()));
                let r = match &p.right {
                    Some(z) => Arc::new(Table::new(p.x.clone(), z.clone())),
                    None => Arc::clone(&l),
                };
                left.0.push(Feature::Table(l));
                right.0.push(Feature::Table(r));
            }
        }
        Ok(Road::from_tracks(left, right))
    }
}
