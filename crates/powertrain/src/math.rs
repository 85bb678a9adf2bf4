//! The transcendental functions the physics uses, from the pure-Rust `libm` crate (a port of
//! musl's, maintained with Rust's compiler-builtins) instead of the platform's C library.
//!
//! Why: `f64::exp`, `sin`, `powf`, ... call the C library of the system the FMU is loaded
//! on (glibc, msvcrt, Apple's libm), and those round differently in the last bits. Through this
//! module every platform computes the same bits, so an FMU gives bit-identical results on
//! Linux and Windows, an FMU state saved on one continues identically on the other, and a
//! result does not change with the glibc version of a cluster node. `sqrt`, `powi`, `abs`,
//! `floor` and `%` stay as they are: they are exactly rounded (or exact) everywhere.
//! clippy.toml forbids the `f64` methods these replace.

/// e^x.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// x^y.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// sin x.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos x.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// (sin x, cos x).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// arctan x.
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

/// The natural logarithm of x.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{E, FRAC_PI_4, PI};

    /// Exact points and identities, to the last bit or a few ulps; the point is the source of
    /// the bits, not new mathematics.
    #[test]
    fn values_and_identities() {
        assert_eq!(exp(0.0), 1.0);
        assert!((exp(1.0) - E).abs() <= f64::EPSILON * E);
        assert_eq!(powf(2.0, 10.0), 1024.0);
        assert_eq!(powf(9.0, 0.5), 3.0);
        assert_eq!(sin(0.0), 0.0);
        assert_eq!(cos(0.0), 1.0);
        assert!((atan(1.0) - FRAC_PI_4).abs() <= f64::EPSILON);
        assert!((ln(E) - 1.0).abs() <= f64::EPSILON);
        for k in 0..100 {
            let x = -7.0 + 0.1413 * k as f64;
            let (s, c) = sin_cos(x);
            assert_eq!((s, c), (sin(x), cos(x)));
            assert!((s * s + c * c - 1.0).abs() < 4.0 * f64::EPSILON);
            assert!((sin(x + PI) + s).abs() < 1e-14);
            assert!((ln(exp(x)) - x).abs() < 1e-14 * x.abs().max(1.0));
        }
    }
}
