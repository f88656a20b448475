//! Road profiles under the left and right wheel tracks: the paper's two bump roads, a single
//! or one-sided bump, a pothole, a step, a sine, an ISO 8608 random road and a measured profile.
//!
//! A [`RoadSpec`] holds a road's kind and typed settings ([`RoadParam`]); [`RoadSpec::build`] validates them and gives a [`Road`] that the
//! simulator samples each step: height r (m) and slope r′ = dr/dx (m/m) of each wheel track at
//! a distance x (m) along the road. The tyre input is then z_g = r and ż_g = v·r′.
//!
//! Everything here is deterministic and free of I/O: the random road comes from a seeded
//! xoshiro256** generator through an inverse FFT built on the `libm` crate and IEEE arithmetic
//! only, so one seed gives a bit-identical road natively and in wasm32 (see `random.rs`).

pub(crate) mod fft;
mod measured;
pub(crate) mod random;
mod spec;

pub use measured::MeasuredProfile;
pub use random::{ISO_MAX_LENGTH, ISO_MIN_LENGTH, ISO_N_MAX, ISO_N_MIN, ISO_N0};
pub use spec::{Coherence, IsoClass, MAX_HEIGHT, MAX_LENGTH, RoadKind, RoadParam, RoadSpec};

use crate::error::InputError;
use crate::limits::Shortest;
use crate::msg;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::sync::Arc;

/// Which wheel track a one-sided feature (bump, pothole, step, sine) lies on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// Under both wheel tracks (the paper's case: no roll input from the road).
    #[default]
    Both,
    /// Under the left wheels only.
    Left,
    /// Under the right wheels only.
    Right,
}

impl Side {
    /// All sides, in the order the UI lists them.
    pub const ALL: [Side; 3] = [Side::Both, Side::Left, Side::Right];

    /// The canonical name: `both`, `left` or `right`.
    pub fn name(self) -> &'static str {
        match self {
            Side::Both => "both",
            Side::Left => "left",
            Side::Right => "right",
        }
    }

    /// Parses `both`, `left` or `right` (case-insensitive); refusals name the field `side`.
    pub fn from_name(text: &str) -> Result<Self, InputError> {
        let t = text.trim().to_ascii_lowercase();
        Side::ALL
            .into_iter()
            .find(|s| s.name() == t)
            .ok_or_else(|| {
                InputError::new(
                    "side",
                    msg!(
                        "'{text}' is not a side: use both, left or right",
                        text = text
                    ),
                )
            })
    }

    fn on_left(self) -> bool {
        matches!(self, Side::Both | Side::Left)
    }

    fn on_right(self) -> bool {
        matches!(self, Side::Both | Side::Right)
    }
}

/// One feature of a wheel track, evaluated where it lies and zero elsewhere.
#[derive(Clone, Debug, PartialEq)]
enum Feature {
    /// Raised cosine ½E(1 − cos(2π(x − s)/G)) on s ≤ x ≤ s + G (E < 0: a dip).
    Cosine { start: f64, width: f64, height: f64 },
    /// Half-cosine ramp ½H(1 − cos(π(x − s)/W)) on s ≤ x ≤ s + W, then H for x > s + W.
    Step { start: f64, width: f64, height: f64 },
    /// A sin(2π(x − s)/λ) on s ≤ x ≤ s + L.
    Sine {
        start: f64,
        length: f64,
        amplitude: f64,
        wavelength: f64,
    },
    /// ISO 8608 random profile (sampled, Hermite-interpolated).
    Random(Arc<random::RandomProfile>),
    /// Measured profile, linearly interpolated.
    Table(Arc<measured::Table>),
}

