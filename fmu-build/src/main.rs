//! `fmu-build`: builds `libfmus.so` and packages every shipped model as an FMI 2.0
//! co-simulation FMU; keeps the committed `modelDescription/*.xml` files in step with the code;
//! checks what the packaged libraries need from the systems they are loaded on.
//!
//! Arguments are parsed by hand: the command line is small and this keeps the tool free of
//! dependencies beyond the workspace's own.

use fmu_build::package::Binary;
use fmu_build::{golden, inspect, package, ssp, workspace};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

const USAGE: &str = "\
usage:
  fmu-build [all] [--out DIR] [--no-build] [--binary PLATFORM=PATH]...
      build libfmus.so for linux64 (with cargo-zigbuild against glibc 2.17 when it is
      installed, see scripts/venv; debug info split off into target/binaries/linux64/) and
      write DIR/<model>.fmu for every shipped model (default DIR: target/fmu, where FMUs of
      models no longer shipped are removed); --no-build packages the library already built;
      --binary adds a library built elsewhere for another FMI platform (win64, win32,
      darwin64, linux32), or replaces the linux64 one, in every FMU
  fmu-build --from FILE.toml [--out DIR] [--no-build] [--binary PLATFORM=PATH]...
      package the assembly described in FILE.toml (blocks, parameters, connections; see
      vehicles/*.toml) as DIR/<name>.fmu (default DIR: target/fmu); a bad description is
      reported with its file, line and item, and nothing is written
  fmu-build --ssp FILE.toml [--out DIR] [--no-build] [--binary PLATFORM=PATH]...
      write DIR/<name>.ssp: the assembly described in FILE.toml as an SSP 1.0 of FMUs
      (SystemStructure.ssd, each FMU under resources/, each component's parameters as an
      SSV parameter set): one block FMU per block; blocks joined without a shaft (the engine
      and the clutch), the vehicle body with its wheels and the [ssp] partitions as
      sub-assembly FMUs cut only through shafts; the control block as the Control FMU driving
      every component's commands; the step is [ssp] step_size (default: the experiment's),
      checked against the shafts' stability limit at every mass they meet
  fmu-build --ssp FILE.toml --ecu [--out DIR] [--no-build] [--binary PLATFORM=PATH]...
      write DIR/<name>_ecu.ssp: the vehicle FMU of FILE.toml with external_control = true,
      driven by the Control FMU (with the description's control parameters) as an ECU in the
      loop: engine speed, vehicle speed, clutch slip and torque and the brake torque to the
      control; throttle, clutch, gear and brake back; step [ssp] ecu_step_size (default 1 ms)
  fmu-build inspect FMU...
      list each FMU's libraries: size, needed system libraries, newest glibc symbol version,
      debug sections; exit non-zero if a linux64 library needs more than glibc 2.17 or
      libraries beyond glibc's and libgcc_s, or carries debug sections
  fmu-build golden --write [--dir DIR]
      write DIR/<model>.xml for every shipped model (default DIR: modelDescription/)
  fmu-build golden --check [--dir DIR]
      exit non-zero if DIR differs from what the code produces
  fmu-build help";

#[derive(Debug)]
enum Cmd {
    All { out: Option<PathBuf>, build: bool, binaries: Vec<Binary> },
    From { file: PathBuf, out: Option<PathBuf>, build: bool, binaries: Vec<Binary> },
    Ssp { file: PathBuf, out: Option<PathBuf>, build: bool, binaries: Vec<Binary>, ecu: bool },
    Inspect { fmus: Vec<PathBuf> },
    Golden { write: bool, dir: Option<PathBuf> },
    Help,
}

fn parse(args: &[String]) -> Result<Cmd, String> {
    let (command, rest) = match args.first().map(String::as_str) {
        None => ("all", &args[..0]),
        Some(flag) if flag.starts_with("--") => ("all", args),
        Some(command) => (command, &args[1..]),
    };
    let mut rest = rest.iter();
    match command {
        "all" => {
            let (mut out, mut build, mut from, mut binaries) = (None, true, None, Vec::new());
            let (mut ssp, mut ecu) = (None, false);
            while let Some(arg) = rest.next() {
                match arg.as_str() {
                    "--out" => out = Some(value("--out", "a folder", &mut rest)?),
                    "--no-build" => build = false,
                    "--ecu" => ecu = true,
                    "--from" => {
                        let takes = "a description FILE (.toml), e.g. --from vehicles/vehicle4x2.toml";
                        from = Some(value("--from", takes, &mut rest)?)
                    }
                    "--ssp" => {
                        let takes = "a description FILE (.toml), e.g. --ssp vehicles/vehicle4x2.toml";
                        ssp = Some(value("--ssp", takes, &mut rest)?)
                    }
                    "--binary" => {
                        let arg = value("--binary", "PLATFORM=PATH", &mut rest)?;
                        binaries.push(Binary::parse(&arg.to_string_lossy())?);
                    }
                    other => return Err(format!("`all`: unknown argument '{other}'")),
                }
            }
            if ecu && ssp.is_none() {
                return Err("--ecu goes with --ssp FILE".to_string());
            }
            Ok(match (from, ssp) {
                (Some(_), Some(_)) => return Err("give one of --from and --ssp".to_string()),
                (Some(file), None) => Cmd::From { file, out, build, binaries },
                (None, Some(file)) => Cmd::Ssp { file, out, build, binaries, ecu },
                (None, None) => Cmd::All { out, build, binaries },
            })
        }
        "inspect" => {
            let fmus: Vec<PathBuf> = rest.map(PathBuf::from).collect();
            if fmus.is_empty() {
                return Err("`inspect` needs one or more .fmu files".to_string());
            }
            Ok(Cmd::Inspect { fmus })
        }
        "golden" => {
            let (mut mode, mut dir) = (None, None);
            while let Some(arg) = rest.next() {
                match arg.as_str() {
                    "--write" | "--check" if mode.is_some() => {
                        return Err("`golden`: give one of --write and --check".to_string())
                    }
                    "--write" => mode = Some(true),
                    "--check" => mode = Some(false),
                    "--dir" => dir = Some(value("--dir", "a folder", &mut rest)?),
                    other => return Err(format!("`golden`: unknown argument '{other}'")),
                }
            }
            let write = mode.ok_or("`golden` needs --write or --check")?;
            Ok(Cmd::Golden { write, dir })
        }
        "help" | "-h" | "--help" => Ok(Cmd::Help),
        other => Err(format!("unknown command '{other}'")),
    }
}

/// The argument following option `opt`, or an error naming the option and what it takes.
fn value(opt: &str, takes: &str, args: &mut std::slice::Iter<'_, String>) -> Result<PathBuf, String> {
    args.next().filter(|a| !a.starts_with("--")).map(PathBuf::from).ok_or_else(|| format!("{opt} needs {takes}"))
}

/// The libraries to package: this machine's linux64 build and, where its toolchain is
/// installed, the win64 one (each unless a `--binary` of the same platform replaces it), and
/// the `--binary` ones.
fn binaries(build: bool, extra: Vec<Binary>) -> Result<Vec<Binary>, String> {
    let root = workspace::root()?;
    let mut all = Vec::new();
    if !extra.iter().any(|b| b.platform == workspace::HOST_PLATFORM) {
        let library = if build {
            let built = workspace::build_library(&root)?;
            let linkage = match built.linkage {
                workspace::Linkage::Portable => "linked against glibc 2.17",
                workspace::Linkage::Host => "linked against this machine's glibc",
            };
            println!("built {} ({linkage}; debug info in {})", built.path.display(), built.debug_info.display());
            built.path
        } else {
            workspace::existing_library(&root)?
        };
        all.push(Binary::new(workspace::HOST_PLATFORM, library)?);
    }
    if workspace::windows_off() {
        println!("note: FMU_BUILD_WINDOWS=0: the FMUs carry linux64 only");
    } else if !extra.iter().any(|b| b.platform == "win64") {
        let shipped = workspace::shipped_windows_library_path(&root);
        match (build, workspace::windows_toolchain()) {
            (true, Ok(tools)) => {
                let built = workspace::build_windows_library(&root, &tools)?;
                println!("built {} (win64; debug info in {})", built.path.display(), built.debug_info.display());
                all.push(Binary::new("win64", built.path)?);
            }
            (true, Err(why)) => println!(
                "note: no win64 library ({why}; scripts/install-windows-toolchain installs the toolchain): the FMUs carry linux64 only"
            ),
            (false, _) if shipped.is_file() => all.push(Binary::new("win64", shipped)?),
            (false, _) => println!("note: no win64 library built ({}): the FMUs carry linux64 only", shipped.display()),
        }
    }
    all.extend(extra);
    Ok(all)
}

fn models() -> Result<Vec<Arc<fmi2::ModelInfo>>, String> {
    let models = fmus::shipped_models().map_err(|e| format!("the shipped models are invalid: {e}"))?;
    if models.is_empty() {
        return Err("fmus::shipped_models() returned no models".to_string());
    }
    Ok(models)
}

/// The `generationDateAndTime` of the FMUs to write, said in one line.
fn generation_time(root: &std::path::Path) -> Result<i64, String> {
    let when = workspace::generation_time(root)?;
    println!("model descriptions dated {} ({})", fmi2::xml::utc_date_time(when.secs), when.source);
    Ok(when.secs)
}

/// Builds the library (unless told not to) and packages every model, one line per FMU.
fn all(out: Option<PathBuf>, build: bool, extra: Vec<Binary>) -> Result<(), String> {
    let root = workspace::root()?;
    let when = generation_time(&root)?;
    let binaries = binaries(build, extra)?;
    // The default folder belongs to this tool: FMUs of models no longer shipped are removed
    // from it, so that tests globbing target/fmu/*.fmu see only current ones.
    let (out, owned) = match out {
        Some(dir) => (dir, false),
        None => (workspace::target_dir(&root).join("fmu"), true),
    };
    let models = models()?;
    for info in &models {
        let w = package::write_fmu(info, &binaries, &out, when).map_err(|e| format!("{}: {e}", info.model_name))?;
        println!("wrote {} ({} entries, {} bytes, guid {})", w.path.display(), w.entries, w.bytes, info.guid);
    }
    let examples = out.join("example_inputs.json");
    std::fs::write(&examples, example_inputs_json())
        .map_err(|e| format!("cannot write {}: {e}", examples.display()))?;
    if owned {
        let current: Vec<String> = models.iter().map(|m| format!("{}.fmu", m.model_name)).collect();
        for path in package::stale_fmus(&out, &current)? {
            std::fs::remove_file(&path).map_err(|e| format!("cannot remove {}: {e}", path.display()))?;
            println!("removed {} (no shipped model of that name)", path.display());
        }
    }
    Ok(())
}

/// The example input values of every block with a standalone face, as JSON
/// (`{"Model": {"input": value, ...}, ...}`; Integer inputs as integers), for the Python tests and examples that drive
/// each FMU without a list of their own.
fn example_inputs_json() -> String {
    let models: Vec<String> = fmus::standalone_examples()
        .iter()
        .map(|(model, inputs)| {
            let values: Vec<String> = inputs
                .iter()
                .map(|&(name, x, integer)| match integer {
                    true => format!("\"{name}\": {}", x as i64),
                    false => format!("\"{name}\": {x:?}"),
                })
                .collect();
            format!("  \"{model}\": {{{}}}", values.join(", "))
        })
        .collect();
    format!("{{\n{}\n}}\n", models.join(",\n"))
}

/// Packages one user description. The description is checked (and the assembly built once)
/// before the library is built or anything is written.
fn from(file: &std::path::Path, out: Option<PathBuf>, build: bool, extra: Vec<Binary>) -> Result<(), String> {
    let info = fmus::described_model(file)?;
    // It builds; say where it would not behave as the real drivetrain does.
    let text = powertrain::assembly::desc::read_text(file, "description")?;
    let desc = powertrain::assembly::Description::parse(&text, &file.display().to_string())?;
    for warning in powertrain::assembly::checks::warnings(&desc)? {
        eprintln!("fmu-build: warning: {warning}");
    }
    let root = workspace::root()?;
    let when = generation_time(&root)?;
    let binaries = binaries(build, extra)?;
    let out = out.unwrap_or_else(|| workspace::target_dir(&root).join("fmu"));
    let w = package::write_fmu(&info, &binaries, &out, when).map_err(|e| format!("{}: {e}", info.model_name))?;
    println!("wrote {} ({} entries, {} bytes, guid {})", w.path.display(), w.entries, w.bytes, info.guid);
    Ok(())
}

/// Writes the SSP of one description. The description is checked as an assembly and as a
/// system of block FMUs before the library is built or anything is written.
///
/// With `ecu`, the SSP is the description's own vehicle FMU driven by the Control FMU
/// ([`fmu_build::ecu`]) instead of its blocks.
fn ssp(file: &std::path::Path, out: Option<PathBuf>, build: bool, extra: Vec<Binary>, ecu: bool) -> Result<(), String> {
    let vehicle = fmus::described_model(file)?;
    let mut src = fmus::assembly::Source::load(file)?;
    // Errors name the file as given.
    src.desc.file = file.display().to_string();
    let desc = &src.desc;
    let mut models = models()?;
    let plan = if ecu {
        let plan = fmu_build::ecu::plan(desc, &vehicle, &models)?;
        // The vehicle is the description's model (its resources carry the description), which
        // for a shipped preset replaces the shipped one of the same name.
        models.retain(|m| m.model_name != vehicle.model_name);
        models.push(std::sync::Arc::new(vehicle));
        plan
    } else {
        let (plan, assemblies) = ssp::plan(&src, &models)?;
        models.extend(assemblies);
        plan
    };
    for warning in powertrain::assembly::checks::warnings(desc)?.iter().chain(&plan.warnings) {
        eprintln!("fmu-build: warning: {warning}");
    }
    let problems = ssp::check(&plan, &models);
    if !problems.is_empty() {
        return Err(format!("{}: the SSP does not match the FMUs: {}", file.display(), problems.join("; ")));
    }
    let root = workspace::root()?;
    let when = generation_time(&root)?;
    let libraries = package::read_binaries(&binaries(build, extra)?)?;
    let mut fmus = Vec::new();
    for m in plan.models() {
        let info = models.iter().find(|i| i.model_name == m).ok_or_else(|| format!("no shipped model '{m}'"))?;
        let entries = package::entries(info, libraries.clone(), when).map_err(|e| format!("{m}: {e}"))?;
        fmus.push((m.to_string(), package::zip_entries(&entries)?));
    }
    let entries = ssp::entries(&plan, &models, &fmus, when)?;
    let archive = package::zip_entries(&entries)?;
    let out = out.unwrap_or_else(|| workspace::target_dir(&root).join("fmu"));
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let path = out.join(format!("{}.ssp", plan.name));
    fmu_build::write_atomically(&path, &archive)?;
    println!(
        "wrote {} ({} components, {} connections, FMUs {}, step {} s, {} bytes)",
        path.display(),
        plan.components.len(),
        plan.links.len(),
        plan.models().join(", "),
        fmi2::xml::real(plan.step),
        archive.len()
    );
    Ok(())
}

/// One line per library of each FMU; false if any linux64 library misses the baseline.
fn inspect(fmus: &[PathBuf]) -> Result<bool, String> {
    let mut ok = true;
    for fmu in fmus {
        let report = inspect::inspect_fmu(fmu)?;
        for line in inspect::describe(&report) {
            println!("{line}");
        }
        for problem in report.problems() {
            eprintln!("{}: {problem}", fmu.display());
            ok = false;
        }
    }
    Ok(ok)
}

fn golden(write: bool, dir: Option<PathBuf>) -> Result<bool, String> {
    let dir = match dir {
        Some(dir) => dir,
        None => workspace::root()?.join("modelDescription"),
    };
    let models = models()?;
    if write {
        let report = golden::write(&dir, &models)?;
        for p in &report.written {
            println!("wrote     {}", p.display());
        }
        for p in &report.removed {
            println!("removed   {}", p.display());
        }
        for p in &report.foreign {
            println!("left alone (not a model description): {}", p.display());
        }
        println!("{}: {} written, {} unchanged", dir.display(), report.written.len(), report.unchanged.len());
        return Ok(report.foreign.is_empty());
    }
    let differences = golden::check(&dir, &models)?;
    if differences.is_empty() {
        println!("{}: all {} model descriptions match the code", dir.display(), models.len());
        return Ok(true);
    }
    eprintln!("{} does not match the code:", dir.display());
    for d in &differences {
        eprintln!("  {d}");
    }
    eprintln!("if the interface change is intended: cargo run -p fmu-build -- golden --write");
    Ok(false)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cmd = match parse(&args) {
        Ok(cmd) => cmd,
        Err(e) => {
            eprintln!("fmu-build: {e}\n{USAGE}");
            return ExitCode::FAILURE;
        }
    };
    let result = match cmd {
        Cmd::All { out, build, binaries } => all(out, build, binaries).map(|()| true),
        Cmd::From { file, out, build, binaries } => from(&file, out, build, binaries).map(|()| true),
        Cmd::Ssp { file, out, build, binaries, ecu } => ssp(&file, out, build, binaries, ecu).map(|()| true),
        Cmd::Inspect { fmus } => inspect(&fmus),
        Cmd::Golden { write, dir } => golden(write, dir),
        Cmd::Help => {
            println!("{USAGE}");
            Ok(true)
        }
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    #[test]
    fn command_lines() {
        assert!(matches!(parse(&args("")), Ok(Cmd::All { out: None, build: true, .. })));
        assert!(matches!(parse(&args("--out x")), Ok(Cmd::All { out: Some(_), build: true, .. })));
        assert!(matches!(parse(&args("all --no-build --out x")), Ok(Cmd::All { out: Some(_), build: false, .. })));
        assert!(matches!(parse(&args("--from t.toml --out x")), Ok(Cmd::From { out: Some(_), build: true, .. })));
        assert!(matches!(parse(&args("--ssp t.toml --no-build")), Ok(Cmd::Ssp { out: None, build: false, .. })));
        assert!(parse(&args("--ssp a.toml --from b.toml")).unwrap_err().contains("one of --from and --ssp"));
        assert!(parse(&args("--ssp")).unwrap_err().contains("--ssp needs a description FILE"));
        match parse(&args("all --binary win64=a/fmus.dll --binary darwin64=b.dylib")) {
            Ok(Cmd::All { binaries, .. }) => {
                let platforms: Vec<&str> = binaries.iter().map(|b| b.platform.as_str()).collect();
                assert_eq!(platforms, ["win64", "darwin64"]);
                assert_eq!(binaries[0].path, PathBuf::from("a/fmus.dll"));
            }
            _ => panic!("--binary not parsed"),
        }
        assert!(matches!(parse(&args("inspect a.fmu b.fmu")), Ok(Cmd::Inspect { fmus }) if fmus.len() == 2));
        assert!(parse(&args("--from")).unwrap_err().contains("--from needs a description FILE (.toml)"));
        assert!(parse(&args("--from --out x")).unwrap_err().contains("--from needs a description FILE"));
        assert!(matches!(parse(&args("golden --write")), Ok(Cmd::Golden { write: true, dir: None })));
        assert!(matches!(parse(&args("golden --check --dir d")), Ok(Cmd::Golden { write: false, dir: Some(_) })));
        for bad in [
            "golden",
            "golden --write --check",
            "all --out",
            "all --bogus",
            "--from",
            "frobnicate",
            "inspect",
            "--binary x",
        ] {
            assert!(parse(&args(bad)).is_err(), "{bad}");
        }
    }
}
