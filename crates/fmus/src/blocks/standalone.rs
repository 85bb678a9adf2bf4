//! The FMU of any block with a standalone face ([`powertrain::standalone::Standalone`]): its
//! interface, documentation page and life cycle come from the block's [`Face`], so such a
//! block needs no file here. [`info`] and [`make`] are what the registry binds for each block
//! of `powertrain::standalone_blocks!`.
//!
//! The life cycle: the block is built from the parameter values at initialization (already at
//! entering it if the face says so, to give outputs in initialization mode), a communication
//! step is cut into equal internal steps no longer than the `internal_step` parameter and the
//! inputs are held over it, the outputs are written after each step, and the FMU state is the
//! block's saved state.

use crate::iface;
use fmi2::{Log, Model, ModelBuilder, ModelInfo, Values};
use powertrain::params::{checked_substeps, ParamSpec};
use powertrain::standalone::{Earlier, Face, Input, Output, Params, Standalone, ValueType};
use std::marker::PhantomData;
use std::sync::Arc;

/// The interface of block `S`.
pub fn info<S: Standalone>() -> Result<ModelInfo, String> {
    let f: &Face = &S::FACE;
    let mut b = iface::builder(f.model_name, f.description, &iface::doc(f.title, f.equations, f.notes));
    // The variables of the earlier interface first, then those added since (Face::earlier).
    let e = f.earlier.unwrap_or(Earlier { params: f.params.len(), inputs: f.inputs.len(), outputs: f.outputs.len() });
    variables(&mut b, f, &f.params[..e.params], true, &f.inputs[..e.inputs], &f.outputs[..e.outputs]);
    variables(&mut b, f, &f.params[e.params..], false, &f.inputs[e.inputs..], &f.outputs[e.outputs..]);
    for (path, text) in f.resources {
        b.resource(path, text.as_bytes().to_vec());
    }
    b.default_experiment(0.0, f.stop_time, Some(f.step));
    iface::fmu_state(&mut b);
    b.build()
}

/// Declares parameter groups, the String parameters (with `strings`), inputs and outputs of
/// `f`, in this order.
fn variables(
    b: &mut ModelBuilder,
    f: &Face,
    params: &[&[ParamSpec]],
    strings: bool,
    inputs: &[Input],
    outputs: &[Output],
) {
    for group in params {
        iface::params(b, group);
    }
    if strings {
        for s in f.strings {
            b.string(s.name, s.description).parameter().start_str(s.default);
        }
    }
    for i in inputs {
        let mut v = match i.kind {
            ValueType::Real => {
                let v = b.real(i.signal.name, i.signal.description).input().unit(i.signal.unit).start(i.start);
                match i.signal.display_unit {
                    Some(d) => v.display_unit(d),
                    None => v,
                }
            }
            ValueType::Integer => b.integer(i.signal.name, i.signal.description).input().start(i.start),
            ValueType::Boolean => b.boolean(i.signal.name, i.signal.description).input().start(i.start),
        };
        if let Some(lo) = i.min {
            v = v.min(lo);
        }
        if let Some(hi) = i.max {
            v = v.max(hi);
        }
        let _ = v;
    }
    for o in outputs {
        match o.kind {
            ValueType::Real => iface::output(b, &o.signal, o.depends_on),
            ValueType::Integer => {
                b.integer(o.signal.name, o.signal.description).output().depends_on(o.depends_on);
            }
            ValueType::Boolean => {
                b.boolean(o.signal.name, o.signal.description).output().depends_on(o.depends_on);
            }
        }
    }
}

/// A new instance of block `S` for `info` (as given by [`info`]).
pub fn make<S: Standalone>(info: &Arc<ModelInfo>) -> Result<Box<dyn Model>, String> {
    let f = &S::FACE;
    let named = |name: &'static str| Ok((name, info.vr(name)?));
    let vrs = FaceVrs {
        params: f.all_params().map(|p| named(p.name)).collect::<Result<_, String>>()?,
        strings: f.strings.iter().map(|s| named(s.name)).collect::<Result<_, String>>()?,
        step: info.vr("internal_step")?,
        inputs: f.inputs.iter().map(|i| Ok((info.vr(i.signal.name)?, i.kind))).collect::<Result<_, String>>()?,
        outputs: f.outputs.iter().map(|o| Ok((info.vr(o.signal.name)?, o.kind))).collect::<Result<_, String>>()?,
    };
    Ok(Box::new(FaceFmu::<S> { vrs: Arc::new(vrs), sim: None, block: PhantomData }))
}

