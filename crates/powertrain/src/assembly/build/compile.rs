//! Description → network: the blocks' bodies (flanges joined directly merge into one rigid
//! body), the connections checked and resolved, and every kind placed on the network builder.

use super::super::desc::Description;
use super::super::kinds::{Category, Place, PortKind, Role};
use super::super::signal::Source;
use super::interface::{check_blocks, Checked, Interface};
use super::outputs::N_ENERGY;
use super::step::Events;
use super::{Assembly, Commands, Overrides, SignalRt};
use crate::assembly::links::Links;
use crate::control::Measured;
use crate::elements::NetworkBuilder;
use crate::error::Error;
use crate::solver::{BodyId, Method};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The connections must make the blocks one tree: a block in a part of its own is not driven
/// by anything of the drivetrain (a detached ring of inertias), and a loop of connections
/// closes a kinematic ring that no road closes (a differential connected back to itself); both
/// are refused, at the line of the block or connection.
fn check_graph(desc: &Description) -> Result<(), Error> {
    let n = desc.blocks.len();
    let index = |port: &str| desc.blocks.iter().position(|b| Some(b.name.as_str()) == port.split('.').next());
    let mut parent: Vec<usize> = (0..n).collect();
    let root = find_root;
    for conn in &desc.connections {
        // Unknown blocks and ports are reported when the connections are resolved.
        let (Some(a), Some(b)) = (index(&conn.a), index(&conn.b)) else { continue };
        let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
        if ra == rb {
            return Err(desc.error_at(
                conn.span.clone(),
                &format!(
                    "connection ['{}', '{}'] closes a loop of blocks that no road closes: a drivetrain's \
                     connections form a tree from its sources to its wheels",
                    conn.a, conn.b
                ),
            ));
        }
        parent[ra] = rb;
    }
    // Every connected block must be connected to all the others (the vehicle body and the
    // control block have no ports, and a free-rolling wheel leaves its optional hub open: they
    // act through the road and the signals). The parts that hold a wheel are joined through
    // the road: each drives the vehicle body (an axle driven by a drivetrain of its own, the
    // wheels of an SSP's sub-assembly, each driven at its hub from outside).
    let wheels: Vec<usize> = (0..n).filter(|&i| desc.blocks[i].kind == "wheel").collect();
    for w in wheels.windows(2) {
        let (ra, rb) = (root(&mut parent, w[0]), root(&mut parent, w[1]));
        parent[ra] = rb;
    }
    let connected: Vec<usize> =
        (0..n).filter(|&i| desc.connections.iter().any(|c| index(&c.a) == Some(i) || index(&c.b) == Some(i))).collect();
    let ported = connected;
    let Some(&first) = ported.first() else { return Ok(()) };
    let main = root(&mut parent, first);
    let size = |r: usize, p: &mut Vec<usize>| ported.iter().filter(|&&i| root(p, i) == r).count();
    let main_size = size(main, &mut parent);
    for &i in &ported {
        let r = root(&mut parent, i);
        if r != main {
            // Name a block of the smaller part: that is the one detached.
            let other = size(r, &mut parent);
            let (lone, rest) = if other <= main_size { (i, first) } else { (first, i) };
            return Err(desc.error_at(
                desc.blocks[lone].span.clone(),
                &format!(
                    "block '{}' is not connected to the drivetrain of '{}': its connections make a part of \
                     their own, which nothing of the drivetrain drives",
                    desc.blocks[lone].name, desc.blocks[rest].name
                ),
            ));
        }
    }
    Ok(())
}

/// A port reference "block.port" resolved.
fn resolve(
    desc: &Description,
    checked: &[Checked],
    name: &str,
    span: &std::ops::Range<usize>,
) -> Result<(usize, usize), Error> {
    let (b, p) = name
        .split_once('.')
        .ok_or_else(|| desc.error_at(span.clone(), &format!("'{name}' is not of the form \"block.port\"")))?;
    let bi = checked
        .iter()
        .position(|c| c.block.name == b)
        .ok_or_else(|| desc.error_at(span.clone(), &format!("connection '{name}': there is no block '{b}'")))?;
    let pi = checked[bi].spec.ports.iter().position(|q| q.name == p).ok_or_else(|| {
        let known: Vec<&str> = checked[bi].spec.ports.iter().map(|q| q.name).collect();
        desc.error_at(
            span.clone(),
            &format!(
                "connection '{name}': block '{b}' ({}) has no port '{p}' (ports: {})",
                checked[bi].spec.name,
                known.join(", ")
            ),
        )
    })?;
    Ok((bi, pi))
}

fn local_inertias(c: &Checked) -> Vec<f64> {
    c.spec.inertias.iter().map(|name| c.value(name)).collect()
}

