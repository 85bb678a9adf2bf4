//! Helpers of the fmus tests that drive models through the `Model` interface.

use fmi2::{Log, Model, ModelInfo, Values};
use std::sync::Arc;

/// A logger that drops everything.
pub struct NoLog;
impl Log for NoLog {
    fn warning(&mut self, _: &str) {}
    fn info(&mut self, _: &str) {}
}

/// The registered model `name`: its interface, a new instance and its start values.
pub fn model(name: &str) -> (Arc<ModelInfo>, Box<dyn Model>, Values) {
    for m in fmus::REGISTRY {
        if let Ok(info) = m.info(None) {
            if info.model_name == name {
                let model = m.instantiate(&info, None).unwrap();
                let values = Values::from_info(&info);
                return (info, model, values);
            }
        }
    }
    panic!("no model {name}");
}
