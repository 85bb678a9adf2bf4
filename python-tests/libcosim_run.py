"""Runs one FMU in libcosimpy (the Open Simulation Platform's libcosim) and prints its output
traces as JSON. Run by test_libcosim.py in a subprocess, so that a crash in libcosim or in the
FMU cannot take pytest down with it.

Usage: python libcosim_run.py SPEC.json, where SPEC has fmu, step_ns, steps, reals (value
references of the Real outputs), integers (of the Integer outputs) and inputs ([[vr, type,
value]], set as initial values). Prints {"reals": [[...] per step], "integers": [...]}.
"""

import json
import sys

from libcosimpy.CosimEnums import CosimExecutionState  # noqa: F401  (checks the package is whole)
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave


def main() -> None:
    spec = json.load(open(sys.argv[1]))
    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_step_size(step_size=spec["step_ns"])
    slave = CosimLocalSlave(fmu_path=spec["fmu"], instance_name="fmu")
    if not slave.ptr():
        sys.exit(f"libcosimpy could not load {spec['fmu']}")
    index = execution.add_local_slave(local_slave=slave)
    if index < 0:
        sys.exit("add_local_slave failed")
    observer = CosimObserver.create_last_value()
    if not execution.add_observer(observer=observer):
        sys.exit("add_observer failed")
    for vr, kind, value in spec["inputs"]:
        ok = (
            execution.real_initial_value(slave_index=index, variable_reference=vr, value=float(value))
            if kind == "real"
            else execution.integer_initial_value(slave_index=index, variable_reference=vr, value=int(value))
        )
        if not ok:
            sys.exit(f"setting the initial value of vr {vr} failed")
    reals, integers = [], []
    for _ in range(spec["steps"]):
        if not execution.step():
            sys.exit(f"step {len(reals) + 1} failed")
        # (libcosimpy refuses an empty list of value references.)
        reals.append(observer.last_real_values(slave_index=index, variable_references=spec["reals"]) if spec["reals"] else [])
        integers.append(
            observer.last_integer_values(slave_index=index, variable_references=spec["integers"]) if spec["integers"] else []
        )
    json.dump({"reals": reals, "integers": integers}, sys.stdout)


if __name__ == "__main__":
    main()
