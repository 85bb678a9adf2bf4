//! A counting global allocator for allocation tests.
//!
//! [`Counting`] forwards every call to [`System`] and keeps three counters:
//!
//! - [`live_bytes`]: the heap bytes in use by the whole process (allocated minus freed), for
//!   leak tests (memory flat over many cycles);
//! - [`allocated_bytes`]: the bytes allocated by the whole process so far (`realloc` counts its
//!   new size), for the churn of a cycle;
//! - [`thread_allocations`]: the allocation calls (`alloc`, `alloc_zeroed`, `realloc`; not
//!   `dealloc`) made by the current thread, for "no allocation on the hot path" tests, which
//!   stay exact while the test harness runs other tests in parallel threads. [`allocations_in`]
//!   counts those of one closure.
//!
//! A global allocator is chosen per binary, so each test crate that wants the counts declares
//! it, with `test_support::count_allocations!();` at the top level of the test file (or by hand:
//! `#[global_allocator] static A: test_support::alloc::Counting = test_support::alloc::Counting;`).
//! Without it the counters stay at zero.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicI64, AtomicU64, Ordering::Relaxed};

/// The system allocator, counted (see the module documentation).
pub struct Counting;

static LIVE: AtomicI64 = AtomicI64::new(0);
static ALLOCATED: AtomicU64 = AtomicU64::new(0);

thread_local! {
    // `const` and without a destructor: using it never allocates (no recursion into the
    // allocator) and registers nothing at thread exit.
    static CALLS: Cell<u64> = const { Cell::new(0) };
}

/// Books a successful allocation of `new` bytes that replaced one of `old` bytes (0: none).
fn note(new: usize, old: usize) {
    LIVE.fetch_add(new as i64 - old as i64, Relaxed);
    ALLOCATED.fetch_add(new as u64, Relaxed);
    // `try_with`: the thread-locals may be gone while a thread shuts down.
    let _ = CALLS.try_with(|n| n.set(n.get() + 1));
}

// SAFETY: every method forwards its arguments unchanged to `System`, which upholds the
// `GlobalAlloc` contract; the bookkeeping around it only updates atomics and a const-initialised
// thread-local `Cell`, neither of which allocates, unwinds or touches the memory handed out.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller upholds `GlobalAlloc::alloc`'s contract (non-zero size), which is
        // `System.alloc`'s.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            note(layout.size(), 0);
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as for `alloc`.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            note(layout.size(), 0);
        }
        p
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller guarantees that `ptr` was allocated by this allocator (so by
        // `System`) with `layout`, and that `new_size` is valid for it.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            note(new_size, layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size() as i64, Relaxed);
        // SAFETY: the caller guarantees that `ptr` was allocated by this allocator (so by
        // `System`) with `layout`.
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// Heap bytes in use by the process (allocated minus freed since it started).
pub fn live_bytes() -> i64 {
    LIVE.load(Relaxed)
}

/// Heap bytes the process has allocated so far (`realloc` counts its new size).
pub fn allocated_bytes() -> u64 {
    ALLOCATED.load(Relaxed)
}

/// Allocation calls (`alloc`, `alloc_zeroed`, `realloc`) made so far by the current thread.
pub fn thread_allocations() -> u64 {
    CALLS.with(|n| n.get())
}

/// Allocation calls the current thread makes while running `f`.
pub fn allocations_in(f: impl FnOnce()) -> u64 {
    let before = thread_allocations();
    f();
    thread_allocations() - before
}

/// Installs [`Counting`] as the global allocator of the calling crate (write it at the top
/// level of a test file).
#[macro_export]
macro_rules! count_allocations {
    () => {
        #[global_allocator]
        static COUNTING_ALLOCATOR: $crate::alloc::Counting = $crate::alloc::Counting;
    };
}
