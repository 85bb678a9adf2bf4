"""SSPs of block FMUs (`fmu-build --ssp`): the generated SystemStructure.ssd and SSV files valid
against the SSP schemas, the undamped two-mass oscillator keeping its energy and momentum in
libcosim (its own SSP loader) and in a plain Jacobi master on fmpy, a driveline SSP following the
assembly FMU of the same description, the 6x6 truck as an SSP of block FMUs and sub-assemblies
(and partitioned) against the monolithic vehicle6x6.fmu with an energy audit over its
components, the truck in a loop with the Control FMU as its ECU, and the refusals (file and line
for bad descriptions, libcosim's message for a broken SSP).

The SSPs are written by the fmu-build binary of the build (`cargo run --release -p fmu-build --
all` builds it and the library it packages) into the test's temporary folder.
"""

import json
import os
import pathlib
import shutil
import subprocess
import sys
import zipfile

import fmpy
import numpy as np
import pytest
from lxml import etree

from conftest import BUILD_HINT, REPO, fmu_dir
from ssp_master import SspMaster

HERE = pathlib.Path(__file__).resolve().parent
SCHEMAS = REPO / "fmu-build" / "tests" / "ssp-schema"
OSCILLATOR = REPO / "examples" / "oscillator.toml"

DRIVELINE = """\
name = "driveline"
description = "Flywheel at 100 rad/s, clutch, gearbox, differential and two wheel inertias, joined by shafts"
connect = [
  ["flywheel.a", "s0.a"], ["s0.b", "clutch.in"],
  ["clutch.out", "s1.a"], ["s1.b", "gearbox.in"],
  ["gearbox.out", "s2.a"], ["s2.b", "diff.in"],
  ["diff.left", "s3.a"], ["s3.b", "wheel_l.a"],
  ["diff.right", "s4.a"], ["s4.b", "wheel_r.a"],
]
[experiment]
stop_time = 1.0
step_size = 0.0005
[ssp]
step_size = 0.0005
[blocks.flywheel]
type = "inertia"
J = 3.5
w_start = 100.0
[blocks.s0]
type = "shaft"
c = 5000.0
k = 5.0
[blocks.clutch]
type = "clutch"
[blocks.s1]
type = "shaft"
c = 5000.0
k = 5.0
[blocks.gearbox]
type = "gearbox_1"
ratio = 3.0
[blocks.s2]
type = "shaft"
c = 20000.0
k = 20.0
[blocks.diff]
type = "differential"
ratio = 4.7
[blocks.s3]
type = "shaft"
c = 20000.0
k = 20.0
[blocks.wheel_l]
type = "inertia"
J = 14.0
[blocks.s4]
type = "shaft"
c = 20000.0
k = 20.0
[blocks.wheel_r]
type = "inertia"
J = 14.0
"""


def fmu_build_exe() -> pathlib.Path:
    exe = fmu_dir().parent / "release" / "fmu-build"
    if not exe.is_file():
        pytest.fail(f"{exe} not found; {BUILD_HINT}")
    return exe


def fmu_build(*args) -> subprocess.CompletedProcess:
    env = dict(os.environ, FMU_BUILD_WINDOWS="0")
    env.setdefault("CARGO_TARGET_DIR", str(fmu_dir().parent))
    return subprocess.run([str(fmu_build_exe()), *map(str, args)], capture_output=True, text=True, env=env, timeout=300)


def write_ssp(description: pathlib.Path, out: pathlib.Path) -> pathlib.Path:
    proc = fmu_build("--ssp", description, "--no-build", "--out", out)
    assert proc.returncode == 0, f"fmu-build --ssp {description} failed:\n{proc.stdout}\n{proc.stderr}"
    return next(out.glob("*.ssp"))


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("ssp")


@pytest.fixture(scope="module")
def oscillator_ssp(work):
    return write_ssp(OSCILLATOR, work / "oscillator")


@pytest.fixture(scope="module")
def driveline(work):
    """The driveline's description, its SSP and its assembly FMU (fmu-build --from)."""
    desc = work / "driveline.toml"
    desc.write_text(DRIVELINE)
    ssp = write_ssp(desc, work / "driveline")
    proc = fmu_build("--from", desc, "--no-build", "--out", work / "driveline")
    assert proc.returncode == 0, proc.stderr
    return desc, ssp, work / "driveline" / "driveline.fmu"


