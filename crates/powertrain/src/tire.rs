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

use crate::math::{atan, exp, sin, sin_cos};
use crate::solver::{BlockElement, BodyId, ElemEval, ElemJac, ElemState, ElementPhysics, Ports};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;

// ------------------------------------------------------------------------------------------------
// .tir files
// ------------------------------------------------------------------------------------------------

/// An error in a `.tir` file: the file, line, section and key it concerns, and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct TirError {
    pub file: String,
    pub line: Option<usize>,
    pub section: Option<String>,
    pub key: Option<String>,
    /// What is wrong ("'abc' is not a number", "is missing", …).
    pub detail: String,
}

impl TirError {
    fn new(file: &str, line: Option<usize>, section: Option<&str>, key: Option<&str>, detail: String) -> TirError {
        TirError {
            file: file.to_string(),
            line,
            section: section.map(str::to_string),
            key: key.map(str::to_string),
            detail,
        }
    }
}

impl fmt::Display for TirError {
    /// `315.tir:97 [LONGITUDINAL_COEFFICIENTS] PDX1: 'abc' is not a number`,
    /// `315.tir: [LONGITUDINAL_COEFFICIENTS] PKX1 is missing`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
        }
        if self.section.is_none() && self.key.is_none() {
            return write!(f, ": {}", self.detail);
        }
        if self.line.is_none() {
            write!(f, ":")?;
        }
        if let Some(s) = &self.section {
            write!(f, " [{s}]")?;
        }
        if let Some(k) = &self.key {
            write!(f, " {k}")?;
        }
        if ["is ", "has ", "section "].iter().any(|p| self.detail.starts_with(p)) {
            write!(f, " {}", self.detail)
        } else {
            write!(f, ": {}", self.detail)
        }
    }
}

impl std::error::Error for TirError {}

#[derive(Clone, Debug, PartialEq)]
struct TirEntry {
    key: String,
    value: String,
    quoted: bool,
    line: usize,
}

#[derive(Clone, Debug, PartialEq)]
struct TirSection {
    name: String,
    line: usize,
    entries: Vec<TirEntry>,
}

/// A parsed tire property file: `[SECTION]` headers, `KEY = value $comment` lines, quoted string
/// values, `$` and `!` comment lines. Section and key names are case-insensitive (kept in upper
/// case). Lines of a table section (`{radial width}` headers and rows of bare numbers, as in
/// `[SHAPE]`) are accepted and skipped. A section that appears twice is merged; a key defined
/// twice in one section is an error. [UNITS] must be SI (checked by [`TirFile::parse`]).
#[derive(Clone, Debug, PartialEq)]
pub struct TirFile {
    file_name: String,
    sections: Vec<TirSection>,
}

