//! Runs an assembly description and prints a trace: `cargo run --example run_description -- FILE [stop] [every]`.

use powertrain::assembly::{Assembly, Description, NoOverrides};
use std::path::Path;

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let file = args.get(1).ok_or("usage: run_description FILE [stop_time] [print_every]")?;
    let text = std::fs::read_to_string(file).map_err(|e| format!("{file}: {e}"))?;
    let desc = Description::parse(&text, file)?;
    let dir = Path::new(file).parent().unwrap_or(Path::new("."));
    let mut a = Assembly::new(&desc, &NoOverrides, dir)?;
    let stop: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(desc.experiment.stop_time);
    let every: f64 = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(1.0);
    let names: Vec<String> = a.interface().outputs.iter().map(|o| o.name.clone()).collect();
    let mut out = vec![0.0; names.len()];
    let idx = |n: &str| names.iter().position(|x| x == n);
    let show = [
        "engine.speed",
        "gearbox.gear",
        "clutch.slip",
        "vehicle.speed",
        "vehicle.distance",
        "energy.engine_work",
        "energy.balance",
        "control.phase",
    ];
    println!("{:>7} {}", "t", show.join(" | "));
    let h = desc.solver.internal_step;
    let n = (stop / h).round() as usize;
    let start = std::time::Instant::now();
    for i in 1..=n {
        a.step()?;
        if (i as f64 * h / every).fract().abs() < 1e-9 || i == n {
            a.outputs(&mut out);
            let vals: Vec<String> = show
                .iter()
                .map(|s| match idx(s) {
                    Some(k) if s.ends_with("speed") && s.starts_with("engine") => {
                        format!("{:8.1} rpm", out[k] * 30.0 / std::f64::consts::PI)
                    }
                    Some(k) if *s == "vehicle.speed" => format!("{:6.2} km/h", out[k] * 3.6),
                    Some(k) => format!("{:10.3}", out[k]),
                    None => "-".into(),
                })
                .collect();
            println!("{:7.2} {}", i as f64 * h, vals.join(" | "));
        }
    }
    eprintln!("{} steps in {:.3} s wall", n, start.elapsed().as_secs_f64());
    Ok(())
}
