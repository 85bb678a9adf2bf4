"""The win64 DLLs of the shipped FMUs, run under Wine, against the linux64 libraries.

One portable C importer, tests/windows/harness.c, is compiled here twice: natively (gcc, dlopen)
and for Windows (x86_64-w64-mingw32-gcc, LoadLibraryW, static libgcc so that the exe needs no
DLL of its own). The native build runs binaries/linux64/<id>.so, the Windows build runs
binaries/win64/<id>.dll under wine64 in a throwaway WINEPREFIX. Both read the same plain-text
job files (written here from the modelDescription.xml read by fmpy; the harness parses no XML)
and write raw little-endian doubles per step plus a text log of statuses and messages, so that:

- every shipped FMU's default experiment gives bit-identical outputs at every step on both (the
  physics uses a pure-Rust libm, so no C runtime's math is involved). Each FMU runs twice: with
  its start values as shipped, and, for the blocks, with the constant inputs of
  test_libcosim.py so that every block moves (the vehicles run their built-in control);
- the bad-input probes (wrong GUID, model exchange, NULL component, NaN/Inf to an input and a
  parameter, unknown value reference, negative/zero/NaN step, wrong time, step past the stop
  time, garbage FMU state, ...) get the same statuses and the same messages on both;
- an FMU state of vehicle6x6 serialized at t = 30 s by the Linux library is deserialized by the
  Windows one and the run goes on to the results of the uninterrupted run, bit for bit, and the
  other way round (the two serialized states are also byte-identical);
- the Linux harness agrees bit for bit with fmpy's FMU2Slave on vehicle6x6, i.e. the harness is
  a faithful importer.

Both builds step with t_k = start + k*h and doStep(t_k, h): the same doubles on both sides.
Real numbers in job files are IEEE 754 bit patterns, so no decimal conversion is involved.
Both harnesses get the same instance name and read the same extracted folder; in the logged
messages only the spelling of the resource folder and the quoted text of an operating-system
error are normalised (see Model.messages), everything else must match character for character.

Resource locations: the Linux harness gets file:///tmp/.../resources, the Windows one
file:///Z:/tmp/.../resources (Wine's Z: is the Unix root). crates/fmi2/src/uri.rs decodes the
URI to the path "/Z:/tmp/..." and, on Windows (`path_from_bytes`, cfg(not(unix))), drops the
slash before the drive letter. Both builds read the same extracted folder.

Skips when wine64, x86_64-w64-mingw32-gcc or gcc is missing, or the FMUs carry no win64
binary, with the reason; with REQUIRE_WIN64=1 (CI) these are failures. Wine is $WINE, else
wine64 or wine on the PATH, else /usr/lib/wine/wine64.
"""

import math
import os
import pathlib
import re
import shutil
import struct
import subprocess
import time
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave

from conftest import DRIVEN_INPUTS, REPO, fmu_dir, fmu_paths, named_fmu

HARNESS_C = REPO / "tests" / "windows" / "harness.c"
WRONG_GUID = "{00000000-0000-0000-0000-000000000000}"
INSTANCE = "harness"
STATE_MODEL = "vehicle6x6"
STATE_TIME = 30.0
WINE_TIMEOUT = 300


TYPE_CODE = {"Real": "R", "Integer": "I", "Boolean": "B"}
# The quoted text of an operating-system error (Rust's io::Error Display); see Model.messages.
OS_ERROR = re.compile(r": [^:|]*\(os error \d+\)")


# ------------------------------------------------------------------------------------------
# Prerequisites


def find_wine() -> str | None:
    if os.environ.get("WINE"):
        w = os.environ["WINE"]
        return shutil.which(w) or (w if os.path.isfile(w) else None)
    for name in ("wine64", "wine"):
        if shutil.which(name):
            return shutil.which(name)
    fallback = "/usr/lib/wine/wine64"
    return fallback if os.access(fallback, os.X_OK) else None


def find_wineserver(wine: str) -> str | None:
    here = pathlib.Path(wine).resolve().parent
    for name in ("wineserver64", "wineserver"):
        if (here / name).is_file():
            return str(here / name)
    return shutil.which("wineserver")


