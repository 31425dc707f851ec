//! The two choices of a PSM scheme: the solid collision operator and its weighting.

/// Which solid collision operator a partially saturated node uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolidOperator {
    /// Superposition operator (the paper's; Owen, Leonardi & Feng 2011, eq. 30 with
    /// `Omega^s_i = f^eq_i(rho,u_s) - f_i + (1 - 1/tau)(f_i - f^eq_i(rho,u))`).
    Superposition,
    /// Original non-equilibrium bounce-back operator of Noble & Torczynski (1998), eq. 9:
    /// `Omega^s_i = f_{-i} - f^eq_{-i}(rho,u) + f^eq_i(rho,u_s) - f_i`.
    NonEquilibriumBounceBack,
}

/// The weighting `B(eps, tau)` of the solid operator in a partially saturated node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Weighting {
    /// Noble & Torczynski (1998), eq. 8: `B = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2))`.
    NobleTorczynski,
    /// The linear choice `B = eps` (the paper's; the default).
    SolidFraction,
}
