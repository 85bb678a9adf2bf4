//! Differential block (paper §2.6, eqs. 3–4), also as a transfer case with asymmetric split.
//!
//! Equations (paper eqs. 3–4): see [`EQUATIONS`]. The side torques are T_l = η·s·i·T_in in
//! driving and s·i·T_in/η in overrun. The input pinion and the two side shafts are bodies joined
//! by one positive three-port mesh of rate ω_in/i − s·ω_l − (1 − s)·ω_r. The lock is a friction
//! coupling between the two sides (capacity `lock_torque` × lock input): closed, it forces
//! ω_l = ω_r up to its capacity.

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "\
T_c  = T_l + T_r,   T_l = s·T_c,  T_r = (1 − s)·T_c                          (3)
ω_c  = s·ω_l + (1 − s)·ω_r      (s = ½: ω_c = (ω_l + ω_r)/2)                 (4)
ω_in = i·ω_c                     pinion (input) side before the ratio i
driving: T_c = η·i·T_m,  overrun: T_c = i·T_m/η   (T_m the pinion torque; losses oppose the power flow)
J_in·dω_in/dt = T_in − T_m                 J_l·dω_l/dt = T_left − T_l        J_r·dω_r/dt = T_right − T_r
lock: friction coupling ω_l − ω_r, capacity lock·lock_torque (Karnopp)";

use crate::assembly::kinds::{mass, real, BlockRuntime, Category, Command, KindSpec, SignalDef};
use crate::assembly::{Assembly, Commands};
use crate::params::{spec, ParamSpec, Relations, SignalSpec, SOLVER_PARAMS};
use crate::solver::{BlockElement, BodyId, Coupling, ElementId, Network, NetworkBuilder, Ports};
use crate::standalone::{angle, energy, speed, torque, Face, Input, Output, Params, Standalone, METHOD};

crate::params! {
    pub const PARAMS;
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct DifferentialParams {
        ratio: "1", default 4.7, range [0.05, 50.0], "Ratio i of pinion speed to carrier speed";
        efficiency: "1", default 0.96, range [0.5, 1.0], "Mesh efficiency; losses oppose the power flow";
        split: "1", default 0.5, range [0.01, 0.99],
            "Share s of the carrier torque sent to the left output (0.5 = open differential)";
        j_in as "J_in": "kg.m2", default 0.05, range [1e-9, 1e6], "Inertia of the input pinion";
        j_l as "J_l": "kg.m2", default 0.1, range [1e-9, 1e6], "Inertia of the left side shaft gear";
        j_r as "J_r": "kg.m2", default 0.1, range [1e-9, 1e6], "Inertia of the right side shaft gear";
        lock_torque: "N.m", default 50000.0, range [0.0, 1e8],
            "Torque capacity of the closed lock between the two sides";
    }
}

impl Relations for DifferentialParams {}

#[derive(Clone, Copy, Debug)]
pub struct DifferentialHandle {
    pub params: DifferentialParams,
    pub input: BodyId,
    pub left: BodyId,
    pub right: BodyId,
    pub mesh: ElementId,
    pub lock: ElementId,
}

impl DifferentialHandle {
    pub fn add<B: BlockElement>(
        b: &mut NetworkBuilder<B>,
        name: &str,
        p: DifferentialParams,
        w_carrier: f64,
    ) -> DifferentialHandle {
        let input = b.body(&format!("{name}.input"), p.j_in, w_carrier * p.ratio, 0.0);
        let left = b.body(&format!("{name}.left"), p.j_l, w_carrier, 0.0);
        let right = b.body(&format!("{name}.right"), p.j_r, w_carrier, 0.0);
        Self::attach(b, name, p, input, left, right)
    }

    /// Inertias of the bodies the differential needs: [input, left, right].
    pub fn body_inertias(p: &DifferentialParams) -> Vec<f64> {
        vec![p.j_in, p.j_l, p.j_r]
    }