fn is_name(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The text before an unquoted `$` or `!` comment.
fn before_comment(s: &str) -> &str {
    match s.find(['$', '!']) {
        Some(i) => &s[..i],
        None => s,
    }
}

fn is_comment_or_empty(s: &str) -> bool {
    let s = s.trim();
    s.is_empty() || s.starts_with('$') || s.starts_with('!')
}

fn parse_number(s: &str) -> Option<f64> {
    let s = s.trim();
    // Fortran-style exponents (1.5D+03) appear in some older property files.
    let v = if s.contains(['d', 'D']) { s.replace(['d', 'D'], "e").parse::<f64>() } else { s.parse::<f64>() };
    v.ok().filter(|x| x.is_finite())
}

/// SI spellings accepted in [UNITS], with the canonical one first.
const SI_UNITS: &[(&str, &[&str])] = &[
    ("LENGTH", &["meter", "metre", "m"]),
    ("FORCE", &["newton", "n"]),
    ("ANGLE", &["radian", "radians", "rad"]),
    ("MASS", &["kg", "kilogram"]),
    ("TIME", &["second", "sec", "s"]),
];

impl TirFile {
    /// Parses the text of a property file; `file_name` names it in errors.
    pub fn parse(text: &str, file_name: &str) -> Result<TirFile, TirError> {
        let mut tf = TirFile { file_name: file_name.to_string(), sections: Vec::new() };
        let mut current: Option<usize> = None;
        for (i, raw) in text.lines().enumerate() {
            let ln = i + 1;
            let line = raw.trim();
            if is_comment_or_empty(line) {
                continue;
            }
            let sec = current.map(|c| tf.sections[c].name.clone());
            let err = |key: Option<&str>, d: String| TirError::new(file_name, Some(ln), sec.as_deref(), key, d);
            if let Some(rest) = line.strip_prefix('[') {
                let Some(close) = rest.find(']') else {
                    return Err(err(None, format!("section header '{line}' has no closing ']'")));
                };
                let name = rest[..close].trim().to_ascii_uppercase();
                if !is_name(&name) {
                    return Err(err(None, format!("'{line}' is not a valid section header")));
                }
                if !is_comment_or_empty(&rest[close + 1..]) {
                    return Err(err(None, format!("unexpected text after section header '{line}'")));
                }
                current = Some(match tf.sections.iter().position(|s| s.name == name) {
                    Some(p) => p,
                    None => {
                        tf.sections.push(TirSection { name, line: ln, entries: Vec::new() });
                        tf.sections.len() - 1
                    }
                });
                continue;
            }
            let Some(eq) = line.find('=') else {
                // Table sections: a `{col col}` header and rows of numbers.
                let table_row =
                    line.starts_with('{') || before_comment(line).split_whitespace().all(|t| parse_number(t).is_some());
                if current.is_some() && table_row {
                    continue;
                }
                return Err(err(None, format!("expected 'KEY = value', found '{line}'")));
            };
            let key = line[..eq].trim().to_ascii_uppercase();
            if !is_name(&key) {
                return Err(err(None, format!("'{}' is not a valid key name", line[..eq].trim())));
            }
            let Some(c) = current else {
                return Err(TirError::new(
                    file_name,
                    Some(ln),
                    None,
                    Some(&key),
                    "is outside any [SECTION]".to_string(),
                ));
            };
            let rhs = line[eq + 1..].trim_start();
            let (value, quoted) = if let Some(q) = rhs.chars().next().filter(|c| *c == '\'' || *c == '"') {
                let body = &rhs[1..];
                let Some(end) = body.find(q) else {
                    return Err(err(Some(&key), format!("unterminated quoted string {rhs}")));
                };
                if !is_comment_or_empty(&body[end + 1..]) {
                    return Err(err(Some(&key), format!("unexpected text after the quoted value in '{rhs}'")));
                }
                (body[..end].trim().to_string(), true)
            } else {
                let v = before_comment(rhs).trim();
                if v.is_empty() {
                    return Err(err(Some(&key), "has no value".to_string()));
                }
                (v.to_string(), false)
            };
            let section = &mut tf.sections[c];
            if let Some(prev) = section.entries.iter().find(|e| e.key == key) {
                return Err(err(Some(&key), format!("is defined twice (first at line {})", prev.line)));
            }
            section.entries.push(TirEntry { key, value, quoted, line: ln });
        }
        tf.check_units()?;
        Ok(tf)
    }

    /// Reads and parses a property file. The error names the file (and line, section, key).
    pub fn load(path: &Path) -> Result<TirFile, String> {
        let text =
            std::fs::read_to_string(path).map_err(|e| format!("cannot read tire file {}: {e}", path.display()))?;
        let name =
            path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| path.display().to_string());
        TirFile::parse(&text, &name).map_err(|e| e.to_string())
    }

    /// Checks that [UNITS] declares SI units (meter, newton, radian, kg, second).
    fn check_units(&self) -> Result<(), TirError> {
        for (key, accepted) in SI_UNITS {
            let e = self.entry("UNITS", key)?;
            if !accepted.iter().any(|a| e.value.eq_ignore_ascii_case(a)) {
                return Err(TirError::new(
                    &self.file_name,
                    Some(e.line),
                    Some("UNITS"),
                    Some(key),
                    format!(
                        "'{}' is not SI (expected '{}'; only SI property files are supported)",
                        e.value, accepted[0]
                    ),
                ));
            }
        }
        Ok(())
    }

    pub fn file_name(&self) -> &str {
        &self.file_name
    }

    /// Section names in file order.
    pub fn sections(&self) -> Vec<&str> {
        self.sections.iter().map(|s| s.name.as_str()).collect()
    }

    pub fn has_section(&self, section: &str) -> bool {
        self.section(section).is_some()
    }

    /// Keys of a section in file order (empty if the section is absent).
    pub fn keys(&self, section: &str) -> Vec<&str> {
        self.section(section).map(|s| s.entries.iter().map(|e| e.key.as_str()).collect()).unwrap_or_default()
    }

    fn section(&self, section: &str) -> Option<&TirSection> {
        self.sections.iter().find(|s| s.name.eq_ignore_ascii_case(section))
    }

    fn entry(&self, section: &str, key: &str) -> Result<&TirEntry, TirError> {
        let sec = section.to_ascii_uppercase();
        let key = key.to_ascii_uppercase();
        let Some(s) = self.section(&sec) else {
            return Err(TirError::new(
                &self.file_name,
                None,
                Some(&sec),
                None,
                format!("section is missing (needed for {key})"),
            ));
        };
        s.entries
            .iter()
            .find(|e| e.key == key)
            .ok_or_else(|| TirError::new(&self.file_name, None, Some(&sec), Some(&key), "is missing".to_string()))
    }

    /// The raw value text (quotes removed), if present.
    pub fn get(&self, section: &str, key: &str) -> Option<&str> {
        self.entry(section, key).ok().map(|e| e.value.as_str())
    }

    /// The line a key is defined on, if present.
    pub fn line_of(&self, section: &str, key: &str) -> Option<usize> {
        self.entry(section, key).ok().map(|e| e.line)
    }

    /// A numeric value; errors name the file, line, section and key.
    pub fn number(&self, section: &str, key: &str) -> Result<f64, TirError> {
        let e = self.entry(section, key)?;
        let sec = section.to_ascii_uppercase();
        let bad = |d: String| TirError::new(&self.file_name, Some(e.line), Some(&sec), Some(&e.key), d);
        if e.quoted {
            return Err(bad(format!("'{}' is quoted text, not a number", e.value)));
        }
        parse_number(&e.value).ok_or_else(|| bad(format!("'{}' is not a number", e.value)))
    }

    /// A numeric value, or `default` when the key (or its section) is absent; a value that is
    /// present but not a number is an error.
    pub fn number_or(&self, section: &str, key: &str, default: f64) -> Result<f64, TirError> {
        if self.get(section, key).is_none() {
            return Ok(default);
        }
        self.number(section, key)
    }

    /// A numeric value if present.
    pub fn number_opt(&self, section: &str, key: &str) -> Result<Option<f64>, TirError> {
        if self.get(section, key).is_none() {
            return Ok(None);
        }
        self.number(section, key).map(Some)
    }

    /// A text value (quoted or not).
    pub fn text(&self, section: &str, key: &str) -> Result<&str, TirError> {
        self.entry(section, key).map(|e| e.value.as_str())
    }

    fn error_at(&self, section: &str, key: &str, detail: String) -> TirError {
        TirError::new(&self.file_name, self.line_of(section, key), Some(section), Some(key), detail)
    }
}