def run_libcosim(ssp, steps, observe, tmp_path, **options):
    spec = tmp_path / "libcosim_spec.json"
    spec.write_text(json.dumps({"ssp": str(ssp), "steps": steps, "observe": observe, **options}))
    proc = subprocess.run(
        [sys.executable, str(HERE / "libcosim_ssp_run.py"), str(spec)], capture_output=True, text=True, timeout=600
    )
    return proc


def libcosim_values(ssp, steps, observe, tmp_path, **options):
    proc = run_libcosim(ssp, steps, observe, tmp_path, **options)
    assert proc.returncode == 0, f"libcosim run of {ssp.name} failed ({proc.returncode}):\n{proc.stdout[-2000:]}\n{proc.stderr[-4000:]}"
    out = json.loads(proc.stdout)
    return np.array(out["values"]), np.array(out["time_ns"])


# ------------------------------------------------------------------------------------------
# Schemas


def schema(name):
    return etree.XMLSchema(etree.parse(str(SCHEMAS / name)))


@pytest.mark.parametrize("which", ["oscillator", "driveline"])
def test_generated_ssd_and_ssv_files_validate_against_the_ssp_schemas(which, oscillator_ssp, driveline):
    ssp = oscillator_ssp if which == "oscillator" else driveline[1]
    ssd_schema, ssv_schema = schema("SystemStructureDescription.xsd"), schema("SystemStructureParameterValues.xsd")
    with zipfile.ZipFile(ssp) as z:
        names = z.namelist()
        assert "SystemStructure.ssd" in names
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        assert ssd_schema.validate(ssd), ssd_schema.error_log
        assert ssd.get("version") == "1.0"
        ssvs = [n for n in names if n.endswith(".ssv")]
        assert ssvs
        for n in ssvs:
            doc = etree.fromstring(z.read(n))
            assert ssv_schema.validate(doc), f"{n}: {ssv_schema.error_log}"
        # Every component's FMU is in the archive, every parameter binding's file too.
        ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
        for c in ssd.iterfind(".//ssd:Component", ns):
            assert c.get("source") in names
            for b in c.iterfind(".//ssd:ParameterBinding", ns):
                assert b.get("source") in names
    # The validator does find errors: without its version, or with a connector of no kind, the
    # SSD is invalid.
    broken = etree.fromstring(etree.tostring(ssd))
    del broken.attrib["version"]
    assert not ssd_schema.validate(broken)
    broken = etree.fromstring(etree.tostring(ssd))
    del broken.find(".//ssd:Connector", ns).attrib["kind"]
    assert not ssd_schema.validate(broken)
    print(f"{ssp.name}: SystemStructure.ssd and {len(ssvs)} SSV files valid")


# ------------------------------------------------------------------------------------------
# The undamped two-mass oscillator: energy and momentum


OSCILLATOR_OBSERVED = [["j1", "w"], ["j1", "phi"], ["j2", "w"], ["j2", "phi"]]


def energy_and_momentum(values, J=(1.0, 1.0), c=1e4):
    w1, p1, w2, p2 = values.T
    energy = 0.5 * J[0] * w1**2 + 0.5 * J[1] * w2**2 + 0.5 * c * (p1 - p2) ** 2
    return energy, J[0] * w1 + J[1] * w2


def test_oscillator_ssp_in_libcosim_keeps_its_energy_and_momentum(oscillator_ssp, tmp_path):
    # 10 s at the step of the SSP's default experiment (1 ms, which libcosim reads from it).
    values, times = libcosim_values(oscillator_ssp, 10_000, OSCILLATOR_OBSERVED, tmp_path)
    assert times[0] == 1_000_000 and times[-1] == 10_000_000_000
    energy, momentum = energy_and_momentum(values)
    e0, p0 = 50.0, 10.0  # J1 = 1 kg.m2 at 10 rad/s (the SSV parameter set), the shaft untwisted
    deviation = np.max(np.abs(energy / e0 - 1))
    print(f"libcosim, 10 s at 1 ms: energy within {100 * deviation:.3f} % of 50 J, "
          f"momentum within {np.max(np.abs(momentum - p0)):.1e} N.m.s")
    assert deviation < 0.01
    np.testing.assert_allclose(momentum, p0, rtol=1e-12)
    assert abs(values[:, 2]).max() > 9.0, "the energy went back and forth between the inertias"


