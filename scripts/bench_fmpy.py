"""The fmpy half of scripts/bench, and the report.

Measures, with fmpy's FMU2Slave, (b) a master loop at a 1 ms communication step over the same
number of steps for vehicle6x6.fmu and Inertia.fmu: each step is one doStep and one getReal of
a few outputs (Inertia: w, phi; vehicle6x6: vehicle.speed, engine.speed, and in a third run
clutch.slip as well; see RUNS), timed from the first doStep to the last getReal, after
instantiate/setup/initialize; and (d) the load time: extract the archive, load the library
(FMU2Slave), instantiate, setupExperiment, enter and exit initialization mode, each run from a
fresh extraction directory. Every figure is the median over --runs rounds (the runs of a round
follow each other); the loops of (b) run in --processes fresh processes, each run's figure is
its median in the fastest process, and a ratio is that of those figures.

Then reads the Rust half's JSON (bench all --json), prints the whole table and writes
BENCHMARKS.md with the machine it ran on.

    python scripts/bench_fmpy.py --fmus DIR --rust rust.json --out BENCHMARKS.md [--runs N]
"""

import argparse
import datetime
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import zipfile

import fmpy
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

# (label, model, outputs read each step). The target compares the truck reading as many values
# as the Inertia FMU has outputs (two): each further value costs fmpy's ctypes marshalling about
# 0.1-0.2 us whatever the model; the three-output run shows that cost.
RUNS = [
    ("Inertia", "Inertia", ["w", "phi"]),
    ("vehicle6x6", "vehicle6x6", ["vehicle.speed", "engine.speed"]),
    ("vehicle6x6_3", "vehicle6x6", ["vehicle.speed", "engine.speed", "clutch.slip"]),
]
MODELS = sorted({m for _, m, _ in RUNS})
H = 1e-3


def slave(path, unzipdir, md):
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s


def master_loop(path, md, unzipdir, steps, outputs):
    """Seconds per step of doStep(1 ms) + getReal(outputs)."""
    vr = {v.name: v.valueReference for v in md.modelVariables}
    refs = [vr[n] for n in outputs]
    s = slave(path, unzipdir, md)
    t = 0.0
    start = time.perf_counter()
    for _ in range(steps):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t += H
        values = s.getReal(refs)
    wall = time.perf_counter() - start
    assert all(v == v for v in values)
    s.terminate()
    s.freeInstance()
    return wall / steps


def load_once(path):
    """(extract, load library, instantiate, setup + initialize) in seconds."""
    md = read_model_description(path)
    t0 = time.perf_counter()
    d = extract(path, unzipdir=tempfile.mkdtemp(prefix="bench_load_"))
    t1 = time.perf_counter()
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="load")
    t2 = time.perf_counter()
    s.instantiate()
    t3 = time.perf_counter()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    t4 = time.perf_counter()
    s.terminate()
    s.freeInstance()
    try:
        s.freeLibrary()
    except Exception:
        pass
    shutil.rmtree(d, ignore_errors=True)
    return (t1 - t0, t2 - t1, t3 - t2, t4 - t3)


def machine(load_before):
    cpu = "unknown"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    with open("/proc/loadavg") as f:
        load_after = " ".join(f.read().split()[:3])
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "rustc": rustc,
        "python": platform.python_version(),
        "fmpy": fmpy.__version__,
        "os": f"{platform.system()} {platform.release()}",
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "load_before": load_before,
        "load_after": load_after,
    }


def loops(fmus, runs, steps):
    """(b) in this process: per run label, the seconds per step of every round."""
    paths = {m: os.path.join(fmus, f"{m}.fmu") for m in MODELS}
    mds = {m: read_model_description(p) for m, p in paths.items()}
    dirs = {m: extract(p) for m, p in paths.items()}
    per = {label: [] for label, _, _ in RUNS}
    for _ in range(runs):
        for label, m, outs in RUNS:
            per[label].append(master_loop(paths[m], mds[m], dirs[m], steps, outs))
    for d in dirs.values():
        shutil.rmtree(d, ignore_errors=True)
    return per


