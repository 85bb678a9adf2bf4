//! A bad description gets an error naming the file, the line and the item.

use powertrain::assembly::desc::{read_text, MAX_TEXT_BYTES};
use powertrain::assembly::{Assembly, Description, NoOverrides};
use std::path::Path;

const GOOD: &str = r#"name = "two_masses"
connect = [
  ["J1.a", "shaft.a"],
  ["shaft.b", "J2.a"],
]

[blocks.J1]
type = "inertia"
J = 1.0
w_start = 1.0

[blocks.shaft]
type = "shaft"
c = 1000.0
k = 1.0

[blocks.J2]
type = "inertia"
J = 2.0
"#;

fn build(text: &str) -> Result<Assembly, String> {
    let d = Description::parse(text, "truck.toml")?;
    Ok(Assembly::new(&d, &NoOverrides, Path::new("."))?)
}

#[allow(clippy::err_expect, reason = "expect_err would print the whole assembly's Debug on failure")]
fn error(text: &str) -> String {
    build(text).err().expect("the description must be refused")
}

/// 1-based line of the first line of `text` containing `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).expect("needle in text") + 1
}

#[test]
fn the_good_description_builds_and_oscillates() {
    let mut a = build(GOOD).unwrap();
    for _ in 0..1000 {
        a.step().unwrap();
    }
}

#[test]
fn unknown_block_type() {
    let t = GOOD.replace("type = \"shaft\"", "type = \"shaft_x\"");
    let e = error(&t);
    assert!(e.starts_with(&format!("truck.toml:{}:", line_of(&t, "shaft_x"))), "{e}");
    assert!(e.contains("'shaft'") && e.contains("unknown block type 'shaft_x'"), "{e}");
}

#[test]
fn unknown_parameter() {
    let t = GOOD.replace("k = 1.0", "kk = 1.0");
    let e = error(&t);
    assert!(e.starts_with(&format!("truck.toml:{}:", line_of(&t, "kk = "))), "{e}");
    assert!(
        e.contains("block 'shaft'") && e.contains("unknown parameter 'kk'") && e.contains("known: c, k, phi_i"),
        "{e}"
    );
}

#[test]
fn parameter_out_of_range_names_value_and_range() {
    let t = GOOD.replace("J = 2.0", "J = -2.0");
    let e = error(&t);
    assert!(e.starts_with(&format!("truck.toml:{}:", line_of(&t, "J = -2.0"))), "{e}");
    assert!(e.contains("block 'J2'") && e.contains("'J' = -2") && e.contains("[1e-9, 1000000]"), "{e}");
}

#[test]
fn a_port_left_unconnected() {
    let t = GOOD.replace("  [\"shaft.b\", \"J2.a\"],\n", "");
    let e = error(&t);
    // Both ends of the removed connection are open; the first block in order is reported.
    assert!(e.contains("port 'J2.a' is not connected"), "{e}");
    assert!(e.starts_with(&format!("truck.toml:{}:", line_of(&t, "[blocks.J2]"))), "{e}");
}

#[test]
fn two_connections_on_one_port() {
    let t = GOOD.replace("  [\"shaft.b\", \"J2.a\"],\n", "  [\"shaft.b\", \"J2.a\"],\n  [\"J1.b\", \"J2.a\"],\n");
    let e = error(&t);
    assert!(e.starts_with(&format!("truck.toml:{}:", line_of(&t, "[\"J1.b\", \"J2.a\"]"))), "{e}");
    assert!(e.contains("port 'J2.a' is connected twice (first on line 4)"), "{e}");
}

#[test]
fn compliance_blocks_joined_without_a_mass() {
    let t = GOOD
        .replace("  [\"shaft.b\", \"J2.a\"],\n", "  [\"shaft.b\", \"shaft2.a\"],\n  [\"shaft2.b\", \"J2.a\"],\n")
        .replace("[blocks.J2]", "[blocks.shaft2]\ntype = \"shaft\"\n\n[blocks.J2]");
    let e = error(&t);
    assert!(e.starts_with(&format!("truck.toml:{}:", line_of(&t, "[\"shaft.b\", \"shaft2.a\"]"))), "{e}");
    assert!(e.contains("no mass to integrate"), "{e}");
}

#[test]
fn unknown_block_or_port_in_a_connection() {
    let e = error(&GOOD.replace("[\"shaft.b\", \"J2.a\"]", "[\"shaft.b\", \"J3.a\"]"));
    assert!(e.starts_with("truck.toml:4:") && e.contains("there is no block 'J3'"), "{e}");
    let e = error(&GOOD.replace("[\"shaft.b\", \"J2.a\"]", "[\"shaft.b\", \"J2.c\"]"));
    assert!(e.starts_with("truck.toml:4:") && e.contains("has no port 'c' (ports: a, b)"), "{e}");
}

#[test]
fn toml_syntax_errors_have_a_line() {
    let e = error(&GOOD.replace("c = 1000.0", "c = = 1000.0"));
    assert!(e.starts_with(&format!("truck.toml:{}:", line_of(GOOD, "c = 1000.0"))), "{e}");
}

