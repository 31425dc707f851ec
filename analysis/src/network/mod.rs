//! The bond network of one frame: bonds across periodic images, clusters, percolation,
//! coordination statistics, loops, chirality and bond angles.

pub mod angles;
pub mod bonds;
pub mod chirality;
pub mod clusters;
pub mod stats;

pub use bonds::{Bond, BondGraph};
pub use clusters::Clusters;
pub use stats::{frame_stats, FrameStats};
