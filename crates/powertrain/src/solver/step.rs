//! Advancing a network by one internal step: the evaluation of every element (and of its
//! Jacobian), the friction couplings' modes at step boundaries with their lock-up impacts, the
//! extrapolated linearly implicit Euler step with its kept, factorised Jacobian, and RK4 (see the
//! module documentation of [`crate::solver`]).

use super::coupling::{Coupling, Mode};
use super::element::{BlockElement, ElemEval, ElemJac, ElemState, Element, ElementId, ElementPhysics};
use super::network::{Method, Network};
use super::sparse::SparseLu;
use serde::{Deserialize, Serialize};

/// Internal steps for which the implicit method keeps a Jacobian and its factorised matrices
/// (see the module documentation).
pub const JACOBIAN_REUSE: usize = 8;

/// What a kept Jacobian depends on discretely, per coupling: a change of any (a lock, a
/// breakaway, a gear or lock selection, a reversal of the power flow through a lossy mesh)
/// makes the next step compute it anew.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(super) struct CouplingKey {
    mode: Mode,
    gains: [f64; 3],
    flow: f64,
}

impl CouplingKey {
    pub(super) fn of(c: &Coupling) -> CouplingKey {
        CouplingKey { mode: c.mode, gains: c.ports.gain, flow: c.flow() }
    }
}

/// The element Jacobians the implicit steps use, the step they were factorised for and how
/// many more steps may use them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct FrozenJacobian {
    pub(super) jac: Vec<ElemJac>,
    pub(super) h: f64,
    pub(super) left: usize,
    pub(super) key: Vec<CouplingKey>,
}

/// How an element's own state enters a substep of an extrapolation column (substep hs, W the
/// elimination weight 1/(1 − hs·J_xx)): it pushes the body equations by `push_k·ẋ` and moves by
/// `gain·(ẋ + Σ pull_k·Δω_k)`.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct StateCoupling {
    /// Position of the element's state in y.
    x: usize,
    n: usize,
    body: [usize; 3],
    /// hs²·J_wx,k·W
    push: [f64; 3],
    /// J_xw,k
    pull: [f64; 3],
    /// hs·W
    gain: f64,
}

/// Whether a Jacobian factorised for the step `kept` serves the step `h`: the same step up to
/// rounding. A master that passes `(t + h) − t` (libcosim's integer-nanosecond clock) gives a
/// step that differs from h in its last bits from one step to the next, and a standalone block
/// cuts it into n equal substeps; (I − h'·J) for such an h' differs from (I − h·J) by far less
/// than a Jacobian kept over [`JACOBIAN_REUSE`] steps does.
fn same_step(kept: f64, h: f64) -> bool {
    (kept - h).abs() <= 1e-9 * h
}

/// Substeps of a step within which a coupling changes mode (see [`Network::step`]).
pub const EVENT_SUBSTEPS: usize = 4;

/// The largest extrapolation order offered.
pub const MAX_ORDER: usize = 6;

#[derive(Clone, Debug)]
pub(super) struct Workspace {
    pub(super) lus: Vec<SparseLu>,
    pub(super) stamp: Vec<[[usize; 3]; 3]>,
    pub(super) diag: Vec<usize>,
    /// The Jacobian the implicit steps use, kept over steps (see [`JACOBIAN_REUSE`]).
    pub(super) frozen: FrozenJacobian,
    /// Whether `lus` hold the factorised matrices of `frozen` (not after a restored state).
    pub(super) factored: bool,
    pub(super) table: Vec<Vec<f64>>,
    pub(super) y0: Vec<f64>,
    pub(super) yk: Vec<f64>,
    pub(super) f: Vec<f64>,
    /// f at the start of the step (implicit method): every extrapolation column's first
    /// substep starts there.
    pub(super) f0: Vec<f64>,
    /// 1/(1 − hs·J_xx) of every element (0 without a state), column after column.
    pub(super) wgt: Vec<f64>,
    /// The elements with a state of their own (the kinds never change).
    pub(super) with_state: Vec<usize>,
    /// Per extrapolation column, the elements with a state and their couplings to the bodies
    /// in the substeps, from the kept Jacobian (built with the column matrices).
    pub(super) state_couplings: Vec<Vec<StateCoupling>>,
    pub(super) rhs: Vec<f64>,
    pub(super) k1: Vec<f64>,
    pub(super) k2: Vec<f64>,
    pub(super) k3: Vec<f64>,
    pub(super) k4: Vec<f64>,
    pub(super) power_start: Vec<f64>,
    /// Each element's power at the half step of the two-substep column (implicit, order ≥ 2).
    pub(super) power_mid: Vec<f64>,
    /// The rate of every body's speed over the last step (see [`Network::step_rate`]).
    pub(super) rate: Vec<f64>,
}

