"""The `sweep` command (python/powertrain_sweep) on the vehicle6x6 FMU with short horizons.

A Dask scheduler and a worker process with two single-threaded workers are started by hand
(`python -m dask scheduler` / `python -m dask worker`, on localhost) for the module, and most
studies run against them through `sweep run --scheduler`; one runs on the default LocalCluster
with one worker, whose metrics must equal the two-worker run's bit for bit, and one on a
LocalCluster whose worker dies in a run. The results are compared with runs made directly with
fmpy (a fresh instance each)."""

import json
import math
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pyarrow.dataset as ds
import pyarrow.parquet as pq
import pytest

from conftest import REPO, named_fmu

from powertrain_sweep import metrics as metrics_mod
from powertrain_sweep import study as study_mod
from powertrain_sweep import tomlpos

STOP = 5.0
STEP = 0.02
# 2 axle ratios x 4 masses = 8 runs of the first 5 s (stand, launch, first gear)
SMALL = """\
name = "small"
fmu = "{fmu}"

[experiment]
stop_time = {stop}
step = {step}

[parameters]
"control.start_delay" = 0.5

[vary.axle_ratio]
variables = ["diff_front.ratio", "diff_middle.ratio", "diff_rear.ratio"]
values = [4.2, 5.1]

[vary.payload]
variables = ["vehicle.mass"]
factor = 1000.0
unit = "t"
range = [20.0, 41.0]
points = 4

[metrics.top_speed]
max = "vehicle.speed"
scale = 3.6
unit = "km/h"

[metrics.distance]
final = "vehicle.distance"

[metrics.t_1]
crossing = "vehicle.speed"
value = 1.0

[metrics.engine_energy]
integral = "engine.power"

[metrics.work_per_m]
final = "energy.engine_work"
per = "distance"

[metrics.distance_after_1]
change = "vehicle.distance"
after = {{ crossing = "vehicle.speed", value = 1.0 }}

[metrics.min_gear]
min = "gearbox.gear"

[metrics.since_top_speed]
change = "vehicle.distance"
after = {{ max = "vehicle.speed" }}

[timeseries]
outputs = ["vehicle.speed", "gearbox.gear"]
interval = 0.5
"""
METRICS = ["top_speed", "distance", "t_1", "engine_energy", "work_per_m", "distance_after_1", "min_gear",
           "since_top_speed"]
COLUMNS = ["run_id", "index", "axle_ratio", "payload", "control.start_delay", *METRICS,
           "status", "message", "wall_time", "loop_time", "cpu_time", "loop", "worker", "finished"]


def sweep(*args, env=None, timeout=120):
    return subprocess.run([sys.executable, "-m", "powertrain_sweep", *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, env={**os.environ, **(env or {})}, cwd=REPO)


@pytest.fixture(scope="module")
def vehicle():
    return named_fmu("vehicle6x6")


@pytest.fixture(scope="module")
def scheduler(tmp_path_factory):
    """The address of a scheduler with two workers, started by hand on localhost."""
    d = tmp_path_factory.mktemp("dask")
    sched_file = d / "scheduler.json"
    common = dict(stdout=open(d / "log.txt", "w"), stderr=subprocess.STDOUT, cwd=d)
    sched = subprocess.Popen([sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1", "--port", "0",
                              "--no-dashboard", "--scheduler-file", str(sched_file)], **common)
    worker = None
    try:
        deadline = time.monotonic() + 60
        while not sched_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        assert sched_file.exists(), (d / "log.txt").read_text()
        worker = subprocess.Popen([sys.executable, "-m", "dask", "worker", "--scheduler-file", str(sched_file),
                                   "--nworkers", "2", "--nthreads", "1", "--no-dashboard", "--host", "127.0.0.1",
                                   "--death-timeout", "30"],
                                  **common)
        address = json.loads(sched_file.read_text())["address"]
        from distributed import Client

        with Client(address, timeout="30s") as c:
            c.wait_for_workers(2, timeout=60)
        yield address
        with Client(address, timeout="30s") as c:
            c.shutdown()  # the scheduler closes its workers, then itself
    finally:
        for p in (worker, sched):
            if p is not None:
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    p.terminate()
        for p in (worker, sched):
            if p is not None:
                try:
                    p.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()


def write_study(tmp_path, fmu, text=SMALL, name="study.toml", **fmt):
    path = tmp_path / name
    path.write_text(text.format(fmu=fmu, stop=fmt.pop("stop", STOP), step=STEP, **fmt))
    return path


@pytest.fixture(scope="module")
def two_workers(tmp_path_factory, vehicle, scheduler):
    """The small study run on the scheduler's two workers: (study path, out dir, table)."""
    d = tmp_path_factory.mktemp("two")
    study = write_study(d, vehicle)
    out = d / "out"
    done = sweep("run", study, "--scheduler", scheduler, "--out", out, "--no-progress")
    assert done.returncode == 0, done.stdout + done.stderr
    return study, out, pq.read_table(out / "results.parquet")


def direct_fmpy(fmu, settings, outputs, stop=STOP):
    """A run made directly with fmpy.simulate_fmu (its own master loop, a fresh instance)."""
    import fmpy

    return fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop, output_interval=STEP,
                             start_values=dict(settings), output=outputs)


