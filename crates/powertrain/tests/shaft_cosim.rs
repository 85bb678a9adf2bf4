//! The shaft's co-simulation coupling (`shaft::StepCoupling`) between two standalone inertias,
//! stepped as a plain fixed-step master of Jacobi type does: every block from the values of the
//! last communication point, the torque held over each step.

use powertrain::inertia::Inertia;
use powertrain::shaft::{Shaft, StepCoupling};
use powertrain::standalone::METHOD;

/// The two-mass oscillator J_1 – shaft – J_2 run for `n` steps of `h(i)`; returns the largest
/// relative deviation of the energy from its start value and of the momentum.
struct Run {
    energy: f64,
    momentum: f64,
    /// The energy at the end over the start value.
    end: f64,
}

fn oscillator(j: [f64; 2], shaft: Shaft, w0: f64, h_start: f64, n: usize, h: impl Fn(usize) -> f64) -> Run {
    let mut m = [Inertia::new(j[0], w0, 0.0, 1.0, METHOD).unwrap(), Inertia::new(j[1], 0.0, 0.0, 1.0, METHOD).unwrap()];
    let energy = |m: &[Inertia; 2]| {
        let twist = shaft.twist(m[0].angle(), m[1].angle());
        0.5 * j[0] * m[0].speed().powi(2) + 0.5 * j[1] * m[1].speed().powi(2) + 0.5 * shaft.c * twist * twist
    };
    let momentum = |m: &[Inertia; 2]| j[0] * m[0].speed() + j[1] * m[1].speed();
    let (e0, p0) = (energy(&m), momentum(&m));
    let mut coupling = StepCoupling::new(&shaft, h_start, shaft.twist(0.0, 0.0), w0);
    let mut torque = coupling.start_torque();
    let mut run = Run { energy: 0.0, momentum: 0.0, end: 1.0 };
    for i in 0..n {
        let h = h(i);
        // Jacobi: every block steps from the values at this point.
        let (theta, dw) = (shaft.twist(m[0].angle(), m[1].angle()), m[0].speed() - m[1].speed());
        let next = coupling.step(&shaft, theta, dw, h).unwrap();
        for (k, mass) in m.iter_mut().enumerate() {
            mass.set_step_size(h);
            let (t_1, t_2) = if k == 0 { (0.0, torque) } else { (torque, 0.0) };
            mass.advance(t_1, t_2, 1).unwrap();
        }
        torque = next;
        run.energy = run.energy.max((energy(&m) / e0 - 1.0).abs());
        run.momentum = run.momentum.max((momentum(&m) - p0).abs() / p0.abs());
    }
    run.end = energy(&m) / e0;
    run
}

#[test]
fn undamped_two_mass_oscillator_keeps_its_energy_and_momentum() {
    // The Inertia and Shaft FMUs' defaults, damping 0, one inertia at 10 rad/s: 50 J; hω = 0.14.
    let shaft = Shaft::new(1e4, 0.0, 0.0).unwrap();
    let run = oscillator([1.0, 1.0], shaft, 10.0, 1e-3, 10_000, |_| 1e-3);
    println!(
        "10 s at 1 ms: energy within {:.4} %, at the end {:.6}; momentum {:.1e}",
        100.0 * run.energy,
        run.end,
        run.momentum
    );
    assert!(run.energy < 2e-3, "energy deviation {}", run.energy);
    assert!(run.momentum < 1e-13, "momentum deviation {}", run.momentum);
    // libcosim's steps: integer nanoseconds, so t_(k+1) − t_k in seconds is not exactly 1e-3.
    let jitter =
        oscillator([1.0, 1.0], shaft, 10.0, 1e-3, 10_000, |i| ((i + 1) as f64 * 1e6) / 1e9 - (i as f64 * 1e6) / 1e9);
    assert!(jitter.energy < 2e-3, "with libcosim's steps: {}", jitter.energy);
    assert!((jitter.end - run.end).abs() < 1e-9);
}

#[test]
fn a_first_step_other_than_h_start_is_made_up_for() {
    // The start torque is eq. 1 (h_start = 0), so the first step lacks c·Δω·h/2: the energy at the
    // first point is off by h²·c/(2J) = 1 %, and the next torque makes up the impulse; after
    // that the energy is as close as with the right start.
    let shaft = Shaft::new(1e4, 0.0, 0.0).unwrap();
    let run = oscillator([1.0, 1.0], shaft, 10.0, 0.0, 10_000, |_| 1e-3);
    assert!((run.end - 1.0).abs() < 3e-3, "energy at the end {}", run.end);
    assert!(run.momentum < 1e-13);
}

