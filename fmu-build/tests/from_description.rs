//! `fmu-build --from`: a bad description is reported with file, line and item, and nothing is
//! written; a good one is packaged.

use std::process::Command;

fn fmu_build(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fmu-build")).args(args).output().unwrap();
    (out.status.success(), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn a_bad_description_writes_nothing() {
    let dir = std::env::temp_dir().join(format!("fmu-build-from-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.toml");
    std::fs::write(&file, "name = \"bad\"\n\n[blocks.J]\ntype = \"inertia\"\nJ = 0.0\n").unwrap();
    let out = dir.join("out");
    let (ok, err) = fmu_build(&["--from", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--no-build"]);
    assert!(!ok);
    assert!(err.contains("bad.toml:5:") && err.contains("block 'J'") && err.contains("'J' = 0"), "{err}");
    assert!(!out.exists() || std::fs::read_dir(&out).unwrap().next().is_none(), "nothing is written");
    std::fs::remove_dir_all(&dir).ok();
}