def bits(values):
    return np.asarray(values, dtype=np.float64).view(np.int64)


def test_rows_columns_and_metrics_equal_direct_fmpy_runs(two_workers, vehicle):
    study_path, out, table = two_workers
    assert table.column_names == COLUMNS
    assert table.num_rows == 8
    rows = table.to_pylist()
    assert [r["status"] for r in rows] == ["ok"] * 8
    assert sorted(r["index"] for r in rows) == list(range(8))
    assert {(r["axle_ratio"], r["payload"]) for r in rows} == {(a, p) for a in (4.2, 5.1) for p in (20.0, 27.0, 34.0, 41.0)}
    assert all(r["message"] is None and r["wall_time"] > r["loop_time"] > 0 for r in rows)
    assert all(0 < r["cpu_time"] < 10 * r["wall_time"] for r in rows)
    assert all(r["worker"].startswith("tcp://127.0.0.1:") for r in rows)
    assert {r["loop"] for r in rows} == {"native"}  # the default where a C compiler is found
    study = study_mod.load(study_path)
    outputs = ["vehicle.speed", "vehicle.distance", "engine.power", "energy.engine_work", "gearbox.gear"]
    by_id = {r["run_id"]: r for r in rows}
    for variant in study.variants[::3]:  # three of the eight, each against a fresh fmpy run
        res = direct_fmpy(vehicle, variant.settings, outputs)
        t = res["time"]
        assert len(t) == round(STOP / STEP) + 1
        series = {n: res[n].astype(np.float64) for n in outputs}
        finals = {n: float(res[n][-1]) for n in outputs}
        expected = metrics_mod.evaluate(study.metrics, t, series, finals, {"gearbox.gear"})
        row = by_id[variant.run_id]
        assert row["top_speed"] == 3.6 * float(np.max(res["vehicle.speed"]))
        assert row["distance"] == float(res["vehicle.distance"][-1])
        assert row["min_gear"] == float(np.min(res["gearbox.gear"]))
        assert list(bits([row[m] for m in METRICS])) == list(bits([expected[m] for m in METRICS])), variant.values
        assert 0 < row["t_1"] < STOP and 0 < row["distance_after_1"] < row["distance"]
        top = int(np.argmax(res["vehicle.speed"]))
        assert row["since_top_speed"] == float(res["vehicle.distance"][-1]) - float(res["vehicle.distance"][top])
    # the time series: one partition per run, a point every 0.5 s
    ts = ds.dataset(out / "timeseries", format="parquet", partitioning="hive").to_table()
    assert set(ts.column("run_id").to_pylist()) == set(by_id)
    assert set(ts.column_names) == {"time", "vehicle.speed", "gearbox.gear", "run_id"}
    assert ts.num_rows == 8 * (round(STOP / 0.5) + 1)


def test_metrics_bit_identical_on_one_local_worker_with_the_python_loop(two_workers, tmp_path):
    """The same study on a LocalCluster of one worker, stepped by the Python loop instead of the
    native one: the same metrics and time series, bit for bit."""
    study_path, out2, table = two_workers
    out = tmp_path / "one"
    done = sweep("run", study_path, "--workers", "1", "--loop", "python", "--out", out, "--no-progress")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "LocalCluster of 1 workers" in done.stdout
    one = pq.read_table(out / "results.parquet")
    a = {r["run_id"]: r for r in table.to_pylist()}
    b = {r["run_id"]: r for r in one.to_pylist()}
    assert set(a) == set(b) and len(a) == 8
    assert len({r["worker"] for r in b.values()}) == 1
    assert {r["loop"] for r in a.values()} == {"native"} and {r["loop"] for r in b.values()} == {"python"}
    for rid in a:
        assert list(bits([a[rid][m] for m in METRICS])) == list(bits([b[rid][m] for m in METRICS]))
    ts_a = ds.dataset(out2 / "timeseries", format="parquet", partitioning="hive").to_table().to_pylist()
    ts_b = ds.dataset(out / "timeseries", format="parquet", partitioning="hive").to_table().to_pylist()
    key = lambda r: (r["run_id"], r["time"])  # noqa: E731
    ts_a, ts_b = sorted(ts_a, key=key), sorted(ts_b, key=key)
    assert len(ts_a) == len(ts_b) == 8 * 11
    assert [(r["run_id"], r["gearbox.gear"]) for r in ts_a] == [(r["run_id"], r["gearbox.gear"]) for r in ts_b]
    assert list(bits([r["vehicle.speed"] for r in ts_a])) == list(bits([r["vehicle.speed"] for r in ts_b]))
    assert max(r["gearbox.gear"] for r in ts_a) >= 1 and max(r["vehicle.speed"] for r in ts_a) > 1.0


