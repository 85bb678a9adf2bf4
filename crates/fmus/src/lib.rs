//! The one shared library: every model the project ships, bound to the FMI 2.0 runtime.
//!
//! An FMU archive carries this library under its model's name; `fmi2Instantiate` picks the
//! model whose GUID the importer passes.

mod iface;
mod inertia;
mod shaft;

use fmi2::{ModelInfo, Registry, StaticModel};
use std::sync::Arc;

static INERTIA: StaticModel = StaticModel::new(inertia::info, inertia::make);
static SHAFT: StaticModel = StaticModel::new(shaft::info, shaft::make);

/// Every model this library serves.
pub static REGISTRY: Registry = &[&INERTIA, &SHAFT];

/// The interfaces of every model the project ships as an FMU, in registry order.
pub fn shipped_models() -> Result<Vec<Arc<ModelInfo>>, String> {
    REGISTRY.iter().map(|m| m.info(None)).collect()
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