#[test]
fn a_wrong_value_type() {
    let t = GOOD.replace("c = 1000.0", "c = \"stiff\"");
    let e = error(&t);
    assert!(
        e.starts_with(&format!("truck.toml:{}:", line_of(&t, "stiff"))) && e.contains("'c' must be a number"),
        "{e}"
    );
}

#[test]
fn a_duplicate_key_is_named_with_the_line_it_was_first_given_on() {
    let t = GOOD.replace("k = 1.0", "k = 1.0\nc = 2000.0");
    let e = error(&t);
    assert_eq!(
        e,
        format!(
            "truck.toml:{}: duplicate key 'c' (first given on line {}): a key may be given once in a table",
            line_of(&t, "c = 2000.0"),
            line_of(&t, "c = 1000.0")
        )
    );
    let t = GOOD.replace("w_start = 1.0", "w_start = 1.0\n\"J\" = 3");
    let e = error(&t);
    assert!(
        e.starts_with(&format!("truck.toml:{}: duplicate key 'J' (first given on line 9)", line_of(&t, "\"J\" = 3"))),
        "{e}"
    );
    let t = GOOD.to_string() + "\n[blocks.shaft]\ntype = \"shaft\"\n";
    let e = error(&t);
    assert!(
        e.starts_with(&format!(
            "truck.toml:{}: table [blocks.shaft] is given twice (first given on line {})",
            t.lines().count() - 1,
            line_of(&t, "[blocks.shaft]")
        )),
        "{e}"
    );
}

#[test]
fn huge_values_are_written_readably() {
    let t = GOOD.replace("J = 2.0", "J = 1e308");
    let e = error(&t);
    assert_eq!(
        e,
        format!(
            "truck.toml:{}: block 'J2': parameter 'J' = 1e308 kg.m2 is outside the allowed range [1e-9, 1000000] kg.m2",
            line_of(&t, "J = 1e308")
        )
    );
}

const CLUTCH: &str = r#"name = "launch"
connect = [["engine.flange", "clutch.in"], ["clutch.out", "J.a"]]

[blocks.engine]
type = "engine"

[blocks.clutch]
type = "clutch"

[blocks.J]
type = "inertia"
"#;

#[test]
fn relations_between_parameters_name_the_block_and_its_line() {
    build(CLUTCH).unwrap();
    let t = CLUTCH.replace("type = \"clutch\"", "type = \"clutch\"\nr_i = 0.3");
    let e = error(&t);
    assert_eq!(
        e,
        format!(
            "truck.toml:{}: block 'clutch': parameter 'r_i' = 0.3 m must be below 'r_o' = 0.215 m",
            line_of(&t, "[blocks.clutch]")
        )
    );
    let t = CLUTCH.replace("type = \"engine\"", "type = \"engine\"\n\"table.speed[4]\" = 50");
    let e = error(&t);
    assert_eq!(
        e,
        format!(
            "truck.toml:{}: block 'engine': parameter 'table.speed[4]' = 50 rad/s (477 rpm) must be above \
             'table.speed[3]' = 104.71975511965977 rad/s (1000 rpm): the table speeds increase strictly",
            line_of(&t, "[blocks.engine]")
        )
    );
}

#[test]
fn a_description_of_more_than_1_mb_is_refused() {
    let t = GOOD.to_string() + &"# a comment line of forty characters...\n".repeat(MAX_TEXT_BYTES / 40);
    let e = Description::parse(&t, "big.toml").unwrap_err();
    assert!(matches!(&e, powertrain::Error::Description(d) if d.line.is_none()), "{e:?}");
    assert_eq!(
        e.to_string(),
        format!("big.toml: the description has {} bytes, more than the limit of 1 MB (1000000 bytes)", t.len())
    );
}

