//! Stall and start of the piston engine (default V8): unfuelled cylinders are conservative and
//! the friction opposes the motion both ways; a lugged engine stalls below its stall speed; a
//! stopped engine never turns under its own torque; the starter cranks it to firing and it runs
//! up to idle; and a coast-down with the fuel cut loses its kinetic energy to friction.
#![allow(clippy::disallowed_methods, reason = "closed-form references may use the platform's libm")]

use powertrain::engine::{EngineEvent, RPM};
use powertrain::piston::{PistonConfig, PistonEngine};
use std::f64::consts::PI;

const H: f64 = 5e-5;

fn v8(w_start: f64) -> PistonEngine {
    PistonEngine::default_v8(w_start).unwrap()
}

/// Runs `e` for `t` s at throttle `u` and load `t_out`; the lowest flywheel speed on the way.
fn run(e: &mut PistonEngine, u: f64, t_out: f64, t: f64) -> f64 {
    let mut lowest = e.speed();
    for _ in 0..(t / H).round() as usize {
        e.advance(u, t_out, 1).unwrap();
        lowest = lowest.min(e.speed());
    }
    lowest
}

fn events(e: &mut PistonEngine) -> Vec<EngineEvent> {
    let mut v = Vec::new();
    e.take_events(|_, ev| v.push(ev));
    v
}

#[test]
fn unfuelled_cylinders_are_conservative_and_the_friction_opposes_the_motion_both_ways() {
    let e = v8(0.0);
    let m = e.model();
    let n = 7200;
    let dphi = 4.0 * PI / n as f64;
    for w in [-60.0, -5.0, 5.0, 60.0, 150.0] {
        // A rigid crank at constant speed, no fuel: the gas and oscillating-mass torques of the
        // eight cylinders average to zero over a cycle (compression is given back in the
        // expansion); what is left is the friction, against the rotation.
        let (mut gas, mut peak) = (0.0, 0.0f64);
        for i in 0..n {
            let phi = i as f64 * dphi;
            let t: f64 = (0..8).map(|c| m.gas_torque(phi + e.cylinder(c).phase, w, w, 1.0, false)).sum();
            gas += t / n as f64;
            peak = peak.max(t.abs());
        }
        assert!(gas.abs() < 1e-9 * peak, "ω {w}: unfuelled cycle mean {gas} N·m (peak {peak})");
        let f = m.friction(w);
        assert!(f * w < 0.0, "ω {w}: the friction {f} N·m opposes the rotation");
        assert_eq!(m.friction(-w), -f, "odd in the speed");
        // Below 600 rpm the default motoring curve is its end value, −80 N·m: all Coulomb.
        if w.abs() < 600.0 * RPM {
            assert_eq!(f, -80.0 * w.signum());
        }
    }
    assert_eq!(m.coulomb_friction(), 80.0);
    // Above: the motoring curve, −80 − 140·(n − 600)/1500 N·m.
    assert!((m.friction(-1500.0 * RPM) - (80.0 + 140.0 * 900.0 / 1500.0)).abs() < 1e-9);
}

#[test]
fn a_lugged_piston_engine_stalls_below_its_stall_speed_and_then_stands() {
    let mut e = v8(650.0 * RPM);
    let w_stall = e.stall_params().w_stall;
    // 2000 N·m against at most 1300 N·m below 600 rpm: pulled down at full throttle.
    let mut t = 0.0;
    while e.running() {
        e.advance(1.0, 2000.0, 1).unwrap();
        t += H;
        assert!(t < 3.0, "it never stalled (ω = {} rpm)", e.speed() / RPM);
    }
    // Within the speed it loses in one internal step, (2000 + 1483 + 80)/3.5 rad/s² · H at most.
    assert!(e.speed() < w_stall && e.speed() > w_stall - 0.06, "stalled at {} rpm", e.speed() / RPM);
    assert_eq!(events(&mut e), vec![EngineEvent::Stall]);
    // Unloaded, it coasts to a stop and stays stopped, throttle or not.
    run(&mut e, 1.0, 0.0, 3.0);
    assert!(!e.running() && e.speed().abs() < 1e-2, "stands: ω = {} rad/s", e.speed());
    assert!(events(&mut e).is_empty(), "no start without the starter");
}

/// The engine at `rpm` with the fuel cut off, left until it stands (4 s).
fn stopped_from(rpm: f64) -> PistonEngine {
    let mut e = v8(rpm * RPM);
    e.stop();
    run(&mut e, 0.0, 0.0, 4.0);
    e
}