impl<B: BlockElement> Network<B> {
    /// Re-evaluates coupling modes and lock-up impacts after inputs changed (engagement, gear).
    /// Called automatically at every step; call it after setting couplings between steps when
    /// the new state should be visible before the next step.
    pub fn settle_modes(&mut self) {
        let nb = self.bodies.len();
        let mut locked: Option<ElementId> = None;
        for e in 0..self.elements.len() {
            let Element::Coupling(c) = &mut self.elements[e] else { continue };
            let (w, rest) = self.y.split_at_mut(nb);
            let rate = c.ports.rate(w);
            if c.update_mode_at_step_start(w, rate, &mut rest[nb + e], &self.inv_inertia, self.step, self.method) {
                self.y[2 * nb + e] = 0.0;
                locked.get_or_insert(e);
            }
        }
        if let Some(e) = locked {
            self.lock_impact(e, 0.0);
        }
    }

    /// The impact of a lock-up: the smallest change of the body speeds, in the kinetic-energy
    /// metric, that brings every stuck coupling's rate to zero — a perfectly inelastic impact of
    /// each rigid cluster, conserving its momentum. Computed by cyclic projections onto one
    /// stuck coupling at a time, which converge to the projection onto all of them; the energy
    /// the impact dissipates is booked to `booked_to` (the coupling that locked).
    ///
    /// `within`: the length of the step the impact ends (0 for an impact at a step's start).
    /// A slip that reversed within a step locks at its end, but the step has already moved the
    /// positions with the overshooting speeds; they are moved as the step's position update
    /// φ += h·ω would have with the speeds after the impact (φ += h·Δω), so that, e.g., a
    /// vehicle braked to a stop does not roll back by the overshoot. Positions only: the
    /// elements' own states (twists, deflections) and so the energies are not touched.
    fn lock_impact(&mut self, booked_to: ElementId, within: f64) {
        let nb = self.bodies.len();
        let before = self.kinetic_energy();
        self.ws.rhs[..nb].copy_from_slice(&self.y[..nb]);
        let scale = self.y[..nb].iter().fold(1.0_f64, |m, w| m.max(w.abs()));
        for _sweep in 0..200 {
            let mut worst: f64 = 0.0;
            for e in 0..self.elements.len() {
                let Element::Coupling(c) = &self.elements[e] else { continue };
                if c.mode != Mode::Stuck {
                    continue;
                }
                let p = c.ports;
                let rate = p.rate(&self.y[..nb]);
                let inv = p.inverse_inertia(&self.inv_inertia);
                if inv <= 0.0 || rate == 0.0 {
                    continue;
                }
                worst = worst.max(rate.abs());
                let impulse = rate / inv;
                for k in 0..p.n {
                    let b = p.body[k];
                    self.y[b] -= p.gain[k] * impulse / self.inertia[b];
                }
            }
            if worst <= 1e-14 * scale {
                break;
            }
        }
        self.impulse_loss[booked_to] += (before - self.kinetic_energy()).max(0.0);
        if within > 0.0 {
            for b in 0..nb {
                self.y[nb + b] += within * (self.y[b] - self.ws.rhs[b]);
            }
        }
    }

