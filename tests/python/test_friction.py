"""Friction and power loss through the FMU: the GearPair FMU with friction set as a parameter by
the master, its losses against Niemann's loss factor for its contact lines, the port powers
against the losses, the heat as their integral, and a bad friction value refused."""

import numpy as np
import pytest

from conftest import Slave, contact_line_loss_factor, parameter_values

Z1, Z2 = 19, 51


def run(path, values, stop, step, names):
    slave = Slave(path)
    slave.initialize(values)
    t, rows = slave.run(stop, step, names)
    errors = slave.errors()
    slave.close()
    return t, rows, errors


def test_the_master_sets_friction_and_reads_the_losses(gear_pair):
    mu = 0.05
    names = ["input.power", "output.power", "train.power_loss", "mesh.power_loss", "train.efficiency", "train.heat", "mesh.friction_force"]
    step = 1e-4
    t, rows, errors = run(gear_pair, {"mesh.friction_coefficient": mu}, 0.1, step, names)
    assert errors == []
    window = t > 0.05
    p_in, p_out, loss, mesh_loss, efficiency, heat, friction = (rows[:, i] for i in range(len(names)))
    # The mesh loses mu H_V of the input power (its contact lines' sliding), within 2 %.
    p = parameter_values(gear_pair)
    h_v = contact_line_loss_factor((Z1, Z2), p["pinion.normal_module"], p["pinion.normal_pressure_angle"], p["pinion.helix_angle"])
    assert np.mean(mesh_loss[window]) / (mu * np.mean(p_in[window])) == pytest.approx(h_v, rel=0.02)
    # The ports pay for the losses: over the window their mean powers differ by the mean loss
    # (the stored energy returns to itself); the efficiency is 1 - loss / input each step, and
    # over the window the ports' out over in.
    assert np.mean(p_in[window] + p_out[window]) == pytest.approx(np.mean(loss[window]), rel=0.01)
    assert efficiency[-1] == pytest.approx(1 - loss[-1] / p_in[-1], rel=1e-12)
    assert np.mean(efficiency[window]) == pytest.approx(-np.mean(p_out[window]) / np.mean(p_in[window]), abs=1e-3)
    assert np.all(efficiency <= 1.0)
    assert 0.98 < efficiency[-1] < 1.0 - mu * h_v * 0.9
    # The heat integrates the loss: step by step, the mean loss times the step.
    np.testing.assert_allclose(np.diff(heat), loss[1:] * step, rtol=1e-9, atol=1e-12)
    # The friction force across the line of action acts while the gears turn.
    assert np.all(np.abs(friction[window]) > 0)


def test_without_friction_only_the_dampers_lose(gear_pair):
    names = ["input.power", "output.power", "train.power_loss", "mesh.friction_force"]
    t, rows, _ = run(gear_pair, {}, 0.1, 1e-4, names)
    window = t > 0.05
    assert np.all(rows[window, 3] == 0.0)
    # The dampers alone: a few tens of mW of the 100 kW the pair passes (the ports' difference
    # then lies within the stored energy's swing over the window; tests/friction.rs balances it
    # step by step).
    loss = np.mean(rows[window, 2])
    assert 0 < loss < 1e-5 * np.mean(rows[window, 0])


def test_a_bad_friction_value_is_refused_with_its_bound(gear_pair):
    slave = Slave(gear_pair)
    slave.fmu.setupExperiment(startTime=0.0)
    from fmpy.fmi1 import FMICallException

    with pytest.raises(FMICallException):
        slave.set({"mesh.friction_coefficient": 0.9})
    assert any("friction_coefficient" in m and "5e-1" in m for m in slave.errors()), slave.errors()
    slave.close()
