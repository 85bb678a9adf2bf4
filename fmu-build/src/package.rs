//! One model → one FMU archive (FMI 2.0 §2.3):
//!
//! ```text
//! modelDescription.xml
//! binaries/linux64/<modelIdentifier>.so
//! documentation/index.html
//! resources/<path>            (one per ModelInfo resource)
//! ```
//!
//! Entries carry a fixed timestamp, so packaging the same inputs twice gives the same bytes.

use fmi2::ModelInfo;
use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The FMI 2.0 platform folder of the binaries this tool packages.
pub const PLATFORM: &str = "linux64";

/// One file inside an FMU archive.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// Path inside the archive, `/`-separated.
    pub path: String,
    pub contents: Vec<u8>,
    /// Unix permission bits recorded in the archive.
    pub mode: u32,
}

/// The archive path of the shared library of `info`.
pub fn library_entry_path(info: &ModelInfo) -> String {
    format!("binaries/{PLATFORM}/{}.so", info.model_identifier)
}

/// Every entry of the FMU of `info`, with `library` the bytes of its shared library, in archive order.
pub fn entries(info: &ModelInfo, library: Vec<u8>) -> Result<Vec<Entry>, String> {
    check_file_name("model name", &info.model_name)?;
    check_file_name("model identifier", &info.model_identifier)?;
    let mut entries = vec![
        Entry {
            path: "modelDescription.xml".to_string(),
            contents: fmi2::xml::model_description(info).into_bytes(),
            mode: 0o644,
        },
        Entry { path: library_entry_path(info), contents: library, mode: 0o755 },
        Entry {
            path: "documentation/index.html".to_string(),
            contents: crate::docs::index_html(info).into_bytes(),
            mode: 0o644,
        },
    ];
    for (path, contents) in &info.resources {
        check_resource_path(path).map_err(|e| format!("model {}: resource '{path}': {e}", info.model_name))?;
        entries.push(Entry { path: format!("resources/{path}"), contents: contents.clone(), mode: 0o644 });
    }
    let mut seen = std::collections::HashSet::new();
    for e in &entries {
        if !seen.insert(e.path.as_str()) {
            return Err(format!("model {}: archive entry '{}' would be written twice", info.model_name, e.path));
        }
    }
    Ok(entries)
}

/// The zip archive (deflate) holding `entries`.
pub fn zip_entries(entries: &[Entry]) -> Result<Vec<u8>, String> {
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    for e in entries {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(e.mode);
        zip.start_file(e.path.as_str(), options).map_err(|err| format!("zip entry {}: {err}", e.path))?;
        zip.write_all(&e.contents).map_err(|err| format!("zip entry {}: {err}", e.path))?;
    }
    let cursor = zip.finish().map_err(|e| format!("cannot finish the zip archive: {e}"))?;
    Ok(cursor.into_inner())
}

/// What [`write_fmu`] wrote.
#[derive(Clone, Debug)]
pub struct Written {
    pub path: PathBuf,
    pub entries: usize,
    pub bytes: usize,
}

/// Packages `info` with the shared library at `library` into `out_dir/<model_name>.fmu`.
/// The file is replaced atomically: on any error the previous file (or none) stays.
pub fn write_fmu(info: &ModelInfo, library: &Path, out_dir: &Path) -> Result<Written, String> {
    let so =
        std::fs::read(library).map_err(|e| format!("cannot read the shared library {}: {e}", library.display()))?;
    let entries = entries(info, so)?;
    let archive = zip_entries(&entries)?;
    std::fs::create_dir_all(out_dir).map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{}.fmu", info.model_name));
    crate::write_atomically(&path, &archive)?;
    Ok(Written { path, entries: entries.len(), bytes: archive.len() })
}

/// The `*.fmu` files in `dir` whose names are not in `current`.
pub fn stale_fmus(dir: &Path, current: &[String]) -> Result<Vec<PathBuf>, String> {
    let mut stale = Vec::new();
    let read = std::fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
    for entry in read {
        let entry = entry.map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.ends_with(".fmu") && !current.contains(&name) {
            stale.push(entry.path());
        }
    }
    stale.sort();
    Ok(stale)
}

/// A name used as a single file name: non-empty, no separators, no leading dot.
fn check_file_name(what: &str, name: &str) -> Result<(), String> {
    if name.is_empty() || name.starts_with('.') || name.contains(['/', '\\']) || name.chars().any(|c| c.is_control()) {
        return Err(format!("{what} '{name}' cannot be used as a file name"));
    }
    Ok(())
}

