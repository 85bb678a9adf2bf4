"""What a Dask worker runs: one FMU instance per worker thread, reused for every run (a task is
a batch of runs, `run_batch`, made one after the other).

The first run of a job in a worker thread writes the FMU (its bytes travel with the job, so
workers need no shared file system) into a temporary folder, extracts it, reads nothing else and
instantiates it once (fmpy's `FMU2Slave` with a logger callback that keeps the FMU's messages).
Every run then is `fmi2Reset`, the parameters set (one `fmi2Set*` call per type), setup and
initialization, the `fmi2DoStep` loop at the communication step with the outputs the metrics
need read at every point into a preallocated array (and the time-series outputs every
`ts_every` points), the final values, and the metrics. The loop is native by default:
steploop.c (built on first use, see native.py) called once a run through cffi in ABI mode with
the library's own `fmi2DoStep`/`fmi2Get*` as function pointers, so that the interpreter costs
nothing per step. Where it cannot be built (no C compiler), or with `Job.loop = "python"`, the
same calls in the same order are made from a Python loop through cffi (a call costs a third of
a ctypes call); both give the same bits, and the run's `loop` says which ran. The rest goes
through fmpy. `loop_time` is the time of the loop (the steps and the outputs read in it),
`wall_time` the whole run in the worker (with the reset, the parameters, the initialization,
the final values and the metrics) and `cpu_time` the CPU time of the worker thread in it. The
steps are not timed one by one: scripts/bench_sweep.py measures the time outside `fmi2DoStep`
against runs of the bare steps (`Job.bare`, in the same kind of loop).

A variant the FMU refuses (an `fmi2Set*` or the initialization returns an error: a parameter out
of its range, an inconsistent description) is returned with status "refused", a step that fails
with "failed", each with the FMU's logged messages; an instance that returned fmi2Fatal or that
cannot be reset is freed and made anew for the next run.
"""

from __future__ import annotations

import atexit
import dataclasses
import os
import pathlib
import shutil
import tempfile
import threading
import time
import traceback
from ctypes import byref

import cffi

import numpy as np

from . import metrics as metrics_mod
from . import native

STATUS_LABELS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


@dataclasses.dataclass
class Job:
    """Everything a worker needs for the runs of one study (scattered to the workers once)."""

    fmu: bytes
    sha: str
    guid: str
    model_identifier: str
    start_time: float
    stop_time: float
    step: float
    n_steps: int
    types: dict  # variable -> (vr, type) of everything a run sets or reads
    every: list  # outputs read at every communication point
    initial: list  # outputs read at the start only
    final: list  # outputs read at the end
    ts_outputs: list
    ts_every: int
    metrics: list
    discrete: set
    bare: bool = False  # the benchmark's reference runs: the steps only (no outputs, no metrics)
    loop: str = "auto"  # "native" (steploop.c), "python", or "auto": native where it can be built


_local = threading.local()
_dirs: list[str] = []


def _cleanup() -> None:
    for d in _dirs:
        shutil.rmtree(d, ignore_errors=True)


atexit.register(_cleanup)

_ffi = cffi.FFI()
_ffi.cdef("""
    int fmi2DoStep(void *c, double t, double h, int noSetFMUStatePriorToCurrentPoint);
    int fmi2GetReal(void *c, const unsigned int *vr, size_t n, double *value);
    int fmi2GetInteger(void *c, const unsigned int *vr, size_t n, int *value);
    int fmi2GetBoolean(void *c, const unsigned int *vr, size_t n, int *value);
""")
_ffi.cdef(native.CDEF)


class _Reader:
    """One fmi2Get* call for a set of outputs of one type into the rows of a numpy array that
    is kept from run to run, with a pointer to each row made once."""

    def __init__(self, fn, names, vrs, dtype):
        self.fn = fn
        self.names = names
        self.vra = _ffi.new("unsigned int[]", vrs)
        self.n = len(vrs)
        self.nv = len(vrs)
        self.dtype = dtype
        self.ctype = "double *" if dtype == np.float64 else "int *"
        self.buf = None
        self.rows = []

    def ptr(self, array: np.ndarray, row: int = 0):
        """A pointer to `row` of a C-contiguous (rows, n) array of this reader's type."""
        return _ffi.cast(self.ctype, array.ctypes.data) + row * self.n

    def buffer(self, rows: int) -> np.ndarray:
        """The (rows, n) array, kept from run to run."""
        if self.buf is None or self.buf.shape[0] != rows:
            self.buf = np.empty((rows, self.n), dtype=self.dtype)
            self.rows = []
        return self.buf

    def row_pointers(self) -> list:
        """A pointer to each row of the buffer (for the Python loop), made once."""
        if not self.rows:
            base = self.ptr(self.buf)
            self.rows = [base + k * self.n for k in range(self.buf.shape[0])]
        return self.rows


