"""Runs an SSP in libcosimpy (libcosim's own SSP loader: SystemStructure.ssd, the FMUs under
resources/, the SSV parameter sets, the connections' linear transformations and the step of the
default experiment's fixed-step annotation) and prints the observed values as JSON. Run by
test_ssp.py in a subprocess, so that a crash in libcosim cannot take pytest down.

Usage: python libcosim_ssp_run.py SPEC.json, SPEC having ssp (the .ssp file), steps, observe
([[component, variable], ...] for Real variables, [component, variable, "integer"] for Integer
ones) and optionally every (sample every that many steps, default 1). Prints {"values": [[...]
after each sample],
"time_ns": [...], "step_wall": seconds spent stepping}. Exits non-zero with a message when the SSP does not load or a step fails.
"""

import json
import sys
import time

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy._internal import get_last_error_message


def text(x):
    return x.decode() if isinstance(x, bytes) else x


def main() -> None:
    spec = json.load(open(sys.argv[1]))
    log_output_level(CosimLogLevel.ERROR)
    try:
        execution = CosimExecution.from_ssp_file(ssp_path=spec["ssp"])
    except AssertionError:
        sys.exit(f"libcosim cannot load {spec['ssp']}: {get_last_error_message()}")
    slaves = {text(s.name): s.index for s in execution.slave_infos()}
    variables = {
        name: {text(v.name): v.reference for v in execution.slave_variables(index)} for name, index in slaves.items()
    }
    observer = CosimObserver.create_last_value()
    if not execution.add_observer(observer=observer):
        sys.exit("add_observer failed")
    refs = []
    for component, variable, *kind in spec["observe"]:
        if component not in slaves or variable not in variables[component]:
            sys.exit(f"no variable {component}.{variable} in the loaded system")
        read = observer.last_integer_values if kind == ["integer"] else observer.last_real_values
        refs.append((slaves[component], variables[component][variable], read))
    values, times = [], []
    every = int(spec.get("every", 1))
    start = time.perf_counter()
    for k in range(0, spec["steps"], every):
        if not execution.step(step_count=min(every, spec["steps"] - k)):
            sys.exit(f"a step after step {k} failed")
        values.append([read(slave_index=i, variable_references=[r])[0] for i, r, read in refs])
        times.append(execution.status().current_time)
    json.dump({"values": values, "time_ns": times, "step_wall": time.perf_counter() - start}, sys.stdout)


if __name__ == "__main__":
    main()
