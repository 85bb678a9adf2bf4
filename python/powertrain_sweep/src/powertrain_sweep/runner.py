"""Runs a study's variants on Dask and stores each as it finishes.

A `distributed.LocalCluster` of N single-threaded worker processes by default, or any running
scheduler by address (`dask scheduler` / `dask worker` by hand, dask-jobqueue, Kubernetes...):
the workers need this package and fmpy installed, nothing else (the FMU travels with the job).
The job (FMU bytes and the run plan) goes to the scheduler once, as a task whose result each
worker fetches once (not scattered: a scattered value is lost for good with the workers that
held it, a task's result is computed again); each variant is one task,
and at most a window of tasks is in flight at once (4 per worker thread), so that a study of a
million variants does not flood the scheduler and an interrupted study loses only those. A
worker that dies has its task run again elsewhere by the scheduler (Dask's allowed failures,
3 by default; after that the run is stored with status "lost").
"""

from __future__ import annotations

import dataclasses
import hashlib
import logging
import os
import sys
import time
import uuid
import warnings

from . import metrics as metrics_mod
from .store import Store
from .study import Study
from .worker import Job, job_of, run_variant

STATUSES = ("ok", "refused", "failed", "error", "lost")


@dataclasses.dataclass
class Summary:
    total: int  # variants in the study
    skipped: int  # already stored (--resume)
    counts: dict  # status -> runs of this invocation
    wall: float
    failures: list  # (index, values, status, message) of the runs that did not succeed
    interrupted: bool = False
    dashboard: str | None = None
    workers: int = 0

    @property
    def failed(self) -> int:
        return sum(n for s, n in self.counts.items() if s != "ok")


def make_job(study: Study, loop: str = "auto") -> Job:
    fmu = study.fmu_path.read_bytes()
    every, initial, final = metrics_mod.needs(study.metrics)
    variables = study.model.variables
    names = set(study.fixed) | {t for v in study.varied for t in v.variables}
    names |= set(every) | set(initial) | set(final) | set(study.ts_outputs)
    types = {n: (variables[n].vr, variables[n].type) for n in names}
    discrete = {n for n in names if variables[n].type in ("Integer", "Boolean") or variables[n].variability == "discrete"}
    return Job(
        fmu=fmu,
        sha=hashlib.sha256(fmu).hexdigest(),
        guid=study.model.guid,
        model_identifier=study.model.model_identifier,
        start_time=study.start_time,
        stop_time=study.stop_time,
        step=study.step,
        n_steps=study.n_steps,
        types=types,
        every=every,
        initial=initial,
        final=final,
        ts_outputs=list(study.ts_outputs),
        ts_every=study.ts_every,
        metrics=list(study.metrics),
        discrete=discrete,
        loop=loop,
    )


def _row(study: Study, variant, result: dict) -> dict:
    row = {"run_id": variant.run_id, "index": variant.index}
    row.update(variant.values)
    row.update(study.fixed)
    for m in study.metrics:
        row[m.name] = result.get("metrics", {}).get(m.name, float("nan"))
    row["status"] = result["status"]
    row["message"] = result.get("message")
    row["wall_time"] = result.get("wall_time")
    row["loop_time"] = result.get("loop_time")
    row["cpu_time"] = result.get("cpu_time")
    row["loop"] = result.get("loop")
    row["worker"] = result.get("worker")
    row["finished"] = time.time()
    return row


def connect(scheduler: str | None, workers: int | None):
    """(client, cluster or None): a LocalCluster of `workers` processes, or the scheduler."""
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler, timeout="30s"), None
    n = workers or len(os.sched_getaffinity(0))
    cluster = LocalCluster(
        n_workers=n,
        threads_per_worker=1,
        processes=True,
        dashboard_address=":0",  # any free port: the machine may be shared
        silence_logs=logging.ERROR,
    )
    return Client(cluster), cluster


