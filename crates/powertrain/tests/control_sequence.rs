//! Control block (paper §4) against a synthetic truck: the engine speed rises linearly while a
//! gear is engaged and drops at each shift to the synchronous speed of the next gear; the
//! vehicle speed follows from the gear and decelerates with the brake. Checked: the gear order
//! 1, 0, 2, 0, …, 7; the launch and every shift's clutch/throttle/gear timings to within one
//! update step; the start of braking and its ramp; the hold after standstill; determinism; and
//! that `update` does not allocate (a counting global allocator).

use powertrain::control::{Commands, ControlParams, Controller, Phase};
use test_support::alloc::thread_allocations as allocs;

// Counts allocations per thread (tests run in parallel threads).
test_support::count_allocations!();

const RPM: f64 = std::f64::consts::PI / 30.0;
const RATIOS: [f64; 7] = [7.53, 5.38, 3.84, 2.74, 1.96, 1.40, 1.00];
const AXLE: f64 = 4.7;
const R_WHEEL: f64 = 0.52;
const DT: f64 = 1e-3;

/// Vehicle speed (m/s) at engine speed `w` (rad/s) in gear `g` (1-based).
fn kinematic_v(w: f64, g: i32) -> f64 {
    w / (RATIOS[(g - 1) as usize] * AXLE) * R_WHEEL
}
fn kinematic_w(v: f64, g: i32) -> f64 {
    v / R_WHEEL * RATIOS[(g - 1) as usize] * AXLE
}

#[derive(Clone, Copy)]
struct Sample {
    t: f64,
    w: f64,
    v: f64,
    c: Commands,
}

/// Runs the controller against the synthetic plant for `t_end` s; returns the samples and the
/// number of heap allocations made inside the update loop.
fn run(params: ControlParams, t_end: f64) -> (Vec<Sample>, u64) {
    let n = (t_end / DT).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    let mut ctl = Controller::checked(params).unwrap();
    let (mut w, mut v) = (650.0 * RPM, 0.0);
    let mut last_gear = 1;
    let before = allocs();
    for i in 0..=n {
        let t = i as f64 * DT;
        let c = ctl.update(t, w, v);
        out.push(Sample { t, w, v, c });
        // Plant over [t, t + DT] with the commands held.
        match c.phase {
            Phase::Stand => {}
            Phase::Launch => {
                w += 100.0 * RPM * DT;
                v = kinematic_v(w, 1) * c.clutch;
            }
            Phase::Drive => {
                w += 400.0 * RPM * DT;
                v = kinematic_v(w, c.gear);
            }
            Phase::ShiftOpen | Phase::ShiftChange => {
                w = (w - 300.0 * RPM * DT).max(650.0 * RPM);
            }
            Phase::ShiftClose => {
                if c.gear != last_gear {
                    w = kinematic_w(v, c.gear); // synchronised by the closing clutch
                }
            }
            Phase::Brake | Phase::Hold => {
                v = (v - 3.0 * c.brake * DT).max(0.0);
                w = (w - 300.0 * RPM * DT).max(650.0 * RPM);
            }
        }
        if c.gear > 0 {
            last_gear = c.gear;
        }
    }
    let n_alloc = allocs() - before;
    (out, n_alloc)
}

/// First sample index at or after `from` satisfying `f`.
fn first(s: &[Sample], from: usize, f: impl Fn(&Sample) -> bool) -> Option<usize> {
    (from..s.len()).find(|&i| f(&s[i]))
}

