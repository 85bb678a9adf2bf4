//! Inertia–Shaft–Inertia against the closed form of a damped two-mass oscillator.
//!
//! With J_r = J1·J2/(J1+J2) the twist θ obeys J_r·θ'' + k·θ' + c·θ = 0: natural frequency
//! ω_n = sqrt(c/J_r) = sqrt(c·(J1+J2)/(J1·J2)), decay rate σ = k/(2·J_r), damped frequency
//! ω_d = sqrt(ω_n² − σ²). The centre of mass moves on at constant speed (momentum conserved).
#![allow(clippy::disallowed_methods, reason = "closed-form references and test signals may use the platform's libm")]

use powertrain::{Method, NetworkBuilder, Ports};

struct Run {
    t: Vec<f64>,
    twist: Vec<f64>,
    momentum: Vec<f64>,
}

#[allow(clippy::too_many_arguments, reason = "the oscillator's parameters, named as in the closed form")]
fn run(j1: f64, j2: f64, c: f64, k: f64, w1: f64, w2: f64, h: f64, t_end: f64, method: Method) -> Run {
    let mut b = NetworkBuilder::new();
    let a = b.body("J1", j1, w1, 0.0);
    let z = b.body("J2", j2, w2, 0.0);
    let shaft = b.spring("shaft", Ports::two(a, 1.0, z, -1.0), c, k, 0.0);
    let mut net = b.build(h, method).unwrap();
    let n = (t_end / h).round() as usize;
    let mut r = Run { t: vec![0.0], twist: vec![0.0], momentum: vec![j1 * w1 + j2 * w2] };
    for i in 1..=n {
        net.step().unwrap();
        r.t.push(i as f64 * h);
        r.twist.push(net.element_state(shaft));
        r.momentum.push(j1 * net.speed(a) + j2 * net.speed(z));
    }
    r
}

/// Times of upward zero crossings of `x`, linearly interpolated.
fn upward_crossings(t: &[f64], x: &[f64]) -> Vec<f64> {
    (1..x.len())
        .filter(|&i| x[i - 1] < 0.0 && x[i] >= 0.0)
        .map(|i| t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]))
        .collect()
}

#[test]
fn undamped_frequency_matches_closed_form_within_0_1_percent() {
    let (j1, j2, c) = (1.0_f64, 2.0_f64, 1000.0_f64);
    let wn = (c * (j1 + j2) / (j1 * j2)).sqrt();
    for method in [Method::Implicit { order: 4 }, Method::Rk4] {
        let r = run(j1, j2, c, 0.0, 1.0, 0.0, 1e-4, 3.0, method);
        let z = upward_crossings(&r.t, &r.twist);
        assert!(z.len() > 10);
        let period = (z[z.len() - 1] - z[0]) / (z.len() - 1) as f64;
        let f = 2.0 * std::f64::consts::PI / period;
        assert!((f - wn).abs() / wn < 1e-3, "{method:?}: {f} vs {wn}");
        let p0 = r.momentum[0];
        assert!(r.momentum.iter().all(|p| (p - p0).abs() < 1e-9 * p0.abs()), "momentum drifts");
    }
}

#[test]
fn damped_amplitude_decays_at_the_analytic_rate() {
    let (j1, j2, c, k) = (1.0_f64, 2.0_f64, 1000.0_f64, 2.0_f64);
    let jr = j1 * j2 / (j1 + j2);
    let sigma = k / (2.0 * jr);
    let wd = (c / jr - sigma * sigma).sqrt();
    let r = run(j1, j2, c, k, 1.0, 0.0, 1e-4, 2.0, Method::Implicit { order: 4 });
    // Closed form for θ(0) = 0, θ'(0) = w1 − w2 = 1: θ = e^{−σt}·sin(ω_d t)/ω_d.
    let mut worst: f64 = 0.0;
    for (t, th) in r.t.iter().zip(&r.twist) {
        let exact = (-sigma * t).exp() * (wd * t).sin() / wd;
        worst = worst.max((th - exact).abs());
    }
    let amplitude = 1.0 / wd;
    assert!(worst < 1e-4 * amplitude, "max error {worst} vs amplitude {amplitude}");
    // Successive peaks shrink by e^{−σ·T_d}.
    let peaks: Vec<f64> = (1..r.twist.len() - 1)
        .filter(|&i| r.twist[i] > r.twist[i - 1] && r.twist[i] >= r.twist[i + 1] && r.twist[i] > 0.0)
        .map(|i| r.twist[i])
        .collect();
    let ratio = (peaks[peaks.len() - 1] / peaks[0]).ln() / (peaks.len() - 1) as f64;
    let expected = -sigma * 2.0 * std::f64::consts::PI / wd;
    assert!((ratio - expected).abs() < 1e-3 * expected.abs(), "log decrement {ratio} vs {expected}");
}