def test_metrics_bit_identical_whatever_the_batch(two_workers, scheduler, tmp_path):
    """The same study as one run a task (--batch 1), three (3 tasks: 3, 3, 2 runs) and all eight
    in one task on one worker: the same metrics and time series, bit for bit, as each other and
    as the automatic batches of `two_workers` (eight short runs: one a task)."""
    study_path, out2, table = two_workers
    runs = {}
    for batch, said in ((1, "8 tasks: 8 of 1 run"), (3, "3 tasks: 2 of 3 runs, 1 of 2"), (8, "1 task: 1 of 8 runs")):
        out = tmp_path / f"b{batch}"
        done = sweep("run", study_path, "--scheduler", scheduler, "--batch", batch, "--out", out, "--no-progress")
        assert done.returncode == 0, done.stdout + done.stderr
        assert f"sweep: batches --batch {batch}: {said}" in done.stdout, done.stdout
        rows = {r["run_id"]: r for r in pq.read_table(out / "results.parquet").to_pylist()}
        ts = ds.dataset(out / "timeseries", format="parquet", partitioning="hive").to_table().to_pylist()
        runs[batch] = rows, sorted(ts, key=lambda r: (r["run_id"], r["time"]))
    assert len({r["worker"] for r in runs[8][0].values()}) == 1
    ts_auto = ds.dataset(out2 / "timeseries", format="parquet", partitioning="hive").to_table().to_pylist()
    ts_auto = sorted(ts_auto, key=lambda r: (r["run_id"], r["time"]))
    auto = {r["run_id"]: r for r in table.to_pylist()}
    for batch, (rows, ts) in runs.items():
        assert set(rows) == set(auto) and len(rows) == 8, batch
        assert [r["status"] for r in rows.values()] == ["ok"] * 8
        for rid in auto:
            assert list(bits([rows[rid][m] for m in METRICS])) == list(bits([auto[rid][m] for m in METRICS])), batch
        assert len(ts) == len(ts_auto) == 8 * 11
        assert [(r["run_id"], r["gearbox.gear"]) for r in ts] == [(r["run_id"], r["gearbox.gear"]) for r in ts_auto]
        assert list(bits([r["vehicle.speed"] for r in ts])) == list(bits([r["vehicle.speed"] for r in ts_auto]))


def test_plot_and_info(two_workers, tmp_path):
    _, out, _ = two_workers
    done = sweep("plot", out, "--to", tmp_path / "plots", "--metric", "top_speed")
    assert done.returncode == 0, done.stderr
    names = {p.name for p in (tmp_path / "plots").iterdir()}
    assert "summary.png" in names
    assert {"top_speed__vs__axle_ratio.png", "top_speed__vs__payload.png",
            "top_speed__map__axle_ratio__payload.png"} <= names
    assert all((tmp_path / "plots" / n).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for n in names)
    info = sweep("info", out)
    assert info.returncode == 0, info.stderr
    assert "status     ok 8" in info.stdout and "top_speed" in info.stdout
    assert "loop       native 8" in info.stdout


def test_resume_after_an_interrupted_study(vehicle, scheduler, tmp_path):
    """The client is killed (SIGKILL) while the study runs; --resume runs only what is missing
    and keeps what finished before."""
    study = write_study(tmp_path, vehicle, stop=20.0,
                        text=SMALL.replace("points = 4", "points = 8").replace("values = [4.2, 5.1]", "values = [4.2, 4.7, 5.1]"))
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "powertrain_sweep", "run", str(study), "--scheduler", scheduler,
                             "--out", str(out), "--no-progress"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, cwd=REPO)
    journal = out / "journal.jsonl"
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline and proc.poll() is None:
        if journal.exists() and journal.read_text().count("\n") >= 3:
            break
        time.sleep(0.01)
    assert proc.poll() is None, "the study finished before it could be interrupted: " + proc.stdout.read().decode()
    proc.kill()
    proc.wait()
    before = {json.loads(line)["run_id"]: json.loads(line) for line in journal.read_text().splitlines() if line.strip().endswith("}")}
    assert 3 <= len(before) < 24
    done = sweep("run", study, "--scheduler", scheduler, "--out", out, "--resume", "--no-progress")
    assert done.returncode == 0, done.stdout + done.stderr
    stored = int(done.stdout.split(" runs already stored")[0].rsplit("\n", 1)[-1].split()[-1])
    assert stored >= len(before)
    table = pq.read_table(out / "results.parquet").to_pylist()
    assert len(table) == 24 and {r["status"] for r in table} == {"ok"}
    after = {r["run_id"]: r for r in table}
    for rid, r in before.items():  # not run again
        assert after[rid]["finished"] == r["finished"]
    assert not journal.exists()
    # a second resume has nothing to do
    again = sweep("run", study, "--scheduler", scheduler, "--out", out, "--resume", "--no-progress")
    assert again.returncode == 0 and "nothing to run" in again.stdout
    # without --resume the folder is not overwritten
    refused = sweep("run", study, "--scheduler", scheduler, "--out", out, "--no-progress")
    assert refused.returncode == 2 and "--resume" in refused.stderr


