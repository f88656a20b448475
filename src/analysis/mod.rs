//! What is computed from the model or a record: ISO 2631-1 weightings and comfort figures,
//! natural modes, frequency response, the seat-tuning map, and measured accelerometer records
//! (phone exports) assessed on three axes; Welch auto- and cross-spectra.

pub mod comfort;
pub mod frf;
pub mod modes;
pub mod record;
pub mod spectrum;
pub mod tune;
pub mod weighting;
