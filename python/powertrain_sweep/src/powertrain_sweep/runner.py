"""Runs a study's variants on Dask and stores them as they finish.

A `distributed.LocalCluster` of N single-threaded worker processes by default, or any running
scheduler by address (`dask scheduler` / `dask worker` by hand, dask-jobqueue, Kubernetes...):
the workers need this package and fmpy installed, nothing else (the FMU travels with the job).
The job (FMU bytes and the run plan) goes to the scheduler once, as a task whose result each
worker fetches once (not scattered: a scattered value is lost for good with the workers that
held it, a task's result is computed again). A task runs a batch of variants one after the
other on its worker's instance (worker.run_batch) and returns their results, which are stored
as the task finishes; at most a window of tasks is in flight at once (2 per worker thread, at
least 4: one running and one waiting on each worker), so that a study of a million variants
does not flood the scheduler and an interrupted study loses only those.

The batch: every task costs the scheduler and the client CPU time of their own (the task's
messages, the result's transfer, its bookkeeping): about 5 ms of the client process's CPU a task
on the 2-core machine of the benchmark, where a LocalCluster's scheduler runs in the client's
process and where that time is taken from the workers. `--batch N` (run(batch=N)) puts N runs in
a task (the last one fewer). Without it the size is automatic (auto_batch): one run a task for
the first window, then as many runs as take BATCH_SECONDS = 0.5 s of worker time by the median
CPU time of the last 64 runs in their worker thread (not their wall time, which a loaded machine
stretches: the size does not change with the load), at most BATCH_MAX = 100; so the per-task
cost is 1 % or less of the work of a task (for runs of 5 ms or more) while a crash of the client
loses at most a window of such tasks (about a second of every worker's work; a worker's crash,
the work of its task, which Dask runs again). Near the end a batch is at most 1/(TAIL x worker
threads) of the runs left, so that the last tasks are short and no worker idles while another
finishes a long batch. A batch changes nothing in the results: its runs are made as consecutive
tasks of one run each would be made on that worker (reset, parameters, initialization on the
same instance), and a run that is refused or fails is stored with its status and message while
the batch goes on with the next. The runs skipped by --resume are taken out before the batches
are formed, and the progress bar counts runs.

A worker that dies has its task run again elsewhere by the scheduler (the task's `retries`
for an exception, Dask's allowed failures, 3 by default, for a worker that dies). A batch
whose workers died that often is run again one run a task, so that a run that kills its worker
is stored with status "lost" alone, not with the others of its batch (Dask counts a worker's
death to every task it had, running or waiting, so a run that waited on such a worker often
enough, alone in its task, is lost too, as it could be before batches).

In a LocalCluster Dask's periodic checks are made less often (LOCAL_CONFIG), for the CPU time
of the client's process too.
"""

from __future__ import annotations

import collections
import dataclasses
import hashlib
import logging
import math
import os
import statistics
import sys
import time
import uuid
import warnings

from . import metrics as metrics_mod
from .store import Store
from .study import Study
from .worker import Job, job_of, run_batch

STATUSES = ("ok", "refused", "failed", "error", "lost")
BATCH_SECONDS = 0.5  # the worker time a task aims at (the automatic batch size)
BATCH_MAX = 100  # runs of a task at most (the automatic batch size)
TAIL = 4  # an automatic batch is at most 1/(TAIL x worker threads) of the runs left to form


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
    batch: int | None = None  # the runs of a task asked for (--batch), None: automatic
    tasks: int = 0  # Dask tasks submitted
    sizes: dict = dataclasses.field(default_factory=dict)  # runs of a task -> tasks

    def batches(self) -> str:
        """The tasks as the output says them: "--batch 3: 3 tasks: 2 of 3 runs, 1 of 2" or
        "automatic: 44 tasks: 36 of 5 runs, 4 of 4, ..." (the largest first)."""
        how = f"--batch {self.batch}" if self.batch else "automatic"
        if not self.sizes:
            return f"{how}: no tasks"
        sizes = sorted(self.sizes.items(), reverse=True)
        said = [f"{n} of {k} run{'s' if k > 1 else ''}" if i == 0 else f"{n} of {k}" for i, (k, n) in enumerate(sizes)]
        if len(said) > 6:
            said = said[:5] + [f"{sum(n for _, n in sizes[5:])} of {sizes[-1][0]}-{sizes[5][0]}"]
        return f"{how}: {self.tasks} task{'s' if self.tasks != 1 else ''}: " + ", ".join(said)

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


# Dask's periodic work, made less in a LocalCluster (where Dask's defaults are kept, not where
# they were configured otherwise): the event loop's health check of the scheduler and each nanny
# (20 ms) and each nanny's look at its worker's memory (100 ms) took 2-3 % of a core of the
# client process, in which they run, when idle; each worker's statistical profiler (a stack
# sample every 10 ms, for the dashboard's profile page, which shows only the native stepping
# loop's call here) took 2.6 % of a core beside a busy task, and the system monitor (500 ms)
# another 0.3 %. A 2-core machine takes all that from the workers.
LOCAL_CONFIG = {  # key: (Dask's default, ours)
    "distributed.admin.tick.interval": ("20ms", "200ms"),
    "distributed.worker.memory.monitor-interval": ("100ms", "500ms"),
    "distributed.worker.profile.enabled": (True, False),
    "distributed.admin.system-monitor.interval": ("500ms", "2s"),
}