#[test]
fn stable_below_the_step_limit_and_not_above() {
    // h·k/J + 2.15·h²·c/J < 1 with J the reduced inertia: here J = 0.5, h = 1 ms.
    let (j, h) = (0.5, 1e-3);
    let bounded = |mu: f64, kappa: f64| {
        let shaft = Shaft::new(mu * j / (h * h), kappa * j / h, 0.0).unwrap();
        oscillator([1.0, 1.0], shaft, 10.0, h, 3000, |_| h).end.is_finite()
            && oscillator([1.0, 1.0], shaft, 10.0, h, 3000, |_| h).end < 1.0 + 1e-6
    };
    for (mu, kappa) in [(0.02, 0.9), (0.2, 0.5), (0.4, 0.1), (0.45, 0.02)] {
        assert!(kappa + 2.15 * mu < 0.99);
        assert!(bounded(mu, kappa), "h²c/J = {mu}, hk/J = {kappa} should be stable");
    }
    for (mu, kappa) in [(0.2, 0.62), (0.4, 0.2), (0.5, 0.01)] {
        assert!(kappa + 2.15 * mu > 1.02);
        assert!(!bounded(mu, kappa), "h²c/J = {mu}, hk/J = {kappa} should grow");
    }
}

#[test]
fn ends_at_rest_give_equation_1_and_ends_turning_the_mid_step_torque() {
    let shaft = Shaft::new(2500.0, 12.5, 0.01).unwrap();
    let mut at_rest = StepCoupling::new(&shaft, 1e-3, shaft.twist(0.3, 0.1), 0.0);
    assert_eq!(at_rest.start_torque(), shaft.torque(0.3, 0.0, 0.1, 0.0));
    for _ in 0..20 {
        let t = at_rest.step(&shaft, shaft.twist(0.3, 0.1), 0.0, 1e-3).unwrap();
        assert!((t - shaft.torque(0.3, 0.0, 0.1, 0.0)).abs() < 1e-12 * t.abs(), "{t}");
    }
    // Ends turning at 10 and 4 rad/s, steps of 2 ms: the torque at t_n is eq. 1 at t_n + h/2.
    let (w_1, w_2, h) = (10.0, 4.0, 2e-3);
    let phi = |t: f64| (0.2 + w_1 * t, -0.1 + w_2 * t);
    let mut turning = StepCoupling::new(&shaft, h, shaft.twist(phi(0.0).0, phi(0.0).1), w_1 - w_2);
    let mid = |t: f64| shaft.torque(phi(t).0, w_1, phi(t).1, w_2);
    assert!((turning.start_torque() - mid(h / 2.0)).abs() < 1e-9);
    for n in 0..50 {
        let t = n as f64 * h;
        let (p1, p2) = phi(t);
        let torque = turning.step(&shaft, shaft.twist(p1, p2), w_1 - w_2, h).unwrap();
        assert!((torque - mid(t + 1.5 * h)).abs() < 1e-9, "step {n}: {torque} against {}", mid(t + 1.5 * h));
    }
}

#[test]
fn a_step_that_gives_no_finite_torque_is_refused_and_changes_nothing() {
    let shaft = Shaft::new(1e10, 0.0, 0.0).unwrap();
    let mut c = StepCoupling::new(&shaft, 1e-3, 0.0, 1.0);
    c.step(&shaft, 0.0, 1.0, 1e-3).unwrap();
    let before = c;
    let e = c.step(&shaft, 0.0, 1e300, 1e300).unwrap_err();
    assert!(e.contains("not finite"), "{e}");
    assert_eq!(c, before);
}

