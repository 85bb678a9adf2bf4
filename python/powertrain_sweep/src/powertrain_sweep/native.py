"""The native stepping loop: steploop.c, built on first use with the system C compiler.

A run's `fmi2DoStep` loop, with the outputs read at every communication point, costs the
Python interpreter about a microsecond a step in calls alone (a few percent of a vehicle6x6
step), more than the FMU's own `fmi2GetReal`. steploop.c runs that loop in C instead; the worker
calls it once a run through cffi in ABI mode, with the FMU's `fmi2DoStep` and `fmi2Get*` as
function pointers (see worker.py). No Python headers are needed: it is compiled with
`$CC` (default `cc`) `-O2 -shared -fPIC` into a plain shared library in a cache folder,
$POWERTRAIN_SWEEP_CACHE, else $XDG_CACHE_HOME/powertrain_sweep, else ~/.cache/powertrain_sweep
(else a folder in the temporary directory when that cannot be written), named by a hash of the
source, the compiler command and the platform, so that an edited source or another machine
builds its own and a built one is reused by every later process. Workers that start together
build it once: the build holds a lock file (fcntl.flock) and writes the library beside its final
name, then renames it into place. Where no compiler is found or the build fails, `load()` says
why and the worker runs its Python loop (the `loop` column of a run's row says which ran; both
give the same bits).
"""

from __future__ import annotations

import hashlib
import os
import pathlib
import platform
import shlex
import shutil
import subprocess
import sys
import tempfile
import threading

SOURCE = pathlib.Path(__file__).with_name("steploop.c")
FLAGS = ["-O2", "-shared", "-fPIC"]

# the declarations of steploop.c, for cffi (the function pointer types are those worker.py
# declares for the FMU's functions, so that they can be passed as they are)
CDEF = """
    struct sweep_reader {
        int kind;
        int (*get_real)(void *c, const unsigned int *vr, size_t n, double *value);
        int (*get_int)(void *c, const unsigned int *vr, size_t n, int *value);
        const unsigned int *vr;
        size_t n;
        void *base;
        long every;
    };
    long sweep_steps(int (*do_step)(void *c, double t, double h, int no_set_prior), void *c,
                     const double *times, double h, long k0, long k1,
                     const struct sweep_reader *readers, int n_readers, int *status, int *what);
    long sweep_bare_steps(int (*do_step)(void *c, double t, double h, int no_set_prior), void *c,
                          const double *times, double h, long k0, long k1, int *status);
"""
MAX_READERS = 16  # steploop.c's limit (one reader per output type and kind: 6 at most here)

_lock = threading.Lock()
_loaded: dict = {}


def compiler() -> list[str] | None:
    """The C compiler command ($CC, else cc), or None if it is not on the PATH."""
    cmd = shlex.split(os.environ.get("CC", "") or "cc")
    if not cmd or shutil.which(cmd[0]) is None:
        return None
    return cmd


def cache_dirs() -> list[pathlib.Path]:
    if os.environ.get("POWERTRAIN_SWEEP_CACHE"):
        first = pathlib.Path(os.environ["POWERTRAIN_SWEEP_CACHE"])
    else:
        base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        first = pathlib.Path(base, "powertrain_sweep")
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    return [first, pathlib.Path(tempfile.gettempdir(), f"powertrain_sweep-{uid}")]


def library_name(cc: list[str]) -> str:
    """steploop-HASH.so: HASH of the source, the compile command and the platform."""
    h = hashlib.sha256()
    h.update(SOURCE.read_bytes())
    h.update(repr((cc, FLAGS, sys.platform, platform.machine())).encode())
    return f"steploop-{h.hexdigest()[:20]}{'.dll' if sys.platform == 'win32' else '.so'}"


def build(directory: pathlib.Path, cc: list[str]) -> pathlib.Path:
    """The library in `directory`, compiled unless it is there already (under a lock)."""
    directory.mkdir(parents=True, exist_ok=True)
    target = directory / library_name(cc)
    if target.is_file():
        return target
    lock = open(directory / (target.name + ".lock"), "w")
    try:
        try:
            import fcntl

            fcntl.flock(lock, fcntl.LOCK_EX)
        except ImportError:  # no flock (Windows): the rename below still keeps the library whole
            pass
        if target.is_file():  # another process built it while this one waited
            return target
        tmp = directory / f".{target.name}.{os.getpid()}.{threading.get_ident()}.tmp"
        try:
            done = subprocess.run([*cc, *FLAGS, "-o", str(tmp), str(SOURCE)], capture_output=True, text=True,
                                  timeout=120)
            if done.returncode != 0:
                raise RuntimeError(f"{shlex.join([*cc, *FLAGS])} failed: {(done.stderr or done.stdout).strip()[:500]}")
            os.replace(tmp, target)
        finally:
            if tmp.exists():
                tmp.unlink()
        return target
    finally:
        lock.close()


def load(ffi):
    """(library, None) with steploop.c's functions opened with `ffi` (which has CDEF), or
    (None, why not). Built and opened once per process."""
    key = id(ffi)
    with _lock:
        if key in _loaded:
            return _loaded[key]
        _loaded[key] = result = _load(ffi)
        return result


def _load(ffi):
    if os.environ.get("POWERTRAIN_SWEEP_NO_NATIVE"):
        return None, "POWERTRAIN_SWEEP_NO_NATIVE is set"
    cc = compiler()
    if cc is None:
        return None, f"no C compiler ({os.environ.get('CC') or 'cc'}) on the PATH"
    errors = []
    for d in cache_dirs():
        try:
            path = build(d, cc)
        except (OSError, RuntimeError, subprocess.SubprocessError) as e:
            errors.append(f"{d}: {e}")
            continue
        try:
            return ffi.dlopen(str(path)), None
        except OSError as e:  # a damaged file: built anew once
            errors.append(f"{path}: {e}")
            try:
                path.unlink()
                return ffi.dlopen(str(build(d, cc))), None
            except (OSError, RuntimeError, subprocess.SubprocessError) as e2:
                errors.append(f"{d}: {e2}")
    return None, "the native loop could not be built: " + "; ".join(errors)