def connect(scheduler: str | None, workers: int | None):
    """(client, cluster or None): a LocalCluster of `workers` processes, or the scheduler."""
    import dask
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler, timeout="30s"), None
    n = workers or len(os.sched_getaffinity(0))
    ours = {k: v for k, (default, v) in LOCAL_CONFIG.items() if dask.config.get(k, default) == default}
    with dask.config.set(ours):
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


def auto_batch(times, threads: int, left: int) -> int:
    """The runs of the next task when no --batch is given: as many as take about BATCH_SECONDS
    of worker time by the median of `times` (the worker thread's CPU time of recent runs; one
    run while there are none), at most BATCH_MAX, and at most 1/(TAIL x threads) of the `left`
    runs to form, so that the last tasks are short and the workers finish together."""
    k = 1
    if times:
        med = statistics.median(times)
        k = BATCH_MAX if med <= 0 else max(1, min(BATCH_MAX, round(BATCH_SECONDS / med)))
    return max(1, min(k, math.ceil(left / (TAIL * threads))))


def run(study: Study, store: Store, client, progress: bool = True, log=print, loop: str = "auto",
        batch: int | None = None) -> Summary:
    """Runs the variants not yet in `store` on `client`'s cluster; `loop`: the workers'
    stepping loop (worker.Job.loop); `batch`: the runs of a task (None: auto_batch)."""
    from distributed import KilledWorker, as_completed

    if batch is not None and batch < 1:
        raise ValueError(f"batch must be >= 1, got {batch}")
    done = store.done()
    todo = [v for v in study.variants if v.run_id not in done]
    skipped = len(study.variants) - len(todo)
    counts = {s: 0 for s in STATUSES}
    failures = []
    t0 = time.monotonic()
    summary = Summary(total=len(study.variants), skipped=skipped, counts=counts, wall=0.0, failures=failures,
                      batch=batch)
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
    pending = collections.deque(todo)
    singles = collections.deque()  # the runs of a batch lost with its workers: again one a task
    inflight = {}
    window = max(4, 2 * nthreads)  # tasks: one running and one waiting per worker thread
    times = collections.deque(maxlen=64)  # CPU time of the last runs in their worker
    seq = 0

    def next_batch():
        if singles:
            return [singles.popleft()]
        if not pending:
            return None
        k = batch or auto_batch(times, nthreads, len(pending))
        return [pending.popleft() for _ in range(min(k, len(pending)))]

    def submit(variants):
        nonlocal seq
        seq += 1
        items = [(v.run_id, v.settings) for v in variants]
        fut = client.submit(run_batch, job_future, items, key=f"sweep-{token}-{seq}-{variants[0].index}x{len(variants)}",
                            pure=False, retries=1)
        inflight[fut.key] = (fut, variants)
        summary.tasks += 1
        summary.sizes[len(variants)] = summary.sizes.get(len(variants), 0) + 1
        return fut

    def fill(add):
        """Submits batches until the window is full, passing each task to `add`."""
        while len(inflight) < window:
            b = next_batch()
            if b is None:
                return
            add(submit(b))

    first = []
    fill(first.append)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(todo), unit="run", desc=study.name, file=sys.stderr, dynamic_ncols=True,
                   mininterval=0.5, smoothing=0.1)
    ac = as_completed(first, with_results=True, raise_errors=False)
    try:
        for fut, results in ac:
            _, variants = inflight.pop(fut.key)
            if fut.status == "error" and isinstance(results, tuple) and len(results) == 3:
                results = results[1]  # as_completed gives an error as (type, exception, traceback)
            fut.release()
            if isinstance(results, KilledWorker) and len(variants) > 1:
                # its workers died running it: each run again in a task of its own, so that only
                # a run that kills its worker is lost, not the others of its batch
                singles.extend(variants)
                results = None
            elif isinstance(results, BaseException) or not isinstance(results, list) or len(results) != len(variants):
                status = "lost" if isinstance(results, KilledWorker) else "error"
                what = f"{type(results).__name__}: {results}" if isinstance(results, BaseException) else \
                    f"the task returned {type(results).__name__}, expected {len(variants)} results"
                results = [{"status": status, "message": what, "metrics": {}} for _ in variants]
            if results is not None:
                rows = []
                for variant, result in zip(variants, results):
                    row = _row(study, variant, result)
                    rows.append((row, result.get("timeseries")))
                    note = result.get("loop_note")
                    if note and note not in notes:  # a worker without the native loop: said once
                        notes.add(note)
                        msg = f"sweep: warning: {row['worker']}: {note}"
                        if bar is not None:
                            bar.write(msg, file=sys.stderr)
                        else:
                            print(msg, file=sys.stderr)
                    counts[row["status"]] = counts.get(row["status"], 0) + 1
                    if row["status"] != "ok":
                        failures.append((variant.index, variant.values, row["status"], row["message"]))
                    if result.get("cpu_time") or result.get("wall_time"):
                        times.append(result.get("cpu_time") or result["wall_time"])
                store.add_many(rows)
                if bar is not None:
                    bar.update(len(rows))
                    bar.set_postfix_str(f"ok {counts['ok']}, failed {summary.failed}", refresh=False)
            fill(ac.add)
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
