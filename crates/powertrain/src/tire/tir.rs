//! The `.tir` property-file reader: [`TirFile`] (sections, keys, typed values, the SI check of
//! `[UNITS]`) and [`TirError`], which names the file, line, section and key of what is wrong.

use std::fmt;
use std::path::Path;

/// An error in a `.tir` file: the file, line, section and key it concerns, and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct TirError {
    pub file: String,
    pub line: Option<usize>,
    pub section: Option<String>,
    pub key: Option<String>,
    /// What is wrong ("'abc' is not a number", "is missing", …).
    pub detail: String,
}

impl TirError {
    fn new(file: &str, line: Option<usize>, section: Option<&str>, key: Option<&str>, detail: String) -> TirError {
        TirError {
            file: file.to_string(),
            line,
            section: section.map(str::to_string),
            key: key.map(str::to_string),
            detail,
        }
    }
}

impl fmt::Display for TirError {
    /// `315.tir:97 [LONGITUDINAL_COEFFICIENTS] PDX1: 'abc' is not a number`,
    /// `315.tir: [LONGITUDINAL_COEFFICIENTS] PKX1 is missing`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
        }
        if self.section.is_none() && self.key.is_none() {
            return write!(f, ": {}", self.detail);
        }
        if self.line.is_none() {
            write!(f, ":")?;
        }
        if let Some(s) = &self.section {
            write!(f, " [{s}]")?;
        }
        if let Some(k) = &self.key {
            write!(f, " {k}")?;
        }
        if ["is ", "has ", "section "].iter().any(|p| self.detail.starts_with(p)) {
            write!(f, " {}", self.detail)
        } else {
            write!(f, ": {}", self.detail)
        }
    }
}

impl std::error::Error for TirError {}

#[derive(Clone, Debug, PartialEq)]
struct TirEntry {
    key: String,
    value: String,
    quoted: bool,
    line: usize,
}

#[derive(Clone, Debug, PartialEq)]
struct TirSection {
    name: String,
    line: usize,
    entries: Vec<TirEntry>,
}

/// A parsed tire property file: `[SECTION]` headers, `KEY = value $comment` lines, quoted string
/// values, `$` and `!` comment lines. Section and key names are case-insensitive (kept in upper
/// case). Lines of a table section (`{radial width}` headers and rows of bare numbers, as in
/// `[SHAPE]`) are accepted and skipped. A section that appears twice is merged; a key defined
/// twice in one section is an error. [UNITS] must be SI (checked by [`TirFile::parse`]).
#[derive(Clone, Debug, PartialEq)]
pub struct TirFile {
    file_name: String,
    sections: Vec<TirSection>,
}

