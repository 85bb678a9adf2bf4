//! Assemblies (vehicle presets and user descriptions) as FMUs.
//!
//! The interface comes from the description alone (`powertrain::assembly::Interface`): every
//! block parameter as `block.param`, the solver settings, the vehicle command inputs when a
//! control block is present (used when `external_control` is true), the description's own
//! inputs and every output. The FMU carries its description as `resources/model.toml` with the
//! files it names (tire files). Presets are also compiled into the library, so they run even
//! when an importer passes no resource location.

use crate::iface;
use fmi2::model::{GuidCell, Shared};
use fmi2::{Log, Model, ModelInfo, ModelType, Values};
use powertrain::assembly::desc::read_text;
use powertrain::assembly::{Assembly, Description, Interface, Overrides, ValueType};
use powertrain::solver::state::{decode, encode};
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

/// The resource that holds the description inside an FMU.
pub const DESCRIPTION_RESOURCE: &str = "model.toml";

/// Vehicle command inputs of a description with a control block.
const COMMANDS: &[(&str, &str, &str, f64)] = &[
    ("throttle", "1", "Throttle 0..1 (used when external_control)", 0.0),
    ("start", "1", "Starter: 1 cranks a stopped engine, 0 releases it (used when external_control)", 0.0),
    ("clutch", "1", "Clutch engagement 0 (open)..1 (closed) (used when external_control)", 0.0),
    ("brake", "1", "Brake demand 0..1 of every wheel (used when external_control)", 0.0),
    ("diff_lock", "1", "Lock of every differential 0..1 (used when external_control)", 0.0),
];

/// The value reference of a command input the model does not have (`range` on a box without
/// one).
const NO_INPUT: u32 = u32::MAX;

/// A description with the files it names.
#[derive(Clone, Debug)]
pub struct Source {
    pub desc: Description,
    /// (file name, text) for every file the description names.
    pub files: Vec<(String, String)>,
}

impl Source {
    fn read(&self, name: &str) -> Result<String, String> {
        self.files
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, t)| t.clone())
            .ok_or_else(|| format!("file '{name}' is not among the description's files"))
    }

    /// Reads `file` and the files it names from its folder. A file that cannot be read, is
    /// larger than 1 MB or is not text is refused with its name; a named file's error also
    /// gives the line of the parameter that names it.
    pub fn load(file: &Path) -> Result<Source, String> {
        let text = read_text(file, "description")?;
        let name = file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let desc = Description::parse(&text, &name)?;
        let dir = file.parent().unwrap_or(Path::new("."));
        let itf = Interface::of(&desc)?;
        let mut files = Vec::new();
        for s in &itf.strings {
            if files.iter().any(|(n, _): &(String, String)| n == &s.value) {
                continue;
            }
            let path = dir.join(&s.value);
            let t = read_text(&path, "file").map_err(|e| {
                let (block, param) = s.name.split_once('.').unwrap_or(("", &s.name));
                let message = format!("block '{block}': parameter '{param}' names {e}");
                match desc.param_span(&s.name) {
                    Some(span) => desc.error_at(span, &message),
                    None => powertrain::Error::in_file(&desc.file, message),
                }
            })?;
            files.push((s.value.clone(), t));
        }
        Ok(Source { desc, files })
    }
}

/// The FMU interface of a description. Checks that the assembly builds (so a bad description
/// fails at packaging, not in the importer).
pub fn info(src: &Source) -> Result<ModelInfo, String> {
    interface(src, None)
}