#[test]
fn only_text_files_of_at_most_1_mb_are_read() {
    let dir = std::env::temp_dir().join(format!("powertrain-read-text-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = |name: &str, bytes: &[u8]| {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    assert_eq!(read_text(&file("good.toml", GOOD.as_bytes()), "description").unwrap(), GOOD);
    let p = file("lib.toml", b"\x7fELF\x02\x01\x01\0\0\0\0\0\xff");
    assert_eq!(
        read_text(&p, "description").unwrap_err(),
        format!(
            "{}: not a text description: the file is binary (not UTF-8 text); a description is a TOML text file, \
             like vehicles/vehicle4x2.toml",
            p.display()
        )
    );
    let p = file("nul.tir", b"[MODEL]\0");
    assert!(read_text(&p, "file")
        .unwrap_err()
        .ends_with("nul.tir: not a text file: the file is binary (not UTF-8 text)"));
    let p = file("big.toml", &vec![b'#'; MAX_TEXT_BYTES + 1]);
    assert_eq!(
        read_text(&p, "description").unwrap_err(),
        format!(
            "{}: the description has 1000001 bytes, more than the limit of 1 MB (1000000 bytes); is it the right file?",
            p.display()
        )
    );
    assert_eq!(
        read_text(&dir, "description").unwrap_err(),
        format!("{}: is a folder, not a description file", dir.display())
    );
    let p = dir.join("none.toml");
    assert!(read_text(&p, "description")
        .unwrap_err()
        .starts_with(&format!("{}: cannot read the description: ", p.display())));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_control_block_with_more_gears_than_its_box_is_refused_at_its_line() {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles/vehicle4x2.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains("type = \"gearbox_5r\""), "the 4x2 has the 5-speed box");
    assert!(text.contains("n_gears = 5"));
    let text = text.replace("n_gears = 5", "n_gears = 7");
    let Err(e) = Description::parse(&text, "truck.toml")
        .and_then(|d| Assembly::new(&d, &NoOverrides, path.parent().unwrap()).map(|_| ()))
    else {
        panic!("n_gears = 7 on a 5-speed box was accepted")
    };
    let e = e.to_string();
    assert!(e.contains("'n_gears' = 7") && e.contains("5 forward gears"), "{e}");
    assert!(e.starts_with(&format!("truck.toml:{}:", line_of(&text, "[blocks.control]"))), "{e}");
}

#[test]
fn a_detached_ring_of_inertias_and_shafts_is_refused() {
    // GOOD's two masses, and beside them a ring J3 - s1 - J4 - s2 - J3 that nothing drives.
    let text = GOOD.replace(
        "connect = [\n",
        "connect = [\n  [\"J3.a\", \"s1.a\"],\n  [\"s1.b\", \"J4.a\"],\n  [\"J4.b\", \"s2.a\"],\n  [\"s2.b\", \"J3.b\"],\n",
    ) + "\n[blocks.J3]\ntype = \"inertia\"\n\n[blocks.J4]\ntype = \"inertia\"\n\n[blocks.s1]\ntype = \"shaft\"\n\n[blocks.s2]\ntype = \"shaft\"\n";
    let e = error(&text);
    assert!(e.contains("closes a loop of blocks that no road closes"), "{e}");
    assert!(e.starts_with(&format!("truck.toml:{}:", line_of(&text, "[\"s2.b\", \"J3.b\"]"))), "{e}");
    // Without the closing connection it is a detached chain.
    let chain = text
        .replace("  [\"s2.b\", \"J3.b\"],\n", "")
        .replace("  [\"J4.b\", \"s2.a\"],\n", "")
        .replace("[blocks.s2]\ntype = \"shaft\"\n", "");
    let e = error(&chain);
    assert!(e.contains("is not connected to the drivetrain of"), "{e}");
    assert!(e.contains("'J3'") || e.contains("'J4'") || e.contains("'s1'"), "names a detached block: {e}");
}

#[test]
fn a_differential_connected_back_to_itself_is_refused() {
    let text = r#"name = "loop"
connect = [
  ["J.a", "diff.in"],
  ["diff.left", "s.a"],
  ["s.b", "J.b"],
  ["diff.right", "J2.a"],
]

[blocks.J2]
type = "inertia"

[blocks.J]
type = "inertia"
w_start = 10.0

[blocks.diff]
type = "differential"

[blocks.s]
type = "shaft"
"#;
    let e = error(text);
    assert!(e.contains("closes a loop of blocks"), "{e}");
}

#[test]
fn a_refused_parameter_value_is_a_typed_error_with_the_same_message() {
    use powertrain::error::{Error, ParamProblem};
    let text = GOOD.replace("J = 2.0", "J = -2.0");
    let d = Description::parse(&text, "truck.toml").unwrap();
    let Err(Error::Description(e)) = Assembly::new(&d, &NoOverrides, Path::new(".")) else {
        panic!("J = -2 was not refused as a description error")
    };
    let p = e.param.as_ref().expect("the refused parameter");
    assert_eq!((p.block.as_deref(), p.name, p.value), (Some("J2"), "J", -2.0));
    assert!(matches!(p.problem, ParamProblem::OutOfRange { .. }), "{p:?}");
    assert_eq!(e.line, Some(line_of(&text, "J = -2.0")));
    assert_eq!(e.to_string(), error(&text));

    // An FMU's parameter overrides the description: the error names the block, not a line.
    struct J2(f64);
    impl powertrain::assembly::Overrides for J2 {
        fn real(&self, name: &str) -> Option<f64> {
            (name == "J2.J").then_some(self.0)
        }
        fn string(&self, _: &str) -> Option<String> {
            None
        }
    }
    let d = Description::parse(GOOD, "truck.toml").unwrap();
    let Err(Error::Param(p)) = Assembly::new(&d, &J2(f64::NAN), Path::new(".")) else {
        panic!("J = NaN was not refused as a parameter error")
    };
    assert_eq!(p.problem, ParamProblem::NotFinite);
    assert_eq!(p.to_string(), "block 'J2': parameter 'J' = NaN is not a finite number");
}