/// A chain of `n` unit inertias joined by `n − 1` undamped shafts of stiffness `c`, the first
/// inertia at 10 rad/s, stepped `steps` times at `h` (Jacobi); the largest energy over the
/// start and the largest momentum deviation.
fn chain(n: usize, c: f64, h: f64, steps: usize) -> (f64, f64) {
    let shaft = Shaft::new(c, 0.0, 0.0).unwrap();
    let mut m: Vec<Inertia> =
        (0..n).map(|i| Inertia::new(1.0, if i == 0 { 10.0 } else { 0.0 }, 0.0, 1.0, METHOD).unwrap()).collect();
    let ends = |m: &[Inertia], s: usize| (shaft.twist(m[s].angle(), m[s + 1].angle()), m[s].speed() - m[s + 1].speed());
    let mut couplings: Vec<StepCoupling> = (0..n - 1)
        .map(|s| {
            let (theta, dw) = ends(&m, s);
            StepCoupling::new(&shaft, h, theta, dw)
        })
        .collect();
    let mut torques: Vec<f64> = couplings.iter().map(|c| c.start_torque()).collect();
    let energy = |m: &[Inertia]| {
        let kinetic: f64 = m.iter().map(|x| 0.5 * x.speed().powi(2)).sum();
        kinetic + (0..n - 1).map(|s| 0.5 * c * ends(m, s).0.powi(2)).sum::<f64>()
    };
    let e0 = energy(&m);
    let (mut momentum, mut largest) = (0.0f64, 1.0f64);
    for _ in 0..steps {
        let next: Vec<f64> = (0..n - 1)
            .map(|s| {
                let (theta, dw) = ends(&m, s);
                couplings[s].step(&shaft, theta, dw, h).unwrap()
            })
            .collect();
        for (i, mass) in m.iter_mut().enumerate() {
            // Shaft i − 1 drives inertia i at its input flange, shaft i loads it at its output.
            let t_1 = if i > 0 { torques[i - 1] } else { 0.0 };
            let t_2 = if i < n - 1 { torques[i] } else { 0.0 };
            mass.set_step_size(h);
            mass.advance(t_1, t_2, 1).unwrap();
        }
        torques = next;
        let p: f64 = m.iter().map(|x| x.speed()).sum();
        momentum = momentum.max((p - 10.0).abs());
        largest = largest.max(energy(&m) / e0);
        if !largest.is_finite() || largest > 1e3 {
            break;
        }
    }
    (largest, momentum)
}

#[test]
fn a_chain_is_stable_while_its_highest_mode_is_within_the_step_limit() {
    // Five unit inertias in a row: the highest natural frequency is ω² = 4·c·sin²(2π/5) = 3.618·c.
    let (n, c) = (5, 1e4);
    let omega2 = 4.0 * c * powertrain::math::sin(2.0 * std::f64::consts::PI / 5.0).powi(2);
    // Bounded (the energy at the points oscillates about its start value by more as h·ω grows,
    // but does not drift) below h²ω_max² = 0.638, growing above.
    for (mu, bounded) in [(0.02, true), (0.3, true), (0.6, true), (0.7, false)] {
        let h = (mu / omega2).sqrt();
        let (largest, momentum) = chain(n, c, h, 20_000);
        println!("chain of {n}, h²ω_max² = {mu}: largest energy / start = {largest:.4}, momentum {momentum:.1e}");
        assert_eq!(largest < 1.5, bounded, "h²ω_max² = {mu}: {largest}");
        if bounded {
            assert!(momentum < 1e-11, "{momentum}");
        }
        if mu == 0.02 {
            assert!(largest < 1.002, "{largest}");
        }
    }
}

#[test]
fn the_damping_loss_closes_the_energy_books_of_a_damped_oscillator() {
    // J_1 = J_2 = 1 kg.m2, c = 1e4 N.m/rad, k = 10 N.m.s/rad (the FMUs' defaults), one inertia
    // at 10 rad/s: the oscillation decays at k/J_reduced = 20 1/s to both turning at 5 rad/s
    // (momentum), so the damping takes 50 − 25 = 25 J. At every point the kinetic and elastic
    // energy plus the loss the coupling books is the 50 J of the start.
    let (j, h) = ([1.0, 1.0], 1e-3);
    let shaft = Shaft::new(1e4, 10.0, 0.0).unwrap();
    let mut m = [Inertia::new(j[0], 10.0, 0.0, h, METHOD).unwrap(), Inertia::new(j[1], 0.0, 0.0, h, METHOD).unwrap()];
    let mut coupling = StepCoupling::new(&shaft, h, 0.0, 10.0);
    let mut torque = coupling.start_torque();
    let mut worst = 0.0f64;
    for _ in 0..2000 {
        let (theta, dw) = (shaft.twist(m[0].angle(), m[1].angle()), m[0].speed() - m[1].speed());
        let next = coupling.step(&shaft, theta, dw, h).unwrap();
        let stored =
            0.5 * j[0] * m[0].speed().powi(2) + 0.5 * j[1] * m[1].speed().powi(2) + 0.5 * shaft.c * theta * theta;
        // The loss is booked up to the last input point: the points' energies and it add up.
        worst = worst.max(((stored + coupling.damping_loss()) / 50.0 - 1.0).abs());
        for (i, mass) in m.iter_mut().enumerate() {
            let (t_1, t_2) = if i == 0 { (0.0, torque) } else { (torque, 0.0) };
            mass.advance(t_1, t_2, 1).unwrap();
        }
        torque = next;
    }
    let loss = coupling.damping_loss();
    println!("2 s: damping loss {loss:.4} J (25 J exact), energy books within {:.3} % of 50 J", 100.0 * worst);
    assert!((loss / 25.0 - 1.0).abs() < 1e-3, "{loss}");
    assert!(worst < 2e-3, "stored + loss off 50 J by {worst}");
}

