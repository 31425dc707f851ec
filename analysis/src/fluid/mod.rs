//! Energy spectrum of the in-plane flow in a fluid slice.

pub mod spectrum;
