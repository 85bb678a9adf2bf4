//! Steady-state Magic Formula against the PAC2002 formula computed here, independently, from the
//! coefficients of the reference `.tir` file (read with the crate's parser).
#![allow(clippy::disallowed_methods, reason = "closed-form references and test signals may use the platform's libm")]

use powertrain::tire::{MfLongitudinal, Side, TirFile};
use std::path::PathBuf;

fn tir_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles/315_80R22.5_pac2002.tir")
}

/// PAC2002 pure longitudinal force, written out from the Adams/Tire PAC2002 documentation and
/// Pacejka (2006) §4.3.2, γ = 0.
fn fx0_reference(t: &TirFile, kappa: f64, fz: f64) -> f64 {
    let l = |k: &str| t.number("LONGITUDINAL_COEFFICIENTS", k).unwrap();
    let s = |k: &str| t.number("SCALING_COEFFICIENTS", k).unwrap();
    let fz0 = s("LFZO") * t.number("VERTICAL", "FNOMIN").unwrap();
    let dfz = (fz - fz0) / fz0;
    let shx = (l("PHX1") + l("PHX2") * dfz) * s("LHX");
    let kx = kappa + shx;
    let cx = l("PCX1") * s("LCX");
    let mux = (l("PDX1") + l("PDX2") * dfz) * s("LMUX");
    let dx = mux * fz;
    let sg = if kx > 0.0 {
        1.0
    } else if kx < 0.0 {
        -1.0
    } else {
        0.0
    };
    let ex = ((l("PEX1") + l("PEX2") * dfz + l("PEX3") * dfz * dfz) * (1.0 - l("PEX4") * sg) * s("LEX")).min(1.0);
    let kxk = fz * (l("PKX1") + l("PKX2") * dfz) * (l("PKX3") * dfz).exp() * s("LKX");
    let bx = kxk / (cx * dx + 1e-6);
    let svx = fz * (l("PVX1") + l("PVX2") * dfz) * s("LVX") * s("LMUX");
    dx * (cx * (bx * kx - ex * (bx * kx - (bx * kx).atan())).atan()).sin() + svx
}

fn load() -> (TirFile, MfLongitudinal) {
    let t = TirFile::load(&tir_path()).unwrap();
    let mf = MfLongitudinal::from_tir(&t).unwrap();
    (t, mf)
}

#[test]
fn fx0_equals_the_pac2002_formula_on_a_grid() {
    let (t, mf) = load();
    let mut n = 0;
    for fz in [10e3, 35e3, 67e3] {
        for i in -50..=50 {
            let kappa = i as f64 * 0.01;
            let a = mf.fx0(kappa, fz);
            let b = fx0_reference(&t, kappa, fz);
            assert!((a - b).abs() <= 1e-9 * b.abs(), "Fz {fz} κ {kappa}: {a} vs {b}");
            n += 1;
        }
    }
    assert_eq!(n, 303);
}

#[test]
fn curve_has_the_expected_shape() {
    let (_, mf) = load();
    for fz in [10e3, 35e3, 67e3] {
        // Driving force positive, braking negative, peak near μ·Fz.
        assert!(mf.fx0(0.1, fz) > 0.0 && mf.fx0(-0.1, fz) < 0.0);
        let peak = (1..=500).map(|i| mf.fx0(i as f64 * 0.001, fz)).fold(0.0, f64::max);
        let dfz = mf.dfz(fz);
        let mu = mf.pdx1 + mf.pdx2 * dfz;
        assert!((peak - mu * fz).abs() < 1e-3 * mu * fz, "Fz {fz}: peak {peak} vs D {}", mu * fz);
    }
}

#[test]
fn analytic_derivative_matches_finite_differences() {
    let (_, mf) = load();
    for fz in [10e3, 35e3, 67e3] {
        for i in -50..=50 {
            let kappa = i as f64 * 0.01 + 0.003; // keep away from the sgn(κx) kink of Ex at κx = 0
            let h = 1e-6;
            let fd = (mf.fx0(kappa + h, fz) - mf.fx0(kappa - h, fz)) / (2.0 * h);
            let an = mf.dfx_dkappa(kappa, fz);
            let scale = mf.slip_stiffness(fz);
            assert!((fd - an).abs() <= 1e-7 * scale, "Fz {fz} κ {kappa}: {an} vs fd {fd}");
        }
    }
}

#[test]
fn slip_stiffness_relaxation_length_and_radius() {
    let (_, mf) = load();
    // At the nominal load dfz = 0: Kx = Fz·PKX1, σκ = PTX1·R0.
    assert!((mf.slip_stiffness(35e3) - 35e3 * 14.848).abs() < 1e-6);
    assert!((mf.relaxation_length(35e3) - 1.5 * 0.548).abs() < 1e-12);
    // Slope at κx = 0 is Bx·Cx·Dx = Kx up to εx.
    let k0 = -(mf.phx1 + mf.phx2 * mf.dfz(67e3));
    assert!((mf.dfx_dkappa(k0 + 1e-12, 67e3) / mf.slip_stiffness(67e3) - 1.0).abs() < 1e-9);
    let dfz = mf.dfz(67e3);
    let sigma = 67e3 * (1.5 + 1.4 * dfz) * (-dfz).exp() * 0.548 / 35e3;
    assert!((mf.relaxation_length(67e3) - sigma).abs() < 1e-12);
    // MF 5.2 effective rolling radius: ≈ 0.52 m under 67 kN (spec), 0.548 m unloaded.
    let re = mf.effective_rolling_radius(67e3);
    let rho = 35e3 / 1e6;
    let expect = 0.548 - rho * (0.5 * (3.5 * 67e3 / 35e3_f64).atan() - 0.005 * 67e3 / 35e3);
    assert!((re - expect).abs() < 1e-12 && (re - 0.52).abs() < 0.005, "{re}");
    assert_eq!(mf.effective_rolling_radius(0.0), 0.548);
    assert_eq!(mf.side, Side::Left);
    assert_eq!(mf.clone().with_side(Side::Right).fx0(0.1, 35e3), mf.fx0(0.1, 35e3));
}
