//! Pair distribution function and static structure factor in the plane.

pub mod gr;
pub mod sk;