// ------------------------------------------------------------------------------------------------
// Magic Formula, pure longitudinal slip
// ------------------------------------------------------------------------------------------------

/// The side of the vehicle the tire is mounted on. The longitudinal force is symmetric, so it
/// does not change Fx; it documents the data set (TYRESIDE) and would mirror lateral behaviour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Side {
    Left,
    Right,
}

/// εx in `Bx = Kx/(Cx·Dx + εx)` (N): keeps Bx finite at zero load.
pub const EPS_X: f64 = 1e-6;
/// Camber angle: the block is for straight-line driving, γ = 0.
const GAMMA: f64 = 0.0;

/// PAC2002 (MF 5.2) coefficients of the pure longitudinal force, with the tire data the
/// transient element needs. Field names are the `.tir` keys in lower case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MfLongitudinal {
    pub side: Side,
    /// Nominal load FNOMIN (N).
    pub fnomin: f64,
    /// Unloaded radius R0 (m).
    pub unloaded_radius: f64,
    pub pcx1: f64,
    pub pdx1: f64,
    pub pdx2: f64,
    pub pdx3: f64,
    pub pex1: f64,
    pub pex2: f64,
    pub pex3: f64,
    pub pex4: f64,
    pub pkx1: f64,
    pub pkx2: f64,
    pub pkx3: f64,
    pub phx1: f64,
    pub phx2: f64,
    pub pvx1: f64,
    pub pvx2: f64,
    pub ptx1: f64,
    pub ptx2: f64,
    pub ptx3: f64,
    /// Low-speed damping (s/m): k_Vlow0 = PTX4·C_Fκ (see the module doc); 0.1 when absent.
    pub ptx4: f64,
    pub lfzo: f64,
    pub lcx: f64,
    pub lmux: f64,
    pub lex: f64,
    pub lkx: f64,
    pub lhx: f64,
    pub lvx: f64,
    pub lsgkp: f64,
    /// VXLOW (m/s): below it the low-speed damping acts and the shifts fade; 1 m/s when absent.
    pub vxlow: f64,
    /// Valid slip range [KPUMIN, KPUMAX]; the element's deflection limit. ±1.5 when absent.
    pub kpumin: f64,
    pub kpumax: f64,
    /// Maximum load FZMAX (N) the element evaluates the formula at; unlimited when absent.
    pub fzmax: f64,
    /// VERTICAL_STIFFNESS Cz (N/m), for the effective rolling radius.
    pub vertical_stiffness: Option<f64>,
    pub dreff: Option<f64>,
    pub breff: Option<f64>,
    pub freff: Option<f64>,
}

/// The load-dependent coefficients of the formula at one F_z: SHx, Cx, Dx, the load part of
/// Ex, Bx, SVx and the slip stiffness Kx.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct MfLoad {
    shx: f64,
    cx: f64,
    dx: f64,
    ex0: f64,
    bx: f64,
    svx: f64,
    kxs: f64,
}

/// One evaluation of the formula: the force, ∂F/∂κ, and ∂F/∂s for the shift factor s.
#[derive(Clone, Copy, Debug)]
struct MfPoint {
    f: f64,
    dfdk: f64,
    dfds: f64,
}

#[inline]
fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

