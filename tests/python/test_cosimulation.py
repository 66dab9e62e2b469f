"""Two of our FMUs coupled in libcosimpy (examples/cosimulation, docs/co-simulation.md):
FirstStage's torque-driven flange gives its speed to SecondStage's speed-driven quill shaft,
whose torque goes back to the flange with its sign reversed. At a stable communication step the
pair transmits the torque and the speed in the ratio of the teeth and agrees with the same train
as one FMU. In libcosim's fixed-step (Jacobi) algorithm the largest step that holds lies between
0.07 and 0.1 ms (the guide's tables); at 1 ms the FMU ends the run with an error, and at 5 ms it
runs on, wrong, its only report a warning that a tooth force changed sign, as the guide says."""

import pathlib
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, Slave

sys.path.insert(0, str(ROOT / "examples" / "cosimulation"))
import two_fmus  # noqa: E402

EXAMPLE = ROOT / "examples" / "cosimulation"
RATIO = (51 / 19) * (83 / 23)  # motor to differential
LOAD = -1530.5  # N m, SecondStage output.torque (a load: negative)
STABLE_STEP = 5e-5  # s: below the largest stable step (0.07 to 0.1 ms); it holds at -0.15/s over 2 s
STOP = 0.2
STEADY = 0.02  # s: the comparison starts here


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    """The two stages and their single-FMU reference, packaged from the example's files."""
    out = tmp_path_factory.mktemp("cosimulation")
    files = [EXAMPLE / f"{n}.toml" for n in ("FirstStage", "SecondStage", "TwoStageReference")]
    subprocess.run(["cargo", "xtask", "fmu", *[a for f in files for a in ("--config", str(f))], "--out", str(out)], cwd=ROOT, check=True)
    return {n: str(out / f"{n}.fmu") for n in ("FirstStage", "SecondStage", "TwoStageReference")}


def couple(fmus, step, stop=STOP):
    return two_fmus.couple_libcosim(fmus["FirstStage"], fmus["SecondStage"], step, stop)


def reference(fmus, step, stop=STOP):
    """The one-FMU train at the same communication points. Its second mesh's phase follows the
    flange's static twist, which SecondStage's port angle (starting at 0) does not see: the
    reference takes the pair's phase (z_pinion2 times FirstStage's flange angle at the start)."""
    first = Slave(fmus["FirstStage"], "first")
    first.initialize()
    flange_angle = first.get(["output.angle"])[0]
    first.close()
    names = ["flange.speed", "input.torque", "output.speed", "first_contact.dte", "second_contact.dte"]
    ref = Slave(fmus["TwoStageReference"], "reference")
    ref.initialize({"second_contact.phase": -23 * flange_angle})
    t, y = ref.run(stop, step, names)
    ref.close()
    return t, dict(zip(names, y.T))


@pytest.fixture(scope="module")
def stable(fmus):
    result = couple(fmus, STABLE_STEP)
    assert result.error is None, result.error
    return result


def test_the_coupled_pair_transmits_torque_and_speed_in_the_ratio_of_the_teeth(stable):
    w = stable.t >= STEADY
    motor_torque = stable.first["input.torque"][w].mean()
    shaft_torque = stable.second["input.torque"][w].mean()
    load = stable.second["output.torque"][w].mean()
    # Signs: the motor drives (positive torque at a positive speed), the quill shaft drives the
    # second stage's pinion (positive), the load is negative, and the flange gets the reaction.
    assert motor_torque > 0 and shaft_torque > 0 and load == LOAD
    assert -load == pytest.approx(motor_torque * RATIO, rel=1e-3)
    assert shaft_torque == pytest.approx(-LOAD * 23 / 83, rel=1e-3)
    motor, flange, output = (x[w].mean() for x in (stable.first["input.speed"], stable.first["output.speed"], stable.second["output.speed"]))
    assert output > 0 and motor / output == pytest.approx(RATIO, rel=1e-5)
    assert flange / output == pytest.approx(83 / 23, rel=1e-5)


