//! Engine block (placeholder, being written): external characteristic with governors.

use crate::network::{ElemEval, ElemState, ElementPhysics, Ports};
use serde::{Deserialize, Serialize};

/// The engine's torque as a network element acting on the crank body.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EngineElement {
    pub ports: Ports,
}

impl ElementPhysics for EngineElement {
    fn ports(&self) -> &Ports {
        &self.ports
    }
    fn eval(&self, _s: &ElemState, _out: &mut ElemEval) {}
}
