"""The demo's Python scripts: plot_vehicle.py on a fake vehicle result (the vehicle FMU is not
needed) and simulate_fmu.py on the Inertia FMU."""

import math
import struct
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO

SCRIPTS = REPO / "scripts"


def run(script, *args):
    return subprocess.run(
        [sys.executable, str(SCRIPTS / script), *map(str, args)], capture_output=True, text=True
    )


def fake_vehicle_csv(path, columns=("engine.speed", "gearbox.gear", "vehicle.speed", "vehicle.distance")):
    """A plausible start-shift-brake run in fmpy's CSV format (quoted header, SI units)."""
    t = np.linspace(0.0, 100.0, 2001)
    gear = np.clip(1 + (t // 10).astype(int), 1, 7)
    speed = np.where(t < 80, 22.0 * t / 80, np.maximum(0.0, 22.0 - (t - 80) * 2.0))  # m/s
    rpm = 650 + (1800 - 650) * ((t % 10) / 10)
    distance = np.concatenate([[0.0], np.cumsum((speed[1:] + speed[:-1]) / 2 * np.diff(t))])
    data = {
        "engine.speed": rpm * math.pi / 30,
        "gearbox.gear": gear,
        "vehicle.speed": speed,
        "vehicle.distance": distance,
        "clutch.slip": np.zeros_like(t),
    }
    names = ["time", *columns]
    values = [t, *(data[c] for c in columns)]
    with open(path, "w") as f:
        f.write(",".join(f'"{n}"' for n in names) + "\n")
        for row in zip(*values):
            f.write(",".join(repr(float(x)) if not isinstance(x, np.integer) else str(x) for x in row) + "\n")


def png_size(path):
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return struct.unpack(">II", head[16:24])


def test_plot_vehicle_draws_four_subplots(tmp_path):
    source, png = tmp_path / "fake.csv", tmp_path / "plots" / "fake.png"
    fake_vehicle_csv(source, columns=("engine.speed", "gearbox.gear", "vehicle.speed", "vehicle.distance", "clutch.slip"))
    done = run("plot_vehicle.py", source, png)
    assert done.returncode == 0, done.stderr
    width, height = png_size(png)
    assert width >= 800 and height > width, f"unexpected image size {width}x{height}"


def test_plot_vehicle_names_missing_columns(tmp_path):
    source, png = tmp_path / "partial.csv", tmp_path / "partial.png"
    fake_vehicle_csv(source, columns=("engine.speed", "vehicle.speed"))
    done = run("plot_vehicle.py", source, png)
    assert done.returncode == 1
    assert "gearbox.gear" in done.stderr and "vehicle.distance" in done.stderr, done.stderr
    assert not png.exists()


def test_plot_vehicle_reports_a_missing_file(tmp_path):
    done = run("plot_vehicle.py", tmp_path / "none.csv", tmp_path / "none.png")
    assert done.returncode == 1 and "none.csv" in done.stderr, done.stderr


def test_simulate_fmu_writes_a_csv(inertia_fmu, tmp_path):
    out = tmp_path / "inertia.csv"
    done = run("simulate_fmu.py", inertia_fmu, out)
    assert done.returncode == 0, done.stderr
    sys.path.insert(0, str(SCRIPTS))
    try:
        from plot_vehicle import read_columns
    finally:
        sys.path.remove(str(SCRIPTS))
    columns = read_columns(out)
    assert {"time", "w", "phi"} <= set(columns)
    assert columns["time"][0] == pytest.approx(0.0) and len(columns["time"]) > 10
    assert all(np.all(np.isfinite(v)) for v in columns.values())
