"""Benchmark of the `sweep` command (python/powertrain_sweep) on vehicle6x6.

    .venv/bin/python scripts/bench_sweep.py [--fmu PATH] [--runs 200] [--rounds 5] [--stop-time 100]
        [--memory-runs 1000] [--memory-stop-time 2] [--loop auto|native|python] [--batch N]
        [--write BENCHMARKS.md]

(a) Throughput: RUNS variants of vehicle6x6 (a Latin hypercube over axle ratio 3.5..5.5 and
    mass 20..41 t, seed 1; the built-in scenario over STOP-TIME s at the default 20 ms
    communication step and 4 ms internal step; the study's metrics are those of
    studies/axle_ratio_payload.toml) on a LocalCluster of 1 worker, then of 2 workers, ROUNDS
    times (the round whose ratio is the median is reported, with every round's ratio); runs/s
    from the first submission to the last result stored (cluster start-up not counted), and
    the workers' CPU time over their wall time (below 100 %: they waited for a core), and the
    CPU time of this process (the client storing the results and the LocalCluster's scheduler
    and nannies, which share it) per run. The workers step in the loop --loop asks for (`sweep
    run --loop`; default auto: the native loop of steploop.c where a C compiler is found, else
    the Python loop); which one ran is printed. The runs of a Dask task: --batch N (`sweep run
    --batch`; default: automatic, about 0.5 s of worker time a task); the tasks are printed.
(b) Per-run overhead, everything but fmi2DoStep: every 2nd variant run on one worker twice,
    back to back on the same instance, as the study runs it and as the bare steps (reset,
    parameters, initialization, then fmi2DoStep alone: `Job.bare`, in the same kind of loop as
    the study's, so that the reference calls fmi2DoStep as cheaply as that loop can: a native
    loop of nothing but the steps against a native study loop), alternating which goes first;
    overhead = 1 - (the bare loop's CPU time) / (the study run's CPU time), the median over the
    pairs (robust to the bursts of other processes on a shared machine), split into the part
    before and after the loop (reset, parameters, initialization, final values, metrics) and
    the reading of the outputs at every point. CPU time of the worker thread, so that the time
    the worker waits for a core on a shared machine does not count; the same from wall times
    beside it. After the two, each variant is also run with the Python loop (the fallback
    without a C compiler), whose overhead against the same bare steps is printed too (and its
    metrics checked equal). End to end on one worker: the elapsed time per run of (a) over the
    bare steps' wall time.
(c) Worker memory: resident set of each worker process of a 2-worker LocalCluster after 10
    runs and after MEMORY-RUNS runs (short runs of MEMORY-STOP-TIME s: what grows per run is
    what the reuse of the instance leaks, whatever the run's length).

With --write FILE the section "Parameter studies on Dask" of FILE is replaced by (or appended as)
the tables printed; give both BENCHMARKS.md and bench/before-after.md (the text scripts/bench
appends to the tables it writes, so that its next run keeps the section):

    .venv/bin/python scripts/bench_sweep.py --write BENCHMARKS.md --write bench/before-after.md
"""

from __future__ import annotations

import argparse
import dataclasses
import datetime
import os
import pathlib
import platform
import statistics
import struct
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from benchdoc import report  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parent.parent
SECTION = "## Parameter studies on Dask"
LOOPS = {"native": "native loop (`steploop.c`, built with the system C compiler, called once a run)",
         "python": "Python loop (a cffi call per `fmi2DoStep` and per read)"}

STUDY = """\
name = "bench"
fmu = "{fmu}"
[experiment]
stop_time = {stop}
step = 0.02
[design]
method = "lhs"
samples = {runs}
seed = {seed}
[vary.axle_ratio]
variables = ["diff_front.ratio", "diff_middle.ratio", "diff_rear.ratio"]
range = [3.5, 5.5]
[vary.payload]
variables = ["vehicle.mass"]
factor = 1000.0
range = [20.0, 41.0]
[metrics.time_to_60]
crossing = "vehicle.speed"
value = 16.667
[metrics.top_speed]
max = "vehicle.speed"
scale = 3.6
[metrics.distance]
final = "vehicle.distance"
[metrics.engine_work_per_km]
final = "energy.engine_work"
per = "distance"
scale = 1e-3
[metrics.stop_distance]
change = "vehicle.distance"
after = {{ max = "vehicle.speed" }}
"""