class Instance:
    """An FMU extracted and instantiated once in this worker thread."""

    def __init__(self, job: Job):
        from fmpy import extract
        from fmpy.fmi2 import (
            FMU2Slave,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )
        from fmpy import calloc, free
        from fmpy.logging import addLoggerProxy

        self.sha = job.sha
        self.dir = tempfile.mkdtemp(prefix=f"sweep-{job.sha[:12]}-")
        _dirs.append(self.dir)
        archive = pathlib.Path(self.dir, "model.fmu")
        archive.write_bytes(job.fmu)
        self.unzipdir = extract(str(archive), unzipdir=os.path.join(self.dir, "unzipped"))
        archive.unlink()
        self.messages: list[tuple[int, str, str]] = []

        def logger(env, instance, status, category, message):
            try:
                self.messages.append((status, category.decode("utf-8", "replace"), message.decode("utf-8", "replace")))
            except Exception:  # a logger must never raise into the FMU
                pass

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(cb))
        self._logger = logger
        self.callbacks = cb
        self._slave_class = FMU2Slave
        self.job_guid = job.guid
        self.model_identifier = job.model_identifier
        self.slave = None
        self._instantiate()
        self.runs = 0

    def _instantiate(self) -> None:
        s = self._slave_class(guid=self.job_guid, unzipDirectory=self.unzipdir,
                              modelIdentifier=self.model_identifier, instanceName="sweep")
        s.instantiate(callbacks=self.callbacks)
        self.slave = s
        self.fresh = True
        # the library fmpy loaded, opened once more (the same handle) for the calls of the loop
        from fmpy import platform, sharedLibraryExtension

        self.lib = _ffi.dlopen(os.path.join(self.unzipdir, "binaries", platform, self.model_identifier + sharedLibraryExtension))
        self.do_step = self.lib.fmi2DoStep
        self.get_real = self.lib.fmi2GetReal
        self.get_integer = self.lib.fmi2GetInteger
        self.get_boolean = self.lib.fmi2GetBoolean
        self._readers = {}

    def free(self) -> None:
        if self.slave is not None:
            try:
                self.slave.freeInstance()
            except Exception:
                pass
            self.slave = None
            _ffi.dlclose(self.lib)

    def readers(self, job: Job, names: list, key: str) -> list[_Reader]:
        key = (key, tuple(names))
        cached = self._readers.get(key)
        if cached is not None:
            return cached
        groups = {}
        for n in names:
            vr, typ = job.types[n]
            groups.setdefault(typ, []).append((n, vr))
        out = []
        for typ, items in groups.items():
            fn = {"Real": self.get_real, "Integer": self.get_integer, "Boolean": self.get_boolean}[typ]
            dtype = np.float64 if typ == "Real" else np.int32
            out.append(_Reader(fn, [n for n, _ in items], [vr for _, vr in items], dtype))
        self._readers[key] = out
        return out

    def logged(self, at_least: int = 2) -> str:
        """The FMU's messages of status Discard or worse since the run started."""
        msgs = [m for s, _, m in self.messages if s >= at_least]
        if not msgs:
            msgs = [m for _, _, m in self.messages]
        return "; ".join(msgs)

    def _set(self, job: Job, settings) -> None:
        s = self.slave
        groups: dict[str, tuple[list, list]] = {}
        for name, value in settings:
            vr, typ = job.types[name]
            vrs, vals = groups.setdefault(typ, ([], []))
            vrs.append(vr)
            vals.append(value)
        for typ, (vrs, vals) in groups.items():
            if typ == "Real":
                s.setReal(vrs, vals)
            elif typ == "Integer":
                s.setInteger(vrs, vals)
            elif typ == "Boolean":
                s.setBoolean(vrs, vals)
            else:
                s.setString(vrs, vals)

    def run(self, job: Job, settings) -> dict:
        from fmpy.fmi1 import FMICallException

        t_begin = time.perf_counter()
        cpu_begin = time.thread_time()
        result = {"status": "ok", "message": None, "metrics": {}, "loop_time": 0.0, "timeseries": None,
                  "cpu_begin": cpu_begin}
        if self.slave is None:
            self._instantiate()
        if not self.fresh:
            try:
                self.slave.reset()
            except FMICallException:
                self.free()
                self._instantiate()
        self.fresh = False
        self.messages.clear()
        self.runs += 1
        s = self.slave
        # -- parameters and initialization ----------------------------------------------------
        try:
            self._set(job, settings)
            s.setupExperiment(startTime=job.start_time, stopTime=job.stop_time)
            s.enterInitializationMode()
            s.exitInitializationMode()
        except FMICallException as e:
            logged = self.logged()
            message = logged if logged.startswith(e.function) else f"{e.function}: {logged or e}"
            return self._fail(result, "refused", message, e.status, t_begin)
        comp = _ffi.cast("void *", s.component)
        n, h = job.n_steps, job.step
        times = _times(job)
        every = self.readers(job, job.every, "every")
        bufs = [r.buffer(n + 1) for r in every]
        for r, b in zip(every, bufs):
            r.fn(comp, r.vra, r.nv, r.ptr(b))
        initial = self._read_now(job, job.initial, "initial", comp)
        ts_readers = self.readers(job, job.ts_outputs, "ts") if job.ts_every else []
        m = job.ts_every
        ts_n = n // m + 1 if m else 0
        ts_bufs = [np.empty((ts_n, r.n), dtype=r.dtype) for r in ts_readers]
        for r, b in zip(ts_readers, ts_bufs):
            r.fn(comp, r.vra, r.nv, r.ptr(b))
        # -- the steps ------------------------------------------------------------------------
        lib, why = native.load(_ffi) if job.loop != "python" else (None, "loop = python asked")
        if lib is None and job.loop == "native":
            return self._fail(result, "error", f"the native loop was asked for: {why}", None, t_begin)
        result["loop"] = "python" if lib is None else "native"
        if lib is None and job.loop == "auto":
            result["loop_note"] = f"the Python loop ran: {why}"
        pc = time.perf_counter
        loop_begin, loop_cpu = pc(), time.thread_time()
        if lib is not None:
            failed_at = self._native_loop(lib, job, every, bufs, ts_readers, ts_bufs, comp)
        else:
            failed_at = self._python_loop(job, times, every, bufs, ts_readers, ts_bufs, comp)
        result["loop_time"] = pc() - loop_begin
        result["loop_cpu"] = time.thread_time() - loop_cpu
        if failed_at is not None:
            j, st, what = failed_at
            label = STATUS_LABELS[st] if st < 6 else st
            if what is None:
                msg = f"fmi2DoStep at t = {times[j]:.10g} s (step {h:g} s) returned {label}"
            else:
                fn = "fmi2GetReal" if what.dtype == np.float64 else "fmi2GetInteger/Boolean"
                msg = (f"{fn} of {', '.join(what.names)} after the step at t = {times[j]:.10g} s "
                       f"(step {h:g} s) returned {label}")
            logged = self.logged()
            return self._fail(result, "failed", f"{msg}: {logged}" if logged else msg, st, t_begin)
        if job.bare:
            result["wall_time"] = pc() - t_begin
            result["cpu_time"] = time.thread_time() - result.pop("cpu_begin")
            return result
        finals = self._read_now(job, job.final, "final", comp)
        if finals is None or initial is None:
            return self._fail(result, "failed", f"fmi2Get* of the outputs failed: {self.logged()}", 3, t_begin)
        # -- metrics --------------------------------------------------------------------------
        t = _points(job)
        series = {}
        for r, b in zip(every, bufs):
            for c, name in enumerate(r.names):
                series[name] = b[:, c] if r.dtype == np.float64 else b[:, c].astype(np.float64)
        values = dict(finals)
        values.update({("initial", k): v for k, v in initial.items()})
        result["metrics"] = metrics_mod.evaluate(job.metrics, t, series, values, job.discrete)
        if m:
            ts = {"time": job.start_time + np.arange(ts_n) * (m * h)}
            for r, b in zip(ts_readers, ts_bufs):
                for c, name in enumerate(r.names):
                    ts[name] = b[:, c].copy() if r.dtype == np.float64 else b[:, c].astype(np.int64)
            result["timeseries"] = ts
        result["wall_time"] = time.perf_counter() - t_begin
        result["cpu_time"] = time.thread_time() - result.pop("cpu_begin")
        return result

    def _python_loop(self, job, times, every, bufs, ts_readers, ts_bufs, comp):
        """The steps in Python: None, or (step, status, None if fmi2DoStep else the reader) of
        the first call that returned more than fmi2Warning."""
        do_step = self.do_step
        n, h, m = job.n_steps, job.step, job.ts_every
        if job.bare:  # the benchmark's reference: the same steps, nothing else
            for j, tj in zip(range(n), times):
                st = do_step(comp, tj, h, 1)
                if st > 1:
                    return j, st, None
            return None
        chunk = m if m else n
        calls = [(r, r.fn, r.vra, r.nv, r.row_pointers()) for r in every]
        if len(calls) == 1:
            r0, f0, a0, n0, rows0 = calls[0]
        k = 0
        while k < n:
            end = min(k + chunk, n)
            if not calls:
                for j, tj in zip(range(k, end), times[k:end]):
                    st = do_step(comp, tj, h, 1)
                    if st > 1:
                        return j, st, None
            elif len(calls) == 1:
                for j, tj, row in zip(range(k, end), times[k:end], rows0[k + 1 : end + 1]):
                    st = do_step(comp, tj, h, 1)
                    if st > 1:
                        return j, st, None
                    st = f0(comp, a0, n0, row)
                    if st > 1:
                        return j, st, r0
            else:
                for j, tj in zip(range(k, end), times[k:end]):
                    st = do_step(comp, tj, h, 1)
                    if st > 1:
                        return j, st, None
                    for r, fn, vra, nv, rows in calls:
                        st = fn(comp, vra, nv, rows[j + 1])
                        if st > 1:
                            return j, st, r
            k = end
            if m and k % m == 0:
                for r, b in zip(ts_readers, ts_bufs):
                    st = r.fn(comp, r.vra, r.nv, r.ptr(b, k // m))
                    if st > 1:
                        return k - 1, st, r
        return None

    def _native_loop(self, lib, job, every, bufs, ts_readers, ts_bufs, comp):
        """The steps in steploop.c (one call), the same calls in the same order as
        _python_loop; the same result."""
        n = job.n_steps
        times = _ffi.cast("const double *", _times_array(job).ctypes.data)
        out = _ffi.new("int[2]")
        if job.bare:
            j = lib.sweep_bare_steps(self.do_step, comp, times, job.step, 0, n, out)
            return None if j == n else (j, out[0], None)
        specs = [(r, b, 1) for r, b in zip(every, bufs)]
        if job.ts_every:
            specs += [(r, b, job.ts_every) for r, b in zip(ts_readers, ts_bufs)]
        if len(specs) > native.MAX_READERS:
            raise RuntimeError(f"{len(specs)} groups of outputs to read; the native loop takes {native.MAX_READERS}")
        arr = _ffi.new("struct sweep_reader[]", max(1, len(specs)))
        for a, (r, b, e) in zip(arr, specs):
            if r.dtype == np.float64:
                a.kind, a.get_real = 0, r.fn
            else:
                a.kind, a.get_int = 1, r.fn
            a.vr, a.n, a.base, a.every = r.vra, r.n, _ffi.cast("void *", b.ctypes.data), e
        j = lib.sweep_steps(self.do_step, comp, times, job.step, 0, n, arr, len(specs), out, out + 1)
        if j == n:
            return None
        return j, out[0], None if out[1] == 0 else specs[out[1] - 1][0]

    def _read_now(self, job, names, key, comp):
        out = {}
        for r in self.readers(job, names, key):
            buf = np.empty(r.n, dtype=r.dtype)
            if r.fn(comp, r.vra, r.nv, r.ptr(buf)) > 1:
                return None
            for name, v in zip(r.names, buf):
                out[name] = float(v)
        return out

    def _fail(self, result, status, message, fmi_status, t_begin):
        if fmi_status is not None and fmi_status >= 4:  # fatal: the instance is gone
            self.free()
        result["status"] = status
        result["message"] = message
        result["wall_time"] = time.perf_counter() - t_begin
        result["cpu_time"] = time.thread_time() - result.pop("cpu_begin")
        return result


_times_cache: dict = {}


def _times(job: Job) -> list[float]:
    key = (job.start_time, job.step, job.n_steps)
    t = _times_cache.get(key)
    if t is None:
        t = [job.start_time + j * job.step for j in range(job.n_steps)]
        _times_cache.clear()
        _times_cache[key] = t
    return t


def _points(job: Job) -> np.ndarray:
    """The communication points start + k h, k = 0 .. n, as the metrics get them (read-only,
    made once per experiment)."""
    key = ("points", job.start_time, job.step, job.n_steps)
    a = _times_cache.get(key)
    if a is None:
        a = job.start_time + np.arange(job.n_steps + 1) * job.step
        a.flags.writeable = False
        _times_cache[key] = a
    return a


def _times_array(job: Job) -> np.ndarray:
    """_times(job) as a float64 array (the same values, for the native loop)."""
    key = (job.start_time, job.step, job.n_steps)
    a = _times_cache.get(("array", key))
    if a is None:
        a = np.array(_times(job), dtype=np.float64)
        _times_cache[("array", key)] = a
    return a


def instance(job: Job) -> Instance:
    """This thread's instance of the job's FMU (made on first use)."""
    cache = getattr(_local, "instances", None)
    if cache is None:
        cache = _local.instances = {}
    inst = cache.get(job.sha)
    if inst is None:
        inst = cache[job.sha] = Instance(job)
    return inst


def _worker_name() -> str:
    try:
        from distributed import get_worker

        w = get_worker()
        return str(w.address)
    except Exception:
        return f"pid {os.getpid()}"


def run_variant(job: Job, run_id: str, settings, worker: str | None = None) -> dict:
    """One run of the study's FMU with `settings`, as a result dict (never raises)."""
    _test_crash_hook(run_id)
    try:
        inst = instance(job)
        result = inst.run(job, settings)
    except Exception as e:  # a bug of ours or an FMU that cannot be loaded: stored, not raised
        result = {"status": "error", "message": f"{type(e).__name__}: {e}\n{traceback.format_exc(limit=4)}",
                  "metrics": {}, "wall_time": 0.0, "timeseries": None}
    result["run_id"] = run_id
    result["worker"] = worker or _worker_name()
    return result


def job_of(job: Job) -> Job:
    """The Dask task that holds the job on the workers (runner.run): a task's result, unlike
    scattered data, is computed again where the workers that held it all died."""
    return job


def run_batch(job: Job, items) -> list[dict]:
    """The Dask task: the runs of a batch, `items` = [(run_id, settings), ...], one after the
    other on this thread's instance (as consecutive tasks of one run each would be), as a list of
    result dicts in the same order. A run that fails or refuses is a result like any other; the
    batch goes on with the next run."""
    worker = _worker_name()
    return [run_variant(job, run_id, settings, worker) for run_id, settings in items]


def _test_crash_hook(run_id: str) -> None:
    """For the tests of worker loss: POWERTRAIN_SWEEP_TEST_CRASH = "RUN_ID:MARKER" makes the
    first worker process that gets that run exit (and create MARKER, so that the retry on
    another or restarted worker goes through); "RUN_ID:MARKER:N" the first N (a line of MARKER
    each). The process exits 0.3 s into the run, as a crash in the FMU would, not at once: what
    it finished before has reached the scheduler then."""
    spec = os.environ.get("POWERTRAIN_SWEEP_TEST_CRASH")
    if not spec:
        return
    rid, _, rest = spec.partition(":")
    marker, _, times = rest.partition(":")
    if rid != run_id or not marker:
        return
    crashed = pathlib.Path(marker).read_text().count("\n") if os.path.exists(marker) else 0
    if crashed < (int(times) if times else 1):
        with open(marker, "a") as f:
            f.write(f"{os.getpid()}\n")
        time.sleep(0.3)
        os._exit(17)


def memory_rss() -> int:
    """Resident memory of this worker process in bytes (for the benchmark)."""
    import psutil

    return psutil.Process().memory_info().rss


def run_paired(job: Job, bare: Job, settings, bare_first: bool, python: Job | None = None) -> tuple:
    """For the benchmark: one variant run as a study runs it and as bare steps, back to back on
    the same instance (in the order given), as (full result, bare result); with `python` (the
    job with the Python loop) also run that way after the two, as a third result."""
    inst = instance(job)
    first, last = (bare, job) if bare_first else (job, bare)
    a = inst.run(first, settings)
    z = inst.run(last, settings)
    p = inst.run(python, settings) if python is not None else None
    f, b = (z, a) if bare_first else (a, z)
    for r in (f, p):
        if r is not None:
            r.pop("timeseries", None)
    return (f, b) if python is None else (f, b, p)
