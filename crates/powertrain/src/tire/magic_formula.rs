//! The PAC2002 (MF 5.2) pure longitudinal Magic Formula (module doc of [`crate::tire`], γ = 0):
//! the coefficients [`MfLongitudinal`] read from a `.tir` file, the steady-state force Fx0 and its
//! derivatives, the slip stiffness, the relaxation length and the effective rolling radius.

use super::tir::{TirError, TirFile};
use crate::math::{atan, exp, sin, sin_cos};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The side of the vehicle the tire is mounted on. The longitudinal force is symmetric, so it
/// does not change Fx; it documents the data set (TYRESIDE) and would mirror lateral behaviour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Side {
    Left,
    Right,
}

/// εx in `Bx = Kx/(Cx·Dx + εx)` (N): keeps Bx finite at zero load.
pub const EPS_X: f64 = 1e-6;
/// Camber angle: the block is for straight-line driving, γ = 0.
const GAMMA: f64 = 0.0;

/// PAC2002 (MF 5.2) coefficients of the pure longitudinal force, with the tire data the
/// transient element needs. Field names are the `.tir` keys in lower case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MfLongitudinal {
    pub side: Side,
    /// Nominal load FNOMIN (N).
    pub fnomin: f64,
    /// Unloaded radius R0 (m).
    pub unloaded_radius: f64,
    pub pcx1: f64,
    pub pdx1: f64,
    pub pdx2: f64,
    pub pdx3: f64,
    pub pex1: f64,
    pub pex2: f64,
    pub pex3: f64,
    pub pex4: f64,
    pub pkx1: f64,
    pub pkx2: f64,
    pub pkx3: f64,
    pub phx1: f64,
    pub phx2: f64,
    pub pvx1: f64,
    pub pvx2: f64,
    pub ptx1: f64,
    pub ptx2: f64,
    pub ptx3: f64,
    /// Low-speed damping (s/m): k_Vlow0 = PTX4·C_Fκ (see the module doc); 0.1 when absent.
    pub ptx4: f64,
    pub lfzo: f64,
    pub lcx: f64,
    pub lmux: f64,
    pub lex: f64,
    pub lkx: f64,
    pub lhx: f64,
    pub lvx: f64,
    pub lsgkp: f64,
    /// VXLOW (m/s): below it the low-speed damping acts and the shifts fade; 1 m/s when absent.
    pub vxlow: f64,
    /// Valid slip range [KPUMIN, KPUMAX]; the element's deflection limit. ±1.5 when absent.
    pub kpumin: f64,
    pub kpumax: f64,
    /// Maximum load FZMAX (N) the element evaluates the formula at; unlimited when absent.
    pub fzmax: f64,
    /// VERTICAL_STIFFNESS Cz (N/m), for the effective rolling radius.
    pub vertical_stiffness: Option<f64>,
    pub dreff: Option<f64>,
    pub breff: Option<f64>,
    pub freff: Option<f64>,
}

/// The load-dependent coefficients of the formula at one F_z: SHx, Cx, Dx, the load part of
/// Ex, Bx, SVx and the slip stiffness Kx.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct MfLoad {
    shx: f64,
    cx: f64,
    dx: f64,
    ex0: f64,
    bx: f64,
    svx: f64,
    pub(super) kxs: f64,
}

/// One evaluation of the formula: the force, ∂F/∂κ, and ∂F/∂s for the shift factor s.
#[derive(Clone, Copy, Debug)]
pub(super) struct MfPoint {
    pub(super) f: f64,
    pub(super) dfdk: f64,
    pub(super) dfds: f64,
}

#[inline]
pub(super) fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