#[test]
fn a_stopped_piston_engine_never_turns_under_its_own_torque() {
    // The reverted attempt turned a stopped V8 1.6 turns backwards. Settled, the crank is held
    // by its friction against the compression of the cylinders and does not move at all.
    for rpm in [150.0, 400.0, 550.0] {
        let mut e = stopped_from(rpm);
        // The throws are stuck; the flywheel still rings on its crank section by a few mrad/s.
        assert!(!e.running() && e.speed().abs() < 1e-2, "from {rpm} rpm: ω = {} rad/s", e.speed());
        let phi = e.angle();
        let lowest = run(&mut e, 0.0, 0.0, 5.0);
        assert!((e.angle() - phi).abs() < 1e-5, "from {rpm} rpm it crept {} rad", e.angle() - phi);
        assert!(lowest > -1e-2, "and never turned backwards ({lowest} rad/s)");
        // The friction coupling holds what the compression leaves (at most its 80 N·m).
        assert!(e.coulomb_friction_torque().abs() <= 80.0 + 1e-9);
    }
    // Released at rest where the compression pushes hardest (crank angle 0 is 710 J above the
    // bottom of its well): the compression is a potential, so the crank rocks into the well
    // and stops there. It can never pass the next compression (90° of crank angle away, the
    // firing interval) on the potential energy it had.
    let mut e = v8(0.0);
    e.stop();
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for _ in 0..(3.0 / H) as usize {
        e.advance(0.0, 0.0, 1).unwrap();
        lo = lo.min(e.angle());
        hi = hi.max(e.angle());
    }
    assert!(e.speed().abs() < 1e-2, "stands: {} rad/s", e.speed());
    assert!(hi - lo < 0.5 * PI, "rocked between {lo} and {hi} rad, within one firing interval");
}

#[test]
fn the_starter_cranks_a_stopped_piston_engine_which_fires_and_runs_up_to_idle() {
    for rpm in [150.0, 400.0, 550.0] {
        let mut e = stopped_from(rpm);
        events(&mut e);
        let w_fire = e.stall_params().w_fire;
        e.set_start(true);
        let mut t = 0.0;
        while !e.running() {
            e.advance(0.0, 0.0, 1).unwrap();
            t += H;
            assert!(t < 1.0, "from rest after {rpm} rpm it never fired (ω = {} rpm)", e.speed() / RPM);
        }
        assert!(e.speed() >= w_fire);
        assert_eq!(events(&mut e), vec![EngineEvent::Start]);
        e.set_start(false);
        run(&mut e, 0.0, 0.0, 3.0);
        assert!(e.running());
        // The idle governor's droop with the 80 N·m friction, as the Engine block (0.6 %).
        assert!((e.speed() / RPM - 650.0).abs() < 0.02 * 650.0, "idles at {} rpm", e.speed() / RPM);
    }
}

