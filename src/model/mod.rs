//! What the car is: its parameters ([`vehicle`]), its tyre contact and end stops
//! ([`contact`]), and the spring-damper elements they assemble into M, C, K and the
//! road-input matrices ([`assembly`]).

pub mod assembly;
pub mod contact;
pub mod vehicle;
