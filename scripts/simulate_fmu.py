"""Simulates a co-simulation FMU over its default experiment with fmpy and writes every output
to a CSV file (fmpy's format: a header of quoted names, then one row per communication point).

usage: simulate_fmu.py FMU CSV

The communication step is the default experiment's stepSize (or 1/1000 of its length).
"""

import pathlib
import sys

import fmpy
from fmpy.util import write_csv


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    fmu, csv = map(pathlib.Path, argv)
    if not fmu.is_file():
        print(f"simulate_fmu.py: {fmu} not found", file=sys.stderr)
        return 1
    md = fmpy.read_model_description(str(fmu))
    d = md.defaultExperiment
    start = float(d.startTime) if d and d.startTime is not None else 0.0
    stop = float(d.stopTime) if d and d.stopTime is not None else start + 1.0
    step = float(d.stepSize) if d and d.stepSize is not None else (stop - start) / 1000
    print(f"simulating {fmu} from {start} s to {stop} s, communication step {step} s")
    result = fmpy.simulate_fmu(
        str(fmu), fmi_type="CoSimulation", start_time=start, stop_time=stop, output_interval=step
    )
    csv.parent.mkdir(parents=True, exist_ok=True)
    write_csv(str(csv), result)
    print(f"wrote {csv} ({len(result)} rows, {len(result.dtype.names) - 1} outputs)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