#[test]
fn a_coast_down_with_the_fuel_cut_loses_its_kinetic_energy_to_friction() {
    // From 1500 rpm with the fuel cut to standstill. Energy balance from the states alone:
    // KE₀ + U₀ = U_end + W_friction + D_damping (+ what the bodies and springs still hold),
    // with U the closed-form polytropic potential of the cylinders' compression and W the
    // friction law integrated over each throw's path.
    let cfg = PistonConfig::default_v8();
    let mut e = v8(1500.0 * RPM);
    e.stop();
    let (g, gas) = (cfg.geometry, cfg.gas);
    let v_bdc = g.volume(PI);
    // U_c(θ) = −∫(p − p_cc) dV: −(p_in − p_cc)·V outside compression and expansion, plus, on
    // θ ∈ [π, 3π] where p·Vⁿ = p_in·V_bdcⁿ, (p·V − p_in·V_bdc)/(n − 1) + p_in·(V − V_bdc).
    let u_cyl = |theta: f64| {
        let th = theta.rem_euclid(4.0 * PI);
        let v = g.volume(th);
        let mut u = -(gas.p_intake - gas.p_crankcase) * v;
        if (PI..=3.0 * PI).contains(&th) {
            let p = gas.p_intake * (v_bdc / v).powf(gas.n_poly);
            u += (p * v - gas.p_intake * v_bdc) / (gas.n_poly - 1.0) + gas.p_intake * (v - v_bdc);
        }
        u
    };
    let throws = e.throw_bodies().to_vec();
    let (damper, flywheel) = (e.damper_body(), e.flywheel_body());
    let cyl: Vec<(usize, f64)> =
        (0..e.n_cylinders()).map(|c| (cfg.layout.cylinders[c].throw, e.cylinder(c).phase)).collect();
    let mut springs = vec![(damper, throws[0], cfg.c_damper, cfg.k_damper)];
    for k in 0..throws.len() {
        let last = k + 1 == throws.len();
        let next = if last { flywheel } else { throws[k + 1] };
        springs.push(if last {
            (throws[k], next, cfg.c_flywheel, cfg.k_flywheel)
        } else {
            (throws[k], next, cfg.c_crank, cfg.k_crank)
        });
    }
    // Stored energy (kinetic, springs, compression) and damping power of a state.
    let energy = |e: &PistonEngine| {
        let n = e.network();
        let ke: f64 = (0..n.n_bodies()).map(|b| 0.5 * n.body(b).inertia * n.speed(b).powi(2)).sum();
        let pe: f64 = springs.iter().map(|&(a, b, c, _)| 0.5 * c * (n.angle(a) - n.angle(b)).powi(2)).sum();
        let ug: f64 = cyl.iter().map(|&(t, ph)| u_cyl(n.angle(throws[t]) + ph)).sum();
        let damping: f64 = springs.iter().map(|&(a, b, _, k)| k * (n.speed(a) - n.speed(b)).powi(2)).sum();
        (ke, pe + ug, damping)
    };
    // The friction law, per throw (two cylinders each): F(|ω|)/4, F = 80 N·m below 600 rpm and
    // the motoring curve above.
    let friction = |w: f64| (80.0 + 140.0 * ((w.abs() / RPM - 600.0) / 1500.0).max(0.0)) / throws.len() as f64;
    let (ke0, stored0, mut damp_prev) = energy(&e);
    let mut angle: Vec<f64> = throws.iter().map(|&b| e.network().angle(b)).collect();
    let mut speed: Vec<f64> = throws.iter().map(|&b| e.network().speed(b)).collect();
    let (mut w_friction, mut d_damping) = (0.0, 0.0);
    for _ in 0..(7.0 / H) as usize {
        e.advance(0.0, 0.0, 1).unwrap();
        let (_, _, damp) = energy(&e);
        d_damping += 0.5 * (damp + damp_prev) * H;
        damp_prev = damp;
        for (k, &b) in throws.iter().enumerate() {
            let (a, w) = (e.network().angle(b), e.network().speed(b));
            w_friction += 0.5 * (friction(w) + friction(speed[k])) * (a - angle[k]).abs();
            (angle[k], speed[k]) = (a, w);
        }
    }
    let (ke, stored, _) = energy(&e);
    assert!(ke < 1e-6, "it stands: {ke} J left");
    let lost = ke0 + stored0 - ke - stored;
    let residual = lost - w_friction - d_damping;
    // The tolerance: the oscillating-mass torque −m·ω²·x'·x'' is the model's constant-speed
    // approximation (the −m·x'²·dω/dt term is neglected), so it is not exactly conservative;
    // its work over the run is bounded by ½·m·ω₀²·(max − min) of Σ_c x'(θ_c)², the variation of
    // the eight pistons' reduced inertia over the crank angle (computed below, ≈ 30 J). The
    // map's 1° grid and the trapezoid quadratures add well under 1 J (0.36 J measured with
    // m_osc = 0 from 550 rpm).
    let (mut s_min, mut s_max) = (f64::MAX, f64::MIN);
    for i in 0..3600 {
        let phi = i as f64 * 4.0 * PI / 3600.0;
        let s: f64 = cyl.iter().map(|&(_, ph)| g.dx(phi + ph).powi(2)).sum();
        (s_min, s_max) = (s_min.min(s), s_max.max(s));
    }
    let w0 = 1500.0 * RPM;
    let tolerance = 0.5 * cfg.m_osc * w0 * w0 * (s_max - s_min) + 1.0;
    println!(
        "KE₀ {ke0:.1} J, compression and springs {stored0:.1} → {stored:.1} J, friction {w_friction:.1} J, \
         damping {d_damping:.2} J, residual {residual:.3} J (tolerance {tolerance:.1} J)"
    );
    assert!(residual.abs() < tolerance, "lost {lost} J, friction {w_friction} J, damping {d_damping} J");
    // The friction took nearly all of it.
    assert!(w_friction > 0.99 * ke0);
}
