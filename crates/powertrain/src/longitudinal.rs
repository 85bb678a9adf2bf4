//! Longitudinal dynamics block (placeholder, being written).

use crate::network::{ElemEval, ElemState, ElementPhysics, Ports};
use serde::{Deserialize, Serialize};

/// Air drag and grade force on the vehicle body.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RoadLoad {
    pub ports: Ports,
}

impl ElementPhysics for RoadLoad {
    fn ports(&self) -> &Ports {
        &self.ports
    }
    fn eval(&self, _s: &ElemState, _out: &mut ElemEval) {}
}