/// What the model does not do, for every described model's page.
const LIMITS: &str = "<h3>Modelling limits</h3>\n<ul>\n\
<li>Longitudinal dynamics only: no lateral, yaw or pitch motion; axle loads from the moment balance \
with the acceleration of the previous internal step.</li>\n\
<li>Tires: PAC2002 pure longitudinal Magic Formula with transient slip; no camber, pressure or \
combined slip.</li>\n\
<li>Engine: a mean-value torque map with idle and maximum-speed governors; it stalls below its stall \
speed once it has run above it, and at once when turned backwards; a stopped engine is held and braked \
by its drag and needs the starter (<code>start</code>) to run again.</li>\n\
<li>The built-in control block drives the specified scenario with timed clutch ramps; on steep \
slopes its flat-road launch (<code>control.launch_time</code>) can stall the engine, as it would a \
real truck's: lengthen the launch, or drive the vehicle from outside.</li>\n\
<li>Stick/slip of clutches and brakes, gear engagement, stall and start are decided at internal-step \
boundaries (after the step has been cut at a predicted event of the control block).</li>\n\
<li>Events (gears, clutch lock and break-away, brake hold, control phases, stall and start) are \
logged under <code>logEvents</code>; driving the engine past \
<code>engine.overspeed_factor</code> × its maximum speed is an fmi2Warning (an error with \
<code>engine.overspeed_error</code> = 1).</li>\n</ul>\n";

/// The driver and ECU inputs of a described vehicle with a control block, explained.
fn driver_interface(itf: &Interface) -> String {
    let param = |name: &str| itf.params.iter().find(|p| p.name == name).map(|p| p.value);
    let rpm = |x: f64| format!("{:.0} rpm", x * 30.0 / std::f64::consts::PI);
    let set = itf.gears.unwrap_or(powertrain::gearbox::GearSet { forward: 0, reverse: false, range: false });
    let mut h = String::from("<h3>Driver and ECU interface</h3>\n");
    h.push_str(
        "<p>With <code>external_control</code> = false (the default) the built-in control block drives the \
         vehicle through the scenario below and the command inputs are ignored. With \
         <code>external_control</code> = true the command inputs drive it: a driver model or an ECU sets them \
         at every communication point (they are held over the step). <code>slope</code> acts in both modes.</p>\n<table>\n\
         <tr><th>Input</th><th>Range</th><th>Meaning</th></tr>\n\
         <tr><td><code>throttle</code></td><td>0 … 1</td><td>Fuel demand: 0 closed (the idle governor still \
         holds idle), 1 full load.</td></tr>\n\
         <tr><td><code>start</code></td><td>0 or 1</td><td>Starter: 1 cranks a stopped engine until it fires \
         (open the clutch first), 0 releases it.</td></tr>\n\
         <tr><td><code>clutch</code></td><td>0 … 1</td><td>Clutch engagement: 0 open, 1 closed (clamp force \
         = engagement × <code>clutch.F_max</code>).</td></tr>\n\
         <tr><td><code>brake</code></td><td>0 … 1</td><td>Brake demand of every wheel: clamp force = demand × \
         <code>brake.F_max</code>.</td></tr>\n\
         <tr><td><code>diff_lock</code></td><td>0 … 1</td><td>Lock of every differential: 0 open, 1 \
         locked.</td></tr>\n",
    );
    let lowest = if set.reverse { "-1" } else { "0" };
    let numbering = if set.reverse { "-1 reverse, 0 neutral" } else { "0 neutral" };
    h.push_str(&format!(
        "<tr><td><code>gear</code> (Integer)</td><td>{lowest} … {}</td><td>Selected gear: {numbering}, 1 … {} \
         forward ({} forward gears). Another value is refused (fmi2Error). The box engages the selected gear at \
         once: open the clutch to shift.</td></tr>\n",
        set.forward, set.forward, set.forward
    ));
    if set.range {
        h.push_str(
            "<tr><td><code>range</code> (Integer)</td><td>0 … 1</td><td>Range: 0 normal, 1 reduced.</td></tr>\n",
        );
    }
    h.push_str(
        "<tr><td><code>slope</code></td><td>-0.8 … 0.8 rad</td><td>Road slope, positive uphill (display unit \
         deg).</td></tr>\n</table>\n",
    );
    if let (Some(up), Some(n), Some(brake_w), Some(brake_v), Some(level)) = (
        param("control.upshift_speed"),
        param("control.n_gears"),
        param("control.brake_engine_speed"),
        param("control.brake_vehicle_speed"),
        param("control.brake_level"),
    ) {
        h.push_str(&format!(
            "<p>The built-in scenario: the brakes hold the vehicle at the start; it moves off in 1st with a \
             clutch ramp (hill hold: the brakes stay on until the clutch carries the load), shifts up at {} \
             through gear {} once the clutch has locked and the engine has pulled, and in top gear, when the \
             engine reaches {} or the vehicle {:.0} km/h, opens the clutch and brakes at {:.0} % to a stop, then \
             holds. The phase is the output \
             <code>control.phase</code> (0 stand, 1 launch, 2 drive, 3 shift: clutch opening, 4 shift: gear \
             change, 5 shift: clutch closing, 6 brake, 7 hold).</p>\n",
            rpm(up),
            n,
            rpm(brake_w),
            brake_v * 3.6,
            level * 100.0
        ));
    }
    h
}

