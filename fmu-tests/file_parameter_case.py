"""One hostile file parameter through the C API, in a process of its own.

    python file_parameter_case.py UNZIPDIR MODEL_IDENTIFIER GUID PARAMETER VALUE

Instantiates the extracted FMU with fmpy's FMU2Slave, resets the process's
resident-size high-water mark, sets the String PARAMETER to VALUE and
initializes, and prints one JSON object: which call failed (or none), its
status, every log message, the wall time of the set-and-initialize and the
growth of the resident size's high-water mark over it [KiB].

A process of its own because /proc/self/environ holds the environment a
process was started with (the caller plants a marker there), and because
the high-water mark is per process.
"""
import json
import re
import sys
import time

from fmpy.fmi2 import FMU2Slave

import quadfmu


def status_kib(key: str) -> int:
    with open("/proc/self/status") as f:
        return int(re.search(key + r":\s+(\d+)", f.read()).group(1))


def main():
    unzipdir, model, guid, parameter, value = sys.argv[1:6]
    from fmpy import read_model_description
    md = read_model_description(unzipdir, validate=False)
    vr = {v.name: v.valueReference for v in md.modelVariables}[parameter]
    fmu = FMU2Slave(guid=guid, unzipDirectory=unzipdir, modelIdentifier=model, instanceName="files")
    fmu.instantiate(callbacks=quadfmu.CALLBACKS, loggingOn=False)
    failed, status = None, 0
    # the high-water mark from here on (Linux: writing 5 to clear_refs)
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")
    rss0 = status_kib("VmRSS")
    t0 = time.perf_counter()
    for name, call in [("fmi2SetString", lambda: fmu.setString([vr], [value])),
                       ("fmi2EnterInitializationMode", fmu.enterInitializationMode),
                       ("fmi2ExitInitializationMode", fmu.exitInitializationMode)]:
        try:
            call()
        except Exception as e:  # fmpy's FMICallException: status above fmi2Warning
            failed, status = name, getattr(e, "status", -1)
            break
    elapsed = time.perf_counter() - t0
    growth = status_kib("VmHWM") - rss0
    fmu.freeInstance()
    print(json.dumps({
        "failed": failed,
        "status": status,
        "messages": [m.message for m in quadfmu.LOG],
        "seconds": elapsed,
        "hwm_growth_kib": growth,
    }))


if __name__ == "__main__":
    main()
