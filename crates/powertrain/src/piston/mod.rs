//! Piston engine block (paper §2.3 "Piston", after Kučera & Píštěk, "Virtual Diesel Engine in
//! Simulink", article (6)): the torque of every cylinder over its 720° working cycle from a
//! torque map, the cylinders phased by the firing order and the crank offsets, each crank
//! throw a body joined to the next by crank-shaft stiffness (the Shaft block, eq. 1), a
//! torsional damper (a ring inertia on a spring–damper at the crank nose) and a flywheel.
//!
//! ## Cylinder torque (per cylinder, on its crank-throw body)
//!
//! ```text
//!   T_cyl(θ, ω, ω_f, u) = M(θ, L) + (T_min(ω) − b·ω)/n_cyl − m_osc·ω²·x'(θ)·x''(θ)
//!   L(ω_f, u)      = u_eff(ω_f, u)·(T_max(ω_f) − T_min(ω_f))/n_cyl   (indicated mean torque)
//!   τ_f·dω_f/dt    = ω − ω_f                                          (fuel-speed filter)
//!   θ              = φ_throw + 2π − δ_c   (mod 4π)                   (cycle angle)
//! ```
//!
//! - ω_f: the speed the fuel metering (and its governors) sees, a first-order low-pass of the
//!   throw speed with time constant τ_f (default 0.02 s). The fuel per cycle of a real engine is
//!   set per injection, not by the speed ripple within the cycle; without the filter the fuel
//!   would follow the firing ripple and bias the cycle mean. It is the element's own state.
//!
//! - M(θ, L): the gas-torque map, a table over the cycle angle θ ∈ [0, 4π) (uniform grid,
//!   periodic linear interpolation) for a set of loads; the load coordinate of a row is its
//!   cycle-mean torque (N·m), and rows are interpolated linearly in L (held outside the rows).
//!   Hence the cycle mean of M(·, L) is exactly L, and at constant speed the cycle mean of the
//!   whole engine is `T_min + u_eff·(T_max − T_min) − b·ω`: the Engine block's torque
//!   ([`crate::engine`]) with the same map, governors included. At the flywheel the mean is
//!   lower by the power the crank, damper and flywheel-section damping dissipate from the
//!   torsional vibration, divided by the speed (0.03–0.4 % for the default V8).
//! - The friction (the Engine block's motoring curve and b) is shared equally by the cylinders
//!   and is odd in the speed, −sign(ω)·F(|ω|) with F(|ω|) = −T_min(|ω|) + b·|ω|, so it always
//!   opposes the rotation. Its Coulomb part F₀ = −T_min(0) is a Karnopp friction coupling of
//!   each throw to the ground (static and kinetic, its cylinders' share); the continuous rest
//!   T_min(|ω|) − T_min(0) is in the cylinder elements. (The formula above is the sum.)
//! - Stall and start ([`crate::engine::RunState`], [`crate::engine::StallParams`] without
//!   `T_drag`): a running engine fuels its cylinders; it stalls below ω_stall once it has run
//!   above it, and whenever the flywheel turns backwards. A stopped engine's cylinders get no
//!   fuel (L = 0: the motored row, compression and expansion, zero cycle mean), so it is held by
//!   its friction against its compression and never turns under its own torque. The starter,
//!   T_starter·(1 − ω/ω_starter) on the flywheel, cranks a stopped engine; it fires at ω_fire.
//! - The oscillating-mass torque −m_osc·ω²·x'·x'' is the constant-speed form of the inertia
//!   force of piston, pin, rings and the oscillating part of the rod (m_osc) acting through
//!   the slider-crank (virtual work: T·dθ = F·dx); it has zero cycle mean. The variable-inertia
//!   term −m_osc·x'²·dω/dt is neglected (standard first approximation).
//! - Cycle angle θ: 0 = TDC of gas exchange, intake 0…π, compression π…2π, firing TDC at 2π,
//!   expansion 2π…3π, exhaust 3π…4π. φ_throw is the angle of the cylinder's throw body; the
//!   engine's crank angle φ = 0 is the TDC of the first cylinder of the firing order, and δ_c
//!   is cylinder c's firing delay (crank angle after the first cylinder fires).
//!
//! ## Slider-crank kinematics (r = stroke/2, l rod length, λ = r/l)
//!
//! ```text
//!   x(θ)  = r·(1 − cos θ) + l·(1 − s),     s = √(1 − λ²·sin²θ)        (piston from TDC)
//!   x'(θ) = r·sin θ·(1 + λ·cos θ/s)
//!   x''(θ)= r·cos θ + r·λ·(cos 2θ/s + λ²·sin²θ·cos²θ/s³)
//!   V(θ)  = V_c + A·x(θ),   A = π·B²/4,   V_c = A·stroke/(ε − 1)
//! ```
//!
//! ## Default map: a documented single-zone gas-pressure model ([`GasModel`])
//!
//! Intake and exhaust strokes at the boost pressure p_in (no pumping loop); inlet valve closes
//! and exhaust valve opens at BDC (θ = π, 3π; instantaneous blow-down to p_in). Between them the
//! first law with a polytropic exponent n standing for the heat loss, and a Wiebe heat release
//! of Q per cycle (Heywood, *Internal Combustion Engine Fundamentals*, 1988, §9.2 / §14.4):
//!
//! ```text
//!   dp/dθ = −n·p/V·dV/dθ + (n − 1)/V·Q·dx_b/dθ
//!   x_b(θ) = 1 − exp(−a·((θ − θ_soc)/Δθ)^(m+1))    for θ ≥ θ_soc
//!   ⇒ p(θ) = p_in·(V_bdc/V)^n + Q·(n − 1)/V^n · ∫_{θ_soc}^{θ} V^(n−1)·dx_b      (exact)
//!   T_gas(θ) = (p(θ) − p_cc)·A·x'(θ)                                   (p_cc crankcase)
//! ```
//!
//! The pressure is linear in Q, so the gas torque is T_motored(θ) + Q·T_unit(θ); each load row
//! takes the Q that makes its cycle mean the row's load (`Q = (L − mean T_motored)/mean T_unit`;
//! the heat release per load point is scaled, the combustion phasing is the same at every
//! load). The rows span 0 … 1.05·max(T_max − T_min)/n_cyl of the engine curves, so the map
//! reproduces the Engine block's curve at every speed and load.
//!
//! ## Default V8 diesel ([`PistonConfig::default_v8`]) — assumptions, documented
//!
//! The paper's engine (2100 N·m at 1100 rpm, 325 kW at 1800 rpm) is a V8 diesel; its data are
//! not given. Assumed: bore 120 mm, stroke 140 mm (12.7 l, the Tatra T3 family), rod 240 mm,
//! ε = 17, boost 2.2 bar abs., n = 1.35, start of combustion 4° before TDC, duration 55°,
//! Wiebe a = 6.908, m = 1.5; oscillating mass 3 kg per cylinder. 90° V, cross-plane crank:
//! throws 1–4 at 0°, 90°, 270°, 180°; cylinder 2k−1 on throw k in bank A (0°), cylinder 2k on
//! throw k in bank B (90°); firing order 1-2-7-3-4-5-6-8 (every 90°; the cylinders' TDC
//! angles from the crank geometry are checked against it). Inertias (sum 3.5 kg·m², the
//! Engine block's J): throws 4 × 0.15, damper ring 0.3, flywheel 2.6 kg·m². Crank sections
//! 1.5 MN·m/rad, throw 4 – flywheel 2.0 MN·m/rad (damping 5 N·m·s/rad each); damper ring on
//! 0.4 MN·m/rad and 100 N·m·s/rad (a rubber damper tuned near the first mode, ≈ 190 Hz).
//!
//! FMU parameters ([`PARAMS`]): the geometry, the gas model, the inertias and stiffnesses; the
//! torque map is regenerated from them and from the Engine block's curves ([`crate::engine`]
//! `PARAMS`/`TABLE_PARAMS`) at instantiation. A measured map is a Rust-side option
//! ([`PistonConfig::map`], [`CylinderMap::from_rows`]); the layout is fixed to the V8 in the FMU
//! parameters (a Rust [`Layout`] for others).
//!
//! Bodies: damper ring, throw 1 … throw n (front to rear), flywheel. Sign convention as for the
//! Engine block: cylinder torques drive their throws, the load torque T_out resists at the
//! flywheel; a crank-section torque is positive when it carries torque rearwards.
//!
//! ## Network integration
//! [`CylinderElement`] implements [`ElementPhysics`] and [`BlockElement`] (a network's
//! `Block::Cylinder`, and the block element of the piston engine's own network):
//! τ = T_cyl, with ∂τ/∂ω, ∂τ/∂ω_f and the filter in the Jacobian (treated implicitly); the angle
//! dependence is explicit (evaluated at every substep), so keep the internal step ≲ 1° of crank
//! angle (the default 5e-5 s is 0.6° at 2100 rpm; the cycle mean converges in h, see the tests).
//!
//! [`ElementPhysics`]: crate::solver::ElementPhysics
//! [`BlockElement`]: crate::solver::BlockElement

