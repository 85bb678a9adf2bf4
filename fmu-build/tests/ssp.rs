//! `fmu-build --ssp`: a description as a system of block FMUs (`fmu_build::ssp`): the plan
//! (components, parameter sets, connections and their signs), the SSD and SSV texts, the
//! archive's entries, the table of block types against the shipped FMUs, and the refusals with
//! file and line. (The schemas and the runs in libcosim are python-tests/test_ssp.py.)

use fmi2::meta::{Causality, VarKind};
use fmu_build::ssp::{self, Plan, Value, BLOCK_FMUS, SHAFT_ENDS};
use fmus::assembly::Source;
use powertrain::assembly::Description;
use std::path::PathBuf;
use std::sync::Arc;

fn models() -> Vec<Arc<fmi2::ModelInfo>> {
    fmus::shipped_models().unwrap()
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn plan_of(text: &str) -> Result<Plan, String> {
    plan_with(text).map(|(plan, _)| plan)
}

/// The plan of a description that names no files, and the interfaces of its sub-assemblies.
fn plan_with(text: &str) -> Result<(Plan, Vec<Arc<fmi2::ModelInfo>>), String> {
    let desc = Description::parse(text, "test.toml")?;
    Ok(ssp::plan(&Source { desc, files: vec![] }, &models())?)
}

/// The shipped 6x6 truck's description with `extra` in its `[ssp]` section.
fn with_ssp(extra: &str) -> String {
    let text = std::fs::read_to_string(repo().join("vehicles/vehicle6x6.toml")).unwrap();
    assert!(text.contains("\n[ssp]\n"));
    text.replacen("\n[ssp]\n", &format!("\n[ssp]\n{extra}"), 1)
}

/// The shipped 6x6 truck with `extra` in its `[ssp]` section, its plan and its sub-assemblies' interfaces.
fn truck_plan(extra: &str) -> Result<(Plan, Vec<Arc<fmi2::ModelInfo>>), String> {
    let mut src = Source::load(&repo().join("vehicles/vehicle6x6.toml"))?;
    src.desc = Description::parse(&with_ssp(extra), "vehicle6x6.toml")?;
    Ok(ssp::plan(&src, &models())?)
}

/// The value the parameter set of component `comp` binds to `var`, if any.
fn bound(plan: &Plan, comp: &str, var: &str) -> Option<Value> {
    let c = plan.components.iter().find(|c| c.name == comp).unwrap_or_else(|| panic!("no component {comp}"));
    c.values.iter().find(|(n, _)| n == var).map(|(_, v)| v.clone())
}

fn oscillator() -> String {
    std::fs::read_to_string(repo().join("examples/oscillator.toml")).unwrap()
}

#[test]
fn the_oscillator_is_two_inertias_and_a_shaft_with_their_parameter_sets() {
    let plan = plan_of(&oscillator()).unwrap();
    assert_eq!((plan.name.as_str(), plan.start_time, plan.stop_time, plan.step), ("oscillator", 0.0, 10.0, 1e-3));
    let names: Vec<(&str, &str)> = plan.components.iter().map(|c| (c.name.as_str(), c.model.as_str())).collect();
    assert_eq!(names, [("j1", "Inertia"), ("j2", "Inertia"), ("shaft", "Shaft")]);
    assert_eq!(plan.models(), ["Inertia", "Shaft"]);
    let value = |c: &str, v: &str| bound(&plan, c, v);
    let real = |x: f64, u: &str| Some(Value::Real { value: x, unit: Some(u.to_string()) });
    assert_eq!(value("j1", "w_start"), real(10.0, "rad/s"));
    assert_eq!(value("j1", "J"), real(1.0, "kg.m2"));
    assert_eq!(value("j2", "w_start"), real(0.0, "rad/s"));
    assert_eq!(value("shaft", "k"), real(0.0, "N.m.s/rad"));
    assert_eq!(value("shaft", "c"), real(1e4, "N.m/rad"));
    assert_eq!(value("shaft", "h_start"), real(1e-3, "s"), "the first step is the SSP's step");
    // j1.a meets shaft.a: the shaft loads its end a, and T_1 drives, so the torque goes in by −1;
    // shaft.b drives j2.a through T_1 (+1).
    let link = |from: (&str, &str), to: (&str, &str)| {
        plan.links
            .iter()
            .find(|l| (l.from.0.as_str(), l.from.1.as_str()) == from && (l.to.0.as_str(), l.to.1.as_str()) == to)
            .map(|l| l.factor)
    };
    assert_eq!(link(("shaft", "T"), ("j1", "T_1")), Some(-1.0));
    assert_eq!(link(("shaft", "T"), ("j2", "T_1")), Some(1.0));
    assert_eq!(link(("j1", "w"), ("shaft", "w_1")), Some(1.0));
    assert_eq!(link(("j1", "phi"), ("shaft", "phi_1")), Some(1.0));
    assert_eq!(link(("j2", "w"), ("shaft", "w_2")), Some(1.0));
    assert_eq!(link(("j2", "phi"), ("shaft", "phi_2")), Some(1.0));
    assert_eq!(plan.links.len(), 6);
    assert!(ssp::check(&plan, &models()).is_empty(), "{:?}", ssp::check(&plan, &models()));
}

#[test]
fn a_load_flange_takes_the_shaft_torque_with_the_sign_of_its_end() {
    // shaft.a on inertia.b (a load input, T_2): +1; shaft.b on inertia.b: −1.
    let text = "name = \"t\"\nconnect = [[\"j1.a\", \"s1.b\"], [\"j1.b\", \"s2.a\"], [\"s2.b\", \"j2.a\"], [\"s1.a\", \"j0.a\"]]\n\
                [blocks.j0]\ntype = \"inertia\"\n[blocks.j1]\ntype = \"inertia\"\n[blocks.j2]\ntype = \"inertia\"\n\
                [blocks.s1]\ntype = \"shaft\"\n[blocks.s2]\ntype = \"shaft\"\n[experiment]\nstep_size = 0.001\n";
    let plan = plan_of(text).unwrap();
    let factor = |to: (&str, &str)| plan.links.iter().find(|l| l.to.0 == to.0 && l.to.1 == to.1).unwrap().factor;
    assert_eq!(factor(("j1", "T_1")), 1.0, "s1.b drives j1.a");
    assert_eq!(factor(("j1", "T_2")), 1.0, "s2.a is loaded by j1.b");
    assert_eq!(factor(("j0", "T_1")), -1.0, "s1.a loads j0.a, whose T_1 drives");
    assert_eq!(factor(("j2", "T_1")), 1.0);
    assert!(ssp::check(&plan, &models()).is_empty());
}

#[test]
fn the_ssd_and_ssv_texts_name_every_component_connector_unit_and_value() {
    let plan = plan_of(&oscillator()).unwrap();
    let models = models();
    let ssd = ssp::ssd(&plan, &models, 0).unwrap();
    for needed in [
        "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"",
        "version=\"1.0\" name=\"oscillator\"",
        "generationDateAndTime=\"1970-01-01T00:00:00Z\"",
        "<ssd:Component name=\"j1\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/Inertia.fmu\"",
        "<ssd:Connector name=\"T_1\" kind=\"input\"><ssc:Real unit=\"N.m\"/></ssd:Connector>",
        "<ssd:Connector name=\"T\" kind=\"output\"><ssc:Real unit=\"N.m\"/></ssd:Connector>",
        "<ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" source=\"resources/shaft.ssv\"/>",
        "<ssd:Connection startElement=\"shaft\" startConnector=\"T\" endElement=\"j1\" endConnector=\"T_1\">\n        <ssc:LinearTransformation factor=\"-1\"/>",
        "<ssc:Unit name=\"N.m\">\n      <ssc:BaseUnit kg=\"1\" m=\"2\" s=\"-2\"/>",
        "<ssd:DefaultExperiment startTime=\"0\" stopTime=\"10\">",
        "<osp:FixedStepAlgorithm baseStepSize=\"0.001\" numWorkerThreads=\"0\"/>",
    ] {
        assert!(ssd.contains(needed), "the SSD lacks {needed}:\n{ssd}");
    }
    assert_eq!(ssd.matches("<ssd:Connection ").count(), 6);
    assert_eq!(ssd.matches("<ssd:Component ").count(), 3);
    let shaft = plan.components.iter().find(|c| c.name == "shaft").unwrap();
    let ssv = ssp::ssv(shaft, &models);
    assert!(ssv.contains("<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\""));
    assert!(
        ssv.contains("<ssv:Parameter name=\"c\"><ssv:Real value=\"10000\" unit=\"N.m/rad\"/></ssv:Parameter>"),
        "{ssv}"
    );
    assert!(
        ssv.contains("<ssc:Unit name=\"N.m.s/rad\">\n      <ssc:BaseUnit kg=\"1\" m=\"2\" s=\"-1\" rad=\"-1\"/>"),
        "{ssv}"
    );
    // Well-formed: every element closed in order.
    for text in [&ssd, &ssv] {
        let mut open: Vec<String> = Vec::new();
        for tag in text.split('<').skip(1) {
            let tag = tag.split('>').next().unwrap();
            if tag.starts_with('?') || tag.ends_with('/') {
                continue;
            }
            if let Some(name) = tag.strip_prefix('/') {
                assert_eq!(open.pop().as_deref(), Some(name), "closing {name}");
            } else {
                open.push(tag.split_whitespace().next().unwrap().to_string());
            }
        }
        assert!(open.is_empty(), "unclosed {open:?}");
    }
    // Names with XML's special characters are escaped.
    let mut odd = plan.clone();
    odd.description = "a <b> & \"c\"\nd".to_string();
    assert!(ssp::ssd(&odd, &models, 0).unwrap().contains("description=\"a &lt;b&gt; &amp; &quot;c&quot;&#10;d\""));
}

#[test]
fn the_archive_holds_the_ssd_each_fmu_once_and_each_parameter_set() {
    let plan = plan_of(&oscillator()).unwrap();
    let fmus = vec![("Inertia".to_string(), b"inertia-fmu".to_vec()), ("Shaft".to_string(), b"shaft-fmu".to_vec())];
    let entries = ssp::entries(&plan, &models(), &fmus, 0).unwrap();
    let paths: Vec<&str> = entries.iter().map(|e| e.path.as_str()).collect();
    assert_eq!(
        paths,
        [
            "SystemStructure.ssd",
            "resources/Inertia.fmu",
            "resources/Shaft.fmu",
            "resources/j1.ssv",
            "resources/j2.ssv",
            "resources/shaft.ssv"
        ]
    );
    assert_eq!(entries[2].contents, b"shaft-fmu");
    let e = ssp::entries(&plan, &models(), &fmus[..1], 0).unwrap_err();
    assert!(e.contains("no FMU of model 'Shaft'"), "{e}");
}

#[test]
fn every_block_type_maps_onto_variables_its_fmu_has() {
    let models = models();
    let info = |m: &str| models.iter().find(|i| i.model_name == m).unwrap_or_else(|| panic!("no model {m}"));
    let var = |m: &str, v: &str| {
        info(m).variables.iter().find(|x| x.name == v).unwrap_or_else(|| panic!("{m} has no {v}")).clone()
    };
    let unit = |v: &fmi2::meta::ScalarVariable| match &v.kind {
        VarKind::Real { unit, .. } => unit.clone(),
        _ => None,
    };
    for b in BLOCK_FMUS {
        let kind = powertrain::assembly::kinds::kind(b.kind).unwrap_or_else(|| panic!("no block type {}", b.kind));
        for p in kind.params.iter().filter(|p| !b.assembly_only.contains(&p.name)) {
            let v = var(b.model, p.name);
            assert_eq!(v.causality, Causality::Parameter, "{}.{}", b.model, p.name);
            if p.integer {
                assert!(matches!(v.kind, VarKind::Integer { .. }), "{}.{} is a count", b.model, p.name);
            } else {
                assert_eq!(unit(&v).as_deref(), Some(p.unit), "{}.{}", b.model, p.name);
            }
        }
        for s in kind.signals {
            let (_, input) =
                b.signals.iter().find(|(n, _)| *n == s.name).unwrap_or_else(|| panic!("{}: signal {}", b.kind, s.name));
            if let Some(input) = input {
                assert_eq!(var(b.model, input).causality, Causality::Input, "{}.{input}", b.model);
            }
        }
        let masses =
            kind.ports.iter().filter(|p| matches!(p.kind, powertrain::assembly::kinds::PortKind::Mass(_))).count();
        assert_eq!(b.flanges.len(), masses, "{}: a flange per mass port", b.kind);
        for f in b.flanges {
            assert!(kind.ports.iter().any(|p| p.name == f.port), "{}: port {}", b.kind, f.port);
            let (t, w, phi) = (var(b.model, f.torque), var(b.model, f.speed), var(b.model, f.angle));
            assert_eq!((t.causality, unit(&t).as_deref()), (Causality::Input, Some("N.m")), "{}.{}", b.model, f.torque);
            assert_eq!(
                (w.causality, unit(&w).as_deref()),
                (Causality::Output, Some("rad/s")),
                "{}.{}",
                b.model,
                f.speed
            );
            assert_eq!(
                (phi.causality, unit(&phi).as_deref()),
                (Causality::Output, Some("rad")),
                "{}.{}",
                b.model,
                f.angle
            );
        }
    }
    for (_, angle, speed, _) in SHAFT_ENDS {
        assert_eq!(var("Shaft", angle).causality, Causality::Input);
        assert_eq!(var("Shaft", speed).causality, Causality::Input);
    }
    assert_eq!(var("Shaft", "T").causality, Causality::Output);
    assert_eq!(var("Shaft", "T").depends_on, Some(vec![]), "no direct feedthrough: Jacobi order is enough");
}

#[test]
fn the_step_limit_is_the_stability_condition_of_the_coupling() {
    // h·k/J + 2.15·h²·c/J = 1 at the limit; undamped h²·c/J = 0.638.
    for (c, k, j) in [(1e4, 10.0, 0.5), (2e4, 20.0, 1.0 / 30.0), (6e4, 50.0, 0.05)] {
        let h = ssp::shaft_step_limit(c, k, j);
        assert!((h * k / j + 2.15 * h * h * c / j - 1.0).abs() < 1e-12, "{c} {k} {j}: {h}");
    }
    assert!((ssp::shaft_step_limit(1e4, 0.0, 0.5) - (0.638f64 * 0.5 / 1e4).sqrt()).abs() < 1e-15);
    assert_eq!(ssp::shaft_step_limit(0.0, 0.0, 1.0), f64::INFINITY);
}

#[test]
fn descriptions_the_export_cannot_take_are_refused_with_file_and_line() {
    let osc = oscillator();
    let cases: Vec<(String, &str, &str)> = vec![
        (
            osc.clone() + "\n[ssp]\nstep_size = 0.01\n",
            "test.toml:16: block 'j1': the co-simulation step of 0.01 s is too long for the shafts that meet its \
             inertia of 1 kg.m2 (shaft)",
            "(Σc·r = 20000 1/s², Σk·r = 0 1/s), i.e. a step below 0.005648 s",
        ),
        (osc.clone() + "\n[ssp]\nstep_size = -1.0\n", "test.toml:28: [ssp] step_size = -1 s must be positive", ""),
        (
            osc.replace(
                "[\"shaft.b\", \"j2.a\"],",
                "[\"shaft.b\", \"j2.a\"],\n  [\"j1.a\", \"s2.a\"],\n  [\"s2.b\", \"j2.b\"],",
            ) + "\n[blocks.s2]\ntype = \"shaft\"\n",
            "test.toml:10: flange j1.a is connected a second time (first on line 8)",
            "join the shafts through an inertia",
        ),
    ];
    for (text, first, second) in cases {
        let e = plan_of(&text).unwrap_err();
        assert!(e.contains(first) && e.contains(second), "expected «{first}» … «{second}», got: {e}");
    }
}

#[test]
fn a_constant_signal_is_the_start_value_of_the_fmu_input_and_an_integer_stays_one() {
    let text = "name = \"g\"\nconnect = [[\"j.a\", \"s.a\"], [\"s.b\", \"box.in\"], [\"box.out\", \"s2.a\"], [\"s2.b\", \"c.in\"], [\"c.out\", \"s3.a\"], [\"s3.b\", \"k.a\"]]\n\
                [experiment]\nstep_size = 0.0002\n\
                [blocks.j]\ntype = \"inertia\"\n[blocks.s]\ntype = \"shaft\"\n[blocks.s2]\ntype = \"shaft\"\n[blocks.s3]\ntype = \"shaft\"\n\
                [blocks.box]\ntype = \"gearbox_7r\"\ngear = 3\n[blocks.c]\ntype = \"clutch\"\nengagement = 0.5\n[blocks.k]\ntype = \"inertia\"\n";
    let plan = plan_of(text).unwrap();
    let values = |c: &str| plan.components.iter().find(|x| x.name == c).unwrap().values.clone();
    assert!(values("box").contains(&("gear".to_string(), Value::Integer(3))), "{:?}", values("box"));
    assert!(values("box").contains(&("range".to_string(), Value::Integer(0))));
    assert!(values("c").contains(&("engagement".to_string(), Value::Real { value: 0.5, unit: Some("1".to_string()) })));
    assert!(ssp::check(&plan, &models()).is_empty(), "{:?}", ssp::check(&plan, &models()));
}

/// `--ssp --ecu`: the truck's own FMU with external control and the Control FMU with the
/// description's control parameters, joined by the nine signals the built-in control measures
/// and commands, each an output of one and an input of the other with the same unit.
#[test]
fn the_ecu_loop_joins_the_vehicle_and_the_control_fmu_by_what_the_control_measures_and_commands() {
    let file = repo().join("vehicles/vehicle6x6.toml");
    let desc = Description::parse(&std::fs::read_to_string(&file).unwrap(), "vehicle6x6.toml").unwrap();
    let vehicle = fmus::described_model(&file).unwrap();
    let mut all = models();
    let plan = fmu_build::ecu::plan(&desc, &vehicle, &all).unwrap();
    assert_eq!((plan.name.as_str(), plan.step, plan.stop_time), ("vehicle6x6_ecu", 1e-3, 100.0));
    assert_eq!(plan.models(), ["vehicle6x6", "Control"]);
    assert_eq!(plan.components[0].values, [("external_control".to_string(), Value::Boolean(true))]);
    assert!(plan.components[1].values.contains(&("n_gears".to_string(), Value::Integer(7))));
    all.retain(|m| m.model_name != "vehicle6x6");
    all.push(Arc::new(vehicle));
    assert_eq!(ssp::check(&plan, &all), Vec::<String>::new());
    let unit = |comp: &str, var: &str| {
        let model = &plan.components.iter().find(|c| c.name == comp).unwrap().model;
        let info = all.iter().find(|m| &m.model_name == model).unwrap();
        match &info.variables.iter().find(|v| v.name == var).unwrap().kind {
            VarKind::Real { unit, .. } => unit.clone(),
            _ => None,
        }
    };
    assert_eq!(plan.links.len(), 9);
    for l in &plan.links {
        assert_eq!(l.factor, 1.0);
        assert_eq!(unit(&l.from.0, &l.from.1), unit(&l.to.0, &l.to.1), "{l:?}");
    }
    let ssv = ssp::ssv(&plan.components[0], &all);
    assert!(ssv.contains("<ssv:Parameter name=\"external_control\"><ssv:Boolean value=\"true\"/></ssv:Parameter>"));
    // Without a control block there is nothing to put in the loop.
    let text =
        std::fs::read_to_string(&file).unwrap().replace("[blocks.control]\ntype = \"control\"\nn_gears = 7\n", "");
    let no_control = Description::parse(&text, "vehicle6x6.toml").unwrap();
    let err = fmu_build::ecu::plan(&no_control, &all[0], &all).unwrap_err().to_string();
    assert!(err.contains("needs a block of type 'control'"), "{err}");
}

/// The 6x6 truck: the engine and the clutch (joined flange to flange) and the vehicle body
/// with its six wheels are sub-assemblies, every other block its block FMU, the control block
/// the Control FMU, which drives the commands of every component and measures what the
/// built-in control measures.
#[test]
fn the_truck_is_block_fmus_two_sub_assemblies_and_the_control_fmu() {
    let (plan, assemblies) = truck_plan("").unwrap();
    assert_eq!(plan.step, 0.00025);
    let of = |model: &str| plan.components.iter().filter(|c| c.model == model).count();
    assert_eq!((of("Shaft"), of("Differential"), of("Gearbox7R"), of("Control")), (12, 5, 1, 1));
    assert_eq!(plan.components.len(), 21);
    let names: Vec<&str> = assemblies.iter().map(|m| m.model_name.as_str()).collect();
    assert_eq!(names, ["vehicle6x6_clutch_engine", "vehicle6x6_vehicle"]);
    let mut all = models();
    all.extend(assemblies.iter().cloned());
    assert_eq!(ssp::check(&plan, &all), Vec::<String>::new());
    let from = |comp: &str, var: &str| -> Vec<(String, String, f64)> {
        plan.links
            .iter()
            .filter(|l| l.from.0 == comp && l.from.1 == var)
            .map(|l| (l.to.0.clone(), l.to.1.clone(), l.factor))
            .collect()
    };
    let to = |comp: &str, var: &str| -> Vec<(String, String)> {
        plan.links.iter().filter(|l| l.to.0 == comp && l.to.1 == var).map(|l| l.from.clone()).collect()
    };
    let pair = |a: &str, b: &str| (a.to_string(), b.to_string());
    // The commands.
    assert_eq!(from("control", "throttle"), [("clutch_engine".into(), "engine.throttle".into(), 1.0)]);
    assert_eq!(from("control", "clutch"), [("clutch_engine".into(), "clutch.engagement".into(), 1.0)]);
    assert_eq!(from("control", "gear"), [("gearbox".into(), "gear".into(), 1.0)]);
    let brakes = from("control", "brake");
    assert_eq!(brakes.len(), 6, "{brakes:?}");
    assert!(brakes.iter().all(|(c, v, _)| c == "vehicle" && v.starts_with("wheel_") && v.ends_with(".brake")));
    // The measurements.
    assert_eq!(to("control", "w_engine"), [pair("clutch_engine", "engine.speed")]);
    assert_eq!(to("control", "clutch_slip"), [pair("clutch_engine", "clutch.slip")]);
    assert_eq!(to("control", "clutch_torque"), [pair("clutch_engine", "clutch.torque")]);
    assert_eq!(to("control", "v_vehicle"), [pair("vehicle", "vehicle.speed")]);
    assert_eq!(to("control", "brake_torque"), [pair("vehicle", "vehicle.brake_torque")]);
    // A cut: the input shaft's end a meets the clutch's output flange in the sub-assembly,
    // which takes the shaft's torque on an external torque block of that end (the shaft
    // loads its end a: factor −1) and gives the flange's motion back; a half-shaft loads the
    // side gear at its end a (the load input T_r: +1) and drives its wheel (+1).
    assert_eq!(
        from("input_shaft", "T"),
        [("clutch_engine".into(), "input_shaft_a.torque".into(), -1.0), ("gearbox".into(), "T_in".into(), 1.0)]
    );
    assert_eq!(to("input_shaft", "w_1"), [pair("clutch_engine", "input_shaft_a.w")]);
    assert_eq!(to("input_shaft", "phi_1"), [pair("clutch_engine", "input_shaft_a.phi")]);
    assert_eq!(
        from("halfshaft_2r", "T"),
        [("diff_middle".into(), "T_r".into(), 1.0), ("vehicle".into(), "halfshaft_2r_b.torque".into(), 1.0)]
    );
    // Every shaft end is connected once, every input of the system has one source.
    let mut inputs: Vec<_> = plan.links.iter().map(|l| l.to.clone()).collect();
    inputs.sort();
    let n = inputs.len();
    inputs.dedup();
    assert_eq!(inputs.len(), n, "an input with two sources");
    assert_eq!(plan.links.len(), 12 * 6 + 3 + 6 + 5, "3 links per shaft end, 9 commands, 5 measurements");
}

/// A sub-assembly's description: its blocks as given, the connections among them, an external
/// torque where each shaft outside meets it, its control-driven signals as inputs and its
/// solver no coarser than the SSP's step.
#[test]
fn a_sub_assembly_is_described_by_its_blocks_its_cuts_and_its_command_inputs() {
    let src = Source::load(&repo().join("vehicles/vehicle6x6.toml")).unwrap();
    let groups = fmu_build::partition::groups(&src.desc, |k| BLOCK_FMUS.iter().any(|b| b.kind == k)).unwrap();
    let g = groups.iter().find(|g| g.name == "clutch_engine").unwrap();
    assert_eq!((g.blocks.clone(), g.assembly), (vec!["clutch".to_string(), "engine".to_string()], true));
    let text = fmu_build::partition::description(&src.desc, g, 0.00025).unwrap();
    let t: toml::Table = toml::from_str(&text).unwrap();
    assert_eq!(t["name"].as_str(), Some("vehicle6x6_clutch_engine"));
    assert_eq!(t["solver"]["internal_step"].as_float(), Some(0.00025), "the truck's 4 ms step is cut to the SSP's");
    assert_eq!(t["solver"]["order"].as_integer(), Some(2));
    let connect: Vec<Vec<&str>> = t["connect"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_array().unwrap().iter().map(|p| p.as_str().unwrap()).collect())
        .collect();
    assert_eq!(connect, [vec!["engine.flange", "clutch.in"], vec!["input_shaft_a.flange", "clutch.out"]]);
    let blocks = t["blocks"].as_table().unwrap();
    assert_eq!(blocks["engine"]["J"].as_float(), Some(3.5));
    assert_eq!(blocks["engine"]["throttle"].as_str(), Some("input"));
    assert_eq!(blocks["engine"]["start"].as_float(), Some(0.0), "the control block does not start the engine");
    assert_eq!(blocks["clutch"]["engagement"].as_str(), Some("input"));
    assert_eq!(blocks["clutch"]["F_max"].as_float(), Some(30000.0));
    assert_eq!(blocks["input_shaft_a"]["type"].as_str(), Some("torque"));
    assert_eq!(blocks["input_shaft_a"]["torque"].as_str(), Some("input"));
    assert!(!blocks.contains_key("control") && !t.contains_key("ssp"));
    // It is a description the assembly builds.
    let sub = Description::parse(&text, "sub.toml").unwrap();
    let itf = powertrain::assembly::Interface::of(&sub).unwrap();
    let inputs: Vec<&str> = itf.inputs.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(inputs, ["clutch.engagement", "engine.throttle", "input_shaft_a.torque"]);
    // The body with its wheels: six cuts, the slope an input of its own.
    let g = groups.iter().find(|g| g.name == "vehicle").unwrap();
    assert_eq!(g.blocks.len(), 7);
    let cuts = fmu_build::partition::cuts(&src.desc, g);
    assert_eq!(cuts.len(), 6);
    assert!(cuts.iter().all(|c| c.end == "b" && c.name == format!("{}_b", c.shaft) && c.flange.ends_with(".hub")));
    let sub =
        Description::parse(&fmu_build::partition::description(&src.desc, g, 0.00025).unwrap(), "sub.toml").unwrap();
    let itf = powertrain::assembly::Interface::of(&sub).unwrap();
    assert!(itf.inputs.iter().any(|i| i.name == "vehicle.slope"));
    assert_eq!(itf.inputs.iter().filter(|i| i.name.ends_with(".brake")).count(), 6);
}

/// `[ssp] partitions`: the three sub-assemblies (engine, clutch and gearbox | axles |
/// body), cut through the propshaft and the six half-shafts; and the partitions refused.
#[test]
fn partitions_group_blocks_into_sub_assemblies_cut_only_through_shafts() {
    let parts = "partitions = { powertrain = [\"engine\", \"clutch\", \"input_shaft\", \"gearbox\"], axles = [\"transfer\", \
                 \"propshaft_front\", \"propshaft_rear\", \"bogie\", \"propshaft_middle\", \"propshaft_back\", \"diff_front\", \
                 \"diff_middle\", \"diff_rear\"], body = [\"vehicle\"] }\n";
    let (plan, assemblies) = truck_plan(parts).unwrap();
    let names: Vec<&str> = plan.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(plan.components.len(), 11, "{names:?}");
    for n in ["powertrain", "axles", "body", "propshaft", "halfshaft_1l", "control"] {
        assert!(names.contains(&n), "{n} in {names:?}");
    }
    assert_eq!(assemblies.len(), 3);
    let mut all = models();
    all.extend(assemblies.iter().cloned());
    assert_eq!(ssp::check(&plan, &all), Vec::<String>::new());
    // The gearbox's gear input beside its output `gear` (the gear engaged), an Integer.
    let link = plan.links.iter().find(|l| l.from == ("control".to_string(), "gear".to_string())).unwrap();
    assert_eq!(link.to, ("powertrain".to_string(), "gearbox.gear_command".to_string()));
    let powertrain = all.iter().find(|m| m.model_name == "vehicle6x6_powertrain").unwrap();
    let gear = powertrain.variables.iter().find(|v| v.name == "gearbox.gear_command").unwrap();
    assert!(matches!(gear.kind, VarKind::Integer { .. }) && gear.causality == Causality::Input);
    // The body takes its wheels with it.
    assert_eq!(plan.components.iter().filter(|c| c.name.starts_with("wheel")).count(), 0);
    // Partitions that solve shafts next to their cuts are outside the coupling's analysis.
    assert_eq!(plan.warnings.len(), 2, "{:?}", plan.warnings);
    assert!(plan.warnings[0].starts_with("sub-assembly 'axles' holds shafts (propshaft_back,"), "{:?}", plan.warnings);
    assert!(plan.warnings[1].starts_with("sub-assembly 'powertrain' holds shafts (input_shaft)"));
    assert!(truck_plan("").unwrap().0.warnings.is_empty());
    // The shafts cut next to them damp the coupling's own modes: k_hf = c·h/2.
    let k_hf = |plan: &Plan, comp: &str| bound(plan, comp, "k_hf");
    let damping = |x: f64| Some(Value::Real { value: x, unit: Some("N.m.s/rad".to_string()) });
    assert_eq!(k_hf(&plan, "halfshaft_1l"), damping(0.5 * 60000.0 * 0.00025));
    assert_eq!(k_hf(&plan, "propshaft"), damping(0.5 * 20000.0 * 0.00025));
    let (per_block, _) = truck_plan("").unwrap();
    assert!(per_block.components.iter().all(|c| k_hf(&per_block, &c.name).is_none()), "none between block FMUs");

    let line = |needle: &str, extra: &str| with_ssp(extra).lines().position(|l| l.contains(needle)).unwrap() + 1;
    for (extra, needle, expected) in [
        ("partitions = { a = [\"engine\", \"nothing\"] }\n", "partitions", "partition 'a': no block 'nothing'"),
        (
            "partitions = { a = [\"engine\"], b = [\"clutch\"] }\n",
            "partitions",
            "partition 'b': block 'clutch' is joined without a shaft to block 'engine' of partition 'a'",
        ),
        (
            "partitions = { a = [\"engine\"], b = [\"engine\"] }\n",
            "partitions",
            "block 'engine' is already in partition 'a'",
        ),
        ("partitions = { a = [\"control\"] }\n", "partitions", "the control block 'control' is the SSP's Control FMU"),
        ("partitions = { a = [] }\n", "partitions", "partition 'a' has no blocks"),
        (
            "partitions = { a = [\"engine\", \"input_shaft\"] }\n",
            "[\"input_shaft.b\", \"gearbox.in\"]",
            "partition 'a' holds shaft 'input_shaft' but not block 'gearbox' at its end",
        ),
    ] {
        let e = truck_plan(extra).unwrap_err();
        let at = format!("vehicle6x6.toml:{}:", line(needle, extra));
        assert!(e.starts_with(&at) && e.contains(expected), "expected «{at} … {expected}», got: {e}");
    }
}

/// Flanges joined directly and an external torque on a flange are one rigid body of the
/// assembly: together a sub-assembly, named by its blocks.
#[test]
fn blocks_joined_without_a_shaft_are_one_sub_assembly() {
    let osc = oscillator();
    let text = osc.replace(
        "[\"shaft.b\", \"j2.a\"],",
        "[\"shaft.b\", \"j2.a\"],\n  [\"j2.b\", \"j3.a\"],\n  [\"push.flange\", \"j3.b\"],",
    ) + "\n[blocks.j3]\ntype = \"inertia\"\nJ = 2.0\n\n[blocks.push]\ntype = \"torque\"\ntorque = 1.5\n";
    let (plan, assemblies) = plan_with(&text).unwrap();
    let names: Vec<(&str, &str)> = plan.components.iter().map(|c| (c.name.as_str(), c.model.as_str())).collect();
    assert_eq!(names, [("j1", "Inertia"), ("j2_j3_push", "oscillator_j2_j3_push"), ("shaft", "Shaft")]);
    let info = &assemblies[0];
    let start = |name: &str| match &info.variables.iter().find(|v| v.name == name).unwrap().kind {
        VarKind::Real { start, .. } => *start,
        _ => None,
    };
    assert_eq!(start("j3.J"), Some(2.0));
    let values = &plan.components[1].values;
    assert!(values.contains(&("j3.J".to_string(), Value::Real { value: 2.0, unit: Some("kg.m2".to_string()) })));
    let link =
        plan.links.iter().find(|l| l.from == ("shaft".to_string(), "T".to_string()) && l.to.0 == "j2_j3_push").unwrap();
    assert_eq!((link.to.1.as_str(), link.factor), ("shaft_b.torque", 1.0));
}
