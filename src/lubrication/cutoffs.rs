//! The gap cutoffs of the lubrication corrections, built from the fix's keywords.

use crate::params::FixParams;

/// Gap cutoffs (length): corrections act for h < outer; below inner the gap is held at inner.
/// Each mode has its own outer cutoff (the squeeze mode's is `outer`), where its correction
/// starts from zero; `LubricationCutoffs::new` gives every mode `outer` (the paper's model).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LubricationCutoffs {
    pub inner: f64,
    /// The squeeze mode's cutoff and the reach of the pair search.
    pub outer: f64,
    /// Outer cutoff of the sliding mode (Y^A), inner < sliding <= outer.
    pub sliding: f64,
    /// Outer cutoff of the rotation mode (Y^C), inner < rotation <= outer.
    pub rotation: f64,
}

impl LubricationCutoffs {
    /// One outer cutoff for all modes (the paper: inner 1e-3 d, outer dx).
    pub fn new(inner: f64, outer: f64) -> LubricationCutoffs {
        LubricationCutoffs { inner, outer, sliding: outer, rotation: outer }
    }

    /// The cutoffs of the fix's `lubrication` and `lubrication/tangential` keywords (checked
    /// there), if lubrication is on.
    pub fn of(params: &FixParams) -> Option<LubricationCutoffs> {
        let [inner, outer] = params.lubrication?;
        let [sliding, rotation] = params.lubrication_tangential.unwrap_or([outer, outer]);
        Some(LubricationCutoffs { inner, outer, sliding, rotation })
    }

    /// The logarithms ln(h_m / h) of the sliding, rotation and coupling terms at the (held)
    /// gap `h`, zero beyond each mode's cutoff. The coupling terms (Y^B: torque from sliding,
    /// force from rotation) take the smaller of the two cutoffs: the correction's resistance
    /// matrix stays symmetric and its dissipation non-negative (L_c^2 <= L_s L_r).
    pub fn logs(&self, h: f64) -> (f64, f64, f64) {
        let log = |cut: f64| (cut / h).ln().max(0.0);
        let slide = log(self.sliding);
        let spin = if self.rotation == self.sliding { slide } else { log(self.rotation) };
        (slide, spin, if self.sliding <= self.rotation { slide } else { spin })
    }
}