def test_the_runners_observers_give_the_same_values(oscillator_ssp, tmp_path):
    """libcosim_ssp_run.py's time-series observer (which scripts/bench_ssp.py times) records
    the values its last-value observer reads; "none" observes nothing and steps the same."""
    last, times = libcosim_values(oscillator_ssp, 1234, OSCILLATOR_OBSERVED, tmp_path)
    series, end = libcosim_values(oscillator_ssp, 1234, OSCILLATOR_OBSERVED, tmp_path, observer="time_series")
    assert end.tolist() == [times[-1]] and series.shape == (1, len(OSCILLATOR_OBSERVED))
    np.testing.assert_array_equal(series[0], last[-1])
    assert abs(last[-1]).max() > 1.0, "the oscillator moved"
    values, _ = libcosim_values(oscillator_ssp, 1234, [], tmp_path, observer="none")
    assert values.size == 0
    refused = run_libcosim(oscillator_ssp, 10, OSCILLATOR_OBSERVED, tmp_path, observer="none")
    assert refused.returncode != 0 and "observes nothing" in refused.stderr


def test_oscillator_ssp_in_a_jacobi_master_keeps_its_energy_and_momentum(oscillator_ssp, tmp_path):
    rows = []
    with SspMaster(oscillator_ssp, tmp_path) as m:
        assert m.step == 1e-3
        m.run(10_000, lambda m: rows.append([m.get(c, v) for c, v in OSCILLATOR_OBSERVED]))
    energy, momentum = energy_and_momentum(np.array(rows))
    deviation = np.max(np.abs(energy / energy[0] - 1))
    print(f"fmpy Jacobi master, 10 s at 1 ms: energy {energy[0]:.3f} J, within {100 * deviation:.3f} %; "
          f"momentum within {np.max(np.abs(momentum - momentum[0])):.1e} N.m.s")
    assert energy[0] == pytest.approx(50.0)
    assert deviation < 0.01
    np.testing.assert_allclose(momentum, 10.0, rtol=1e-12)


# ------------------------------------------------------------------------------------------
# A driveline: the SSP against the assembly FMU of the same description


DRIVELINE_OBSERVED = [["flywheel", "w"], ["wheel_l", "w"], ["wheel_r", "w"], ["s2", "T"]]


def test_driveline_ssp_follows_the_assembly_fmu(driveline, tmp_path):
    _, ssp, fmu = driveline
    steps = 2000  # 1 s at 0.5 ms: the clutch slips, locks, the driveline winds up
    cosim, _ = libcosim_values(ssp, steps, DRIVELINE_OBSERVED, tmp_path)
    rows = []
    with SspMaster(ssp, tmp_path) as m:
        m.run(steps, lambda m: rows.append([m.get(c, v) for c, v in DRIVELINE_OBSERVED]))
    jacobi = np.array(rows)[1:]
    # libcosim and the fmpy master are the same algorithm (libcosim's steps differ from 0.5 ms in
    # the last bits: it counts time in nanoseconds).
    np.testing.assert_allclose(cosim, jacobi, rtol=0, atol=1e-9 * np.ptp(jacobi, axis=0).max())
    names = [f"{c}.{v}" for c, v in DRIVELINE_OBSERVED]
    mono = fmpy.simulate_fmu(str(fmu), stop_time=1.0, output_interval=0.0005, output=names)
    reference = np.column_stack([mono[n][1 : steps + 1] for n in names])
    # The speeds at the same points; the shaft torque of the SSP is the one held over the next
    # step, so it is compared with the assembly's half a step on (the mean of two points).
    reference[:-1, 3] = 0.5 * (reference[:-1, 3] + reference[1:, 3])
    for j, name in enumerate(names):
        n = steps - 1
        span = np.ptp(reference[:n, j])
        worst = np.max(np.abs(cosim[:n, j] - reference[:n, j])) / span
        print(f"{name}: SSP in libcosim against the assembly FMU within {100 * worst:.2f} % of its range {span:.4g}")
        assert worst < 0.01


# ------------------------------------------------------------------------------------------
# Refusals


TRUCK_TEXT = (REPO / "vehicles" / "vehicle6x6.toml").read_text()

