//! The tire as a network element: transient slip, standstill, a driven wheel, the low-speed
//! damping, the energy audit, and the analytic Jacobian against finite differences.
#![allow(clippy::disallowed_methods, reason = "closed-form references and test signals may use the platform's libm")]

use powertrain::solver::{ElemEval, ElemJac, ElemState, ElementPhysics};
use powertrain::tire::{MfLongitudinal, TireElement};
use powertrain::{Method, Network, NetworkBuilder, Ports};
use std::path::PathBuf;

fn mf() -> MfLongitudinal {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles/315_80R22.5_pac2002.tir");
    MfLongitudinal::load(&p).unwrap()
}

/// The tire at load `fz` with the loaded rolling radius at that load.
fn tire_at(fz: f64) -> TireElement {
    let mf = mf();
    TireElement::new(0, 1, mf.effective_rolling_radius(fz), mf).with_load(fz)
}

fn tire(net: &Network, e: usize) -> &TireElement {
    TireElement::from_element(net.element(e)).unwrap()
}

/// Wheel, vehicle body and the tire between them; returns (network, wheel, vehicle, tire, drive).
fn wheel_on_vehicle(
    j: f64,
    m: f64,
    fz: f64,
    r_e: Option<f64>,
    v0: f64,
    slip0: f64,
    h: f64,
) -> (Network, usize, usize, usize, usize) {
    let mut b = NetworkBuilder::new();
    let mut t = tire_at(fz);
    if let Some(r) = r_e {
        t = t.with_rolling_radius(r);
    }
    let r = t.rolling_radius();
    let wheel = b.body("wheel", j, (v0 + slip0) / r, 0.0);
    let veh = b.body("vehicle", m, v0, 0.0);
    assert_eq!((wheel, veh), (0, 1));
    let te = b.block("tire", t, 0.0);
    let drive = b.torque("drive", Ports::one(wheel, 1.0));
    (b.build(h, Method::Implicit { order: 2 }).unwrap(), wheel, veh, te, drive)
}

#[test]
fn transient_slip_relaxes_with_time_constant_sigma_over_vx() {
    let fz = 35e3;
    let sigma = mf().relaxation_length(fz);
    for vx in [10.0, -10.0, 3.0] {
        let vs = 0.1; // slip speed Ω·r_e − V_x, held by huge inertias
        let tau = sigma / f64::abs(vx);
        let h = tau / 200.0;
        let (mut net, wheel, veh, te, _) = wheel_on_vehicle(1e12, 1e12, fz, Some(0.5), vx, vs, h);
        let kss = vs / f64::abs(vx);
        let mut worst: f64 = 0.0;
        for i in 1..=600 {
            net.step().unwrap();
            let kp = tire(&net, te).transient_slip(net.element_state(te));
            let exact = kss * (1.0 - (-(i as f64) * h / tau).exp());
            worst = worst.max((kp - exact).abs());
            if i == 200 {
                let frac = kp / kss;
                let target = 1.0 - (-1.0f64).exp();
                assert!((frac - target).abs() < 0.01 * target, "V_x {vx}: κ'(σ/V_x)/κ_ss = {frac}");
            }
        }
        assert!(worst < 1e-4 * kss, "V_x {vx}: max deviation from the exponential {worst}");
        // Speeds did not move (the check is on the element alone).
        assert!((net.speed(veh) - vx).abs() < 1e-6 && (net.speed(wheel) * 0.5 - vx - vs).abs() < 1e-6);
        // Driving slip gives a force forward on the vehicle, also in reverse (|V_x|).
        let f = net.element_eval(te).torque[1];
        assert!(f > 0.0, "V_x {vx}: F_x {f}");
    }
}

#[test]
fn standstill_with_zero_torque_does_not_drift() {
    let (mut net, wheel, veh, te, drive) = wheel_on_vehicle(14.0, 6800.0, 67e3, None, 0.0, 0.0, 1e-3);
    net.set_torque(drive, 0.0);
    for _ in 0..60_000 {
        net.step().unwrap();
        assert!(net.speed(wheel).abs() < 1e-9 && net.speed(veh).abs() < 1e-9);
        assert_eq!(net.element_state(te), 0.0);
    }
    assert!((net.time() - 60.0).abs() < 1e-9);
}

