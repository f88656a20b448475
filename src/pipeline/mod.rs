//! Running the model: a scenario (road, speed, step), its plan and refusals, the prepared run
//! (built once), the run loops that hand each row to an observer, the stored, streamed and
//! summarised results, the paper's study, the tuning map's runs, and the thread map they share.

mod forces;
mod linear;
pub mod parallel;
mod piecewise;
pub mod plan;
pub mod prepared;
pub mod response;
pub mod row;
pub mod scenario;
pub mod simulate;
pub mod study;
pub mod summary;
pub mod tune;
