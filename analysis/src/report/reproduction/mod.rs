//! The reproduction study's report (lammps-inputs/reproduce.sh): runs grouped by how they hold
//! their loads (partial, whole) and Re, with the colloidal gel as the reference; the paper's
//! figures with the groups overlaid in fixed colours, and comparison.md, one row per number
//! the paper states.

mod compare;
mod data;
mod figures;
mod groups;

pub use compare::comparison_markdown;
pub use data::{read, FramePoint, Mode, RunData};
pub use figures::draw;
pub use groups::{group, Group};
