//! Cylinder and crank geometry ([`Geometry`]): the slider-crank kinematics x(θ), x'(θ), x''(θ)
//! and the cylinder volume V(θ) (module doc of [`crate::piston`], "Slider-crank kinematics").

use super::params::PARAMS;
use crate::math::{cos, sin, sin_cos};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Cylinder and crank geometry (m).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Geometry {
    pub bore: f64,
    pub stroke: f64,
    pub rod: f64,
    pub compression_ratio: f64,
}

impl Geometry {
    pub fn crank_radius(&self) -> f64 {
        0.5 * self.stroke
    }
    pub fn lambda(&self) -> f64 {
        self.crank_radius() / self.rod
    }
    pub fn area(&self) -> f64 {
        0.25 * PI * self.bore * self.bore
    }
    /// Swept volume of one cylinder (m³).
    pub fn swept_volume(&self) -> f64 {
        self.area() * self.stroke
    }
    pub fn clearance_volume(&self) -> f64 {
        self.swept_volume() / (self.compression_ratio - 1.0)
    }
    /// Piston travel from TDC x(θ) (m).
    pub fn x(&self, theta: f64) -> f64 {
        let (r, l, lam) = (self.crank_radius(), self.rod, self.lambda());
        let s = (1.0 - lam * lam * sin(theta).powi(2)).sqrt();
        r * (1.0 - cos(theta)) + l * (1.0 - s)
    }
    /// dx/dθ (m/rad).
    #[inline]
    pub fn dx(&self, theta: f64) -> f64 {
        let (r, lam) = (self.crank_radius(), self.lambda());
        let (sn, cs) = sin_cos(theta);
        let s = (1.0 - lam * lam * sn * sn).sqrt();
        r * sn * (1.0 + lam * cs / s)
    }
    /// d²x/dθ² (m/rad²).
    #[inline]
    pub fn ddx(&self, theta: f64) -> f64 {
        let (r, lam) = (self.crank_radius(), self.lambda());
        let (sn, cs) = sin_cos(theta);
        let s = (1.0 - lam * lam * sn * sn).sqrt();
        r * cs + r * lam * ((cs * cs - sn * sn) / s + lam * lam * sn * sn * cs * cs / (s * s * s))
    }
    /// Cylinder volume V(θ) (m³).
    pub fn volume(&self, theta: f64) -> f64 {
        self.clearance_volume() + self.area() * self.x(theta)
    }
    pub(super) fn validate(&self) -> Result<(), String> {
        for (n, v) in [
            ("bore", self.bore),
            ("stroke", self.stroke),
            ("rod", self.rod),
            ("compression_ratio", self.compression_ratio),
        ] {
            crate::params::spec(PARAMS, n).check(v)?;
        }
        if self.rod <= self.crank_radius() {
            return Err(format!(
                "piston: rod length {} m must exceed the crank radius {} m",
                self.rod,
                self.crank_radius()
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::Geometry;
    use std::f64::consts::PI;

    #[test]
    fn kinematics_derivatives_match_finite_differences() {
        let g = Geometry { bore: 0.12, stroke: 0.14, rod: 0.24, compression_ratio: 17.0 };
        for i in 0..100 {
            let th = i as f64 * 0.0731;
            let d = 1e-6;
            assert!((g.dx(th) - (g.x(th + d) - g.x(th - d)) / (2.0 * d)).abs() < 1e-8);
            assert!((g.ddx(th) - (g.dx(th + d) - g.dx(th - d)) / (2.0 * d)).abs() < 1e-7);
        }
        assert!(g.x(0.0).abs() < 1e-15 && (g.x(PI) - 0.14).abs() < 1e-12);
    }
}