impl MfLongitudinal {
    /// Reads the coefficients from a property file. Required: FNOMIN [VERTICAL],
    /// UNLOADED_RADIUS [DIMENSION], PCX1 PDX1-3 PEX1-4 PKX1-3 PHX1-2 PVX1-2 PTX1-3
    /// [LONGITUDINAL_COEFFICIENTS]. Optional with defaults: the scale factors
    /// [SCALING_COEFFICIENTS] (1, as in MF-Tyre), PTX4 (0.1 s/m), VXLOW [MODEL] (1 m/s),
    /// KPUMIN/KPUMAX [LONG_SLIP_RANGE] (∓1.5), FZMAX [VERTICAL_FORCE_RANGE] (none),
    /// VERTICAL_STIFFNESS, DREFF, BREFF, FREFF [VERTICAL], TYRESIDE [MODEL] ('LEFT').
    pub fn from_tir(t: &TirFile) -> Result<MfLongitudinal, TirError> {
        const L: &str = "LONGITUDINAL_COEFFICIENTS";
        const S: &str = "SCALING_COEFFICIENTS";
        const V: &str = "VERTICAL";
        let n = |k: &str| t.number(L, k);
        let scale = |k: &str| t.number_or(S, k, 1.0);
        let side = match t.get("MODEL", "TYRESIDE") {
            None => Side::Left,
            Some(s) if s.eq_ignore_ascii_case("left") => Side::Left,
            Some(s) if s.eq_ignore_ascii_case("right") => Side::Right,
            Some(s) => return Err(t.error_at("MODEL", "TYRESIDE", format!("'{s}' is neither 'LEFT' nor 'RIGHT'"))),
        };
        let mf = MfLongitudinal {
            side,
            fnomin: t.number(V, "FNOMIN")?,
            unloaded_radius: t.number("DIMENSION", "UNLOADED_RADIUS")?,
            pcx1: n("PCX1")?,
            pdx1: n("PDX1")?,
            pdx2: n("PDX2")?,
            pdx3: n("PDX3")?,
            pex1: n("PEX1")?,
            pex2: n("PEX2")?,
            pex3: n("PEX3")?,
            pex4: n("PEX4")?,
            pkx1: n("PKX1")?,
            pkx2: n("PKX2")?,
            pkx3: n("PKX3")?,
            phx1: n("PHX1")?,
            phx2: n("PHX2")?,
            pvx1: n("PVX1")?,
            pvx2: n("PVX2")?,
            ptx1: n("PTX1")?,
            ptx2: n("PTX2")?,
            ptx3: n("PTX3")?,
            ptx4: t.number_or(L, "PTX4", 0.1)?,
            lfzo: scale("LFZO")?,
            lcx: scale("LCX")?,
            lmux: scale("LMUX")?,
            lex: scale("LEX")?,
            lkx: scale("LKX")?,
            lhx: scale("LHX")?,
            lvx: scale("LVX")?,
            lsgkp: scale("LSGKP")?,
            vxlow: t.number_or("MODEL", "VXLOW", 1.0)?,
            kpumin: t.number_or("LONG_SLIP_RANGE", "KPUMIN", -1.5)?,
            kpumax: t.number_or("LONG_SLIP_RANGE", "KPUMAX", 1.5)?,
            fzmax: t.number_or("VERTICAL_FORCE_RANGE", "FZMAX", f64::INFINITY)?,
            vertical_stiffness: t.number_opt(V, "VERTICAL_STIFFNESS")?,
            dreff: t.number_opt(V, "DREFF")?,
            breff: t.number_opt(V, "BREFF")?,
            freff: t.number_opt(V, "FREFF")?,
        };
        let check = |ok: bool, sec: &str, key: &str, v: f64, what: &str| -> Result<(), TirError> {
            if ok {
                Ok(())
            } else {
                Err(t.error_at(sec, key, format!("{v} {what}")))
            }
        };
        check(mf.fnomin > 0.0, V, "FNOMIN", mf.fnomin, "must be positive")?;
        check(mf.unloaded_radius > 0.0, "DIMENSION", "UNLOADED_RADIUS", mf.unloaded_radius, "must be positive")?;
        check(mf.lfzo > 0.0, S, "LFZO", mf.lfzo, "must be positive")?;
        check(mf.pcx1 * mf.lcx > 0.0, L, "PCX1", mf.pcx1, "must be positive (shape factor Cx = PCX1·LCX)")?;
        check(mf.pdx1 * mf.lmux > 0.0, L, "PDX1", mf.pdx1, "must be positive (friction at nominal load)")?;
        check(mf.pkx1 * mf.lkx > 0.0, L, "PKX1", mf.pkx1, "must be positive (slip stiffness at nominal load)")?;
        check(mf.ptx1 * mf.lsgkp > 0.0, L, "PTX1", mf.ptx1, "must be positive (relaxation length at nominal load)")?;
        check(mf.ptx4 >= 0.0, L, "PTX4", mf.ptx4, "must not be negative (low-speed damping)")?;
        check(mf.vxlow >= 0.0, "MODEL", "VXLOW", mf.vxlow, "must not be negative")?;
        check(mf.kpumin < 0.0, "LONG_SLIP_RANGE", "KPUMIN", mf.kpumin, "must be negative")?;
        check(mf.kpumax > 0.0, "LONG_SLIP_RANGE", "KPUMAX", mf.kpumax, "must be positive")?;
        check(mf.fzmax > 0.0, "VERTICAL_FORCE_RANGE", "FZMAX", mf.fzmax, "must be positive")?;
        if let Some(cz) = mf.vertical_stiffness {
            check(cz > 0.0, V, "VERTICAL_STIFFNESS", cz, "must be positive")?;
        }
        Ok(mf)
    }

    /// Loads the coefficients from a `.tir` file.
    pub fn load(path: &Path) -> Result<MfLongitudinal, String> {
        let t = TirFile::load(path)?;
        MfLongitudinal::from_tir(&t).map_err(|e| e.to_string())
    }

    pub fn with_side(mut self, side: Side) -> MfLongitudinal {
        self.side = side;
        self
    }

    /// Scaled nominal load Fz0' = LFZO·FNOMIN (N).
    #[inline]
    pub fn fz0(&self) -> f64 {
        self.lfzo * self.fnomin
    }

    /// Normalised load increment dfz = (Fz − Fz0')/Fz0'.
    #[inline]
    pub fn dfz(&self, fz: f64) -> f64 {
        (fz - self.fz0()) / self.fz0()
    }

    /// The coefficients of the formula that depend on the load only (one evaluation per load).
    #[inline]
    fn at_load(&self, fz: f64) -> MfLoad {
        let dfz = self.dfz(fz);
        let shx = (self.phx1 + self.phx2 * dfz) * self.lhx;
        let cx = self.pcx1 * self.lcx;
        let mux = (self.pdx1 + self.pdx2 * dfz) * (1.0 - self.pdx3 * GAMMA * GAMMA) * self.lmux;
        let dx = mux * fz;
        let ex0 = self.pex1 + self.pex2 * dfz + self.pex3 * dfz * dfz;
        let kxs = fz * (self.pkx1 + self.pkx2 * dfz) * exp(self.pkx3 * dfz) * self.lkx;
        let bx = kxs / (cx * dx + EPS_X);
        let svx = fz * (self.pvx1 + self.pvx2 * dfz) * self.lvx * self.lmux;
        MfLoad { shx, cx, dx, ex0, bx, svx, kxs }
    }

    /// Ex at the shifted slip κx (piecewise constant in κx through sgn(κx)).
    #[inline]
    fn ex(&self, l: &MfLoad, kx: f64) -> f64 {
        (l.ex0 * (1.0 - self.pex4 * sgn(kx)) * self.lex).min(1.0)
    }

    /// The force alone at slip κ, with both shifts multiplied by `shift`.
    #[inline]
    fn force_at(&self, l: &MfLoad, kappa: f64, shift: f64) -> f64 {
        let kx = kappa + shift * l.shx;
        let ex = self.ex(l, kx);
        let x = l.bx * kx;
        let y = x - ex * (x - atan(x));
        let th = l.cx * atan(y);
        l.dx * sin(th) + shift * l.svx
    }

