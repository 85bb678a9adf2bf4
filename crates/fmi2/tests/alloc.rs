//! The hot path does not allocate: after initialization, `fmi2DoStep`, `fmi2SetReal` and
//! `fmi2GetReal` (and the rollback copy of the values) run without a heap allocation.
//! A counting global allocator (test-support's) counts the allocations of the current thread.

mod common;

use common::*;
use fmi2::ffi::Status;
use fmi2::model::Values;
use test_support::alloc::thread_allocations;

test_support::count_allocations!();

#[test]
fn stepping_setting_and_getting_do_not_allocate() {
    let f = Fmu::initialized(&INTEGRATOR, Some(10.0));
    // One warm-up step: the rollback copy's strings get their capacity.
    assert_eq!(f.step(0.0, 1e-3), Status::Ok);
    let vrs = [vr::X, vr::Y];
    let mut out = [0.0; 2];
    let before = thread_allocations();
    for i in 1..1000 {
        let u = i as f64 * 1e-3;
        assert_eq!(f.set_real(vr::U, u), Status::Ok);
        let s = unsafe { fmi2::runtime::get_real(f.c, vrs.as_ptr(), 2, out.as_mut_ptr()) };
        assert_eq!(s, Status::Ok);
        assert_eq!(out[1], u, "direct feedthrough");
        assert_eq!(f.step(i as f64 * 1e-3, 1e-3), Status::Ok);
    }
    assert_eq!(thread_allocations() - before, 0, "allocations on the hot path");
    assert!((f.time() - 1.0).abs() < 1e-15);
}

#[test]
fn values_copy_from_reuses_storage() {
    let info = INTEGRATOR_INFO();
    let mut a = Values::from_info(&info);
    let mut b = Values::from_info(&info);
    b.set_real(vr::X, 3.0);
    b.set_string(vr::LABEL, "a longer label than before");
    a.copy_from(&b);
    assert_eq!(a, b);
    b.set_real(vr::X, 4.0);
    b.set_string(vr::LABEL, "short");
    let before = thread_allocations();
    a.copy_from(&b);
    assert_eq!(thread_allocations() - before, 0);
    assert_eq!(a, b);
}

#[allow(non_snake_case)]
fn INTEGRATOR_INFO() -> std::sync::Arc<fmi2::ModelInfo> {
    use fmi2::ModelType;
    INTEGRATOR.info(None).unwrap()
}