    /// Evaluates f(y) into `f` and, with `power`, each element's power (no allocation); with
    /// `jac`, also every element's Jacobian (from the same evaluation).
    #[inline(always)]
    fn evaluate(
        elements: &[Element<B>],
        inv_inertia: &[f64],
        time: f64,
        y: &[f64],
        f: &mut [f64],
        mut power: Option<&mut [f64]>,
        mut jac: Option<&mut [ElemJac]>,
    ) {
        let nb = inv_inertia.len();
        let (w, rest) = y.split_at(nb);
        let (phi, x) = rest.split_at(nb);
        let (fw, rest) = f.split_at_mut(nb);
        let (fphi, fx) = rest.split_at_mut(nb);
        fw.iter_mut().for_each(|v| *v = 0.0);
        for (e, el) in elements.iter().enumerate() {
            // A free coupling (open clutch, released brake, unlocked differential) applies
            // nothing and has no Jacobian: its evaluation would add zeros.
            if let Element::Coupling(c) = el {
                if c.mode == Mode::Free {
                    if let Some(jac) = jac.as_deref_mut() {
                        jac[e] = ElemJac::default();
                    }
                    if let Some(power) = power.as_deref_mut() {
                        power[e] = 0.0;
                    }
                    fx[e] = 0.0;
                    continue;
                }
            }
            let s = ElemState { w, phi, x: x[e], time };
            let mut out = ElemEval::default();
            let (p, has_state) = match jac.as_deref_mut() {
                Some(jac) => {
                    let j = &mut jac[e];
                    *j = ElemJac::default();
                    el.eval_jacobian_ports(&s, &mut out, j)
                }
                None => el.eval_ports(&s, &mut out),
            };
            for k in 0..p.n {
                fw[p.body[k]] += out.torque[k];
            }
            if let Some(power) = power.as_deref_mut() {
                let mut pw = 0.0;
                for k in 0..p.n {
                    pw += out.torque[k] * w[p.body[k]];
                }
                power[e] = pw;
            }
            fx[e] = if has_state { out.dx } else { 0.0 };
        }
        fw.iter_mut().zip(inv_inertia).for_each(|(v, inv)| *v *= inv);
        fphi.copy_from_slice(w);
    }

    /// Evaluates f(y) into `f` and each element's power into `power` (no allocation).
    ///
    /// Kept out of line: the compiler inlines it into the step of the generic network, and
    /// there the vehicle6x6 benchmark runs 0.5 % more instructions (callgrind).
    #[inline(never)]
    fn derivatives(
        elements: &[Element<B>],
        inv_inertia: &[f64],
        time: f64,
        y: &[f64],
        f: &mut [f64],
        power: &mut [f64],
    ) {
        Self::evaluate(elements, inv_inertia, time, y, f, Some(power), None)
    }

    /// Advances the network by one internal step.
    ///
    /// When a coupling changes mode within the step (a slip reverses, a stuck coupling's
    /// holding torque exceeds its capacity), the step is done again from its start as
    /// [`EVENT_SUBSTEPS`] equal substeps, so that the lock or breakaway happens within h/4 of
    /// its instant instead of at the end of the step: the stick/slip events during a clutch
    /// engagement otherwise dominate the error of larger steps.
    pub fn step(&mut self) -> Result<(), crate::Error> {
        let time = self.time;
        self.step_refined(EVENT_SUBSTEPS).map_err(|why| crate::Error::Step { time, why })
    }

