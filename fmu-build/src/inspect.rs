//! What a packaged library needs from the system it is loaded on, read from its ELF headers
//! (goblin), and whether that fits the platform baseline the FMUs promise:
//!
//! - linux64: only glibc's own libraries (libc, libm, libpthread, libdl, the dynamic loader)
//!   and libgcc_s, and no versioned glibc symbol newer than 2.17 (the manylinux2014 baseline);
//! - win64: only DLLs every Windows since 7 has (no libgcc, libwinpthread or MSVC runtime to
//!   ship beside it);
//! - no debug section in a shipped library (the debug info is kept beside the build).

use crate::workspace::GLIBC_BASELINE;
use goblin::elf::Elf;
use goblin::pe::PE;
use std::io::Read;
use std::path::{Path, PathBuf};

/// The libraries a linux64 FMU binary may need: glibc's (the dynamic loader included, which
/// every x86_64 glibc system has under this name) and libgcc_s.
pub const LINUX_SYSTEM_LIBRARIES: [&str; 6] =
    ["libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "ld-linux-x86-64.so.2", "libgcc_s.so.1"];

/// The DLLs a win64 FMU binary may import: Windows' own, present since Windows 7 (compared
/// without regard to case, as Windows does).
pub const WINDOWS_SYSTEM_LIBRARIES: [&str; 6] =
    ["KERNEL32.dll", "ADVAPI32.dll", "msvcrt.dll", "ntdll.dll", "USERENV.dll", "WS2_32.dll"];

/// One shared library as the loader sees it.
#[derive(Clone, Debug, Default)]
pub struct LibraryReport {
    /// The archive entry (or file) it was read from.
    pub name: String,
    pub bytes: usize,
    /// DT_NEEDED entries (ELF) or imported DLLs (PE).
    pub needed: Vec<String>,
    /// Exported function names (PE only).
    pub exports: Vec<String>,
    /// Every symbol version it requires, as `library:version`.
    pub versions: Vec<String>,
    /// The newest `GLIBC_x.y[.z]` version it requires.
    pub newest_glibc: Option<Vec<u32>>,
    /// Sections whose name starts with `.debug` or `.zdebug`.
    pub debug_sections: Vec<String>,
    /// What does not fit the baseline; empty when it loads wherever the baseline holds.
    pub problems: Vec<String>,
}

/// `GLIBC_2.17` → `[2, 17]`; `None` for other version names (`GLIBC_PRIVATE`, `GCC_3.0`).
pub fn glibc_version(name: &str) -> Option<Vec<u32>> {
    let numbers = name.strip_prefix("GLIBC_")?;
    numbers.split('.').map(|n| n.parse().ok()).collect()
}

fn dotted(v: &[u32]) -> String {
    v.iter().map(u32::to_string).collect::<Vec<_>>().join(".")
}

/// Reads an ELF shared library for linux64 and checks it against the baseline.
pub fn inspect_linux(name: &str, bytes: &[u8]) -> Result<LibraryReport, String> {
    let elf = Elf::parse(bytes).map_err(|e| format!("{name}: not an ELF file: {e}"))?;
    let mut r = LibraryReport { name: name.to_string(), bytes: bytes.len(), ..Default::default() };
    r.needed = elf.libraries.iter().map(|s| s.to_string()).collect();
    if let Some(verneed) = &elf.verneed {
        for need in verneed.iter() {
            let file = elf.dynstrtab.get_at(need.vn_file).unwrap_or("?");
            for aux in need.iter() {
                let version = elf.dynstrtab.get_at(aux.vna_name).unwrap_or("?");
                r.versions.push(format!("{file}:{version}"));
                if version.starts_with("GLIBC_") {
                    match glibc_version(version) {
                        Some(v) => {
                            if r.newest_glibc.as_ref().is_none_or(|n| v > *n) {
                                r.newest_glibc = Some(v);
                            }
                        }
                        None => r.problems.push(format!("needs {version} of {file}, which is not a public version")),
                    }
                }
            }
        }
    }
    for sh in &elf.section_headers {
        let section = elf.shdr_strtab.get_at(sh.sh_name).unwrap_or("");
        if section.starts_with(".debug") || section.starts_with(".zdebug") {
            r.debug_sections.push(section.to_string());
        }
    }
    for lib in &r.needed {
        if !LINUX_SYSTEM_LIBRARIES.contains(&lib.as_str()) {
            r.problems.push(format!("needs {lib}, which is not one of {}", LINUX_SYSTEM_LIBRARIES.join(", ")));
        }
    }
    let baseline = [GLIBC_BASELINE.0, GLIBC_BASELINE.1];
    for v in &r.versions {
        if let Some(ver) = v.split_once(':').and_then(|(_, ver)| glibc_version(ver)) {
            if ver.as_slice() > baseline.as_slice() {
                r.problems.push(format!("needs {v}, newer than glibc {}", dotted(&baseline)));
            }
        }
    }
    if !r.debug_sections.is_empty() {
        r.problems.push(format!("carries debug sections {}", r.debug_sections.join(" ")));
    }
    Ok(r)
}

/// Reads a win64 DLL and checks its imports against [`WINDOWS_SYSTEM_LIBRARIES`].
pub fn inspect_windows(name: &str, bytes: &[u8]) -> Result<LibraryReport, String> {
    let pe = PE::parse(bytes).map_err(|e| format!("{name}: not a PE file: {e}"))?;
    let mut r = LibraryReport { name: name.to_string(), bytes: bytes.len(), ..Default::default() };
    if !pe.is_64 {
        r.problems.push("is not a 64-bit DLL".to_string());
    }
    r.needed = pe.libraries.iter().map(|s| s.to_string()).collect();
    r.exports = pe.exports.iter().filter_map(|e| e.name.map(str::to_string)).collect();
    for section in &pe.sections {
        // Names longer than 8 bytes (.debug_info, .gnu_debuglink) are "/N" in the header, an
        // offset into the COFF string table; goblin resolves them.
        let short = String::from_utf8_lossy(&section.name).trim_end_matches('\0').to_string();
        let section_name = section.real_name.clone().unwrap_or(short);
        if section_name.starts_with(".debug") || section_name.starts_with(".zdebug") || section_name.starts_with('/') {
            r.debug_sections.push(section_name);
        }
    }
    for lib in &r.needed {
        if !WINDOWS_SYSTEM_LIBRARIES.iter().any(|s| s.eq_ignore_ascii_case(lib)) {
            r.problems.push(format!("imports {lib}, which is not one of {}", WINDOWS_SYSTEM_LIBRARIES.join(", ")));
        }
    }
    if !r.debug_sections.is_empty() {
        r.problems.push(format!("carries debug sections {}", r.debug_sections.join(" ")));
    }
    Ok(r)
}

/// One FMU archive and the libraries inside it.
#[derive(Clone, Debug)]
pub struct FmuReport {
    pub path: PathBuf,
    pub archive_bytes: u64,
    pub libraries: Vec<LibraryReport>,
}

impl FmuReport {
    /// Every problem of every library, prefixed with its name.
    pub fn problems(&self) -> Vec<String> {
        self.libraries.iter().flat_map(|l| l.problems.iter().map(move |p| format!("{}: {p}", l.name))).collect()
    }
}

/// Reads every `binaries/<platform>/...` entry of the FMU at `path`. linux64 and win64
/// libraries are checked; libraries of other platforms are listed with their size.
pub fn inspect_fmu(path: &Path) -> Result<FmuReport, String> {
    let file = std::fs::File::open(path).map_err(|e| format!("cannot open {}: {e}", path.display()))?;
    let archive_bytes = file.metadata().map_err(|e| format!("{}: {e}", path.display()))?.len();
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: not a zip archive: {e}", path.display()))?;
    let mut libraries = Vec::new();
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|e| format!("{}: entry {i}: {e}", path.display()))?;
        let name = entry.name().map_err(|e| format!("{}: entry {i}: {e}", path.display()))?.to_string();
        let Some(platform) = name.strip_prefix("binaries/").and_then(|rest| rest.split('/').next()) else {
            continue;
        };
        if name.ends_with('/') {
            continue;
        }
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).map_err(|e| format!("{}: {name}: {e}", path.display()))?;
        libraries.push(match platform {
            "linux64" => inspect_linux(&name, &bytes)?,
            "win64" => inspect_windows(&name, &bytes)?,
            _ => LibraryReport { name, bytes: bytes.len(), ..Default::default() },
        });
    }
    if libraries.is_empty() {
        return Err(format!("{}: no binaries/ entry", path.display()));
    }
    Ok(FmuReport { path: path.to_path_buf(), archive_bytes, libraries })
}

