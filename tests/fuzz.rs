//! A call-sequence fuzzer for the C ABI of libfmus.so.
//!
//! Each sequence instantiates one of the shipped models twice: `hit` receives random fmi2* calls
//! with random, often invalid, arguments (NULL pointers, NaN and infinite values, values out of
//! range, unknown and mistyped value references, zero / negative / NaN / huge / past-the-stop
//! steps, calls in states the standard forbids, FMU states of other models, NULL and junk state
//! pointers, truncated, corrupted and foreign serialized bytes, unknown log categories, calls on a
//! NULL instance); `shadow` receives only the calls that are valid. The fuzzer keeps
//! its own model of the expected call state (FMI 2.0 §4.2.4), time and stop time, and checks
//! after every call:
//!
//! - no crash, and never fmi2Fatal (a panic caught at the boundary is a failure too);
//! - the status is the one the state table and the argument checks prescribe: fmi2OK for a
//!   valid call, fmi2Error for an invalid one, with an error message logged for the instance;
//! - after an error the instance is at its last good state: every value (and every value read
//!   by a valid get) is bit-identical to the shadow's, and it keeps stepping like the shadow.
//!
//! The PRNG is a SplitMix64 written here; each sequence has its own seed (`FUZZ_SEED` +
//! sequence number), printed on a failure so that it can be replayed alone with
//! `FUZZ_SEED=<seed> FUZZ_SEQUENCES=1`. `FUZZ_SEQUENCES` (default 5000) sets how many
//! sequences the test tries; `scripts/fuzz` runs the long mode.

use abi_tests::*;
use fmi2::ffi::*;
use fmi2::meta::{Causality, Initial, ScalarVariable, VarKind, VarType, Variability};
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};
use std::time::Instant;

// ---------------------------------------------------------------------------------------------
// PRNG.

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

// ---------------------------------------------------------------------------------------------
// The expected state.

#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    Instantiated,
    Init,
    Step,
    Terminated,
}

impl Phase {
    fn can_get(self) -> bool {
        matches!(self, Phase::Init | Phase::Step | Phase::Terminated)
    }
    fn can_set(self) -> bool {
        matches!(self, Phase::Instantiated | Phase::Init | Phase::Step)
    }
    /// fmi2Get*Status: stepComplete, stepInProgress, stepFailed, terminated.
    fn can_status(self) -> bool {
        matches!(self, Phase::Step | Phase::Terminated)
    }
}

#[derive(Clone, Copy, Debug)]
struct Expect {
    phase: Phase,
    time: f64,
    stop: Option<f64>,
}

/// FMI 2.0 §4.2.4: may `v` be set in `phase`?
fn settable(v: &ScalarVariable, phase: Phase) -> bool {
    let input = v.causality == Causality::Input;
    let not_constant = v.variability != Variability::Constant;
    match phase {
        Phase::Instantiated => input || (not_constant && matches!(v.initial, Some(Initial::Exact | Initial::Approx))),
        Phase::Init => input || (not_constant && v.initial == Some(Initial::Exact)),
        Phase::Step => input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable),
        Phase::Terminated => false,
    }
}

/// An FMU state of `hit` and the corresponding one of `shadow`, with what restoring it means.
struct Saved {
    hit: fmi2FMUstate,
    shadow: fmi2FMUstate,
    expect: Expect,
}

#[derive(Default, Debug)]
struct Totals {
    sequences: u64,
    calls: u64,
    invalid: u64,
    model_failures: u64,
    steps: u64,
}

/// A failure: what went wrong, with the sequence's seed and the calls so far.
type Failure = String;

struct Fuzz<'a> {
    rng: Rng,
    name: &'a str,
    hit: Instance,
    shadow: Instance,
    /// An instance of another model (foreign FMU states and bytes).
    other: &'a Instance,
    other_bytes: &'a [u8],
    expect: Expect,
    states: Vec<Saved>,
    /// Serialized bytes of hit's states (valid), with the expectation of restoring them.
    blobs: Vec<(Vec<u8>, Expect)>,
    h0: f64,
    /// An absurd (finite) input was set: a last good state may then be beyond recovery.
    extreme: bool,
    log: Vec<String>,
    totals: &'a mut Totals,
}

const JUNK: [u64; 64] = [0x5a5a_5a5a_5a5a_5a5a; 64];

