//! A model's resources laid out as an importer's extracted FMU, and file URIs.

use fmi2::ModelInfo;
use std::ffi::CString;
use std::path::Path;

/// Writes every resource of `info` (tire files, vehicle descriptions) under `dir`, as the
/// `resources/` folder of an extracted FMU; creates `dir` and any subfolders. Panics on an I/O
/// error.
pub fn write_resources(info: &ModelInfo, dir: &Path) {
    std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("create {}: {e}", dir.display()));
    for (path, bytes) in &info.resources {
        let file = dir.join(path);
        if let Some(parent) = file.parent() {
            std::fs::create_dir_all(parent).unwrap_or_else(|e| panic!("create {}: {e}", parent.display()));
        }
        std::fs::write(&file, bytes).unwrap_or_else(|e| panic!("write {}: {e}", file.display()));
    }
}

/// The `file://` URI of the absolute directory `dir`, as fmi2Instantiate's
/// fmuResourceLocation. Not escaped: for paths without characters that need escaping (the
/// temporary directories the tests make).
pub fn file_uri(dir: &Path) -> CString {
    CString::new(format!("file://{}", dir.display())).expect("a path without NUL")
}