    /// The force and its derivatives at slip κ, with both shifts multiplied by `shift`.
    #[inline]
    fn point_at(&self, l: &MfLoad, kappa: f64, shift: f64) -> MfPoint {
        let kx = kappa + shift * l.shx;
        let ex = self.ex(l, kx);
        let x = l.bx * kx;
        let y = x - ex * (x - atan(x));
        let th = l.cx * atan(y);
        let (sn, cs) = sin_cos(th);
        let f = l.dx * sn + shift * l.svx;
        let dy = l.bx * (1.0 - ex * x * x / (1.0 + x * x));
        let dfdk = l.dx * cs * l.cx / (1.0 + y * y) * dy;
        MfPoint { f, dfdk, dfds: dfdk * l.shx + l.svx }
    }

    /// The formula with both shifts SHx, SVx multiplied by `shift` (1: PAC2002).
    fn point(&self, kappa: f64, fz: f64, shift: f64) -> MfPoint {
        self.point_at(&self.at_load(fz), kappa, shift)
    }

    /// Steady-state longitudinal force Fx0(κ, Fz) (N): exactly the PAC2002 formula (γ = 0).
    pub fn fx0(&self, kappa: f64, fz: f64) -> f64 {
        self.point(kappa, fz, 1.0).f
    }

    /// ∂Fx0/∂κ (N), analytic (Ex is piecewise constant in κ through sgn(κx)).
    pub fn dfx_dkappa(&self, kappa: f64, fz: f64) -> f64 {
        self.point(kappa, fz, 1.0).dfdk
    }

    /// Slip stiffness Kx = C_Fκ (N per unit slip).
    pub fn slip_stiffness(&self, fz: f64) -> f64 {
        let dfz = self.dfz(fz);
        fz * (self.pkx1 + self.pkx2 * dfz) * exp(self.pkx3 * dfz) * self.lkx
    }

    /// Longitudinal relaxation length σκ (m).
    pub fn relaxation_length(&self, fz: f64) -> f64 {
        let dfz = self.dfz(fz);
        fz * (self.ptx1 + self.ptx2 * dfz) * exp(-self.ptx3 * dfz) * (self.unloaded_radius / self.fz0()) * self.lsgkp
    }

    /// The slip κ0 at which Fx0(κ0, Fz) = 0 (≈ −SHx − SVx/Kx), by Newton's method from −SHx.
    pub fn zero_force_slip(&self, fz: f64) -> f64 {
        self.zero_force_slip_at(&self.at_load(fz))
    }

    fn zero_force_slip_at(&self, l: &MfLoad) -> f64 {
        let mut k = -l.shx;
        for _ in 0..20 {
            let p = self.point_at(l, k, 1.0);
            if p.dfdk.is_nan() || p.dfdk <= 0.0 {
                break;
            }
            let step = p.f / p.dfdk;
            k -= step;
            if step.abs() <= 1e-15 {
                break;
            }
        }
        k
    }

    /// Effective rolling radius r_e (m) at load Fz (see the module doc).
    pub fn effective_rolling_radius(&self, fz: f64) -> f64 {
        let r0 = self.unloaded_radius;
        let fz = fz.max(0.0);
        match (self.vertical_stiffness, self.dreff, self.breff, self.freff) {
            (Some(cz), Some(d), Some(b), Some(f)) => {
                let rho_fz0 = self.fz0() / cz;
                let rho_d = fz / self.fz0();
                r0 - rho_fz0 * (d * atan(b * rho_d) + f * rho_d)
            }
            (Some(cz), ..) => r0 - fz / (3.0 * cz),
            _ => r0,
        }
    }
}

// ------------------------------------------------------------------------------------------------
// The network element
// ------------------------------------------------------------------------------------------------

/// Floor of the relaxation length (m), so that κ' = u/σκ stays finite at tiny loads.
pub const SIGMA_MIN: f64 = 1e-3;
/// Time constant (s) with which the deflection relaxes while the wheel is lifted (F_z ≤ 0).
pub const LIFT_TIME: f64 = 0.01;

/// The tire as a network element between a wheel body and the vehicle body (or, standalone, a
/// wheel and a vehicle speed input). See the module documentation for the equations.
///
/// Set before each step: `fz` (N), and `vx_input` (m/s) for a standalone tire.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TireElement {
    /// `Ports::two(wheel, r_e, vehicle, −1)`, or `Ports::one(wheel, r_e)` standalone; the
    /// wheel gain is the effective rolling radius.
    pub ports: Ports,
    /// The coefficients (boxed: keeps the network's `Element` enum small).
    pub mf: Box<MfLongitudinal>,
    /// Vertical load F_z (N), an input set from outside before each step.
    pub fz: f64,
    /// Vehicle speed V_x (m/s) for a standalone tire (one port); ignored with two ports.
    pub vx_input: Option<f64>,
    /// Low-speed damping relative to the slip stiffness (s/m): k_Vlow0 = this·C_Fκ(F_z).
    /// Default: PTX4 of the file. 0 switches the damping off.
    pub low_speed_damping: f64,
    /// Speed below which the damping acts and the shifts fade (m/s). Default: VXLOW.
    pub v_low: f64,
    /// What depends on the load alone, for the load it was computed at (see [`LoadCache`]).
    #[serde(skip)]
    cache: LoadCache,
}

/// The element's values that depend on the load F_z alone (two exponentials and a dozen
/// products), kept for the load they were computed at: the load is set once per step and the
/// element is evaluated several times in it. Filled by [`ElementPhysics::prepare`] at the start
/// of each step; an evaluation at any other load computes them afresh, so a value is the same
/// whether it comes from here or not. Not part of the state (never saved, equal to any other).
#[derive(Clone, Debug, Default)]
struct LoadCache(Option<(u64, AtLoad)>);

