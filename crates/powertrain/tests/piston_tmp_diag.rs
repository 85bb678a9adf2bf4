use powertrain::dynamometer::{DynoParams, Dynamometer};
use powertrain::engine::{EngineMap, RPM};
use powertrain::piston::{PistonConfig, PistonEngine};
use powertrain::Method;
#[test]
fn diag() {
    let mut map = EngineMap::default_truck();
    for p in map.full_load.iter_mut() { p.1 = 2000.0; }
    for p in map.motoring.iter_mut() { p.1 = -150.0; }
    let mut cfg = PistonConfig::default_v8();
    cfg.engine = map.clone();
    let e = PistonEngine::new(&cfg, 1000.0*RPM, 5e-5, Method::Implicit{order:2}).unwrap();
    let mut d = Dynamometer::new(e, DynoParams { window_cycles: 4.0, tolerance: 2e-4, max_time: 20.0, ..DynoParams::default() }).unwrap();
    for (rpm, u) in [(1000.0, 1.0), (1800.0, 0.5), (1800.0, 1.0), (1300.0, 0.0)] {
        let w = rpm * RPM;
        let (t, _) = d.run_to_steady(w, u).unwrap();
        let target = map.torque(w, u);
        let els: Vec<usize> = std::iter::once(d.engine().damper_element()).chain(d.engine().section_elements().iter().copied()).collect();
        let net = d.engine().network();
        let w0: Vec<f64> = els.iter().map(|&e| net.work(e) + 0.0).collect();
        let s0: Vec<f64> = els.iter().map(|&e| net.stored_energy(e)).collect();
        let t0 = d.time();
        // angle-mean of cylinder torque sum: accumulate sum T dphi_throw
        let mut acc_cyl = 0.0; let mut acc_load = 0.0; let mut acc_tw = 0.0;
        let m = d.run_for(4.0*4.0*std::f64::consts::PI/w, u).unwrap();
        let _ = (&mut acc_cyl, &mut acc_load, &mut acc_tw);
        let dt = d.time() - t0;
        let net = d.engine().network();
        let diss: Vec<f64> = els.iter().enumerate().map(|(i,&e)| net.dissipated(e, s0[i]) - (-w0[i] - 0.0)).collect();
        let p_diss: f64 = diss.iter().sum::<f64>() / dt;
        println!("{rpm} rpm u {u}: {:+.3} %  measured {t:.2} / {:.2}, damping power {p_diss:.1} W -> {:.2} N·m; per element {:?}", 100.0*(t-target)/target, m.torque, p_diss/w, diss.iter().map(|x| x/dt).collect::<Vec<_>>());
    }
}