def test_resume_forms_batches_of_the_runs_not_stored(vehicle, scheduler, tmp_path):
    """A study run in batches of 3, then grown by a third axle ratio and resumed: the 8 runs
    stored are skipped before the batches are formed, the 4 new ones make 2 tasks (3 and 1
    runs), and what was stored is kept."""
    study = write_study(tmp_path, vehicle, stop=2.0)
    out = tmp_path / "out"
    first = sweep("run", study, "--scheduler", scheduler, "--out", out, "--no-progress", "--batch", 3)
    assert first.returncode == 0, first.stdout + first.stderr
    assert "sweep: batches --batch 3: 3 tasks: 2 of 3 runs, 1 of 2" in first.stdout, first.stdout
    before = {r["run_id"]: r for r in pq.read_table(out / "results.parquet").to_pylist()}
    assert len(before) == 8
    study = write_study(tmp_path, vehicle, stop=2.0, text=SMALL.replace("values = [4.2, 5.1]", "values = [4.2, 5.1, 4.7]"))
    done = sweep("run", study, "--scheduler", scheduler, "--out", out, "--resume", "--no-progress", "--batch", 3)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "sweep: 8 runs already stored, 4 to run" in done.stdout, done.stdout
    assert "sweep: batches --batch 3: 2 tasks: 1 of 3 runs, 1 of 1" in done.stdout, done.stdout
    assert "sweep: 4 runs in " in done.stdout and "8 skipped (stored)" in done.stdout
    rows = pq.read_table(out / "results.parquet").to_pylist()
    assert len(rows) == 12 and {r["status"] for r in rows} == {"ok"}
    assert sorted(r["index"] for r in rows) == list(range(12))
    after = {r["run_id"]: r for r in rows}
    for rid, r in before.items():  # not run again
        assert after[rid]["finished"] == r["finished"] and after[rid]["top_speed"] == r["top_speed"]
    assert {r["axle_ratio"] for r in rows if r["run_id"] not in before} == {4.7}
    ts = ds.dataset(out / "timeseries", format="parquet", partitioning="hive").to_table()
    assert set(ts.column("run_id").to_pylist()) == set(after)


FAULTS = """\
fmu = "{fmu}"
[experiment]
stop_time = 3.0
step = {step}
[parameters]
"solver.internal_step" = 0.02
[vary."clutch.r_i"]
values = [0.125, 0.3, 2.5]
[vary."solver.method"]
values = [1, 2]
[metrics.top_speed]
max = "vehicle.speed"
"""


def test_refused_and_failed_variants_are_stored_with_the_fmu_message(vehicle, scheduler, tmp_path):
    study = write_study(tmp_path, vehicle, text=FAULTS)
    by_loop = {}
    for loop in ("native", "python"):
        out = tmp_path / loop
        done = sweep("run", study, "--scheduler", scheduler, "--out", out, "--no-progress", "--loop", loop)
        assert done.returncode == 1, done.stdout + done.stderr
        assert "5 of 6 runs did not succeed" in done.stderr
        assert "outside the range" in done.stderr or "outside its range" in done.stderr
        assert "warning:" in done.stderr and "outside its range [0, 2]" in done.stderr
        by_loop[loop] = {(r["clutch.r_i"], r["solver.method"]): r for r in pq.read_table(out / "results.parquet").to_pylist()}
    rows = by_loop["native"]
    assert len(rows) == 6
    ok = rows[(0.125, 1)]
    assert ok["status"] == "ok" and ok["top_speed"] > 0 and ok["loop"] == "native"
    failed = rows[(0.125, 2)]  # RK4 at a 20 ms internal step: the stiff driveline blows up
    assert failed["status"] == "failed" and math.isnan(failed["top_speed"])
    assert failed["message"].startswith("fmi2DoStep at t = ")
    assert "the state became non-finite" in failed["message"]
    t_failed = float(failed["message"].removeprefix("fmi2DoStep at t = ").split(" s ")[0])
    assert 0 < t_failed < 3.0
    for method in (1, 2):
        init = rows[(0.3, method)]  # accepted by fmi2SetReal, refused by the model at initialization
        assert init["status"] == "refused"
        assert "fmi2ExitInitializationMode" in init["message"] and "'r_i' = 0.3 m must be below 'r_o' = 0.215 m" in init["message"]
        rng = rows[(2.5, method)]
        assert rng["status"] == "refused"
        assert "fmi2SetReal" in rng["message"] and "2.5 is outside its range [0, 2]" in rng["message"]
    # the Python loop stops at the same step with the same message and the same metric
    py = by_loop["python"]
    assert py[(0.125, 1)]["loop"] == "python"
    for key, r in rows.items():
        assert (py[key]["status"], py[key]["message"]) == (r["status"], r["message"]), key
        assert list(bits([py[key]["top_speed"]])) == list(bits([r["top_speed"]])), key


