"""Runs an SSP in libcosimpy (libcosim's own SSP loader: SystemStructure.ssd, the FMUs under
resources/, the SSV parameter sets, the connections' linear transformations and the step of the
default experiment's fixed-step annotation) and prints the observed values as JSON. Run by
test_ssp.py in a subprocess, so that a crash in libcosim cannot take pytest down.

Usage: python libcosim_ssp_run.py SPEC.json, SPEC having ssp (the .ssp file), steps, observe
([[component, variable], ...] for Real variables, [component, variable, "integer"] for Integer
ones) and optionally every (sample every that many steps, default 1) and observer:

- "last_value" (default): libcosim's last-value observer, read after each sample. It reads every
  variable of every component at every step, whatever is observed, which costs the master more
  than the few variables a study needs (scripts/bench_ssp.py measures it).
- "time_series": libcosim's time-series observer on the observed variables only; "values" is
  one row, their values after the last step.
- "none": no observer (nothing may be observed): the stepping alone.

Prints {"values": [[...] after each sample], "time_ns": [...], "step_wall": seconds spent
stepping}. Exits non-zero with a message when the SSP does not load or a step fails.
"""

import json
import sys
import time

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimEnums import CosimVariableType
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
    kind_of_observer = spec.get("observer", "last_value")
    if kind_of_observer not in ("last_value", "time_series", "none"):
        sys.exit(f"unknown observer {kind_of_observer!r}")
    if kind_of_observer == "none" and spec["observe"]:
        sys.exit("observer none observes nothing")
    refs = []
    for component, variable, *kind in spec["observe"]:
        if component not in slaves or variable not in variables[component]:
            sys.exit(f"no variable {component}.{variable} in the loaded system")
        refs.append((slaves[component], variables[component][variable], kind == ["integer"]))
    observer = None
    if kind_of_observer == "last_value":
        observer = CosimObserver.create_last_value()
    elif kind_of_observer == "time_series":
        observer = CosimObserver.create_time_series()
    if observer is not None and not execution.add_observer(observer=observer):
        sys.exit("add_observer failed")
    if kind_of_observer == "time_series":
        for index, ref, integer in refs:
            kind = CosimVariableType.INTEGER if integer else CosimVariableType.REAL
            if not observer.start_time_series(index, ref, kind):
                sys.exit(f"cannot observe variable {ref} of component {index}")

    def last_values():
        return [(observer.last_integer_values if integer else observer.last_real_values)(
            slave_index=i, variable_references=[r])[0] for i, r, integer in refs]

    values, times = [], []
    every = int(spec.get("every", 1))
    start = time.perf_counter()
    for k in range(0, spec["steps"], every):
        if not execution.step(step_count=min(every, spec["steps"] - k)):
            sys.exit(f"a step after step {k} failed")
        if kind_of_observer == "last_value":
            values.append(last_values())
            times.append(execution.status().current_time)
    wall = time.perf_counter() - start
    if kind_of_observer == "time_series":
        step = spec["steps"]
        row = []
        for i, r, integer in refs:
            read = observer.time_series_integer_samples if integer else observer.time_series_real_samples
            row.append(read(slave_index=i, value_reference=r, from_step=step, sample_count=1)[2][0])
        values, times = [row], [execution.status().current_time]
    json.dump({"values": values, "time_ns": times, "step_wall": wall}, sys.stdout)


if __name__ == "__main__":
    main()