def yes(ok):
    return "**met**" if ok else "**not met**"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmus", required=True)
    ap.add_argument("--fmus-linux64", help="the same FMUs packaged with the linux64 library only")
    ap.add_argument("--rust", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--history", help="markdown appended verbatim (before/after figures)")
    ap.add_argument("--alloc", help="output of the allocation test (cargo test ... -- --nocapture)")
    ap.add_argument("--load-before", default="?")
    ap.add_argument("--processes", type=int, default=3, help="fresh processes for (b)")
    ap.add_argument("--loops-only", action="store_true", help="(b) only, as JSON on stdout (used by --processes)")
    a = ap.parse_args()
    if a.loops_only:
        print(json.dumps(loops(a.fmus, a.runs, a.steps)))
        return

    with open(a.rust) as f:
        rust = json.load(f)
    paths = {m: os.path.join(a.fmus, f"{m}.fmu") for m in MODELS}
    mds = {m: read_model_description(p) for m, p in paths.items()}
    dirs = {m: extract(p) for m, p in paths.items()}

    # (b) master loops, alternating the runs, in several fresh processes: the two models' copies
    # of the library land at other addresses in each, and the Inertia loop alone was seen to take
    # 3.1 us per step in some processes and 3.6 us in others. Each run's figure is its fastest
    # process's median (the least disturbed estimate of its cost), the ratio that of those.
    per = {label: [] for label, _, _ in RUNS}
    process_medians = {label: [] for label, _, _ in RUNS}
    process_ratios = []
    for _ in range(a.processes):
        out = subprocess.run(
            [sys.executable, __file__, "--fmus", a.fmus, "--rust", a.rust, "--out", a.out, "--runs", str(a.runs),
             "--steps", str(a.steps), "--loops-only"],
            capture_output=True, text=True, check=True,
        ).stdout
        p = json.loads(out)
        for label in per:
            per[label].extend(p[label])
            process_medians[label].append(statistics.median(p[label]) * 1e6)
        # The ratios of each round (the runs of a round follow each other), then their median.
        process_ratios.append(
            (statistics.median(v / i for v, i in zip(p["vehicle6x6"], p["Inertia"])),
             statistics.median(v / i for v, i in zip(p["vehicle6x6_3"], p["Inertia"])))
        )
    fm = {label: min(v) for label, v in process_medians.items()}
    ratio = fm["vehicle6x6"] / fm["Inertia"]
    ratio3 = fm["vehicle6x6_3"] / fm["Inertia"]
    internal = next(float(v.start) for v in mds["vehicle6x6"].modelVariables if v.name == "solver.internal_step")
    inproc = rust["fmu_in_process_us"]
    share = {label: inproc[label] / fm[label] for label, _, _ in RUNS}
    libsize = {}
    for m, d in dirs.items():
        so = os.path.join(d, "binaries", "linux64", f"{mds[m].coSimulation.modelIdentifier}.so")
        libsize[m] = os.path.getsize(so) / 1e6 if os.path.exists(so) else float("nan")
        shutil.rmtree(d, ignore_errors=True)

    # (d) load times, of the FMUs as shipped and, if given, of the linux64-only ones.
    loads = {}
    variants = [("", a.fmus)] + ([(" (linux64 only)", a.fmus_linux64)] if a.fmus_linux64 else [])
    for suffix, folder in variants:
        for m in MODELS:
            runs = [load_once(os.path.join(folder, f"{m}.fmu")) for _ in range(a.runs)]
            loads[m + suffix] = [statistics.median(x) * 1e3 for x in zip(*runs)] + \
                [statistics.median([sum(r) for r in runs]) * 1e3]

    mach = machine(a.load_before)
    L = []
    L.append("# Benchmarks\n")
    L.append("Written by `scripts/bench` (the Rust half is `bench/`, the fmpy half `scripts/bench_fmpy.py`). "
             f"Every figure is the median of {a.runs} runs. Wall-clock times on a machine shared with other builds: "
             "on this 2-core machine single runs of the same benchmark were seen to vary by up to ±30 % when other "
             "processes ran, so compare figures taken at a similar load average. "
             + (f"Both halves ran pinned to CPU {os.environ['BENCH_PINNED_CPU']} (taskset): unpinned, the 6x6's "
                "100 s run took either about 3.3 or about 5.2 µs per step from one run to the next on this virtual "
                "machine, the slow runs being those the scheduler moved between cores.\n"
                if os.environ.get("BENCH_PINNED_CPU") else "\n"))
    L.append("## Machine\n")
    L.append("| | |\n|---|---|")
    for k, label in [("cpu", "CPU"), ("cores", "cores"), ("os", "OS"), ("rustc", "rustc"), ("python", "Python"),
                     ("fmpy", "fmpy"), ("date", "date"), ("load_before", "load average before (1, 5, 15 min)"),
                     ("load_after", "load average after")]:
        L.append(f"| {label} | {mach[k]} |")
    L.append("")

    p6 = next(p for p in rust["presets"] if p["preset"] == "vehicle6x6")
    sc = rust["scaling"]
    L.append("## Targets\n")
    L.append("| target | measured | |")
    L.append("|---|---|---|")
    L.append(f"| vehicle6x6 in-process ≥ 1000× real time at default settings | {p6['rtf']:.0f}× "
             f"({p6['internal_step'] * 1e3:g} ms, order {p6['order']:.0f}) | {yes(p6['rtf'] >= 1000)} |")
    rms_ok = p6["v_rms"] <= 0.01 and p6["w_rms"] <= 0.01
    max_ok = p6["v_max"] <= 0.01 and p6["w_max"] <= 0.01
    L.append(f"| ... with ≤ 1 % difference against a 10× finer internal step, RMS | vehicle speed {100 * p6['v_rms']:.3f} %, "
             f"engine speed {100 * p6['w_rms']:.3f} % of their range | {yes(rms_ok)} |")
    L.append(f"| ... the same, largest difference | vehicle speed {100 * p6['v_max']:.3f} %, engine speed "
             f"{100 * p6['w_max']:.3f} % of their range | {yes(max_ok)} |")
    L.append(f"| fmpy at 1 ms: vehicle6x6 ≤ 1.3× Inertia's wall time (two outputs read each) | {ratio:.2f}× "
             f"(with a third output read: {ratio3:.2f}×) | {yes(ratio <= 1.3)} |")
    L.append(f"| scaling exponent ≤ 1.2 (chains of N inertia–shaft pairs) | {sc['exponent']:.3f} | {yes(sc['exponent'] <= 1.2)} |")
    if a.alloc:
        counts = []
        with open(a.alloc) as f:
            for line in f:
                parts = line.split()
                if len(parts) >= 4 and parts[2] == "allocations" and parts[3] == "in":
                    counts.append((parts[0], int(parts[1]), int(parts[4])))
        total = sum(c[1] for c in counts)
        steps = sum(c[2] for c in counts)
        L.append(f"| zero heap allocations per step (test `crates/fmus/tests/alloc_free_steps.rs`) | {total} allocations in "
                 f"{steps} steps over {len(counts)} shipped models | {yes(total == 0 and len(counts) > 0)} |")
    def sizes(folder):
        return {f[:-4]: os.path.getsize(os.path.join(folder, f)) for f in os.listdir(folder) if f.endswith(".fmu")}

    archive = sizes(a.fmus)
    with zipfile.ZipFile(os.path.join(a.fmus, "vehicle6x6.fmu")) as z:
        platforms = sorted({n.split("/")[1] for n in z.namelist() if n.startswith("binaries/")})
    limit = 1.5e6 if platforms == ["linux64"] else 3e6
    biggest = max(archive, key=archive.get)
    L.append(f"| every FMU archive ≤ {limit / 1e6:g} MB ({' + '.join(platforms)}) | largest "
             f"{archive[biggest] / 1e6:.2f} MB ({biggest}), smallest {min(archive.values()) / 1e6:.2f} MB "
             f"| {yes(archive[biggest] <= limit)} |")
    if a.fmus_linux64:
        lean = sizes(a.fmus_linux64)
        big = max(lean, key=lean.get)
        L.append(f"| every FMU archive ≤ 1.5 MB (linux64 only, `FMU_BUILD_WINDOWS=0`) | largest {lean[big] / 1e6:.2f} MB "
                 f"({big}) | {yes(lean[big] <= 1.5e6)} |")
        fresh = loads["vehicle6x6 (linux64 only)"][4]
        L.append(f"| fresh fmpy load of vehicle6x6 ≤ 20 ms (linux64 only: extract, load library, instantiate, "
                 f"initialize) | {fresh:.1f} ms | {yes(fresh <= 20)} |")
    shipped = loads["vehicle6x6"][4]
    L.append(f"| (no target) fresh fmpy load of vehicle6x6 as shipped ({' + '.join(platforms)}; fmpy unzips every "
             f"platform's library) | {shipped:.1f} ms | |")
    L.append("")

    L.append("## (a) Vehicle presets in-process\n")
    L.append("Each preset's default experiment (its `[experiment]`: stop time, communication step) at its default "
             "`[solver]` settings: `Assembly::advance` per communication step and the vehicle and engine speed read at "
             "each, timed without building the assembly. Accuracy: one run at a 10× finer internal step, compared at "
             "every communication point; differences relative to the fine run's range (max − min).\n")
    L.append("| preset | simulated [s] | internal step [ms] | order | wall [s] | real-time factor | µs per internal step "
             "| vehicle speed max / RMS diff | engine speed max / RMS diff |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for p in rust["presets"]:
        L.append(f"| {p['preset']} | {p['sim_time']:g} | {p['internal_step'] * 1e3:g} | {p['order']:.0f} | {p['wall']:.4f} | "
                 f"{p['rtf']:.0f}× | {p['us_per_step']:.2f} | {100 * p['v_max']:.3f} % / {100 * p['v_rms']:.3f} % | "
                 f"{100 * p['w_max']:.3f} % / {100 * p['w_rms']:.3f} % |")
    L.append("")

    L.append("## (b) fmpy at a 1 ms communication step\n")
    L.append(f"fmpy {fmpy.__version__} `FMU2Slave` master loop of {a.steps} steps from t = 0 (20 s for the truck: launch and "
             "the first shifts): each step one `doStep(1 ms)` and one `getReal` of the outputs listed, timed from the first "
             "doStep to the last getReal (after instantiate and initialize). FMU share: the in-process cost of the same "
             "calls (`fmus::fmi2DoStep` + `fmi2GetReal` called directly, `bench fmu`) over the fmpy wall time per step; "
             "the rest is fmpy's and ctypes' Python overhead.\n")
    L.append("| model | outputs read | fmpy wall per step [µs] | in-process per step [µs] | FMU share |")
    L.append("|---|---|---|---|---|")
    for label, m, outs in RUNS:
        L.append(f"| {m} | {', '.join(outs)} | {fm[label]:.2f} | {inproc[label]:.2f} | {100 * share[label]:.0f} % |")
    L.append(f"\nvehicle6x6 / Inertia wall time, two outputs read each: **{ratio:.2f}×**; with the third: {ratio3:.2f}× "
             f"(each run's median per step in the fastest of {a.processes} fresh processes; the ratios within each "
             "process, median over its rounds: "
             + ", ".join(f"{r:.2f}× / {r3:.2f}×" for r, r3 in process_ratios) + "). "
             f"The truck's internal step is {internal * 1e3:g} ms: at this 1 ms communication step one call in "
             f"{internal / H:.0f} takes a whole internal step and the others interpolate (docs/design.md, "
             "\"Communication points inside an internal step\").\n")

    L.append("## (c) Scaling with drivetrain size\n")
    L.append("Chains of N inertia–shaft pairs closed by one more inertia and driven by a sine torque, generated as "
             "description text and read with `Description::parse`; implicit order 2 at 1 ms; wall time per "
             "`Assembly::step` after 10 warm-up steps. Build: `Assembly::new` (symbolic analysis, minimum-degree order).\n")
    L.append("| N | bodies | µs per step | µs per step and body | build [ms] |")
    L.append("|---|---|---|---|---|")
    for r in sc["rows"]:
        L.append(f"| {r['n']:.0f} | {r['bodies']:.0f} | {r['us_per_step']:.2f} | {r['us_per_step'] / r['bodies']:.3f} | {r['build_ms']:.2f} |")
    L.append(f"\nFitted exponent (least squares of log time per step against log N): **{sc['exponent']:.3f}**.\n")

    L.append("## (d) Load, instantiate and initialize\n")
    L.append("fmpy: extract the archive into a fresh directory, load the library (`FMU2Slave`, dlopen of the "
             f"{libsize['vehicle6x6']:.1f} MB `libfmus.so` every FMU carries: release build, debug info split off), "
             "`instantiate`, then `setupExperiment` + enter/exit initialization (the assembly is built at exit). "
             "Warm file cache.\n")
    L.append("| model | extract [ms] | load library [ms] | instantiate [ms] | setup + initialize [ms] | total [ms] |")
    L.append("|---|---|---|---|---|---|")
    for m, v in loads.items():
        L.append(f"| {m} | {v[0]:.2f} | {v[1]:.2f} | {v[2]:.2f} | {v[3]:.2f} | {v[4]:.2f} |")
    L.append("\nArchive sizes (deflate; the library is the same in each, the vehicles also carry their description "
             "and tire file):\n")
    L.append("| model | archive [kB] |")
    L.append("|---|---|")
    for m in sorted(archive, key=archive.get, reverse=True):
        L.append(f"| {m} | {archive[m] / 1e3:.0f} |")
    if "load" in rust:
        L.append("\nThrough the C ABI from Rust (libloading), each run in a fresh process (the first instantiate of a "
                 "preset in a process also parses its description and builds its interface):\n")
        L.append("| model | dlopen + symbols [ms] | instantiate [ms] | setup + initialize [ms] | total [ms] |")
        L.append("|---|---|---|---|---|")
        for r in rust["load"]:
            L.append(f"| {r['model']} | {r['dlopen_ms']:.3f} | {r['instantiate_ms']:.3f} | {r['init_ms']:.3f} | {r['total_ms']:.3f} |")
    L.append("")
    if a.history:
        with open(a.history) as f:
            L.append(f.read().rstrip() + "\n")

    text = "\n".join(L)
    with open(a.out, "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