impl MfLongitudinal {
    /// Reads the coefficients from a property file. Required: FNOMIN [VERTICAL],
    /// UNLOADED_RADIUS [DIMENSION], PCX1 PDX1-3 PEX1-4 PKX1-3 PHX1-2 PVX1-2 PTX1-3
    /// [LONGITUDINAL_COEFFICIENTS]. Optional with defaults: the scale factors
    /// [SCALING_COEFFICIENTS] (1, as in MF-Tyre), PTX4 (0.1 s/m), VXLOW [MODEL] (1 m/s),
    /// KPUMIN/KPUMAX [LONG_SLIP_RANGE] (∓1.5), FZMAX [VERTICAL_FORCE_RANGE] (none),
    /// VERTICAL_STIFFNESS, DREFF, BREFF, FREFF [VERTICAL], TYRESIDE [MODEL] ('LEFT').
    pub fn from_tir(t: &TirFile) -> Result<MfLongitudinal, TirError> {
        const L: &str = "LONGITUDINAL_COEFFICIENTS";
        const S: &str = "SCALING_COEFFICIENTS";
        const V: &str = "VERTICAL";
        let n = |k: &str| t.number(L, k);
        let scale = |k: &str| t.number_or(S, k, 1.0);
        let side = match t.get("MODEL", "TYRESIDE") {
            None => Side::Left,
            Some(s) if s.eq_ignore_ascii_case("left") => Side::Left,
            Some(s) if s.eq_ignore_ascii_case("right") => Side::Right,
            Some(s) => return Err(t.error_at("MODEL", "TYRESIDE", format!("'{s}' is neither 'LEFT' nor 'RIGHT'"))),
        };
        let mf = MfLongitudinal {
            side,
            fnomin: t.number(V, "FNOMIN")?,
            unloaded_radius: t.number("DIMENSION", "UNLOADED_RADIUS")?,
            pcx1: n("PCX1")?,
            pdx1: n("PDX1")?,
            pdx2: n("PDX2")?,
            pdx3: n("PDX3")?,
            pex1: n("PEX1")?,
            pex2: n("PEX2")?,
            pex3: n("PEX3")?,
            pex4: n("PEX4")?,
            pkx1: n("PKX1")?,
            pkx2: n("PKX2")?,
            pkx3: n("PKX3")?,
            phx1: n("PHX1")?,
            phx2: n("PHX2")?,
            pvx1: n("PVX1")?,
            pvx2: n("PVX2")?,
            ptx1: n("PTX1")?,
            ptx2: n("PTX2")?,
            ptx3: n("PTX3")?,
            ptx4: t.number_or(L, "PTX4", 0.1)?,
            lfzo: scale("LFZO")?,
            lcx: scale("LCX")?,
            lmux: scale("LMUX")?,
            lex: scale("LEX")?,
            lkx: scale("LKX")?,
            lhx: scale("LHX")?,
            lvx: scale("LVX")?,
            lsgkp: scale("LSGKP")?,
            vxlow: t.number_or("MODEL", "VXLOW", 1.0)?,
            kpumin: t.number_or("LONG_SLIP_RANGE", "KPUMIN", -1.5)?,
            kpumax: t.number_or("LONG_SLIP_RANGE", "KPUMAX", 1.5)?,
            fzmax: t.number_or("VERTICAL_FORCE_RANGE", "FZMAX", f64::INFINITY)?,
            vertical_stiffness: t.number_opt(V, "VERTICAL_STIFFNESS")?,
            dreff: t.number_opt(V, "DREFF")?,
            breff: t.number_opt(V, "BREFF")?,
            freff: t.number_opt(V, "FREFF")?,
        };
        let check = |ok: bool, sec: &str, key: &str, v: f64, what: &str| -> Result<(), TirError> {
            if ok {
                Ok(())
            } else {
                Err(t.error_at(sec, key, format!("{v} {what}")))
            }
        };
        check(mf.fnomin > 0.0, V, "FNOMIN", mf.fnomin, "must be positive")?;
        check(mf.unloaded_radius > 0.0, "DIMENSION", "UNLOADED_RADIUS", mf.unloaded_radius, "must be positive")?;
        check(mf.lfzo > 0.0, S, "LFZO", mf.lfzo, "must be positive")?;
        check(mf.pcx1 * mf.lcx > 0.0, L, "PCX1", mf.pcx1, "must be positive (shape factor Cx = PCX1·LCX)")?;
        check(mf.pdx1 * mf.lmux > 0.0, L, "PDX1", mf.pdx1, "must be positive (friction at nominal load)")?;
        check(mf.pkx1 * mf.lkx > 0.0, L, "PKX1", mf.pkx1, "must be positive (slip stiffness at nominal load)")?;
        check(mf.ptx1 * mf.lsgkp > 0.0, L, "PTX1", mf.ptx1, "must be positive (relaxation length at nominal load)")?;
        check(mf.ptx4 >= 0.0, L, "PTX4", mf.ptx4, "must not be negative (low-speed damping)")?;
        check(mf.vxlow >= 0.0, "MODEL", "VXLOW", mf.vxlow, "must not be negative")?;
        check(mf.kpumin < 0.0, "LONG_SLIP_RANGE", "KPUMIN", mf.kpumin, "must be negative")?;
        check(mf.kpumax > 0.0, "LONG_SLIP_RANGE", "KPUMAX", mf.kpumax, "must be positive")?;
        check(mf.fzmax > 0.0, "VERTICAL_FORCE_RANGE", "FZMAX", mf.fzmax, "must be positive")?;
        if let Some(cz) = mf.vertical_stiffness {
            check(cz > 0.0, V, "VERTICAL_STIFFNESS", cz, "must be positive")?;
        }
        Ok(mf)
    }