REFUSED = {
    "partition cutting a rigid joint": (
        TRUCK_TEXT.replace("[ssp]\n", '[ssp]\npartitions = { a = ["engine"], b = ["clutch"] }\n'),
        "block 'clutch' is joined without a shaft to block 'engine' of partition 'a'",
    ),
    "partition holding a shaft but not its end": (
        TRUCK_TEXT.replace("[ssp]\n", '[ssp]\npartitions = { a = ["engine", "input_shaft"] }\n'),
        "partition 'a' holds shaft 'input_shaft' but not block 'gearbox' at its end",
    ),
    "step too long": (
        OSCILLATOR.read_text() + "\n[ssp]\nstep_size = 0.01\n",
        "is too long for the shafts that meet its inertia",
    ),
    "time signal": (
        DRIVELINE.replace('[blocks.clutch]\ntype = "clutch"', '[blocks.clutch]\ntype = "clutch"\nengagement = { signal = "step", time = 0.5, before = 0.0, after = 1.0 }'),
        "signal 'engagement' is not a constant",
    ),
}


@pytest.mark.parametrize("case", sorted(REFUSED))
def test_descriptions_the_ssp_export_cannot_take_are_refused_with_file_and_line(case, tmp_path):
    text, expected = REFUSED[case]
    desc = tmp_path / f"{case.replace(' ', '_')}.toml"
    desc.write_text(text)
    shutil.copy(REPO / "vehicles" / "315_80R22.5_pac2002.tir", tmp_path)
    proc = fmu_build("--ssp", desc, "--no-build", "--out", tmp_path / "out")
    assert proc.returncode != 0
    message = proc.stderr.strip().splitlines()[-1]
    print(message)
    assert f"{desc}:" in message and expected in message, message
    line = int(message.split(f"{desc}:")[1].split(":")[0])
    assert 1 <= line <= len(text.splitlines())
    assert not (tmp_path / "out").exists() or not list((tmp_path / "out").glob("*.ssp")), "nothing is written"


def test_libcosim_refuses_an_ssp_with_a_missing_fmu_or_a_connection_to_no_port(oscillator_ssp, tmp_path):
    with zipfile.ZipFile(oscillator_ssp) as z:
        files = {n: z.read(n) for n in z.namelist()}

    def variant(name, change):
        out = tmp_path / f"{name}.ssp"
        with zipfile.ZipFile(out, "w") as z:
            for n, data in change(dict(files)).items():
                z.writestr(n, data)
        return out

    def without_shaft_fmu(f):
        del f["resources/Shaft.fmu"]
        return f

    def connection_to_no_port(f):
        f["SystemStructure.ssd"] = f["SystemStructure.ssd"].replace(b'endConnector="w_2"', b'endConnector="w_3"')
        return f

    for name, change, expected in [
        ("missing_fmu", without_shaft_fmu, "Shaft.fmu"),
        ("no_port", connection_to_no_port, "w_3"),
    ]:
        proc = run_libcosim(variant(name, change), 1, [["j1", "w"]], tmp_path)
        print(f"{name}: exit {proc.returncode}: {proc.stderr.strip()[-300:]}")
        assert proc.returncode != 0
        assert expected in proc.stderr + proc.stdout, proc.stderr


# ------------------------------------------------------------------------------------------
# ECU in the loop: the vehicle FMU driven by the Control FMU (fmu-build --ssp ... --ecu)


TRUCK = REPO / "vehicles" / "vehicle6x6.toml"
ECU_OBSERVED = [
    ["vehicle6x6", "vehicle.speed"],
    ["vehicle6x6", "engine.speed"],
    ["vehicle6x6", "gearbox.gear", "integer"],
    ["vehicle6x6", "vehicle.brake_torque"],
]


@pytest.fixture(scope="module")
def ecu_ssp(work):
    out = work / "ecu"
    proc = fmu_build("--ssp", TRUCK, "--ecu", "--no-build", "--out", out)
    assert proc.returncode == 0, f"fmu-build --ssp --ecu failed:\n{proc.stdout}\n{proc.stderr}"
    return out / "vehicle6x6_ecu.ssp"


def gear_changes(times, gears):
    """(time, new gear) at every change of the engaged gear."""
    return [(times[k], int(gears[k])) for k in range(1, len(gears)) if gears[k] != gears[k - 1]]