impl Feature {
    /// Height (m) and slope (m/m) at x (m).
    fn eval(&self, x: f64) -> (f64, f64) {
        match self {
            Feature::Cosine {
                start,
                width,
                height,
            } => {
                let u = x - start;
                if !(0.0..=*width).contains(&u) {
                    return (0.0, 0.0);
                }
                let (s, c) = (2.0 * PI * u / width).sin_cos();
                (0.5 * height * (1.0 - c), PI * height / width * s)
            }
            Feature::Step {
                start,
                width,
                height,
            } => {
                let u = x - start;
                if u < 0.0 {
                    (0.0, 0.0)
                } else if u > *width {
                    (*height, 0.0)
                } else {
                    let (s, c) = (PI * u / width).sin_cos();
                    (0.5 * height * (1.0 - c), 0.5 * PI * height / width * s)
                }
            }
            Feature::Sine {
                start,
                length,
                amplitude,
                wavelength,
            } => {
                let u = x - start;
                if !(0.0..=*length).contains(&u) {
                    return (0.0, 0.0);
                }
                let k = 2.0 * PI / wavelength;
                let (s, c) = (k * u).sin_cos();
                (amplitude * s, amplitude * k * c)
            }
            Feature::Random(sum) => sum.eval(x),
            Feature::Table(table) => table.eval(x),
        }
    }

    /// [start, end] (m) of the stretch the feature occupies.
    fn span(&self) -> (f64, f64) {
        match self {
            Feature::Cosine { start, width, .. } | Feature::Step { start, width, .. } => {
                (*start, start + width)
            }
            Feature::Sine { start, length, .. } => (*start, start + length),
            Feature::Random(sum) => (sum.start, sum.start + sum.length),
            Feature::Table(table) => table.span(),
        }
    }

    /// What [`Feature::shortest`] measures, in words.
    fn shortest_name(&self) -> Shortest {
        match self {
            Feature::Cosine { height, .. } if *height < 0.0 => Shortest::Pothole,
            Feature::Cosine { .. } => Shortest::Bump,
            Feature::Step { .. } => Shortest::StepRamp,
            Feature::Sine { .. } => Shortest::SineWavelength,
            Feature::Random(_) => Shortest::IsoWavelength,
            Feature::Table(_) => Shortest::ProfileSpacing,
        }
    }

    /// The feature's characteristic shortest length (m).
    fn shortest(&self) -> f64 {
        match self {
            Feature::Cosine { width, .. } | Feature::Step { width, .. } => *width,
            Feature::Sine { wavelength, .. } => *wavelength,
            Feature::Random(sum) => sum.shortest_wavelength(),
            Feature::Table(table) => table.shortest_spacing(),
        }
    }
}

/// The features under one wheel track; their heights and slopes add.
#[derive(Clone, Debug, Default, PartialEq)]
struct Track(Vec<Feature>);

impl Track {
    fn eval(&self, x: f64) -> (f64, f64) {
        self.0.iter().fold((0.0, 0.0), |(h, d), f| {
            let (fh, fd) = f.eval(x);
            (h + fh, d + fd)
        })
    }
}

/// A track with its span and what it holds beyond it, so that the simulator's many
/// samples before and after the features cost a comparison.
#[derive(Clone, Debug, Default, PartialEq)]
struct Sampled {
    track: Track,
    /// [start, end] (m) of the track's features.
    span: (f64, f64),
    /// Height (m) beyond `span.1`: the sum of the steps' heights; the slope there is 0.
    tail: f64,
}

impl Sampled {
    fn new(track: Track) -> Self {
        let span = track
            .0
            .iter()
            .map(Feature::span)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (s, e)| {
                (a.min(s), b.max(e))
            });
        let tail = if span.1.is_finite() {
            track.eval(span.1 + 1.0).0
        } else {
            0.0
        };
        Self { track, span, tail }
    }

    #[inline]
    fn eval(&self, x: f64) -> (f64, f64) {
        if x < self.span.0 {
            (0.0, 0.0)
        } else if x > self.span.1 {
            (self.tail, 0.0)
        } else {
            self.track.eval(x)
        }
    }
}