/// A relative `/`-separated path whose components are all plain names.
fn check_resource_path(path: &str) -> Result<(), String> {
    if path.contains('\\') {
        return Err("use '/' as the separator, not '\\'".to_string());
    }
    if path.starts_with('/') {
        return Err("must be relative (inside resources/)".to_string());
    }
    for part in path.split('/') {
        if part.is_empty() || part == "." || part == ".." {
            return Err("empty, '.' or '..' path component".to_string());
        }
        if part.chars().any(|c| c.is_control()) {
            return Err("control character in the path".to_string());
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    /// A fresh, empty folder under the system temp dir, removed on drop.
    struct TempDir(PathBuf);
    impl TempDir {
        fn new(tag: &str) -> TempDir {
            let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap().as_nanos();
            let dir = std::env::temp_dir().join(format!("fmu-build-{tag}-{}-{nanos}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            TempDir(dir)
        }
    }
    impl Drop for TempDir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    fn model() -> ModelInfo {
        let mut b = fmi2::ModelBuilder::new("Dummy", "A model for the packaging test");
        b.real("x", "a parameter").parameter().unit("m").start(1.5);
        b.real("y", "an output").output().unit("m/s").display_unit("km/h");
        b.documentation("<p>y = x</p>");
        b.resource("data/table.txt", b"1 2 3\n".to_vec());
        b.resource("readme.txt", b"hello".to_vec());
        b.build().expect("dummy model is valid")
    }

    fn read_zip(path: &Path) -> Vec<(String, Vec<u8>, Option<u32>)> {
        let file = std::fs::File::open(path).unwrap();
        let mut archive = zip::ZipArchive::new(file).unwrap();
        (0..archive.len())
            .map(|i| {
                let mut f = archive.by_index(i).unwrap();
                let name = f.name().unwrap().to_string();
                assert_eq!(f.compression(), CompressionMethod::Deflated, "{name}");
                let mut bytes = Vec::new();
                f.read_to_end(&mut bytes).unwrap();
                (name, bytes, f.unix_mode())
            })
            .collect()
    }

    #[test]
    fn archive_layout() {
        let tmp = TempDir::new("layout");
        let so = tmp.0.join("libdummy.so");
        std::fs::write(&so, b"\x7fELF not really a library").unwrap();
        let info = model();
        let out = tmp.0.join("out");

        let written = write_fmu(&info, &so, &out).unwrap();
        assert_eq!(written.path, out.join("Dummy.fmu"));
        assert_eq!(written.entries, 5);

        let files = read_zip(&written.path);
        let names: Vec<&str> = files.iter().map(|(n, _, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/linux64/Dummy.so",
                "documentation/index.html",
                "resources/data/table.txt",
                "resources/readme.txt",
            ]
        );
        for name in &names {
            assert!(!name.starts_with(['.', '/']) && !name.contains('\\'), "bad entry name {name}");
        }
        let get = |n: &str| &files.iter().find(|(name, _, _)| name == n).unwrap().1;
        assert_eq!(get("modelDescription.xml"), fmi2::xml::model_description(&info).as_bytes());
        assert_eq!(get("binaries/linux64/Dummy.so"), b"\x7fELF not really a library");
        assert_eq!(get("resources/data/table.txt"), b"1 2 3\n");
        assert_eq!(get("resources/readme.txt"), b"hello");
        let html = String::from_utf8(get("documentation/index.html").clone()).unwrap();
        assert!(html.contains("<p>y = x</p>"), "documentation fragment missing");
        assert!(html.contains("km/h"), "display unit missing from the variable table");
        let so_mode = files[1].2.unwrap();
        assert_eq!(so_mode & 0o777, 0o755);

        // Only the FMU is left in the output folder (no temporary files).
        let left: Vec<_> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(left, [std::ffi::OsString::from("Dummy.fmu")]);

        std::fs::write(out.join("Old.fmu"), b"stale").unwrap();
        assert_eq!(stale_fmus(&out, &["Dummy.fmu".to_string()]).unwrap(), [out.join("Old.fmu")]);
        std::fs::remove_file(out.join("Old.fmu")).unwrap();

        // Packaging is reproducible.
        let first = std::fs::read(&written.path).unwrap();
        write_fmu(&info, &so, &out).unwrap();
        assert_eq!(std::fs::read(&written.path).unwrap(), first);
    }

    #[test]
    fn missing_library_leaves_nothing() {
        let tmp = TempDir::new("missing");
        let out = tmp.0.join("out");
        let err = write_fmu(&model(), &tmp.0.join("nope.so"), &out).unwrap_err();
        assert!(err.contains("nope.so"), "{err}");
        assert!(!out.join("Dummy.fmu").exists());
    }

    #[test]
    fn bad_resource_paths_are_refused() {
        for bad in ["/abs", "../up", "a//b", "a\\b", "./x", ""] {
            let mut info = model();
            info.resources = vec![(bad.to_string(), vec![])];
            let err = entries(&info, vec![]).unwrap_err();
            assert!(err.contains("resource"), "{bad}: {err}");
        }
    }
}
