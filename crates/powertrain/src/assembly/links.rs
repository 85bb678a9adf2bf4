//! What a step reads of the assembly's blocks, found once when it is built: the engine's crank,
//! the vehicle body and its parameters, the first clutch's coupling, every wheel's tire and
//! brake, and the control block. These roles do not change while the assembly runs, so a step
//! looks them up here instead of asking every block for its [`Role`] (a dynamic call each, and
//! a copy of the vehicle's parameters).

use super::kinds::{BlockRuntime, Role};
use crate::longitudinal::VehicleParams;
use crate::solver::{BodyId, ElementId};

/// A wheel as the step sees it.
#[derive(Clone, Copy, Debug)]
pub(super) struct WheelLink {
    pub tire: ElementId,
    pub axle: usize,
    pub body: BodyId,
    pub brake: ElementId,
}

/// The first clutch: its friction coupling and the bodies of its two sides.
#[derive(Clone, Copy, Debug)]
pub(super) struct ClutchLink {
    pub coupling: ElementId,
    pub side_1: BodyId,
    pub side_2: BodyId,
}

#[derive(Clone, Debug, Default)]
pub(super) struct Links {
    pub engine_body: Option<BodyId>,
    pub vehicle: Option<(BodyId, VehicleParams)>,
    pub clutch: Option<ClutchLink>,
    pub wheels: Vec<WheelLink>,
    /// The control block's index among the blocks.
    pub control_block: Option<usize>,
}

impl Links {
    /// The first engine, vehicle body, clutch and control block, and every wheel, in block order.
    pub fn of(blocks: &[Box<dyn BlockRuntime>]) -> Links {
        let mut links = Links::default();
        for (i, b) in blocks.iter().enumerate() {
            match b.role() {
                Role::Engine { body } => {
                    links.engine_body.get_or_insert(body);
                }
                Role::Vehicle { body, params } => {
                    links.vehicle.get_or_insert((body, params));
                }
                Role::Clutch { coupling, side_1, side_2 } => {
                    links.clutch.get_or_insert(ClutchLink { coupling, side_1, side_2 });
                }
                Role::Wheel { tire, axle, body, brake } => links.wheels.push(WheelLink { tire, axle, body, brake }),
                Role::Control => {
                    links.control_block.get_or_insert(i);
                }
                Role::Gearbox { .. } | Role::None => {}
            }
        }
        links
    }
}
