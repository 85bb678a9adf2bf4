//! Clutch, brake, transmission and differential against closed forms and conservation laws.

use powertrain::brake::{BrakeHandle, BrakeParams};
use powertrain::clutch::{effective_radius, ClutchHandle, ClutchParams, RadiusModel};
use powertrain::differential::{DifferentialHandle, DifferentialParams};
use powertrain::gearbox::{GearboxHandle, GearboxKind, GearboxParams};
use powertrain::{Method, NetworkBuilder, Ports};

const H: f64 = 1e-3;
const IMPLICIT: Method = Method::Implicit { order: 2 };

fn clutch(mu_k: f64, mu_s: f64, f_max: f64, j_1: f64, j_2: f64) -> ClutchParams {
    ClutchParams { mu_k, mu_s, f_max, j_1, j_2, ..ClutchParams::defaults() }
}

#[test]
fn clutch_radius_options_equal_their_formulas() {
    let (ro, ri) = (0.215_f64, 0.125_f64);
    assert_eq!(effective_radius(ro, ri, RadiusModel::UniformWear), 0.5 * (ro + ri));
    let up = 2.0 / 3.0 * (ro.powi(3) - ri.powi(3)) / (ro * ro - ri * ri);
    assert!((effective_radius(ro, ri, RadiusModel::UniformPressure) - up).abs() < 1e-15);
    let p = ClutchParams::defaults();
    let (s, k) = p.capacity(1.0);
    assert!((k - 0.27 * 22000.0 * 0.17 * 2.0).abs() < 1e-9);
    assert!((s - 0.30 * 22000.0 * 0.17 * 2.0).abs() < 1e-9);
    let bad = ClutchParams { r_o: 0.1, r_i: 0.2, ..p }.validate().unwrap_err().to_string();
    assert!(bad.contains("'r_i'") && bad.contains("'r_o'"), "{bad}");
}

#[test]
fn engaging_a_spinning_side_onto_a_still_one_conserves_momentum_and_books_the_heat() {
    let (j1, j2, w0) = (1.0, 2.0, 100.0);
    let p = clutch(0.3, 0.33, 1000.0, j1, j2);
    let t_k = p.capacity(1.0).1;
    let mut b = NetworkBuilder::new();
    let c = ClutchHandle::add(&mut b, "clutch", p, w0, 0.0);
    let mut net = b.build(H, IMPLICIT).unwrap();
    c.set_engagement(&mut net, 1.0);
    net.settle_modes();
    let mut heat = 0.0; // ∫ T·Δω dt, trapezoid, from the outputs
    let mut prev = c.torque(&net) * c.slip(&net);
    let mut t_lock = None;
    for i in 1..=3000 {
        net.step().unwrap();
        let now = c.torque(&net) * c.slip(&net);
        heat += 0.5 * H * (prev + now);
        prev = now;
        let p1 = j1 * net.speed(c.side_1) + j2 * net.speed(c.side_2);
        assert!((p1 - j1 * w0).abs() < 1e-9 * j1 * w0, "momentum {p1}");
        if t_lock.is_none() && c.is_stuck(&net) {
            t_lock = Some(i as f64 * H);
        }
    }
    let wf = j1 * w0 / (j1 + j2);
    assert!((net.speed(c.side_1) - wf).abs() < 1e-9 && (net.speed(c.side_2) - wf).abs() < 1e-9);
    let analytic_lock = (w0 - wf) * j1 / t_k;
    assert!((t_lock.unwrap() - analytic_lock).abs() <= 1.5 * H, "lock at {t_lock:?}, expected {analytic_lock}");
    let lost = 0.5 * j1 * w0 * w0 - 0.5 * (j1 + j2) * wf * wf;
    let booked = net.dissipated(c.coupling, 0.0);
    assert!((booked - lost).abs() < 1e-3 * lost, "booked {booked} vs lost {lost}");
    assert!((heat - lost).abs() < 1e-3 * lost, "∫T·Δω dt = {heat} vs lost {lost}");
    let cp = net.coupling(c.coupling).unwrap();
    assert_eq!((cp.locks, cp.breakaways), (1, 0), "one lock, no chatter");
}

#[test]
fn stuck_clutch_transmits_torque_below_its_static_limit_and_slips_above_it() {
    // Side 1 driven by a torque T, side 2 free: stuck, the clutch carries T·J2/(J1+J2).
    let (j1, j2) = (1.0, 3.0);
    let p = clutch(0.27, 0.30, 1000.0, j1, j2);
    let (t_s, t_k) = p.capacity(1.0);
    for (drive, should_slip) in [(0.9 * t_s * (j1 + j2) / j2, false), (1.2 * t_s * (j1 + j2) / j2, true)] {
        let mut b = NetworkBuilder::new();
        let c = ClutchHandle::add(&mut b, "clutch", p, 0.0, 0.0);
        let motor = b.torque("drive", Ports::one(c.side_1, 1.0));
        let mut net = b.build(H, IMPLICIT).unwrap();
        c.set_engagement(&mut net, 1.0);
        net.set_torque(motor, drive);
        for _ in 0..500 {
            net.step().unwrap();
        }
        if should_slip {
            assert!(c.slip(&net) > 0.1, "slips: {}", c.slip(&net));
            assert!(
                (c.torque(&net) - t_k).abs() < 1e-9 * t_k,
                "slipping torque {} = μ_k·F_n·r·N {}",
                c.torque(&net),
                t_k
            );
        } else {
            assert!(c.slip(&net).abs() < 1e-9, "no slip: {}", c.slip(&net));
            let carried = drive * j2 / (j1 + j2);
            assert!((c.torque(&net) - carried).abs() < 1e-6 * carried, "{} vs {carried}", c.torque(&net));
            let a = drive / (j1 + j2);
            assert!((net.speed(c.side_2) - a * 0.5).abs() < 1e-6 * a * 0.5);
        }
    }
}