/// The root of `i` in the union–find forest `p` (with path halving).
fn find_root(p: &mut [usize], mut i: usize) -> usize {
    while p[i] != i {
        p[i] = p[p[i]];
        i = p[i];
    }
    i
}

impl Assembly {
    /// Builds the assembly; relative file parameters (tire files) are looked up in `dir`.
    pub fn new(desc: &Description, overrides: &dyn Overrides, dir: &Path) -> Result<Assembly, Error> {
        let read = |file: &str| -> Result<String, String> {
            let path = if Path::new(file).is_absolute() { PathBuf::from(file) } else { dir.join(file) };
            std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))
        };
        Self::with_files(desc, overrides, &read)
    }

    /// Builds the assembly; `read(name)` gives the text of a file the description names.
    pub fn with_files(
        desc: &Description,
        overrides: &dyn Overrides,
        read: &dyn Fn(&str) -> Result<String, String>,
    ) -> Result<Assembly, Error> {
        let mut checked = check_blocks(desc)?;
        let interface = Interface::of(desc)?;
        for c in checked.iter_mut() {
            for (i, p) in c.spec.params.iter().enumerate() {
                if let Some(v) = overrides.real(&format!("{}.{}", c.block.name, p.name)) {
                    c.values[i] = p.check(v).map_err(|e| e.in_block(&c.block.name))?;
                }
            }
            for (i, s) in c.spec.strings.iter().enumerate() {
                if let Some(v) = overrides.string(&format!("{}.{}", c.block.name, s.name)) {
                    c.strings[i] = v;
                }
            }
        }
        // Ports and connections: mass flanges joined directly merge (union–find); ends meet flanges.
        let mut first_body = Vec::with_capacity(checked.len());
        let mut inertias: Vec<f64> = Vec::new();
        let mut body_names: Vec<String> = Vec::new();
        for c in &checked {
            first_body.push(inertias.len());
            for (k, j) in local_inertias(c).into_iter().enumerate() {
                inertias.push(j);
                body_names.push(format!("{}#{k}", c.block.name));
            }
        }
        let mut parent: Vec<usize> = (0..inertias.len()).collect();
        let find = find_root;
        let mut used: BTreeMap<(usize, usize), std::ops::Range<usize>> = BTreeMap::new();
        let mut end_at: BTreeMap<(usize, usize), usize> = BTreeMap::new(); // (block, end) -> local body
        for conn in &desc.connections {
            let a = resolve(desc, &checked, &conn.a, &conn.span)?;
            let b = resolve(desc, &checked, &conn.b, &conn.span)?;
            for (end, name) in [(a, &conn.a), (b, &conn.b)] {
                if let Some(prev) = used.insert(end, conn.span.clone()) {
                    return Err(desc.error_at(
                        conn.span.clone(),
                        &format!(
                            "port '{name}' is connected twice (first on line {})",
                            super::super::desc::line_of(&desc.text, prev.start)
                        ),
                    ));
                }
            }
            let ka = checked[a.0].spec.ports[a.1].kind;
            let kb = checked[b.0].spec.ports[b.1].kind;
            match (ka, kb) {
                (PortKind::Mass(la), PortKind::Mass(lb)) => {
                    let (ra, rb) = (find(&mut parent, first_body[a.0] + la), find(&mut parent, first_body[b.0] + lb));
                    parent[ra] = rb;
                }
                (PortKind::End(e), PortKind::Mass(l)) => {
                    end_at.insert((a.0, e), first_body[b.0] + l);
                }
                (PortKind::Mass(l), PortKind::End(e)) => {
                    end_at.insert((b.0, e), first_body[a.0] + l);
                }
                (PortKind::End(_), PortKind::End(_)) => {
                    return Err(desc.error_at(
                        conn.span.clone(),
                        &format!(
                            "'{}' and '{}' are both compliance ends: a loop of blocks with no mass to integrate \
                             (put an inertia between them)",
                            conn.a, conn.b
                        ),
                    ))
                }
            }
        }
        for (bi, c) in checked.iter().enumerate() {
            for (pi, p) in c.spec.ports.iter().enumerate() {
                if !p.optional && !used.contains_key(&(bi, pi)) {
                    return Err(desc.error_at(
                        c.block.span.clone(),
                        &format!("port '{}.{}' is not connected", c.block.name, p.name),
                    ));
                }
            }
        }
        check_graph(desc)?;
        // One network body per rigid group.
        let mut b = NetworkBuilder::new();
        let mut group_body: BTreeMap<usize, BodyId> = BTreeMap::new();
        let mut body_of = vec![0usize; inertias.len()];
        let mut group_j: BTreeMap<usize, (f64, String)> = BTreeMap::new();
        for i in 0..inertias.len() {
            let r = find(&mut parent, i);
            let e = group_j.entry(r).or_insert((0.0, String::new()));
            e.0 += inertias[i];
            if !e.1.is_empty() {
                e.1.push('+');
            }
            e.1.push_str(&body_names[i]);
        }
        for (r, (j, name)) in &group_j {
            group_body.insert(*r, b.body(name, *j, 0.0, 0.0));
        }
        for i in 0..inertias.len() {
            body_of[i] = group_body[&find(&mut parent, i)];
        }
        let body = |bi: usize, local: usize| body_of[first_body[bi] + local];

        let mut categories: Vec<Option<Category>> = Vec::new();
        let mut controller = None;
        // The vehicle body first: the wheels' tires act between their wheel and it.
        let vehicle_body = checked
            .iter()
            .find(|c| c.spec.name == "vehicle")
            .map(|c| super::super::system_kinds::vehicle_body(&|p: &str| c.value(p), &mut b))
            .transpose()
            .map_err(|e| {
                let vi = checked.iter().position(|c| c.spec.name == "vehicle").expect("a vehicle block");
                desc.error_at(checked[vi].block.span.clone(), &format!("block '{}': {e}", checked[vi].block.name))
            })?;
        let mut wheels_per_axle = [0usize; 3];
        let mut blocks = Vec::with_capacity(checked.len());
        for (bi, c) in checked.iter().enumerate() {
            let bodies: Vec<BodyId> = (0..c.spec.inertias.len()).map(|local| body(bi, local)).collect();
            let n_ends = c.spec.ports.iter().filter(|p| matches!(p.kind, PortKind::End(_))).count();
            let ends: Vec<Option<BodyId>> = (0..n_ends).map(|e| end_at.get(&(bi, e)).map(|&i| body_of[i])).collect();
            let error_at_block = |e: &str| desc.error_at(c.block.span.clone(), e);
            let mut place = Place {
                name: &c.block.name,
                spec: &c.spec,
                values: &c.values,
                strings: &c.strings,
                bodies: &bodies,
                ends: &ends,
                builder: &mut b,
                categories: &mut categories,
                read,
                vehicle: vehicle_body,
                controller: &mut controller,
                wheels_per_axle: &mut wheels_per_axle,
                error_at_block: &error_at_block,
            };
            blocks.push((c.spec.place)(&mut place)?);
        }
        let role = |r: fn(Role) -> bool| blocks.iter().position(|b| r(b.role()));
        let gearbox = role(|r| matches!(r, Role::Gearbox { .. }));
        let control = controller;
        let method = match desc.solver.method.as_str() {
            "implicit" => Method::Implicit { order: desc.solver.order },
            "rk4" => Method::Rk4,
            other => {
                return Err(Error::in_file(
                    &desc.file,
                    format!("[solver] method '{other}' is not \"implicit\" or \"rk4\""),
                ))
            }
        };
        let mut net = b.build(desc.solver.internal_step, method).map_err(|e| Error::in_file(&desc.file, e))?;
        let mut signals = Vec::new();
        let mut n_inputs = 0;
        for (bi, c) in checked.iter().enumerate() {
            for (signal, (def, src)) in c.spec.signals.iter().zip(&c.sources).enumerate() {
                let input = if *src == Source::Input {
                    n_inputs += 1;
                    Some(n_inputs - 1)
                } else {
                    None
                };
                signals.push(SignalRt { block: bi, signal, def: *def, source: *src, input });
            }
        }
        let stored0 = Vec::new();
        let mut a = Assembly {
            name: desc.name.clone(),
            net: {
                net.settle_modes();
                net
            },
            blocks,
            inputs: interface.inputs.iter().map(|i| i.start).collect(),
            signals,
            control,
            external: Commands::default(),
            external_control: false,
            commands: Commands::default(),
            gearbox,
            wheels_per_axle,
            links: Links::default(),
            acceleration: 0.0,
            rates: Measured::default(),
            comm: super::super::comm::Comm::default(),
            out_blocks: Vec::new(),
            output_block: Vec::new(),
            categories,
            events: Events::new(),
            watched: vec![0; checked.len()],
            block_names: checked.iter().map(|c| c.block.name.clone()).collect(),
            stored0,
            kinetic0: 0.0,
            interface,
        };
        a.links = Links::of(&a.blocks);
        (a.out_blocks, a.output_block) = a.output_layout();
        if a.output_block.len() + N_ENERGY != a.interface.outputs.len() {
            return Err(Error::Other(format!(
                "internal error: the blocks give {} outputs, the interface declares {}",
                a.output_block.len() + N_ENERGY,
                a.interface.outputs.len()
            )));
        }
        a.comm = super::super::comm::Comm::new(a.interface.outputs.len(), a.blocks.len());
        a.apply_signals(0.0);
        a.net.settle_modes();
        a.reset_energy_baseline();
        Ok(a)
    }
}
