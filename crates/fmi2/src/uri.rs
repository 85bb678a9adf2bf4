//! The `fmuResourceLocation` argument of `fmi2Instantiate`, decoded to a local path.
//!
//! FMI 2.0 passes the resources directory as a URI (RFC 3986 / RFC 8089 `file:` URI).
//! Importers write it in several ways, all accepted:
//!
//! - `file:///a/b` and `file://localhost/a/b` (empty or `localhost` authority),
//! - `file:/a/b` (no authority, as Java and some tools write it),
//! - percent-escapes anywhere in the path (`%20` for a space, UTF-8 sequences such as
//!   `%C3%A9` for `é`); on Unix the decoded bytes need not be UTF-8,
//! - unescaped spaces and non-ASCII characters (importers that concatenate strings),
//! - a plain absolute path without scheme (some importers pass that); it is taken literally,
//!   without percent-decoding.
//!
//! `?` and `#` are not interpreted as query or fragment: a resource path never has either, and
//! importers that concatenate leave them unescaped inside directory names.
//! Other schemes, remote hosts and relative references are refused with a message.

use std::path::PathBuf;

/// The local path named by the resource location `uri`.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    if uri.is_empty() {
        return Err("the resource location is empty".to_string());
    }
    if let Some(rest) = strip_file_scheme(uri) {
        let path = match rest.strip_prefix("//") {
            Some(after) => {
                let (authority, path) = match after.find('/') {
                    Some(i) => after.split_at(i),
                    None => (after, ""),
                };
                if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
                    return Err(format!(
                        "resource location '{uri}' names the host '{authority}'; only local file URIs are supported"
                    ));
                }
                path
            }
            None => rest,
        };
        if !path.starts_with('/') {
            return Err(format!("resource location '{uri}' is not an absolute file URI"));
        }
        let bytes: Vec<u8> = percent_encoding::percent_decode_str(path).collect();
        return path_from_bytes(bytes).map_err(|e| format!("resource location '{uri}': {e}"));
    }
    if let Some(scheme) = uri_scheme(uri) {
        return Err(format!(
            "resource location '{uri}' has the URI scheme '{scheme}:'; only file: URIs (or absolute paths) are supported"
        ));
    }
    let path = PathBuf::from(uri);
    if path.is_absolute() {
        Ok(path)
    } else {
        Err(format!("resource location '{uri}' is neither a file: URI nor an absolute path"))
    }
}

/// The part after `file:` (scheme names are case-insensitive).
fn strip_file_scheme(uri: &str) -> Option<&str> {
    let head = uri.get(..5)?;
    head.eq_ignore_ascii_case("file:").then(|| &uri[5..])
}

/// The scheme of `uri` if it starts with one (`ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":"`).
/// A single letter followed by `:` is a Windows drive, not a scheme.
fn uri_scheme(uri: &str) -> Option<&str> {
    let colon = uri.find(':')?;
    let scheme = &uri[..colon];
    let mut chars = scheme.chars();
    let first = chars.next()?;
    let valid = first.is_ascii_alphabetic() && chars.all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c));
    (valid && scheme.len() > 1).then_some(scheme)
}

#[cfg(unix)]
fn path_from_bytes(bytes: Vec<u8>) -> Result<PathBuf, String> {
    use std::os::unix::ffi::OsStringExt;
    if bytes.contains(&0) {
        return Err("the decoded path contains a NUL byte".to_string());
    }
    Ok(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

#[cfg(not(unix))]
fn path_from_bytes(bytes: Vec<u8>) -> Result<PathBuf, String> {
    let s = String::from_utf8(bytes).map_err(|_| "the decoded path is not UTF-8".to_string())?;
    if s.contains('\0') {
        return Err("the decoded path contains a NUL byte".to_string());
    }
    // `file:///C:/dir` decodes to `/C:/dir`; the drive letter starts the Windows path.
    let b = s.as_bytes();
    let s = if b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && b[2] == b':' { &s[1..] } else { &s };
    Ok(PathBuf::from(s))
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use std::path::Path;

    fn ok(uri: &str) -> PathBuf {
        resource_path(uri).unwrap_or_else(|e| panic!("{uri}: {e}"))
    }

    #[test]
    fn the_three_spellings_of_a_file_uri() {
        assert_eq!(ok("file:///tmp/fmu/resources"), Path::new("/tmp/fmu/resources"));
        assert_eq!(ok("file:/tmp/fmu/resources"), Path::new("/tmp/fmu/resources"));
        assert_eq!(ok("file://localhost/tmp/fmu/resources"), Path::new("/tmp/fmu/resources"));
        assert_eq!(ok("FILE://LocalHost/tmp/x/"), Path::new("/tmp/x/"));
        assert_eq!(ok("file:///"), Path::new("/"));
    }

    #[test]
    fn percent_escapes_and_spaces() {
        assert_eq!(ok("file:///tmp/my%20fmu/resources"), Path::new("/tmp/my fmu/resources"));
        assert_eq!(ok("file:///tmp/my fmu/resources"), Path::new("/tmp/my fmu/resources"));
        assert_eq!(ok("file:///tmp/caf%C3%A9/r%c3%a9sum%C3%A9"), Path::new("/tmp/café/résumé"));
        assert_eq!(ok("file:///tmp/café"), Path::new("/tmp/café"));
        assert_eq!(ok("file:///tmp/100%25/a%23b"), Path::new("/tmp/100%/a#b"));
        // A '%' not followed by two hex digits stays literal.
        assert_eq!(ok("file:///tmp/50%/x"), Path::new("/tmp/50%/x"));
    }

    #[test]
    fn non_utf8_bytes_are_kept() {
        use std::os::unix::ffi::OsStrExt;
        let p = ok("file:///tmp/%FF%FE");
        assert_eq!(p.as_os_str().as_bytes(), b"/tmp/\xff\xfe");
    }

    #[test]
    fn plain_absolute_paths_are_taken_literally() {
        assert_eq!(ok("/tmp/fmu/resources"), Path::new("/tmp/fmu/resources"));
        assert_eq!(ok("/tmp/my%20fmu"), Path::new("/tmp/my%20fmu"));
    }

    #[test]
    fn refused() {
        for (uri, needle) in [
            ("", "empty"),
            ("http://example.com/resources", "scheme 'http:'"),
            ("https:///tmp/x", "scheme 'https:'"),
            ("file://server/share/x", "host 'server'"),
            ("file:relative/dir", "not an absolute file URI"),
            ("file://localhost", "not an absolute file URI"),
            ("resources", "neither"),
            ("./resources", "neither"),
            ("file:///tmp/a%00b", "NUL"),
        ] {
            let e = resource_path(uri).expect_err(uri);
            assert!(e.contains(needle), "{uri}: {e}");
        }
    }
}
