//! What is computed from the model or a record: ISO 2631-1 weightings and comfort figures,
//! natural modes, frequency response, the seat-tuning map and its contour lines, measured
//! accelerometer records (phone exports) assessed on three axes, and Welch auto- and cross-spectra.

pub mod comfort;
pub mod contour;
pub mod frf;
pub mod modes;
pub mod record;
pub mod spectrum;
pub mod tune;
pub mod weighting;
