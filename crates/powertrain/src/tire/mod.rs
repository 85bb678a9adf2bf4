//! Tire block (paper §2.8, spec item 10): Pacejka Magic Formula, pure longitudinal force, with
//! first-order transient slip, read from PAC2002 (MF 5.2) `.tir` property files.
//!
//! Sources: H. B. Pacejka, *Tyre and Vehicle Dynamics*, 2nd ed., Butterworth-Heinemann 2006
//! (paper ref. (3)): §4.3.2 (Magic Formula, pure longitudinal slip), §7.2 and §8 (transient
//! slip with a relaxation length, low-speed behaviour); MSC Adams/Tire help, PAC2002 model
//! (paper ref. (8)) for the `.tir` layout and the coefficient names.
//!
//! # Steady-state force (PAC2002 pure longitudinal slip, camber γ = 0)
//!
//! ```text
//!   Fz0' = LFZO·FNOMIN                      dfz = (Fz − Fz0')/Fz0'
//!   SHx  = (PHX1 + PHX2·dfz)·LHX            κx  = κ + SHx
//!   Cx   = PCX1·LCX
//!   μx   = (PDX1 + PDX2·dfz)·(1 − PDX3·γ²)·LMUX              Dx = μx·Fz
//!   Ex   = (PEX1 + PEX2·dfz + PEX3·dfz²)·(1 − PEX4·sgn(κx))·LEX,   Ex ≤ 1
//!   Kx   = Fz·(PKX1 + PKX2·dfz)·exp(PKX3·dfz)·LKX              (slip stiffness C_Fκ, N)
//!   Bx   = Kx/(Cx·Dx + εx)                                      εx = 1e-6 N
//!   SVx  = Fz·(PVX1 + PVX2·dfz)·LVX·LMUX
//!   Fx0  = Dx·sin(Cx·atan(Bx·κx − Ex·(Bx·κx − atan(Bx·κx)))) + SVx
//! ```
//!
//! κ (−) longitudinal slip, positive when driving; Fz (N) vertical load, Fx (N) positive forward
//! (driving). Camber is zero (γ = 0, so PDX3 drops out) and the inflation-pressure terms of later
//! MF versions (PPX1-4) are ignored: PAC2002 has none in the pure Fx formula, and MF 6.1 files
//! would be read without them. [`MfLongitudinal::fx0`] is exactly this formula.
//!
//! Relaxation length (PAC2002): `σκ = Fz·(PTX1 + PTX2·dfz)·exp(−PTX3·dfz)·(R0/Fz0')·LSGKP` with
//! R0 = UNLOADED_RADIUS.
//!
//! Effective rolling radius (MF-Tyre 5.2 / PAC2002, speed growth of the free radius ignored):
//! `r_e = R0 − ρFz0·(DREFF·atan(BREFF·ρd) + FREFF·ρd)`, `ρFz0 = Fz0'/Cz`, `ρd = Fz/Fz0'`
//! (Cz = VERTICAL_STIFFNESS). For the 315/80 R22.5 file this gives 0.5256 m at 35 kN and
//! 0.5234 m at 67 kN (the spec's "≈ 0.52 m under ≈ 67 kN"). Without DREFF/BREFF/FREFF the
//! classic `R0 − Fz/(3·Cz)` is used, without Cz the unloaded radius. The element takes r_e once,
//! as a parameter at construction (default at the block level: this loaded radius) and holds it:
//! it is the gain of its port, so the kinematics do not jump when Fz changes.
//!
//! Side: the longitudinal force is symmetric, so [`Side`] (from TYRESIDE) changes nothing here;
//! it is kept for documentation and for the mirroring of lateral characteristics (USE_MODE < 0
//! in Adams), which this pure-longitudinal block does not model.
//!
//! # Transient slip: the element
//!
//! [`TireElement`] sits between a wheel body (Ω, rad/s) and the vehicle body (V_x, m/s) with
//! `Ports::two(wheel, r_e, vehicle, −1)`, so its port rate is the slip speed
//! `v = Ω·r_e − V_x` (m/s, positive when driving). Its own state is the longitudinal deflection
//! of the tire u (m), with the transient slip `κ' = u/σκ`:
//!
//! ```text
//!   du/dt = (Ω·r_e − V_x) − |V_x|·u/σκ        ⇔   σκ·dκ'/dt + |V_x|·κ' = Ω·r_e − V_x
//!   F_x   = Fx0(κ', F_z) + k_Vlow·(Ω·r_e − V_x)
//!   τ_wheel = −r_e·F_x      τ_vehicle = +F_x        (τ_k = −g_k·F_x)
//! ```
//!
//! **Sign convention.** Pacejka (§7.2, §8) writes the relaxation equation with the longitudinal
//! slip velocity of the contact point, `V_sx = V_x − Ω·r_e`: `σκ·dκ'/dt + |V_x|·κ' = −V_sx`, and
//! the slip `κ = −V_sx/|V_x|`. We use the same equation with `−V_sx = Ω·r_e − V_x`, the port
//! rate: identical to Pacejka's, so κ' > 0 and F_x > 0 when the wheel drives, in forward and in
//! reverse motion (|V_x| only scales the relaxation). In steady state κ' = (Ω·r_e − V_x)/|V_x|.
//! The state is u (not κ'), so a change of load (of σκ) between steps changes κ' but keeps the
//! tire's deflection continuous.
//!
//! At standstill (V_x = 0) the relaxation term vanishes: u integrates the slip speed and the tire
//! is a spring of stiffness C_Fκ/σκ (N/m) between wheel and ground, so a parked vehicle is held
//! and a start from rest is smooth.
//!
//! **Low-speed treatment** (what this implementation does, in full):
//! 1. *Damping* (after the artificial low-speed damping `k_Vlow` of Pacejka's single-contact-
//!    point transient model, 2nd ed. ch. 8, added to the force): below `v_low` (VXLOW, 1 m/s in
//!    the file) the force gets `k_Vlow·(Ω·r_e − V_x)` with
//!    `k_Vlow = ½·k_Vlow0·(1 + cos(π·|V_x|/v_low))`, fading smoothly to zero at v_low. We scale
//!    `k_Vlow0 = low_speed_damping·C_Fκ(F_z)`, with `low_speed_damping` (s/m) from the file's
//!    PTX4 ("Low speed damping", 0.1 here; not a coefficient of Pacejka's MF 5.2 Fx set, so this
//!    reading of it is ours), default 0.1 s/m when absent. For this tire at 67 kN that is
//!    45 kN·s/m: the 52 kg wheel mode (J/r_e²) on the 389 kN/m tire spring is overdamped and a
//!    6.8 t vehicle share rocking on it has a damping ratio ≈ 0.44, instead of ringing undamped.
//!    It is a pure dissipation (k_Vlow·v² ≥ 0).
//! 2. *Shift fade*: SHx and SVx (a force at zero slip, measured at LONGVL) are multiplied by
//!    `½·(1 − cos(π·|V_x|/v_low))` below v_low, 0 at standstill, so a vehicle at rest with no
//!    torque feels no force and does not creep (the file's note: "below this speed forces are
//!    scaled down"). Above v_low the force is exactly the PAC2002 formula.
//! 3. *Deflection limit* (our addition): the deflection stops growing once κ' reaches the slip
//!    range [KPUMIN, KPUMAX] of the file (±1.5 here, and when absent): there `du/dt` is set to 0 while
//!    it points outward (the contact patch slides). Without it a wheel spinning at standstill
//!    would wind u up without bound.
//!
//! Guards: F_z is clamped to [0, FZMAX] for the force (the formula's slip stiffness turns negative
//! at 88 kN for this tire); σκ has a floor of 1 mm; with F_z ≤ 0 (wheel lifted) F_x = 0 and u
//! relaxes to zero with a time constant of 10 ms.
//!
//! **Stored energy** (for the energy audit): the elastic energy of the PAC2002 characteristic
//! F1 = Fx0 (shifts in full) at the current load, counted from its zero-force slip κ0
//! (F1(κ0) = 0, κ0 ≈ −SHx − SVx/Kx, 0.0015 for this tire at 67 kN), so it is never negative:
//! `E(u) = σκ·∫_κ0^κ' F1(k) dk` with κ' = u/σκ, by composite Gauss–Legendre quadrature. The
//! network books `dissipated = −work − ΔE`; its rate is `F_x·v − F1(κ')·du/dt`, which above v_low
//! is exactly the slip power `F_x·|V_x|·κ'` (≥ 0 outside the tiny band between 0 and κ0); below
//! v_low it adds the damping loss k_Vlow·v² and the shift-fade term (F_x − F1(κ') − k_Vlow·v)·v,
//! see [`TireElement::dissipation_rate`]. A change of F_z changes σκ and E at fixed u; that
//! energy is the work of the load input and shows up in the audit as tire loss.
//!
//! **Standalone use** (a Tire FMU whose vehicle speed is an input): [`TireElement::standalone`]
//! builds the element with `Ports::one(wheel, r_e)` and `vx_input = Some(V_x)`; then
//! `v = Ω·r_e − vx_input`, the force acts on the wheel only, and V_x is a parameter of the
//! element set before each step like F_z (it has no Jacobian entry). With two ports the vehicle
//! speed is always the second body's speed and `vx_input` is ignored.

