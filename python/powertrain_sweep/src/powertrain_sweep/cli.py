"""The `sweep` command.

    sweep run STUDY.toml [--scheduler ADDRESS] [--workers N] [--out DIR] [--resume] [--fmu PATH]
              [--loop auto|native|python] [--batch N]
    sweep plot DIR [--to PLOTDIR] [--metric NAME]...
    sweep info DIR

Exit status of `run`: 0 when every run succeeded, 1 when any run was refused, failed or lost
(with a summary of them), 2 for an error in the study file or the command line (nothing run),
130 when interrupted (what finished is stored; --resume continues).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import sys


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="sweep", description="Parameter studies of FMUs on Dask.")
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run a study", description="Runs the variants of a study file on Dask.")
    r.add_argument("study", help="the study file (TOML)")
    r.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler (tcp://host:8786); default: a LocalCluster")
    r.add_argument("--workers", type=int, metavar="N", help="worker processes of the LocalCluster (default: the CPUs)")
    r.add_argument("--out", metavar="DIR", help="results folder (default: out/sweep/<study name>)")
    r.add_argument("--resume", action="store_true", help="continue a study in DIR: skip the runs stored")
    r.add_argument("--fmu", metavar="PATH", help="run this .fmu (or description .toml) instead of the study's `fmu`")
    r.add_argument("--loop", choices=("auto", "native", "python"), default="auto",
                   help="the workers' stepping loop: native (C, built on first use with the C compiler), python, "
                        "or auto (default): native where it can be built, else python")
    r.add_argument("--batch", type=int, metavar="N",
                   help="runs per Dask task (default: automatic, about 0.5 s of worker time a task; see README)")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    p = sub.add_parser("plot", help="plot a study's metrics", description="Draws each metric against each varied parameter (and a map for two) as PNGs.")
    p.add_argument("dir", help="the results folder of `sweep run`")
    p.add_argument("--to", metavar="PLOTDIR", help="where the PNGs go (default: DIR/plots)")
    p.add_argument("--metric", action="append", metavar="NAME", help="plot this metric only (may be repeated)")
    i = sub.add_parser("info", help="summarise a study's results")
    i.add_argument("dir", help="the results folder of `sweep run`")
    args = parser.parse_args(argv)
    if args.command == "run":
        return cmd_run(args)
    if args.command == "plot":
        return cmd_plot(args)
    return cmd_info(args)


def _err(msg: str) -> None:
    print(msg, file=sys.stderr)


def cmd_run(args) -> int:
    from . import study as study_mod
    from .store import Store, StoreError

    if args.workers is not None and args.workers < 1:
        _err("sweep run: --workers needs N >= 1")
        return 2
    if args.batch is not None and args.batch < 1:
        _err("sweep run: --batch needs N >= 1")
        return 2
    if args.workers is not None and args.scheduler:
        _err("sweep run: --workers is for the LocalCluster; a --scheduler has the workers it has")
        return 2
    path = pathlib.Path(args.study)
    out = pathlib.Path(args.out) if args.out else None
    try:
        # the name is needed for the default folder before the FMU is read
        if out is None:
            import tomllib

            try:
                name = tomllib.loads(path.read_text()).get("name", path.stem)
            except Exception:
                name = path.stem
            out = pathlib.Path("out", "sweep", str(name) if isinstance(name, str) and name else path.stem)
        study = study_mod.load(path, fmu_override=args.fmu, build_dir=out / "fmu")
    except study_mod.StudyError as e:
        _err(str(e))
        _err(f"sweep run: {len(e.errors)} error{'s' if len(e.errors) > 1 else ''} in the study; nothing was run")
        return 2
    for w in study.warnings:
        _err(f"warning: {w}")
    try:
        store = Store(out, study.describe(), resume=args.resume)
    except StoreError as e:
        _err(f"sweep run: {e}")
        return 2
    n = len(study.variants)
    print(f"sweep: {study.name}: {n} runs of {study.model.name} ({study.fmu_path}), "
          f"{study.stop_time - study.start_time:g} s at {study.step:g} s; results in {out}")
    todo = len(study.variants) - len(store.done())
    if args.resume:
        print(f"sweep: {n - todo} runs already stored, {todo} to run")
    from . import runner

    client = cluster = None
    try:
        if todo:
            client, cluster = runner.connect(args.scheduler, args.workers)
            where = args.scheduler or f"LocalCluster of {args.workers or len(os.sched_getaffinity(0))} workers"
            print(f"sweep: on {where}")
        else:
            client = None
        summary = runner.run(study, store, client, progress=not args.no_progress, loop=args.loop,
                             batch=args.batch) if client else None
    except KeyboardInterrupt:
        _err("sweep run: interrupted; the runs finished are stored, continue with --resume")
        return 130
    except OSError as e:
        _err(f"sweep run: cannot reach the scheduler {args.scheduler}: {e}")
        return 2
    finally:
        store.close()
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    if summary is None:
        print("sweep: nothing to run")
        return _final_status(out)
    c = summary.counts
    rate = sum(c.values()) / summary.wall if summary.wall > 0 else 0.0
    print(f"sweep: {sum(c.values())} runs in {summary.wall:.1f} s ({rate:.2f} runs/s on {summary.workers} workers): "
          + ", ".join(f"{k} {v}" for k, v in c.items() if v or k == "ok")
          + (f"; {summary.skipped} skipped (stored)" if summary.skipped else ""))
    print(f"sweep: batches {summary.batches()}")
    print(f"sweep: results in {out / 'results.parquet'}")
    if summary.interrupted:
        _err("sweep run: interrupted; the runs finished are stored, continue with --resume")
        return 130
    if summary.failures:
        _err(f"sweep run: {len(summary.failures)} of {sum(c.values())} runs did not succeed:")
        for index, values, status, message in summary.failures[:20]:
            vals = ", ".join(f"{k} = {v!r}" for k, v in values.items())
            _err(f"  run {index} ({vals}): {status}: {message}")
        if len(summary.failures) > 20:
            _err(f"  ... and {len(summary.failures) - 20} more (sweep info {out})")
        return 1
    return _final_status(out)


def _final_status(out) -> int:
    """0 if every stored run succeeded, else 1 (a resume of a study with failed runs)."""
    from .store import read_rows

    bad = [r for r in read_rows(out) if r.get("status") != "ok"]
    if bad:
        _err(f"sweep run: {len(bad)} stored runs did not succeed (sweep info {out})")
        return 1
    return 0


def cmd_info(args) -> int:
    from .store import StoreError, read_description, read_rows

    out = pathlib.Path(args.dir)
    try:
        desc = read_description(out)
    except StoreError as e:
        _err(f"sweep info: {e}")
        return 2
    rows = read_rows(out)
    print(f"study      {desc['name']} ({desc['study_file']})")
    print(f"FMU        {desc['fmu']} ({desc['signature']['model']}, guid {desc['signature']['guid']})")
    s, e, h = desc["signature"]["experiment"]
    print(f"experiment {s:g} .. {e:g} s, communication step {h:g} s")
    d = desc["design"]
    design = d["method"] + (f", {d['samples']} samples, seed {d['seed']}" if d["method"] == "lhs" else "")
    print(f"design     {design}: {d['runs']} runs; {len(rows)} stored")
    counts = {}
    for r in rows:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    print("status     " + (", ".join(f"{k} {v}" for k, v in sorted(counts.items())) or "none"))
    ok = [r for r in rows if r["status"] == "ok"]
    for v in desc["varied"]:
        xs = sorted({r[v["name"]] for r in rows if r.get(v["name"]) is not None}, key=lambda x: (str(type(x)), x))
        unit = f" [{v['unit']}]" if v.get("unit") else ""
        shown = ", ".join(f"{x:g}" if isinstance(x, float) else str(x) for x in xs[:8]) + (" ..." if len(xs) > 8 else "")
        print(f"vary       {v['name']}{unit} -> {', '.join(v['variables'])}: {len(xs)} values: {shown}")
    if desc.get("fixed"):
        print("fixed      " + ", ".join(f"{k} = {v!r}" for k, v in desc["fixed"].items()))
    print(f"{'metric':24} {'unit':>8} {'min':>12} {'median':>12} {'max':>12} {'NaN':>5}")
    for m in desc["metrics"]:
        xs = [r[m["name"]] for r in ok if r.get(m["name"]) is not None]
        good = sorted(x for x in xs if not math.isnan(x))
        nan = len(xs) - len(good)
        if good:
            med = good[len(good) // 2]
            print(f"{m['name']:24} {m.get('unit') or '':>8} {good[0]:12.5g} {med:12.5g} {good[-1]:12.5g} {nan:5}")
        else:
            print(f"{m['name']:24} {m.get('unit') or '':>8} {'-':>12} {'-':>12} {'-':>12} {nan:5}")
    if ok:
        timed = [r for r in ok if r.get("wall_time") and r.get("loop_time") is not None]
        if timed:
            walls = sorted(r["wall_time"] for r in timed)
            inloop = sum(r["loop_time"] for r in timed) / sum(r["wall_time"] for r in timed)
            cpu = [r for r in timed if r.get("cpu_time") is not None]
            share = sum(r["cpu_time"] for r in cpu) / sum(r["wall_time"] for r in cpu) if cpu else float("nan")
            print(f"runs       wall time per run in the worker: median {walls[len(walls) // 2] * 1e3:.1f} ms, "
                  f"{inloop * 100:.1f} % of it in the stepping loop; CPU time {share * 100:.0f} % of the wall time")
        loops = {}
        for r in ok:
            loops[r.get("loop") or "unknown"] = loops.get(r.get("loop") or "unknown", 0) + 1
        print("loop       " + ", ".join(f"{k} {v}" for k, v in sorted(loops.items()))
              + " (the workers' stepping loop: native C or Python)")
        workers = {}
        for r in ok:
            workers[r.get("worker")] = workers.get(r.get("worker"), 0) + 1
        print("workers    " + ", ".join(f"{w}: {n}" for w, n in sorted(workers.items(), key=lambda x: str(x[0]))))
    bad = [r for r in rows if r["status"] != "ok"]
    for r in bad[:10]:
        vals = ", ".join(f"{v['name']} = {r.get(v['name'])!r}" for v in desc["varied"])
        print(f"{r['status']:10} run {r['index']} ({vals}): {r.get('message')}")
    if len(bad) > 10:
        print(f"           ... and {len(bad) - 10} more")
    return 0


def cmd_plot(args) -> int:
    from . import plot
    from .store import StoreError

    out = pathlib.Path(args.dir)
    try:
        files = plot.plot(out, pathlib.Path(args.to) if args.to else out / "plots", only=args.metric)
    except StoreError as e:
        _err(f"sweep plot: {e}")
        return 2
    for f in files:
        print(f)
    if not files:
        _err("sweep plot: no successful run to plot")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