    /// Loads the coefficients from a `.tir` file.
    pub fn load(path: &Path) -> Result<MfLongitudinal, String> {
        let t = TirFile::load(path)?;
        MfLongitudinal::from_tir(&t).map_err(|e| e.to_string())
    }

    pub fn with_side(mut self, side: Side) -> MfLongitudinal {
        self.side = side;
        self
    }

    /// Scaled nominal load Fz0' = LFZO·FNOMIN (N).
    #[inline]
    pub fn fz0(&self) -> f64 {
        self.lfzo * self.fnomin
    }

    /// Normalised load increment dfz = (Fz − Fz0')/Fz0'.
    #[inline]
    pub fn dfz(&self, fz: f64) -> f64 {
        (fz - self.fz0()) / self.fz0()
    }

    /// The coefficients of the formula that depend on the load only (one evaluation per load).
    #[inline]
    pub(super) fn at_load(&self, fz: f64) -> MfLoad {
        let dfz = self.dfz(fz);
        let shx = (self.phx1 + self.phx2 * dfz) * self.lhx;
        let cx = self.pcx1 * self.lcx;
        let mux = (self.pdx1 + self.pdx2 * dfz) * (1.0 - self.pdx3 * GAMMA * GAMMA) * self.lmux;
        let dx = mux * fz;
        let ex0 = self.pex1 + self.pex2 * dfz + self.pex3 * dfz * dfz;
        let kxs = fz * (self.pkx1 + self.pkx2 * dfz) * exp(self.pkx3 * dfz) * self.lkx;
        let bx = kxs / (cx * dx + EPS_X);
        let svx = fz * (self.pvx1 + self.pvx2 * dfz) * self.lvx * self.lmux;
        MfLoad { shx, cx, dx, ex0, bx, svx, kxs }
    }

    /// Ex at the shifted slip κx (piecewise constant in κx through sgn(κx)).
    #[inline]
    fn ex(&self, l: &MfLoad, kx: f64) -> f64 {
        (l.ex0 * (1.0 - self.pex4 * sgn(kx)) * self.lex).min(1.0)
    }

    /// The force alone at slip κ, with both shifts multiplied by `shift`.
    #[inline]
    pub(super) fn force_at(&self, l: &MfLoad, kappa: f64, shift: f64) -> f64 {
        let kx = kappa + shift * l.shx;
        let ex = self.ex(l, kx);
        let x = l.bx * kx;
        let y = x - ex * (x - atan(x));
        let th = l.cx * atan(y);
        l.dx * sin(th) + shift * l.svx
    }

    /// The force and its derivatives at slip κ, with both shifts multiplied by `shift`.
    #[inline]
    pub(super) fn point_at(&self, l: &MfLoad, kappa: f64, shift: f64) -> MfPoint {
        let kx = kappa + shift * l.shx;
        let ex = self.ex(l, kx);
        let x = l.bx * kx;
        let y = x - ex * (x - atan(x));
        let th = l.cx * atan(y);
        let (sn, cs) = sin_cos(th);
        let f = l.dx * sn + shift * l.svx;
        let dy = l.bx * (1.0 - ex * x * x / (1.0 + x * x));
        let dfdk = l.dx * cs * l.cx / (1.0 + y * y) * dy;
        MfPoint { f, dfdk, dfds: dfdk * l.shx + l.svx }
    }

    /// The formula with both shifts SHx, SVx multiplied by `shift` (1: PAC2002).
    fn point(&self, kappa: f64, fz: f64, shift: f64) -> MfPoint {
        self.point_at(&self.at_load(fz), kappa, shift)
    }

    /// Steady-state longitudinal force Fx0(κ, Fz) (N): exactly the PAC2002 formula (γ = 0).
    pub fn fx0(&self, kappa: f64, fz: f64) -> f64 {
        self.point(kappa, fz, 1.0).f
    }

