"""A mesh on its flanks through the FMU: its modifications are parameters a master sets, the
contact is solved again when they change, and its indicators are outputs."""

import numpy as np
from conftest import Slave
from fmpy import read_model_description

OUTPUTS = ["mesh.face_load_factor", "mesh.pairs_in_contact", "mesh.dte", "mesh.force"]


def run(path, values):
    slave = Slave(path)
    slave.initialize(values)
    _, rows = slave.run(0.02, 1e-4, OUTPUTS)
    slave.close()
    return rows[len(rows) // 2 :]


def test_the_flank_keys_are_parameters_and_the_indicators_outputs(flank_pair):
    variables = {v.name: v for v in read_model_description(flank_pair).modelVariables}
    for name in ["pinion.tip_relief", "wheel.lead_crowning", "mesh.misalignment", "pinion.helix_slope", "wheel.runout"]:
        v = variables[name]
        assert (v.causality, v.variability, v.unit, v.displayUnit) == ("parameter", "fixed", "m", "um"), (name, v.causality, v.unit)
    assert variables["mesh.slices"].type == "Integer"
    for name in ["mesh.face_load_factor", "mesh.pairs_in_contact"]:
        assert variables[name].causality == "output", name


def test_a_changed_misalignment_is_solved_again(flank_pair):
    # The file's 8 um, none, and 30 um: the face load factor grows with the misalignment (ISO
    # 6336-1: 1 + F_betax c_gamma_beta / (2 F_m / b) while the contact stays whole).
    factors = []
    for misalignment in [0.0, 8e-6, 30e-6]:
        rows = run(flank_pair, {"mesh.misalignment": misalignment})
        factors.append(rows[:, 0].mean())
        # More than one pair carries at every instant (eps_alpha 1.6 of the pair); no slice carries
        # less than its share everywhere.
        assert rows[:, 1].min() > 1.0 and rows[:, 0].min() >= 1 - 1e-9, rows[:, :2].min(axis=0)
    assert factors[0] < factors[1] < factors[2], factors
    # Aligned, the crowned flanks carry a tenth and more above their share in the middle.
    assert factors[0] > 1.1, factors


def test_a_relief_in_the_wrong_unit_is_refused_with_the_unit(flank_pair):
    slave = Slave(flank_pair)
    slave.fmu.setupExperiment(startTime=0.0)
    slave.set({"pinion.tip_relief": 8.0})
    slave.fmu.enterInitializationMode()
    try:
        slave.fmu.exitInitializationMode()
        raised = False
    except Exception:
        raised = True
    errors = " ".join(slave.errors())
    slave.close()
    assert raised and "tip_relief = 8 m" in errors and "(8e-6 m?)" in errors, errors
