//! Malformed and incomplete `.tir` files give errors that name the file, line, section and key.

use powertrain::tire::{MfLongitudinal, TirFile};
use std::path::PathBuf;

fn tir_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles/315_80R22.5_pac2002.tir")
}

fn reference_text() -> String {
    std::fs::read_to_string(tir_path()).unwrap()
}

/// 1-based line number of the first line starting with `start`.
fn line_of(text: &str, start: &str) -> usize {
    text.lines().position(|l| l.trim_start().starts_with(start)).unwrap() + 1
}

fn edit(text: &str, start: &str, replacement: Option<&str>) -> String {
    let mut out = String::new();
    let mut done = false;
    for l in text.lines() {
        if !done && l.trim_start().starts_with(start) {
            done = true;
            if let Some(r) = replacement {
                out.push_str(r);
                out.push('\n');
            }
        } else {
            out.push_str(l);
            out.push('\n');
        }
    }
    assert!(done, "no line starting with {start}");
    out
}

fn mf_error(text: &str) -> String {
    match TirFile::parse(text, "315.tir") {
        Err(e) => e.to_string(),
        Ok(t) => MfLongitudinal::from_tir(&t).unwrap_err().to_string(),
    }
}

#[test]
fn the_reference_file_loads() {
    let mf = MfLongitudinal::load(&tir_path()).unwrap();
    assert_eq!(mf.fnomin, 35000.0);
    assert_eq!(mf.unloaded_radius, 0.548);
    assert_eq!(mf.pcx1, 1.7204);
    assert_eq!(mf.pex4, 2.6509e-6);
    assert_eq!(mf.ptx4, 0.1);
    assert_eq!(mf.vxlow, 1.0);
    assert_eq!((mf.kpumin, mf.kpumax, mf.fzmax), (-1.5, 1.5, 78750.0));
    let t = TirFile::load(&tir_path()).unwrap();
    assert_eq!(t.file_name(), "315_80R22.5_pac2002.tir");
    assert_eq!(t.text("MODEL", "PROPERTY_FILE_FORMAT").unwrap(), "PAC2002");
    assert_eq!(t.number("VERTICAL", "VERTICAL_STIFFNESS").unwrap(), 1e6);
    assert!(t.sections().contains(&"ALIGNING_COEFFICIENTS"));
}

#[test]
fn missing_key_is_named() {
    let text = edit(&reference_text(), "PKX1", None);
    assert_eq!(mf_error(&text), "315.tir: [LONGITUDINAL_COEFFICIENTS] PKX1 is missing");
    let text = edit(&reference_text(), "FNOMIN", None);
    assert_eq!(mf_error(&text), "315.tir: [VERTICAL] FNOMIN is missing");
}

#[test]
fn non_number_is_named_with_its_line() {
    let text = reference_text();
    let line = line_of(&text, "PDX1");
    let text = edit(&text, "PDX1", Some("PDX1                       = abc                  $Longitudinal friction"));
    assert_eq!(mf_error(&text), format!("315.tir:{line} [LONGITUDINAL_COEFFICIENTS] PDX1: 'abc' is not a number"));
    // A scale factor is optional, but present and wrong it is an error too.
    let text = reference_text();
    let line = line_of(&text, "LKX");
    let text = edit(&text, "LKX", Some("LKX = 1.0.0"));
    let e = MfLongitudinal::from_tir(&TirFile::parse(&text, "315.tir").unwrap()).unwrap_err();
    assert_eq!(e.to_string(), format!("315.tir:{line} [SCALING_COEFFICIENTS] LKX: '1.0.0' is not a number"));
    assert_eq!(
        (e.line, e.section.as_deref(), e.key.as_deref()),
        (Some(line), Some("SCALING_COEFFICIENTS"), Some("LKX"))
    );
}

#[test]
fn missing_section_is_named_with_the_key_needed() {
    // Without its header, the longitudinal coefficients would fall into the section before.
    let text = edit(&reference_text(), "[LONGITUDINAL_COEFFICIENTS]", None);
    assert_eq!(mf_error(&text), "315.tir: [LONGITUDINAL_COEFFICIENTS] section is missing (needed for PCX1)");
    let text = edit(&reference_text(), "[DIMENSION]", None);
    assert_eq!(mf_error(&text), "315.tir: [DIMENSION] section is missing (needed for UNLOADED_RADIUS)");
}

