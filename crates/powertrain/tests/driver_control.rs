//! The built-in control drives the trucks as a driver does, and their clutches hold their
//! engines (issue 13, items 2 and 3), checked at every internal step of the default runs:
//!
//! - the clutch holds: once it has locked in a drive phase it stays stuck at full throttle in
//!   every gear (with the 30 kN clamp force; at the old 22 kN it breaks loose in the upper
//!   gears), and `fmu-build`'s checks find nothing to warn about in a shipped preset;
//! - every gear pulls at full throttle with the clutch locked for at least 0.5 s before the
//!   next upshift, and no upshift lugs the engine below 1000 rpm;
//! - the clutch disc and the gearbox input never run more than 5 % above the engine's governed
//!   speed (2100 rpm): a shift keeps the clutch closed through the driveline's torque reversal
//!   and selects neutral there;
//! - hill hold: on a 12 % slope the truck does not roll back more than 5 mm when it moves off.

use powertrain::assembly::{checks, Assembly, Description, Overrides};
use powertrain::control::{ControlParams, Phase};
use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::path::PathBuf;
use std::sync::OnceLock;

const RPM: f64 = PI / 30.0;

struct Params(BTreeMap<&'static str, f64>);
impl Overrides for Params {
    fn real(&self, name: &str) -> Option<f64> {
        self.0.get(name).copied()
    }
    fn string(&self, _: &str) -> Option<String> {
        None
    }
}

fn path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles").join(format!("{name}.toml"))
}

fn description(name: &str) -> Description {
    Description::parse(&std::fs::read_to_string(path(name)).unwrap(), &format!("{name}.toml")).unwrap()
}

/// The state after one internal step.
#[derive(Clone, Copy, Debug)]
struct Step {
    t: f64,
    phase: Phase,
    /// Start of the control phase (s).
    start: f64,
    /// Engaged gear (0 neutral).
    gear: i32,
    throttle: f64,
    brake: f64,
    /// Engine, clutch disc and gearbox input speeds (rad/s).
    engine: f64,
    disc: f64,
    input: f64,
    stuck: bool,
    /// Distance travelled (m).
    x: f64,
}

