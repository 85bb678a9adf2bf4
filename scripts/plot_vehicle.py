"""Plots a vehicle simulation like Fig. 14 of Kučera & Píštěk: engine speed, gear, vehicle speed
and distance against time, four stacked subplots sharing the time axis.

usage: plot_vehicle.py CSV PNG

CSV is fmpy's result format (first column "time"); the columns plotted are named in SIGNALS.
"""

import csv
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# (CSV column = FMU output variable, axis label, factor from the FMU's unit to the plotted one,
#  drawn as steps)
SIGNALS = [
    ("engine.speed", "Engine speed [rpm]", 30 / math.pi, False),  # rad/s → rpm
    ("gearbox.gear", "Gear [-]", 1.0, True),
    ("vehicle.speed", "Vehicle speed [km/h]", 3.6, False),  # m/s → km/h
    ("vehicle.distance", "Distance [m]", 1.0, False),
]
TIME = "time"


def read_columns(path: pathlib.Path) -> dict[str, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        raise ValueError(f"{path}: no data rows")
    header, data = rows[0], rows[1:]
    try:
        values = np.array(data, dtype=float)
    except ValueError as e:
        raise ValueError(f"{path}: not a table of numbers ({e})") from None
    if values.ndim != 2 or values.shape[1] != len(header):
        raise ValueError(f"{path}: rows do not all have {len(header)} columns")
    return {name: values[:, i] for i, name in enumerate(header)}


def plot(columns: dict[str, np.ndarray], png: pathlib.Path, title: str) -> None:
    wanted = [TIME] + [name for name, *_ in SIGNALS]
    missing = [name for name in wanted if name not in columns]
    if missing:
        raise KeyError(f"columns {missing} not in the CSV; it has: {sorted(columns)}")
    t = columns[TIME]
    fig, axes = plt.subplots(len(SIGNALS), 1, sharex=True, figsize=(9, 10))
    for ax, (name, label, factor, steps) in zip(axes, SIGNALS):
        y = columns[name] * factor
        ax.plot(t, y, drawstyle="steps-post" if steps else "default", linewidth=1.0)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.4)
        if steps:
            ax.yaxis.get_major_locator().set_params(integer=True)
    axes[-1].set_xlabel("Time [s]")
    axes[-1].set_xlim(t[0], t[-1])
    fig.suptitle(title)
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=120)
    plt.close(fig)


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    source, png = map(pathlib.Path, argv)
    try:
        plot(read_columns(source), png, title=source.stem)
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_vehicle.py: {e}", file=sys.stderr)
        return 1
    print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
