//! Helpers for loading libfmus.so through its C ABI.
