//! FMU states: get/set/free, serialization and the refusal of foreign or damaged states.

mod common;

use common::*;
use fmi2::ffi::*;
use fmi2::runtime as rt;
use fmi2::state::State;
use std::ffi::c_char;
use std::ptr::null_mut;

fn get_state(f: &Fmu) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { rt::get_fmu_state(f.c, &mut s) }, Status::Ok, "{}", f.last_error());
    assert!(!s.is_null());
    s
}

fn free_state(f: &Fmu, mut s: fmi2FMUstate) {
    assert_eq!(unsafe { rt::free_fmu_state(f.c, &mut s) }, Status::Ok);
    assert!(s.is_null(), "fmi2FreeFMUstate sets the pointer to NULL");
}

fn serialize(f: &Fmu, s: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(unsafe { rt::serialized_fmu_state_size(f.c, s, &mut size) }, Status::Ok, "{}", f.last_error());
    let mut bytes = vec![0u8; size];
    let st = unsafe { rt::serialize_fmu_state(f.c, s, bytes.as_mut_ptr() as *mut c_char, size) };
    assert_eq!(st, Status::Ok, "{}", f.last_error());
    bytes
}

fn deserialize(f: &Fmu, bytes: &[u8]) -> Result<fmi2FMUstate, String> {
    let mut s: fmi2FMUstate = null_mut();
    match unsafe { rt::deserialize_fmu_state(f.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s) } {
        Status::Ok => Ok(s),
        _ => Err(f.last_error()),
    }
}

#[test]
fn get_and_set_roll_back_everything() {
    let f = Fmu::initialized(&INTEGRATOR, Some(10.0));
    assert_eq!(f.set_real(vr::U, 1.0), Status::Ok);
    assert_eq!(f.step(0.0, 0.5), Status::Ok);
    let saved = get_state(&f);
    for i in 0..3 {
        assert_eq!(f.step(0.5 + i as f64 * 0.5, 0.5), Status::Ok);
    }
    assert_eq!(f.set_real(vr::U, 7.0), Status::Ok);
    assert_eq!(f.real(vr::X), 2.0);
    assert_eq!(unsafe { rt::set_fmu_state(f.c, saved) }, Status::Ok);
    assert_eq!(f.time(), 0.5);
    assert_eq!(f.real(vr::X), 0.5);
    assert_eq!(f.real(vr::U), 1.0);
    assert_eq!(f.integer(vr::N), 1);
    assert_eq!(f.step(0.5, 0.5), Status::Ok, "continues from the restored time");
    assert_eq!(f.real(vr::X), 1.0);
    // The same state can be restored again; a state can be overwritten in place.
    assert_eq!(unsafe { rt::set_fmu_state(f.c, saved) }, Status::Ok);
    let mut same = saved;
    assert_eq!(f.step(0.5, 1.5), Status::Ok);
    assert_eq!(unsafe { rt::get_fmu_state(f.c, &mut same) }, Status::Ok);
    assert_eq!(same, saved, "reused");
    assert_eq!(f.step(2.0, 1.0), Status::Ok);
    assert_eq!(unsafe { rt::set_fmu_state(f.c, same) }, Status::Ok);
    assert_eq!(f.time(), 2.0);
    free_state(&f, saved);
    let mut null_state: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { rt::free_fmu_state(f.c, &mut null_state) }, Status::Ok, "freeing NULL is a no-op");
}

#[test]
fn the_call_state_is_part_of_the_fmu_state() {
    let f = Fmu::new(&INTEGRATOR, false);
    assert_eq!(f.setup(0.0, None), Status::Ok);
    let before_init = get_state(&f);
    assert_eq!(f.enter(), Status::Ok);
    assert_eq!(f.exit(), Status::Ok);
    assert_eq!(f.step(0.0, 1.0), Status::Ok);
    assert_eq!(unsafe { rt::terminate(f.c) }, Status::Ok);
    assert_eq!(unsafe { rt::set_fmu_state(f.c, before_init) }, Status::Ok);
    assert_eq!(f.state(), State::Instantiated);
    assert_eq!(f.enter(), Status::Ok);
    free_state(&f, before_init);
}

#[test]
fn bad_fmu_state_arguments() {
    let f = Fmu::initialized(&INTEGRATOR, None);
    unsafe {
        assert_eq!(rt::get_fmu_state(f.c, std::ptr::null_mut()), Status::Error);
        assert!(f.last_error().contains("FMUstate is NULL"));
        assert_eq!(rt::set_fmu_state(f.c, null_mut()), Status::Error);
        assert!(f.last_error().contains("the FMU state is NULL"));
        let mut junk = [0u64; 32];
        assert_eq!(rt::set_fmu_state(f.c, junk.as_mut_ptr() as fmi2FMUstate), Status::Error);
        assert!(f.last_error().contains("not an FMU state of this library"));
        let mut p = junk.as_mut_ptr() as fmi2FMUstate;
        assert_eq!(rt::free_fmu_state(f.c, &mut p), Status::Error);
        assert_eq!(rt::free_fmu_state(f.c, std::ptr::null_mut()), Status::Error);
    }
    assert_eq!(f.step(0.0, 1.0), Status::Ok, "still usable");
}