@pytest.mark.parametrize("batch", [None, 4], ids=["automatic", "batch4"])
def test_a_worker_that_dies_has_its_run_retried(vehicle, tmp_path, batch):
    """Run 5 kills the first worker that runs it: its task (one run, or runs 4-7) runs again."""
    study = write_study(tmp_path, vehicle, stop=1.0)
    victim = study_mod.load(study).variants[5].run_id
    marker = tmp_path / "crashed"
    done = sweep("run", study, "--workers", "2", "--out", tmp_path / "out", "--no-progress",
                 *(["--batch", batch] if batch else []), env={"POWERTRAIN_SWEEP_TEST_CRASH": f"{victim}:{marker}"})
    assert done.returncode == 0, done.stdout + done.stderr
    assert marker.exists(), "the worker did not crash"
    rows = pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()
    assert len(rows) == 8 and {r["status"] for r in rows} == {"ok"}


def test_a_batch_goes_on_after_refused_and_failed_runs(vehicle, scheduler, tmp_path):
    """FAULTS reordered and grown to 8 runs, all in one task (--batch 8): refused, refused,
    failed, ok, refused, refused, failed, ok, each stored with its status and message, and the
    runs after a failure made as in tasks of one run (--batch 1), bit for bit."""
    text = FAULTS.replace("values = [0.125, 0.3, 2.5]", "values = [0.3, 0.125, 2.5, 0.15]").replace(
        "values = [1, 2]", "values = [2, 1]")
    study = write_study(tmp_path, vehicle, text=text)
    runs = {}
    for batch, said in ((8, "1 task: 1 of 8 runs"), (1, "8 tasks: 8 of 1 run")):
        out = tmp_path / f"b{batch}"
        done = sweep("run", study, "--scheduler", scheduler, "--out", out, "--no-progress", "--batch", batch)
        assert done.returncode == 1, done.stdout + done.stderr
        assert "6 of 8 runs did not succeed" in done.stderr, done.stderr
        assert f"sweep: batches --batch {batch}: {said}" in done.stdout, done.stdout
        rows = pq.read_table(out / "results.parquet").to_pylist()
        runs[batch] = {r["index"]: r for r in rows}
    one, eight = runs[1], runs[8]
    assert [eight[i]["status"] for i in range(8)] == ["refused", "refused", "failed", "ok"] * 2
    assert len({r["worker"] for r in eight.values()}) == 1
    assert eight[2]["message"].startswith("fmi2DoStep at t = ") and "fmi2ExitInitializationMode" in eight[1]["message"]
    assert "2.5 is outside its range [0, 2]" in eight[4]["message"]
    for i in range(8):
        assert (eight[i]["clutch.r_i"], eight[i]["solver.method"]) == (one[i]["clutch.r_i"], one[i]["solver.method"])
        assert (eight[i]["status"], eight[i]["message"]) == (one[i]["status"], one[i]["message"]), i
        assert list(bits([eight[i]["top_speed"]])) == list(bits([one[i]["top_speed"]])), i
    assert eight[3]["top_speed"] > 0 and eight[7]["top_speed"] > 0


