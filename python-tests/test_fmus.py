"""Checks every FMU in the FMU folder as an importer would: the archive, the shared library's
exports, the GUID handshake, fmpy's validation and a simulation of the default experiment."""

import ctypes
import html
import os
import subprocess
import sys
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

# Every FMI 2.0 common and co-simulation function (FMI 2.0.4 §2.1 and §4.2).
FMI2_CS_FUNCTIONS = """
    fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
    fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
    fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal
    fmi2SetInteger fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate
    fmi2FreeFMUstate fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
    fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
    fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
    fmi2GetBooleanStatus fmi2GetStringStatus
""".split()


def library_entry(md) -> str:
    return f"binaries/linux64/{md.coSimulation.modelIdentifier}.so"


def test_archive_layout(fmu_path):
    md = fmpy.read_model_description(str(fmu_path))
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None, "not a co-simulation FMU"
    with zipfile.ZipFile(fmu_path) as z:
        infos = z.infolist()
        names = [i.filename for i in infos]
    assert len(names) == len(set(names)), f"duplicate entries: {names}"
    for name in names:
        assert not name.startswith((".", "/")) and "\\" not in name, f"bad entry name {name!r}"
        assert not name.endswith("/"), f"directory entry {name!r}"
    for info in infos:
        assert info.compress_type == zipfile.ZIP_DEFLATED, f"{info.filename} is not deflated"
    required = {"modelDescription.xml", library_entry(md), "documentation/index.html"}
    missing = required - set(names)
    assert not missing, f"missing entries: {sorted(missing)}"
    # Other platforms' libraries, under their FMI 2.0 platform folders (§2.3): win64 where the
    # Windows toolchain built one, or any given to fmu-build --binary.
    identifier = md.coSimulation.modelIdentifier
    other_platforms = {f"binaries/{p}/{identifier}{ext}" for p, ext in
                       [("win64", ".dll"), ("win32", ".dll"), ("linux32", ".so"), ("darwin64", ".dylib")]}
    extra = [n for n in names if n not in required | other_platforms and not n.startswith("resources/")]
    assert not extra, f"unexpected entries: {extra}"
    if os.environ.get("REQUIRE_WIN64") == "1":
        assert f"binaries/win64/{identifier}.dll" in names, "no win64 library (REQUIRE_WIN64=1)"


def test_documentation_lists_every_variable(fmu_path):
    md = fmpy.read_model_description(str(fmu_path))
    with zipfile.ZipFile(fmu_path) as z:
        page = z.read("documentation/index.html").decode("utf-8")
    assert page.lstrip().lower().startswith("<!doctype html>")
    assert f"<title>{html.escape(md.modelName)}" in page
    for v in md.modelVariables:
        assert f"<code>{html.escape(v.name)}</code>" in page, f"variable {v.name} not documented"


def test_library_exports_every_fmi2_cs_function(fmu_path, tmp_path):
    md = fmpy.read_model_description(str(fmu_path))
    with zipfile.ZipFile(fmu_path) as z:
        so = z.extract(library_entry(md), tmp_path)
    lib = ctypes.CDLL(so)
    missing = [f for f in FMI2_CS_FUNCTIONS if not hasattr(lib, f)]
    assert not missing, f"{library_entry(md)} does not export {missing}"
    lib.fmi2GetVersion.restype = ctypes.c_char_p
    lib.fmi2GetTypesPlatform.restype = ctypes.c_char_p
    assert lib.fmi2GetVersion() == b"2.0"
    assert lib.fmi2GetTypesPlatform() == b"default"


def test_guid_handshake(fmu_path, tmp_path):
    md = fmpy.read_model_description(str(fmu_path))
    unzipped = fmpy.extract(str(fmu_path), unzipdir=str(tmp_path / "fmu"))
    ident = md.coSimulation.modelIdentifier

    good = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=ident, instanceName="good")
    good.instantiate()
    good.freeInstance()

    wrong = "{00000000-0000-0000-0000-000000000000}"
    assert wrong != md.guid
    bad = FMU2Slave(guid=wrong, unzipDirectory=unzipped, modelIdentifier=ident, instanceName="bad")
    with pytest.raises(Exception, match="Failed to instantiate"):
        bad.instantiate()


def test_fmpy_validate_finds_no_problem(fmu_path):
    assert validate_fmu(str(fmu_path)) == []
    cli = subprocess.run(
        [sys.executable, "-m", "fmpy.cli", "validate", str(fmu_path)],
        capture_output=True,
        text=True,
    )
    assert cli.returncode == 0, f"fmpy validate failed:\n{cli.stdout}\n{cli.stderr}"


def default_experiment(md):
    """(start, stop, communication step) of the FMU's default experiment."""
    d = md.defaultExperiment
    start = float(d.startTime) if d and d.startTime is not None else 0.0
    stop = float(d.stopTime) if d and d.stopTime is not None else start + 1.0
    step = float(d.stepSize) if d and d.stepSize is not None else (stop - start) / 1000
    return start, stop, step


def test_simulates_default_experiment(fmu_path):
    md = fmpy.read_model_description(str(fmu_path))
    start, stop, step = default_experiment(md)
    result = fmpy.simulate_fmu(
        str(fmu_path),
        fmi_type="CoSimulation",
        start_time=start,
        stop_time=stop,
        output_interval=step,
    )
    assert len(result) >= 2
    assert result["time"][-1] == pytest.approx(stop, abs=step / 2)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert outputs, "the FMU has no outputs"
    for name in outputs:
        values = np.asarray(result[name], dtype=float)
        assert np.all(np.isfinite(values)), f"{name} is not finite"