#[test]
fn brake_stops_a_wheel_at_the_analytic_time_and_holds_without_reversal() {
    let (j, w0) = (14.0, 30.0);
    let p = BrakeParams::defaults();
    let demand = 0.1;
    let t_b = p.torque(demand);
    let mut b = NetworkBuilder::new();
    let wheel = b.body("wheel", j, w0, 0.0);
    let brake = BrakeHandle::add(&mut b, "brake", p, wheel);
    let mut net = b.build(H, IMPLICIT).unwrap();
    brake.set_demand(&mut net, demand);
    let t_stop = j * w0 / t_b;
    let mut stopped_at = None;
    let steps = ((t_stop + 60.0) / H) as usize;
    for i in 1..=steps {
        net.step().unwrap();
        let w = net.speed(wheel);
        assert!(w >= -1e-12, "reversed: {w} at step {i}");
        if stopped_at.is_none() && w.abs() < 1e-12 {
            stopped_at = Some(i as f64 * H);
        }
    }
    assert!((stopped_at.unwrap() - t_stop).abs() <= 1.5 * H, "{stopped_at:?} vs {t_stop}");
    assert!(net.speed(wheel).abs() < 1e-12);
    let phi_stop = w0 * t_stop / 2.0;
    assert!((net.angle(wheel) - phi_stop).abs() < 1e-3 * phi_stop, "angle {} vs {phi_stop}", net.angle(wheel));
}

#[test]
fn brake_holds_against_a_drive_torque_below_its_limit() {
    let p = BrakeParams::defaults();
    let mut b = NetworkBuilder::new();
    let wheel = b.body("wheel", 14.0, 0.0, 0.0);
    let brake = BrakeHandle::add(&mut b, "brake", p, wheel);
    let drive = b.torque("drive", Ports::one(wheel, 1.0));
    let mut net = b.build(H, IMPLICIT).unwrap();
    brake.set_demand(&mut net, 0.5);
    net.set_torque(drive, 0.95 * p.torque(0.5));
    // It holds with the anchor's elastic deflection, which does not grow: no creep in 60 s.
    for _ in 0..1000 {
        net.step().unwrap();
    }
    let held_at = net.angle(wheel);
    for _ in 0..59_000 {
        net.step().unwrap();
    }
    assert!(held_at.abs() < 1e-8, "deflection {held_at}");
    assert!(
        net.speed(wheel).abs() < 1e-12 && (net.angle(wheel) - held_at).abs() < 1e-12,
        "{} {}",
        net.speed(wheel),
        net.angle(wheel)
    );
    // Above the limit it turns.
    net.set_torque(drive, 1.05 * p.torque(0.5));
    for _ in 0..1000 {
        net.step().unwrap();
    }
    assert!(net.speed(wheel) > 0.0);
}

/// Input inertia driven by a torque, output loaded by a torque, through gearbox `g`.
fn gearbox_run(efficiency: f64, drive: f64, load: f64, w_out0: f64) -> (f64, f64, f64, f64, f64) {
    let mut p = GearboxParams::defaults(GearboxKind::SevenWithRange);
    p.efficiency = efficiency;
    let mut b = NetworkBuilder::new();
    let g = GearboxHandle::add(&mut b, "gearbox", p, 3, w_out0);
    let t_in = b.torque("drive", Ports::one(g.input, 1.0));
    let t_out = b.torque("load", Ports::one(g.output, -1.0));
    let mut net = b.build(H, IMPLICIT).unwrap();
    net.set_torque(t_in, drive);
    net.set_torque(t_out, load);
    let ke0 = net.kinetic_energy();
    let mut input_work = 0.0;
    let mut output_work = 0.0;
    for _ in 0..2000 {
        let (wi0, wo0) = (net.speed(g.input), net.speed(g.output));
        net.step().unwrap();
        input_work += drive * 0.5 * H * (wi0 + net.speed(g.input));
        output_work += load * 0.5 * H * (wo0 + net.speed(g.output));
    }
    let i = g.ratio().unwrap();
    (
        net.speed(g.input) / net.speed(g.output) / i,
        input_work,
        output_work,
        net.kinetic_energy() - ke0,
        net.dissipated(g.mesh, 0.0),
    )
}