def test_a_run_that_kills_every_worker_is_stored_lost(vehicle, tmp_path):
    """A study of one run that kills its worker whenever it runs: after allowed-failures (1
    here) + 1 deaths Dask gives up (KilledWorker) and the run is stored with status "lost"."""
    one = SMALL.replace("values = [4.2, 5.1]", "values = [4.2]").replace("range = [20.0, 41.0]\npoints = 4", "values = [20.0]")
    study = write_study(tmp_path, vehicle, stop=1.0, text=one)
    (victim,) = [v.run_id for v in study_mod.load(study).variants]
    marker = tmp_path / "crashed"
    done = sweep("run", study, "--workers", "1", "--out", tmp_path / "out", "--no-progress",
                 env={"POWERTRAIN_SWEEP_TEST_CRASH": f"{victim}:{marker}:99",
                      "DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "1"}, timeout=180)
    assert done.returncode == 1, done.stdout + done.stderr
    assert marker.read_text().count("\n") == 2
    assert "lost 1" in done.stdout and "1 of 1 runs did not succeed" in done.stderr, done.stdout + done.stderr
    (row,) = pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()
    assert row["status"] == "lost" and row["run_id"] == victim
    assert row["message"].startswith("KilledWorker: Attempted to run task 'sweep-"), row["message"]


class _FakeFuture:
    def __init__(self, key, status, result):
        self.key, self.status, self.result = key, status, result

    def release(self):
        pass


class _FakeClient:
    """runner.run's side of a distributed.Client, with the tasks run in this process at submit;
    a task with the run `victim` fails as one whose workers all died (KilledWorker), every time,
    and as as_completed(with_results=True, raise_errors=False) gives it: (type, exception,
    traceback) with the future's status "error"."""

    def __init__(self, victim):
        self.victim = victim
        self.tasks = []  # the runs of each batch submitted

    def nthreads(self):
        return {"tcp://fake:1": 1, "tcp://fake:2": 1}

    def wait_for_workers(self, n, timeout=None):
        pass

    def scheduler_info(self):
        return {"services": {}}

    def cancel(self, futures):
        pass

    def submit(self, fn, *args, key, pure=True, retries=0):
        from distributed import KilledWorker

        args = [a.result if isinstance(a, _FakeFuture) else a for a in args]
        if fn.__name__ == "run_batch":
            self.tasks.append([rid for rid, _ in args[1]])
            if self.victim in self.tasks[-1]:
                import types

                e = KilledWorker(key, types.SimpleNamespace(address="tcp://fake:2"), 3)
                return _FakeFuture(key, "error", (KilledWorker, e, None))
        return _FakeFuture(key, "finished", fn(*args))


class _FakeAsCompleted:
    def __init__(self, futures, with_results, raise_errors):
        assert with_results and not raise_errors
        self.queue = list(futures)

    def add(self, fut):
        self.queue.append(fut)

    def __iter__(self):
        while self.queue:
            fut = self.queue.pop(0)
            yield fut, fut.result


def test_a_batch_lost_with_its_workers_runs_again_one_run_a_task(vehicle, tmp_path, monkeypatch, capsys):
    """In-process, with a fake client: run 6's batch (runs 4-7 of --batch 4) is lost with its
    workers (KilledWorker); its runs are submitted again one a task and only run 6 is stored as
    lost, the others ok; the progress bar counts the 8 runs, not the 6 tasks."""
    import distributed

    from powertrain_sweep import runner
    from powertrain_sweep.store import Store, read_rows

    study = study_mod.load(write_study(tmp_path, vehicle, stop=1.0))
    ids = [v.run_id for v in study.variants]
    client = _FakeClient(victim=ids[6])
    monkeypatch.setattr(distributed, "as_completed", _FakeAsCompleted)
    store = Store(tmp_path / "out", study.describe(), resume=False)
    summary = runner.run(study, store, client, progress=True, log=lambda *a: None, batch=4)
    assert client.tasks == [ids[0:4], ids[4:8], [ids[4]], [ids[5]], [ids[6]], [ids[7]]]
    assert summary.batches() == "--batch 4: 6 tasks: 2 of 4 runs, 4 of 1"
    assert summary.counts["ok"] == 7 and summary.counts["lost"] == 1
    rows = read_rows(tmp_path / "out")
    assert [r["status"] for r in rows] == ["ok"] * 6 + ["lost", "ok"]
    assert rows[6]["message"].startswith("KilledWorker: Attempted to run task 'sweep-") and "-6x1'" in rows[6]["message"]
    assert all(r["top_speed"] > 0 for r in rows if r["status"] == "ok")
    err = capsys.readouterr().err
    assert "8/8" in err and "ok 7, failed 1" in err, err


def test_automatic_batch_size():
    from powertrain_sweep import runner

    assert runner.BATCH_SECONDS == 0.5 and runner.BATCH_MAX == 100 and runner.TAIL == 4
    assert runner.auto_batch([], 2, 200) == 1  # nothing measured yet: one run a task
    assert runner.auto_batch([0.095] * 10, 2, 200) == 5  # the benchmark's 95 ms runs: 0.48 s a task
    assert runner.auto_batch([0.5, 0.095, 0.09], 2, 200) == 5  # the median: not the first run of a worker
    assert runner.auto_batch([2.0], 2, 200) == 1
    assert runner.auto_batch([0.001], 2, 10**6) == 100 and runner.auto_batch([0.0], 2, 10**6) == 100
    assert runner.auto_batch([0.095], 2, 24) == 3  # near the end: at most 24 / (4 x 2) runs
    assert runner.auto_batch([0.095], 2, 3) == 1



def test_local_cluster_runs_less_periodic_work_unless_configured():
    """The LocalCluster `sweep` starts: its workers without Dask's statistical profiler and with
    the slower system monitor and checks of runner.LOCAL_CONFIG, and a value the user
    configured kept."""
    import dask
    import distributed  # noqa: F401 (its defaults in dask.config before one is set)

    from powertrain_sweep import runner

    keys = list(runner.LOCAL_CONFIG)
    with dask.config.set({"distributed.admin.tick.interval": "50ms"}):
        client, cluster = runner.connect(None, 1)
    try:
        seen = next(iter(client.run(lambda: [dask.config.get(k) for k in keys]).values()))
    finally:
        client.close()
        cluster.close()
    expected = [v for _, v in runner.LOCAL_CONFIG.values()]
    expected[keys.index("distributed.admin.tick.interval")] = "50ms"
    assert dict(zip(keys, seen)) == dict(zip(keys, expected))
    assert dict(zip(keys, seen))["distributed.worker.profile.enabled"] is False

def test_native_loop_is_built_once_into_the_cache(tmp_path):
    """Four threads asking for the library at once: one compile (under the lock), one library,
    no temporary files left; a later call finds it without compiling."""
    import threading

    from powertrain_sweep import native

    cc = native.compiler()
    assert cc is not None, "no C compiler (cc) on the PATH"
    cache = tmp_path / "cache"
    paths, errors = [], []

    def build():
        try:
            paths.append(native.build(cache, cc))
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=build) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors and len(paths) == 4 and len(set(paths)) == 1
    lib = paths[0]
    assert lib.name == native.library_name(cc) and lib.name.startswith("steploop-") and lib.stat().st_size > 1000
    assert sorted(p.name for p in cache.iterdir()) == sorted([lib.name, lib.name + ".lock"])
    mtime = lib.stat().st_mtime_ns
    assert native.build(cache, cc) == lib and lib.stat().st_mtime_ns == mtime


def test_without_a_compiler_the_python_loop_runs(vehicle, tmp_path, monkeypatch):
    """CC names no compiler: `auto` runs the Python loop (and says why), with the native loop's
    metrics and time series; `native` is an error of the run."""
    import dataclasses

    from powertrain_sweep import native, runner, worker

    study = study_mod.load(write_study(tmp_path, vehicle, stop=2.0))
    job = runner.make_job(study)
    settings = study.variants[5].settings
    monkeypatch.setenv("POWERTRAIN_SWEEP_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(native, "_loaded", {})
    fast = worker.instance(job).run(job, settings)
    assert fast["status"] == "ok" and fast["loop"] == "native" and "loop_note" not in fast
    monkeypatch.setenv("CC", str(tmp_path / "no-such-cc"))
    monkeypatch.setattr(native, "_loaded", {})
    slow = worker.instance(job).run(job, settings)
    assert slow["status"] == "ok" and slow["loop"] == "python"
    assert slow["loop_note"] == f"the Python loop ran: no C compiler ({tmp_path / 'no-such-cc'}) on the PATH"
    assert list(bits(list(slow["metrics"].values()))) == list(bits(list(fast["metrics"].values())))
    assert slow["metrics"]["top_speed"] > 0 and slow["metrics"]["distance"] > 0
    assert slow["timeseries"].keys() == fast["timeseries"].keys() == {"time", "vehicle.speed", "gearbox.gear"}
    for k in fast["timeseries"]:
        assert slow["timeseries"][k].tobytes() == fast["timeseries"][k].tobytes(), k
    assert len(fast["timeseries"]["time"]) == 5
    strict = worker.instance(job).run(dataclasses.replace(job, loop="native"), settings)
    assert strict["status"] == "error" and strict["metrics"] == {}
    assert strict["message"].startswith("the native loop was asked for: no C compiler")


# (text replaced, its replacement, the text on the line the error must name, the message)
BAD_STUDIES = [
    ("points = 4", "pionts = 4", "pionts", "vary.payload.pionts: unknown key; did you mean 'points'?"),
    ("points = 4", "points = 2.5", "points = 2.5", "vary.payload.points: expected an integer >= 1, got 2.5"),
    ('["vehicle.mass"]', '["vehicle.mas"]', "vehicle.mas",
     "vary.payload.variables[0]: 'vehicle.mas' is not a variable of vehicle6x6; did you mean 'vehicle.mass'"),
    ('max = "vehicle.speed"', 'max = "vehicle.sped"', "vehicle.sped", "metrics.top_speed.max: 'vehicle.sped' is not a variable"),
    ('"control.start_delay" = 0.5', '"control.start_delay" = "soon"', "soon",
     'parameters."control.start_delay": expected a finite number for the Real \'control.start_delay\', got the string "soon"'),
    ('"control.start_delay" = 0.5', '"vehicle.speed" = 3.0', '"vehicle.speed" = 3.0',
     "'vehicle.speed' has causality output (continuous); expected a parameter or an input to set"),
    ("interval = 0.5", "interval = 0.03", "interval = 0.03",
     "timeseries.interval: expected a whole number of communication steps of 0.02 s, got 0.03 s"),
    ("value = 1.0 }", "valu = 1.0 }", "valu = 1.0", "metrics.distance_after_1.after: missing key 'value'"),
    ("stop_time = 5.0", "stop_time = -1.0", "stop_time", "experiment.stop_time: expected a stop time after the start time 0.0 s, got -1.0"),
    ('per = "distance"', 'per = "distanse"', "distanse",
     "metrics.work_per_m.per: 'distanse' is not a metric of this study; did you mean 'distance'?"),
    ("[metrics.min_gear]", "[metrics.min_gear]\nmedian = 3", "median", "metrics.min_gear.median: unknown key"),
    ("range = [20.0, 41.0]", "range = [41.0, 20.0]", "range = [41.0", "vary.payload.range: expected [lo, hi], two finite numbers with lo <= hi"),
    ('method = "grid"', 'method = "random"', "random", 'design.method: expected "grid" (every combination) or "lhs" (Latin hypercube), got the string "random"'),
    ("[experiment]", "[experiment", "[experiment", "not valid TOML"),
]


@pytest.mark.parametrize("old, new, marker, expected", BAD_STUDIES, ids=[b[3].split(":")[0][:40] for b in BAD_STUDIES])
def test_study_file_errors_name_line_and_key(vehicle, tmp_path, old, new, marker, expected):
    base = SMALL.replace("[parameters]", '[design]\nmethod = "grid"\n\n[parameters]')
    text = base.format(fmu=vehicle, stop=STOP, step=STEP)
    assert old in text
    text = text.replace(old, new, 1)
    line = next(i for i, t in enumerate(text.splitlines(), 1) if marker in t)
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(study_mod.StudyError) as err:
        study_mod.load(path)
    message = str(err.value)
    assert f"{path}:{line}: " in message, message
    assert expected in message, message


def test_study_file_error_exits_before_any_run(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('name = "bad"\nfmu = "missing.fmu"\n[vary.x]\nvalues = [1]\n[metrics.m]\nmax = "x"\n')
    done = sweep("run", path, "--out", tmp_path / "out", "--no-progress", timeout=60)
    assert done.returncode == 2
    assert f"{path}:2: fmu: fmu = \"missing.fmu\": no such file" in done.stderr
    assert "nothing was run" in done.stderr
    assert not (tmp_path / "out").exists()


def test_latin_hypercube_is_seeded_and_stratified(vehicle, tmp_path):
    text = SMALL.replace("values = [4.2, 5.1]", "range = [3.5, 5.5]").replace("points = 4\n", "").replace(
        "[vary.axle_ratio]", '[design]\nmethod = "lhs"\nsamples = 10\nseed = 7\n\n[vary.axle_ratio]')
    a = study_mod.load(write_study(tmp_path, vehicle, text=text, name="a.toml"))
    b = study_mod.load(write_study(tmp_path, vehicle, text=text, name="b.toml"))
    assert [v.values for v in a.variants] == [v.values for v in b.variants]
    assert len(a.variants) == 10
    for name, (lo, hi) in (("axle_ratio", (3.5, 5.5)), ("payload", (20.0, 41.0))):
        bins = sorted(int((v.values[name] - lo) / (hi - lo) * 10) for v in a.variants)
        assert bins == list(range(10)), name  # one sample in each tenth of the range
    c = study_mod.load(write_study(tmp_path, vehicle, text=text.replace("seed = 7", "seed = 8"), name="c.toml"))
    assert [v.values for v in a.variants] != [v.values for v in c.variants]


def test_shipped_study_axle_ratio_payload(vehicle):
    s = study_mod.load(REPO / "studies" / "axle_ratio_payload.toml", fmu_override=vehicle)
    assert len(s.variants) == 72 and not s.warnings
    assert [v.name for v in s.varied] == ["axle_ratio", "payload"]
    assert {v.values["axle_ratio"] for v in s.variants} == {3.5 + 0.25 * k for k in range(9)}
    assert {v.values["payload"] for v in s.variants} == {20.0 + 3 * k for k in range(8)}
    settings = dict(s.variants[-1].settings)
    assert settings["diff_front.ratio"] == settings["diff_middle.ratio"] == settings["diff_rear.ratio"] == 5.5
    assert settings["vehicle.mass"] == 41000.0
    assert [m.name for m in s.metrics] == ["time_to_60", "top_speed", "distance", "engine_work_per_km", "stop_distance"]


def test_toml_key_lines():
    text = textwrap.dedent('''\
        a = 1
        "b.c" = { d = [1, 2], e = 'x' }   # comment
        s = """
        multi [not a table]
        """
        [t.u]
        v.w = [
          10,
          { x = 1 },
        ]
        [[arr]]
        y = 2
        [[arr]]
        y = 3
    ''')
    lines = tomlpos.key_lines(text)
    assert lines[("a",)] == 1
    assert lines[("b.c",)] == 2 and lines[("b.c", "d")] == 2 and lines[("b.c", "e")] == 2
    assert lines[("s",)] == 3
    assert lines[("t", "u")] == 6 and lines[("t", "u", "v", "w")] == 7
    assert lines[("t", "u", "v", "w", 1)] == 9 and lines[("t", "u", "v", "w", 1, "x")] == 9
    assert lines[("arr", 0, "y")] == 12 and lines[("arr", 1, "y")] == 14
    assert tomlpos.line_of(lines, ("t", "u", "v", "w", 0, "nope")) == 8
    assert ("multi",) not in lines
