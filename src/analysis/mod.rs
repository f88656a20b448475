//! What is computed from the model or a record: ISO 2631-1 weightings and comfort figures,
//! natural modes, frequency response and the seat-tuning map.

pub mod comfort;
pub mod frf;
pub mod modes;
pub mod tune;
pub mod weighting;
