"""The GearPair FMU driven by real masters (fmpy, libcosimpy): validation, statics against the
analytical values, kinematics, natural frequencies against an independent eigen-solution,
ringing after a load step, and refusals of bad input."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import Slave, parameter_values

Z1, Z2 = 19, 51


def geometry(p):
    """Transverse base radii and base helix angle from the gear parameters (ISO 21771)."""
    beta = p["pinion.helix_angle"]
    alpha_t = math.atan(math.tan(p["pinion.normal_pressure_angle"]) / math.cos(beta))
    r_b = [0.5 * p[f"{g}.teeth"] * p[f"{g}.normal_module"] / math.cos(beta) * math.cos(alpha_t) for g in ("pinion", "wheel")]
    beta_b = math.atan(math.tan(beta) * math.cos(alpha_t))
    return r_b, beta_b, alpha_t


def periods_window(t, t_start, period, count):
    """Mask of the samples in [t_start, t_start + count * period)."""
    return (t >= t_start - 1e-12) & (t < t_start + count * period - 1e-12)


def test_validation_reports_no_problem(gear_pair):
    assert validate_fmu(gear_pair) == []


@pytest.mark.parametrize("step", [None, 1e-4, 1e-2])
def test_default_experiment_runs_independently_of_the_communication_step(gear_pair, step):
    names = ["mesh.dte", "mesh.force", "mesh.dte_pp"]
    result = simulate_fmu(gear_pair, output=names, step_size=step, output_interval=step)
    assert result["time"][-1] == pytest.approx(0.1)
    reference = simulate_fmu(gear_pair, output=names, step_size=1e-3, output_interval=1e-3)
    # The integrator sub-steps on its own: the state at t = 0.1 s does not depend on the
    # master's step beyond the integration tolerance (far below the TE ripple).
    ripple = reference["mesh.dte_pp"][-1]
    assert ripple > 1e-8
    assert abs(result["mesh.dte"][-1] - reference["mesh.dte"][-1]) < 1e-3 * ripple


@pytest.mark.parametrize("method", [1, 2, 3], ids=["dormand_prince", "tr_bdf2", "imex"])
def test_static_mesh_force_loaded_te_and_torque_ratio(gear_pair, method):
    p = parameter_values(gear_pair)
    r_b, beta_b, _ = geometry(p)
    # Low speed (60 rpm), load T on the output, constant mesh stiffness; either integrator.
    torque = 300.0
    slave = Slave(gear_pair)
    slave.initialize({"input.speed": 2 * math.pi, "output.torque": -torque, "mesh.stiffness_cos[1]": 0.0, "solver.method": method})
    # The FMU's calculated parameters agree with the geometry computed here.
    assert slave.get(["wheel.base_radius"])[0] == pytest.approx(r_b[1], rel=1e-12)
    assert slave.get(["mesh.base_helix_angle"])[0] == pytest.approx(beta_b, rel=1e-12)
    names = ["mesh.force", "mesh.dte", "mesh.ste", "input.torque", "mesh.k_mean"]
    t, y = slave.run(0.8, 1e-4, names)
    slave.close()
    mesh_period = 1.0 / Z1  # one revolution per second at 60 rpm
    window = periods_window(t, 0.25, mesh_period, 10)
    force = y[window, 0].mean()
    expected_force = torque / (r_b[1] * math.cos(beta_b))
    assert force == pytest.approx(expected_force, rel=0.01)
    loaded_te = (y[window, 1] - y[window, 2]).mean()
    assert loaded_te == pytest.approx(expected_force / y[0, 4], rel=0.01)
    assert y[window, 3].mean() / torque == pytest.approx(Z1 / Z2, rel=0.005)


def test_mean_force_holds_with_stiffness_ripple(gear_pair):
    p = parameter_values(gear_pair)
    r_b, beta_b, _ = geometry(p)
    torque = 300.0
    slave = Slave(gear_pair)
    slave.initialize({"input.speed": 2 * math.pi, "output.torque": -torque})
    t, y = slave.run(0.8, 1e-4, ["mesh.force", "mesh.stiffness"])
    slave.close()
    window = periods_window(t, 0.25, 1.0 / Z1, 10)
    assert np.ptp(y[window, 1]) == pytest.approx(2 * p["mesh.stiffness_cos[1]"], rel=1e-3)
    assert y[window, 0].mean() == pytest.approx(torque / (r_b[1] * math.cos(beta_b)), rel=0.01)


@pytest.mark.parametrize("method", [1, 2, 3], ids=["dormand_prince", "tr_bdf2", "imex"])
def test_speed_ratio_at_steady_state(gear_pair, method):
    slave = Slave(gear_pair)
    slave.initialize({"solver.method": method})
    t, y = slave.run(0.1, 1e-4, ["input.angle", "output.angle", "input.speed", "output.speed"])
    slave.close()
    # Over whole mesh periods after the start, the angle increments keep the tooth ratio.
    mesh_period = 60.0 / (6000.0 * Z1)
    i0 = np.searchsorted(t, 0.03)
    i1 = i0 + int(round(100 * mesh_period / 1e-4))
    ratio = (y[i1, 1] - y[i0, 1]) / (y[i1, 0] - y[i0, 0])
    assert abs(ratio - Z1 / Z2) < 1e-6 * Z1 / Z2
    assert y[-1, 3] / y[-1, 2] == pytest.approx(Z1 / Z2, rel=1e-4)


def independent_modes(p):
    """Natural frequencies of the mean-stiffness model assembled here from the FMU's
    parameters: pinion and wheel with rotation and x, y, z on their bearings, the output port
    node, the input shaft grounded by the prescribed speed (docs/gear-train-file.md, [[port]]: a speed-driven port takes no inertia)."""
    r_b, beta_b, alpha_t = geometry(p)
    # coordinates: 0 theta_p, 1-3 xyz_p, 4 theta_w, 5-7 xyz_w, 8 theta_out
    mass = np.array(
        [p["pinion.inertia"]] + [p["pinion.mass"]] * 3 + [p["wheel.inertia"]] + [p["wheel.mass"]] * 3 + [p["output.inertia"]]
    )
    k = np.zeros((9, 9))
    for g, offset in (("pinion", 1), ("wheel", 5)):
        for axis, name in enumerate(("kx", "ky", "kz")):
            k[offset + axis, offset + axis] += p[f"{g}_bearing.{name}"]
    k[0, 0] += p["input.shaft_k"]
    ks = p["output.shaft_k"]
    k[np.ix_([4, 8], [4, 8])] += ks * np.array([[1, -1], [-1, 1]])
    # Tooth normal: line of action at psi + (90 deg - alpha_wt) (pinion turning counter-
    # clockwise, driving), tilted by the base helix angle; standard centre distance.
    lam = p["mesh.installation_angle"] + math.pi / 2 - alpha_t
    normal = np.array([math.cos(beta_b) * math.cos(lam), math.cos(beta_b) * math.sin(lam), -math.sin(beta_b)])
    v = np.zeros(9)
    v[0], v[4] = math.cos(beta_b) * r_b[0], -math.cos(beta_b) * r_b[1]
    v[1:4], v[5:8] = normal, -normal
    k_mesh = p["mesh.k_mean"] * np.outer(v, v)
    eigenvalues, vectors = np.linalg.eigh((k + k_mesh) / np.sqrt(np.outer(mass, mass)))
    order = np.argsort(eigenvalues)
    shapes = vectors[:, order] / np.sqrt(mass)[:, None]  # mass-normalised
    return np.sqrt(eigenvalues[order]) / (2 * math.pi), shapes, mass, k, k_mesh


def independent_mode_energies(p):
    """Energy fractions of every mode of `independent_modes`: kinetic by kind of motion,
    strain in the mesh and in the bearings (k without the two shafts is the bearings), and the
    part that moves most (1 pinion, 2 wheel, 3 input port, 4 output port node)."""
    _, shapes, mass, k, k_mesh = independent_modes(p)
    bearings = np.zeros(9)
    bearings[[1, 2, 3, 5, 6, 7]] = np.diag(k)[[1, 2, 3, 5, 6, 7]]
    rows = []
    for phi in shapes.T:
        kinetic = mass * phi**2 / np.sum(mass * phi**2)
        strain = phi @ (k + k_mesh) @ phi
        parts = [kinetic[0:4].sum(), kinetic[4:8].sum(), 0.0, kinetic[8]]
        rows.append({
            "torsional": kinetic[[0, 4, 8]].sum(), "lateral": kinetic[[1, 2, 5, 6]].sum(), "axial": kinetic[[3, 7]].sum(),
            "mesh_strain": phi @ k_mesh @ phi / strain, "bearing_strain": np.sum(bearings * phi**2) / strain,
            "part": 1 + int(np.argmax(parts)),
        })
    return rows


def test_natural_frequencies_match_an_independent_eigen_solution(gear_pair):
    p = parameter_values(gear_pair)
    expected = independent_modes(p)[0]
    slave = Slave(gear_pair)
    slave.initialize()
    names = [f"mode[{i + 1}].frequency" for i in range(len(expected))]
    frequencies = slave.get(names)
    # Where each mode's energy sits, against the same independent eigenvectors.
    for n, e in enumerate(independent_mode_energies(p), start=1):
        got = slave.get([f"mode[{n}].{key}" for key in ("torsional", "lateral", "axial", "mesh_strain", "bearing_strain")])
        np.testing.assert_allclose(got, [e[key] for key in ("torsional", "lateral", "axial", "mesh_strain", "bearing_strain")], atol=1e-6, err_msg=f"mode {n}")
        assert slave.fmu.getInteger([slave.vr[f"mode[{n}].part"]])[0] == e["part"], f"mode {n}"
    slave.close()
    np.testing.assert_allclose(frequencies, expected, rtol=1e-6)
    assert f"mode[{len(expected) + 1}].frequency" not in slave.vr


def test_ringing_after_a_load_step_is_at_a_natural_frequency(gear_pair):
    slave = Slave(gear_pair)
    # Constant stiffness and no static TE: the only excitation is the load step.
    slave.initialize({"mesh.stiffness_cos[1]": 0.0, "mesh.ste_cos[1]": 0.0})
    modes = slave.get([n for n in slave.vr if n.startswith("mode[") and n.endswith(".frequency")])
    slave.run(0.01, 1e-3, ["mesh.dte"])
    slave.set({"output.torque": -200.0})
    step = 5e-5
    t, y = slave.run(0.01 + 0.6, step, ["mesh.dte"])
    slave.close()
    signal = y[1:, 0] - y[1:, 0].mean()
    padded = 16 * len(signal)
    spectrum = np.abs(np.fft.rfft(signal * np.hanning(len(signal)), padded))
    frequencies = np.fft.rfftfreq(padded, step)
    peak = np.argmax(spectrum[1:]) + 1
    f_peak = frequencies[peak]
    nearest = modes[np.argmin(np.abs(modes - f_peak))]
    assert abs(f_peak - nearest) < 0.01 * nearest, f"peak at {f_peak} Hz, modes {modes}"


def test_libcosimpy_runs_the_fmu_and_agrees_with_fmpy(gear_pair):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    execution = CosimExecution.from_step_size(step_size=int(0.01 * 1e9))
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=gear_pair, instance_name="gear_pair"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    variables = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    execution.simulate_until(target_time=int(0.1 * 1e9))
    dte = observer.last_real_values(index, [variables["mesh.dte"]])[0]
    reference = simulate_fmu(gear_pair, output=["mesh.dte", "mesh.dte_pp"], step_size=0.01, output_interval=0.01)
    assert dte == pytest.approx(reference["mesh.dte"][-1], abs=1e-3 * reference["mesh.dte_pp"][-1])


def test_bad_input_is_refused_with_a_message(gear_pair):
    # Each refusal is fmi2Error with a message that names the variable and the bound; it leaves
    # the instance in the error state (FMI 2.0.4 sec. 2.1.3), where Get* still shows that the
    # refused value was not taken, and fmi2Reset gives the instance back.
    slave = Slave(gear_pair)

    def refused(values, *words):
        name = next(iter(values))
        before = slave.get([name])[0] if initialised[0] else None
        with pytest.raises(FMICallException):
            slave.set(values)
        assert any(all(w in m for w in words) for m in slave.errors()), slave.messages
        if before is not None:
            assert slave.get([name])[0] == before, name
        slave.fmu.reset()

    initialised = [False]
    # fmi2DoStep before initialization.
    with pytest.raises(FMICallException):
        slave.fmu.doStep(0.0, 1e-3)
    assert any("fmi2DoStep is not allowed" in m for m in slave.errors()), slave.messages
    slave.fmu.reset()
    # A negative stiffness parameter names the variable and the bound; an integration method
    # that does not exist, and a negative backlash.
    refused({"pinion_bearing.kx": -1.0e8}, "pinion_bearing.kx", "[1e0, 1e14]")
    refused({"solver.method": 4}, "solver.method", "[1e0, 3e0]")
    refused({"mesh.backlash": -1e-6}, "mesh.backlash")
    slave.initialize()
    initialised[0] = True
    # A NaN input names the variable, and is not taken.
    refused({"output.torque": float("nan")}, "output.torque", "finite")
    slave.initialize()
    # An unknown value reference.
    with pytest.raises(FMICallException):
        slave.fmu.getReal([99999])
    assert any("unknown value reference 99999" in m for m in slave.errors()), slave.messages
    slave.fmu.reset()
    slave.initialize()
    # Nothing was corrupted: the instance steps to the static loaded TE.
    t, y = slave.run(0.01, 1e-3, ["mesh.dte", "mesh.force", "mesh.k_mean"])
    assert y[-1, 0] == pytest.approx(y[-1, 1] / y[-1, 2], rel=0.1)
    slave.close()


def test_backlash_parts_the_teeth_near_resonance(gear_pair):
    # Mesh order 1 on the 6036 Hz mesh mode (19060 rpm), a light load and a large static TE
    # harmonic: without backlash the back flanks take load at times (contact -1), so with 40 um
    # of backlash the teeth part (contact 0).
    values = {"input.speed": 19000 * math.pi / 30, "output.torque": -20.0, "mesh.ste_cos[1]": -2e-6}
    seen = {}
    for backlash in (0.0, 40e-6):
        result = simulate_fmu(gear_pair, start_values={**values, "mesh.backlash": backlash}, stop_time=0.02, step_size=2.5e-5, output_interval=2.5e-5, output=["mesh.contact", "mesh.dte"])
        seen[backlash] = set(np.unique(result["mesh.contact"][len(result) // 2:]))
    assert -1 in seen[0.0], seen
    assert 0 in seen[40e-6], seen