/// The equations of the Tire block as a standalone FMU (the wheel inertia with its brake and
/// the tire), the short form of the derivation above; its documentation shows them.
pub const EQUATIONS: &str = "\
J·dΩ/dt = T_drive − T_b − r_e·F_x,      dφ/dt = Ω
T_b: brake torque of magnitude T_brake against the rotation, holding at standstill
du/dt = (Ω·r_e − V_x) − |V_x|·u/σκ     ⇔   σκ·dκ'/dt + |V_x|·κ' = Ω·r_e − V_x,   κ' = u/σκ
F_x   = F_x0(κ', F_z) + k_Vlow·(Ω·r_e − V_x)
F_x0  = D·sin(C·atan(B·κx − E·(B·κx − atan(B·κx)))) + S_V,   κx = κ' + S_H     (PAC2002)
  Fz0' = LFZO·FNOMIN,  dfz = (F_z − Fz0')/Fz0'
  C = PCX1·LCX,  D = (PDX1 + PDX2·dfz)·LMUX·F_z
  E = (PEX1 + PEX2·dfz + PEX3·dfz²)·(1 − PEX4·sgn(κx))·LEX
  K = F_z·(PKX1 + PKX2·dfz)·exp(PKX3·dfz)·LKX,   B = K/(C·D)
  S_H = (PHX1 + PHX2·dfz)·LHX,  S_V = F_z·(PVX1 + PVX2·dfz)·LVX·LMUX
σκ = F_z·(PTX1 + PTX2·dfz)·exp(−PTX3·dfz)·(R0/Fz0')·LSGKP
below VXLOW: k_Vlow = ½·PTX4·K·(1 + cos(π·|V_x|/VXLOW)), S_H and S_V faded by ½·(1 − cos(π·|V_x|/VXLOW))";
mod element;
pub mod face;
mod magic_formula;
mod tir;

pub use element::{TireElement, LIFT_TIME, SIGMA_MIN};
pub use magic_formula::{MfLongitudinal, Side, EPS_X};
pub use tir::{TirError, TirFile};