/// The FMU interface of a description; with `known`, the GUID the same description's interface
/// was built with before (checks included), neither the check that the assembly builds nor
/// the GUID is done again.
fn interface(src: &Source, known: Option<&str>) -> Result<ModelInfo, String> {
    let d = &src.desc;
    let itf = Interface::of(d)?;
    if known.is_none() {
        Assembly::with_files(d, &powertrain::assembly::NoOverrides, &|n| src.read(n))?;
    }
    let mut doc = String::new();
    doc.push_str(&format!("<h2>{}</h2>\n<p>{}</p>\n", escape(&d.name), escape(&d.description)));
    doc.push_str(
        "<p>An assembly of blocks solved as one system by a fixed-step solver (extrapolated linearly \
         implicit Euler steps, like Simulink's ode14x, or RK4). A communication step shorter than the internal step does \
         not shorten it: the solver runs one internal step ahead and the outputs between its ends are interpolated linearly \
         (Integer outputs keep the value of the step's start); inputs set at a point inside that step take effect at that \
         point. Outputs are computed when they are read. Each block's equations are in its own \
         FMU's documentation. Parameters are named <code>block.parameter</code>. The energy outputs \
         close the audit: engine_work + external_work = kinetic + clutch + gears + tire_slip + rolling \
         + air + brakes + shafts + grade + stored + balance.</p>\n",
    );
    doc.push_str("<h3>Block diagram</h3>\n");
    doc.push_str(&crate::diagram::svg(d));
    if itf.has_control {
        doc.push_str(&driver_interface(&itf));
    }
    doc.push_str(LIMITS);
    doc.push_str(
        "<details><summary>The description this FMU was built from</summary>\n<pre style=\"white-space:pre-wrap\">\n",
    );
    doc.push_str(&escape(&d.text));
    doc.push_str("</pre></details>\n");
    let mut b =
        iface::builder(&d.name, if d.description.is_empty() { "Assembled drivetrain" } else { &d.description }, &doc);
    for p in &itf.params {
        if p.spec.integer {
            b.integer(&p.name, p.spec.description).parameter().start(p.value).range(p.spec.min, p.spec.max);
            continue;
        }
        let mut v = b
            .real(&p.name, p.spec.description)
            .parameter()
            .unit(p.spec.unit)
            .start(p.value)
            .range(p.spec.min, p.spec.max);
        if let Some(du) = p.spec.display_unit {
            v = v.display_unit(du);
        }
        let _ = v;
    }
    for s in &itf.strings {
        b.string(&s.name, s.description).parameter().start_str(&s.value);
    }
    b.real(
        "solver.internal_step",
        "Internal step of the fixed-step solver: a longer communication step is cut into equal substeps no longer than this; \
         a shorter one is served from a whole internal step computed ahead, its outputs interpolated (an input set inside that step is applied at its instant)",
    )
        .parameter()
        .unit("s")
        .display_unit("ms")
        .start(d.solver.internal_step)
        .range(1e-6, 0.1);
    let method = if d.solver.method == "rk4" { 2.0 } else { 1.0 };
    b.integer(
        "solver.method",
        "Solver: 1 = extrapolated linearly implicit Euler (ode14x-like), 2 = classic RK4 (non-stiff models only)",
    )
    .parameter()
    .start(method)
    .range(1.0, 2.0);
    b.integer("solver.order", "Extrapolation order of the implicit solver (substep counts 1..order)")
        .parameter()
        .start(d.solver.order as f64)
        .range(1.0, powertrain::solver::MAX_ORDER as f64);
    if itf.has_control {
        b.boolean(
            "external_control",
            "false: the built-in control block drives the vehicle (the paper's scenario); true: the command inputs do",
        )
        .parameter()
        .start_bool(false);
        for (name, unit, desc, start) in COMMANDS {
            b.real(name, desc).input().unit(unit).start(*start).range(0.0, 1.0);
        }
        // The gears the description's box has: another gear is refused with its range.
        let set = itf.gears.unwrap_or(powertrain::gearbox::GearSet { forward: 0, reverse: false, range: false });
        let lowest = if set.reverse { -1.0 } else { 0.0 };
        let gear_doc = match (set.reverse, set.forward) {
            (true, n) => format!("Gear: -1 reverse, 0 neutral, 1..{n} forward (used when external_control)"),
            (false, n) => format!("Gear: 0 neutral, 1..{n} forward (used when external_control)"),
        };
        b.integer("gear", &gear_doc).input().start(0.0).range(lowest, set.forward as f64);
        if set.range {
            b.integer("range", "Range: 0 normal, 1 reduced (used when external_control)")
                .input()
                .start(0.0)
                .range(0.0, 1.0);
        }
        b.real("slope", "Road slope, positive uphill")
            .input()
            .unit("rad")
            .display_unit("deg")
            .start(0.0)
            .range(-0.8, 0.8);
    }
    for i in &itf.inputs {
        if i.integer {
            b.integer(&i.name, i.description).input().start(i.start);
        } else {
            b.real(&i.name, i.description).input().unit(i.unit).start(i.start);
        }
    }
    for o in &itf.outputs {
        match o.ty {
            ValueType::Real => {
                let mut v = b.real(&o.name, &o.description).output().unit(o.unit).depends_on(&[]);
                if let Some(du) = o.display_unit {
                    v = v.display_unit(du);
                }
                let _ = v;
            }
            ValueType::Integer => {
                b.integer(&o.name, &o.description).output().depends_on(&[]);
            }
        }
    }
    b.default_experiment(d.experiment.start_time, d.experiment.stop_time, Some(d.experiment.step_size));
    b.resource(DESCRIPTION_RESOURCE, d.text.as_bytes().to_vec());
    for (n, t) in &src.files {
        b.resource(n, t.as_bytes().to_vec());
    }
    iface::fmu_state(&mut b);
    match known {
        Some(guid) => b.build_with_guid(guid),
        None => b.build(),
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// A preset compiled into the library: its description file name, text, and the (name, text)
/// of every file it names.
type Preset = (&'static str, &'static str, &'static [(&'static str, &'static str)]);

/// A description's interface and its parsed source.
type Loaded = (Arc<ModelInfo>, Arc<Source>);

/// A model type for descriptions: a preset compiled in, or whatever `resources/model.toml` holds.
///
/// A preset's interface and parsed description are shared by its live instances and dropped
/// with the last one (built again for the next), so that a library without live instances
/// holds no heap memory in statics; its GUID is kept in static storage. A description from
/// the resources is read for each instance.
pub struct DescribedModel {
    preset: Option<Preset>,
    cache: Shared<Loaded>,
    guid: GuidCell,
}

impl DescribedModel {
    /// A preset: its description file name, text, and the files it names.
    pub const fn preset(
        file: &'static str,
        text: &'static str,
        files: &'static [(&'static str, &'static str)],
    ) -> Self {
        DescribedModel { preset: Some((file, text, files)), cache: Shared::new(), guid: GuidCell::new() }
    }
    /// Any description packaged by `fmu-build --from`: read from the FMU's resources.
    pub const fn from_resources() -> Self {
        DescribedModel { preset: None, cache: Shared::new(), guid: GuidCell::new() }
    }

    fn source(&self, resources: Option<&Path>) -> Result<Loaded, String> {
        match self.preset {
            Some((file, text, files)) => self.cache.get_or_try_init(|| {
                let desc = Description::parse(text, file)?;
                let src = Source { desc, files: files.iter().map(|(n, t)| (n.to_string(), t.to_string())).collect() };
                // Built before in this process (and checked then): the same interface again.
                let info = interface(&src, self.guid.get())?;
                self.guid.set(&info.guid);
                Ok((Arc::new(info), Arc::new(src)))
            }),
            None => {
                let dir = resources.ok_or("no resource location: a described model reads resources/model.toml")?;
                let cannot = "the model described in the FMU's resources cannot be loaded";
                if !dir.is_dir() {
                    return Err(format!(
                        "{cannot}: the resource folder {} does not exist (an FMU packaged by fmu-build --from \
                         carries its description there, as {DESCRIPTION_RESOURCE})",
                        dir.display()
                    ));
                }
                let src = Source::load(&dir.join(DESCRIPTION_RESOURCE)).map_err(|e| format!("{cannot}: {e}"))?;
                Ok((Arc::new(info(&src).map_err(|e| format!("{cannot}: {e}"))?), Arc::new(src)))
            }
        }
    }
}

impl ModelType for DescribedModel {
    fn info(&self, resources: Option<&Path>) -> Result<Arc<ModelInfo>, String> {
        self.source(resources).map(|(i, _)| i)
    }
    fn instantiate(&self, info: &Arc<ModelInfo>, resources: Option<&Path>) -> Result<Box<dyn Model>, String> {
        let (_, src) = self.source(resources)?;
        AssemblyFmu::new(info, src).map(|m| Box::new(m) as Box<dyn Model>)
    }
    fn known_guid(&self, _resources: Option<&Path>) -> Option<&str> {
        // A preset's GUID does not depend on the resources; a description's does.
        self.preset.and(self.guid.get())
    }
    fn release(&self) {
        // The instances hold the interface (and the source, through their models).
        self.cache.release_if(|(info, _)| Arc::strong_count(info) == 1);
    }
}

#[derive(Clone)]
struct AssemblyFmu {
    src: Arc<Source>,
    /// Parameter name → value reference.
    params: Arc<HashMap<String, u32>>,
    strings: Arc<HashMap<String, u32>>,
    internal_step: u32,
    method: u32,
    order: u32,
    external_control: Option<u32>,
    commands: Option<[u32; 8]>,
    /// Value reference of every own input, and whether it is an Integer.
    inputs: Vec<(u32, bool)>,
    outputs: Vec<(u32, ValueType)>,
    /// Value reference → index into `outputs` (outputs are computed when they are read).
    output_of: Arc<Vec<Option<u32>>>,
    out: Vec<f64>,
    asm: Option<Assembly>,
}

struct ValuesOverrides<'a> {
    values: &'a Values,
    params: &'a HashMap<String, u32>,
    strings: &'a HashMap<String, u32>,
}

impl Overrides for ValuesOverrides<'_> {
    fn real(&self, name: &str) -> Option<f64> {
        self.params.get(name).map(|&vr| self.values.number(vr))
    }
    fn string(&self, name: &str) -> Option<String> {
        self.strings.get(name).map(|&vr| self.values.string(vr).to_string())
    }
}

impl AssemblyFmu {
    fn new(info: &Arc<ModelInfo>, src: Arc<Source>) -> Result<AssemblyFmu, String> {
        let itf = Interface::of(&src.desc)?;
        // Value references by name, looked up once each (`info.vr` searches the variables).
        let by_name: HashMap<&str, u32> = info.variables.iter().map(|v| (v.name.as_str(), v.value_reference)).collect();
        let vr_of = |name: &str| by_name.get(name).copied().map_or_else(|| info.vr(name), Ok);
        let mut params = HashMap::new();
        for p in &itf.params {
            params.insert(p.name.clone(), vr_of(&p.name)?);
        }
        let mut strings = HashMap::new();
        for s in &itf.strings {
            strings.insert(s.name.clone(), vr_of(&s.name)?);
        }
        let (external_control, commands) = if itf.has_control {
            let v = vr_of;
            (
                Some(v("external_control")?),
                Some([
                    v("throttle")?,
                    v("start")?,
                    v("clutch")?,
                    v("brake")?,
                    v("diff_lock")?,
                    v("gear")?,
                    // No range input on a box without one: the range stays 0.
                    if itf.gears.is_some_and(|g| g.range) { v("range")? } else { NO_INPUT },
                    v("slope")?,
                ]),
            )
        } else {
            (None, None)
        };
        let inputs = itf.inputs.iter().map(|i| Ok((vr_of(&i.name)?, i.integer))).collect::<Result<_, String>>()?;
        let outputs: Vec<(u32, ValueType)> =
            itf.outputs.iter().map(|o| Ok((vr_of(&o.name)?, o.ty))).collect::<Result<_, String>>()?;
        let mut output_of = vec![None; outputs.iter().map(|&(vr, _)| vr as usize + 1).max().unwrap_or(0)];
        for (k, &(vr, _)) in outputs.iter().enumerate() {
            output_of[vr as usize] = Some(k as u32);
        }
        Ok(AssemblyFmu {
            output_of: Arc::new(output_of),
            out: vec![0.0; outputs.len()],
            src,
            params: Arc::new(params),
            strings: Arc::new(strings),
            internal_step: vr_of("solver.internal_step")?,
            method: vr_of("solver.method")?,
            order: vr_of("solver.order")?,
            external_control,
            commands,
            inputs,
            outputs,
            asm: None,
        })
    }

    /// The assembly with the parameter and solver values in `v`.
    fn build(&self, v: &Values) -> powertrain::error::Result<Assembly> {
        let mut desc = self.src.desc.clone();
        desc.solver.internal_step = v.real(self.internal_step);
        desc.solver.method = if v.integer(self.method) == 2 { "rk4".into() } else { "implicit".into() };
        desc.solver.order = v.integer(self.order).clamp(1, powertrain::solver::MAX_ORDER as i32) as usize;
        let ov = ValuesOverrides { values: v, params: &self.params, strings: &self.strings };
        let src = self.src.clone();
        Assembly::with_files(&desc, &ov, &|n| src.read(n))
    }

    /// Writes every output of the state just built (at initialization the solver is not ahead).
    fn write_outputs(&mut self, v: &mut Values) {
        let Some(a) = &self.asm else { return };
        a.outputs_now(&mut self.out);
        for (k, (vr, ty)) in self.outputs.iter().enumerate() {
            match ty {
                ValueType::Real => v.set_real(*vr, self.out[k]),
                ValueType::Integer => v.set_integer(*vr, self.out[k].round() as i32),
            }
        }
    }

    fn read_inputs(&mut self, v: &Values) {
        let Some(a) = &mut self.asm else { return };
        if let (Some(ec), Some(c)) = (self.external_control, self.commands) {
            a.external_control = v.boolean(ec);
            let [throttle, start, clutch, brake, lock, gear, range, slope] = c;
            a.external.throttle = v.real(throttle);
            a.external.start = v.real(start);
            a.external.clutch = v.real(clutch);
            a.external.brake = v.real(brake);
            a.external.lock = v.real(lock);
            a.external.gear = v.integer(gear);
            a.external.range = if range == NO_INPUT { 0 } else { v.integer(range) };
            a.external.slope = v.real(slope);
        }
        for (i, &(vr, integer)) in self.inputs.iter().enumerate() {
            a.set_input(i, if integer { f64::from(v.integer(vr)) } else { v.real(vr) });
        }
    }
}

impl Model for AssemblyFmu {
    fn exit_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), fmi2::Error> {
        self.asm = Some(self.build(v).map_err(iface::build_error)?);
        self.read_inputs(v);
        // A vehicle standing on a slope with its brakes held starts in equilibrium; the first
        // step settles it again if its inputs changed in between.
        if let Some(a) = &mut self.asm {
            a.settle_initial_state();
        }
        self.write_outputs(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, time: f64, h: f64, log: &mut dyn Log) -> Result<(), fmi2::Error> {
        let internal = v.real(self.internal_step);
        // Refuse a step with too many substeps before changing anything.
        powertrain::params::checked_substeps(h, internal)?;
        self.read_inputs(v);
        let a = self.asm.as_mut().ok_or("the model is not initialized")?;
        // The outputs are written when they are read (prepare_get): a master that reads three
        // of a hundred does not pay for the others.
        a.advance(h, internal).map_err(iface::step_error)?;
        // Formatted only when the importer listens (logEvents), so that a step allocates nothing.
        let listening = log.events_enabled();
        // A warning (abuse: an overspeed) is formatted and passed always: it makes the step's
        // status fmi2Warning whether or not the importer logs.
        let dropped = a.take_events(time + h, |e, block| {
            if listening || e.warning {
                let t = e.time;
                let text = match e.value {
                    x if x.is_finite() => format!("t = {t:.6} s: {block}: {} {x}", e.what),
                    _ => format!("t = {t:.6} s: {block}: {}", e.what),
                };
                if e.warning {
                    log.warning(&text);
                } else {
                    log.info(&text);
                }
            }
        });
        if listening && dropped > 0 {
            log.info(&format!("{dropped} more events in the step to t = {:.6} s were not logged", time + h));
        }
        Ok(())
    }

    fn prepare_get(&mut self, v: &mut Values, vrs: &[u32]) {
        let Some(a) = self.asm.as_mut() else { return };
        for &vr in vrs {
            let Some(&Some(k)) = self.output_of.get(vr as usize) else { continue };
            let x = a.output(k as usize);
            match self.outputs[k as usize].1 {
                ValueType::Real => v.set_real(vr, x),
                ValueType::Integer => v.set_integer(vr, x.round() as i32),
            }
        }
    }

    fn serialize(&self, out: &mut Vec<u8>) -> Result<(), fmi2::Error> {
        let state = match &self.asm {
            Some(a) => {
                let mut bytes = Vec::new();
                a.save_state(&mut bytes).map_err(iface::step_error)?;
                Some(bytes)
            }
            None => None,
        };
        Ok(encode(b"ASMF", &state, out)?)
    }
    fn deserialize(&mut self, v: &Values, bytes: &[u8]) -> Result<(), fmi2::Error> {
        self.asm = match decode::<Option<Vec<u8>>>(b"ASMF", bytes)? {
            Some(state) => {
                let mut a = self.build(v).map_err(iface::build_error)?;
                a.restore_state(&state).map_err(iface::build_error)?;
                Some(a)
            }
            None => None,
        };
        Ok(())
    }
    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2::StaticModel;

    /// The interface a model type shares while it is used is dropped once nobody uses it (the
    /// runtime calls `release` after freeing an instance); the one built next is the same, GUID
    /// included, also for a preset whose rebuild skips the assembly check and the GUID.
    fn released_and_rebuilt(model: &dyn ModelType) {
        assert!(model.known_guid(None).is_none());
        let info = model.info(None).unwrap();
        assert_eq!(model.known_guid(None), Some(info.guid.as_str()));
        assert!(Arc::ptr_eq(&info, &model.info(None).unwrap()), "shared while used");
        model.release();
        assert!(Arc::ptr_eq(&info, &model.info(None).unwrap()), "kept while used");
        let first = ModelInfo::clone(&info);
        let weak = Arc::downgrade(&info);
        drop(info);
        model.release();
        assert!(weak.upgrade().is_none(), "dropped once nobody uses it");
        let rebuilt = model.info(None).unwrap();
        assert_eq!(*rebuilt, first);
        assert_eq!(rebuilt.compute_guid(), first.guid);
        let instance = model.instantiate(&rebuilt, None).unwrap();
        drop(rebuilt);
        model.release();
        drop(instance);
    }

    #[test]
    fn a_preset_interface_is_dropped_with_its_last_user_and_rebuilt_the_same() {
        static PRESET: DescribedModel = DescribedModel::preset(
            "vehicle6x6.toml",
            include_str!("../../../vehicles/vehicle6x6.toml"),
            &[crate::TIRE_315],
        );
        released_and_rebuilt(&PRESET);
    }

    #[test]
    fn a_block_interface_is_dropped_with_its_last_user_and_rebuilt_the_same() {
        static BLOCK: StaticModel = StaticModel::new(
            crate::blocks::standalone::info::<powertrain::tire::face::StandaloneTire>,
            crate::blocks::standalone::make::<powertrain::tire::face::StandaloneTire>,
        );
        released_and_rebuilt(&BLOCK);
    }
}
