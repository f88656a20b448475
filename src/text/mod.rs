//! Text files as they arrive: CSV tokenising shared by every reader of the engine (measured
//! road profiles, accelerometer records).

pub mod sheet;