    fn step_refined(&mut self, refine: usize) -> Result<(), String> {
        self.settle_modes();
        for el in &mut self.elements {
            el.prepare();
        }
        let h = self.step;
        let ns = self.y.len();
        let nb = self.bodies.len();
        // The state at the start: f (the first substep of every extrapolation column, RK4's k1),
        // the power for the work trapezoid and, for the implicit method, the Jacobians.
        match self.method {
            Method::Implicit { order } => {
                if self.ws.frozen.left > 0 && same_step(self.ws.frozen.h, h) && self.coupling_keys_match() {
                    // The kept Jacobian (factorised again if the state was restored).
                    if !self.ws.factored {
                        self.factor_columns(h, order)?;
                    }
                    self.ws.frozen.left -= 1;
                    let ws = &mut self.ws;
                    // The power at the start only serves the trapezoid rule (order 1).
                    let power = (order < 2).then_some(&mut ws.power_start[..]);
                    Self::evaluate(&self.elements, &self.inv_inertia, self.time, &self.y, &mut ws.f0, power, None);
                } else {
                    let ws = &mut self.ws;
                    let power = (order < 2).then_some(&mut ws.power_start[..]);
                    Self::evaluate(
                        &self.elements,
                        &self.inv_inertia,
                        self.time,
                        &self.y,
                        &mut ws.f0,
                        power,
                        Some(&mut ws.frozen.jac),
                    );
                    ws.frozen.h = h;
                    ws.frozen.left = 0;
                    ws.frozen.key.clear();
                    for el in &self.elements {
                        if let Element::Coupling(c) = el {
                            ws.frozen.key.push(CouplingKey::of(c));
                        }
                    }
                    self.factor_columns(h, order)?;
                    self.ws.frozen.left = self.jacobian_reuse - 1;
                }
                self.implicit_step(h, order)?
            }
            Method::Rk4 => {
                let ws = &mut self.ws;
                Self::derivatives(
                    &self.elements,
                    &self.inv_inertia,
                    self.time,
                    &self.y,
                    &mut ws.k1,
                    &mut ws.power_start,
                );
                self.rk4_step(h)
            }
        }
        if refine > 1 && self.y.iter().all(|v| v.is_finite()) && self.event_within() {
            self.y.copy_from_slice(&self.ws.y0);
            let big = self.step;
            self.step = big / refine as f64;
            let mut r = Ok(());
            for _ in 0..refine {
                r = self.step_refined(0);
                if r.is_err() {
                    break;
                }
            }
            self.step = big;
            return r;
        }
        // Work over the step with the modes the step used: the midpoint rule at the half-step
        // state of the two-substep column (an evaluation the step has made anyway), else the
        // trapezoid rule with an evaluation at the end.
        match self.method {
            Method::Implicit { order } if order >= 2 => {
                let ws = &self.ws;
                for e in 0..self.elements.len() {
                    self.work[e] += h * ws.power_mid[e];
                }
            }
            _ => {
                let ws = &mut self.ws;
                Self::derivatives(
                    &self.elements,
                    &self.inv_inertia,
                    self.time + h,
                    &self.y,
                    &mut ws.f,
                    &mut self.power,
                );
                for e in 0..self.elements.len() {
                    self.work[e] += 0.5 * h * (ws.power_start[e] + self.power[e]);
                }
                ws.rate.copy_from_slice(&ws.f[..nb]);
            }
        }
        if self.y[..ns].iter().any(|v| !v.is_finite()) {
            return Err(format!("the state became non-finite at t = {:.6} s", self.time + h));
        }
        self.time += h;
        // Slip that reversed within the step locks the coupling (Karnopp).
        let mut locked: Option<ElementId> = None;
        for e in 0..self.elements.len() {
            let Element::Coupling(c) = &mut self.elements[e] else { continue };
            let rate = c.ports.rate(&self.y[..nb]);
            if c.check_lock_at_step_end(rate) {
                self.y[2 * nb + e] = 0.0;
                locked.get_or_insert(e);
            }
        }
        if let Some(e) = locked {
            self.lock_impact(e, h);
        }
        Ok(())
    }

