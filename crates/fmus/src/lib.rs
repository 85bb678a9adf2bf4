//! The one shared library: every model the project ships, bound to the FMI 2.0 runtime.
//!
//! An FMU archive carries this library under its model's name; `fmi2Instantiate` picks the
//! model whose GUID the importer passes.

// No unsafe code is written in this crate. The C symbols come from `fmi2::export_fmi2!`, whose
// expansion (`#[unsafe(no_mangle)] pub unsafe extern "C" fn`, with `unsafe {}` calls into
// `fmi2::runtime`) is authored, documented and audited in crates/fmi2/src/export.rs: rustc does
// not report `unsafe_code` for tokens that come from another crate's macro, so `forbid` holds
// here. (The macro must therefore not carry `#[allow(unsafe_code)]`: under `forbid` that is
// error E0453.) Unsafe code written in this crate, or pasted from the macro, is an error.
#![forbid(unsafe_code)]

pub mod assembly;
mod blocks;
mod diagram;
mod iface;

use assembly::DescribedModel;
use fmi2::{ModelInfo, Registry, StaticModel};
use std::sync::Arc;

static SHAFT: StaticModel = StaticModel::new(blocks::shaft::info, blocks::shaft::make);

const TIRE_315: (&str, &str) = ("315_80R22.5_pac2002.tir", include_str!("../../../vehicles/315_80R22.5_pac2002.tir"));

static VEHICLE6X6: DescribedModel =
    DescribedModel::preset("vehicle6x6.toml", include_str!("../../../vehicles/vehicle6x6.toml"), &[TIRE_315]);
static VEHICLE4X2: DescribedModel =
    DescribedModel::preset("vehicle4x2.toml", include_str!("../../../vehicles/vehicle4x2.toml"), &[TIRE_315]);
static VEHICLE4X4: DescribedModel =
    DescribedModel::preset("vehicle4x4.toml", include_str!("../../../vehicles/vehicle4x4.toml"), &[TIRE_315]);
static VEHICLE6X4: DescribedModel =
    DescribedModel::preset("vehicle6x4.toml", include_str!("../../../vehicles/vehicle6x4.toml"), &[TIRE_315]);
/// Any other description, packaged by `fmu-build --from FILE`, read from the FMU's resources.
static DESCRIBED: DescribedModel = DescribedModel::from_resources();

/// Every model this library serves: the blocks (those with a standalone face from
/// `powertrain::standalone_blocks!`), the vehicle presets, and last the model type for any
/// other description.
macro_rules! registry {
    ($($standalone:ty),* $(,)?) => {
pub static REGISTRY: Registry = &[
    // blocks: those with a standalone face, then the Shaft
    $({
        static MODEL: StaticModel =
            StaticModel::new(blocks::standalone::info::<$standalone>, blocks::standalone::make::<$standalone>);
        &MODEL
    },)*
    &SHAFT,
    // vehicle presets
    &VEHICLE6X6,
    &VEHICLE4X2,
    &VEHICLE4X4,
    &VEHICLE6X4,
    // any description packaged with `fmu-build --from`
    &DESCRIBED,
];

/// Every block with a standalone face: its model name and the example value of each input
/// (what tests and examples drive it with), with whether the input is an Integer.
pub fn standalone_examples() -> Vec<(&'static str, Vec<(&'static str, f64, bool)>)> {
    use powertrain::standalone::{Standalone, ValueType};
    vec![$({
        let face = &<$standalone as Standalone>::FACE;
        let inputs = face.inputs.iter().map(|i| (i.signal.name, i.example, i.kind == ValueType::Integer));
        (face.model_name, inputs.collect())
    }),*]
}
    };
}
powertrain::standalone_blocks!(registry);

/// The models shipped as FMUs: all but the last, resource-described one.
const SHIPPED: usize = REGISTRY.len() - 1;

fmi2::export_fmi2!(REGISTRY);

/// The interfaces of every model the project ships as an FMU, in registry order.
pub fn shipped_models() -> Result<Vec<Arc<ModelInfo>>, String> {
    REGISTRY[..SHIPPED].iter().map(|m| m.info(None)).collect()
}

/// The interface of a user description (for `fmu-build --from FILE`).
pub fn described_model(file: &std::path::Path) -> Result<ModelInfo, String> {
    assembly::info(&assembly::Source::load(file)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_interface_builds_with_a_distinct_guid() {
        let infos = shipped_models().unwrap();
        let mut guids: Vec<&str> = infos.iter().map(|i| i.guid.as_str()).collect();
        guids.sort();
        guids.dedup();
        assert_eq!(guids.len(), infos.len());
        for i in &infos {
            assert_eq!(i.guid, i.compute_guid(), "{}", i.model_name);
            for v in &i.variables {
                if let fmi2::meta::VarKind::Real { unit, .. } = &v.kind {
                    assert!(unit.is_some(), "{}.{} has no unit", i.model_name, v.name);
                }
            }
        }
    }
}