    /// Adds the mesh and the lock between three existing bodies.
    pub fn attach<B: BlockElement>(
        b: &mut NetworkBuilder<B>,
        name: &str,
        p: DifferentialParams,
        input: BodyId,
        left: BodyId,
        right: BodyId,
    ) -> DifferentialHandle {
        let ports = Ports::three(input, 1.0 / p.ratio, left, -p.split, right, -(1.0 - p.split));
        let mesh = b.coupling(name, Coupling::mesh(ports, p.efficiency, 1));
        let lock = b.coupling(&format!("{name}.lock"), Coupling::friction(Ports::two(left, 1.0, right, -1.0)));
        DifferentialHandle { params: p, input, left, right, mesh, lock }
    }

    /// Lock input in [0, 1] (fraction of the lock capacity).
    pub fn set_lock<B: BlockElement>(&self, net: &mut Network<B>, lock: f64) {
        let t = self.params.lock_torque * lock.clamp(0.0, 1.0);
        if let Some(c) = net.coupling_mut(self.lock) {
            c.set_capacity(t, t);
        }
    }
}

/// The differential as a block of a description: input and output bodies, the mesh and the
/// lock, driven by the lock command.
pub fn kind() -> KindSpec {
    KindSpec {
        name: "differential",
        description: "Differential / transfer case (eqs. 3-4) with lock",
        params: PARAMS.to_vec(),
        strings: &[],
        ports: const { &[mass("in", 0), mass("left", 1), mass("right", 2)] },
        signals: &[SignalDef {
            name: "lock",
            unit: "1",
            description: "Lock 0 (open) .. 1 (closed)",
            default: 0.0,
            command: Command::Lock,
        }],
        inertias: &["J_in", "J_l", "J_r"],
        outputs: |n, _| {
            vec![
                real(n, "speed_left", "rad/s", Some("rpm"), "Left output speed"),
                real(n, "speed_right", "rad/s", Some("rpm"), "Right output speed"),
            ]
        },
        place: |p| {
            let params = DifferentialParams::from_lookup(|n| p.value(n)).map_err(|e| p.error(e))?;
            let h = DifferentialHandle::attach(p.builder, p.name, params, p.body(0), p.body(1), p.body(2));
            p.tag(h.mesh, Category::Gears);
            p.tag(h.lock, Category::Gears);
            Ok(Box::new(h))
        },
    }
}

impl BlockRuntime for DifferentialHandle {
    fn set_signal(&mut self, _: usize, value: f64, net: &mut crate::elements::Network, _: &mut Commands) {
        self.set_lock(net, value);
    }
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        let net = a.network();
        put(net.speed(self.left));
        put(net.speed(self.right));
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(*self)
    }
}

/// The Differential's own FMU: the input pinion and both side shafts with the mesh and the
/// lock, the pinion driven by `T_in`, the sides loaded by `T_l` and `T_r`.
#[derive(Clone, Debug)]
pub struct StandaloneDifferential {
    net: crate::elements::Network,
    diff: DifferentialHandle,
    drive: ElementId,
    load_l: ElementId,
    load_r: ElementId,
}

/// The start speed of the Differential FMU.
pub const START_PARAMS: &[ParamSpec] = &[ParamSpec {
    description: "Initial speed of both side shafts (the pinion starts at ratio times this)",
    ..crate::params::W_START
}];

impl Standalone for StandaloneDifferential {
    type Elem = crate::elements::Block;

