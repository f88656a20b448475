//! What the car is: its parameters ([`vehicle`]), the spring-damper elements they assemble
//! into M, C, K and the road-input matrices ([`assembly`]), and beyond the paper the tyre
//! contact and end-stop settings ([`contact`]) with the piecewise-linear elements they switch
//! on ([`piecewise`], behind the interface in [`element`]), and the occupant of the seat
//! column on a measured floor ([`occupant`]).

pub mod assembly;
pub mod contact;
pub mod element;
pub mod occupant;
pub mod piecewise;
pub mod vehicle;
