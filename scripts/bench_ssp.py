"""The 6x6 truck as an SSP of block FMUs in libcosim: wall time per simulated second against the
monolithic vehicle6x6.fmu in the same master, and libcosim's cost per component and step.

    .venv/bin/python scripts/bench_ssp.py [--runs 3] [--stop 100]
        [--write BENCHMARKS.md --write bench/before-after.md]

Needs the FMUs and the fmu-build binary of the build (`cargo run --release -p fmu-build -- all`).
Each run is a fresh process (python-tests/libcosim_ssp_run.py: libcosim's own SSP loader); the
figure is the median of the runs' time spent stepping (loading and extracting the archives
excluded, reported apart). Measured:

- the truck's SSP (vehicles/vehicle6x6.toml: 21 components, its [ssp] step of 0.25 ms) without
  an observer, recording three outputs with libcosim's time-series observer, and with its
  last-value observer (every variable of every component at every step); the same at 0.5 ms
  without an observer (the largest binary fraction of a millisecond below the coupling's bound
  of 0.57 ms; a 1 ms step is refused by `fmu-build --ssp`);
- the partitioned truck (engine, clutch and gearbox | axles | body; 11 components) at 0.25 ms;
- the monolithic vehicle6x6.fmu alone in libcosim at the same steps (an SSP of one component,
  its built-in control);
- 21 Inertia FMUs without connections at 0.25 ms (an SSP of 21 components): libcosim's cost of
  a component's step, less the Inertia's own 0.2 µs (BENCHMARKS.md (b)).

With --write FILE the section "SSP co-simulation in libcosim" of FILE is replaced (or appended);
give both BENCHMARKS.md and bench/before-after.md (the text scripts/bench appends to the tables it
writes, so that its next run keeps the section).
Run it on a quiet machine; the load average before and after is part of the report.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import zipfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from benchdoc import report  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
RUNNER = ROOT / "python-tests" / "libcosim_ssp_run.py"
SECTION = "## SSP co-simulation in libcosim"
PARTITIONS = (
    'partitions = { powertrain = ["engine", "clutch", "input_shaft", "gearbox"], '
    'axles = ["transfer", "propshaft_front", "propshaft_rear", "bogie", "propshaft_middle", "propshaft_back", '
    '"diff_front", "diff_middle", "diff_rear"], body = ["vehicle"] }\n'
)

# An SSP of `copies` instances of one FMU without connections, stepped as the truck's SSP is
# (libcosim's fixed-step algorithm without worker threads): the master's cost of a component.
PLAIN_SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="plain">
  <ssd:System name="plain">
    <ssd:Elements>
{components}
    </ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{h}" numWorkerThreads="0"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"""


def plain_ssp(fmu: pathlib.Path, copies: int, h: float, work: pathlib.Path) -> pathlib.Path:
    path = work / f"{fmu.stem}_x{copies}_{h:g}.ssp"
    components = "\n".join(
        f'      <ssd:Component name="c{i}" type="application/x-fmu-sharedlibrary" source="resources/{fmu.name}" '
        f'implementation="CoSimulation"/>' for i in range(copies))
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("SystemStructure.ssd", PLAIN_SSD.format(components=components, h=repr(h)))
        z.write(fmu, f"resources/{fmu.name}")
    return path


def fmu_build(*args, env=None):
    exe = ROOT / os.environ.get("CARGO_TARGET_DIR", "target") / "release" / "fmu-build"
    proc = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True,
                          env=dict(os.environ, FMU_BUILD_WINDOWS="0"))
    if proc.returncode != 0:
        sys.exit(f"fmu-build {' '.join(map(str, args))} failed:\n{proc.stderr}")


def ssp_of(text: str, name: str, work: pathlib.Path) -> pathlib.Path:
    folder = work / name
    folder.mkdir()
    (folder / f"{name}.toml").write_text(text)
    shutil.copy(ROOT / "vehicles" / "315_80R22.5_pac2002.tir", folder)
    fmu_build("--ssp", folder / f"{name}.toml", "--no-build", "--out", folder)
    return folder / f"{name}.ssp"


