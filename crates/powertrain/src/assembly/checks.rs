//! Checks of a description that builds but would not behave as the real drivetrain does: they
//! give warnings, not errors, since a user may want exactly that (a clutch test rig, a worn
//! clutch).
//!
//! - **Clutch reserve.** A clutch whose kinetic torque capacity at full engagement,
//!   μ_k·F_max·r·N (clutch.rs), is below the peak full-load torque of the description's
//!   engine slips at full throttle in every gear: the engine is held at the speed where its
//!   torque falls to the capacity and the clutch burns the difference. Truck clutches carry a
//!   reserve of 1.3-1.5 over the engine's peak torque, so that a worn clutch still holds.

use super::build::Interface;
use super::desc::Description;
use crate::clutch::{self, ClutchParams};
use crate::engine;
use crate::error::Error;

/// The description's warnings, each naming the file, the line and the block.
pub fn warnings(desc: &Description) -> Result<Vec<String>, Error> {
    let interface = Interface::of(desc)?;
    let value = |block: &str, param: &str| {
        let name = format!("{block}.{param}");
        interface.params.iter().find(|p| p.name == name).map(|p| p.value)
    };
    // The peak of each engine's full-load curve.
    let engines: Vec<(&str, f64)> = desc
        .blocks
        .iter()
        .filter(|b| b.kind == "engine")
        .map(|b| {
            let peak = (1..=engine::N_TABLE)
                .filter_map(|i| value(&b.name, &format!("full_load.torque[{i}]")))
                .fold(f64::NEG_INFINITY, f64::max);
            (b.name.as_str(), peak)
        })
        .collect();
    let mut out = Vec::new();
    for b in desc.blocks.iter().filter(|b| b.kind == "clutch") {
        if clutch::PARAMS.iter().any(|p| value(&b.name, p.name).is_none()) {
            continue;
        }
        let p = ClutchParams::from_lookup(|n| value(&b.name, n).unwrap_or(f64::NAN))
            .map_err(|e| desc.error_at(b.span.clone(), &e.to_string()))?;
        let (_, kinetic) = p.capacity(1.0);
        for &(engine, peak) in &engines {
            if kinetic < peak {
                let needed = p.f_max * peak / kinetic;
                out.push(
                    desc.error_at(
                        b.span.clone(),
                        &format!(
                        "block '{}': kinetic capacity μ_k·F_max·r·N = {kinetic:.0} N·m at full engagement is below \
                         the {peak:.0} N·m peak torque of engine '{engine}': the clutch slips at full throttle \
                         (F_max ≥ {needed:.0} N holds it; truck clutches carry 1.3-1.5 times the peak)",
                        b.name
                    ),
                    )
                    .to_string(),
                );
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn truck(f_max: f64) -> Description {
        let text = format!(
            "name = \"t\"\nconnect = [[\"engine.flange\", \"clutch.in\"], [\"clutch.out\", \"J.a\"]]\n\
             [blocks.engine]\ntype = \"engine\"\n\
             [blocks.clutch]\ntype = \"clutch\"\nF_max = {f_max}\n\
             [blocks.J]\ntype = \"inertia\"\n"
        );
        Description::parse(&text, "t.toml").unwrap()
    }

    #[test]
    fn a_clutch_below_the_engines_peak_torque_is_named_with_its_numbers() {
        // Defaults: r = (0.215 + 0.125)/2 = 0.17 m, N = 2, μ_k = 0.27; the engine's peak is the
        // highest point of its full-load table.
        let peak = engine::EngineMap::default_truck().full_load.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        let kinetic_22 = 0.27 * 22000.0 * 0.17 * 2.0;
        assert!(kinetic_22 < peak, "the example needs a clutch below the peak ({kinetic_22} vs {peak})");
        let w = warnings(&truck(22000.0)).unwrap();
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].starts_with("t.toml:5: block 'clutch'"), "{}", w[0]);
        assert!(w[0].contains(&format!("{kinetic_22:.0} N·m")) && w[0].contains(&format!("{peak:.0} N·m")), "{}", w[0]);
        let needed = 22000.0 * peak / kinetic_22;
        assert!(w[0].contains(&format!("F_max ≥ {needed:.0} N")), "{}", w[0]);
        // Just above the needed clamp force: no warning.
        assert!(warnings(&truck(needed * 1.001)).unwrap().is_empty());
    }
}