#[test]
fn damping_the_couplings_own_modes_leaves_steady_motion_alone_and_only_takes_energy() {
    // k_hf = c·h/2 (what fmu-build gives a shaft cut next to a sub-assembly that holds shafts):
    // ends turning at constant speeds get the same torque as without it. The undamped two-mass
    // oscillator (h·ω = 0.14) loses its oscillation to it: a damping ratio of 1.4e-3, where the
    // coupling's 2.6-step mode feels k_hf·(1 − cos 2.42) = 1.75·k_hf and the physical one about
    // k_hf·(1 − cos ω·h); the energy at the points swings as without it (within 0.3 % of the
    // start, the coupling's own swing) and never grows, the loss is booked as the shaft's, the
    // momentum stays exact.
    let shaft = Shaft::new(1e4, 0.0, 0.0).unwrap();
    let h = 1e-3;
    let mut plain = StepCoupling::new(&shaft, h, 0.0, 3.0);
    let mut damped = StepCoupling::new(&shaft, h, 0.0, 3.0).with_high_frequency_damping(0.5 * shaft.c * h);
    for n in 0..50 {
        let theta = 3.0 * h * n as f64;
        let (a, b) = (plain.step(&shaft, theta, 3.0, h).unwrap(), damped.step(&shaft, theta, 3.0, h).unwrap());
        assert_eq!(a, b, "step {n}");
    }
    let (j, w0) = ([1.0, 1.0], 10.0);
    let mut m = [Inertia::new(j[0], w0, 0.0, h, METHOD).unwrap(), Inertia::new(j[1], 0.0, 0.0, h, METHOD).unwrap()];
    let mut coupling = StepCoupling::new(&shaft, h, 0.0, w0).with_high_frequency_damping(0.5 * shaft.c * h);
    let mut torque = coupling.start_torque();
    let (mut highest, mut books, mut stored) = (0.0f64, 0.0f64, 0.0);
    for _ in 0..10_000 {
        let (theta, dw) = (shaft.twist(m[0].angle(), m[1].angle()), m[0].speed() - m[1].speed());
        let next = coupling.step(&shaft, theta, dw, h).unwrap();
        stored = 0.5 * j[0] * m[0].speed().powi(2) + 0.5 * j[1] * m[1].speed().powi(2) + 0.5 * shaft.c * theta * theta;
        highest = highest.max(stored / 50.0);
        books = books.max(((stored + coupling.damping_loss()) / 50.0 - 1.0).abs());
        for (i, mass) in m.iter_mut().enumerate() {
            let (t_1, t_2) = if i == 0 { (0.0, torque) } else { (torque, 0.0) };
            mass.advance(t_1, t_2, 1).unwrap();
        }
        torque = next;
    }
    // The oscillation's energy (above the 25 J of the common motion) decays as exp(−2·ζ·ω·t).
    let omega = (shaft.c * 2.0).sqrt();
    let zeta = -powertrain::math::ln((stored - 25.0) / 25.0) / (2.0 * omega * 10.0);
    let momentum = j[0] * m[0].speed() + j[1] * m[1].speed();
    println!(
        "k_hf = c·h/2, 10 s at 1 ms: energy {:.2} J of 50 J (never above {:.5}), damping ratio {zeta:.2e}, books within {:.3} %",
        stored,
        highest,
        100.0 * books
    );
    assert!(highest < 1.004, "gains energy: {highest}");
    assert!(zeta > 0.0 && zeta < 2e-3, "{zeta}");
    assert!(books < 2e-3, "{books}");
    assert!((momentum - 10.0).abs() < 1e-11, "{momentum}");
}