# What a user records of the truck: vehicle speed, engine speed and gear.
TRUCK_OUTPUTS = [["vehicle", "vehicle.speed"], ["clutch_engine", "engine.speed"], ["control", "gear", "integer"]]
OBSERVERS = {
    "none": "no observer",
    "time_series": "time series of vehicle speed, engine speed and gear",
    "last_value": "last-value observer (reads every variable of every component at every step)",
}


def run_ssp(ssp: pathlib.Path, h: float, stop: float, work: pathlib.Path, observer: str = "none",
            observe=()) -> tuple[float, float, list]:
    """(seconds stepping, seconds in all, the observed values after the last step) of one run in
    a fresh process."""
    spec = work / "spec.json"
    steps = int(round(stop / h))
    spec.write_text(json.dumps({"ssp": str(ssp), "steps": steps, "every": steps, "observe": list(observe),
                                "observer": observer}))
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, str(RUNNER), str(spec)], capture_output=True, text=True)
    total = time.perf_counter() - start
    if proc.returncode != 0:
        sys.exit(f"{ssp.name} at {h} s failed: {proc.stderr[-2000:]}")
    out = json.loads(proc.stdout)
    return out["step_wall"], total, out["values"][-1] if out["values"] else []


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--stop", type=float, default=100.0)
    ap.add_argument("--write", type=pathlib.Path, action="append", default=[])
    args = ap.parse_args()
    fmus = ROOT / os.environ.get("CARGO_TARGET_DIR", "target") / "fmu"
    for f in ("vehicle6x6.fmu", "Inertia.fmu"):
        if not (fmus / f).is_file():
            sys.exit(f"{fmus / f} not found: cargo run --release -p fmu-build -- all")
    load_before = os.getloadavg()
    truck = (ROOT / "vehicles" / "vehicle6x6.toml").read_text()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = pathlib.Path(tmp)
        truck_ssp = ssp_of(truck, "vehicle6x6", work)
        cases = [
            ("per block", 21, truck_ssp, 0.00025, "none"),
            ("per block", 21, truck_ssp, 0.00025, "time_series"),
            ("per block", 21, truck_ssp, 0.00025, "last_value"),
            ("per block", 21, ssp_of(truck.replace("step_size = 0.00025", "step_size = 0.0005")
                                     .replace('name = "vehicle6x6"', 'name = "vehicle6x6_05"'), "vehicle6x6_05", work),
             0.0005, "none"),
            ("partitioned", 11, ssp_of(truck.replace("[ssp]\n", "[ssp]\n" + PARTITIONS)
                                       .replace('name = "vehicle6x6"', 'name = "vehicle6x6_partitioned"'),
                                       "vehicle6x6_partitioned", work), 0.00025, "none"),
        ]
        for what, n, ssp, h, observer in cases:
            stop = args.stop
            observe = TRUCK_OUTPUTS if observer == "time_series" and what == "per block" else []
            walls = [run_ssp(ssp, h, stop, work, observer, observe) for _ in range(args.runs)]
            if observe:
                v = walls[-1][2][0]
                # The scenario brakes to a stop at about 60 s: a run that went through is at rest.
                if stop >= 100 and not abs(v) < 0.01:
                    sys.exit(f"{ssp.name}: the observed vehicle speed after {stop} s is {v} m/s, not at rest")
            step = statistics.median(w for w, _, _ in walls)
            load = statistics.median(t - w for w, t, _ in walls)
            rows.append((f"vehicle6x6 SSP, {what}", n, h, stop, step, load, observer))
            print(rows[-1], flush=True)
        for h in (0.00025, 0.0005, 0.02):
            ssp = plain_ssp(fmus / "vehicle6x6.fmu", 1, h, work)
            walls = [run_ssp(ssp, h, args.stop, work) for _ in range(args.runs)]
            rows.append(("vehicle6x6.fmu (monolithic)", 1, h, args.stop, statistics.median(w for w, _, _ in walls),
                         statistics.median(t - w for w, t, _ in walls), "none"))
            print(rows[-1], flush=True)
        stop_inertia = 10.0
        ssp = plain_ssp(fmus / "Inertia.fmu", 21, 0.00025, work)
        inertia = statistics.median(run_ssp(ssp, 0.00025, stop_inertia, work)[0] for _ in range(args.runs))
        print(("21 x Inertia", inertia), flush=True)
    load_after = os.getloadavg()

    def factor(what, h, observer):
        r = next(r for r in rows if r[0].endswith(what) and r[2] == h and r[6] == observer)
        return r[3] / r[4]

    def us_per_step(r):
        return r[4] / (r[3] / r[2]) * 1e6

    stepping, observed, everything = (factor("per block", 0.00025, o) for o in ("none", "time_series", "last_value"))
    per_block = rows[0]
    per_component = inertia / (stop_inertia / 0.00025) / 21
    # Met at the truck's 0.25 ms, four times the steps of the target's 1 ms, which its parts refuse.
    verdict = ("**met** at 0.25 ms" if observed >= 10 else
               "**met** at 0.25 ms for the stepping, **not** with libcosim's observers" if stepping >= 10 else
               "**not met**")
    lines = [
        SECTION,
        "",
        f"Written by `.venv/bin/python scripts/bench_ssp.py --runs {args.runs}"
        + "".join(f" --write {w}" for w in args.write) + f"` ({time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
        f"{os.cpu_count()} cores, load average before {' '.join(f'{x:.2f}' for x in load_before)}, after "
        f"{' '.join(f'{x:.2f}' for x in load_after)}). libcosim's own SSP loader and fixed-step algorithm "
        "(libcosimpy), no worker threads (the SSD's `numWorkerThreads=\"0\"`); medians of "
        f"{args.runs} runs, each in a fresh process; the time spent stepping, the archive's loading apart. "
        "Observer: none, libcosim's time-series observer on the three outputs a user records of the truck "
        "(vehicle speed, engine speed, gear; the run checked to end at rest), or its last-value observer, which "
        "reads every variable of every component (parameters included) at every step whatever is asked of it.",
        "",
        "| target | measured | |",
        "|---|---|---|",
        f"| the per-block SSP of the 6x6 ≥ 10× real time at 1 ms | 1 ms is refused (the coupling's bound is 0.57 ms, "
        f"docs/design.md); at its 0.25 ms: {stepping:.1f}× stepping, {observed:.1f}× recording three outputs, "
        f"{everything:.1f}× with the last-value observer | {verdict} |",
        "",
        "| system | components | step [ms] | observer | simulated [s] | stepping [s] | real-time factor | µs per step "
        "| load [s] |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        name, n, h, stop, wall, load, observer = r
        lines.append(f"| {name} | {n} | {h * 1e3:g} | {observer.replace('_', ' ')} | {stop:g} | {wall:.2f} | "
                     f"{stop / wall:.1f}× | {us_per_step(r):.2f} | {load:.2f} |")
    mono = next(r for r in rows if r[0].startswith("vehicle6x6.fmu") and r[2] == per_block[2])
    lines += [
        "",
        f"libcosim's cost of one component's step: {per_component * 1e6:.2f} µs (21 Inertia FMUs without "
        f"connections at 0.25 ms, {inertia:.2f} s for {stop_inertia:g} s; the Inertia's own step is 0.2 µs). "
        f"So of the per-block SSP's {us_per_step(per_block):.1f} µs per step, about "
        f"{21 * per_component * 1e6:.0f} µs are the master's stepping of 21 components before any connection is "
        f"passed; the 86 connections and the FMUs' own steps make the rest. The monolithic FMU in the same master "
        f"at the same step: {us_per_step(mono):.1f} µs per step (it steps its 4 ms internal step "
        "and interpolates between). The step the per-block truck needs is set by its stiffest, lightest parts "
        "(the 0.1 kg.m2 side gears on the 60 kN.m/rad half-shafts, 123 Hz): an exchange of torques and motions "
        "once per step must resolve them, which the monolithic FMU's implicit solver does not need to. At 0.5 ms "
        "(within that bound) the per-block SSP runs but does not follow the monolithic FMU within the bounds its "
        "test asserts, so 0.25 ms is its step (docs/design.md, \"The step\").",
        "",
    ]
    report("\n".join(lines), SECTION, args.write, "bench_ssp")
    return 0


if __name__ == "__main__":
    sys.exit(main())