def test_the_coupled_pair_agrees_with_the_same_train_as_one_fmu(fmus, stable):
    # Tolerances of the guide: output speed 1e-5 of its mean, motor torque 1e-3 of its mean,
    # each mesh's DTE 1 % of its peak-to-peak (measured at 0.05 ms: 3e-7, 6e-5, 5e-4, 9e-4).
    t, ref = reference(fmus, STABLE_STEP)
    assert np.allclose(t[1:], stable.t)
    w = stable.t >= STEADY
    tail = t[1:] >= STEADY

    def worst(ours, theirs, scale):
        return np.max(np.abs(ours[w] - theirs[1:][tail])) / scale

    assert worst(stable.second["output.speed"], ref["output.speed"], ref["output.speed"][1:][tail].mean()) < 1e-5
    assert worst(stable.first["input.torque"], ref["input.torque"], ref["input.torque"][1:][tail].mean()) < 1e-3
    for mesh, ours in (("first_contact.dte", stable.first), ("second_contact.dte", stable.second)):
        assert worst(ours[mesh], ref[mesh], np.ptp(ref[mesh][1:][tail])) < 1e-2, mesh


def test_a_step_ten_times_too_long_ends_the_run_with_an_error_naming_a_mesh(fmus):
    # 1 ms: the coupled modes grow until a mesh's DTE passes its normal module (2.5 mm), at
    # 0.138 s, and the FMU ends the run with fmi2Error; libcosim reports the FMU's message.
    result = couple(fmus, 1e-3)
    assert result.error is not None, "the run went to the end"
    assert "first_contact" in result.error or "second_contact" in result.error, result.error
    assert "grows without bound" in result.error, result.error
    assert result.t[-1] < STOP


def test_a_step_fifty_times_too_long_runs_on_detectably_wrong(fmus):
    # 5 ms: no error for 0.2 s (the FMU reports only at 0.26 s), but the run is far from the
    # answer: the teeth would leave contact (a DTE below zero), the DTE swings over a hundred
    # times as far as in one FMU, and the torques no longer follow the ratio of the teeth
    # (9.095 instead of 9.687).
    result = couple(fmus, 5e-3)
    assert result.error is None, result.error
    w = result.t >= STEADY
    dte = result.first["first_contact.dte"][w]
    _, ref = reference(fmus, 5e-3)
    ref_pp = np.ptp(ref["first_contact.dte"][1:][result.t >= STEADY])
    assert dte.min() < 0
    assert np.ptp(dte) > 50 * ref_pp
    motor_torque = result.first["input.torque"][w].mean()
    assert abs(-LOAD / motor_torque / RATIO - 1) > 0.02


def test_a_tooth_force_changing_sign_is_warned_about_at_too_long_steps_only(fmus):
    # The same parallel exchange on fmpy, which hands over the FMUs' warnings: at 5 ms and at
    # 1 ms a mesh's tooth force changes sign (the load passes to the other flanks, which this
    # mesh without backlash does at once) and the step says so, the mesh named; at the stable
    # step nothing is reported.
    for step in (5e-3, 1e-3):
        result = two_fmus.couple_fmpy(fmus["FirstStage"], fmus["SecondStage"], step, STOP, sequential=False)
        assert any("changed sign" in w and ("first_contact" in w or "second_contact" in w) for w in result.warnings), (step, result.warnings)
    result = two_fmus.couple_fmpy(fmus["FirstStage"], fmus["SecondStage"], STABLE_STEP, 0.05, sequential=False)
    assert result.error is None and result.warnings == [], result.warnings


def test_the_ports_connect_in_one_line_by_their_osp_groups(fmus, stable):
    # One VariableGroupConnection of FirstStage's `output` and SecondStage's `input` groups runs
    # exactly as the two connections variable by variable with the torque's sign changed: the
    # group offers input.reaction_torque, which is -input.torque to the last bit.
    by_ports = two_fmus.couple_libcosim(fmus["FirstStage"], fmus["SecondStage"], STABLE_STEP, STOP, by_ports=True)
    assert by_ports.error is None, by_ports.error
    assert len(by_ports.t) == len(stable.t)
    for name in two_fmus.FIRST_OUTPUTS:
        np.testing.assert_array_equal(by_ports.first[name], stable.first[name], err_msg=name)
    for name in two_fmus.SECOND_OUTPUTS:
        np.testing.assert_array_equal(by_ports.second[name], stable.second[name], err_msg=name)
