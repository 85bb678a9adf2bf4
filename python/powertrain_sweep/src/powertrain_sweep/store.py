"""The results of a study in its output folder.

    DIR/study.json            the study (name, FMU, parameters, metrics, design)
    DIR/results.parquet       one row per run: run_id, index, every parameter, every metric,
                              status, message, wall_time, loop_time, cpu_time, loop
                              (native or python: the stepping loop that ran), worker,
                              finished
    DIR/journal.jsonl         the runs finished since results.parquet was last written, one
                              JSON line each, appended and flushed as each run finishes
    DIR/timeseries/run_id=ID/part-0.parquet
                              the downsampled time series of each run (a hive-partitioned
                              Parquet dataset: pyarrow.dataset.dataset(DIR/timeseries,
                              partitioning="hive") has a run_id column)

A run is on disk (journal line, time series file) as soon as the task that ran it returns (the
journal lines of a task's runs in one flushed write); results.parquet is rewritten from the
journal every few seconds (less often for a study so large that rewriting it takes more than a
twentieth of that) and at the end (atomically: written beside and renamed), and the journal is
then emptied. A crash loses only the runs in flight: the next
`--resume`, `sweep info` or `sweep plot` reads the journal too. `--resume` skips the runs whose
run_id (a hash of the values they set) is stored with status ok, refused or failed (outcomes
the FMU decides); runs lost with a worker or that hit an error of the sweep itself run again.
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import time

import pyarrow as pa
import pyarrow.parquet as pq

RESULTS = "results.parquet"
JOURNAL = "journal.jsonl"
STUDY = "study.json"
TIMESERIES = "timeseries"
FINAL_STATUSES = ("ok", "refused", "failed")
TIMES = ("wall_time", "loop_time", "cpu_time", "finished")
_ARROW = {"Real": pa.float64(), "Integer": pa.int64(), "Boolean": pa.bool_(), "String": pa.string()}


class StoreError(Exception):
    pass


def schema_for(description: dict) -> pa.Schema:
    sig = description["signature"]
    fields = [pa.field("run_id", pa.string()), pa.field("index", pa.int64())]
    fields += [pa.field(name, _ARROW[typ]) for name, typ in sig["parameters"]]
    fields += [pa.field(m["name"], pa.float64()) for m in sig["metrics"]]
    fields += [
        pa.field("status", pa.string()),
        pa.field("message", pa.string()),
        pa.field("wall_time", pa.float64()),
        pa.field("loop_time", pa.float64()),
        pa.field("cpu_time", pa.float64()),
        pa.field("loop", pa.string()),
        pa.field("worker", pa.string()),
        pa.field("finished", pa.float64()),
    ]
    return pa.schema(fields, metadata={"study": json.dumps(description)})


def read_description(out: pathlib.Path) -> dict:
    p = pathlib.Path(out) / STUDY
    if not p.is_file():
        raise StoreError(f"{out}: no study results here (no {STUDY}); expected the --out folder of a `sweep run`")
    return json.loads(p.read_text())


def read_rows(out: pathlib.Path) -> list[dict]:
    """Every stored row (results.parquet, then the journal), the last of a run_id winning."""
    out = pathlib.Path(out)
    rows: dict[str, dict] = {}
    p = out / RESULTS
    if p.is_file():
        for r in pq.read_table(p).to_pylist():
            rows[r["run_id"]] = r
    j = out / JOURNAL
    if j.is_file():
        with open(j, encoding="utf-8") as f:
            for line in f:
                try:
                    r = json.loads(line)
                except ValueError:
                    continue  # a line torn by a crash
                if isinstance(r, dict) and "run_id" in r:
                    rows[r["run_id"]] = r
    return sorted(rows.values(), key=lambda r: (r.get("index") if r.get("index") is not None else -1))


def read_table(out: pathlib.Path) -> pa.Table:
    """The results as one table (results.parquet and the journal)."""
    desc = read_description(out)
    schema = schema_for(desc)
    rows = read_rows(out)
    return pa.Table.from_pylist([_conform(r, schema) for r in rows], schema=schema)


def _conform(row: dict, schema: pa.Schema) -> dict:
    out = {}
    for f in schema:
        v = row.get(f.name)
        if v is None and pa.types.is_floating(f.type):
            v = math.nan if f.name not in TIMES else None
        out[f.name] = v
    return out


class Store:
    """The output folder of a running study."""

    def __init__(self, out: pathlib.Path, description: dict, resume: bool, flush_every: float = 5.0):
        self.out = pathlib.Path(out)
        self.description = description
        self.schema = schema_for(description)
        self.flush_every = flush_every
        stored = read_rows(self.out) if (self.out / STUDY).is_file() else []
        if stored and not resume:
            raise StoreError(f"{self.out} already holds results of a study ({len(stored)} runs); add --resume to"
                             f" continue it, or give another --out")
        self.rows: dict[str, dict] = {}
        if stored:
            old = read_description(self.out)["signature"]
            new = json.loads(json.dumps(description["signature"]))  # tuples as lists, as stored
            if old != new:
                diff = [k for k in new if old.get(k) != new[k]]
                raise StoreError(f"{self.out} holds results of a different study (its {', '.join(diff)} differ);"
                                 f" --resume continues the same study only: give another --out")
            for r in stored:
                self.rows[r["run_id"]] = r
        self.out.mkdir(parents=True, exist_ok=True)
        _atomic_write(self.out / STUDY, json.dumps(description, indent=1).encode())
        self.journal = open(self.out / JOURNAL, "a", encoding="utf-8")
        self.last_flush = time.monotonic()
        self.interval = flush_every
        self.dirty = bool(self.rows) and (self.out / JOURNAL).stat().st_size > 0
        self.closed = False

    def done(self) -> set[str]:
        """run_ids that a resume skips."""
        return {rid for rid, r in self.rows.items() if r.get("status") in FINAL_STATUSES}

    def add(self, row: dict, timeseries: dict | None) -> None:
        """Stores one finished run (add_many of one)."""
        self.add_many([(row, timeseries)])

    def add_many(self, runs) -> None:
        """Stores the finished runs of a task, [(row, time series or None), ...]: each time
        series file, then the runs' journal lines in one write (flushed)."""
        for row, timeseries in runs:
            if timeseries is not None:
                part = self.out / TIMESERIES / f"run_id={row['run_id']}"
                part.mkdir(parents=True, exist_ok=True)
                table = pa.table({k: pa.array(v) for k, v in timeseries.items()})
                tmp = part / "part-0.parquet.tmp"
                pq.write_table(table, tmp)
                os.replace(tmp, part / "part-0.parquet")
        lines = []
        for row, _ in runs:
            self.rows[row["run_id"]] = row
            lines.append(json.dumps(row, allow_nan=True) + "\n")
        self.journal.write("".join(lines))
        self.journal.flush()
        self.dirty = True
        if time.monotonic() - self.last_flush > self.interval:
            self.write_results()

    def write_results(self) -> None:
        """Rewrites results.parquet from every row, then empties the journal. The next rewrite
        (from add_many) comes flush_every seconds later, or 20 times the time this one took if
        that is longer: a study of 100 000 runs takes about 1.5 s of the client's CPU to
        rewrite, and the journal keeps the runs meanwhile."""
        began = time.monotonic()
        rows = sorted(self.rows.values(), key=lambda r: r["index"] if r.get("index") is not None else -1)
        table = pa.Table.from_pylist([_conform(r, self.schema) for r in rows], schema=self.schema)
        tmp = self.out / (RESULTS + ".tmp")
        pq.write_table(table, tmp)
        os.replace(tmp, self.out / RESULTS)
        self.journal.truncate(0)
        self.journal.seek(0)
        self.last_flush = time.monotonic()
        self.interval = max(self.flush_every, 20 * (self.last_flush - began))
        self.dirty = False

    def close(self) -> None:
        if self.closed:
            return
        self.closed = True
        if self.dirty:
            self.write_results()
        self.journal.close()
        j = self.out / JOURNAL
        if j.exists() and j.stat().st_size == 0:
            j.unlink()


def _atomic_write(path: pathlib.Path, data: bytes) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)
