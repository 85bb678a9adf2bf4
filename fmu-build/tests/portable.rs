//! Every shipped FMU loads on the systems it promises: its linux64 library needs glibc 2.17 at
//! most and nothing beyond glibc's libraries and libgcc_s; its win64 library (where the
//! toolchain built one; required with `REQUIRE_WIN64=1`, as CI sets) imports only Windows'
//! own DLLs and exports the FMI functions; neither carries debug sections, and the archive
//! stays small. Reads the FMUs in `$FMU_DIR`, else `<target>/fmu` (where `fmu-build all`
//! writes them); when neither has any, this test packages them itself.

use fmu_build::inspect;
use std::path::PathBuf;
use std::process::Command;

/// The largest FMU archive accepted with a linux64 library only (a vehicle FMU with its tire
/// file is about 0.92 MB), and with linux64 and win64 (about 2.1 MB).
const MAX_LINUX_ARCHIVE_BYTES: u64 = 1_500_000;
const MAX_TWO_PLATFORM_ARCHIVE_BYTES: u64 = 3_000_000;

fn shipped_fmus() -> Vec<PathBuf> {
    let root = fmu_build::workspace::root().unwrap();
    let dir = std::env::var_os("FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| fmu_build::workspace::target_dir(&root).join("fmu"));
    let list = |dir: &PathBuf| -> Vec<PathBuf> {
        let mut fmus: Vec<PathBuf> = std::fs::read_dir(dir)
            .map(|r| {
                r.filter_map(|e| e.ok().map(|e| e.path()))
                    .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
                    .collect()
            })
            .unwrap_or_default();
        fmus.sort();
        fmus
    };
    let mut fmus = list(&dir);
    if fmus.is_empty() {
        let out = std::env::temp_dir().join(format!("fmu-build-portable-{}", std::process::id()));
        let status = Command::new(env!("CARGO_BIN_EXE_fmu-build")).args(["all", "--out"]).arg(&out).status().unwrap();
        assert!(status.success(), "fmu-build all --out {} failed", out.display());
        fmus = list(&out);
    }
    let expected = fmus::shipped_models().unwrap().len();
    assert!(fmus.len() >= expected, "{} FMUs in {}, {expected} models shipped", fmus.len(), dir.display());
    fmus
}

#[test]
fn every_shipped_library_loads_on_glibc_2_17_and_carries_no_debug_info() {
    let mut problems = Vec::new();
    let mut largest = (0, String::new());
    let require_win64 = std::env::var_os("REQUIRE_WIN64").is_some_and(|v| v == "1");
    for fmu in shipped_fmus() {
        let report = inspect::inspect_fmu(&fmu).unwrap();
        for line in inspect::describe(&report) {
            println!("{line}");
        }
        let linux: Vec<_> = report.libraries.iter().filter(|l| l.name.contains("/linux64/")).collect();
        assert_eq!(linux.len(), 1, "{}: one linux64 library", fmu.display());
        let lib = linux[0];
        // The baseline must be read from the file, not assumed: a library without any versioned
        // glibc symbol would mean the reader missed the version table.
        assert!(lib.newest_glibc.is_some(), "{}: no GLIBC symbol version read", fmu.display());
        assert!(lib.needed.iter().any(|n| n == "libc.so.6"), "{}: needs {:?}", fmu.display(), lib.needed);
        problems.extend(report.problems().into_iter().map(|p| format!("{}: {p}", fmu.display())));
        let windows: Vec<_> = report.libraries.iter().filter(|l| l.name.contains("/win64/")).collect();
        if windows.is_empty() && require_win64 {
            problems.push(format!("{}: no win64 library (REQUIRE_WIN64=1)", fmu.display()));
        }
        for dll in &windows {
            assert!(
                dll.needed.iter().any(|n| n.eq_ignore_ascii_case("KERNEL32.dll")),
                "{}: imports {:?}",
                dll.name,
                dll.needed
            );
            let mut fmi: Vec<&str> = dll.exports.iter().map(String::as_str).filter(|e| e.starts_with("fmi2")).collect();
            fmi.sort();
            fmi.dedup();
            if fmi.len() != 34 || dll.exports.len() != 34 {
                problems.push(format!("{}: exports {:?}, not the 34 fmi2 functions alone", dll.name, dll.exports));
            }
        }
        let limit = if windows.is_empty() { MAX_LINUX_ARCHIVE_BYTES } else { MAX_TWO_PLATFORM_ARCHIVE_BYTES };
        if report.archive_bytes > limit {
            problems.push(format!("{}: {} bytes, more than {limit}", fmu.display(), report.archive_bytes));
        }
        if report.archive_bytes > largest.0 {
            largest = (report.archive_bytes, fmu.display().to_string());
        }
    }
    println!("largest archive: {} bytes ({})", largest.0, largest.1);
    assert!(problems.is_empty(), "not portable (build with scripts/venv's cargo-zigbuild):\n{}", problems.join("\n"));
}