/// A preset's run with the built-in control, recorded at every internal step, on `slope` (rad)
/// with the parameter values `params`, up to `stop` s (or its default experiment).
fn run(name: &str, slope: f64, params: &[(&'static str, f64)], stop: Option<f64>) -> Vec<Step> {
    let desc = description(name);
    let overrides = Params(params.iter().copied().collect());
    let mut a = Assembly::new(&desc, &overrides, path(name).parent().unwrap()).unwrap();
    a.external.slope = slope;
    let names: Vec<String> = a.interface().outputs.iter().map(|o| o.name.clone()).collect();
    let col = |n: &str| names.iter().position(|x| x == n).unwrap_or_else(|| panic!("no output {n}"));
    let (slip, stuck, input) = (col("clutch.slip"), col("clutch.stuck"), col("gearbox.speed_in"));
    let mut out = vec![0.0; names.len()];
    let stop = stop.unwrap_or(desc.experiment.stop_time);
    let mut steps = Vec::new();
    while a.time() < stop - 1e-9 {
        a.step().unwrap();
        a.outputs_now(&mut out);
        let c = a.controller().unwrap();
        let cmd = a.commands();
        steps.push(Step {
            t: a.time(),
            phase: c.phase(),
            start: c.phase_start(),
            gear: a.gear(),
            throttle: cmd.throttle,
            brake: cmd.brake,
            engine: a.engine_speed(),
            disc: a.engine_speed() - out[slip],
            input: out[input],
            stuck: out[stuck] == 1.0,
            x: a.distance(),
        });
    }
    steps
}

fn truck() -> &'static [Step] {
    static T: OnceLock<Vec<Step>> = OnceLock::new();
    T.get_or_init(|| run("vehicle6x6", 0.0, &[], None))
}

/// The drive phases of a run: (gear, first step, one past the last step).
fn drives(run: &[Step]) -> Vec<(i32, usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < run.len() {
        if run[i].phase == Phase::Drive {
            let j = (i..run.len()).find(|&j| run[j].phase != Phase::Drive).unwrap_or(run.len());
            out.push((run[i].gear, i, j));
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// Stuck-to-slipping transitions of the clutch inside the drive phases: (gear, time).
fn breakaways(run: &[Step]) -> Vec<(i32, f64)> {
    let mut out = Vec::new();
    for (gear, i, j) in drives(run) {
        for k in i + 1..j {
            if run[k - 1].stuck && !run[k].stuck {
                out.push((gear, run[k].t));
            }
        }
    }
    out
}

#[test]
fn the_clutch_stays_stuck_at_full_throttle_in_every_gear_once_it_has_locked() {
    // 30 kN: kinetic capacity 0.27·30 kN·0.17 m·2 = 2754 N·m (1.31x the 2100 N·m peak), static
    // 3060 N·m. With the throttle a pedal (no step to excite the shuffle) the clutch torque
    // stays below the static capacity after the lock in every gear.
    let run = truck();
    let d = drives(run);
    assert_eq!(d.iter().map(|x| x.0).collect::<Vec<_>>(), (1..=7).collect::<Vec<_>>(), "one drive phase per gear");
    for &(gear, i, j) in &d {
        assert!(run[i..j].iter().any(|s| s.stuck), "gear {gear}: the clutch locks");
    }
    assert_eq!(breakaways(run), vec![], "the clutch broke loose in a drive phase");
    // At the old 22 kN (2020 N·m kinetic, below the engine's peak) it breaks loose at full
    // throttle in the upper gears, where the engine passes through its peak torque.
    let weak = run_22kn();
    let loose = breakaways(&weak);
    eprintln!("22 kN: the clutch breaks loose at full throttle at {loose:?} (gear, s)");
    assert!(loose.iter().any(|&(g, _)| g >= 5), "{loose:?}");
}

fn run_22kn() -> Vec<Step> {
    run("vehicle6x6", 0.0, &[("clutch.F_max", 22000.0)], Some(40.0))
}

#[test]
fn no_shipped_preset_has_a_clutch_that_cannot_hold_its_engine() {
    // fmu-build --from prints these warnings; the shipped presets give none. Each uses the
    // default truck engine (2100 N·m peak) and now says F_max = 30 kN.
    for name in ["vehicle6x6", "vehicle4x2", "vehicle4x4", "vehicle6x4"] {
        let w = checks::warnings(&description(name)).unwrap();
        assert!(w.is_empty(), "{name}: {w:?}");
    }
    // The check names a preset with the old 22 kN.
    let text = std::fs::read_to_string(path("vehicle6x6")).unwrap().replace("F_max = 30000.0", "F_max = 22000.0");
    let w = checks::warnings(&Description::parse(&text, "vehicle6x6.toml").unwrap()).unwrap();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("2020 N·m") && w[0].contains("2100 N·m peak"), "{}", w[0]);
}

#[test]
fn every_gear_pulls_at_full_throttle_with_the_clutch_locked_for_half_a_second() {
    // The throttle reaches the drive throttle at the drive phase's start + (1 − u_0)·T_rise
    // (u_0 = 0.6 after the launch, 0 after a shift); from there to the next shift (or the
    // braking, in the top gear) the clutch is stuck at every step and at least
    // upshift_pull_time (0.5 s) passes.
    let p = ControlParams::default();
    let run = truck();
    let mut pulls = Vec::new();
    for (gear, i, j) in drives(run) {
        let u0 = if gear == 1 { p.launch_throttle } else { 0.0 };
        let full = run[i].start + (p.drive_throttle - u0) * p.throttle_rise_time;
        let end = run[j].start;
        assert!(matches!(run[j].phase, Phase::ShiftOpen | Phase::Brake), "gear {gear}: {:?}", run[j].phase);
        // (The commands recorded at a step's end are those held over its last piece.)
        for s in run[i..j].iter().filter(|s| s.t > full + 1e-6) {
            assert_eq!((s.throttle, s.stuck), (p.drive_throttle, true), "gear {gear} at {} s", s.t);
        }
        pulls.push((gear, end - full));
    }
    eprintln!("full throttle with the clutch locked (gear, s): {pulls:.3?}");
    assert_eq!(pulls.len(), 7);
    for (gear, pull) in pulls {
        assert!(pull >= p.upshift_pull_time - 1e-9, "gear {gear}: {pull} s at full throttle");
    }
}

#[test]
fn no_upshift_lugs_the_engine_below_1000_rpm() {
    // From each upshift's engagement of the next gear to the next shift (or the braking): the
    // engine speed never below 1000 rpm. With the paper's sequence the shuffle after the 1→2
    // engagement threw the engine over the upshift speed at 9.4 km/h and 3rd gear then lugged
    // it to 872 rpm.
    let run = truck();
    let mut lowest = Vec::new();
    for k in 1..run.len() {
        if run[k].gear >= 2 && run[k - 1].gear == 0 {
            let end = (k..run.len()).find(|&j| matches!(run[j].phase, Phase::ShiftOpen | Phase::Brake)).unwrap();
            let low = run[k..end].iter().map(|s| s.engine).fold(f64::INFINITY, f64::min);
            lowest.push((run[k].gear, low / RPM));
        }
    }
    eprintln!("lowest engine speed after each upshift (gear, rpm): {lowest:.0?}");
    assert_eq!(lowest.len(), 6);
    for (gear, rpm) in lowest {
        assert!(rpm >= 1000.0, "gear {gear}: {rpm} rpm");
    }
}

#[test]
fn the_disc_and_gearbox_input_stay_within_5_percent_of_the_governed_speed() {
    // 2100 rpm governed: 2205 rpm at most, on every preset, at every step. With the clutch
    // opened while the wound-up driveline swung back, the 6x6's disc reached 2450 rpm at the
    // 3→4 shift (2467 at this 4 ms step).
    let limit = 1.05 * 2100.0 * RPM;
    for name in ["vehicle6x6", "vehicle4x2", "vehicle4x4", "vehicle6x4"] {
        let own;
        let run = if name == "vehicle6x6" {
            truck()
        } else {
            own = run(name, 0.0, &[], None);
            &own[..]
        };
        let disc = run.iter().max_by(|a, b| a.disc.total_cmp(&b.disc)).unwrap();
        let input = run.iter().max_by(|a, b| a.input.total_cmp(&b.input)).unwrap();
        eprintln!(
            "{name}: disc at most {:.1} rpm ({:.3} s), gearbox input {:.1} rpm ({:.3} s)",
            disc.disc / RPM,
            disc.t,
            input.input / RPM,
            input.t
        );
        assert!(disc.disc <= limit, "{name}: disc at {} rpm at {} s", disc.disc / RPM, disc.t);
        assert!(input.input <= limit, "{name}: gearbox input at {} rpm at {} s", input.input / RPM, input.t);
    }
}

#[test]
fn the_hill_hold_keeps_the_truck_from_rolling_back_on_a_12_percent_slope() {
    // Standing on 12 % (6.8°, 47.9 kN of grade force) the brakes hold at brake_level; from the
    // launch on they stay on until the clutch carries the load (the brake torques have risen
    // to 0), then release. From where it stands at the launch to the first upshift the truck
    // never is more than 5 mm behind.
    let slope = powertrain::math::atan(0.12);
    let p = ControlParams::default();
    let first_shift = |run: &[Step]| run.iter().position(|s| s.phase == Phase::ShiftOpen).unwrap();
    // The default 1.5 s launch: the driver lets the clutch in more slowly while the engine is
    // below launch_hold_speed (see below).
    let hill = run("vehicle6x6", slope, &[], Some(12.0));
    let launch = hill.iter().position(|s| s.phase == Phase::Launch).unwrap();
    let shift = first_shift(&hill);
    let x0 = hill[launch - 1].x;
    let back = hill[launch..shift].iter().map(|s| x0 - s.x).fold(f64::NEG_INFINITY, f64::max);
    let release = hill[launch..].iter().find(|s| s.brake == 0.0).unwrap();
    eprintln!(
        "12 %: standing at {:.1} mm from the start (the initial state settling on its tires), brakes released at \
         {:.3} s, roll-back from there at most {:.2} mm, {:.2} m travelled at the first upshift ({:.2} s)",
        1e3 * x0,
        release.t,
        1e3 * back.max(0.0),
        hill[shift].x - x0,
        hill[shift].t
    );
    assert!(hill[..launch].iter().all(|s| s.brake == p.brake_level), "held while standing");
    assert!(hill[launch..].iter().take_while(|s| s.t < release.t).all(|s| s.brake == p.brake_level));
    assert!(release.t < p.start_delay + 3.0, "released during the launch, at {} s", release.t);
    // The engine stays above its 300 rpm stall speed (engine.rs, StallParams) to the upshift.
    let lowest = hill[launch..shift].iter().map(|s| s.engine).fold(f64::INFINITY, f64::min);
    eprintln!("12 %: engine down to {:.0} rpm from the launch to the first upshift", lowest / RPM);
    assert!(lowest > 300.0 * RPM, "engine down to {} rpm", lowest / RPM);
    assert!(back <= 0.005, "rolled back {} mm", 1e3 * back);
    assert!(hill[shift].x - x0 > 1.0, "moves off: {} m", hill[shift].x - x0);
    // Without brakes it rolls back at once (a check that the slope acts as assumed).
    let free = run("vehicle6x6", slope, &[("control.brake_level", 0.0)], Some(2.0));
    let x_launch = free[free.iter().position(|s| s.phase == Phase::Launch).unwrap()].x;
    assert!(x_launch < -0.05, "without brakes the truck stands at {x_launch} m at the launch");
}

/// The launch on 12 % with the clutch let in on schedule or with the driver watching the engine
/// speed, up to the first upshift (8 s at most): the lowest engine speed, whether it stalled,
/// and the distance travelled.
fn launch_on_12_percent(watch: bool) -> (f64, bool, f64) {
    let path = path("vehicle6x6");
    let desc = description("vehicle6x6");
    let off = Params([("control.launch_hold_speed", 0.0)].into_iter().collect());
    let on = Params(BTreeMap::new());
    let mut a = Assembly::new(&desc, if watch { &on } else { &off }, path.parent().unwrap()).unwrap();
    a.external.slope = powertrain::math::atan(0.12);
    let names: Vec<String> = a.interface().outputs.iter().map(|o| o.name.clone()).collect();
    let col = |n: &str| names.iter().position(|x| x == n).unwrap();
    let (running, x) = (col("engine.running"), col("vehicle.position"));
    let mut out = vec![0.0; names.len()];
    let (mut stalled, mut lowest) = (false, f64::INFINITY);
    while a.time() < 8.0 {
        a.step().unwrap();
        a.outputs(&mut out);
        let phase = a.controller().unwrap().phase();
        if phase == Phase::ShiftOpen {
            break;
        }
        stalled |= out[running] == 0.0;
        if phase != Phase::Stand {
            lowest = lowest.min(a.engine_speed());
        }
    }
    (lowest, stalled, out[x])
}

#[test]
fn on_12_percent_the_clutch_let_in_on_schedule_stalls_the_engine_and_watching_it_does_not() {
    // The 1.5 s clutch ramp pulls the engine down faster than the loaded truck gathers speed on
    // the slope: it stalls (the stall model, engine.rs) and the truck stays. A driver lets the
    // clutch in more slowly below launch_hold_speed (600 rpm), holds it at launch_open_speed
    // (500 rpm) and opens it below: the engine stays above its 300 rpm stall speed and the
    // truck moves off to its first upshift.
    let (lowest, stalled, x) = launch_on_12_percent(false);
    eprintln!("on schedule: engine down to {:.0} rpm, stalled {stalled}, {x:.2} m", lowest / RPM);
    assert!(stalled, "the engine stalls on 12 % with the clutch let in on schedule");
    let (lowest, stalled, x) = launch_on_12_percent(true);
    eprintln!("watching the engine: down to {:.0} rpm, stalled {stalled}, {x:.2} m at the first upshift", lowest / RPM);
    assert!(!stalled);
    assert!(lowest > 300.0 * RPM && lowest < ControlParams::default().launch_hold_speed, "{} rpm", lowest / RPM);
    assert!(x > 1.0, "moved off {x} m");
}
