"""FMI 2.0 duties through fmpy: FMU state get/set and serialization with bit-identical
continuation, and a complete simulation whose call log shows no error status."""

import numpy as np
from fmpy import simulate_fmu

from conftest import Slave


def outputs(slave):
    """Every output: the Real ones and the Integer ones (contact flags) as floats."""
    reals = [v.valueReference for v in slave.md.modelVariables if v.causality == "output" and v.type == "Real"]
    integers = [v.valueReference for v in slave.md.modelVariables if v.causality == "output" and v.type == "Integer"]
    return np.concatenate([slave.fmu.getReal(reals), np.array(slave.fmu.getInteger(integers), dtype=float)])


def test_fmpy_state_save_restore_and_serialization_are_bit_identical(gear_pair):
    a = Slave(gear_pair)
    a.initialize()
    a.run(0.01, 1e-3, ["mesh.dte"])
    state = a.fmu.getFMUstate()
    serialized = a.fmu.serializeFMUstate(state)
    a.run(0.02, 1e-3, ["mesh.dte"])
    reference = outputs(a)
    a.fmu.setFMUstate(state)
    a.time = 0.01
    a.run(0.02, 1e-3, ["mesh.dte"])
    assert np.array_equal(outputs(a), reference)
    a.fmu.freeFMUstate(state)
    # A second instance continues from the serialized state.
    b = Slave(gear_pair, instance_name="second")
    restored = b.fmu.deSerializeFMUstate(serialized)
    b.fmu.setFMUstate(restored)
    b.time = 0.01
    b.run(0.02, 1e-3, ["mesh.dte"])
    assert np.array_equal(outputs(b), reference)
    b.fmu.freeFMUstate(restored)
    a.close()
    b.close()


def test_fmpy_call_log_shows_the_whole_sequence_without_error(gear_pair):
    calls = []
    simulate_fmu(gear_pair, stop_time=0.005, output_interval=1e-3, fmi_call_logger=calls.append)
    names = [c.split("(")[0] for c in calls]
    for expected in ["fmi2Instantiate", "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2DoStep", "fmi2GetReal", "fmi2Terminate", "fmi2FreeInstance"]:
        assert expected in names, f"{expected} missing from {names[:12]}"
    status = {c: c.rsplit("-> ", 1)[1] for c in calls if "-> " in c}
    bad = [c for c, s in status.items() if s in ("WARNING", "DISCARD", "ERROR", "FATAL", "PENDING")]
    assert not bad, bad
    assert sum(1 for c, s in status.items() if c.startswith("fmi2DoStep") and s == "OK") == 5