fn is_name(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The text before an unquoted `$` or `!` comment.
fn before_comment(s: &str) -> &str {
    match s.find(['$', '!']) {
        Some(i) => &s[..i],
        None => s,
    }
}

fn is_comment_or_empty(s: &str) -> bool {
    let s = s.trim();
    s.is_empty() || s.starts_with('$') || s.starts_with('!')
}

fn parse_number(s: &str) -> Option<f64> {
    let s = s.trim();
    // Fortran-style exponents (1.5D+03) appear in some older property files.
    let v = if s.contains(['d', 'D']) { s.replace(['d', 'D'], "e").parse::<f64>() } else { s.parse::<f64>() };
    v.ok().filter(|x| x.is_finite())
}

/// SI spellings accepted in [UNITS], with the canonical one first.
const SI_UNITS: &[(&str, &[&str])] = &[
    ("LENGTH", &["meter", "metre", "m"]),
    ("FORCE", &["newton", "n"]),
    ("ANGLE", &["radian", "radians", "rad"]),
    ("MASS", &["kg", "kilogram"]),
    ("TIME", &["second", "sec", "s"]),
];

impl TirFile {
    /// Parses the text of a property file; `file_name` names it in errors.
    pub fn parse(text: &str, file_name: &str) -> Result<TirFile, TirError> {
        let mut tf = TirFile { file_name: file_name.to_string(), sections: Vec::new() };
        let mut current: Option<usize> = None;
        for (i, raw) in text.lines().enumerate() {
            let ln = i + 1;
            let line = raw.trim();
            if is_comment_or_empty(line) {
                continue;
            }
            let sec = current.map(|c| tf.sections[c].name.clone());
            let err = |key: Option<&str>, d: String| TirError::new(file_name, Some(ln), sec.as_deref(), key, d);
            if let Some(rest) = line.strip_prefix('[') {
                let Some(close) = rest.find(']') else {
                    return Err(err(None, format!("section header '{line}' has no closing ']'")));
                };
                let name = rest[..close].trim().to_ascii_uppercase();
                if !is_name(&name) {
                    return Err(err(None, format!("'{line}' is not a valid section header")));
                }
                if !is_comment_or_empty(&rest[close + 1..]) {
                    return Err(err(None, format!("unexpected text after section header '{line}'")));
                }
                current = Some(match tf.sections.iter().position(|s| s.name == name) {
                    Some(p) => p,
                    None => {
                        tf.sections.push(TirSection { name, line: ln, entries: Vec::new() });
                        tf.sections.len() - 1
                    }
                });
                continue;
            }
            let Some(eq) = line.find('=') else {
                // Table sections: a `{col col}` header and rows of numbers.
                let table_row =
                    line.starts_with('{') || before_comment(line).split_whitespace().all(|t| parse_number(t).is_some());
                if current.is_some() && table_row {
                    continue;
                }
                return Err(err(None, format!("expected 'KEY = value', found '{line}'")));
            };
            let key = line[..eq].trim().to_ascii_uppercase();
            if !is_name(&key) {
                return Err(err(None, format!("'{}' is not a valid key name", line[..eq].trim())));
            }
            let Some(c) = current else {
                return Err(TirError::new(
                    file_name,
                    Some(ln),
                    None,
                    Some(&key),
                    "is outside any [SECTION]".to_string(),
                ));
            };
            let rhs = line[eq + 1..].trim_start();
            let (value, quoted) = if let Some(q) = rhs.chars().next().filter(|c| *c == '\'' || *c == '"') {
                let body = &rhs[1..];
                let Some(end) = body.find(q) else {
                    return Err(err(Some(&key), format!("unterminated quoted string {rhs}")));
                };
                if !is_comment_or_empty(&body[end + 1..]) {
                    return Err(err(Some(&key), format!("unexpected text after the quoted value in '{rhs}'")));
                }
                (body[..end].trim().to_string(), true)
            } else {
                let v = before_comment(rhs).trim();
                if v.is_empty() {
                    return Err(err(Some(&key), "has no value".to_string()));
                }
                (v.to_string(), false)
            };
            let section = &mut tf.sections[c];
            if let Some(prev) = section.entries.iter().find(|e| e.key == key) {
                return Err(err(Some(&key), format!("is defined twice (first at line {})", prev.line)));
            }
            section.entries.push(TirEntry { key, value, quoted, line: ln });
        }
        tf.check_units()?;
        Ok(tf)
    }

    /// Reads and parses a property file. The error names the file (and line, section, key).
    pub fn load(path: &Path) -> Result<TirFile, String> {
        let text =
            std::fs::read_to_string(path).map_err(|e| format!("cannot read tire file {}: {e}", path.display()))?;
        let name =
            path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| path.display().to_string());
        TirFile::parse(&text, &name).map_err(|e| e.to_string())
    }

    /// Checks that [UNITS] declares SI units (meter, newton, radian, kg, second).
    fn check_units(&self) -> Result<(), TirError> {
        for (key, accepted) in SI_UNITS {
            let e = self.entry("UNITS", key)?;
            if !accepted.iter().any(|a| e.value.eq_ignore_ascii_case(a)) {
                return Err(TirError::new(
                    &self.file_name,
                    Some(e.line),
                    Some("UNITS"),
                    Some(key),
                    format!(
                        "'{}' is not SI (expected '{}'; only SI property files are supported)",
                        e.value, accepted[0]
                    ),
                ));
            }
        }
        Ok(())
    }

    pub fn file_name(&self) -> &str {
        &self.file_name
    }

    /// Section names in file order.
    pub fn sections(&self) -> Vec<&str> {
        self.sections.iter().map(|s| s.name.as_str()).collect()
    }

    pub fn has_section(&self, section: &str) -> bool {
        self.section(section).is_some()
    }

    /// Keys of a section in file order (empty if the section is absent).
    pub fn keys(&self, section: &str) -> Vec<&str> {
        self.section(section).map(|s| s.entries.iter().map(|e| e.key.as_str()).collect()).unwrap_or_default()
    }

    fn section(&self, section: &str) -> Option<&TirSection> {
        self.sections.iter().find(|s| s.name.eq_ignore_ascii_case(section))
    }

    fn entry(&self, section: &str, key: &str) -> Result<&TirEntry, TirError> {
        let sec = section.to_ascii_uppercase();
        let key = key.to_ascii_uppercase();
        let Some(s) = self.section(&sec) else {
            return Err(TirError::new(
                &self.file_name,
                None,
                Some(&sec),
                None,
                format!("section is missing (needed for {key})"),
            ));
        };
        s.entries
            .iter()
            .find(|e| e.key == key)
            .ok_or_else(|| TirError::new(&self.file_name, None, Some(&sec), Some(&key), "is missing".to_string()))
    }

    /// The raw value text (quotes removed), if present.
    pub fn get(&self, section: &str, key: &str) -> Option<&str> {
        self.entry(section, key).ok().map(|e| e.value.as_str())
    }

    /// The line a key is defined on, if present.
    pub fn line_of(&self, section: &str, key: &str) -> Option<usize> {
        self.entry(section, key).ok().map(|e| e.line)
    }

    /// A numeric value; errors name the file, line, section and key.
    pub fn number(&self, section: &str, key: &str) -> Result<f64, TirError> {
        let e = self.entry(section, key)?;
        let sec = section.to_ascii_uppercase();
        let bad = |d: String| TirError::new(&self.file_name, Some(e.line), Some(&sec), Some(&e.key), d);
        if e.quoted {
            return Err(bad(format!("'{}' is quoted text, not a number", e.value)));
        }
        parse_number(&e.value).ok_or_else(|| bad(format!("'{}' is not a number", e.value)))
    }

    /// A numeric value, or `default` when the key (or its section) is absent; a value that is
    /// present but not a number is an error.
    pub fn number_or(&self, section: &str, key: &str, default: f64) -> Result<f64, TirError> {
        if self.get(section, key).is_none() {
            return Ok(default);
        }
        self.number(section, key)
    }

    /// A numeric value if present.
    pub fn number_opt(&self, section: &str, key: &str) -> Result<Option<f64>, TirError> {
        if self.get(section, key).is_none() {
            return Ok(None);
        }
        self.number(section, key).map(Some)
    }

    /// A text value (quoted or not).
    pub fn text(&self, section: &str, key: &str) -> Result<&str, TirError> {
        self.entry(section, key).map(|e| e.value.as_str())
    }

    pub(super) fn error_at(&self, section: &str, key: &str, detail: String) -> TirError {
        TirError::new(&self.file_name, self.line_of(section, key), Some(section), Some(key), detail)
    }
}