def missing_prerequisite() -> str | None:
    """Why the Windows tests cannot run here, or None."""
    if os.environ.get("WINE") and find_wine() is None:
        return f"WINE={os.environ['WINE']} is not an executable"
    if find_wine() is None:
        return "wine64 not found ($WINE, wine64/wine on the PATH, /usr/lib/wine/wine64)"
    if shutil.which("x86_64-w64-mingw32-gcc") is None:
        return "x86_64-w64-mingw32-gcc (mingw-w64) not found on the PATH"
    if shutil.which("gcc") is None:
        return "gcc not found on the PATH"
    paths = fmu_paths()
    if not paths:
        return f"no FMUs (*.fmu) in {fmu_dir()}"
    without = []
    for p in paths:
        ident = fmpy.read_model_description(str(p)).coSimulation.modelIdentifier
        with zipfile.ZipFile(p) as z:
            if f"binaries/win64/{ident}.dll" not in z.namelist():
                without.append(p.name)
    if without:
        return f"FMUs without binaries/win64/<id>.dll: {', '.join(without)}"
    return None


def win_path(p: pathlib.Path | str) -> str:
    """The path under Wine's drive Z: (the Unix root)."""
    return "Z:" + str(pathlib.Path(p).resolve()).replace("/", "\\")


def bits(x: float) -> str:
    return "0x%016x" % struct.unpack("<Q", struct.pack("<d", float(x)))[0]


# ------------------------------------------------------------------------------------------
# The session: both harnesses and a Wine prefix