impl PartialEq for LoadCache {
    fn eq(&self, _: &LoadCache) -> bool {
        true
    }
}

#[derive(Clone, Copy, Debug)]
struct AtLoad {
    lifted: bool,
    sigma: f64,
    mf: MfLoad,
}

/// The element's operating point at the current inputs and vehicle speed.
#[derive(Clone, Copy, Debug)]
struct Op {
    lifted: bool,
    sigma: f64,
    /// The formula's coefficients at that load.
    l: MfLoad,
    /// Shift factor s(V_x) and ds/dV_x.
    s: f64,
    ds: f64,
    /// Damping k_Vlow(V_x) (N·s/m) and dk/dV_x.
    k: f64,
    dk: f64,
}

impl TireElement {
    /// A tire between `wheel` and `vehicle` with effective rolling radius `r_e` (m; the
    /// loaded radius [`MfLongitudinal::effective_rolling_radius`] is the natural default, 0.52 m
    /// for the 315/80 R22.5 truck tire under 67 kN). The load starts at the nominal Fz0'.
    pub fn new(wheel: BodyId, vehicle: BodyId, r_e: f64, mf: MfLongitudinal) -> TireElement {
        TireElement {
            ports: Ports::two(wheel, r_e, vehicle, -1.0),
            fz: mf.fz0(),
            low_speed_damping: mf.ptx4,
            v_low: mf.vxlow,
            mf: Box::new(mf),
            vx_input: None,
            cache: LoadCache::default(),
        }
    }

    /// A standalone tire on `wheel` whose vehicle speed is the input `vx_input` (initially `vx`).
    pub fn standalone(wheel: BodyId, r_e: f64, mf: MfLongitudinal, vx: f64) -> TireElement {
        TireElement {
            ports: Ports::one(wheel, r_e),
            fz: mf.fz0(),
            low_speed_damping: mf.ptx4,
            v_low: mf.vxlow,
            mf: Box::new(mf),
            vx_input: Some(vx),
            cache: LoadCache::default(),
        }
    }

    /// Sets the vertical load F_z (N).
    pub fn with_load(mut self, fz: f64) -> TireElement {
        self.fz = fz;
        self
    }

    pub fn with_rolling_radius(mut self, r_e: f64) -> TireElement {
        self.set_rolling_radius(r_e);
        self
    }

    /// Effective rolling radius r_e (m): the wheel's port gain.
    pub fn rolling_radius(&self) -> f64 {
        self.ports.gain[0]
    }

    pub fn set_rolling_radius(&mut self, r_e: f64) {
        self.ports.gain[0] = r_e;
    }

    /// Vehicle speed V_x (m/s) and ∂V_x/∂ω of each port body.
    #[inline]
    fn vx(&self, w: &[f64]) -> (f64, [f64; 3]) {
        if self.ports.n >= 2 {
            (w[self.ports.body[1]], [0.0, 1.0, 0.0])
        } else {
            (self.vx_input.unwrap_or(0.0), [0.0; 3])
        }
    }

    /// Vehicle speed V_x (m/s).
    pub fn vehicle_speed(&self, w: &[f64]) -> f64 {
        self.vx(w).0
    }

    /// Slip speed `Ω·r_e − V_x` (m/s), positive when driving (= −V_sx in Pacejka's notation).
    pub fn slip_speed(&self, w: &[f64]) -> f64 {
        let p = &self.ports;
        if p.n >= 2 {
            p.rate(w)
        } else {
            p.rate(w) - self.vx_input.unwrap_or(0.0)
        }
    }

    fn compute_load(&self) -> AtLoad {
        let lifted = self.fz.is_nan() || self.fz <= 0.0;
        let fz = if lifted { 0.0 } else { self.fz.min(self.mf.fzmax) };
        let sigma = if lifted { SIGMA_MIN } else { self.mf.relaxation_length(fz).max(SIGMA_MIN) };
        AtLoad { lifted, sigma, mf: self.mf.at_load(fz) }
    }

    #[inline]
    fn at_load(&self) -> AtLoad {
        match &self.cache.0 {
            Some((key, a)) if *key == self.fz.to_bits() => *a,
            _ => self.compute_load(),
        }
    }

    #[inline]
    fn op(&self, vx: f64) -> Op {
        let AtLoad { lifted, sigma, mf: l } = self.at_load();
        let (mut s, mut ds, mut k, mut dk) = (1.0, 0.0, 0.0, 0.0);
        if self.v_low > 0.0 && vx.abs() < self.v_low {
            let a = std::f64::consts::PI / self.v_low;
            let (sn, cs) = sin_cos(a * vx.abs());
            let k0 = self.low_speed_damping * l.kxs;
            s = 0.5 * (1.0 - cs);
            ds = 0.5 * a * sn * sgn(vx);
            k = 0.5 * k0 * (1.0 + cs);
            dk = -0.5 * k0 * a * sn * sgn(vx);
        }
        Op { lifted, sigma, l, s, ds, k, dk }
    }

    /// Relaxation length σκ (m) the element uses at the current load (floored at SIGMA_MIN).
    pub fn relaxation_length(&self) -> f64 {
        self.op(0.0).sigma
    }

    /// Transient slip κ' = u/σκ at deflection `u` (m).
    pub fn transient_slip(&self, u: f64) -> f64 {
        u / self.op(0.0).sigma
    }

    /// The slip output of the block: the transient slip κ' at deflection `u`.
    pub fn slip(&self, u: f64) -> f64 {
        self.transient_slip(u)
    }