/// One line per library: sizes, needed libraries, newest glibc version, debug sections.
pub fn describe(report: &FmuReport) -> Vec<String> {
    let fmu = report.path.file_name().unwrap_or_default().to_string_lossy();
    report
        .libraries
        .iter()
        .map(|l| {
            let mut line =
                format!("{fmu}: {} kB archive, {} {} kB", report.archive_bytes / 1024, l.name, l.bytes / 1024);
            if !l.needed.is_empty() {
                line += &format!(", needs {}", l.needed.join(" "));
            }
            if let Some(v) = &l.newest_glibc {
                line += &format!(", newest glibc symbol {}", dotted(v));
            }
            if !l.exports.is_empty() {
                line += &format!(", exports {} functions", l.exports.len());
            }
            if l.name.contains("/linux64/") || l.name.contains("/win64/") {
                line += &format!(", {} debug sections", l.debug_sections.len());
            }
            line
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glibc_versions_order_numerically() {
        assert_eq!(glibc_version("GLIBC_2.2.5"), Some(vec![2, 2, 5]));
        assert_eq!(glibc_version("GLIBC_2.17"), Some(vec![2, 17]));
        assert_eq!(glibc_version("GLIBC_PRIVATE"), None);
        assert_eq!(glibc_version("GCC_3.0"), None);
        // 2.2.5 < 2.14 < 2.17 < 2.29 (numeric, not lexicographic, order)
        let v: Vec<Vec<u32>> = ["GLIBC_2.2.5", "GLIBC_2.14", "GLIBC_2.17", "GLIBC_2.29"]
            .iter()
            .map(|s| glibc_version(s).unwrap())
            .collect();
        assert!(v.windows(2).all(|w| w[0] < w[1]));
    }

    #[test]
    fn a_non_elf_file_is_refused() {
        assert!(inspect_linux("x.so", b"MZ not an ELF").unwrap_err().contains("not an ELF file"));
        assert!(inspect_windows("x.dll", b"\x7fELF not a PE").unwrap_err().contains("not a PE file"));
    }

    /// The test binary itself is linked against this machine's glibc with debug info: the
    /// checks must see what it needs.
    #[test]
    fn reads_a_real_elf_file() {
        let exe = std::env::current_exe().unwrap();
        let bytes = std::fs::read(&exe).unwrap();
        let r = inspect_linux("self", &bytes).unwrap();
        assert!(r.needed.iter().any(|l| l == "libc.so.6"), "{:?}", r.needed);
        assert!(r.versions.iter().any(|v| v.starts_with("libc.so.6:GLIBC_")), "{:?}", r.versions);
        assert!(r.newest_glibc.is_some());
    }
}