#[test]
fn gearbox_speed_ratio_is_exact_and_power_balances_in_driving_and_overrun() {
    // Lossless: ω_in = i·ω_out and input work = output work + kinetic energy change.
    let (ratio, w_in, w_out, dke, loss) = gearbox_run(1.0, 500.0, 1000.0, 10.0);
    assert!((ratio - 1.0).abs() < 1e-6, "speed ratio {ratio}");
    assert!((w_in - w_out - dke).abs() < 1e-4 * w_in, "{w_in} {w_out} {dke}");
    assert!(loss.abs() < 1e-4 * w_in);
    // Driving with losses: the loss is (1 − η) of the transmitted power, and positive.
    let (_, w_in, w_out, dke, loss) = gearbox_run(0.9, 500.0, 1000.0, 10.0);
    assert!(loss > 0.0 && (w_in - w_out - dke - loss).abs() < 1e-3 * w_in, "driving: {w_in} {w_out} {dke} {loss}");
    // Overrun: the load drives the input backwards through the box (negative drive power).
    let (_, w_in, w_out, dke, loss) = gearbox_run(0.9, -500.0, -4000.0, 10.0);
    assert!(loss > 0.0, "overrun loss {loss}");
    assert!((w_in - w_out - dke - loss).abs() < 1e-3 * w_out.abs(), "overrun: {w_in} {w_out} {dke} {loss}");
}

#[test]
fn neutral_disconnects_and_a_gear_change_is_a_momentum_conserving_engagement() {
    let p = GearboxParams::defaults(GearboxKind::Five);
    let mut b = NetworkBuilder::new();
    let mut g = GearboxHandle::add(&mut b, "gearbox", p.clone(), 0, 0.0);
    let drive = b.torque("drive", Ports::one(g.input, 1.0));
    let mut net = b.build(H, IMPLICIT).unwrap();
    net.set_torque(drive, 10.0);
    for _ in 0..100 {
        net.step().unwrap();
    }
    assert!(net.speed(g.output).abs() < 1e-15, "neutral transmits nothing");
    assert!((net.speed(g.input) - 10.0 / 0.1 * 0.1).abs() < 1e-9);
    net.set_torque(drive, 0.0);
    // Engage gear 2 (i = 3): momentum about the reduced coordinate is conserved.
    let (ji, jo) = (p.j_in, p.j_out);
    let i = 3.0;
    let wi = net.speed(g.input);
    g.select(&mut net, 2, 0);
    net.step().unwrap();
    let w_out = net.speed(g.output);
    let expected = (ji * wi * i) / (ji * i * i + jo);
    assert!((w_out - expected).abs() < 1e-9 * expected, "{w_out} vs {expected}");
    assert!((net.speed(g.input) - i * w_out).abs() < 1e-9);
}

#[test]
fn differential_obeys_equations_3_and_4_and_the_lock_equalises_the_sides() {
    let mut p = DifferentialParams::defaults();
    p.efficiency = 1.0;
    let mut b = NetworkBuilder::new();
    let d = DifferentialHandle::add(&mut b, "diff", p, 0.0);
    let drive = b.torque("drive", Ports::one(d.input, 1.0));
    let load_l = b.torque("load_l", Ports::one(d.left, -1.0));
    let load_r = b.torque("load_r", Ports::one(d.right, -1.0));
    let mut net = b.build(H, IMPLICIT).unwrap();
    net.set_torque(drive, 100.0);
    net.set_torque(load_l, 0.0);
    net.set_torque(load_r, 200.0);
    // The mesh is rigid to 1e-5 of the speed in the step a load jumps (the anchor's transient)
    // and to rounding a few steps later.
    for i in 0..200 {
        net.step().unwrap();
        let wc = 0.5 * (net.speed(d.left) + net.speed(d.right));
        let err = (net.speed(d.input) - p.ratio * wc).abs() / net.speed(d.input).abs();
        assert!(err < if i < 4 { 1e-5 } else { 1e-12 }, "eq. 4 at step {i}: relative error {err:e}");
    }
    // Equal torques to both sides (eq. 3 with s = ½): with J_l = J_r the left (unloaded) side
    // accelerates faster; the difference of accelerations is the load over J.
    let mesh = net.element_eval(d.mesh);
    assert!((mesh.torque[1] - mesh.torque[2]).abs() < 1e-6 * mesh.torque[1].abs(), "T_l = T_r: {mesh:?}");
    assert!(
        (-mesh.torque[0] * p.ratio - (mesh.torque[1] + mesh.torque[2])).abs() < 1e-6 * mesh.torque[1].abs(),
        "T_in·i = T_l + T_r"
    );
    assert!(net.speed(d.left) > net.speed(d.right) + 1.0);
    d.set_lock(&mut net, 1.0);
    for _ in 0..50 {
        net.step().unwrap();
    }
    assert!(
        (net.speed(d.left) - net.speed(d.right)).abs() < 1e-9,
        "locked: {} {}",
        net.speed(d.left),
        net.speed(d.right)
    );
}
