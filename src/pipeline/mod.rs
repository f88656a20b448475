//! Running the model: a scenario (road, speed, step), the run loop that hands each row to an
//! observer, the stored and streamed results, the paper's study, and the thread map they share.

pub mod parallel;
pub mod response;
pub mod scenario;
pub mod simulate;
pub mod study;