#[test]
fn out_of_range_values_are_named() {
    let text = reference_text();
    let line = line_of(&text, "FNOMIN");
    let text = edit(&text, "FNOMIN", Some("FNOMIN = -35000"));
    assert_eq!(mf_error(&text), format!("315.tir:{line} [VERTICAL] FNOMIN: -35000 must be positive"));
    let text = edit(&reference_text(), "TYRESIDE", Some("TYRESIDE = 'MIDDLE'"));
    assert!(mf_error(&text).contains("[MODEL] TYRESIDE: 'MIDDLE' is neither"), "{}", mf_error(&text));
}

#[test]
fn units_must_be_si() {
    let text = reference_text();
    let line = line_of(&text, "LENGTH");
    let e = mf_error(&edit(&text, "LENGTH", Some("LENGTH = 'mm'")));
    assert!(e.starts_with(&format!("315.tir:{line} [UNITS] LENGTH: 'mm' is not SI")), "{e}");
    let e = mf_error(&edit(&text, "FORCE", Some("FORCE = 'pound_force'")));
    assert!(e.contains("[UNITS] FORCE: 'pound_force' is not SI"), "{e}");
    let e = mf_error(&edit(&text, "TIME", None));
    assert_eq!(e, "315.tir: [UNITS] TIME is missing");
    let e = mf_error(&edit(&text, "[UNITS]", Some("[UNIT]")));
    assert_eq!(e, "315.tir: [UNITS] section is missing (needed for LENGTH)");
    let edited = edit(&text, "[UNITS]", None);
    let e = mf_error(&edited);
    assert_eq!(e, format!("315.tir:{} LENGTH is outside any [SECTION]", line_of(&edited, "LENGTH")));
}

#[test]
fn syntax_errors_are_located() {
    let text = reference_text();
    let line = line_of(&text, "PEX2");
    let e = mf_error(&edit(&text, "PEX2", Some("PEX2 0.393")));
    assert_eq!(e, format!("315.tir:{line} [LONGITUDINAL_COEFFICIENTS]: expected 'KEY = value', found 'PEX2 0.393'"));
    let e = mf_error(&edit(&text, "PEX2", Some("PEX2 = ")));
    assert_eq!(e, format!("315.tir:{line} [LONGITUDINAL_COEFFICIENTS] PEX2 has no value"));
    let e = mf_error(&edit(&text, "PEX2", Some("PEX2 = $forgotten")));
    assert_eq!(e, format!("315.tir:{line} [LONGITUDINAL_COEFFICIENTS] PEX2 has no value"));
    let e = mf_error(&edit(&text, "PEX2", Some("PEX1 = 0.5")));
    assert_eq!(
        e,
        format!("315.tir:{line} [LONGITUDINAL_COEFFICIENTS] PEX1 is defined twice (first at line {})", line - 1)
    );
    let mline = line_of(&text, "TYRESIDE");
    let e = mf_error(&edit(&text, "TYRESIDE", Some("TYRESIDE = 'LEFT")));
    assert!(e.starts_with(&format!("315.tir:{mline} [MODEL] TYRESIDE: unterminated quoted string")), "{e}");
    let uline = line_of(&text, "[UNITS]");
    let e = mf_error(&edit(&text, "[UNITS]", Some("[UNITS")));
    assert!(e.starts_with(&format!("315.tir:{uline}: section header '[UNITS' has no closing ']'")), "{e}");
}

#[test]
fn load_names_the_file() {
    let e = TirFile::load(std::path::Path::new("/nonexistent/dir/x.tir")).unwrap_err();
    assert!(e.contains("/nonexistent/dir/x.tir"), "{e}");
    let dir = std::env::temp_dir().join(format!("tire_tir_test_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("broken.tir");
    std::fs::write(&path, edit(&reference_text(), "PKX2", None)).unwrap();
    let e = MfLongitudinal::load(&path).unwrap_err();
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(e, "broken.tir: [LONGITUDINAL_COEFFICIENTS] PKX2 is missing");
}