/// Relative mode of wheel and vehicle at standstill, started from a wound-up tire (u = 2 mm):
/// the largest |u| over the fifth second relative to u0, and the final speeds.
fn standstill_ringing(damping: Option<f64>) -> (f64, f64, f64) {
    let u0 = 2e-3;
    let mut t = tire_at(67e3);
    if let Some(d) = damping {
        t.low_speed_damping = d;
    }
    let mut b = NetworkBuilder::new();
    let wheel = b.body("wheel", 14.0, 0.0, 0.0);
    let veh = b.body("vehicle", 6800.0, 0.0, 0.0);
    let te = b.block("tire", t, u0);
    let mut net = b.build(1e-3, Method::Implicit { order: 2 }).unwrap();
    let mut late_amp: f64 = 0.0;
    for i in 0..5000 {
        net.step().unwrap();
        if i >= 4000 {
            late_amp = late_amp.max(net.element_state(te).abs());
        }
    }
    eprintln!("damping {damping:?}: late amplitude {:.3e} of u0", late_amp / u0);
    (late_amp / u0, net.speed(wheel).abs(), net.speed(veh).abs())
}

#[test]
fn low_speed_damping_stops_the_wheel_ground_spring_ringing() {
    let (damped, w, v) = standstill_ringing(None);
    assert!(damped < 1e-9, "with the PTX4 damping: late amplitude {damped} of u0");
    assert!(w < 1e-9 && v < 1e-9, "speeds {w} {v}");
    let (undamped, _, _) = standstill_ringing(Some(0.0));
    assert!(undamped > 0.5, "without damping the tire spring rings on: late amplitude {undamped} of u0");
}

#[test]
fn driven_wheel_accelerates_the_vehicle_with_the_mf_force() {
    let fz = 67e3;
    let (m, j, torque) = (6800.0, 14.0, 5000.0);
    let (mut net, wheel, veh, te, drive) = wheel_on_vehicle(j, m, fz, None, 10.0, 0.0, 1e-3);
    net.set_torque(drive, torque);
    let r = tire(&net, te).rolling_radius();
    let ke0 = net.kinetic_energy();
    let e0 = net.stored_energy(te);
    let mut diss = 0.0;
    let rate = |net: &Network| {
        let nb = net.n_bodies();
        let w: Vec<f64> = (0..nb).map(|b| net.speed(b)).collect();
        let s = ElemState { w: &w, phi: &[0.0, 0.0], x: net.element_state(te), time: net.time() };
        tire(net, te).dissipation_rate(&s)
    };
    let mut last = rate(&net);
    let slip_power = |net: &Network| {
        let f = net.element_eval(te).torque[1];
        let kp = tire(net, te).transient_slip(net.element_state(te));
        f * net.speed(1).abs() * kp
    };
    assert!((rate(&net) - slip_power(&net)).abs() < 1e-9);
    for _ in 0..5000 {
        net.step().unwrap();
        let now = rate(&net);
        assert!(
            (now - slip_power(&net)).abs() <= 1e-9 * now.abs().max(1.0),
            "rate {now} vs F·|V|·κ' {}",
            slip_power(&net)
        );
        diss += 0.5 * 1e-3 * (last + now);
        last = now;
    }
    let (om, v) = (net.speed(wheel), net.speed(veh));
    let kappa = (om * r - v) / v;
    let f = net.element_eval(te).torque[1];
    let mfc = mf();
    let fmf = mfc.fx0(kappa, fz);
    assert!((f - fmf).abs() < 1e-3 * f, "F_x {f} vs MF at κ {kappa}: {fmf}");
    // The torque balance of wheel and vehicle in steady acceleration.
    let a = f / m;
    let expect = torque / (r * m + j * (1.0 + kappa) / r);
    assert!((a - expect).abs() < 2e-3 * expect, "a {a} vs {expect}");
    net.step().unwrap();
    assert!(((net.speed(veh) - v) / 1e-3 - a).abs() < 1e-3 * a);
    assert!(kappa > 0.0 && kappa < 0.05 && v > 15.0, "κ {kappa}, V {v}");
    eprintln!("driven: V {v:.3} m/s, κ {kappa:.5}, F_x {f:.1} N, MF {fmf:.1} N, a {a:.4} vs {expect:.4}");
    // Energy audit: drive work = ΔKE + stored + dissipated; the dissipation booked by the network
    // (−work − ΔE) equals the integral of the tire's dissipation rate.
    let w_drive = net.work(drive);
    let booked = net.dissipated(te, e0);
    let resid = w_drive - (net.kinetic_energy() - ke0) - (net.stored_energy(te) - e0) - booked;
    assert!(resid.abs() < 1e-6 * w_drive, "balance residual {resid} of {w_drive}");
    eprintln!("energy: drive {w_drive:.1} J, dissipated {booked:.3} J vs ∫rate {diss:.3} J, residual {resid:.3e}");
    assert!(booked > 0.0 && (booked - diss).abs() < 2e-3 * booked, "dissipated {booked} vs ∫rate {diss}");
    assert!(net.stored_energy(te) > 0.0);
}

