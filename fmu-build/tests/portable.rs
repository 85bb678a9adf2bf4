//! Every shipped FMU loads on the systems it promises: its linux64 library needs glibc 2.17 at
//! most and nothing beyond glibc's libraries and libgcc_s, carries no debug sections, and the
//! archive stays small. Reads the FMUs in `$FMU_DIR`, else `<target>/fmu` (where
//! `fmu-build all` writes them); when neither has any, this test packages them itself.

use fmu_build::inspect;
use std::path::PathBuf;
use std::process::Command;

/// The largest FMU archive accepted (a vehicle FMU with its tire file is about 0.93 MB).
const MAX_ARCHIVE_BYTES: u64 = 1_500_000;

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
        if report.archive_bytes > MAX_ARCHIVE_BYTES {
            problems.push(format!("{}: {} bytes, more than {MAX_ARCHIVE_BYTES}", fmu.display(), report.archive_bytes));
        }
        if report.archive_bytes > largest.0 {
            largest = (report.archive_bytes, fmu.display().to_string());
        }
    }
    println!("largest archive: {} bytes ({})", largest.0, largest.1);
    assert!(problems.is_empty(), "not portable (build with scripts/venv's cargo-zigbuild):\n{}", problems.join("\n"));
}