#[test]
fn a_state_of_another_model_is_refused() {
    let a = Fmu::initialized(&INTEGRATOR, None);
    let b = Fmu::initialized(&INTEGRATOR, None);
    // Same model, other instance: fine.
    let s = get_state(&a);
    assert_eq!(unsafe { rt::set_fmu_state(b.c, s) }, Status::Ok);
    free_state(&a, s);

    // The "Plain" model has no FMU states at all.
    let p = Fmu::initialized(&PLAIN, None);
    let mut out: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { rt::get_fmu_state(p.c, &mut out) }, Status::Error);
    assert!(p.last_error().contains("model Plain does not support FMU states (canGetAndSetFMUstate=\"false\")"));
    let s = get_state(&a);
    assert_eq!(unsafe { rt::set_fmu_state(p.c, s) }, Status::Error);
    let mut size = 0;
    assert_eq!(unsafe { rt::serialized_fmu_state_size(p.c, s, &mut size) }, Status::Error);
    assert!(p.last_error().contains("does not support FMU states"));
    free_state(&a, s);
}

#[test]
fn serialization_round_trip() {
    let f = Fmu::initialized(&INTEGRATOR, Some(5.0));
    let label = std::ffi::CString::new("sérialisé").unwrap();
    assert_eq!(f.set_reals(&[vr::U, vr::FAIL_AT], &[2.0, 4.0]), Status::Ok);
    assert_eq!(f.step(0.0, 0.25), Status::Ok);
    assert_eq!(f.step(0.25, 0.25), Status::Ok);
    let s = get_state(&f);
    let bytes = serialize(&f, s);
    assert_eq!(&bytes[..8], b"PTFMUST\0");
    assert_eq!(u32::from_le_bytes(bytes[8..12].try_into().unwrap()), 1, "format version");
    free_state(&f, s);

    // Into a fresh instance of the same model: everything comes back, including the clock.
    let g = Fmu::new(&INTEGRATOR, false);
    unsafe { rt::set_string(g.c, &vr::LABEL, 1, &label.as_ptr()) };
    let restored = deserialize(&g, &bytes).expect("deserializes");
    assert_eq!(unsafe { rt::set_fmu_state(g.c, restored) }, Status::Ok);
    assert_eq!(g.state(), State::StepComplete);
    assert_eq!(g.time(), 0.5);
    assert_eq!(g.real(vr::X), 1.0);
    assert_eq!(g.real(vr::FAIL_AT), 4.0);
    assert_eq!(g.string(vr::LABEL), "none", "the string value of the state, not the one set before");
    assert_eq!(g.integer(vr::N), 2);
    assert_eq!(g.step(0.5, 0.25), Status::Ok);
    assert_eq!(g.real(vr::X), 1.5);
    assert_eq!(g.step(0.75, 5.0), Status::Error, "the stop time came back too");
    // Deserializing into an existing state overwrites it.
    let mut again = restored;
    let st = unsafe { rt::deserialize_fmu_state(g.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut again) };
    assert_eq!(st, Status::Ok);
    assert_eq!(again, restored);
    assert_eq!(serialize(&g, again), bytes, "byte-identical after a round trip");
    free_state(&g, again);

    // A buffer that is too small is refused.
    let s = get_state(&g);
    let mut small = vec![0u8; 10];
    let st = unsafe { rt::serialize_fmu_state(g.c, s, small.as_mut_ptr() as *mut c_char, small.len()) };
    assert_eq!(st, Status::Error);
    assert!(g.last_error().contains("the buffer has 10 bytes"));
    free_state(&g, s);
}

#[test]
fn damaged_or_foreign_bytes_are_refused() {
    let f = Fmu::initialized(&INTEGRATOR, None);
    assert_eq!(f.step(0.0, 1.0), Status::Ok);
    let s = get_state(&f);
    let bytes = serialize(&f, s);
    free_state(&f, s);

    let err = |b: &[u8]| deserialize(&f, b).expect_err("refused");
    assert!(err(&bytes[..bytes.len() - 1]).contains("truncated"), "{}", err(&bytes[..bytes.len() - 1]));
    assert!(err(&bytes[..5]).contains("truncated"));
    assert!(err(&[]).contains("truncated"));
    let mut corrupted = bytes.clone();
    corrupted[40] ^= 0x10;
    assert!(err(&corrupted).contains("corrupted (checksum mismatch)"));
    let mut magic = bytes.clone();
    magic[0] = b'X';
    assert!(err(&magic).contains("wrong magic"));
    let mut version = bytes.clone();
    version[8..12].copy_from_slice(&2u32.to_le_bytes());
    assert!(err(&version).contains("format version 2; this library reads version 1"));
    let mut longer = bytes.clone();
    longer.push(0);
    assert!(err(&longer).contains("bytes were passed"));
    assert!(deserialize(&f, &bytes).is_ok_and(|s| {
        free_state(&f, s);
        true
    }));
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { rt::deserialize_fmu_state(f.c, std::ptr::null(), 10, &mut st) }, Status::Error);

    // Another model's state: re-checksummed so that only the GUID is wrong.
    let other = "{11111111-2222-3333-4444-555555555555}";
    let guid_len = u32::from_le_bytes(bytes[20..24].try_into().unwrap()) as usize;
    assert_eq!(guid_len, other.len());
    let mut foreign = bytes.clone();
    foreign[24..24 + guid_len].copy_from_slice(other.as_bytes());
    let n = foreign.len();
    let sum = fmi2::snapshot::fnv1a(&foreign[..n - 8]);
    foreign[n - 8..].copy_from_slice(&sum.to_le_bytes());
    let e = err(&foreign);
    assert!(e.contains(&format!("belongs to the model with GUID {other}, not to Integrator")), "{e}");
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.step(1.0, 1.0), Status::Ok, "still usable");

    // And the model without serialization refuses the bytes outright.
    let p = Fmu::initialized(&PLAIN, None);
    let e = deserialize(&p, &bytes).expect_err("refused");
    assert!(e.contains("does not support FMU states"), "{e}");
}