#[test]
fn standalone_tire_on_a_speed_input_reaches_the_torque_balance() {
    let fz = 35e3;
    let mut b = NetworkBuilder::new();
    let t = TireElement::standalone(0, 0.52, mf(), 12.0).with_load(fz);
    let wheel = b.body("wheel", 14.0, 12.0 / 0.52, 0.0);
    let te = b.block("tire", t, 0.0);
    let drive = b.torque("drive", Ports::one(wheel, 1.0));
    let mut net = b.build(1e-3, Method::Implicit { order: 2 }).unwrap();
    net.set_torque(drive, 2000.0);
    for _ in 0..20_000 {
        net.step().unwrap();
    }
    let f = tire(&net, te).longitudinal_force(&ElemState {
        w: &[net.speed(wheel)],
        phi: &[0.0],
        x: net.element_state(te),
        time: 0.0,
    });
    assert!((f * 0.52 - 2000.0).abs() < 1e-6 * 2000.0, "r_e·F_x {} vs 2000", f * 0.52);
    let kappa = (net.speed(wheel) * 0.52 - 12.0) / 12.0;
    assert!((mf().fx0(kappa, fz) - f).abs() < 1e-6 * f);
    // The speed input is a field set between steps.
    TireElement::from_element_mut(net.element_mut(te)).unwrap().vx_input = Some(13.0);
    for _ in 0..20_000 {
        net.step().unwrap();
    }
    let kappa2 = (net.speed(wheel) * 0.52 - 13.0) / 13.0;
    assert!((kappa2 - kappa).abs() < 1e-6, "{kappa2} vs {kappa}");
}

#[test]
fn wheel_spinning_at_standstill_keeps_the_deflection_bounded() {
    // Vehicle held (huge mass), wheel driven hard: the slip limit KPUMAX holds κ'.
    let (mut net, _, _, te, drive) = wheel_on_vehicle(14.0, 1e12, 35e3, None, 0.0, 0.0, 1e-3);
    net.set_torque(drive, 30_000.0);
    for _ in 0..5000 {
        net.step().unwrap();
    }
    let kp = tire(&net, te).transient_slip(net.element_state(te));
    eprintln!("spinning at standstill: κ' {kp}");
    assert!(kp > 1.0 && kp < 1.5 + 0.05, "κ' {kp}");
}

/// Jacobian vs central differences of eval.
fn check_jacobian(t: &TireElement, w: &[f64], u: f64) {
    let p = *t.ports();
    let phi = vec![0.0; w.len()];
    let eval = |w: &[f64], u: f64| {
        let mut o = ElemEval::default();
        t.eval(&ElemState { w, phi: &phi, x: u, time: 0.0 }, &mut o);
        o
    };
    let mut jac = ElemJac::default();
    t.jacobian(&ElemState { w, phi: &phi, x: u, time: 0.0 }, &mut jac);
    let close = |an: f64, fd: f64, scale: f64, what: &str| {
        assert!((an - fd).abs() <= 1e-6 * (an.abs() + scale), "{what}: analytic {an} vs fd {fd} (w {w:?}, u {u})");
    };
    let hu = 1e-7 * t.relaxation_length();
    let (up, um) = (eval(w, u + hu), eval(w, u - hu));
    let f_scale = jac.wx.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    for k in 0..p.n {
        close(jac.wx[k], (up.torque[k] - um.torque[k]) / (2.0 * hu), f_scale, &format!("wx[{k}]"));
    }
    close(jac.xx, (up.dx - um.dx) / (2.0 * hu), 1.0, "xx");
    for l in 0..p.n {
        let b = p.body[l];
        let hw = 1e-6 * w[b].abs().max(1.0);
        let (mut wp, mut wm) = (w.to_vec(), w.to_vec());
        wp[b] += hw;
        wm[b] -= hw;
        let (ep, em) = (eval(&wp, u), eval(&wm, u));
        let scale = (0..p.n).map(|k| jac.ww[k][l].abs()).fold(1.0, f64::max);
        for k in 0..p.n {
            close(jac.ww[k][l], (ep.torque[k] - em.torque[k]) / (2.0 * hw), scale, &format!("ww[{k}][{l}]"));
        }
        close(jac.xw[l], (ep.dx - em.dx) / (2.0 * hw), 1.0, &format!("xw[{l}]"));
    }
}