/// A built road, ready to sample: the profiles under the left and right wheel tracks.
///
/// Made by [`RoadSpec::build`]. Cheap to clone (large profiles are shared).
#[derive(Clone, Debug, PartialEq)]
pub struct Road {
    left: Sampled,
    right: Sampled,
    extent: (f64, f64),
    shortest: f64,
    shortest_name: Shortest,
}

impl Road {
    /// Builds a road from its tracks; at least one feature overall.
    fn from_tracks(left: Track, right: Track) -> Self {
        let all = || left.0.iter().chain(right.0.iter());
        let extent = all()
            .map(Feature::span)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (s, e)| {
                (a.min(s), b.max(e))
            });
        let extent = if extent.0 <= extent.1 {
            extent
        } else {
            (0.0, 0.0)
        };
        let (shortest, shortest_name) = all().map(|f| (f.shortest(), f.shortest_name())).fold(
            (f64::INFINITY, Shortest::AnyFeature),
            |a, b| {
                if b.0 < a.0 { b } else { a }
            },
        );
        Self {
            left: Sampled::new(left),
            right: Sampled::new(right),
            extent,
            shortest,
            shortest_name,
        }
    }

    /// Height (m) and slope dr/dx (m/m) of the left wheel track at x (m); (0, 0) outside
    /// features (except after a step, which keeps its height).
    #[inline]
    pub fn left(&self, x: f64) -> (f64, f64) {
        self.left.eval(x)
    }

    /// Height (m) and slope dr/dx (m/m) of the right wheel track at x (m); (0, 0) outside
    /// features (except after a step, which keeps its height).
    #[inline]
    pub fn right(&self, x: f64) -> (f64, f64) {
        self.right.eval(x)
    }

    /// [start, end] (m) of the stretch holding all features, on both tracks (the default run
    /// duration uses it). A step's stretch is its ramp.
    pub fn extent(&self) -> (f64, f64) {
        self.extent
    }

    /// Length (m) of the shortest feature, for choosing dt: the narrowest bump, pothole or
    /// step ramp, the sine wavelength, the ISO road's shortest wavelength 1/[`ISO_N_MAX`], or
    /// the smallest CSV sample spacing.
    pub fn shortest_feature(&self) -> f64 {
        self.shortest
    }

    /// What [`Road::shortest_feature`] is, in words ("the road's narrowest bump", …), for the
    /// warnings and refusals of a fixed step too coarse for it.
    pub fn shortest_feature_name(&self) -> Shortest {
        self.shortest_name
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cosine_feature_shape() {
        let f = Feature::Cosine {
            start: 2.0,
            width: 2.0,
            height: 0.2,
        };
        assert_eq!(f.eval(1.9), (0.0, 0.0));
        assert_eq!(f.eval(4.1), (0.0, 0.0));
        assert!((f.eval(3.0).0 - 0.2).abs() < 1e-15);
        assert!(f.eval(3.0).1.abs() < 1e-12);
        // steepest at the quarter points: πE/G
        assert!((f.eval(2.5).1 - PI * 0.2 / 2.0).abs() < 1e-12);
        assert_eq!(f.span(), (2.0, 4.0));
    }

    #[test]
    fn step_keeps_height() {
        let f = Feature::Step {
            start: 1.0,
            width: 0.5,
            height: -0.1,
        };
        assert_eq!(f.eval(0.0), (0.0, 0.0));
        assert_eq!(f.eval(100.0), (-0.1, 0.0));
        assert!((f.eval(1.25).0 + 0.05).abs() < 1e-15);
    }

    #[test]
    fn sides() {
        for s in Side::ALL {
            assert_eq!(Side::from_name(s.name()).unwrap(), s);
        }
        assert_eq!(Side::from_name(" LEFT ").unwrap(), Side::Left);
        assert_eq!(Side::from_name("up").unwrap_err().field, "side");
    }
}
