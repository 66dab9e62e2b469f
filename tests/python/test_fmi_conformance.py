"""FMI 2.0 duties through fmpy: FMU state get/set and serialization with bit-identical
continuation, and a complete simulation whose call log shows no error status."""

import numpy as np
import pytest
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


def test_simulate_fmu_ends_on_a_step_too_long_instead_of_retrying_it(gear_pair):
    """A step that needs more internal steps than the FMU takes is refused before it runs
    (fmi2Discard, fmi2Terminated false: a master may take a shorter one). fmpy's simulate_fmu
    repeats it unchanged; the repeat is refused with fmi2Error, so the call ends with the reason
    instead of looping forever."""
    messages = []
    calls = []
    with pytest.raises(Exception, match="fmi2DoStep"):
        simulate_fmu(gear_pair, stop_time=1000.0, step_size=1000.0, output_interval=1000.0,
                     logger=lambda *args: messages.append(args[-1].decode() if isinstance(args[-1], bytes) else str(args[-1])),
                     fmi_call_logger=calls.append, timeout=60)
    steps = [c for c in calls if c.startswith("fmi2DoStep")]
    assert [c.rsplit("-> ", 1)[1] for c in steps] == ["DISCARD", "ERROR"], steps
    assert any("internal steps" in m and "shorter" in m for m in messages), messages


def test_a_message_with_a_percent_sign_reaches_fmpy_as_written(gear_pair):
    # The refusal of a bearing far too stiff gives the share of the mode's strain energy in %:
    # fmpy formats the FMU's message printf-style, so it must arrive with its '%' as written,
    # neither doubled nor taken for a conversion.
    slave = Slave(gear_pair)
    slave.fmu.setupExperiment(startTime=0.0)
    slave.set({"pinion_bearing.kx": 1e14})
    slave.fmu.enterInitializationMode()
    with pytest.raises(Exception):
        slave.fmu.exitInitializationMode()
    refusal = next(m for m in slave.errors() if "strain energy" in m)
    assert " % of its strain energy" in refusal and "%%" not in refusal, refusal