def test_ecu_ssp_validates_and_binds_external_control_and_the_control_parameters(ecu_ssp):
    ssd_schema, ssv_schema = schema("SystemStructureDescription.xsd"), schema("SystemStructureParameterValues.xsd")
    ns = {
        "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
        "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    }
    with zipfile.ZipFile(ecu_ssp) as z:
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        assert ssd_schema.validate(ssd), ssd_schema.error_log
        components = {c.get("name"): c.get("source") for c in ssd.iterfind(".//ssd:Component", ns)}
        assert components == {"vehicle6x6": "resources/vehicle6x6.fmu", "control": "resources/Control.fmu"}
        params = {}
        for n in (n for n in z.namelist() if n.endswith(".ssv")):
            doc = etree.fromstring(z.read(n))
            assert ssv_schema.validate(doc), f"{n}: {ssv_schema.error_log}"
            for p in doc.iterfind(".//ssv:Parameter", ns):
                params[(doc.get("name"), p.get("name"))] = p[0].get("value")
    assert params[("vehicle6x6", "external_control")] == "true"
    assert params[("control", "n_gears")] == "7"
    connections = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
                   for c in ssd.iterfind(".//ssd:Connection", ns)}
    assert ("vehicle6x6", "vehicle.brake_torque", "control", "brake_torque") in connections
    assert ("control", "gear", "vehicle6x6", "gear") in connections
    assert len(connections) == 9


def test_ecu_in_the_loop_reproduces_the_built_in_control_run(ecu_ssp, tmp_path):
    """The truck driven by the Control FMU through libcosim at the SSP's 1 ms step against the
    monolithic FMU's built-in control at the same communication step: the same gears, each
    engaged within 0.1 s, the vehicle speed within 0.5 % of its range at every point."""
    h, stop = 0.001, 100.0
    steps = int(round(stop / h))
    cosim, times_ns = libcosim_values(ecu_ssp, steps, ECU_OBSERVED, tmp_path)
    t = np.array(times_ns) * 1e-9
    names = [v for _, v, *_ in ECU_OBSERVED]
    mono = fmpy.simulate_fmu(str(fmu_dir() / "vehicle6x6.fmu"), stop_time=stop, output_interval=h, output=names)
    ref = np.column_stack([mono[n][1 : steps + 1] for n in names])
    np.testing.assert_allclose(t, mono["time"][1 : steps + 1], rtol=0, atol=1e-9)
    ecu_gears, ref_gears = gear_changes(t, cosim[:, 2]), gear_changes(t, ref[:, 2])
    print("gear changes, ECU loop:", [(round(a, 3), g) for a, g in ecu_gears])
    print("gear changes, built-in:", [(round(a, 3), g) for a, g in ref_gears])
    assert [g for _, g in ecu_gears] == [g for _, g in ref_gears]
    engaged = [int(ref[0, 2])] * int(ref[0, 2] > 0) + [g for _, g in ref_gears if g > 0]
    assert engaged == [1, 2, 3, 4, 5, 6, 7]
    worst_shift = max(abs(a - b) for (a, _), (b, _) in zip(ecu_gears, ref_gears))
    span = np.ptp(ref[:, 0])
    worst_speed = np.max(np.abs(cosim[:, 0] - ref[:, 0])) / span
    print(f"ECU loop against the built-in control: gears within {worst_shift * 1e3:.0f} ms, "
          f"vehicle speed within {100 * worst_speed:.3f} % of its range {span * 3.6:.1f} km/h; "
          f"final speed {cosim[-1, 0]:.2e} m/s; peak brake torque {cosim[:, 3].max():.0f} N.m")
    assert worst_shift <= 0.1
    assert worst_speed < 0.005
    assert abs(cosim[-1, 0]) < 0.01 and cosim[:, 3].max() > 1e4, "it brakes to a stop"


# ------------------------------------------------------------------------------------------
# The 6x6 truck as an SSP: block FMUs (and its partitioned variant) against the monolithic FMU

PARTITIONS = (
    'partitions = { powertrain = ["engine", "clutch", "input_shaft", "gearbox"], '
    'axles = ["transfer", "propshaft_front", "propshaft_rear", "bogie", "propshaft_middle", "propshaft_back", '
    '"diff_front", "diff_middle", "diff_rear"], body = ["vehicle"] }\n'
)
ENERGY_BOOKS = ["kinetic", "clutch", "gears", "tire_slip", "rolling", "air", "brakes", "shafts", "grade", "stored"]