    /// Longitudinal force F_x (N) at a state: positive forward, on the vehicle.
    pub fn longitudinal_force(&self, s: &ElemState) -> f64 {
        let (vx, _) = self.vx(s.w);
        let op = self.op(vx);
        if op.lifted {
            return 0.0;
        }
        let v = self.slip_speed(s.w);
        self.mf.force_at(&op.l, s.x / op.sigma, op.s) + op.k * v
    }

    /// Deflection rate du/dt before the deflection limit, and whether the limit holds it.
    fn udot(&self, op: &Op, u: f64, v: f64, vx: f64) -> (f64, bool) {
        if op.lifted {
            return (-u / LIFT_TIME, false);
        }
        let raw = v - vx.abs() * u / op.sigma;
        let kp = u / op.sigma;
        let held = (kp >= self.mf.kpumax && raw > 0.0) || (kp <= self.mf.kpumin && raw < 0.0);
        (if held { 0.0 } else { raw }, held)
    }

    /// Rate at which the tire dissipates energy (W): `F_x·v − F1(κ')·du/dt`, consistent with
    /// [`ElementPhysics::stored_energy`] at constant F_z (= F_x·|V_x|·κ' above v_low).
    pub fn dissipation_rate(&self, s: &ElemState) -> f64 {
        let (vx, _) = self.vx(s.w);
        let op = self.op(vx);
        let v = self.slip_speed(s.w);
        let f = self.longitudinal_force(s);
        let (ud, _) = self.udot(&op, s.x, v, vx);
        let f1 = if op.lifted { 0.0 } else { self.mf.force_at(&op.l, s.x / op.sigma, 1.0) };
        f * v - f1 * ud
    }
}

impl ElementPhysics for TireElement {
    #[inline]
    fn ports(&self) -> &Ports {
        &self.ports
    }

    #[inline]
    fn has_state(&self) -> bool {
        true
    }

    #[inline]
    fn prepare(&mut self) {
        if !matches!(&self.cache.0, Some((key, _)) if *key == self.fz.to_bits()) {
            let a = self.compute_load();
            self.cache = LoadCache(Some((self.fz.to_bits(), a)));
        }
    }

    #[inline]
    fn eval(&self, s: &ElemState, out: &mut ElemEval) {
        let (vx, _) = self.vx(s.w);
        let op = self.op(vx);
        let v = self.slip_speed(s.w);
        let f = if op.lifted { 0.0 } else { self.mf.force_at(&op.l, s.x / op.sigma, op.s) + op.k * v };
        for k in 0..self.ports.n {
            out.torque[k] = -self.ports.gain[k] * f;
        }
        out.dx = self.udot(&op, s.x, v, vx).0;
    }

    #[inline]
    fn jacobian(&self, s: &ElemState, jac: &mut ElemJac) {
        let mut out = ElemEval::default();
        self.eval_jacobian(s, &mut out, jac);
    }

    /// The value and the Jacobian from one evaluation of the formula.
    #[inline]
    #[allow(clippy::needless_range_loop, reason = "port gains and Jacobian rows and columns are indexed together")]
    fn eval_jacobian(&self, s: &ElemState, out: &mut ElemEval, jac: &mut ElemJac) {
        let p = &self.ports;
        let (vx, dvx) = self.vx(s.w);
        let op = self.op(vx);
        let u = s.x;
        let v = self.slip_speed(s.w);
        let (ud, held) = self.udot(&op, u, v, vx);
        out.dx = ud;
        if op.lifted {
            for k in 0..p.n {
                out.torque[k] = 0.0;
            }
            jac.xx = -1.0 / LIFT_TIME;
            return;
        }
        let pt = self.mf.point_at(&op.l, u / op.sigma, op.s);
        let f = pt.f + op.k * v;
        for k in 0..p.n {
            out.torque[k] = -p.gain[k] * f;
        }
        // F = Fs(u/σ, s(V_x)) + k(V_x)·v
        let f_u = pt.dfdk / op.sigma;
        let f_vx = pt.dfds * op.ds + op.dk * v;
        for k in 0..p.n {
            for l in 0..p.n {
                let f_wl = op.k * p.gain[l] + f_vx * dvx[l];
                jac.ww[k][l] = -p.gain[k] * f_wl;
            }
            jac.wx[k] = -p.gain[k] * f_u;
        }
        if held {
            for l in 0..p.n {
                jac.xw[l] = 0.0;
            }
            jac.xx = 0.0;
        } else {
            for l in 0..p.n {
                jac.xw[l] = p.gain[l] - sgn(vx) * dvx[l] * u / op.sigma;
            }
            jac.xx = -vx.abs() / op.sigma;
        }
    }

    /// Elastic energy `σκ·∫_κ0^κ' F1(k) dk` of the PAC2002 characteristic at the current load,
    /// from its zero-force slip κ0 (composite 5-point Gauss–Legendre, panels ≤ 0.05 in slip:
    /// the truck run's energies change by < 1e-6 J against panels of 0.02).
    fn stored_energy(&self, x: f64) -> f64 {
        let op = self.op(0.0);
        if op.lifted {
            return 0.0;
        }
        const XG: [f64; 5] =
            [-0.906_179_845_938_664, -0.538_469_310_105_683_1, 0.0, 0.538_469_310_105_683_1, 0.906_179_845_938_664];
        const WG: [f64; 5] = [
            0.236_926_885_056_189_1,
            0.478_628_670_499_366_5,
            0.568_888_888_888_888_9,
            0.478_628_670_499_366_5,
            0.236_926_885_056_189_1,
        ];
        let k0 = self.mf.zero_force_slip_at(&op.l);
        let span = x / op.sigma - k0;
        let panels = ((span.abs() / 0.05).ceil() as usize).clamp(1, 5000);
        let hw = span / panels as f64;
        let mut sum = 0.0;
        for i in 0..panels {
            let mid = k0 + (i as f64 + 0.5) * hw;
            for j in 0..5 {
                sum += WG[j] * self.mf.force_at(&op.l, mid + 0.5 * hw * XG[j], 1.0);
            }
        }
        op.sigma * sum * 0.5 * hw
    }
}

