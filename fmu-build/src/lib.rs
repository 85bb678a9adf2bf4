//! Packaging of FMI 2.0 co-simulation FMUs.
//!
//! - [`package`]: one [`fmi2::ModelInfo`] + the shared library → one `.fmu` archive;
//! - [`docs`]: the archive's `documentation/index.html`;
//! - [`golden`]: the committed `modelDescription/*.xml` files, written and checked;
//! - [`inspect`]: what a packaged library needs from the system (ELF headers);
//! - [`ssp`]: a description as an SSP of block FMUs (`--ssp`);
//! - [`ecu`]: a vehicle FMU with its control block as an ECU in the loop (`--ssp --ecu`);
//! - [`workspace`]: finding the workspace and building the portable, stripped `libfmus.so`.
//!
//! Nothing here knows a particular model: everything is driven by `ModelInfo`.

pub mod docs;
pub mod ecu;
pub mod golden;
pub mod inspect;
pub mod package;
pub mod partition;
pub mod ssp;
pub mod workspace;

/// Writes `contents` to `path` through a temporary file in the same folder and a rename, so that
/// `path` either keeps its old contents or gets the complete new ones, never a partial file.
pub fn write_atomically(path: &std::path::Path, contents: &[u8]) -> Result<(), String> {
    use std::io::Write;
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or_else(|| std::path::Path::new("."));
    let file_name = path.file_name().ok_or_else(|| format!("{}: not a file path", path.display()))?.to_string_lossy();
    let tmp = dir.join(format!(".{file_name}.tmp-{}", std::process::id()));
    let result = (|| {
        let mut file = std::fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
        file.write_all(contents).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
        file.sync_all().map_err(|e| format!("cannot sync {}: {e}", tmp.display()))?;
        std::fs::rename(&tmp, path).map_err(|e| format!("cannot rename {} to {}: {e}", tmp.display(), path.display()))
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