class Toolchain:
    def __init__(self, root: pathlib.Path):
        self.root = root
        self.wine = find_wine()
        self.native = root / "harness"
        self.exe = root / "harness.exe"
        self.prefix = root / "wineprefix"
        self.env = dict(os.environ)
        self.env.update(
            WINEPREFIX=str(self.prefix),
            WINEDEBUG="-all",
            WINEDLLOVERRIDES="mscoree,mshtml=",  # no Mono / Gecko install prompts
            WINEARCH="win64",
        )
        self.env.pop("DISPLAY", None)
        self.wineserver = find_wineserver(self.wine)
        self.wine_seconds = 0.0
        self.wine_runs = 0
        self.prefix_seconds = 0.0
        self.summary: list[str] = []

    def build(self):
        flags = ["-std=c11", "-O2", "-ffp-contract=off", "-Wall", "-Wextra"]
        for cmd in (
            ["gcc", *flags, str(HARNESS_C), "-o", str(self.native), "-ldl"],
            ["x86_64-w64-mingw32-gcc", *flags, "-municode", "-static", "-static-libgcc", str(HARNESS_C),
             "-o", str(self.exe)],
        ):
            p = subprocess.run(cmd, capture_output=True, text=True)
            assert p.returncode == 0, f"{' '.join(cmd)} failed:\n{p.stdout}{p.stderr}"

    def make_prefix(self):
        t0 = time.perf_counter()
        self.prefix.mkdir()
        if self.wineserver:
            # The server of this prefix only, kept running until close() so that each wine64
            # call starts in ~0.1 s. It daemonizes: no pipes it would inherit and hold open.
            subprocess.run([self.wineserver, "-p"], env=self.env, stdin=subprocess.DEVNULL,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60)
        log = self.root / "wineboot.log"
        with open(log, "wb") as out:
            p = subprocess.run([self.wine, "wineboot", "--init"], env=self.env, stdin=subprocess.DEVNULL,
                               stdout=out, stderr=subprocess.STDOUT, timeout=WINE_TIMEOUT)
        assert p.returncode == 0, f"wineboot --init failed ({p.returncode}):\n{log.read_text(errors='replace')}"
        self.prefix_seconds = time.perf_counter() - t0

    def close(self):
        if self.wineserver and self.prefix.exists():
            for flag in ("-k", "-w"):  # kill this prefix's server, wait until it is gone
                subprocess.run([self.wineserver, flag], env=self.env, stdin=subprocess.DEVNULL,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60)
        shutil.rmtree(self.prefix, ignore_errors=True)  # ~700 MB of Wine's DLLs

    def run(self, linux_jobs: list[pathlib.Path], windows_jobs: list[pathlib.Path]):
        """Runs both harnesses at once (the Linux one natively, the Windows one under Wine)."""
        t0 = time.perf_counter()
        lin = subprocess.Popen([str(self.native), *map(str, linux_jobs)], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
        win = subprocess.Popen([self.wine, str(self.exe), *map(win_path, windows_jobs)], env=self.env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        win_out, win_err = win.communicate(timeout=WINE_TIMEOUT)
        wine_seconds = time.perf_counter() - t0
        lin_out, lin_err = lin.communicate(timeout=WINE_TIMEOUT)
        self.wine_seconds += wine_seconds
        self.wine_runs += 1
        return (lin.returncode, lin_out + lin_err), (win.returncode, win_out + win_err), wine_seconds


@pytest.fixture(scope="session")
def toolchain(tmp_path_factory):
    reason = missing_prerequisite()
    if reason:
        if os.environ.get("REQUIRE_WIN64") == "1":
            pytest.fail(f"REQUIRE_WIN64=1: {reason}")
        pytest.skip(reason)
    tc = Toolchain(tmp_path_factory.mktemp("windows"))
    tc.build()
    try:
        tc.make_prefix()
        yield tc
    finally:
        tc.close()
        print(f"\n\nWindows (Wine) vs Linux: harness built, WINEPREFIX created in {tc.prefix_seconds:.1f} s; "
              f"{tc.wine_runs} wine64 runs took {tc.wine_seconds:.1f} s in all")
        for line in tc.summary:
            print(line)


# ------------------------------------------------------------------------------------------
# One FMU: extraction, job files, both runs


class Model:
    def __init__(self, fmu_path: pathlib.Path, root: pathlib.Path):
        self.path = fmu_path
        self.md = fmpy.read_model_description(str(fmu_path))
        self.name = self.md.modelName
        self.ident = self.md.coSimulation.modelIdentifier
        self.dir = root / self.name
        self.unzipped = pathlib.Path(fmpy.extract(str(fmu_path), unzipdir=str(self.dir / "fmu")))
        self.resources = self.unzipped / "resources"
        d = self.md.defaultExperiment
        self.start = float(d.startTime) if d and d.startTime is not None else 0.0
        self.stop = float(d.stopTime) if d and d.stopTime is not None else self.start + 1.0
        self.step = float(d.stepSize) if d and d.stepSize is not None else (self.stop - self.start) / 1000
        self.steps = round((self.stop - self.start) / self.step)
        assert self.start + self.steps * self.step == pytest.approx(self.stop, rel=1e-12, abs=1e-12)
        by_name = {v.name: v for v in self.md.modelVariables}
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output" and v.type in TYPE_CODE]
        self.unrecorded = [v.name for v in self.md.modelVariables if v.causality == "output" and v.type not in TYPE_CODE]
        self.driven = [(by_name[n], x) for n, x in DRIVEN_INPUTS.get(self.name, {}).items()]
        real_inputs = [v for v in self.md.modelVariables if v.causality == "input" and v.type == "Real"]
        real_params = [v for v in self.md.modelVariables if v.causality == "parameter" and v.type == "Real"]
        self.probe_input = real_inputs[0] if real_inputs else None
        self.probe_param = real_params[0] if real_params else None

    def platform(self, side: str):
        """(library, resource URI, path spelling) for 'linux' or 'windows'."""
        if side == "linux":
            lib = self.unzipped / "binaries" / "linux64" / f"{self.ident}.so"
            return str(lib), self.resources.resolve().as_uri(), lambda p: str(pathlib.Path(p).resolve())
        lib = self.unzipped / "binaries" / "win64" / f"{self.ident}.dll"
        uri = pathlib.PureWindowsPath(win_path(self.resources)).as_uri()  # file:///Z:/tmp/...
        return win_path(lib), uri, win_path

    def resource_spelling(self, side: str) -> str:
        """How the library shows the resource folder in messages (for the normalisation)."""
        if side == "linux":
            return str(self.resources.resolve())
        return "Z:" + str(self.resources.resolve())  # the URI's path without its leading '/'

    def job(self, side: str, mode: str, tag: str, inputs=(), save_step=None, state_file=None):
        lib, uri, spell = self.platform(side)
        job, f64, log = (self.dir / f"{tag}.{side}.{ext}" for ext in ("job", "f64", "log"))
        lines = [
            f"# {self.name}: {mode} on {side}",
            f"mode {mode}",
            f"library {lib}",
            f"guid {self.md.guid}",
            f"resources {uri}",
            f"instance {INSTANCE}",
            f"start {bits(self.start)}",
            f"stop {bits(self.stop)}",
            f"step {bits(self.step)}",
            f"steps {self.steps}",
            f"values_file {spell(f64)}",
            f"log_file {spell(log)}",
        ]
        if save_step is not None:
            lines.append(f"save_step {save_step}")
        if state_file is not None:
            lines.append(f"state_file {spell(state_file)}")
        for v, x in inputs:
            if v.type == "Real":
                lines.append(f"input R {v.valueReference} {bits(x)}  # {v.name} = {x!r}")
            else:
                lines.append(f"input {TYPE_CODE[v.type]} {v.valueReference} {int(x)}  # {v.name}")
        for v in self.outputs:
            lines.append(f"output {TYPE_CODE[v.type]} {v.valueReference}  # {v.name}")
        if mode == "probes":
            if self.probe_input is not None:
                lines.append(f"probe_input {self.probe_input.valueReference}  # {self.probe_input.name}")
            if self.probe_param is not None:
                lines.append(f"probe_param {self.probe_param.valueReference}  # {self.probe_param.name}")
        job.write_text("\n".join(lines) + "\n", encoding="utf-8")
        return job, f64, log

    def values(self, f64: pathlib.Path) -> np.ndarray:
        data = np.fromfile(f64, dtype="<f8")
        cols = len(self.outputs) + 1
        assert data.size % cols == 0, f"{f64}: {data.size} doubles is not a multiple of {cols} columns"
        return data.reshape(-1, cols)

    def messages(self, log: pathlib.Path, side: str) -> list[str]:
        """The log lines with what must differ normalised, and nothing else:

        - the resource folder: '/tmp/.../resources' on Linux, 'Z:/tmp/.../resources' on Windows
          (with '\\' as the separator Rust's Path::join puts after it there);
        - the text of an operating-system error that a message quotes (Rust's io::Error Display,
          "<description> (os error <code>)"): the description comes from strerror on Linux and
          from FormatMessageW on Windows, and even the code may differ for the same condition
          (a missing resources/ folder is ENOENT 2 on Linux, ERROR_PATH_NOT_FOUND 3 on Windows).
          Only the wrong-GUID message of the FMUs without resources/model.toml has one (the
          library tries to read resources/model.toml for models packaged by `fmu-build --from`).
        """
        text = log.read_text(encoding="utf-8")
        text = text.replace(self.resource_spelling(side), "<resources>")
        if side == "windows":
            text = text.replace("<resources>\\\\", "<resources>/")  # escaped '\' in the log
        text = OS_ERROR.sub(": <OS error>", text)
        return text.splitlines()


def describe(where: str, rc_out) -> str:
    rc, out = rc_out
    return f"{where} harness exit status {rc}:\n{out[-3000:]}"


class Results:
    """Both runs of one FMU: default experiment (and the driven one), probes."""

    def __init__(self, tc: Toolchain, model: Model):
        self.model = model
        jobs = {"linux": [], "windows": []}
        self.files = {}
        runs = [("default", ())] + ([("driven", model.driven)] if model.driven else [])
        for side in jobs:
            for tag, inputs in runs:
                job, f64, log = model.job(side, "run", tag, inputs)
                jobs[side].append(job)
                self.files[(tag, side)] = (f64, log)
            job, f64, log = model.job(side, "probes", "probes")
            jobs[side].append(job)
            self.files[("probes", side)] = (f64, log)
        self.lin, self.win, self.wine_seconds = tc.run(jobs["linux"], jobs["windows"])
        self.runs = [tag for tag, _ in runs]


@pytest.fixture(scope="session")
def results(toolchain, tmp_path_factory):
    cache = {}
    root = tmp_path_factory.mktemp("fmus")

    def get(fmu_path) -> Results:
        if fmu_path not in cache:
            cache[fmu_path] = Results(toolchain, Model(fmu_path, root))
        return cache[fmu_path]

    yield get
    for r in cache.values():  # the job, value and log files stay for inspection
        shutil.rmtree(r.model.unzipped, ignore_errors=True)


def compare(model: Model, a: np.ndarray, b: np.ndarray):
    """(identical, per-output report lines, largest |difference|) of two value tables."""
    names = ["time"] + [v.name for v in model.outputs]
    assert a.shape == b.shape, f"{a.shape} rows x columns vs {b.shape}"
    same = a.view("<u8") == b.view("<u8")
    lines = []
    largest = 0.0
    for j in np.flatnonzero(~same.all(axis=0)):
        rows = np.flatnonzero(~same[:, j])
        with np.errstate(invalid="ignore"):
            d = np.abs(a[:, j] - b[:, j])
        dmax = float(np.nanmax(d)) if np.isfinite(d).any() else math.nan
        span = float(np.nanmax(a[:, j]) - np.nanmin(a[:, j]))
        largest = max(largest, dmax) if not math.isnan(dmax) else largest
        lines.append(
            f"  {names[j]}: {rows.size} of {a.shape[0]} steps differ, first at row {rows[0]}, "
            f"largest |difference| {dmax:.3e} (range of the output {span:.3e})"
        )
    return bool(same.all()), lines, largest


# ------------------------------------------------------------------------------------------
# The tests


def test_default_experiment_is_bit_identical_on_windows(fmu_path, results, toolchain):
    r = results(fmu_path)
    m = r.model
    assert r.lin[0] == 0, describe("Linux", r.lin)
    assert r.win[0] == 0, describe("Windows (Wine)", r.win)
    assert not m.unrecorded, f"outputs of types the harness does not record: {m.unrecorded}"
    failures = []
    for tag in r.runs:
        lin = m.values(r.files[(tag, "linux")][0])
        win = m.values(r.files[(tag, "windows")][0])
        assert lin.shape[0] == m.steps + 1, f"{tag}: {lin.shape[0]} rows, expected {m.steps + 1}"
        identical, lines, largest = compare(m, lin, win)
        moving = int(sum(np.unique(lin[:, j]).size > 1 for j in range(1, lin.shape[1])))
        line = (
            f"{m.name:22s} {tag:8s} {m.steps:5d} steps x {len(m.outputs):3d} outputs "
            f"({moving:3d} not constant): identical {'yes' if identical else 'NO'}"
            + ("" if identical else f", largest |difference| {largest:.3e}")
            + f"; wine {r.wine_seconds:.2f} s (run{'s' if len(r.runs) > 1 else ''} + probes)"
        )
        print(line)
        toolchain.summary.append(line)
        if not identical:
            failures.append(f"{tag} run of {m.name}: outputs differ between Linux and Windows:\n" + "\n".join(lines))
        # The logs of the runs (calls and statuses, no messages expected) agree too.
        lin_log = m.messages(r.files[(tag, "linux")][1], "linux")
        win_log = m.messages(r.files[(tag, "windows")][1], "windows")
        if lin_log != win_log:
            failures.append(f"{tag} run of {m.name}: the logs differ:\n" + diff(lin_log, win_log))
    assert not failures, "\n".join(failures)


def diff(a: list[str], b: list[str]) -> str:
    import difflib

    return "\n".join(difflib.unified_diff(a, b, "linux", "windows", lineterm="", n=1))


def test_bad_inputs_get_the_same_statuses_and_messages_on_windows(fmu_path, results):
    r = results(fmu_path)
    m = r.model
    assert r.lin[0] == 0, describe("Linux", r.lin)
    assert r.win[0] == 0, describe("Windows (Wine)", r.win)
    lin = m.messages(r.files[("probes", "linux")][1], "linux")
    win = m.messages(r.files[("probes", "windows")][1], "windows")
    # The probes did what they are for: errors, with messages.
    statuses = [line for line in lin if line.startswith("call ")]
    assert "call fmi2DoStep(negative step) -> 3" in lin
    assert "call fmi2DoStep(NULL) -> 3" in lin
    assert lin.count("call fmi2Instantiate -> NULL") == 2, "wrong GUID and model exchange must be refused"
    if m.probe_input is not None:
        assert "call fmi2SetReal(input, NaN) -> 3" in lin
    errors = [line for line in lin if line.startswith("log 3|logStatusError|")]
    assert any(WRONG_GUID in e for e in errors), "the wrong GUID is not named in a message"
    assert lin == win, f"{m.name}: probes differ ({len(statuses)} calls):\n" + diff(lin, win)
    if (m.resources / "model.toml").is_file():
        # A vehicle's preset and the description in its resources are one model: named once.
        guid_error = next(e for e in errors if WRONG_GUID in e)
        assert guid_error.count(m.md.guid) == 1, f"the model is not named exactly once: {guid_error}"


def test_a_description_packaged_by_fmu_build_runs_from_its_resources_on_windows(results, toolchain, tmp_path):
    """A model that exists only as resources/model.toml (no preset compiled in): the Windows
    library must read it through the file:///Z:/... resource URI to instantiate it at all."""
    cargo = os.environ.get("CARGO", "cargo")
    subprocess.run(
        [cargo, "run", "-q", "--release", "-p", "fmu-build", "--", "--from",
         str(REPO / "validation" / "CoupledClutches.toml"), "--out", str(tmp_path), "--no-build"],
        check=True, cwd=REPO,
    )
    fmu = tmp_path / "CoupledClutches.fmu"
    with zipfile.ZipFile(fmu) as z:
        if "binaries/win64/CoupledClutches.dll" not in z.namelist():
            if os.environ.get("REQUIRE_WIN64") == "1":
                pytest.fail("fmu-build --from packaged no win64 library (REQUIRE_WIN64=1)")
            pytest.skip("no win64 library built (target/binaries/win64)")
    r = results(fmu)
    assert r.lin[0] == 0, describe("Linux", r.lin)
    assert r.win[0] == 0, describe("Windows (Wine)", r.win)
    lin = r.model.values(r.files[("default", "linux")][0])
    win = r.model.values(r.files[("default", "windows")][0])
    identical, lines, _ = compare(r.model, lin, win)
    assert identical, "CoupledClutches differs between Linux and Windows:\n" + "\n".join(lines)
    moving = int(sum(np.unique(lin[:, j]).size > 1 for j in range(1, lin.shape[1])))
    assert moving >= 4, f"only {moving} outputs move: the run proves little"
    print(f"CoupledClutches (from resources/model.toml): {lin.shape[0]} steps x {lin.shape[1] - 1} outputs, identical")


@pytest.fixture(scope="session")
def state_runs(toolchain, results):
    """vehicle6x6 saved at t = 30 s on each side, resumed on the other."""
    r = results(named_fmu(STATE_MODEL))
    m = r.model
    k = round((STATE_TIME - m.start) / m.step)
    files = {}
    saves = {}
    for side in ("linux", "windows"):
        state = m.dir / f"state.{side}.bin"
        saves[side] = m.job(side, "save", "save", save_step=k, state_file=state)
        files[("save", side)] = saves[side][1:] + (state,)
    lin, win, secs_save = toolchain.run([saves["linux"][0]], [saves["windows"][0]])
    assert lin[0] == 0, describe("Linux save", lin)
    assert win[0] == 0, describe("Windows (Wine) save", win)
    # Linux resumes the Windows state, Windows the Linux one.
    resume_lin = m.job("linux", "resume", "resume-from-windows", save_step=k, state_file=files[("save", "windows")][2])
    resume_win = m.job("windows", "resume", "resume-from-linux", save_step=k, state_file=files[("save", "linux")][2])
    lin, win, secs_resume = toolchain.run([resume_lin[0]], [resume_win[0]])
    assert lin[0] == 0, describe("Linux resume", lin)
    assert win[0] == 0, describe("Windows (Wine) resume", win)
    files[("resume", "linux")] = resume_lin[1:]
    files[("resume", "windows")] = resume_win[1:]
    # The FMU continues from its own time t_K = start + K*h, restored with the state.
    for side in ("linux", "windows"):
        log = files[("resume", side)][1].read_text(encoding="utf-8")
        assert f"note time after fmi2SetFMUstate bits {bits(m.start + k * m.step)[2:]}" in log, log
    return r, k, files, secs_save + secs_resume


def test_serialized_fmu_states_are_byte_identical(state_runs):
    r, k, files, _ = state_runs
    lin = files[("save", "linux")][2].read_bytes()
    win = files[("save", "windows")][2].read_bytes()
    first = next((i for i, (x, y) in enumerate(zip(lin, win)) if x != y), None)
    assert lin == win, f"{len(lin)} vs {len(win)} bytes; first difference at byte {first}"


@pytest.mark.parametrize("direction", ["linux-to-windows", "windows-to-linux"])
def test_fmu_state_moves_between_linux_and_windows(state_runs, direction, toolchain):
    r, k, files, secs = state_runs
    m = r.model
    resumed_on = "windows" if direction == "linux-to-windows" else "linux"
    full = m.values(r.files[("default", "linux")][0])
    saved = m.values(files[("save", "windows" if resumed_on == "linux" else "linux")][0])
    resumed = m.values(files[("resume", resumed_on)][0])
    assert saved.shape[0] == k + 1 and resumed.shape[0] == m.steps - k + 1
    ok_saved, lines_saved, _ = compare(m, full[: k + 1], saved)
    identical, lines, largest = compare(m, full[k:], resumed)
    line = (
        f"{m.name} state {direction}: saved at step {k} (t = {k * m.step + m.start:g} s), "
        f"{m.steps - k} steps resumed x {len(m.outputs)} outputs: identical to the uninterrupted Linux run "
        f"{'yes' if identical else 'NO'}" + ("" if identical else f", largest |difference| {largest:.3e}")
        + f"; wine (save + resume, both directions) {secs:.2f} s"
    )
    print(line)
    toolchain.summary.append(line)
    assert ok_saved, "the run up to the save differs from the uninterrupted run:\n" + "\n".join(lines_saved)
    assert identical, f"resumed on {resumed_on}, the outputs differ from the uninterrupted run:\n" + "\n".join(lines)


def test_linux_harness_agrees_with_fmpy(results, toolchain, tmp_path):
    """The harness is a faithful importer: fmpy's FMU2Slave, the same steps, the same bits."""
    r = results(named_fmu(STATE_MODEL))
    m = r.model
    assert r.lin[0] == 0, describe("Linux", r.lin)
    unzipped = fmpy.extract(str(m.path), unzipdir=str(tmp_path / "fmpy"))
    fmu = FMU2Slave(guid=m.md.guid, unzipDirectory=unzipped, modelIdentifier=m.ident, instanceName=INSTANCE)
    fmu.instantiate()
    fmu.setupExperiment(startTime=m.start, stopTime=m.stop)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    groups = {t: [(j + 1, v.valueReference) for j, v in enumerate(m.outputs) if v.type == t] for t in TYPE_CODE}
    getters = {"Real": fmu.getReal, "Integer": fmu.getInteger, "Boolean": fmu.getBoolean}
    table = np.empty((m.steps + 1, len(m.outputs) + 1))

    def record(k):
        table[k, 0] = m.start + k * m.step
        for t, cols in groups.items():
            if cols:
                for (j, _), x in zip(cols, getters[t]([vr for _, vr in cols])):
                    table[k, j] = float(x)

    record(0)
    for k in range(m.steps):
        fmu.doStep(currentCommunicationPoint=m.start + k * m.step, communicationStepSize=m.step)
        record(k + 1)
    fmu.terminate()
    fmu.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)
    harness = m.values(r.files[("default", "linux")][0])
    identical, lines, largest = compare(m, harness, table)
    line = (
        f"{m.name} Linux harness vs fmpy FMU2Slave: {m.steps} steps x {len(m.outputs)} outputs: identical "
        f"{'yes' if identical else 'NO'}" + ("" if identical else f", largest |difference| {largest:.3e}")
    )
    print(line)
    toolchain.summary.append(line)
    assert identical, "the Linux harness and fmpy disagree:\n" + "\n".join(lines)
