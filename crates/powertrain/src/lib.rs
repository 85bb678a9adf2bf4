//! Powertrain physics.