#[cfg(test)]
mod tests {
    use super::TirFile;

    const MINI: &str = "[UNITS]\nLENGTH = 'meter'\nFORCE = 'newton'\nANGLE = 'radian'\nMASS = 'kg'\nTIME = 'second'\n";

    #[test]
    fn parses_values_comments_and_quotes() {
        let text = format!(
            "$ header\n! comment\n{MINI}[MODEL]\nTYRESIDE = 'LEFT' $ side\nNAME = 'a $ b'\nX = 1e+006 $c\nY=-2.5d-3\n[SHAPE]\n{{radial width}}\n1.0 0.0\n"
        );
        let t = TirFile::parse(&text, "m.tir").unwrap();
        assert_eq!(t.text("model", "tyreside").unwrap(), "LEFT");
        assert_eq!(t.text("MODEL", "NAME").unwrap(), "a $ b");
        assert_eq!(t.number("MODEL", "X").unwrap(), 1e6);
        assert_eq!(t.number("MODEL", "Y").unwrap(), -2.5e-3);
        assert_eq!(t.line_of("MODEL", "X"), Some(12));
        assert!(t.has_section("SHAPE"));
    }

    #[test]
    fn error_messages_have_the_documented_shape() {
        let text = format!("{MINI}[LONGITUDINAL_COEFFICIENTS]\nPDX1 = abc\n");
        let t = TirFile::parse(&text, "315.tir").unwrap();
        assert_eq!(
            t.number("LONGITUDINAL_COEFFICIENTS", "PDX1").unwrap_err().to_string(),
            "315.tir:8 [LONGITUDINAL_COEFFICIENTS] PDX1: 'abc' is not a number"
        );
        assert_eq!(
            t.number("LONGITUDINAL_COEFFICIENTS", "PKX1").unwrap_err().to_string(),
            "315.tir: [LONGITUDINAL_COEFFICIENTS] PKX1 is missing"
        );
        assert_eq!(
            t.number("VERTICAL", "FNOMIN").unwrap_err().to_string(),
            "315.tir: [VERTICAL] section is missing (needed for FNOMIN)"
        );
        let e = TirFile::parse("[UNITS]\nLENGTH = 'mm'\n", "u.tir").unwrap_err().to_string();
        assert_eq!(
            e,
            "u.tir:2 [UNITS] LENGTH: 'mm' is not SI (expected 'meter'; only SI property files are supported)"
        );
        let e = TirFile::parse("X = 1\n", "k.tir").unwrap_err().to_string();
        assert_eq!(e, "k.tir:1 X is outside any [SECTION]");
        let e = TirFile::parse("[A]\nfoo bar\n", "s.tir").unwrap_err().to_string();
        assert_eq!(e, "s.tir:2 [A]: expected 'KEY = value', found 'foo bar'");
    }
}
