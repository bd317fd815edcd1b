//! Transcendental functions that give the same bits on every target.
//!
//! `f64::sin` and friends call the platform's C library natively (glibc here) and a port of musl
//! in WebAssembly; they may differ in the last bit, and a trajectory is a long chain of them. The
//! core therefore calls the pure-Rust `libm` crate through this trait, so the same scenario flies
//! the identical trajectory natively and in the browser (the determinism test compares digests).
//! `sqrt` and the arithmetic operators are exactly rounded by IEEE 754 everywhere and need no
//! wrapper.

/// Deterministic transcendental functions on f64 (`libm`), named like std's with a `d` prefix.
pub trait DetMath {
    /// sin(x).
    fn dsin(self) -> f64;
    /// cos(x).
    fn dcos(self) -> f64;
    /// (sin x, cos x).
    fn dsin_cos(self) -> (f64, f64);
    /// tan(x).
    fn dtan(self) -> f64;
    /// asin(x).
    fn dasin(self) -> f64;
    /// acos(x).
    fn dacos(self) -> f64;
    /// atan2(self, x): the angle of (x, self).
    fn datan2(self, x: f64) -> f64;
    /// eˣ.
    fn dexp(self) -> f64;
    /// ln(x).
    fn dln(self) -> f64;
    /// log₁₀(x).
    fn dlog10(self) -> f64;
    /// xʸ.
    fn dpowf(self, y: f64) -> f64;
    /// √(x² + y²) without overflow.
    fn dhypot(self, y: f64) -> f64;
    /// The error function erf(x).
    fn derf(self) -> f64;
}

impl DetMath for f64 {
    fn dsin(self) -> f64 {
        libm::sin(self)
    }
    fn dcos(self) -> f64 {
        libm::cos(self)
    }
    fn dsin_cos(self) -> (f64, f64) {
        libm::sincos(self)
    }
    fn dtan(self) -> f64 {
        libm::tan(self)
    }
    fn dasin(self) -> f64 {
        libm::asin(self)
    }
    fn dacos(self) -> f64 {
        libm::acos(self)
    }
    fn datan2(self, x: f64) -> f64 {
        libm::atan2(self, x)
    }
    fn dexp(self) -> f64 {
        libm::exp(self)
    }
    fn dln(self) -> f64 {
        libm::log(self)
    }
    fn dlog10(self) -> f64 {
        libm::log10(self)
    }
    fn dpowf(self, y: f64) -> f64 {
        libm::pow(self, y)
    }
    fn dhypot(self, y: f64) -> f64 {
        libm::hypot(self, y)
    }
    fn derf(self) -> f64 {
        libm::erf(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_std_to_an_ulp_or_two() {
        for k in 0..200 {
            let x = -7.0 + k as f64 * 0.0731;
            assert!((x.dsin() - x.sin()).abs() <= 2.0 * f64::EPSILON);
            assert!((x.dexp() - x.exp()).abs() <= 4.0 * f64::EPSILON * x.exp());
            assert!((x.datan2(1.3) - x.atan2(1.3)).abs() <= 4.0 * f64::EPSILON);
        }
    }
}
