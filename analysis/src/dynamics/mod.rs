//! Mean squared displacement and cluster rotation.

pub mod msd;
pub mod rotation;
