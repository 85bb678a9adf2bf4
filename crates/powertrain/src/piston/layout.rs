//! Crank and cylinder layout ([`Layout`], [`CylinderPlace`]): throw angles, banks and the firing
//! order, and the firing delays checked against the crank geometry.

use super::{DEG, FOUR_PI};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Where a cylinder sits: its crank throw (0-based) and its bank angle (rad).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CylinderPlace {
    pub throw: usize,
    pub bank: f64,
}

/// Crank and cylinder layout.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Layout {
    /// Angular position of each throw at crank angle 0 (rad), front to rear.
    pub throw_angles: Vec<f64>,
    /// Cylinders 1..n (numbered as the firing order refers to them).
    pub cylinders: Vec<CylinderPlace>,
    /// Firing order (1-based cylinder numbers), equal firing intervals of 4π/n.
    pub firing_order: Vec<usize>,
}

impl Layout {
    /// The default V8: 90° V, cross-plane crank, firing order 1-2-7-3-4-5-6-8 (module doc).
    pub fn v8_crossplane() -> Layout {
        let throw_angles = vec![0.0, 90.0 * DEG, 270.0 * DEG, 180.0 * DEG];
        let cylinders =
            (0..8).map(|c| CylinderPlace { throw: c / 2, bank: if c % 2 == 0 { 0.0 } else { 90.0 * DEG } }).collect();
        Layout { throw_angles, cylinders, firing_order: vec![1, 2, 7, 3, 4, 5, 6, 8] }
    }

    /// An inline engine with the throws at the given angles (deg), one cylinder per throw.
    pub fn inline(throw_angles_deg: &[f64], firing_order: &[usize]) -> Layout {
        Layout {
            throw_angles: throw_angles_deg.iter().map(|a| a * DEG).collect(),
            cylinders: (0..throw_angles_deg.len()).map(|k| CylinderPlace { throw: k, bank: 0.0 }).collect(),
            firing_order: firing_order.to_vec(),
        }
    }

    /// Crank angle (mod 2π) at which cylinder c (0-based) is at a TDC: its throw points along
    /// its bank, bank − throw angle.
    pub fn tdc_angle(&self, c: usize) -> f64 {
        let p = self.cylinders[c];
        (p.bank - self.throw_angles[p.throw]).rem_euclid(2.0 * PI)
    }

    /// Firing delays δ_c (rad, 0-based cylinder index) after the first cylinder of the firing
    /// order, checked against the crank geometry: each must be one of the cylinder's TDCs.
    pub fn firing_delays(&self) -> Result<Vec<f64>, String> {
        let n = self.cylinders.len();
        if n == 0 {
            return Err("piston layout: no cylinders".into());
        }
        if self.throw_angles.is_empty() {
            return Err("piston layout: no crank throws".into());
        }
        for (c, p) in self.cylinders.iter().enumerate() {
            if p.throw >= self.throw_angles.len() {
                return Err(format!(
                    "piston layout: cylinder {} sits on throw {} of {}",
                    c + 1,
                    p.throw + 1,
                    self.throw_angles.len()
                ));
            }
        }
        let mut seen = vec![false; n];
        if self.firing_order.len() != n {
            return Err(format!(
                "piston layout: the firing order names {} cylinders, the engine has {n}",
                self.firing_order.len()
            ));
        }
        for &c in &self.firing_order {
            if c == 0 || c > n || seen[c - 1] {
                return Err(format!(
                    "piston layout: firing order {:?} must name each cylinder 1..{n} once",
                    self.firing_order
                ));
            }
            seen[c - 1] = true;
        }
        let first = self.firing_order[0] - 1;
        let base = self.tdc_angle(first);
        let mut delays = vec![0.0; n];
        for (pos, &c) in self.firing_order.iter().enumerate() {
            let d = pos as f64 * FOUR_PI / n as f64;
            let expect = (base + d).rem_euclid(2.0 * PI);
            let tdc = self.tdc_angle(c - 1);
            let off = (expect - tdc).rem_euclid(2.0 * PI);
            if off.min(2.0 * PI - off) > 1e-6 {
                return Err(format!(
                    "piston layout: cylinder {c} is number {} in the firing order, due to fire at {:.1}° crank, but its crank throw and bank put its TDC at {:.1}° (mod 360°)",
                    pos + 1,
                    (base + d) / DEG,
                    tdc / DEG
                ));
            }
            delays[c - 1] = d;
        }
        Ok(delays)
    }
}

#[cfg(test)]
mod tests {
    use super::Layout;
    use std::f64::consts::PI;

    #[test]
    fn default_v8_layout_fires_every_90_degrees() {
        let d = Layout::v8_crossplane().firing_delays().unwrap();
        let mut s = d.clone();
        s.sort_by(|a, b| a.partial_cmp(b).unwrap());
        for (k, v) in s.iter().enumerate() {
            assert!((v - k as f64 * PI / 2.0).abs() < 1e-12);
        }
    }
}
