//! Standalone co-simulation FMUs of the powertrain blocks (blocks.md).
//!
//! Every FMU follows the co-simulation face of blocks.md: *mass* blocks (engine, clutch halves,
//! gearbox shafts, differential, wheel, vehicle body) take torques (forces) as inputs and give
//! speeds and angles (positions) as outputs. A block that integrates is a small
//! [`powertrain::Network`] solved by the extrapolated linearly implicit Euler method of order 2;
//! a communication step is cut into equal internal steps no longer than `internal_step`, the
//! inputs are held over it. State outputs (speeds, angles, modes) have no direct feedthrough;
//! algebraic outputs (a friction torque at the current inputs, an acceleration) depend on the
//! inputs they are computed from, and their `depends_on` says which.
//!
//! Every block FMU is declared by its block's standalone face in the powertrain crate
//! (`powertrain::standalone`, listed in `powertrain::standalone_blocks!`) and served by
//! standalone.rs, with one exception that has its file here: the Shaft, whose state is its
//! co-simulation coupling's history (no internal step, and a torque that follows the inputs
//! until the first step although it has no direct feedthrough), implements `fmi2::Model`
//! itself.

pub mod shaft;
pub mod standalone;
