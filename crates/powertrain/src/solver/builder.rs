//! Building a network: bodies and elements are added, [`NetworkBuilder::build`] checks them,
//! finds the sparsity pattern of the body matrix and allocates every buffer the solver uses.

use super::coupling::Coupling;
use super::element::{BlockElement, BodyId, ElemJac, Element, ElementId, ElementPhysics, Ports, Spring, Torque};
use super::network::{Body, Method, Network};
use super::sparse::SparseLu;
use super::step::{FrozenJacobian, Workspace, JACOBIAN_REUSE, MAX_ORDER};

/// Builds a network over the block elements `B`; `build` checks it and allocates every buffer
/// the solver uses.
pub struct NetworkBuilder<B> {
    bodies: Vec<Body>,
    w0: Vec<f64>,
    phi0: Vec<f64>,
    elements: Vec<(String, Element<B>, f64)>,
}

impl<B> Default for NetworkBuilder<B> {
    fn default() -> Self {
        NetworkBuilder { bodies: Vec::new(), w0: Vec::new(), phi0: Vec::new(), elements: Vec::new() }
    }
}

impl<B: BlockElement> NetworkBuilder<B> {
    pub fn new() -> Self {
        Self::default()
    }
    pub fn body(&mut self, name: &str, inertia: f64, w0: f64, phi0: f64) -> BodyId {
        self.bodies.push(Body { name: name.to_string(), inertia });
        self.w0.push(w0);
        self.phi0.push(phi0);
        self.bodies.len() - 1
    }
    /// Sets the initial speed of a body already added.
    pub fn set_initial_speed(&mut self, b: BodyId, w0: f64) {
        self.w0[b] = w0;
    }
    /// Adds an element with its initial own state `x0`.
    pub fn element(&mut self, name: &str, e: Element<B>, x0: f64) -> ElementId {
        self.elements.push((name.to_string(), e, x0));
        self.elements.len() - 1
    }
    /// Adds a block element with its initial own state `x0`.
    pub fn block(&mut self, name: &str, e: impl Into<B>, x0: f64) -> ElementId {
        self.element(name, Element::Block(e.into()), x0)
    }
    pub fn spring(&mut self, name: &str, ports: Ports, stiffness: f64, damping: f64, twist0: f64) -> ElementId {
        self.element(name, Element::Spring(Spring { ports, stiffness, damping }), twist0)
    }
    pub fn torque(&mut self, name: &str, ports: Ports) -> ElementId {
        self.element(name, Element::Torque(Torque { ports, value: 0.0 }), 0.0)
    }
    pub fn coupling(&mut self, name: &str, c: Coupling) -> ElementId {
        self.element(name, Element::Coupling(c), 0.0)
    }

    #[allow(clippy::needless_range_loop, reason = "the stamp's rows and columns are indexed with the ports' bodies")]
    pub fn build(self, step: f64, method: Method) -> Result<Network<B>, String> {
        if !(step > 0.0 && step.is_finite()) {
            return Err(format!("internal step {step} s must be positive and finite"));
        }
        if let Method::Implicit { order } = method {
            if !(1..=MAX_ORDER).contains(&order) {
                return Err(format!("extrapolation order {order} outside the allowed range [1, {MAX_ORDER}]"));
            }
        }
        let nb = self.bodies.len();
        if nb == 0 {
            return Err("the network has no body (no mass to integrate)".into());
        }
        for b in &self.bodies {
            if !(b.inertia > 0.0 && b.inertia.is_finite()) {
                return Err(format!("body '{}': inertia {} must be positive and finite", b.name, b.inertia));
            }
        }
        let mut edges = Vec::new();
        for (name, e, _) in &self.elements {
            let p = e.ports();
            for k in 0..p.n {
                if p.body[k] >= nb {
                    return Err(format!("element '{name}': port body {} does not exist", p.body[k]));
                }
                for l in 0..p.n {
                    edges.push((p.body[k], p.body[l]));
                }
            }
        }
        let lu = SparseLu::new(nb, &edges);
        let mut stamp = Vec::with_capacity(self.elements.len());
        for (_, e, _) in &self.elements {
            let p = e.ports();
            let mut s = [[0usize; 3]; 3];
            for k in 0..p.n {
                for l in 0..p.n {
                    s[k][l] = lu.slot(p.body[k], p.body[l]).expect("pattern holds every element's bodies");
                }
            }
            stamp.push(s);
        }
        let diag: Vec<usize> = (0..nb).map(|b| lu.slot(b, b).unwrap()).collect();
        let ne = self.elements.len();
        let ns = 2 * nb + ne;
        let k = match method {
            Method::Implicit { order } => order,
            Method::Rk4 => 1,
        };
        let inertia: Vec<f64> = self.bodies.iter().map(|b| b.inertia).collect();
        let mut y = vec![0.0; ns];
        y[..nb].copy_from_slice(&self.w0);
        y[nb..2 * nb].copy_from_slice(&self.phi0);
        let mut names = Vec::with_capacity(ne);
        let mut elements = Vec::with_capacity(ne);
        for (i, (name, e, x0)) in self.elements.into_iter().enumerate() {
            y[2 * nb + i] = x0;
            names.push(name);
            elements.push(e);
        }
        let with_state: Vec<usize> = (0..ne).filter(|&e| elements[e].has_state()).collect();
        let mut net = Network {
            bodies: self.bodies,
            inv_inertia: inertia.iter().map(|j| 1.0 / j).collect(),
            inertia,
            element_names: names,
            elements,
            step,
            method,
            time: 0.0,
            y,
            work: vec![0.0; ne],
            impulse_loss: vec![0.0; ne],
            power: vec![0.0; ne],
            ws: Workspace {
                lus: vec![lu; k],
                stamp,
                diag,
                frozen: FrozenJacobian { jac: vec![ElemJac::default(); ne], ..FrozenJacobian::default() },
                factored: false,
                table: vec![vec![0.0; ns]; k],
                y0: vec![0.0; ns],
                yk: vec![0.0; ns],
                f: vec![0.0; ns],
                f0: vec![0.0; ns],
                wgt: vec![0.0; k * ne],
                with_state,
                state_couplings: Vec::new(),
                rhs: vec![0.0; nb],
                k1: vec![0.0; ns],
                k2: vec![0.0; ns],
                k3: vec![0.0; ns],
                k4: vec![0.0; ns],
                power_start: vec![0.0; ne],
                power_mid: vec![0.0; ne],
                rate: vec![0.0; nb],
            },
            undo: Default::default(),
            jacobian_reuse: JACOBIAN_REUSE,
        };
        net.settle_modes();
        Ok(net)
    }
}
