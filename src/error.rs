//! The crate's one error type. Every message reaches the user as a LAMMPS error, so each
//! variant carries the wording LAMMPS users know ("Unknown fix ... keyword", "Illegal fix ...
//! command") and the fix's name is written here once, not in every message.

/// What the fix refuses, and why. The text names the keyword, value, file or step at fault.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Error {
    /// A keyword the fix does not know.
    #[error("Unknown fix lb/spinner keyword: {0}")]
    UnknownKeyword(String),
    /// The fix command's syntax: a keyword without its values, or given twice.
    #[error("Illegal fix lb/spinner command: {0}")]
    Syntax(String),
    /// A value, set-up or state the fix cannot run with (subject first: "dx must be ...").
    #[error("fix lb/spinner {0}")]
    Fix(String),
    /// A fault of the run (an unstable fluid, a NaN load, a box that moved) that every rank
    /// found at the same point, after agreeing on it: the shim stops all ranks together.
    #[error("fix lb/spinner {0}")]
    Run(String),
    /// A bug: a panic caught at the bridge, or an inconsistent call from the shim.
    #[error("fix lb/spinner internal error (please report): {0}")]
    Internal(String),
}

/// `Result` with the crate's error.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// `Error::Fix` from a format string: `fix_error!("dx must be positive, got {}", fmt_g(dx))`.
#[macro_export]
macro_rules! fix_error {
    ($($arg:tt)*) => { $crate::error::Error::Fix(format!($($arg)*)) };
}

/// A warning's text, with the fix's name.
pub fn warning(text: impl std::fmt::Display) -> String {
    format!("fix lb/spinner: {text}")
}

/// A number as C's `%g` prints it (6 significant digits, trailing zeros dropped), so messages
/// show `1e+300` rather than three hundred digits.
pub fn fmt_g(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let exponent = x.abs().log10().floor() as i32;
    let trim = |s: String| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    if !(-5..6).contains(&exponent) {
        let s = format!("{:.5e}", x);
        let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
        c_exponent(&trim(mantissa.to_string()), exp)
    } else {
        let decimals = (5 - exponent).max(0) as usize;
        trim(format!("{:.*}", decimals, x))
    }
}

/// A number with every digit it needs to be told apart from its neighbours (the shortest form
/// that reads back as the same double), as `%g` would lay it out: for limits and the values
/// checked against them, where `g` could print "0.5 < 0.5".
pub fn exact(x: f64) -> String {
    let e = if x == 0.0 || !x.is_finite() { 0 } else { x.abs().log10().floor() as i32 };
    if (-5..15).contains(&e) {
        return format!("{x}");
    }
    let s = format!("{x:e}");
    let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
    c_exponent(mantissa, exp)
}

/// `mantissa` and Rust's exponent digits `exp` ("300", "-7") as C writes them: `e+300`, `e-07`.
fn c_exponent(mantissa: &str, exp: &str) -> String {
    let e: i32 = exp.parse().unwrap_or(0);
    format!("{mantissa}e{}{:02}", if e < 0 { '-' } else { '+' }, e.abs())
}

/// `x` with `digits` significant digits, in plain or exponent notation as `%g` chooses, with
/// trailing zeros kept (table columns).
pub fn sig(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let exponent = x.abs().log10().floor() as i32;
    if exponent < -4 || exponent >= digits as i32 {
        format!("{:.*e}", digits.saturating_sub(1), x)
    } else {
        let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
        format!("{:.*}", decimals, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn g_prints_like_printf() {
        assert_eq!(fmt_g(1e300), "1e+300");
        assert_eq!(fmt_g(0.25), "0.25");
        assert_eq!(fmt_g(123456.0), "123456");
        assert_eq!(fmt_g(1234567.0), "1.23457e+06");
        assert_eq!(fmt_g(-1.5e-7), "-1.5e-07");
        assert_eq!(fmt_g(0.0001), "0.0001");
        assert_eq!(fmt_g(3.0), "3");
    }

    #[test]
    fn exact_keeps_every_digit() {
        assert_eq!(exact(0.49999999), "0.49999999");
        assert_eq!(exact(0.5), "0.5");
        assert_eq!(exact(2e300), "2e+300");
        assert_eq!(exact(1.0000000000000002), "1.0000000000000002");
        assert_eq!(exact(-2.5e-9), "-2.5e-09");
        assert_eq!(exact(0.0), "0");
    }

    #[test]
    fn messages_carry_the_fix_name_once() {
        assert_eq!(Error::UnknownKeyword("foo".into()).to_string(), "Unknown fix lb/spinner keyword: foo");
        assert_eq!(fix_error!("dx must be positive").to_string(), "fix lb/spinner dx must be positive");
    }
}