/// Block `S`'s value references.
struct FaceVrs {
    params: Vec<(&'static str, u32)>,
    strings: Vec<(&'static str, u32)>,
    step: u32,
    inputs: Vec<(u32, ValueType)>,
    outputs: Vec<(u32, ValueType)>,
}

impl FaceVrs {
    fn read_inputs(&self, v: &Values, inputs: &mut [f64]) {
        for (x, &(vr, kind)) in inputs.iter_mut().zip(&self.inputs) {
            *x = match kind {
                ValueType::Real => v.real(vr),
                ValueType::Integer => v.integer(vr) as f64,
                ValueType::Boolean => f64::from(u8::from(v.boolean(vr))),
            };
        }
    }

    fn write_outputs(&self, out: &[f64], v: &mut Values) {
        for (&x, &(vr, kind)) in out.iter().zip(&self.outputs) {
            match kind {
                ValueType::Real => v.set_real(vr, x),
                ValueType::Integer => v.set_integer(vr, x as i32),
                ValueType::Boolean => v.set_boolean(vr, x != 0.0),
            }
        }
    }
}

/// The parameter values in `values`, by name.
struct ByName<'a> {
    vrs: &'a FaceVrs,
    values: &'a Values,
}

impl Params for ByName<'_> {
    fn value(&self, name: &str) -> f64 {
        self.vrs.params.iter().find(|(p, _)| *p == name).map_or(f64::NAN, |&(_, vr)| self.values.number(vr))
    }
    fn string(&self, name: &str) -> &str {
        self.vrs.strings.iter().find(|(p, _)| *p == name).map_or("", |&(_, vr)| self.values.string(vr))
    }
}

/// The block and buffers for its inputs and outputs (filled in place in every step).
#[derive(Clone)]
struct Sim<S> {
    block: S,
    inputs: Vec<f64>,
    outputs: Vec<f64>,
}

/// Block `S` as an FMI model: its value references and the block, once built.
struct FaceFmu<S> {
    vrs: Arc<FaceVrs>,
    sim: Option<Sim<S>>,
    block: PhantomData<fn() -> S>,
}

impl<S: Clone> Clone for FaceFmu<S> {
    fn clone(&self) -> Self {
        FaceFmu { vrs: self.vrs.clone(), sim: self.sim.clone(), block: PhantomData }
    }
}

impl<S: Standalone> FaceFmu<S> {
    fn build(&self, v: &Values) -> powertrain::error::Result<Sim<S>> {
        let mut inputs = vec![0.0; self.vrs.inputs.len()];
        self.vrs.read_inputs(v, &mut inputs);
        let block = S::build(&ByName { vrs: &self.vrs, values: v }, &inputs)?;
        Ok(Sim { block, inputs, outputs: vec![0.0; self.vrs.outputs.len()] })
    }

    fn write_outputs(&mut self, v: &mut Values) {
        match &mut self.sim {
            Some(s) => {
                self.vrs.read_inputs(v, &mut s.inputs);
                s.block.outputs(&s.inputs, &mut s.outputs);
                self.vrs.write_outputs(&s.outputs, v);
            }
            None => {
                let mut inputs = vec![0.0; self.vrs.inputs.len()];
                self.vrs.read_inputs(v, &mut inputs);
                let mut out = vec![0.0; self.vrs.outputs.len()];
                if S::unbuilt_outputs(&ByName { vrs: &self.vrs, values: v }, &inputs, &mut out) {
                    self.vrs.write_outputs(&out, v);
                }
            }
        }
    }
}

impl<S: Standalone> Model for FaceFmu<S> {
    fn enter_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), fmi2::Error> {
        if S::BUILD_AT_ENTER {
            self.sim = self.build(v).ok();
        }
        self.write_outputs(v);
        Ok(())
    }
    fn exit_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), fmi2::Error> {
        self.sim = Some(self.build(v).map_err(iface::build_error)?);
        self.write_outputs(v);
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, time: f64, h: f64, log: &mut dyn Log) -> Result<(), fmi2::Error> {
        // Refuse a step with too many substeps before changing anything.
        let n = checked_substeps(h, v.real(self.vrs.step))?;
        let s = self.sim.as_mut().ok_or("the model is not initialized")?;
        self.vrs.read_inputs(v, &mut s.inputs);
        s.block.advance(&s.inputs, time, h, n).map_err(iface::step_error)?;
        // Formatted only when the importer listens (logEvents), so that a step allocates nothing.
        let listening = log.events_enabled();
        s.block.take_events(time + h, &mut |t, what| {
            if listening {
                log.info(&format!("t = {t:.6} s: {what}"));
            }
        });
        self.write_outputs(v);
        Ok(())
    }
    /// Outputs without direct feedthrough change only at initialization and in steps: a
    /// block without such outputs keeps them (the Control block's are the commands of its
    /// last update).
    fn update_outputs(&mut self, v: &mut Values) {
        if S::FACE.outputs.iter().any(|o| !o.depends_on.is_empty()) {
            self.write_outputs(v);
        }
    }
    fn serialize(&self, out: &mut Vec<u8>) -> Result<(), fmi2::Error> {
        Ok(S::save(self.sim.as_ref().map(|s| &s.block), out)?)
    }
    fn deserialize(&mut self, v: &Values, bytes: &[u8]) -> Result<(), fmi2::Error> {
        let sim = S::restore(bytes, &|| self.build(v).map(|s| s.block))?;
        self.sim = sim.map(|block| Sim {
            block,
            inputs: vec![0.0; self.vrs.inputs.len()],
            outputs: vec![0.0; self.vrs.outputs.len()],
        });
        Ok(())
    }
    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