/// The value at time `t` (nearest sample).
fn at(s: &[Sample], t: f64) -> &Sample {
    &s[(t / DT).round() as usize]
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn stand_launch_seven_shifts_brake_and_hold() {
    let p = ControlParams::default();
    let (s, allocs) = run(p, 60.0);
    assert_eq!(allocs, 0, "Controller::update allocated");
    // The counter does count (so the zero above means something).
    let b = self::allocs();
    let v = std::hint::black_box(vec![1u8; 16]);
    assert!(self::allocs() > b && v.len() == 16);

    // Stand: clutch open, lowest gear, no throttle, no brake, until the start delay.
    for x in s.iter().filter(|x| x.t < 1.0 - 1e-12) {
        assert_eq!(
            (x.c.phase, x.c.throttle, x.c.clutch, x.c.gear, x.c.brake),
            (Phase::Stand, 0.0, 0.0, 1, 0.0),
            "t {}",
            x.t
        );
    }
    // Launch: the clutch closes linearly over 1.5 s at throttle 0.6, then full throttle.
    let slope_tol = DT / 1.5 + 1e-12;
    assert_eq!(at(&s, 1.0).c.phase, Phase::Launch);
    assert!(close(at(&s, 1.75).c.clutch, 0.5, slope_tol));
    assert!(close(at(&s, 1.3).c.clutch, 0.2, slope_tol));
    for x in s.iter().filter(|x| x.t > 1.0 && x.t < 2.5 - 1e-9) {
        assert_eq!((x.c.throttle, x.c.gear), (0.6, 1), "t {}", x.t);
    }
    let drive = first(&s, 0, |x| x.c.phase == Phase::Drive).unwrap();
    assert!(close(s[drive].t, 2.5, DT + 1e-9), "drive from {}", s[drive].t);
    assert_eq!((s[drive].c.throttle, s[drive].c.clutch), (1.0, 1.0));

    // The gear sequence 1, 0, 2, 0, …, 0, 7 with no other values.
    let mut gears: Vec<i32> = s.iter().map(|x| x.c.gear).collect();
    gears.dedup();
    let expected: Vec<i32> = (1..=7).flat_map(|g| if g == 1 { vec![1] } else { vec![0, g] }).collect();
    assert_eq!(gears, expected);

    // Every shift.
    let mut i = drive;
    for g in 1..7 {
        let ts_i = first(&s, i, |x| x.c.phase == Phase::ShiftOpen).unwrap();
        let ts = s[ts_i].t;
        // Triggered at the first update where the engine reached 1800 rpm.
        assert!(s[ts_i].w >= p.upshift_speed && s[ts_i - 1].w < p.upshift_speed, "shift {g} at {ts}");
        assert_eq!(s[ts_i - 1].c.gear, g);
        // Throttle 0 from the shift start until the clutch has closed again (1.0 s).
        for x in &s[ts_i..] {
            if x.t > ts + 1.0 - 1e-9 {
                break;
            }
            assert_eq!(x.c.throttle, 0.0, "shift {g}: throttle at {}", x.t);
        }
        // Clutch opens linearly over 0.3 s.
        assert!(close(at(&s, ts + 0.15).c.clutch, 0.5, DT / 0.3 + 1e-9));
        assert_eq!(at(&s, ts + 0.15).c.gear, g);
        // Neutral during the next 0.2 s, the clutch open.
        let n_i = first(&s, ts_i, |x| x.c.gear == 0).unwrap();
        assert!(close(s[n_i].t, ts + 0.3, DT + 1e-9), "shift {g}: neutral from {} (start {ts})", s[n_i].t);
        assert_eq!(s[n_i].c.clutch, 0.0);
        // The next gear at +0.5 s, the clutch closing over 0.5 s.
        let g_i = first(&s, n_i, |x| x.c.gear == g + 1).unwrap();
        assert!(close(s[g_i].t, ts + 0.5, DT + 1e-9), "shift {g}: gear {} at {}", g + 1, s[g_i].t);
        assert!(s[g_i].c.clutch < 2.0 * DT / 0.5 + 1e-9);
        assert!(close(at(&s, ts + 0.75).c.clutch, 0.5, DT / 0.5 + 1e-9));
        // Full throttle and closed clutch at +1.0 s.
        let d_i = first(&s, g_i, |x| x.c.phase == Phase::Drive).unwrap();
        assert!(close(s[d_i].t, ts + 1.0, DT + 1e-9), "shift {g}: drive at {}", s[d_i].t);
        assert_eq!((s[d_i].c.throttle, s[d_i].c.clutch, s[d_i].c.gear), (1.0, 1.0, g + 1));
        i = d_i;
    }
    assert!(first(&s, i, |x| x.c.phase == Phase::ShiftOpen).is_none(), "no shift beyond top gear");

    // Braking in top gear at 1900 rpm (the vehicle-speed limit is not reached at 79 km/h).
    let b_i = first(&s, i, |x| x.c.phase == Phase::Brake).unwrap();
    let tb = s[b_i].t;
    assert!(s[b_i].w >= p.brake_engine_speed && s[b_i - 1].w < p.brake_engine_speed);
    assert!(s[b_i].v < p.brake_vehicle_speed);
    assert_eq!(s[b_i].c.gear, 7);
    assert!(close(at(&s, tb + 0.25).c.brake, 0.3, 0.6 * DT / 0.5 + 1e-9));
    assert!(close(at(&s, tb + 0.15).c.clutch, 0.5, DT / 0.3 + 1e-9));
    for x in &s[b_i..] {
        assert_eq!(x.c.throttle, 0.0);
        // Full demand once ramped up, eased off with the speed below the release speed, then
        // back up to the full demand over the ramp time after standstill.
        if x.t >= tb + 0.5 + DT && x.c.phase == Phase::Brake {
            let eased = p.stop_brake_level + (p.brake_level - p.stop_brake_level) * x.v.abs() / p.stop_release_speed;
            assert!(close(x.c.brake, 0.6_f64.min(eased), 1e-12), "brake {} at {} ({} m/s)", x.c.brake, x.t, x.v);
        }
        if x.t >= tb + 0.3 + DT {
            assert_eq!(x.c.clutch, 0.0);
        }
    }
    // Hold from standstill to the end, brakes on.
    let h_i = first(&s, b_i, |x| x.c.phase == Phase::Hold).unwrap();
    assert!(s[h_i].v <= p.standstill_speed && s[h_i - 1].v > p.standstill_speed);
    assert!(s.last().unwrap().t - s[h_i].t > 10.0, "the run must go on after the stop");
    let th = s[h_i].t;
    assert!(close(s[h_i].c.brake, p.stop_brake_level, 0.6 * DT / 0.5 + 1e-9), "hold starts eased: {}", s[h_i].c.brake);
    assert!(
        s[h_i..].iter().filter(|x| x.t >= th + 0.5 + DT).all(|x| close(x.c.brake, 0.6, 1e-12)),
        "then holds at 0.6"
    );
    for x in &s[h_i..] {
        assert_eq!((x.c.phase, x.c.throttle, x.c.clutch), (Phase::Hold, 0.0, 0.0));
        assert!(x.v <= p.standstill_speed);
    }
    assert_eq!(s.last().unwrap().v, 0.0);
}

#[test]
fn vehicle_speed_limit_also_starts_braking() {
    let p = ControlParams { brake_vehicle_speed: 60.0 / 3.6, ..ControlParams::default() };
    let (s, _) = run(p, 60.0);
    let b_i = first(&s, 0, |x| x.c.phase == Phase::Brake).unwrap();
    assert_eq!(s[b_i].c.gear, 7);
    assert!(s[b_i].v >= p.brake_vehicle_speed && s[b_i - 1].v < p.brake_vehicle_speed);
    assert!(s[b_i].w < p.brake_engine_speed);
}

#[test]
fn the_run_is_deterministic() {
    let (a, _) = run(ControlParams::default(), 40.0);
    let (b, _) = run(ControlParams::default(), 40.0);
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.c, y.c);
    }
    // A clone mid-run continues identically (an FMU state copy).
    let mut c1 = Controller::new(ControlParams::default());
    for x in &a[..12_345] {
        c1.update(x.t, x.w, x.v);
    }
    let mut c2 = c1.clone();
    for x in &a[12_345..] {
        assert_eq!(c1.update(x.t, x.w, x.v), c2.update(x.t, x.w, x.v));
    }
}

#[test]
fn long_update_steps_still_pass_every_phase_in_order() {
    // With 0.25 s updates several phases may pass in one update; the gear still steps by one.
    let mut ctl = Controller::new(ControlParams::default());
    let mut gears = vec![];
    let mut t = 0.0;
    while t < 40.0 {
        let w = if ctl.phase() == Phase::Drive { 1900.0 * RPM } else { 1000.0 * RPM };
        let c = ctl.update(t, w, 10.0);
        gears.push(c.gear);
        t += 0.25;
    }
    gears.dedup();
    let nonzero: Vec<i32> = gears.into_iter().filter(|&g| g != 0).collect();
    assert_eq!(nonzero, vec![1, 2, 3, 4, 5, 6, 7]);
    assert_eq!(ctl.phase(), Phase::Brake);
    assert_eq!(ctl.shifts(), 6);
}