    /// Whether a coupling changes mode within the step just computed (in `y`, from `ws.y0`): a
    /// slip that reverses, or a stuck coupling whose holding torque exceeds its capacity.
    fn event_within(&self) -> bool {
        let nb = self.bodies.len();
        self.elements.iter().enumerate().any(|(e, el)| {
            let Element::Coupling(c) = el else { return false };
            let rate = c.ports.rate(&self.y[..nb]);
            match c.mode {
                Mode::SlipForward => rate <= 0.0 && c.static_limit > 0.0,
                Mode::SlipBackward => rate >= 0.0 && c.static_limit > 0.0,
                Mode::Stuck => c.holding_torque(rate, self.y[2 * nb + e]).abs() > c.static_limit,
                Mode::Free => false,
            }
        })
    }

    /// Whether every coupling is in the mode, with the gains and the power flow, that the kept
    /// Jacobian was computed with.
    fn coupling_keys_match(&self) -> bool {
        let mut keys = self.ws.frozen.key.iter();
        for el in &self.elements {
            if let Element::Coupling(c) = el {
                if keys.next() != Some(&CouplingKey::of(c)) {
                    return false;
                }
            }
        }
        keys.next().is_none()
    }

    /// The matrices of the extrapolation columns (substeps h/(j + 1)) from the kept element
    /// Jacobians, factorised; the elimination weights W_e of every column.
    #[allow(clippy::needless_range_loop, reason = "Jacobian rows and columns are indexed together with the stamp")]
    fn factor_columns(&mut self, h: f64, order: usize) -> Result<(), String> {
        self.ws.factored = false;
        let nb = self.bodies.len();
        let Workspace { lus, stamp, diag, frozen, wgt, with_state, state_couplings, .. } = &mut self.ws;
        let jac = &frozen.jac;
        // W_e = 1/(1 − hs·J_xx) of every element with a state, for every column.
        let ne = self.elements.len();
        state_couplings.resize_with(order, Vec::new);
        for (j, w) in wgt.chunks_exact_mut(ne).take(order).enumerate() {
            let hs = h / (j + 1) as f64;
            w.iter_mut().for_each(|x| *x = 0.0);
            let column = &mut state_couplings[j];
            column.clear();
            for &e in with_state.iter() {
                w[e] = 1.0 / (1.0 - hs * jac[e].xx);
                let p = self.elements[e].ports();
                let mut c =
                    StateCoupling { x: 2 * nb + e, n: p.n, body: p.body, gain: hs * w[e], ..StateCoupling::default() };
                for k in 0..p.n {
                    c.push[k] = hs * hs * jac[e].wx[k] * w[e];
                    c.pull[k] = jac[e].xw[k];
                }
                column.push(c);
            }
        }
        // The body matrix of every column (substep hs = h/(j + 1)), stamped in one pass over
        // the elements.
        for lu in &mut lus[..order] {
            lu.clear();
            for b in 0..nb {
                lu.add_at(diag[b], self.inertia[b]);
            }
        }
        for (e, el) in self.elements.iter().enumerate() {
            let p = el.ports();
            let jac = &jac[e];
            for (j, lu) in lus[..order].iter_mut().enumerate() {
                let hs = h / (j + 1) as f64;
                let wgt = wgt[j * ne + e];
                for k in 0..p.n {
                    for l in 0..p.n {
                        let a = jac.ww[k][l] + hs * jac.wx[k] * wgt * jac.xw[l];
                        if a != 0.0 {
                            lu.add_at(stamp[e][k][l], -hs * a);
                        }
                    }
                }
            }
        }
        // Factor the columns' matrices, two at a time.
        for pair in lus[..order].chunks_mut(2) {
            let r = match pair {
                [a, b] => SparseLu::factor_pair(a, b),
                [a] => a.factor(),
                _ => Ok(()),
            };
            if r.is_err() {
                frozen.left = 0;
                return r;
            }
        }
        self.ws.factored = true;
        Ok(())
    }