    const FACE: Face = Face {
        model_name: "Differential",
        description: "Differential (or transfer case with asymmetric split) with a lock: pinion and two side shafts \
                      (Kučera & Píštěk eqs. 3-4)",
        title: "Differential (eqs. 3–4)",
        equations: EQUATIONS,
        notes: concat!(
            "A mass block with three shafts: <code>T_in</code> drives the input pinion, \
             <code>T_l</code> and <code>T_r</code> load the left and right outputs; it gives \
             the three speeds and angles. The pinion and both sides are joined by one positive \
             three-port mesh of rate ω_in/i − s·ω_l − (1 − s)·ω_r, so the torque split s holds \
             whatever the speeds; <code>split</code> ≠ 0.5 makes it a transfer case. The lock \
             is a friction coupling between the two sides: closed, it forces ω_l = ω_r up to \
             its capacity. <code>T_left</code>, <code>T_right</code>: the torques the mesh and \
             the lock apply to the side shafts at the end of the last internal step (states, \
             no direct feedthrough); all other outputs are states too. ",
            crate::solver_note!()
        ),
        params: &[PARAMS, START_PARAMS, SOLVER_PARAMS],
        inputs: &[
            Input::real(torque("T_in", "Torque driving the input pinion"), 0.0, 500.0),
            Input::real(torque("T_l", "Load torque resisting at the left output"), 0.0, 100.0),
            Input::real(torque("T_r", "Load torque resisting at the right output"), 0.0, 120.0),
            Input::real(
                SignalSpec {
                    name: "lock",
                    unit: "1",
                    display_unit: Some("%"),
                    description: "Lock 0 (open) .. 1 (closed): fraction of lock_torque coupling the two sides",
                },
                0.0,
                0.5,
            ),
        ],
        outputs: &[
            speed("w_in", "Speed of the input pinion"),
            angle("phi_in", "Angle of the input pinion"),
            speed("w_l", "Speed of the left output"),
            angle("phi_l", "Angle of the left output"),
            speed("w_r", "Speed of the right output"),
            angle("phi_r", "Angle of the right output"),
            Output::state(torque(
                "T_left",
                "Torque the differential (mesh and lock) transmits to the left output, at the end of the last step",
            )),
            Output::state(torque(
                "T_right",
                "Torque the differential (mesh and lock) transmits to the right output, at the end of the last step",
            )),
            energy("E_loss", "Energy lost in the mesh (its efficiency) and the lock since the start"),
        ],
        tag: *b"DIFF",
        ..Face::BASE
    };

    fn build(params: &dyn Params, inputs: &[f64]) -> crate::error::Result<StandaloneDifferential> {
        let p = DifferentialParams::from_lookup(|n| params.value(n))?;
        let w = spec(START_PARAMS, "w_start").check(params.value("w_start"))?;
        let step = spec(SOLVER_PARAMS, "internal_step").check(params.value("internal_step"))?;
        let mut b = crate::elements::NetworkBuilder::new();
        let diff = DifferentialHandle::add(&mut b, "differential", p, w);
        let drive = b.torque("T_in", Ports::one(diff.input, 1.0));
        let load_l = b.torque("T_l", Ports::one(diff.left, -1.0));
        let load_r = b.torque("T_r", Ports::one(diff.right, -1.0));
        let mut net = b.build(step, METHOD)?;
        diff.set_lock(&mut net, inputs[3]);
        net.settle_modes();
        Ok(StandaloneDifferential { net, diff, drive, load_l, load_r })
    }

    fn set_inputs(&mut self, inputs: &[f64]) {
        self.net.set_torque(self.drive, inputs[0]);
        self.net.set_torque(self.load_l, inputs[1]);
        self.net.set_torque(self.load_r, inputs[2]);
        self.diff.set_lock(&mut self.net, inputs[3]);
    }

    fn outputs(&mut self, _inputs: &[f64], out: &mut [f64]) {
        let (net, d) = (&self.net, &self.diff);
        // Port order: mesh (input, left, right), lock (left, right).
        let mesh = net.element_eval(d.mesh);
        let lock = net.element_eval(d.lock);
        out[0] = net.speed(d.input);
        out[1] = net.angle(d.input);
        out[2] = net.speed(d.left);
        out[3] = net.angle(d.left);
        out[4] = net.speed(d.right);
        out[5] = net.angle(d.right);
        out[6] = mesh.torque[1] + lock.torque[0];
        out[7] = mesh.torque[2] + lock.torque[1];
        out[8] = net.dissipated(d.mesh, 0.0) + net.dissipated(d.lock, 0.0);
    }

    fn network(&self) -> Option<&crate::elements::Network> {
        Some(&self.net)
    }
    fn network_mut(&mut self) -> Option<&mut crate::elements::Network> {
        Some(&mut self.net)
    }
}