def default_fmu() -> pathlib.Path:
    if os.environ.get("FMU_DIR"):
        return pathlib.Path(os.environ["FMU_DIR"]) / "vehicle6x6.fmu"
    return REPO / os.environ.get("CARGO_TARGET_DIR", "target") / "fmu" / "vehicle6x6.fmu"


def load_study(tmp: pathlib.Path, fmu, runs, stop, seed=1):
    from powertrain_sweep import study as study_mod

    path = tmp / f"bench-{runs}-{stop}-{seed}.toml"
    path.write_text(STUDY.format(fmu=fmu, runs=runs, stop=stop, seed=seed))
    return study_mod.load(path)


def same_bits(a: dict, b: dict) -> bool:
    """The same metrics bit for bit (a NaN, e.g. a speed never reached in a short run, equal to
    itself)."""
    return a.keys() == b.keys() and all(struct.pack("<d", a[k]) == struct.pack("<d", b[k]) for k in a)


def run_on(study, workers: int, out: pathlib.Path, client=None, loop="auto", batch=None):
    """(summary, rows, CPU time of this process in the run) of the study on a fresh
    LocalCluster of `workers` (or on `client`)."""
    from powertrain_sweep import runner
    from powertrain_sweep.store import Store, read_rows

    store = Store(out, study.describe(), resume=False)
    own = client is None
    cluster = None
    if own:
        client, cluster = runner.connect(None, workers)
    try:
        client.wait_for_workers(workers, timeout=120)
        cpu = time.process_time()
        summary = runner.run(study, store, client, progress=False, log=lambda *a: None, loop=loop, batch=batch)
        cpu = time.process_time() - cpu
    finally:
        if own:
            client.close()
            cluster.close()
    rows = read_rows(out)
    bad = [r for r in rows if r["status"] != "ok"]
    if bad:
        raise SystemExit(f"bench_sweep: {len(bad)} runs failed, e.g. {bad[0]['message']}")
    return summary, rows, cpu


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", type=pathlib.Path, default=default_fmu())
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=5,
                    help="throughput rounds, each 1 then 2 workers; the round of the median ratio is reported")
    ap.add_argument("--stop-time", type=float, default=100.0)
    ap.add_argument("--memory-runs", type=int, default=1000)
    ap.add_argument("--memory-stop-time", type=float, default=2.0)
    ap.add_argument("--loop", choices=("auto", "native", "python"), default="auto",
                    help="the workers' stepping loop (as `sweep run --loop`; the bare reference steps run in the same)")
    ap.add_argument("--batch", type=int, metavar="N",
                    help="runs per Dask task in (a) and (c) (as `sweep run --batch`; default: automatic)")
    ap.add_argument("--write", type=pathlib.Path, action="append", default=[],
                    help="replace or add the section in this file (may be repeated: BENCHMARKS.md and "
                         "bench/before-after.md, which scripts/bench appends to the tables it writes)")
    args = ap.parse_args()
    if args.batch is not None and args.batch < 1:
        print("bench_sweep: --batch needs N >= 1", file=sys.stderr)
        return 2
    if not args.fmu.is_file():
        print(f"bench_sweep: {args.fmu} not found; build it with: cargo run --release -p fmu-build -- all", file=sys.stderr)
        return 2
    from powertrain_sweep import runner, worker

    load_before = " ".join(open("/proc/loadavg").read().split()[:3])
    started = datetime.datetime.now(datetime.timezone.utc)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="bench-sweep-"))
    study = load_study(tmp, args.fmu, args.runs, args.stop_time)
    rounds = []
    loops = set()
    for k, n in ((k, n) for k in range(args.rounds) for n in (1, 2)):
        if n == 1:
            rounds.append({})
        results = rounds[-1]
        print(f"bench_sweep: round {k + 1}: {args.runs} runs of {args.stop_time:g} s on {n} worker{'s' if n > 1 else ''} ...",
              flush=True)
        summary, rows, client_cpu = run_on(study, n, tmp / f"r{k}w{n}", loop=args.loop, batch=args.batch)
        loops |= {r["loop"] for r in rows}
        rows = rows[1:]  # not the first run: it extracts and instantiates the FMU (in a worker)
        walls = [r["wall_time"] for r in rows]
        results[n] = {
            "elapsed": summary.wall,
            "rate": args.runs / summary.wall,
            "wall_median": statistics.median(walls),
            "wall_mean": statistics.fmean(walls),
            "cpu_share": sum(r["cpu_time"] for r in rows) / sum(walls),
            "cpu_mean": statistics.fmean(r["cpu_time"] for r in rows),
            "workers": len({r["worker"] for r in rows}),
            "client_cpu": client_cpu / args.runs,
            "batches": summary.batches(),
        }
        r = results[n]
        print(f"  {r['rate']:.2f} runs/s; run in the worker {r['wall_median'] * 1e3:.1f} ms (median), "
              f"CPU/wall {r['cpu_share'] * 100:.0f} %, CPU time per run {r['cpu_mean'] * 1e3:.1f} ms; "
              f"client process (client, scheduler, nannies) {r['client_cpu'] * 1e3:.2f} ms CPU per run; "
              f"batches {r['batches']}", flush=True)
    # The cores' speed drifts on a shared machine from one phase to the next: the rounds alternate
    # 1 and 2 workers, and the round of the median ratio is the one reported.
    ratios = [r[2]["rate"] / r[1]["rate"] for r in rounds]
    results = rounds[sorted(range(len(rounds)), key=lambda i: ratios[i])[len(rounds) // 2]]
    speedup = results[2]["rate"] / results[1]["rate"]
    print(f"  2 workers / 1 worker: {speedup:.2f}x (the median of the rounds' {', '.join(f'{x:.2f}' for x in ratios)})",
          flush=True)

    # (b) overhead: study runs against bare steps, paired on one worker
    print(f"bench_sweep: overhead, {len(study.variants[::2])} variants as study runs and as bare steps on 1 worker ...",
          flush=True)
    client, cluster = runner.connect(None, 1)
    try:
        client.wait_for_workers(1, timeout=120)
        job = runner.make_job(study, args.loop)
        bare = dataclasses.replace(job, bare=True)
        pyjob = dataclasses.replace(job, loop="python")
        jf, bf, pf = client.scatter([job, bare, pyjob], broadcast=True, hash=False)
        client.submit(worker.run_paired, jf, bf, study.variants[0].settings, False, pure=False).result()  # warm-up
        triples = [client.submit(worker.run_paired, jf, bf, v.settings, i % 2 == 1, pf, pure=False).result()
                   for i, v in enumerate(study.variants[::2])]
        pairs = [(f, b) for f, b, _ in triples]
    finally:
        client.close()
        cluster.close()
    bad = [f["message"] or b["message"] or p["message"] for f, b, p in triples
           if f["status"] != "ok" or b["status"] != "ok" or p["status"] != "ok"]
    if bad:
        raise SystemExit(f"bench_sweep: {len(bad)} paired runs failed, e.g. {bad[0]}")
    loops |= {f["loop"] for f, _ in pairs} | {b["loop"] for _, b in pairs}
    if len(loops) != 1:
        raise SystemExit(f"bench_sweep: the runs did not all step in the same loop: {sorted(loops)}")
    (loop,) = loops
    print(f"  stepping loop: {loop} (the study runs and the bare steps)", flush=True)
    full_cpu = sum(f["cpu_time"] for f, _ in pairs)
    full_loop_cpu = sum(f["loop_cpu"] for f, _ in pairs)
    bare_cpu = sum(b["loop_cpu"] for _, b in pairs)
    full_wall = sum(f["wall_time"] for f, _ in pairs)
    bare_wall = sum(b["loop_time"] for _, b in pairs)
    med = statistics.median
    ov = {
        "cpu": med(1 - b["loop_cpu"] / f["cpu_time"] for f, b in pairs),
        "fixed": med((f["cpu_time"] - f["loop_cpu"]) / f["cpu_time"] for f, _ in pairs),
        "reads": med((f["loop_cpu"] - b["loop_cpu"]) / f["cpu_time"] for f, b in pairs),
        "cpu_sums": 1 - bare_cpu / full_cpu,
        "wall": med(1 - b["loop_time"] / f["wall_time"] for f, b in pairs),
        "run_cpu": full_cpu / len(pairs),
        "bare_cpu": bare_cpu / len(pairs),
        "n": len(pairs),
        # the Python loop (the fallback) against the same reference; the same metrics
        "python": med(1 - b["loop_cpu"] / p["cpu_time"] for _, b, p in triples),
        "python_same": all(same_bits(f["metrics"], p["metrics"]) for f, _, p in triples),
    }
    if not ov["python_same"]:
        raise SystemExit("bench_sweep: the Python loop's metrics differ from the study loop's")
    print(f"  outside fmi2DoStep: {ov['cpu'] * 100:.2f} % of the CPU time of a run ({ov['fixed'] * 100:.2f} % before and "
          f"after the loop, {ov['reads'] * 100:.2f} % reading the outputs in it; medians over the pairs; from the sums "
          f"{ov['cpu_sums'] * 100:.2f} %); by wall time {ov['wall'] * 100:.2f} %",
          flush=True)
    if loop != "python":
        print(f"  the Python loop against the same bare steps: {ov['python'] * 100:.2f} % (the same metrics)", flush=True)
    per_run = results[1]["elapsed"] / args.runs
    dask = per_run - results[1]["wall_mean"]
    print(f"  outside the worker's runs on 1 worker (Dask, the client): {dask * 1e3:.2f} ms per run "
          f"({dask / per_run * 100:.1f} % of {per_run * 1e3:.1f} ms)", flush=True)

    # (c) memory after 10 and after MEMORY-RUNS runs on the same two workers
    print(f"bench_sweep: worker memory, {args.memory_runs} runs of {args.memory_stop_time:g} s on 2 workers ...", flush=True)
    client, cluster = runner.connect(None, 2)
    try:
        client.wait_for_workers(2, timeout=120)
        warm = load_study(tmp, args.fmu, 10, args.memory_stop_time, seed=2)
        run_on(warm, 2, tmp / "m10", client=client, loop=args.loop, batch=args.batch)
        rss10 = client.run(worker.memory_rss)
        rest = load_study(tmp, args.fmu, args.memory_runs - 10, args.memory_stop_time, seed=3)
        t0 = time.monotonic()
        run_on(rest, 2, tmp / "m1000", client=client, loop=args.loop, batch=args.batch)
        mem_elapsed = time.monotonic() - t0
        rss_end = client.run(worker.memory_rss)
    finally:
        client.close()
        cluster.close()
    growth = {w: (rss_end[w] - rss10[w]) / 2**20 for w in rss10 if w in rss_end}
    for w in sorted(growth):
        print(f"  {w}: {rss10[w] / 2**20:.1f} MB after 10 runs, {rss_end[w] / 2**20:.1f} MB after {args.memory_runs} "
              f"({growth[w]:+.1f} MB)")
    load_after = " ".join(open("/proc/loadavg").read().split()[:3])

    def met(ok):
        return "**met**" if ok else "**not met**"

    r1, r2 = results[1], results[2]
    cmd = "`.venv/bin/python scripts/bench_sweep.py" + (f" --runs {args.runs}" if args.runs != 200 else "") + (
        f" --rounds {args.rounds}" if args.rounds != 5 else "") + (
        f" --stop-time {args.stop_time:g}" if args.stop_time != 100 else "") + (
        f" --loop {args.loop}" if args.loop != "auto" else "") + (
        f" --batch {args.batch}" if args.batch else "") + ("".join(f" --write {w}" for w in args.write) + "`")
    worst = max(growth.values()) if growth else float("nan")
    lines = [
        SECTION,
        "",
        f"Written by {cmd} ({started:%Y-%m-%d %H:%M} UTC, {os.cpu_count()} cores, Python {platform.python_version()}, "
        f"load average before {load_before}, after {load_after}). {args.runs} variants of vehicle6x6 (a Latin hypercube "
        f"over axle ratio 3.5–5.5 and mass 20–41 t), each the built-in scenario over {args.stop_time:g} s at the default "
        f"20 ms communication step and 4 ms internal step, with the five metrics of `studies/axle_ratio_payload.toml`, "
        f"on a LocalCluster of single-threaded worker processes stepping in the {LOOPS[loop]}, "
        + (f"{args.batch} runs a Dask task (`--batch {args.batch}`)" if args.batch else
           "the runs of a Dask task chosen by `sweep` (automatic: about 0.5 s of worker time a task)")
        + f"; runs/s from the first submission to the last result "
        f"stored. The overhead is everything but `fmi2DoStep`: {ov['n']} of the variants were run on one worker both "
        f"as the study runs them and as the bare steps (reset, parameters, initialization, `fmi2DoStep` alone, in the "
        f"same {loop} loop), back to back on the same instance, and it is the difference of the worker thread's CPU time (which the time "
        f"spent waiting for a core on this shared machine does not inflate; by wall time beside it).",
        "",
        "| target | measured | |",
        "|---|---|---|",
        f"| 2 workers ≥ 1.8× the runs/s of 1 worker | {speedup:.2f}× ({r1['rate']:.2f} → {r2['rate']:.2f} runs/s; "
        f"the workers had {r1['cpu_share'] * 100:.0f} % / {r2['cpu_share'] * 100:.0f} % of a core each; the median of "
        f"{len(ratios)} rounds of 1 then 2 workers: {', '.join(f'{x:.2f}×' for x in ratios)}) | {met(speedup >= 1.8)} |",
        f"| per-run overhead ≤ 5 % of a run (everything but `fmi2DoStep`) | {ov['cpu'] * 100:.2f} % of "
        f"{ov['run_cpu'] * 1e3:.1f} ms CPU ({ov['fixed'] * 100:.2f} % reset, parameters, initialization, final values "
        f"and metrics; {ov['reads'] * 100:.2f} % reading the outputs at every point; medians over the pairs, from the "
        f"sums of CPU times {ov['cpu_sums'] * 100:.2f} %); by wall time {ov['wall'] * 100:.2f} %"
        + (f"; the Python loop (the fallback without a C compiler) against the same bare steps "
           f"{ov['python'] * 100:.2f} %, with the same metrics" if loop != "python" else "")
        + f" | {met(ov['cpu'] <= 0.05)} |",
        f"| worker memory after {args.memory_runs} runs within 50 MB of after 10 | {worst:+.1f} MB at most | {met(worst <= 50)} |",
        "",
        "| workers | runs/s | run in the worker, median [ms] | CPU time per run, mean [ms] | worker CPU time / wall time | "
        "workers used | client process CPU per run [ms] | Dask tasks |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for n in (1, 2):
        r = results[n]
        lines.append(f"| {n} | {r['rate']:.2f} | {r['wall_median'] * 1e3:.1f} | {r['cpu_mean'] * 1e3:.1f} | "
                     f"{r['cpu_share'] * 100:.0f} % | {r['workers']} | {r['client_cpu'] * 1e3:.2f} | {r['batches']} |")
    lines += [
        "",
        f"Beyond the runs in the worker, Dask's scheduling, the result's transfer and the client storing it cost "
        f"{dask * 1e3:.2f} ms per run on one worker ({dask / per_run * 100:.1f} % of the {per_run * 1e3:.1f} ms a run "
        f"took from submission to storage: the elapsed time per run less the mean run in the worker, both from the "
        f"throughput run); the client process (the client storing the results, and the LocalCluster's scheduler and "
        f"nannies, which run in it) took {r1['client_cpu'] * 1e3:.2f} ms of CPU per run on one worker, "
        f"{r2['client_cpu'] * 1e3:.2f} ms on two, time a 2-core machine takes from the workers. "
        f"The per-run figures leave out each worker's first run "
        f"(extracting and instantiating the FMU). A worker CPU time below its wall time is time the worker waited "
        f"for a core: with other builds on the machine, two workers do not get two cores; the CPU time a run "
        f"costs tells whether the work itself scales ({r1['cpu_mean'] * 1e3:.1f} ms per run on one worker, "
        f"{r2['cpu_mean'] * 1e3:.1f} ms on each of two). Worker memory (resident set, "
        f"2 workers, short runs of {args.memory_stop_time:g} s, {args.memory_runs} runs in {mem_elapsed:.0f} s): "
        + "; ".join(f"{rss10[w] / 2**20:.0f} MB after 10 runs, {rss_end[w] / 2**20:.0f} MB after {args.memory_runs} "
                    f"({growth[w]:+.1f} MB)" for w in sorted(growth)) + ".",
        "",
    ]
    report("\n".join(lines), SECTION, args.write, "bench_sweep")
    return 0


if __name__ == "__main__":
    sys.exit(main())
