//! RideLab: an 8-DOF full-vehicle ride model (seat, body bounce, pitch, roll, four wheels),
//! integrated with the Newmark average-acceleration method, with ISO 2631-1 comfort.
//!
//! The engine depends on nalgebra, serde, csv, libm (platform-independent trigonometry for
//! the random road) and std only (`cargo check --no-default-features --lib`); the folders
//! follow the data:
//!
//! | module | what |
//! |--------|------|
//! | [`model`] | the vehicle's parameters, the elements that assemble M, C, K, and beyond the paper tyres that leave the road and end stops |
//! | [`road`] | road profiles under the two wheel tracks |
//! | [`solver`] | the Newmark integrator, linear and piecewise-linear (switches located) |
//! | [`pipeline`] | scenario, plan, prepared run, run loops, results (stored, streamed, summarised), the paper's study, the tuning map's runs |
//! | [`analysis`] | ISO 2631-1 comfort, measured records (three axes, SEAT), modes, frequency response, seat-tuning map, Welch spectra |
//! | [`seat`] | the seat on a measured floor: prediction, identification from a floor + seat pair, standard inputs, tuning |
//! | [`settings`] | every setting by typed key: the one check, the `name=value&…` codec, parameter files |
//! | [`text`] | CSV tokenising shared by the readers of road profiles and records |
//! | [`error`] | the one input error type, naming the field |
//! | [`message`] | the engine's messages as English templates with holes, said by the page in its language |
//! | [`limits`] | every bound in one place: smallest step, the command line's and the page's budgets in steps and bytes, the comfort window, the tuning budget, the rule for a coarse fixed step |
//! | `cli` | the `ridelab` command line (native only) |
//! | `app` | the egui interface (feature `app`) |
//! | `web` | the browser glue (wasm32 only) |

pub mod analysis;
pub mod error;
pub mod limits;
pub mod message;
pub mod model;
pub mod pipeline;
pub mod road;
pub mod seat;
pub mod settings;
pub mod solver;
pub mod text;

pub use error::InputError;

#[cfg(feature = "app")]
pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
#[cfg(target_arch = "wasm32")]
pub mod web;