impl Fuzz<'_> {
    fn fail(&self, what: String) -> Failure {
        let keep = env_u64("FUZZ_LOG_CALLS", 12) as usize;
        let tail: Vec<&String> = self.log.iter().rev().take(keep).collect::<Vec<_>>().into_iter().rev().collect();
        format!(
            "{} (seed {:#x}): {what}\n  last calls:\n    {}",
            self.name,
            self.rng.0,
            tail.iter().map(|s| s.as_str()).collect::<Vec<_>>().join("\n    ")
        )
    }

    /// Checks `got` against whether the call was `valid`; an error must be logged.
    fn check(&mut self, what: &str, got: Status, valid: bool) -> Result<(), Failure> {
        self.totals.calls += 1;
        self.log.push(format!("{what} -> {got:?}"));
        let messages = take_messages();
        if got == Status::Fatal {
            return Err(self.fail(format!("{what} returned fmi2Fatal: {messages:?}")));
        }
        let ok = matches!(got, Status::Ok | Status::Warning);
        if valid && !ok {
            return Err(self.fail(format!("{what} is valid but returned {got:?}: {messages:?}")));
        }
        if !valid {
            self.totals.invalid += 1;
            if got != Status::Error {
                return Err(self.fail(format!("{what} is invalid but returned {got:?}")));
            }
            if !messages.iter().any(|m| m.status == Status::Error && !m.text.is_empty()) {
                return Err(self.fail(format!("{what} returned fmi2Error without logging a message")));
            }
        }
        Ok(())
    }

    /// Every value of hit and shadow is bit-identical (when they can be read).
    fn compare(&mut self) -> Result<(), Failure> {
        if !self.expect.phase.can_get() {
            return Ok(());
        }
        let (a, b) = (self.hit.snapshot_bits(), self.shadow.snapshot_bits());
        if a != b {
            let first = a.iter().zip(&b).position(|(x, y)| x != y).unwrap_or(0);
            return Err(self.fail(format!("hit and shadow differ (first at index {first})")));
        }
        if self.expect.phase.can_status() {
            let t = self.hit.time();
            if (t - self.expect.time).abs() > 1e-9 * self.expect.time.abs().max(1.0) {
                return Err(self.fail(format!("time {t}, expected {}", self.expect.time)));
            }
        }
        take_messages();
        Ok(())
    }

    fn vars(&self) -> &[ScalarVariable] {
        &self.hit.info.variables
    }

    /// A valid value for `v` (its start, or what `drive` sets for an input, scaled a little).
    fn valid_real(&mut self, v: &ScalarVariable) -> f64 {
        let VarKind::Real { start, min, max, .. } = &v.kind else { return 0.0 };
        let base = drive(self.name, self.expect.time)
            .iter()
            .find(|(n, _)| *n == v.name)
            .and_then(|(_, x)| if let In::R(x) = x { Some(*x) } else { None })
            .or(*start)
            .unwrap_or(0.0);
        let x =
            if v.causality == Causality::Input && self.rng.chance(0.7) { base * (0.5 + self.rng.unit()) } else { base };
        x.clamp(min.unwrap_or(f64::NEG_INFINITY), max.unwrap_or(f64::INFINITY))
    }

    fn valid_integer(&mut self, v: &ScalarVariable) -> i32 {
        let VarKind::Integer { start, min, max } = &v.kind else { return 0 };
        if v.causality == Causality::Input {
            if let (Some(lo), Some(hi)) = (min, max) {
                return lo + self.rng.below((hi - lo + 1) as usize) as i32;
            }
        }
        start.unwrap_or(0)
    }

    // -----------------------------------------------------------------------------------------
    // The calls.

    fn setup(&mut self) -> Result<(), Failure> {
        let (start, stop_defined, stop, valid_args) = match self.rng.below(6) {
            0 => (f64::NAN, 0, 0.0, false),
            1 => (0.0, 1, -1.0, false),
            2 => (0.0, 1, f64::INFINITY, false),
            3 => (0.0, 0, 0.0, true),
            _ => (0.0, 1, 0.2 + 2.0 * self.rng.unit(), true),
        };
        let valid = valid_args && self.expect.phase == Phase::Instantiated;
        let call = |i: &Instance| unsafe { (i.api.fmi2SetupExperiment)(i.c, 0, 0.0, start, stop_defined, stop) };
        let got = call(&self.hit);
        self.check(&format!("fmi2SetupExperiment({start}, {stop_defined}, {stop})"), got, valid)?;
        if valid {
            assert_eq!(call(&self.shadow), Status::Ok);
            self.expect.time = start;
            self.expect.stop = (stop_defined != 0).then_some(stop);
        }
        Ok(())
    }

    fn transition(&mut self) -> Result<(), Failure> {
        let which = self.rng.below(4);
        let (name, from, to): (&str, Phase, Phase) = match which {
            0 => ("fmi2EnterInitializationMode", Phase::Instantiated, Phase::Init),
            1 => ("fmi2ExitInitializationMode", Phase::Init, Phase::Step),
            2 => ("fmi2Terminate", Phase::Step, Phase::Terminated),
            _ => ("fmi2Reset", self.expect.phase, Phase::Instantiated),
        };
        let call = |i: &Instance| match which {
            0 => i.enter(),
            1 => i.exit(),
            2 => i.terminate(),
            _ => i.reset(),
        };
        let valid = self.expect.phase == from;
        let got = call(&self.hit);
        self.check(name, got, valid)?;
        if valid {
            let s = call(&self.shadow);
            if !matches!(s, Status::Ok | Status::Warning) {
                return Err(self.fail(format!("the shadow's {name} returned {s:?}")));
            }
            take_messages();
            self.expect.phase = to;
            if which == 3 {
                self.expect = Expect { phase: Phase::Instantiated, time: 0.0, stop: None };
            }
        }
        Ok(())
    }

    fn do_step(&mut self) -> Result<(), Failure> {
        let t = self.expect.time;
        let room = self.expect.stop.map_or(f64::INFINITY, |s| s - t);
        let good_h = [self.h0, self.h0 / 2.0, self.h0 * 2.0, self.h0 * 3.0];
        let (tt, h, valid_args) = match self.rng.below(14) {
            0 => (t, 0.0, false),
            1 => (t, -self.h0, false),
            2 => (t, f64::NAN, false),
            3 => (t, f64::INFINITY, false),
            // Too many internal steps for a model that integrates; the stateless Shaft
            // takes any step, so it is not asked.
            4 if self.name != "Shaft" => (t, *self.rng.pick(&[1e300, f64::MAX, 1e30]), false),
            5 => (f64::NAN, self.h0, false),
            6 => (t + 0.5, self.h0, false),
            7 => (t - self.h0, self.h0, false),
            8 if room.is_finite() => (t, room + 0.01 + self.rng.unit(), false),
            9 if self.rng.chance(0.5) => (t + 1e-3 * self.h0, self.h0, false),
            _ => {
                let h = *self.rng.pick(&good_h);
                if h <= room - 1e-6 {
                    (t, h, true)
                } else if room.is_finite() && room > 1e-3 {
                    (t, room, true)
                } else {
                    (t, h, false)
                }
            }
        };
        // Inputs for the step, valid, on both (as an importer sets them before a step).
        if valid_args && self.expect.phase == Phase::Step && self.rng.chance(0.4) {
            self.hit.drive(t);
            self.shadow.drive(t);
            take_messages();
        }
        let valid = valid_args && self.expect.phase == Phase::Step;
        let before = if valid { Some(self.hit.snapshot_bits()) } else { None };
        let got = self.hit.step(tt, h);
        let what = format!("fmi2DoStep({tt}, {h})");
        if valid && got == Status::Error {
            // A model failure (the physics refused the step): allowed, but the instance must
            // stay at its last good state and the shadow must fail alike.
            self.totals.calls += 1;
            self.totals.model_failures += 1;
            let messages = take_messages();
            self.log.push(format!("{what} -> Error (model): {messages:?}"));
            if self.shadow.step(tt, h) != Status::Error {
                return Err(self.fail(format!("{what} failed on hit but not on the shadow")));
            }
            take_messages();
            if Some(self.hit.snapshot_bits()) != before {
                return Err(self.fail(format!("{what} failed and changed values")));
            }
            // Still at its last good state: with ordinary inputs it steps again, like the shadow.
            for i in [&self.hit, &self.shadow] {
                i.drive(t);
            }
            let (a, b) = (self.hit.step(t, h), self.shadow.step(t, h));
            self.totals.calls += 1;
            // (Both may fail alike when the last good state is itself beyond recovery.)
            if a != b {
                return Err(self.fail(format!(
                    "after the failed {what}, a step with ordinary inputs returned {a:?} (shadow {b:?}): {}",
                    last_error()
                )));
            }
            if matches!(a, Status::Ok | Status::Warning) {
                self.totals.steps += 1;
                self.expect.time = t + h;
            }
            take_messages();
            return Ok(());
        }
        self.check(&what, got, valid)?;
        if valid {
            let s = self.shadow.step(tt, h);
            if !matches!(s, Status::Ok | Status::Warning) {
                return Err(self.fail(format!("the shadow's {what} returned {s:?}: {}", last_error())));
            }
            self.totals.steps += 1;
            self.expect.time = t + h;
            if let Some(stop) = self.expect.stop {
                if (self.expect.time - stop).abs() <= 1e-9 * stop.abs().max(1.0) {
                    self.expect.time = stop;
                }
            }
        }
        Ok(())
    }

    fn set_real(&mut self) -> Result<(), Failure> {
        let n = 1 + self.rng.below(3);
        let mut vrs = Vec::new();
        let mut xs = Vec::new();
        let mut valid = self.expect.phase.can_set();
        let nvars = self.vars().len();
        for _ in 0..n {
            let k = self.rng.below(nvars + 2);
            if k >= nvars {
                vrs.push((nvars + self.rng.below(1000)) as u32);
                xs.push(1.0);
                valid = false;
                continue;
            }
            let v = self.vars()[k].clone();
            vrs.push(v.value_reference);
            if v.kind.var_type() != VarType::Real {
                xs.push(0.0);
                valid = false;
                continue;
            }
            valid &= settable(&v, self.expect.phase);
            let (min, max) = match &v.kind {
                VarKind::Real { min, max, .. } => (*min, *max),
                _ => (None, None),
            };
            let x = match self.rng.below(10) {
                0 => {
                    valid = false;
                    *self.rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY])
                }
                1 if min.is_some() => {
                    valid = false;
                    min.unwrap() - 1.0 - min.unwrap().abs()
                }
                2 if max.is_some() => {
                    valid = false;
                    max.unwrap() + 1.0 + max.unwrap().abs()
                }
                // Extreme but finite: a valid value the physics may not survive (the step
                // then fails, and the instance must stay at its last good state).
                3 | 4 if min.is_none() && max.is_none() && v.causality == Causality::Input => {
                    self.extreme = true;
                    *self.rng.pick(&[1e300, -f64::MAX, f64::MAX, 1e12])
                }
                _ => self.valid_real(&v),
            };
            xs.push(x);
        }
        let null_mode = self.rng.below(12);
        let (pv, px, nn) = match null_mode {
            0 => {
                valid = false;
                (null(), xs.as_ptr(), vrs.len())
            }
            1 => {
                valid = false;
                (vrs.as_ptr(), null(), vrs.len())
            }
            2 => {
                valid = self.expect.phase.can_set();
                (null(), null(), 0)
            }
            _ => (vrs.as_ptr(), xs.as_ptr(), vrs.len()),
        };
        let got = unsafe { (self.hit.api.fmi2SetReal)(self.hit.c, pv, nn, px) };
        self.check(&format!("fmi2SetReal({:?}, {:?}, n {nn})", vrs, xs), got, valid)?;
        if valid {
            let s = unsafe { (self.shadow.api.fmi2SetReal)(self.shadow.c, pv, nn, px) };
            assert_eq!(s, Status::Ok);
        }
        Ok(())
    }

    fn set_integer_or_boolean(&mut self) -> Result<(), Failure> {
        let boolean = self.rng.chance(0.3);
        let want = if boolean { VarType::Boolean } else { VarType::Integer };
        let nvars = self.vars().len();
        let k = self.rng.below(nvars + 1);
        let mut valid = self.expect.phase.can_set();
        let (vr, x) = if k >= nvars {
            valid = false;
            ((nvars + self.rng.below(50)) as u32, 1)
        } else {
            let v = self.vars()[k].clone();
            if v.kind.var_type() != want {
                valid = false;
                (v.value_reference, 1)
            } else {
                valid &= settable(&v, self.expect.phase);
                let x = match (&v.kind, self.rng.below(4)) {
                    (VarKind::Integer { max: Some(hi), .. }, 0) => {
                        valid = false;
                        hi.saturating_add(1 + self.rng.below(100) as i32)
                    }
                    (VarKind::Integer { min: Some(lo), .. }, 1) => {
                        valid = false;
                        lo.saturating_sub(1 + self.rng.below(100) as i32)
                    }
                    (VarKind::Boolean { start }, _) => start.unwrap_or(false) as i32,
                    _ => self.valid_integer(&v),
                };
                (v.value_reference, x)
            }
        };
        let null_values = self.rng.chance(0.08);
        if null_values {
            valid = false;
        }
        let px: *const i32 = if null_values { null() } else { &x };
        let call = |i: &Instance| unsafe {
            if boolean {
                (i.api.fmi2SetBoolean)(i.c, &vr, 1, px)
            } else {
                (i.api.fmi2SetInteger)(i.c, &vr, 1, px)
            }
        };
        let got = call(&self.hit);
        self.check(&format!("fmi2Set{}(vr {vr}, {x})", if boolean { "Boolean" } else { "Integer" }), got, valid)?;
        if valid {
            assert_eq!(call(&self.shadow), Status::Ok);
        }
        Ok(())
    }

    fn set_string(&mut self) -> Result<(), Failure> {
        let strings: Vec<ScalarVariable> =
            self.vars().iter().filter(|v| v.kind.var_type() == VarType::String).cloned().collect();
        let mut valid = self.expect.phase.can_set();
        let (vr, text): (u32, Option<CString>) = match strings.first() {
            Some(v) if self.rng.chance(0.7) => {
                valid &= settable(v, self.expect.phase);
                let start = match &v.kind {
                    VarKind::String { start } => start.clone().unwrap_or_default(),
                    _ => String::new(),
                };
                match self.rng.below(4) {
                    0 => {
                        valid = false;
                        (v.value_reference, None)
                    }
                    1 => {
                        valid = false;
                        (v.value_reference, Some(CString::new(vec![0xff, 0xfe, b'x']).unwrap()))
                    }
                    _ => (v.value_reference, Some(CString::new(start).unwrap())),
                }
            }
            _ => {
                // A variable that is not a String, or an unknown value reference.
                valid = false;
                let others: Vec<u32> = self
                    .vars()
                    .iter()
                    .filter(|v| v.kind.var_type() != VarType::String)
                    .map(|v| v.value_reference)
                    .collect();
                let vr = if self.rng.chance(0.5) && !others.is_empty() {
                    *self.rng.pick(&others)
                } else {
                    (self.vars().len() + self.rng.below(10)) as u32
                };
                (vr, Some(CString::new("x").unwrap()))
            }
        };
        if let Some(v) = self.hit.info.by_vr(vr) {
            if v.kind.var_type() != VarType::String {
                valid = false;
            }
        }
        let p: fmi2String = text.as_ref().map_or(null(), |s| s.as_ptr());
        let call = |i: &Instance| unsafe { (i.api.fmi2SetString)(i.c, &vr, 1, &p) };
        let got = call(&self.hit);
        self.check(&format!("fmi2SetString(vr {vr}, {text:?})"), got, valid)?;
        if valid {
            assert_eq!(call(&self.shadow), Status::Ok);
        }
        Ok(())
    }

    fn get(&mut self) -> Result<(), Failure> {
        let nvars = self.vars().len();
        let ty = *self.rng.pick(&[VarType::Real, VarType::Real, VarType::Integer, VarType::Boolean, VarType::String]);
        let mut valid = self.expect.phase.can_get();
        let mut vrs = Vec::new();
        for _ in 0..1 + self.rng.below(4) {
            let k = self.rng.below(nvars + 1);
            if k >= nvars {
                valid = false;
                vrs.push(u32::MAX - self.rng.below(10) as u32);
            } else {
                let v = &self.vars()[k];
                if v.kind.var_type() != ty && !self.rng.chance(0.2) {
                    // mostly ask for the right type
                    let same: Vec<u32> =
                        self.vars().iter().filter(|v| v.kind.var_type() == ty).map(|v| v.value_reference).collect();
                    if let Some(r) = same.get(self.rng.below(same.len().max(1))) {
                        vrs.push(*r);
                        continue;
                    }
                }
                if self.vars()[k].kind.var_type() != ty {
                    valid = false;
                }
                vrs.push(self.vars()[k].value_reference);
            }
        }
        let null_out = self.rng.chance(0.08);
        if null_out {
            valid = false;
        }
        let n = vrs.len();
        let mut r_hit = vec![0.0f64; n];
        let mut r_sh = vec![0.0f64; n];
        let mut i_hit = vec![0i32; n];
        let mut i_sh = vec![0i32; n];
        let mut s_hit = vec![null::<c_char>(); n];
        let mut s_sh = vec![null::<c_char>(); n];
        let got = unsafe {
            let c = self.hit.c;
            let api = self.hit.api;
            match ty {
                VarType::Real => {
                    (api.fmi2GetReal)(c, vrs.as_ptr(), n, if null_out { null_mut() } else { r_hit.as_mut_ptr() })
                }
                VarType::Integer => {
                    (api.fmi2GetInteger)(c, vrs.as_ptr(), n, if null_out { null_mut() } else { i_hit.as_mut_ptr() })
                }
                VarType::Boolean => {
                    (api.fmi2GetBoolean)(c, vrs.as_ptr(), n, if null_out { null_mut() } else { i_hit.as_mut_ptr() })
                }
                VarType::String => {
                    (api.fmi2GetString)(c, vrs.as_ptr(), n, if null_out { null_mut() } else { s_hit.as_mut_ptr() })
                }
            }
        };
        self.check(&format!("fmi2Get{ty:?}({vrs:?})"), got, valid)?;
        if valid {
            let s = unsafe {
                let c = self.shadow.c;
                let api = self.shadow.api;
                match ty {
                    VarType::Real => (api.fmi2GetReal)(c, vrs.as_ptr(), n, r_sh.as_mut_ptr()),
                    VarType::Integer => (api.fmi2GetInteger)(c, vrs.as_ptr(), n, i_sh.as_mut_ptr()),
                    VarType::Boolean => (api.fmi2GetBoolean)(c, vrs.as_ptr(), n, i_sh.as_mut_ptr()),
                    VarType::String => (api.fmi2GetString)(c, vrs.as_ptr(), n, s_sh.as_mut_ptr()),
                }
            };
            assert_eq!(s, Status::Ok);
            let same = match ty {
                VarType::Real => r_hit.iter().zip(&r_sh).all(|(a, b)| a.to_bits() == b.to_bits()),
                VarType::String => s_hit
                    .iter()
                    .zip(&s_sh)
                    .all(|(a, b)| unsafe { std::ffi::CStr::from_ptr(*a) == std::ffi::CStr::from_ptr(*b) }),
                _ => i_hit == i_sh,
            };
            if !same {
                return Err(self.fail(format!("fmi2Get{ty:?}({vrs:?}) differs from the shadow's")));
            }
        }
        Ok(())
    }

    fn get_state(&mut self) -> Result<(), Failure> {
        let null_out = self.rng.chance(0.1);
        let mut s: fmi2FMUstate = null_mut();
        let got = unsafe { (self.hit.api.fmi2GetFMUstate)(self.hit.c, if null_out { null_mut() } else { &mut s }) };
        self.check("fmi2GetFMUstate", got, !null_out)?;
        if !null_out {
            let sh = self.shadow.get_state();
            self.states.push(Saved { hit: s, shadow: sh, expect: self.expect });
        }
        Ok(())
    }

    fn set_state(&mut self) -> Result<(), Failure> {
        let other_state;
        let (ptr, k): (fmi2FMUstate, Option<usize>) = match self.rng.below(8) {
            0 => (null_mut(), None),
            1 => (JUNK.as_ptr() as fmi2FMUstate, None),
            2 => {
                other_state = self.other.get_state();
                (other_state, None)
            }
            _ if !self.states.is_empty() => {
                let k = self.rng.below(self.states.len());
                (self.states[k].hit, Some(k))
            }
            _ => (null_mut(), None),
        };
        // Sometimes the shadow's copy: a state of another instance of the same model is valid.
        let cross = k.is_some() && self.rng.chance(0.25);
        let ptr = match k {
            Some(k) if cross => self.states[k].shadow,
            _ => ptr,
        };
        let got = self.hit.set_state(ptr);
        self.check(if cross { "fmi2SetFMUstate(the shadow's state)" } else { "fmi2SetFMUstate" }, got, k.is_some())?;
        match k {
            Some(k) => {
                assert_eq!(self.shadow.set_state(self.states[k].shadow), Status::Ok);
                self.expect = self.states[k].expect;
            }
            None if !ptr.is_null() && ptr != JUNK.as_ptr() as fmi2FMUstate => self.other.free_state(ptr),
            None => {}
        }
        Ok(())
    }

    fn free_state(&mut self) -> Result<(), Failure> {
        if self.states.is_empty() || self.rng.chance(0.2) {
            // NULL slot pointer: an error; a slot holding NULL: a no-op.
            let null_slot = self.rng.chance(0.5);
            let mut s: fmi2FMUstate = null_mut();
            let got =
                unsafe { (self.hit.api.fmi2FreeFMUstate)(self.hit.c, if null_slot { null_mut() } else { &mut s }) };
            return self.check("fmi2FreeFMUstate(NULL)", got, !null_slot);
        }
        let k = self.rng.below(self.states.len());
        let saved = self.states.swap_remove(k);
        let mut s = saved.hit;
        let got = unsafe { (self.hit.api.fmi2FreeFMUstate)(self.hit.c, &mut s) };
        self.check("fmi2FreeFMUstate", got, true)?;
        if !s.is_null() {
            return Err(self.fail("fmi2FreeFMUstate did not set the pointer to NULL".into()));
        }
        self.shadow.free_state(saved.shadow);
        Ok(())
    }

    fn serialize(&mut self) -> Result<(), Failure> {
        if self.states.is_empty() {
            return self.get_state();
        }
        let k = self.rng.below(self.states.len());
        let s = self.states[k].hit;
        let mut size = 0usize;
        let got = unsafe { (self.hit.api.fmi2SerializedFMUstateSize)(self.hit.c, s, &mut size) };
        self.check("fmi2SerializedFMUstateSize", got, true)?;
        let short = self.rng.chance(0.15);
        let mut buf = vec![0 as c_char; size];
        let len = if short { size - 1 - self.rng.below(size.min(50)) } else { size };
        let got = unsafe { (self.hit.api.fmi2SerializeFMUstate)(self.hit.c, s, buf.as_mut_ptr(), len) };
        self.check(&format!("fmi2SerializeFMUstate({len} of {size} bytes)"), got, !short)?;
        if !short {
            let bytes: Vec<u8> = buf.iter().map(|&b| b as u8).collect();
            self.blobs.push((bytes, self.states[k].expect));
            if self.blobs.len() > 4 {
                self.blobs.remove(0);
            }
        }
        Ok(())
    }

    fn deserialize(&mut self) -> Result<(), Failure> {
        if self.blobs.is_empty() {
            return self.serialize();
        }
        let k = self.rng.below(self.blobs.len());
        let (good, expect) = self.blobs[k].clone();
        let (bytes, valid, what) = match self.rng.below(8) {
            0 => (good[..self.rng.below(good.len())].to_vec(), false, "truncated"),
            1 => {
                let mut b = good.clone();
                let at = self.rng.below(b.len());
                b[at] ^= 1 << self.rng.below(8);
                (b, false, "a flipped bit")
            }
            2 => ((0..self.rng.below(400)).map(|_| self.rng.next() as u8).collect(), false, "garbage"),
            3 => (self.other_bytes.to_vec(), false, "another model's"),
            _ => (good.clone(), true, "good"),
        };
        let mut s: fmi2FMUstate = null_mut();
        let got = unsafe {
            (self.hit.api.fmi2DeSerializeFMUstate)(self.hit.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s)
        };
        self.check(&format!("fmi2DeSerializeFMUstate({what}, {} bytes)", bytes.len()), got, valid)?;
        if valid {
            // The shadow's counterpart: the same bytes (states of the same model are portable).
            let sh = self.shadow.deserialize(&good).map_err(|e| self.fail(e))?;
            self.states.push(Saved { hit: s, shadow: sh, expect });
        }
        Ok(())
    }

    fn other_calls(&mut self) -> Result<(), Failure> {
        let p = self.expect.phase;
        let c = self.hit.c;
        let api = self.hit.api;
        let mut x = 0.0;
        let mut n = 0;
        let mut st = Status::Ok;
        let mut sp: fmi2String = null();
        let vr = 0u32;
        let (what, got, valid) = unsafe {
            match self.rng.below(12) {
                0 => ("fmi2CancelStep", (api.fmi2CancelStep)(c), false),
                1 => (
                    "fmi2GetDirectionalDerivative",
                    (api.fmi2GetDirectionalDerivative)(c, &vr, 1, &vr, 1, &1.0, &mut x),
                    false,
                ),
                2 => ("fmi2SetRealInputDerivatives", (api.fmi2SetRealInputDerivatives)(c, &vr, 1, &1, &1.0), false),
                3 => ("fmi2GetRealOutputDerivatives", (api.fmi2GetRealOutputDerivatives)(c, &vr, 1, &1, &mut x), false),
                4 => ("fmi2GetStatus", (api.fmi2GetStatus)(c, fmi2DoStepStatus, &mut st), false),
                5 => (
                    "fmi2GetRealStatus(last successful time)",
                    (api.fmi2GetRealStatus)(c, fmi2LastSuccessfulTime, &mut x),
                    p.can_status(),
                ),
                6 => ("fmi2GetRealStatus(pending)", (api.fmi2GetRealStatus)(c, fmi2PendingStatus, &mut x), false),
                7 => (
                    "fmi2GetBooleanStatus(terminated)",
                    (api.fmi2GetBooleanStatus)(c, fmi2Terminated, &mut n),
                    p.can_status(),
                ),
                8 => ("fmi2GetIntegerStatus", (api.fmi2GetIntegerStatus)(c, fmi2DoStepStatus, &mut n), false),
                9 => ("fmi2GetStringStatus", (api.fmi2GetStringStatus)(c, fmi2PendingStatus, &mut sp), false),
                10 => {
                    let cats: Vec<CString> = if self.rng.chance(0.5) {
                        self.hit
                            .info
                            .log_categories
                            .iter()
                            .take(1 + self.rng.below(3))
                            .map(|c| CString::new(c.name.clone()).unwrap())
                            .collect()
                    } else {
                        vec![CString::new("noSuchCategory").unwrap()]
                    };
                    let unknown = cats.iter().any(|c| c.to_bytes() == b"noSuchCategory");
                    let ptrs: Vec<fmi2String> = cats.iter().map(|c| c.as_ptr()).collect();
                    let on = self.rng.below(2) as i32;
                    ("fmi2SetDebugLogging", (api.fmi2SetDebugLogging)(c, on, ptrs.len(), ptrs.as_ptr()), !unknown)
                }
                _ => {
                    // A NULL instance: fmi2Error, nothing to log; the instance is untouched.
                    let e = (api.fmi2DoStep)(null_mut(), 0.0, 1.0, 0);
                    let f = (api.fmi2GetReal)(null_mut(), &vr, 1, &mut x);
                    let g = (api.fmi2SetFMUstate)(null_mut(), null_mut());
                    (api.fmi2FreeInstance)(null_mut());
                    self.totals.calls += 4;
                    if [e, f, g] != [Status::Error; 3] {
                        return Err(self.fail(format!("calls on a NULL instance returned {e:?} {f:?} {g:?}")));
                    }
                    take_messages();
                    return Ok(());
                }
            }
        };
        self.check(what, got, valid)?;
        if what.starts_with("fmi2GetRealStatus(last") && valid && (x - self.expect.time).abs() > 1e-9 * x.abs().max(1.0)
        {
            return Err(self.fail(format!("last successful time {x}, expected {}", self.expect.time)));
        }
        Ok(())
    }

    fn call(&mut self) -> Result<(), Failure> {
        // Weights: steps and sets most often, the rest evenly.
        match self.rng.below(40) {
            0 => self.setup(),
            1..=2 => self.transition(),
            3..=18 => self.do_step(),
            19..=22 => self.set_real(),
            23..=24 => self.set_integer_or_boolean(),
            25 => self.set_string(),
            26..=28 => self.get(),
            29..=30 => self.get_state(),
            31..=32 => self.set_state(),
            33 => self.free_state(),
            34 => self.serialize(),
            35 => self.deserialize(),
            _ => self.other_calls(),
        }
    }

    fn run(&mut self, calls: usize) -> Result<(), Failure> {
        for k in 0..calls {
            // A valid start most of the time, so that sequences get past initialization.
            if k == 2 && self.rng.chance(0.9) && self.expect.phase == Phase::Instantiated {
                for i in [&self.hit, &self.shadow] {
                    assert_eq!(i.enter(), Status::Ok);
                    assert_eq!(i.exit(), Status::Ok);
                }
                self.expect.phase = Phase::Step;
            }
            self.call()?;
            if k % 5 == 4 {
                self.compare()?;
            }
        }
        self.compare()?;
        // After everything: both still usable — a valid step from the current state (if the
        // state allows one) succeeds on both with identical results.
        if self.expect.phase == Phase::Step && self.expect.stop.is_none_or(|s| s - self.expect.time > self.h0) {
            let t = self.expect.time;
            for i in [&self.hit, &self.shadow] {
                i.drive(t);
            }
            let (a, b) = (self.hit.step(t, self.h0), self.shadow.step(t, self.h0));
            // After absurd inputs both may fail alike (their last good state is itself beyond
            // recovery); otherwise the step must succeed.
            if a != b || (!self.extreme && !matches!(a, Status::Ok | Status::Warning)) {
                return Err(self.fail(format!("the final step returned {a:?} (shadow {b:?}): {}", last_error())));
            }
            if matches!(a, Status::Ok | Status::Warning) {
                self.expect.time = t + self.h0;
            }
            take_messages();
            self.compare()?;
        }
        Ok(())
    }
}