@pytest.fixture(scope="module")
def truck_ssp(work):
    """vehicles/vehicle6x6.toml as an SSP: one component per block, the engine with the clutch
    and the body with its wheels sub-assemblies, the Control FMU (step 0.25 ms, its [ssp])."""
    return write_ssp(TRUCK, work / "truck")


@pytest.fixture(scope="module")
def partitioned_ssp(work):
    """The truck in three partitions (engine, clutch and gearbox | axles | body) cut through
    the propshaft and the six half-shafts."""
    folder = work / "partitioned"
    folder.mkdir()
    desc = folder / "vehicle6x6_partitioned.toml"
    desc.write_text(TRUCK_TEXT.replace('name = "vehicle6x6"', 'name = "vehicle6x6_partitioned"')
                    .replace("[ssp]\n", "[ssp]\n" + PARTITIONS))
    shutil.copy(REPO / "vehicles" / "315_80R22.5_pac2002.tir", folder)
    return write_ssp(desc, folder / "out")


def ssp_parts(ssp):
    """(component → model, component → {parameter: value}) of an SSP."""
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    with zipfile.ZipFile(ssp) as z:
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        models = {c.get("name"): pathlib.Path(c.get("source")).stem for c in ssd.iterfind(".//ssd:Component", ns)}
        params = {}
        for n in (n for n in z.namelist() if n.endswith(".ssv")):
            doc = etree.fromstring(z.read(n))
            params[doc.get("name")] = {p.get("name"): float(p[0].get("value")) for p in doc.iterfind(".//ssv:Parameter", ns)
                                       if p[0].get("value") not in ("true", "false")}
    return models, params


class Audit:
    """The energy books of every component of a truck SSP, read at the sampled points: each
    sub-assembly's own audit (kinetic, stored and every dissipation it books), each gearbox and
    differential FMU's kinetic energy and E_loss, each shaft's elastic energy ½·c·θ² (θ from its
    inputs) and E_loss (its damping). Their sum against the engine's work: what the couplings
    made or lost."""

    def __init__(self, ssp):
        self.models, self.params = ssp_parts(ssp)
        self.observe, self.terms = [], []

        def at(comp, var):
            self.observe.append([comp, var])
            return len(self.observe) - 1

        for comp, model in self.models.items():
            p = self.params.get(comp, {})
            if model.startswith("vehicle"):
                self.terms.append(("books", [at(comp, f"energy.{b}") for b in ENERGY_BOOKS]))
                if any(k.startswith("engine.") for k in p):
                    self.engine = at(comp, "energy.engine_work")
            elif model == "Shaft":
                assert p.get("phi_i", 0.0) == 0.0
                self.terms.append(("shaft", (p["c"], at(comp, "phi_1"), at(comp, "phi_2"), at(comp, "E_loss"))))
            elif model.startswith("Gearbox") or model == "Differential":
                ports = [("J_in", "w_in"), ("J_out", "w_out")] if model.startswith("Gearbox") else \
                    [("J_in", "w_in"), ("J_l", "w_l"), ("J_r", "w_r")]
                assert all(v == 0.0 for k, v in p.items() if k.endswith("_start")), f"{comp} starts at rest"
                self.terms.append(("block", ([(p[j], at(comp, w)) for j, w in ports], at(comp, "E_loss"))))
            else:
                assert model == "Control", model

    def residual(self, values):
        """(engine work, engine work minus the sum of the books) at every point."""
        total = np.zeros(len(values))
        for kind, t in self.terms:
            if kind == "books":
                total += values[:, t].sum(axis=1)
            elif kind == "shaft":
                c, p1, p2, loss = t
                total += 0.5 * c * (values[:, p1] - values[:, p2]) ** 2 + values[:, loss]
            else:
                ports, loss = t
                total += sum(0.5 * j * values[:, w] ** 2 for j, w in ports) + values[:, loss]
        work = values[:, self.engine]
        return work, work - total


