"""Every shipped FMU in libcosimpy 0.0.6 (the Open Simulation Platform's libcosim) and in fmpy,
at the same communication steps: the outputs agree to 1e-12 relative.

libcosim runs in a subprocess (libcosim_run.py), so that a crash cannot take pytest down: a
crash or a failed step is a test failure with libcosim's exit status and output. libcosim counts
time in integer nanoseconds and steps from t_k = k·h_ns/1e9 s by t_{k+1} − t_k; the fmpy side
(fmpy.fmi2.FMU2Slave, a hand-written master loop) takes exactly those steps. Both set the same
constant inputs as initial values so that every block moves; the vehicles run their built-in
control (vehicle6x6 for 5 s, the rest 1 s), at a 1 ms step.
"""

import importlib.util
import json
import pathlib
import shutil
import subprocess
import sys

import fmpy
import pytest
from fmpy.fmi2 import FMU2Slave

from conftest import DRIVEN_INPUTS

HERE = pathlib.Path(__file__).resolve().parent
STEP_NS = 1_000_000
RTOL = 1e-12



def libcosim_available() -> bool:
    return importlib.util.find_spec("libcosimpy") is not None


def span(name: str) -> float:
    return 5.0 if name == "vehicle6x6" else 1.0


def outputs(md):
    reals = [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    integers = [v for v in md.modelVariables if v.causality == "output" and v.type == "Integer"]
    return reals, integers


def inputs_of(md, name):
    by_name = {v.name: v for v in md.modelVariables}
    out = []
    for n, x in DRIVEN_INPUTS.get(name, {}).items():
        v = by_name[n]
        out.append((v.valueReference, "real" if v.type == "Real" else "integer", x))
    return out


def run_fmpy(fmu_path, md, steps, reals, integers, inputs, tmp_path):
    unzip = fmpy.extract(str(fmu_path), unzipdir=str(tmp_path / "fmpy"))
    fmu = FMU2Slave(
        guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="fmu"
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    for vr, kind, x in inputs:
        if kind == "real":
            fmu.setReal([vr], [x])
        else:
            fmu.setInteger([vr], [x])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    rv = [v.valueReference for v in reals]
    iv = [v.valueReference for v in integers]
    trace_r, trace_i = [], []
    for k in range(steps):
        t0 = (k * STEP_NS) / 1e9
        t1 = ((k + 1) * STEP_NS) / 1e9
        fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
        trace_r.append(fmu.getReal(rv) if rv else [])
        trace_i.append(fmu.getInteger(iv) if iv else [])
    fmu.terminate()
    fmu.freeInstance()
    shutil.rmtree(unzip, ignore_errors=True)
    return trace_r, trace_i


@pytest.mark.skipif(not libcosim_available(), reason="libcosimpy is not installed (python-tests/requirements.txt pins 0.0.6)")
def test_libcosim_agrees_with_fmpy(fmu_path, tmp_path):
    md = fmpy.read_model_description(str(fmu_path))
    name = md.modelName
    steps = round(span(name) * 1e9 / STEP_NS)
    reals, integers = outputs(md)
    inputs = inputs_of(md, name)
    spec = {
        "fmu": str(fmu_path),
        "step_ns": STEP_NS,
        "steps": steps,
        "reals": [v.valueReference for v in reals],
        "integers": [v.valueReference for v in integers],
        "inputs": inputs,
    }
    spec_file = tmp_path / "spec.json"
    spec_file.write_text(json.dumps(spec))
    proc = subprocess.run(
        [sys.executable, str(HERE / "libcosim_run.py"), str(spec_file)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, (
        f"libcosim run of {name} failed (exit status {proc.returncode}):\n"
        f"stdout: {proc.stdout[-2000:]}\nstderr: {proc.stderr[-4000:]}"
    )
    cosim = json.loads(proc.stdout)
    ref_r, ref_i = run_fmpy(fmu_path, md, steps, reals, integers, inputs, tmp_path)
    assert len(cosim["reals"]) == len(ref_r) == steps

    # Relative to the larger magnitude of the two, or to the variable's largest magnitude over
    # the run for values passing through zero.
    scale = [max(abs(row[j]) for row in ref_r) for j in range(len(reals))]
    worst = (0.0, None, None)
    for k, (a_row, b_row) in enumerate(zip(cosim["reals"], ref_r)):
        for j, (a, b) in enumerate(zip(a_row, b_row)):
            denom = max(abs(a), abs(b), scale[j] * 1e-3, 1e-300)
            rel = abs(a - b) / denom
            if rel > worst[0]:
                worst = (rel, k, reals[j].name)
    print(f"{name}: {steps} steps, largest relative difference libcosim vs fmpy {worst[0]:.3g}")
    assert worst[0] <= RTOL, f"{name}: {worst[2]} at step {worst[1]} differs by {worst[0]:.3g} relative"
    assert cosim["integers"] == ref_i, f"{name}: Integer outputs differ"
    # Something happened: the outputs are not all constant.
    assert any(abs(r - c) > 0 for r, c in zip(ref_r[-1], ref_r[0])) or name == "Shaft", f"{name} does not move"
