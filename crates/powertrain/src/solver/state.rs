//! Saved simulation states: what evolves in a [`Network`], as bytes that restore it bit for bit,
//! and the framing every saved payload of the library uses (the objects that hold more than a
//! network frame their own states with [`encode`] and [`decode`]).
//!
//! A saved state is restored into an object *built from the same parameters* (an FMU rebuilds
//! it from its parameter values, as at initialization): the structure — bodies, inertias,
//! element kinds and the bodies they act on, solver method, preallocated buffers — comes from
//! the build; the bytes carry everything that changes while it runs: time, internal step, the
//! state vector y, the energy accumulators and every element (coupling modes and capacities,
//! engaged gear gains, throttles, tire loads, …). The solver workspace is not saved: every
//! buffer in it is overwritten before it is read in each step, so a restored network continues
//! exactly as the original.
//!
//! ## Byte format
//! Every payload is framed by [`encode`]: a 4-byte tag naming what it is, a `u16` format
//! version ([`VERSION`]), a `u32` payload length (all little-endian) and the payload in
//! postcard (serde's compact binary format; f64 as its 8 IEEE-754 bytes). [`decode`] refuses
//! another tag or version, a length that does not match (truncation) and bytes postcard cannot
//! read or leaves over; restoring then checks the decoded state against the built object
//! (vector lengths, element kinds and port bodies), so damaged bytes give an error, never a
//! panic later in a step.

use super::element::{BlockElement, Element, ElementPhysics};
use super::network::Network;
use super::step::{FrozenJacobian, JACOBIAN_REUSE};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

/// Format version of every payload framed by [`encode`]; bump it when a saved struct changes.
///
/// 10: a saved assembly carries its energy-audit references (the initial equilibrium on a
/// slope takes them again at the start).
///
/// 9: the engine element holds its running state and stall parameters, the commands the
/// starter, and a vehicle's network an odometer element.
///
/// 8: the control block's state machine keeps its hill hold, throttle, clutch-lock and
/// shift-opening state, and an assembly the rates of all the control block measures
/// (`control::Measured`; version 7 had the engine and vehicle speeds' only).
///
/// 7: `ControlParams::n_gears` (in a saved `Controller`) is an f64 like every parameter field
/// (version 6 held it as an i32).
///
/// 6: the network's element enum holds the block elements in one variant (`Element::Block`),
/// so an element's serialized form changed (version 5 held them as variants of their own).
pub const VERSION: u16 = 11;
const FRAME: usize = 4 + 2 + 4;

/// Writes `value` framed with `tag`, [`VERSION`] and its length.
pub fn encode<T: Serialize>(tag: &[u8; 4], value: &T, out: &mut Vec<u8>) -> Result<(), String> {
    let payload = postcard::to_stdvec(value).map_err(|e| format!("cannot encode the {} state: {e}", show_tag(tag)))?;
    let len = u32::try_from(payload.len()).map_err(|_| format!("the {} state is too large", show_tag(tag)))?;
    out.extend_from_slice(tag);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&len.to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(())
}

/// Reads a value written by [`encode`] with the same `tag`; `bytes` must be exactly one frame.
pub fn decode<T: DeserializeOwned>(tag: &[u8; 4], bytes: &[u8]) -> Result<T, String> {
    let what = show_tag(tag);
    if bytes.len() < FRAME {
        return Err(format!("the {what} state is truncated ({} bytes)", bytes.len()));
    }
    if &bytes[..4] != tag {
        return Err(format!("the bytes are not a {what} state (tag {:?})", show_tag(&bytes[..4].try_into().unwrap())));
    }
    let version = u16::from_le_bytes([bytes[4], bytes[5]]);
    if version != VERSION {
        return Err(format!("the {what} state has format version {version}; this library reads version {VERSION}"));
    }
    let len = u32::from_le_bytes(bytes[6..10].try_into().unwrap()) as usize;
    let payload = &bytes[FRAME..];
    if payload.len() != len {
        return Err(format!(
            "the {what} state declares {len} bytes but {} follow (truncated or damaged)",
            payload.len()
        ));
    }
    let (value, rest) =
        postcard::take_from_bytes::<T>(payload).map_err(|e| format!("the {what} state is damaged: {e}"))?;
    if !rest.is_empty() {
        return Err(format!("the {what} state is damaged: {} bytes left over", rest.len()));
    }
    Ok(value)
}

fn show_tag(tag: &[u8; 4]) -> String {
    tag.iter().map(|&b| if b.is_ascii_graphic() { b as char } else { '?' }).collect()
}

