//! Helpers shared by the workspace's test crates (and only by them: `publish = false`).
//!
//! - [`alloc`]: [`Counting`](alloc::Counting), a global allocator that counts the live heap
//!   bytes and the bytes allocated by the process, and the allocation calls of each thread.
//!   A test crate installs it with one line, [`count_allocations!()`](count_allocations).
//! - `logger` (feature `fmi`): the recording FMI logger, the callback set that passes it, and
//!   the helpers that take what it recorded.
//! - `fmu` (feature `fmi`): a model's resources written out as an importer's extracted FMU,
//!   and the `file://` URI of a directory.
//!
//! Specific helpers stay in their test crate: the in-process runtime harness and test model of
//! `crates/fmi2/tests/common`, the libloading importer of `tests/lib.rs` (abi-tests), glibc's
//! `mallinfo2` in `tests/load_cycles.rs`.

#![deny(unsafe_op_in_unsafe_fn)]

pub mod alloc;
#[cfg(feature = "fmi")]
pub mod fmu;
#[cfg(feature = "fmi")]
pub mod logger;