/// The equations of the piston engine as a standalone FMU, the short form of the model above;
/// its documentation shows them.
pub const EQUATIONS: &str = "\
cylinder c:  T_c = T_map(θ_c, load) (720° cycle; θ_c = φ_throw − φ_TDC,c by firing order)
             T_map from a single-zone gas model: p(θ) polytropic compression/expansion with a
             Wiebe heat release, T = (p − p_cc)·A·dx/dθ − m_osc·ẍ·dx/dθ (slider crank)
             load from the throttle u and the Engine map so that the cycle mean equals the
             Engine block's T(ω, u) (idle and maximum-speed governors included)
throw i:     J_throw·dω_i/dt = T_c,i + T_section,i−1 − T_section,i                 (eq. 2)
sections:    T = c·(φ_i − φ_i+1) + k·(ω_i − ω_i+1)                              (eq. 1)
damper:      ring J_damper on c_damper, k_damper at the front throw
flywheel:    J_fly·dω/dt = T_last section + T_starter − T_out
friction:    −sign(ω)·F(|ω|), F = −T_min(|ω|) + b·|ω|; F(0) as a Karnopp friction per throw
stall:       stalls when ω < ω_stall (once it has run above it) or ω < 0; stopped: no fuel,
             the cylinders only compress and expand; start: T_s = T_starter·(1 − ω/ω_starter)
             on the flywheel while cranking, fires at ω ≥ ω_fire";
use std::f64::consts::PI;

mod config;
mod cylinder;
mod cylinder_map;
mod engine;
mod face;
mod gas;
mod kinematics;
mod layout;
mod params;

pub use config::PistonConfig;
pub use cylinder::{CylinderElement, CylinderModel};
pub use cylinder_map::CylinderMap;
pub use engine::PistonEngine;
pub use gas::GasModel;
pub use kinematics::Geometry;
pub use layout::{CylinderPlace, Layout};
pub use params::{
    stall_defaults, stall_from_lookup, INPUTS, MAP_PARAMS, OUTPUTS, PARAMS, STALL_PARAMS, STARTER_TORQUE,
};

const DEG: f64 = PI / 180.0;
const FOUR_PI: f64 = 4.0 * PI;