/// What evolves in a network (see the module documentation).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct NetworkState<B> {
    time: f64,
    step: f64,
    pub(super) y: Vec<f64>,
    pub(super) work: Vec<f64>,
    pub(super) impulse_loss: Vec<f64>,
    power: Vec<f64>,
    pub(super) elements: Vec<Element<B>>,
    /// The Jacobian the implicit method keeps over steps (step.rs).
    frozen: FrozenJacobian,
}

impl<B> Default for NetworkState<B> {
    fn default() -> Self {
        NetworkState {
            time: 0.0,
            step: 0.0,
            y: Vec::new(),
            work: Vec::new(),
            impulse_loss: Vec::new(),
            power: Vec::new(),
            elements: Vec::new(),
            frozen: FrozenJacobian::default(),
        }
    }
}

impl<B: BlockElement> Network<B> {
    /// The dynamic state (to embed in a larger saved state).
    pub fn state(&self) -> NetworkState<B> {
        NetworkState {
            time: self.time,
            step: self.step,
            y: self.y.clone(),
            work: self.work.clone(),
            impulse_loss: self.impulse_loss.clone(),
            power: self.power.clone(),
            elements: self.elements.clone(),
            frozen: self.ws.frozen.clone(),
        }
    }

    /// Restores a state taken from a network of the same structure; checks it first and changes
    /// nothing on error.
    pub fn set_state(&mut self, s: NetworkState<B>) -> Result<(), String> {
        self.check_state(&s)?;
        self.time = s.time;
        self.step = s.step;
        self.y = s.y;
        self.work = s.work;
        self.impulse_loss = s.impulse_loss;
        self.power = s.power;
        // Element by element, as a checkpoint is restored: what is code rather than state (a
        // speed law's function) stays the built network's.
        for (d, e) in self.elements.iter_mut().zip(&s.elements) {
            d.copy_state_from(e);
        }
        self.ws.frozen = s.frozen;
        self.ws.factored = false;
        Ok(())
    }

    /// Checks that `s` is a state of a network of this one's structure.
    pub fn check_state(&self, s: &NetworkState<B>) -> Result<(), String> {
        let (nb, ne) = (self.n_bodies(), self.n_elements());
        let expect = |what: &str, got: usize, want: usize| {
            if got == want {
                Ok(())
            } else {
                Err(format!("the saved network has {got} {what}, this one {want}: it is of another model"))
            }
        };
        expect("state variables", s.y.len(), 2 * nb + ne)?;
        expect("elements", s.elements.len(), ne)?;
        expect("work accumulators", s.work.len(), ne)?;
        expect("impact-loss accumulators", s.impulse_loss.len(), ne)?;
        expect("power values", s.power.len(), ne)?;
        expect("element Jacobians", s.frozen.jac.len(), ne)?;
        let couplings = self.elements.iter().filter(|e| matches!(e, Element::Coupling(_))).count();
        if s.frozen.left > 0 && (s.frozen.key.len() != couplings || !(s.frozen.h > 0.0 && s.frozen.h.is_finite())) {
            return Err(format!(
                "the saved network's kept Jacobian is for {} couplings and a step of {} s; this one has {couplings} couplings",
                s.frozen.key.len(),
                s.frozen.h
            ));
        }
        if s.frozen.left >= JACOBIAN_REUSE {
            return Err(format!(
                "the saved network's Jacobian may be kept {} more steps, at most {} are possible",
                s.frozen.left,
                JACOBIAN_REUSE - 1
            ));
        }
        if s.step.is_nan() || s.step <= 0.0 || s.step.is_infinite() || !s.time.is_finite() {
            return Err(format!("the saved network has an invalid time {} or internal step {}", s.time, s.step));
        }
        for (e, (saved, built)) in s.elements.iter().zip(&self.elements).enumerate() {
            let (ps, pb) = (saved.ports(), built.ports());
            if saved.kind() != built.kind() || ps.n != pb.n || ps.body[..ps.n.min(3)] != pb.body[..pb.n.min(3)] {
                return Err(format!(
                    "element {e} ('{}') of the saved network is a {} on other bodies than this network's {}: it is of another model",
                    self.element_name(e),
                    saved.kind(),
                    built.kind()
                ));
            }
        }
        Ok(())
    }

    /// The dynamic state as one framed payload (tag `NETW`).
    pub fn save_state(&self, out: &mut Vec<u8>) -> Result<(), String> {
        encode(b"NETW", &self.state(), out)
    }

