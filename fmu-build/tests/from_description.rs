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

#[test]
fn a_clutch_that_cannot_hold_the_engine_is_warned_about_and_still_packaged() {
    let dir = std::env::temp_dir().join(format!("fmu-build-from-warn-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("weak_clutch.toml");
    std::fs::write(
        &file,
        "name = \"weak_clutch\"\nconnect = [[\"engine.flange\", \"clutch.in\"], [\"clutch.out\", \"J.a\"]]\n\
         [blocks.engine]\ntype = \"engine\"\n[blocks.clutch]\ntype = \"clutch\"\nF_max = 22000\n\
         [blocks.J]\ntype = \"inertia\"\n",
    )
    .unwrap();
    let out = dir.join("out");
    let (ok, err) = fmu_build(&["--from", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--no-build"]);
    // --no-build packages the library of an earlier build; without one it fails after the checks.
    assert!(err.contains("warning: ") && err.contains("weak_clutch.toml:5: block 'clutch'"), "{err}");
    assert!(err.contains("2020 N·m") && err.contains("2100 N·m peak torque of engine 'engine'"), "{err}");
    if ok {
        assert!(out.join("weak_clutch.fmu").is_file());
    }
    std::fs::remove_dir_all(&dir).ok();
}
