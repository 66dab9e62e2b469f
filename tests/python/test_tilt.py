"""Bodies that tilt, through the FMU: the tilts and bearing moments are outputs, the modes
carry their tilt share and split into forward and backward whirl with the spin, and the
lever rule holds in the bearings a master reads."""

import math

import numpy as np
from conftest import Slave
from fmpy import read_model_description


def test_the_tilts_and_moments_are_outputs(tilting_pair):
    variables = {v.name: v for v in read_model_description(tilting_pair).modelVariables}
    for name in ["pinion.rx", "pinion.ry", "wheel.rx", "wheel.ry"]:
        assert (variables[name].causality, variables[name].unit) == ("output", "rad"), name
    for name in ["wheel_bearing.mx", "wheel_bearing.my"]:
        assert (variables[name].causality, variables[name].unit) == ("output", "N.m"), name
    # Only where they apply: the pinion's bearings hold no moment.
    assert "pinion_left.mx" not in variables
    for name in ["pinion.axial_position", "pinion_right.axial_position", "wheel_bearing.k_tilt"]:
        assert variables[name].causality == "parameter", name


def test_the_pinion_bearings_share_the_load_by_the_lever_rule(tilting_pair):
    # Static start: the pinion's bearings at z = -a and +b take R_1 + R_2 = f from it, the mesh
    # force at the pitch point P = (r_w, 0, 0) (the wheel along +x), and about its centre
    # R_1 = (b f + f_z P) / (a + b): the lever rule of the transverse force and the couple of the
    # axial one, which the pinion's one axial bearing carries (f_z = its fz).
    slave = Slave(tilting_pair)
    slave.initialize()
    names = ["pinion_left.fx", "pinion_left.fy", "pinion_right.fx", "pinion_right.fy", "pinion_left.fz", "mesh.force", "wheel_bearing.fx", "wheel_bearing.fy"]
    v = dict(zip(names, slave.get(names)))
    slave.close()
    left, right = np.array([v["pinion_left.fx"], v["pinion_left.fy"]]), np.array([v["pinion_right.fx"], v["pinion_right.fy"]])
    transverse = left + right
    # The bearings take the whole transverse force: the wheel's bearing the opposite one.
    np.testing.assert_allclose(transverse, -np.array([v["wheel_bearing.fx"], v["wheel_bearing.fy"]]), atol=1e-6 * v["mesh.force"])
    a, b = 0.04, 0.06
    r_w = 21 * 2.0e-3 / math.cos(math.radians(20.0)) / 2  # no profile shift: the reference radius
    f_z = v["pinion_left.fz"]
    assert abs(f_z) > 0.2 * v["mesh.force"], f_z
    expected = (b * transverse + f_z * np.array([r_w, 0.0])) / (a + b)
    np.testing.assert_allclose(left, expected, atol=1e-6 * v["mesh.force"])
    np.testing.assert_allclose(right, transverse - expected, atol=1e-6 * v["mesh.force"])


def test_whirl_splits_with_speed(tilting_pair):
    # The wheel's tilt modes at rest and at 12000 rpm of the pinion: the spin splits each pair of
    # tilt-dominated modes into a forward whirl above and a backward one below.
    def tilt_modes(rpm):
        slave = Slave(tilting_pair)
        slave.initialize({"input.speed": rpm * math.pi / 30})
        frequencies = []
        n = 1
        while f"mode[{n}].frequency" in slave.vr:
            frequency, tilt = slave.get([f"mode[{n}].frequency", f"mode[{n}].tilt"])
            if tilt > 0.5:
                frequencies.append(frequency)
            n += 1
        slave.close()
        return sorted(frequencies)

    rest, spinning = tilt_modes(1.0), tilt_modes(12000.0)
    assert len(rest) == len(spinning) >= 2, (rest, spinning)
    assert max(spinning) > max(rest) * 1.001 and min(spinning) < min(rest) * 0.999, (rest, spinning)