#[test]
fn jacobian_matches_finite_differences() {
    let fz = 67e3;
    let t = tire_at(fz);
    let r = t.rolling_radius();
    let sigma = t.relaxation_length();
    // (V_x, slip speed, κ'): cruising, inside the low-speed band, reversing, beyond the peak,
    // braking, at the deflection limit, at standstill.
    for &(vx, vs, kp) in &[
        (10.0, 0.3, 0.02),
        (0.4, 0.05, 0.004),
        (0.7, -0.2, -0.03),
        (-0.3, -0.1, -0.01),
        (-8.0, 0.2, 0.01),
        (12.0, 4.0, 0.35),
        (15.0, -15.0, -0.9),
        (2.0, 5.0, 1.6),
        (0.0, 0.02, 0.003),
    ] {
        let w = [(vx + vs) / r, vx];
        check_jacobian(&t, &w, kp * sigma);
    }
    // Low-speed band with damping switched off, and a load outside the formula's range.
    let mut t2 = t.clone();
    t2.low_speed_damping = 0.0;
    check_jacobian(&t2, &[(0.5 + 0.01) / r, 0.5], 0.002 * sigma);
    t2.fz = 90e3;
    check_jacobian(&t2, &[(5.0 + 0.1) / r, 5.0], 0.01 * t2.relaxation_length());
    // Standalone (one port, speed input).
    let mut s = TireElement::standalone(0, 0.52, mf(), 0.6).with_load(30e3);
    check_jacobian(&s, &[(0.6 + 0.03) / r], 0.003 * s.relaxation_length());
    s.vx_input = Some(20.0);
    check_jacobian(&s, &[(20.0 + 0.5) / r], 0.02 * s.relaxation_length());
    // Lifted wheel.
    let mut l = t.clone();
    l.fz = 0.0;
    check_jacobian(&l, &[(3.0 + 0.1) / r, 3.0], 0.01);
    let mut o = ElemEval::default();
    l.eval(&ElemState { w: &[(3.0 + 0.1) / r, 3.0], phi: &[0.0, 0.0], x: 0.01, time: 0.0 }, &mut o);
    assert_eq!(o.torque[0], 0.0);
    assert!(o.dx < 0.0);
}

#[test]
fn stored_energy_is_the_integral_of_the_force() {
    let fz = 35e3;
    let t = tire_at(fz);
    let sigma = t.relaxation_length();
    let mf = mf();
    let k0 = mf.zero_force_slip(fz);
    assert!(mf.fx0(k0, fz).abs() < 1e-9 && k0 > 0.0 && k0 < 0.01, "κ0 {k0}");
    assert!(t.stored_energy(k0 * sigma).abs() < 1e-12);
    // Small deflection from κ0: ½·(C_Fκ/σ)·(u − u0)² to first order.
    let du = 1e-5;
    let lin = 0.5 * mf.slip_stiffness(fz) / sigma * du * du;
    assert!((t.stored_energy(k0 * sigma + du) / lin - 1.0).abs() < 1e-2);
    // dE/du = F_x at speed (shifts in full, no low-speed damping).
    for kp in [-1.2, -0.3, -0.05, 0.0, 0.01, 0.08, 0.5, 1.4] {
        let u = kp * sigma;
        let h = 1e-6 * sigma;
        let de = (t.stored_energy(u + h) - t.stored_energy(u - h)) / (2.0 * h);
        let vx = 10.0;
        let w = [(vx + 0.1) / t.rolling_radius(), vx];
        let f = t.longitudinal_force(&ElemState { w: &w, phi: &w, x: u, time: 0.0 });
        assert!((de - f).abs() < 1e-6 * f.abs(), "κ' {kp}: dE/du {de} vs F {f}");
        assert!(t.stored_energy(u) > 0.0);
    }
}
