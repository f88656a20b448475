//! How the equations of motion are integrated: the Newmark-β family ([`newmark`]).

pub mod newmark;