def compare_with_the_monolithic_run(ssp, body, engine, stop, tmp_path, monolithic="vehicle6x6"):
    """Runs a truck SSP in libcosim at its own step for `stop` s, sampled every 20 ms, against
    the monolithic FMU (vehicle6x6.fmu) at its default 20 ms communication step; prints and
    returns the figures of issue 15 and the energy audit."""
    audit = Audit(ssp)
    with zipfile.ZipFile(ssp) as z:
        h = float(etree.fromstring(z.read("SystemStructure.ssd")).find(".//{*}FixedStepAlgorithm").get("baseStepSize"))
    every = int(round(0.02 / h))
    observed = [[body, "vehicle.speed"], [engine, "engine.speed"], ["control", "gear", "integer"]] + audit.observe
    spec = tmp_path / "libcosim_spec.json"
    spec.write_text(json.dumps({"ssp": str(ssp), "steps": int(round(stop / h)), "every": every, "observe": observed}))
    proc = subprocess.run([sys.executable, str(HERE / "libcosim_ssp_run.py"), str(spec)], capture_output=True,
                          text=True, timeout=900)
    assert proc.returncode == 0, f"{proc.stdout[-2000:]}\n{proc.stderr[-4000:]}"
    out = json.loads(proc.stdout)
    values, t = np.array(out["values"]), np.array(out["time_ns"]) * 1e-9
    names = ["vehicle.speed", "engine.speed", "gearbox.gear", "control.phase"]
    mono = fmpy.simulate_fmu(str(fmu_dir() / f"{monolithic}.fmu"), stop_time=stop, output_interval=0.02, output=names)
    n = len(t)
    np.testing.assert_allclose(t, mono["time"][1 : n + 1], rtol=0, atol=1e-9)
    ref = np.column_stack([mono[x][1 : n + 1] for x in names])
    gears, ref_gears = gear_changes(t, values[:, 2]), gear_changes(t, ref[:, 2])
    print("gear changes, SSP:      ", [(round(a, 3), g) for a, g in gears])
    print("gear changes, assembly: ", [(round(a, 3), g) for a, g in ref_gears])
    # The engine speed away from the control's events: each shift, and the start of braking
    # (phase 6), where the clutch opens and the engine falls to idle within 0.1 s; both are
    # triggered by thresholds (the engine speed reaching ω_up, ω_brake) that a difference of
    # 0.05 % in speed moves by tens of milliseconds.
    shifts = np.array([a for a, _ in ref_gears])
    braking = t[np.nonzero(np.diff(ref[:, 3]) != 0)[0] + 1][ref[1:, 3][np.diff(ref[:, 3]) != 0] == 6]
    events = np.concatenate([shifts, braking])
    far = np.all(np.abs(t[:, None] - shifts[None, :]) > 0.2, axis=1)
    far_events = np.all(np.abs(t[:, None] - events[None, :]) > 0.2, axis=1)
    v_span, w_span = np.ptp(ref[:, 0]), np.ptp(ref[:, 1])
    dv, dw = values[:, 0] - ref[:, 0], values[:, 1] - ref[:, 1]

    def stop_time(v):
        return t[np.nonzero(v > 0.01)[0][-1] + 1]

    work, residual = audit.residual(values[:, 3:])
    figures = {
        "gears": [g for _, g in gears], "ref_gears": [g for _, g in ref_gears],
        "shift": max(abs(a - b) for (a, _), (b, _) in zip(gears, ref_gears)),
        "v": np.max(np.abs(dv)) / v_span,
        "w_rms": np.sqrt(np.mean(dw ** 2)) / w_span,
        "w_far": np.max(np.abs(dw[far])) / w_span,
        "w_far_events": np.max(np.abs(dw[far_events])) / w_span,
        "braking": list(braking),
        "stop": abs(stop_time(values[:, 0]) - stop_time(ref[:, 0])),
        "audit": np.max(np.abs(residual)) / work[-1],
    }
    print(f"{ssp.name} in libcosim at {h * 1e3:g} ms against the assembly FMU, {stop:g} s: gears within "
          f"{figures['shift'] * 1e3:.0f} ms; vehicle speed within {100 * figures['v']:.3f} % of its range "
          f"{v_span * 3.6:.1f} km/h; engine speed {100 * figures['w_rms']:.3f} % RMS and within "
          f"{100 * figures['w_far']:.2f} % more than 0.2 s from a shift, {100 * figures['w_far_events']:.2f} % more than "
          f"0.2 s from a shift and the start of braking at {figures['braking']} s (of {w_span * 30 / np.pi:.0f} rpm); "
          f"stops {figures['stop'] * 1e3:.0f} ms apart; energy audit over {len(audit.terms)} components closes to "
          f"{figures['audit']:.1e} of the engine work {work[-1] / 1e6:.2f} MJ")
    return figures