def dashboard_link(client) -> str | None:
    try:
        info = client.scheduler_info()
        if "dashboard" not in info.get("services", {}):
            return None
        return client.dashboard_link
    except Exception:
        return None


def run(study: Study, store: Store, client, progress: bool = True, log=print, loop: str = "auto") -> Summary:
    """Runs the variants not yet in `store` on `client`'s cluster; `loop`: the workers'
    stepping loop (worker.Job.loop)."""
    from distributed import as_completed

    done = store.done()
    todo = [v for v in study.variants if v.run_id not in done]
    skipped = len(study.variants) - len(todo)
    counts = {s: 0 for s in STATUSES}
    failures = []
    t0 = time.monotonic()
    summary = Summary(total=len(study.variants), skipped=skipped, counts=counts, wall=0.0, failures=failures)
    summary.dashboard = dashboard_link(client)
    if summary.dashboard:
        log(f"sweep: Dask dashboard at {summary.dashboard}")
    if not todo:
        summary.wall = time.monotonic() - t0
        return summary
    client.wait_for_workers(1, timeout=120)
    nthreads = sum(client.nthreads().values())
    summary.workers = len(client.nthreads())
    notes = set()
    token = uuid.uuid4().hex[:8]
    # a task, not scattered data: the scheduler computes it again if the workers holding it die
    with warnings.catch_warnings():  # an FMU of more than 10 MB: sent once, as it should be
        warnings.filterwarnings("ignore", message="Sending large graph")
        job_future = client.submit(job_of, make_job(study, loop), key=f"sweep-job-{token}", pure=False)
    pending = iter(todo)
    inflight = {}
    window = max(8, 4 * nthreads)

    def submit(variant):
        fut = client.submit(run_variant, job_future, variant.run_id, variant.settings,
                            key=f"sweep-{token}-{variant.index}-{variant.run_id}", pure=False, retries=1)
        inflight[fut.key] = (fut, variant)
        return fut

    first = [submit(v) for _, v in zip(range(window), pending)]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(todo), unit="run", desc=study.name, file=sys.stderr, dynamic_ncols=True,
                   mininterval=0.5, smoothing=0.1)
    ac = as_completed(first, with_results=True, raise_errors=False)
    try:
        for fut, result in ac:
            _, variant = inflight.pop(fut.key)
            if fut.status == "error" and isinstance(result, tuple) and len(result) == 3:
                result = result[1]  # as_completed gives an error as (type, exception, traceback)
            if isinstance(result, BaseException) or not isinstance(result, dict):
                from distributed import KilledWorker

                status = "lost" if isinstance(result, KilledWorker) else "error"
                result = {"status": status, "message": f"{type(result).__name__}: {result}", "metrics": {}}
            row = _row(study, variant, result)
            note = result.get("loop_note")
            if note and note not in notes:  # a worker without the native loop: said once
                notes.add(note)
                msg = f"sweep: warning: {row['worker']}: {note}"
                if bar is not None:
                    bar.write(msg, file=sys.stderr)
                else:
                    print(msg, file=sys.stderr)
            store.add(row, result.get("timeseries"))
            counts[row["status"]] = counts.get(row["status"], 0) + 1
            if row["status"] != "ok":
                failures.append((variant.index, variant.values, row["status"], row["message"]))
            fut.release()
            nxt = next(pending, None)
            if nxt is not None:
                ac.add(submit(nxt))
            if bar is not None:
                bar.update(1)
                bad = summary.failed
                bar.set_postfix_str(f"ok {counts['ok']}, failed {bad}", refresh=False)
    except KeyboardInterrupt:
        summary.interrupted = True
        try:
            client.cancel([f for f, _ in inflight.values()])
        except Exception:
            pass
    finally:
        if bar is not None:
            bar.close()
        store.close()
        try:
            client.cancel(job_future)
        except Exception:
            pass
    summary.wall = time.monotonic() - t0
    return summary
