//! How the equations of motion are integrated: the Newmark-β family for linear systems
//! ([`newmark`]) and for piecewise-linear ones, switches located inside the step
//! ([`nonlinear`]).

pub mod newmark;
pub mod nonlinear;
