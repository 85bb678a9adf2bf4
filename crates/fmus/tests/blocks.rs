//! The block models through the `Model` interface the runtime drives: every block initializes
//! and steps with its default values, and a bad parameter is refused at initialization with a
//! message naming it, as the caller's bad argument (a failed step is the model's failure).

mod common;

use common::{model, NoLog};
use fmi2::{Model, ModelInfo, Value, Values};
use std::sync::Arc;

fn set(info: &ModelInfo, v: &mut Values, name: &str, x: Value) {
    *v.slot_mut(info.vr(name).unwrap()).unwrap() = x;
}

type Initialized = (Box<dyn Model>, Values, Arc<ModelInfo>);

/// Initializes `name` with `changes` applied; the initialization error, if any.
fn init(name: &str, changes: &[(&str, Value)]) -> Result<Initialized, String> {
    let (info, mut m, mut v) = model(name);
    for (n, x) in changes {
        set(&info, &mut v, n, x.clone());
    }
    m.enter_initialization(&mut v, &mut NoLog)?;
    m.exit_initialization(&mut v, &mut NoLog)?;
    Ok((m, v, info))
}

#[test]
fn every_block_initializes_and_steps_with_its_defaults() {
    // Every block with a standalone face: all block FMUs but the Shaft.
    let blocks: Vec<&str> = fmus::standalone_examples().into_iter().map(|(name, _)| name).collect();
    for name in
        ["Engine", "Dynamometer", "Gearbox7R", "Gearbox5R", "Gearbox1", "Tire", "LongitudinalDynamics", "Control"]
    {
        assert!(blocks.contains(&name), "{name} has no standalone face: {blocks:?}");
    }
    for name in blocks {
        let (mut m, mut v, info) = init(name, &[]).unwrap_or_else(|e| panic!("{name}: {e}"));
        for k in 0..20 {
            m.do_step(&mut v, k as f64 * 1e-2, 1e-2, &mut NoLog).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
        m.update_outputs(&mut v);
        for var in info.variables.iter().filter(|x| x.causality == fmi2::meta::Causality::Output) {
            if let Some(Value::Real(x)) = v.slot(var.value_reference) {
                assert!(x.is_finite(), "{name}.{} = {x}", var.name);
            }
        }
    }
}

fn refused(name: &str, changes: &[(&str, Value)], needle: &str) {
    match init(name, changes) {
        Ok(_) => panic!("{name}: {changes:?} was accepted"),
        Err(e) => assert!(e.contains(needle), "{name}: the error does not name {needle}: {e}"),
    }
}

#[test]
fn bad_parameters_are_refused_by_name() {
    refused("Tire", &[("tir_file", Value::String("other.tir".into()))], "'tir_file'");
    refused("Clutch", &[("r_i", Value::Real(0.3))], "'r_i'");
    refused("Clutch", &[("w_1_start", Value::Real(1e9))], "'w_1_start'");
    refused("LongitudinalDynamics", &[("axles", Value::Real(2.5))], "'axles'");
    refused("LongitudinalDynamics", &[("x_axle_3", Value::Real(1.0))], "'x_axle_3'");
    refused("Control", &[("n_gears", Value::Real(2.5))], "'n_gears'");
    refused("Engine", &[("idle_speed", Value::Real(300.0))], "idle_speed");
    refused("Gearbox7R", &[("ratio_3", Value::Real(0.0))], "'ratio_3'");
    refused("Differential", &[("split", Value::Real(1.0))], "'split'");
    refused("Brake", &[("J", Value::Real(0.0))], "'J'");
    refused("Dynamometer", &[("bandwidth", Value::Real(0.0))], "'bandwidth'");
}

#[test]
fn gearbox_gear_changes_take_effect_at_the_next_step() {
    let (mut m, mut v, info) = init("Gearbox5R", &[("T_in", Value::Real(50.0))]).unwrap();
    let get = |v: &Values, n: &str| v.slot(info.vr(n).unwrap()).cloned().unwrap();
    for k in 0..10 {
        m.do_step(&mut v, k as f64 * 1e-2, 1e-2, &mut NoLog).unwrap();
    }
    assert_eq!(get(&v, "gear_engaged"), Value::Integer(1));
    set(&info, &mut v, "gear", Value::Integer(2));
    m.update_outputs(&mut v);
    assert_eq!(get(&v, "gear_engaged"), Value::Integer(1), "the gear is engaged by the next step");
    m.do_step(&mut v, 0.1, 1e-2, &mut NoLog).unwrap();
    assert_eq!(get(&v, "gear_engaged"), Value::Integer(2));
    assert_eq!(get(&v, "ratio_engaged"), Value::Real(3.0));
    let (Value::Real(w_in), Value::Real(w_out)) = (get(&v, "w_in"), get(&v, "w_out")) else { panic!() };
    assert!((w_in / w_out - 3.0).abs() < 1e-6, "{w_in} / {w_out}");
}

#[test]
fn a_refused_parameter_is_a_bad_argument_and_a_failed_step_the_models_failure() {
    let fail = |name, changes: &[(&str, Value)], inputs: &[(&str, f64)]| {
        let step = || -> Result<(), fmi2::Error> {
            let (info, mut m, mut v) = model(name);
            for (n, x) in changes {
                set(&info, &mut v, n, x.clone());
            }
            m.enter_initialization(&mut v, &mut NoLog)?;
            m.exit_initialization(&mut v, &mut NoLog)?;
            for &(n, x) in inputs {
                set(&info, &mut v, n, Value::Real(x));
            }
            m.do_step(&mut v, 0.0, 1e-2, &mut NoLog)
        };
        step().expect_err(name)
    };
    for name in ["Engine", "PistonEngine"] {
        let e = fail(name, &[("w_start", Value::Real(1e9))], &[]);
        assert_eq!(e.kind, fmi2::ErrorKind::Argument, "{name}: {e}");
        assert!(e.message.starts_with("parameter 'w_start' = "), "{name}: {e}");
        let e = fail(name, &[], &[("T_out", f64::NAN)]);
        assert_eq!(e.kind, fmi2::ErrorKind::Model, "{name}: {e}");
    }
}
