//! Pair distribution function, static structure factor and surface gaps in the plane.

pub mod gaps;
pub mod gr;
pub mod sk;
