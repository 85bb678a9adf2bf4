//! Tire block (placeholder, being written): Pacejka Magic Formula with transient slip.

use crate::network::{ElemEval, ElemState, ElementPhysics, Ports};
use serde::{Deserialize, Serialize};

/// The tire as a network element between a wheel body and the vehicle body.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TireElement {
    pub ports: Ports,
}

impl ElementPhysics for TireElement {
    fn ports(&self) -> &Ports {
        &self.ports
    }
    fn eval(&self, _s: &ElemState, _out: &mut ElemEval) {}
}
