//! The seat on a measured floor (MODEL.md, "The seat on a measured floor"): a seat engineer's
//! seat driven by *their* floor record, identified from a floor + seat pair, tried on the
//! standard seat-test inputs, and tuned on a floor.
//!
//! | file | what |
//! |------|------|
//! | [`column`] | the seat column's parameters and its M, C, K in the relative coordinate |
//! | [`floor`] | a floor record's vertical axis on the analysis grid, with its figures |
//! | [`predict`] | Newmark on the floor (end stops located), the seat's figures and travel |
//! | [`inputs`] | the EM / IT / AG standard inputs: their PSD and seeded records |
//! | [`identify`] | H1, coherence and the fitted f_n, ζ (k_seat, c_seat) from a pair |
//! | [`spectral`] | a linear seat's a_w and travel in the frequency domain (the map's fast path) |
//! | [`tune`] | the k_seat × c_seat map on a floor |
//! | [`report`] | the report (`ridelab seat --json`, `window.ridelab.seatOnFloor`) |
//!
//! Layering: this folder uses `analysis` (the record pipeline, comfort, spectra, the map
//! types), `model`, `solver` and `road` (its FFT and random numbers); `cli` and `app` use
//! it (the command line hands the map `pipeline::parallel::map` as its row runner).

pub mod column;
pub mod floor;
pub mod identify;
pub mod inputs;
pub mod predict;
pub mod report;
pub mod spectral;
pub mod tune;

pub use column::SeatColumn;
pub use floor::Floor;
pub use inputs::InputClass;
pub use report::{RecordText, SeatReport, seat_on_floor, seat_on_floor_json};
