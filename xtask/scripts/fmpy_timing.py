"""The bench's fmpy timing (cargo xtask bench): an FMU stepped by fmpy at 1 ms communication
steps, recording what the native run records (the DTE of every mesh after each step).

Prints two wall times in seconds: (a) the stepping loop alone, fmpy's FMU2Slave doStep and
getReal, which is what the native run times (the fastest of three instances in one Python
process); (b) simulate_fmu whole, with extraction, instantiation, initialisation and fmpy's
recorder.

    python fmpy_timing.py FMU DURATION
"""

import sys
import time

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave


def main(fmu, duration):
    md = read_model_description(fmu)
    dte = [v for v in md.modelVariables if v.name.endswith(".dte")]
    names = [v.name for v in dte]
    refs = [v.valueReference for v in dte]
    unzipped = extract(fmu)
    loop = float("inf")
    for _ in range(3):
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
        slave.instantiate()
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        rows = []
        start = time.perf_counter()
        for i in range(round(duration / 1e-3)):
            slave.doStep(currentCommunicationPoint=i * 1e-3, communicationStepSize=1e-3)
            rows.append(slave.getReal(refs))
        loop = min(loop, time.perf_counter() - start)
        slave.terminate()
        slave.freeInstance()
    start = time.perf_counter()
    simulate_fmu(fmu, stop_time=duration, step_size=1e-3, output_interval=1e-3, output=names)
    print(loop, time.perf_counter() - start)


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]))