    /// ∂Fx0/∂κ (N), analytic (Ex is piecewise constant in κ through sgn(κx)).
    pub fn dfx_dkappa(&self, kappa: f64, fz: f64) -> f64 {
        self.point(kappa, fz, 1.0).dfdk
    }

    /// Slip stiffness Kx = C_Fκ (N per unit slip).
    pub fn slip_stiffness(&self, fz: f64) -> f64 {
        let dfz = self.dfz(fz);
        fz * (self.pkx1 + self.pkx2 * dfz) * exp(self.pkx3 * dfz) * self.lkx
    }

    /// Longitudinal relaxation length σκ (m).
    pub fn relaxation_length(&self, fz: f64) -> f64 {
        let dfz = self.dfz(fz);
        fz * (self.ptx1 + self.ptx2 * dfz) * exp(-self.ptx3 * dfz) * (self.unloaded_radius / self.fz0()) * self.lsgkp
    }

    /// The slip κ0 at which Fx0(κ0, Fz) = 0 (≈ −SHx − SVx/Kx), by Newton's method from −SHx.
    pub fn zero_force_slip(&self, fz: f64) -> f64 {
        self.zero_force_slip_at(&self.at_load(fz))
    }

    pub(super) fn zero_force_slip_at(&self, l: &MfLoad) -> f64 {
        let mut k = -l.shx;
        for _ in 0..20 {
            let p = self.point_at(l, k, 1.0);
            if p.dfdk.is_nan() || p.dfdk <= 0.0 {
                break;
            }
            let step = p.f / p.dfdk;
            k -= step;
            if step.abs() <= 1e-15 {
                break;
            }
        }
        k
    }

    /// Effective rolling radius r_e (m) at load Fz (see the module doc).
    pub fn effective_rolling_radius(&self, fz: f64) -> f64 {
        let r0 = self.unloaded_radius;
        let fz = fz.max(0.0);
        match (self.vertical_stiffness, self.dreff, self.breff, self.freff) {
            (Some(cz), Some(d), Some(b), Some(f)) => {
                let rho_fz0 = self.fz0() / cz;
                let rho_d = fz / self.fz0();
                r0 - rho_fz0 * (d * atan(b * rho_d) + f * rho_d)
            }
            (Some(cz), ..) => r0 - fz / (3.0 * cz),
            _ => r0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{MfLongitudinal, Side};

    #[test]
    fn shift_derivative_matches_finite_difference() {
        let mf = MfLongitudinal {
            side: Side::Left,
            fnomin: 35000.0,
            unloaded_radius: 0.548,
            pcx1: 1.7204,
            pdx1: 0.77751,
            pdx2: -0.24431,
            pdx3: -0.00015908,
            pex1: 0.46659,
            pex2: 0.393,
            pex3: 0.076024,
            pex4: 2.6509e-6,
            pkx1: 14.848,
            pkx2: -9.8161,
            pkx3: 0.15818,
            phx1: -0.00088873,
            phx2: -0.00067818,
            pvx1: -5.5714e-7,
            pvx2: 6.2972e-6,
            ptx1: 1.5,
            ptx2: 1.4,
            ptx3: 1.0,
            ptx4: 0.1,
            lfzo: 1.0,
            lcx: 1.0,
            lmux: 1.0,
            lex: 1.0,
            lkx: 1.0,
            lhx: 1.0,
            lvx: 1.0,
            lsgkp: 1.0,
            vxlow: 1.0,
            kpumin: -1.5,
            kpumax: 1.5,
            fzmax: 78750.0,
            vertical_stiffness: Some(1e6),
            dreff: Some(0.5),
            breff: Some(3.5),
            freff: Some(-0.005),
        };
        for &(k, fz, s) in &[(0.03, 40e3, 0.3), (-0.2, 20e3, 0.7), (0.5, 67e3, 0.5)] {
            let h = 1e-6;
            let fd = (mf.point(k, fz, s + h).f - mf.point(k, fz, s - h).f) / (2.0 * h);
            let an = mf.point(k, fz, s).dfds;
            assert!((fd - an).abs() <= 1e-6 * an.abs().max(1.0), "{fd} vs {an}");
        }
        assert!((mf.effective_rolling_radius(67e3) - 0.5234).abs() < 5e-4);
    }
}