impl Drop for Fuzz<'_> {
    fn drop(&mut self) {
        for s in self.states.drain(..) {
            let (mut a, mut b) = (s.hit, s.shadow);
            unsafe {
                (self.hit.api.fmi2FreeFMUstate)(self.hit.c, &mut a);
                (self.shadow.api.fmi2FreeFMUstate)(self.shadow.c, &mut b);
            }
        }
        take_messages();
    }
}

fn env_u64(name: &str, default: u64) -> u64 {
    match std::env::var(name) {
        Ok(v) => {
            let v = v.trim();
            let parsed = if let Some(hex) = v.strip_prefix("0x") { u64::from_str_radix(hex, 16) } else { v.parse() };
            parsed.unwrap_or_else(|_| panic!("{name}={v} is not a number"))
        }
        Err(_) => default,
    }
}

#[test]
fn random_call_sequences_keep_every_invariant() {
    let sequences = env_u64("FUZZ_SEQUENCES", 5000);
    let seed0 = env_u64("FUZZ_SEED", 0x5eed_f00d);
    let calls = env_u64("FUZZ_CALLS", 60) as usize;
    let mut totals = Totals::default();
    let started = Instant::now();
    // Every shipped model; instances of another model, for foreign states and bytes (the
    // Differential's, or the Brake's for a sequence on the Differential).
    let models = shipped();
    let foreign = |name: &str| {
        let other = Instance::initialized(name, None, &[]);
        let s = other.get_state();
        let bytes = other.serialize(s);
        other.free_state(s);
        (other, bytes)
    };
    let (differential, differential_bytes) = foreign("Differential");
    let (brake, brake_bytes) = foreign("Brake");
    let mut failures = Vec::new();
    for k in 0..sequences {
        let seed = seed0.wrapping_add(k);
        let mut rng = Rng(seed);
        let name = rng.pick(&models).as_str();
        let (other, other_bytes) =
            if name == "Differential" { (&brake, &brake_bytes) } else { (&differential, &differential_bytes) };
        take_messages();
        let mut f = Fuzz {
            h0: step_size(name),
            extreme: false,
            rng,
            name,
            hit: Instance::new(name),
            shadow: Instance::new(name),
            other,
            other_bytes,
            expect: Expect { phase: Phase::Instantiated, time: 0.0, stop: None },
            states: Vec::new(),
            blobs: Vec::new(),
            log: Vec::new(),
            totals: &mut totals,
        };
        if let Err(e) = f.run(calls) {
            failures.push(format!("sequence {k}, seed {seed:#x}: {e}"));
            if failures.len() >= 5 {
                break;
            }
        }
        drop(f);
        totals.sequences += 1;
    }
    let secs = started.elapsed().as_secs_f64();
    eprintln!(
        "fuzz: {} sequences, {} calls ({} invalid, {} successful steps, {} model failures), {} failures, {secs:.1} s (FUZZ_SEED={seed0:#x}, FUZZ_CALLS={calls})",
        totals.sequences,
        totals.calls,
        totals.invalid,
        totals.steps,
        totals.model_failures,
        failures.len()
    );
    assert!(failures.is_empty(), "{} failing sequences:\n{}", failures.len(), failures.join("\n\n"));
    assert!(totals.invalid > totals.sequences, "the fuzzer makes invalid calls");
}