impl BlockElement for TireElement {
    fn kind(&self) -> &'static str {
        "tire"
    }
    /// The ports (the rolling radius), the load, the vehicle speed input and the low-speed
    /// settings (the coefficients never change in a running network; the load cache is no
    /// state).
    fn copy_state_from(&mut self, src: &TireElement) {
        self.ports = src.ports;
        self.fz = src.fz;
        self.vx_input = src.vx_input;
        self.low_speed_damping = src.low_speed_damping;
        self.v_low = src.v_low;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINI: &str = "[UNITS]\nLENGTH = 'meter'\nFORCE = 'newton'\nANGLE = 'radian'\nMASS = 'kg'\nTIME = 'second'\n";

    #[test]
    fn parses_values_comments_and_quotes() {
        let text = format!(
            "$ header\n! comment\n{MINI}[MODEL]\nTYRESIDE = 'LEFT' $ side\nNAME = 'a $ b'\nX = 1e+006 $c\nY=-2.5d-3\n[SHAPE]\n{{radial width}}\n1.0 0.0\n"
        );
        let t = TirFile::parse(&text, "m.tir").unwrap();
        assert_eq!(t.text("model", "tyreside").unwrap(), "LEFT");
        assert_eq!(t.text("MODEL", "NAME").unwrap(), "a $ b");
        assert_eq!(t.number("MODEL", "X").unwrap(), 1e6);
        assert_eq!(t.number("MODEL", "Y").unwrap(), -2.5e-3);
        assert_eq!(t.line_of("MODEL", "X"), Some(12));
        assert!(t.has_section("SHAPE"));
    }

    #[test]
    fn error_messages_have_the_documented_shape() {
        let text = format!("{MINI}[LONGITUDINAL_COEFFICIENTS]\nPDX1 = abc\n");
        let t = TirFile::parse(&text, "315.tir").unwrap();
        assert_eq!(
            t.number("LONGITUDINAL_COEFFICIENTS", "PDX1").unwrap_err().to_string(),
            "315.tir:8 [LONGITUDINAL_COEFFICIENTS] PDX1: 'abc' is not a number"
        );
        assert_eq!(
            t.number("LONGITUDINAL_COEFFICIENTS", "PKX1").unwrap_err().to_string(),
            "315.tir: [LONGITUDINAL_COEFFICIENTS] PKX1 is missing"
        );
        assert_eq!(
            t.number("VERTICAL", "FNOMIN").unwrap_err().to_string(),
            "315.tir: [VERTICAL] section is missing (needed for FNOMIN)"
        );
        let e = TirFile::parse("[UNITS]\nLENGTH = 'mm'\n", "u.tir").unwrap_err().to_string();
        assert_eq!(
            e,
            "u.tir:2 [UNITS] LENGTH: 'mm' is not SI (expected 'meter'; only SI property files are supported)"
        );
        let e = TirFile::parse("X = 1\n", "k.tir").unwrap_err().to_string();
        assert_eq!(e, "k.tir:1 X is outside any [SECTION]");
        let e = TirFile::parse("[A]\nfoo bar\n", "s.tir").unwrap_err().to_string();
        assert_eq!(e, "s.tir:2 [A]: expected 'KEY = value', found 'foo bar'");
    }

    #[test]
    fn shift_derivative_matches_finite_difference() {
        let mf = MfLongitudinal {
            side: Side::Left,
            fnomin: 35000.0,
            unloaded_radius: 0.548,
            pcx1: 1.7204,
            pdx1: 0.77751,
            pdx2: -0.24431,
            pdx3: -0.00015908,
            pex1: 0.46659,
            pex2: 0.393,
            pex3: 0.076024,
            pex4: 2.6509e-6,
            pkx1: 14.848,
            pkx2: -9.8161,
            pkx3: 0.15818,
            phx1: -0.00088873,
            phx2: -0.00067818,
            pvx1: -5.5714e-7,
            pvx2: 6.2972e-6,
            ptx1: 1.5,
            ptx2: 1.4,
            ptx3: 1.0,
            ptx4: 0.1,
            lfzo: 1.0,
            lcx: 1.0,
            lmux: 1.0,
            lex: 1.0,
            lkx: 1.0,
            lhx: 1.0,
            lvx: 1.0,
            lsgkp: 1.0,
            vxlow: 1.0,
            kpumin: -1.5,
            kpumax: 1.5,
            fzmax: 78750.0,
            vertical_stiffness: Some(1e6),
            dreff: Some(0.5),
            breff: Some(3.5),
            freff: Some(-0.005),
        };
        for &(k, fz, s) in &[(0.03, 40e3, 0.3), (-0.2, 20e3, 0.7), (0.5, 67e3, 0.5)] {
            let h = 1e-6;
            let fd = (mf.point(k, fz, s + h).f - mf.point(k, fz, s - h).f) / (2.0 * h);
            let an = mf.point(k, fz, s).dfds;
            assert!((fd - an).abs() <= 1e-6 * an.abs().max(1.0), "{fd} vs {an}");
        }
        assert!((mf.effective_rolling_radius(67e3) - 0.5234).abs() < 5e-4);
    }
}
