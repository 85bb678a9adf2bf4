//! A bad description gets an error naming the file, the line and the item.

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
    Assembly::new(&d, &NoOverrides, Path::new("."))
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
    assert!(e.contains("block 'J2'") && e.contains("'J' = -2") && e.contains("[0.000000001, 1000000]"), "{e}");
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