    /// The extrapolated linearly implicit Euler step from `y` with `ws.f0` = f(y), the kept
    /// Jacobians and their factorised column matrices.
    fn implicit_step(&mut self, h: f64, order: usize) -> Result<(), String> {
        let nb = self.bodies.len();
        let Workspace { lus, table, y0, yk, f, f0, rhs, k2, state_couplings, power_mid, rate, .. } = &mut self.ws;
        y0.copy_from_slice(&self.y);
        for j in 0..order {
            let n_sub = (j + 1) as f64;
            let hs = h / n_sub;
            // n_sub linearly implicit Euler substeps from y0; the first one from f0 = f(y0).
            yk.copy_from_slice(y0);
            for i in 0..(j + 1) {
                let fk: &[f64] = if i == 0 {
                    f0
                } else if j == 1 {
                    // The half step of the two-substep column: its power integrates the work
                    // (midpoint rule), its rates are the step's.
                    Self::derivatives(&self.elements, &self.inv_inertia, self.time, yk, f, power_mid);
                    rate.copy_from_slice(&f[..nb]);
                    f
                } else {
                    Self::derivatives(&self.elements, &self.inv_inertia, self.time, yk, f, k2);
                    f
                };
                for b in 0..nb {
                    rhs[b] = hs * fk[b] * self.inertia[b];
                }
                let column = &state_couplings[j];
                for c in column {
                    let dx = fk[c.x];
                    for k in 0..c.n {
                        rhs[c.body[k]] += c.push[k] * dx;
                    }
                }
                lus[j].solve(rhs);
                for c in column {
                    let mut coupled = fk[c.x];
                    for k in 0..c.n {
                        coupled += c.pull[k] * rhs[c.body[k]];
                    }
                    yk[c.x] += c.gain * coupled;
                }
                for b in 0..nb {
                    let dw = rhs[b];
                    yk[nb + b] += hs * (yk[b] + dw);
                    yk[b] += dw;
                }
            }
            table[j].copy_from_slice(yk);
            // Aitken–Neville: the error of implicit Euler is a series in h, n_j = j + 1.
            for k in (0..j).rev() {
                // 1/(n_j/n_k − 1), multiplied rather than divided by (exactly 1 for order 2).
                let c = 1.0 / ((j + 1) as f64 / (k + 1) as f64 - 1.0);
                let (lo, hi) = table.split_at_mut(k + 1);
                let (tk, tk1) = (&mut lo[k], &hi[0]);
                for (a, &b) in tk.iter_mut().zip(tk1.iter()) {
                    *a = b + (b - *a) * c;
                }
            }
            // table[0] now holds the value extrapolated from all j + 1 substep counts.
        }
        self.y.copy_from_slice(&table[0]);
        Ok(())
    }

    fn rk4_step(&mut self, h: f64) {
        let ns = self.y.len();
        let t = self.time;
        let ws = &mut self.ws;
        ws.y0.copy_from_slice(&self.y);
        // k1 = f(y0) was evaluated at the start of the step.
        for i in 0..ns {
            ws.yk[i] = ws.y0[i] + 0.5 * h * ws.k1[i];
        }
        Self::derivatives(&self.elements, &self.inv_inertia, t + 0.5 * h, &ws.yk, &mut ws.k2, &mut ws.f);
        for i in 0..ns {
            ws.yk[i] = ws.y0[i] + 0.5 * h * ws.k2[i];
        }
        Self::derivatives(&self.elements, &self.inv_inertia, t + 0.5 * h, &ws.yk, &mut ws.k3, &mut ws.f);
        for i in 0..ns {
            ws.yk[i] = ws.y0[i] + h * ws.k3[i];
        }
        Self::derivatives(&self.elements, &self.inv_inertia, t + h, &ws.yk, &mut ws.k4, &mut ws.f);
        for i in 0..ns {
            self.y[i] = ws.y0[i] + h / 6.0 * (ws.k1[i] + 2.0 * ws.k2[i] + 2.0 * ws.k3[i] + ws.k4[i]);
        }
    }
}
