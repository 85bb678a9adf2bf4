//! The workspace this tool belongs to, and building the shared library in it.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The package whose cdylib serves every model.
pub const LIBRARY_PACKAGE: &str = "fmus";
/// The file cargo writes for it.
pub const LIBRARY_FILE: &str = "libfmus.so";

fn is_workspace_root(dir: &Path) -> bool {
    std::fs::read_to_string(dir.join("Cargo.toml")).is_ok_and(|toml| toml.contains("[workspace]"))
}

/// The workspace root: the parent of this crate's manifest folder as it was at compile time if
/// that still is the workspace, else the nearest folder at or above the current one whose
/// `Cargo.toml` declares a `[workspace]`.
pub fn root() -> Result<PathBuf, String> {
    let compiled = Path::new(env!("CARGO_MANIFEST_DIR")).parent().map(Path::to_path_buf);
    if let Some(dir) = compiled.filter(|d| is_workspace_root(d)) {
        return Ok(dir);
    }
    let cwd = std::env::current_dir().map_err(|e| format!("cannot read the current folder: {e}"))?;
    cwd.ancestors()
        .find(|d| is_workspace_root(d))
        .map(Path::to_path_buf)
        .ok_or_else(|| format!("no cargo workspace (a Cargo.toml with [workspace]) at or above {}", cwd.display()))
}

/// cargo's target folder: `$CARGO_TARGET_DIR` (relative to the root) or `<root>/target`.
pub fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) if !dir.is_empty() => root.join(dir),
        _ => root.join("target"),
    }
}

/// The release shared library cargo builds.
pub fn library_path(root: &Path) -> PathBuf {
    target_dir(root).join("release").join(LIBRARY_FILE)
}

/// Runs `cargo build --release -p fmus` in `root` (cargo from `$CARGO`, else `cargo` on the
/// PATH) and returns the path of the built library.
pub fn build_library(root: &Path) -> Result<PathBuf, String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(&cargo)
        .args(["build", "--release", "-p", LIBRARY_PACKAGE])
        .current_dir(root)
        .status()
        .map_err(|e| format!("cannot run {}: {e}", Path::new(&cargo).display()))?;
    if !status.success() {
        return Err(format!("`cargo build --release -p {LIBRARY_PACKAGE}` failed ({status})"));
    }
    existing_library(root)
}

/// The path of the already built library, or an error saying how to build it.
pub fn existing_library(root: &Path) -> Result<PathBuf, String> {
    let path = library_path(root);
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!("{} not found: build it with `cargo build --release -p {LIBRARY_PACKAGE}`", path.display()))
    }
}