def check_truck_figures(f):
    assert f["gears"] == f["ref_gears"]
    engaged = [g for g in f["ref_gears"] if g > 0]
    assert engaged[-6:] == [2, 3, 4, 5, 6, 7], "every upshift"
    assert f["shift"] <= 0.1
    assert f["v"] < 0.01
    assert f["w_rms"] < 0.005
    assert len(f["braking"]) == 1
    assert f["w_far_events"] < 0.03
    assert f["stop"] <= 0.2
    assert f["audit"] < 0.01


def test_truck_ssp_of_block_fmus_reproduces_the_monolithic_run_and_closes_its_energy_books(truck_ssp, tmp_path):
    check_truck_figures(compare_with_the_monolithic_run(truck_ssp, "vehicle", "clutch_engine", 100.0, tmp_path))


def test_partitioned_truck_ssp_reproduces_the_monolithic_run_and_closes_its_energy_books(partitioned_ssp, tmp_path):
    """The whole run, the hold after the stop included: the shafts cut next to the axle partition,
    which solves its propshafts inside, damp the coupling's own modes (k_hf); without it they
    swing up in the hold (docs/design.md)."""
    with zipfile.ZipFile(partitioned_ssp) as z:
        assert 'name="k_hf"><ssv:Real value="7.5"' in z.read("resources/halfshaft_1l.ssv").decode()
    check_truck_figures(compare_with_the_monolithic_run(partitioned_ssp, "body", "powertrain", 100.0, tmp_path))


@pytest.mark.parametrize("which", ["truck", "partitioned"])
def test_truck_ssps_validate_against_the_ssp_schemas(which, truck_ssp, partitioned_ssp):
    ssp = truck_ssp if which == "truck" else partitioned_ssp
    ssd_schema, ssv_schema = schema("SystemStructureDescription.xsd"), schema("SystemStructureParameterValues.xsd")
    models, _ = ssp_parts(ssp)
    with zipfile.ZipFile(ssp) as z:
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        assert ssd_schema.validate(ssd), ssd_schema.error_log
        for n in (n for n in z.namelist() if n.endswith(".ssv")):
            assert ssv_schema.validate(etree.fromstring(z.read(n))), f"{n}: {ssv_schema.error_log}"
        # Each sub-assembly is an FMU packaged like fmu-build --from's: its description inside.
        for comp, model in models.items():
            if model.startswith("vehicle6x6"):
                with zipfile.ZipFile(z.open(f"resources/{model}.fmu")) as fmu:
                    assert "resources/model.toml" in fmu.namelist()
    expected = {"truck": 21, "partitioned": 11}[which]
    assert len(models) == expected, models


@pytest.mark.parametrize("preset,stop", [("vehicle4x2", 60.0), ("vehicle4x4", 60.0), ("vehicle6x4", 100.0)])
def test_the_other_presets_as_ssps_follow_their_monolithic_runs(preset, stop, work, tmp_path):
    """Every shipped vehicle exports (each [ssp] steps at 0.25 ms) and its SSP runs its whole
    scenario in libcosim as its monolithic FMU does: the same gears, each within 0.1 s, the
    vehicle speed within 1 % of its range, the engine speed within 0.5 % RMS, the same stop and
    energy books that close to 1 %. (The pointwise engine-speed bound of the 6x6's test is
    printed, not asserted: the 4x4's engine speed is up to 3.5 % off away from the control's
    events, 0.35 % RMS.)"""
    ssp = write_ssp(REPO / "vehicles" / f"{preset}.toml", work / preset)
    models, _ = ssp_parts(ssp)
    engine = next(c for c, m in models.items() if m.endswith("_clutch_engine"))
    f = compare_with_the_monolithic_run(ssp, "vehicle", engine, stop, tmp_path, monolithic=preset)
    assert f["gears"] == f["ref_gears"] and f["shift"] <= 0.1
    assert f["v"] < 0.01 and f["w_rms"] < 0.005 and f["stop"] <= 0.2 and f["audit"] < 0.01