    /// Restores a payload written by [`Network::save_state`] of a network of the same structure.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        self.set_state(decode(b"NETW", bytes)?)
    }
}

// ---------------------------------------------------------------------------------------------
// Undoing a failed communication step.

/// A copy of a network's dynamic state kept inside the network, to undo a communication step
/// whose internal steps failed (a non-finite state, a singular system): the FMU contract is
/// that a failed step leaves the model as before the call. Filled on the first
/// [`Network::save_undo`] and copied in place afterwards, so saving and undoing do not
/// allocate in a running simulation. Of a block element only what changes while a network
/// runs is copied ([`BlockElement::copy_state_from`]: not an engine's map or a tire's
/// coefficients).
#[derive(Clone, Debug)]
pub struct Checkpoint<B> {
    saved: bool,
    state: NetworkState<B>,
}

impl<B> Default for Checkpoint<B> {
    fn default() -> Self {
        Checkpoint { saved: false, state: NetworkState::default() }
    }
}

/// Copies a kept Jacobian in place (no allocation once the vectors have their sizes).
fn copy_frozen(dst: &mut FrozenJacobian, src: &FrozenJacobian) {
    dst.jac.clone_from(&src.jac);
    dst.key.clone_from(&src.key);
    dst.h = src.h;
    dst.left = src.left;
}

impl<B> Checkpoint<B> {
    /// A checkpoint holding `s` (check it with [`Network::check_state`] first).
    pub fn from_state(s: NetworkState<B>) -> Checkpoint<B> {
        Checkpoint { saved: true, state: s }
    }

    /// The network time of the saved state (s).
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// The saved state in the form of an FMU state (`None` if nothing was saved).
    pub fn state(&self) -> Option<NetworkState<B>>
    where
        B: Clone,
    {
        self.network_state().cloned()
    }

    pub(super) fn network_state(&self) -> Option<&NetworkState<B>> {
        self.saved.then_some(&self.state)
    }
}

impl<B: BlockElement> Network<B> {
    fn fits(&self, cp: &Checkpoint<B>) -> bool {
        cp.saved && cp.state.elements.len() == self.elements.len() && cp.state.y.len() == self.y.len()
    }

    /// Saves the dynamic state into `cp` (allocates only the first time, or for a network of
    /// another size).
    pub fn save_to(&self, cp: &mut Checkpoint<B>) {
        if !self.fits(cp) {
            cp.state = self.state();
            cp.saved = true;
            return;
        }
        let s = &mut cp.state;
        s.y.copy_from_slice(&self.y);
        s.work.copy_from_slice(&self.work);
        s.impulse_loss.copy_from_slice(&self.impulse_loss);
        s.power.copy_from_slice(&self.power);
        for (d, e) in s.elements.iter_mut().zip(&self.elements) {
            d.copy_state_from(e);
        }
        s.time = self.time;
        s.step = self.step;
        copy_frozen(&mut s.frozen, &self.ws.frozen);
    }

    /// Restores the state saved in `cp` by [`Network::save_to`] (nothing if `cp` holds none or
    /// is of a network of another size).
    pub fn restore_from(&mut self, cp: &Checkpoint<B>) {
        if !self.fits(cp) {
            return;
        }
        let s = &cp.state;
        self.y.copy_from_slice(&s.y);
        self.work.copy_from_slice(&s.work);
        self.impulse_loss.copy_from_slice(&s.impulse_loss);
        self.power.copy_from_slice(&s.power);
        for (d, e) in self.elements.iter_mut().zip(&s.elements) {
            d.copy_state_from(e);
        }
        self.time = s.time;
        self.step = s.step;
        copy_frozen(&mut self.ws.frozen, &s.frozen);
        self.ws.factored = false;
    }

    /// Saves the dynamic state for [`Network::undo`] (call at the start of a communication step).
    pub fn save_undo(&mut self) {
        let mut u = std::mem::take(&mut self.undo);
        self.save_to(&mut u);
        self.undo = u;
    }

    /// Restores the state saved by the last [`Network::save_undo`] (nothing if none was saved).
    pub fn undo(&mut self) {
        let u = std::mem::take(&mut self.undo);
        self.restore_from(&u);
        self.undo = u;
    }

    /// Runs `substeps` internal steps; if one fails, the network is put back as before the
    /// first and the error returned.
    pub fn steps_or_undo(&mut self, substeps: usize) -> crate::error::Result<()> {
        self.save_undo();
        for _ in 0..substeps {
            if let Err(e) = self.step() {
                self.undo();
                return Err(e);
            }
        }
        Ok(())
    }
}
