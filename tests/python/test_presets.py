"""Every preset through real masters, and the trends of the source papers (docs/references.md): torque balance and
kinematics, [Rashidi & Krantz 1992]'s shaft-angle and mesh-phase studies (Tables I and II), [Nilsson 2013]'s mesh
frequencies in the DTE spectrum."""

import math
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import ROOT, Slave, fmu_path

sys.path.insert(0, str(ROOT / "examples"))
import studies  # noqa: E402

PRESETS = ["GearPair", "EvReducer", "SplitTorque", "DoubleInputSplit", "FaceGearSplit", "AutomaticD4"]


def d4_ratio():
    """Engine over wheel speed of AutomaticD4 from its tooth counts: Willis' equation
    z_s (w_s - w_c) + z_r (w_r - w_c) = 0 for P1 (S1, R1, H1), P2 (G7 = S2, G8 = R2, H2) and P3
    (G1 = S3, H2 = R3, C2: R2 = H3), z_a w_a + z_b w_b = 0 for G47, G58, G61, G211, with
    C3: G5 = G4 = R1, C4: G6 = S1, H3 = G2 (the preset file's header)."""
    unknowns = ["H1", "S1", "R1", "S2", "R2", "H2", "S3", "G11"]
    col = {n: i for i, n in enumerate(unknowns)}
    rows, rhs = [], []

    def equation(terms, value=0.0):
        row = np.zeros(len(unknowns))
        for name, z in terms:
            row[col[name]] += z
        rows.append(row)
        rhs.append(value)

    equation([("H1", 1)], 1.0)
    for sun, ring, carrier, zs, zr in [("S1", "R1", "H1", 30, 66), ("S2", "R2", "H2", 30, 66), ("S3", "H2", "R2", 36, 72)]:
        equation([(sun, zs), (ring, zr), (carrier, -(zs + zr))])
    for a, b, za, zb in [("R1", "S2", 60, 40), ("R1", "R2", 40, 60), ("S1", "S3", 45, 55), ("R2", "G11", 23, 83)]:
        equation([(a, za), (b, zb)])
    w = np.linalg.solve(np.array(rows), np.array(rhs))
    return 1.0 / w[col["G11"]]
# Overall ratio (input speed over output speed) from the tooth counts of each preset file.
RATIOS = {
    "GearPair": 51 / 19,
    "EvReducer": (51 / 19) * (83 / 23),
    "SplitTorque": (106 / 28) * (160 / 30),
    "DoubleInputSplit": (98 / 31) * (215 / 23),
    "FaceGearSplit": (100 / 25) * (60 / 27) * (100 / 25),
    "AutomaticD4": d4_ratio(),
}
# (speed-driven input ports, torque-driven output port)
PORTS = {
    "GearPair": (["input"], "output"),
    "EvReducer": (["input"], "output"),
    "SplitTorque": (["input"], "output"),
    "DoubleInputSplit": (["right_input", "left_input"], "rotor"),
    "FaceGearSplit": (["input"], "output_shaft"),
    "AutomaticD4": (["engine"], "wheels"),
}


@pytest.mark.parametrize("name", PRESETS)
def test_preset_validates_and_runs_with_fmpy(name):
    path = fmu_path(name)
    assert validate_fmu(path) == []
    result = simulate_fmu(path)
    assert all(np.all(np.isfinite(result[n].astype(float))) for n in result.dtype.names)


@pytest.mark.parametrize("name", PRESETS)
def test_preset_runs_with_libcosimpy(name):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    execution = CosimExecution.from_step_size(step_size=int(1e-3 * 1e9))
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path(name), instance_name=name.lower()))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    variables = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    assert execution.simulate_until(target_time=int(0.01 * 1e9))
    forces = [variables[n] for n in variables if n.endswith(".force")]
    values = observer.last_real_values(index, forces)
    assert all(math.isfinite(v) and v > 0 for v in values), values


@pytest.mark.parametrize("name", PRESETS)
def test_torque_balance_and_kinematics_at_steady_state(name):
    inputs, output = PORTS[name]
    slave = Slave(fmu_path(name))
    slave.initialize()
    names = [f"{p}.torque" for p in inputs] + [f"{inputs[0]}.angle", f"{output}.angle", f"{output}.torque"]
    t, y = slave.run(0.1, 1e-4, names)
    slave.close()
    window = t >= 0.02
    input_torque = sum(y[window, i].mean() for i in range(len(inputs)))
    load = -y[-1, -1]
    assert input_torque * RATIOS[name] == pytest.approx(load, rel=0.005)
    # The slope of output angle over input angle: the residual torsional ringing of the load
    # averages out over its periods. FaceGearSplit's load keeps a forced speed ripple of 0.4 %
    # near 85 Hz (its rectangular meshes' combination tones at its 87 Hz load mode), which
    # leaves 1.4e-6 in the slope over these 0.08 s; a wrong tooth count would leave 1e-2.
    slope = np.polyfit(y[window, -3] - y[window, -3][0], y[window, -2] - y[window, -2][0], 1)[0]
    assert abs(slope * RATIOS[name] - 1) < 5e-6


def split_torque_orbits(start_values, duration=0.04):
    """Maximum lateral orbit radius of every shaft and maximum dynamic TE (about its mean) of
    every mesh over the last half of a run, as [Rashidi & Krantz 1992] Tables I and II report them."""
    path = fmu_path("SplitTorque")
    bodies = ["compound_1_helix", "compound_2_helix", "pinion", "bull"]
    meshes = ["pinion_compound_1", "pinion_compound_2", "compound_1_bull", "compound_2_bull"]
    outputs = [f"{b}.{a}" for b in bodies for a in "xyz"] + [f"{m}.dte" for m in meshes]
    values = {k: math.radians(v) for k, v in start_values.items()}
    r = simulate_fmu(path, start_values=values, stop_time=duration, step_size=2e-5, output_interval=2e-5, output=outputs)
    tail = r["time"] >= duration / 2
    orbit = {}
    for b in bodies:
        x = r[f"{b}.x"][tail] - r[f"{b}.x"][tail].mean()
        y = r[f"{b}.y"][tail] - r[f"{b}.y"][tail].mean()
        orbit[b] = float(np.max(np.hypot(x, y)))
    axial = {b: float(np.ptp(r[f"{b}.z"][tail])) for b in bodies[:3]}
    dte = {m: float(np.max(np.abs(r[f"{m}.dte"][tail] - r[f"{m}.dte"][tail].mean()))) for m in meshes}
    return orbit, axial, dte


TABLE_I = [(93.7, 50.0, 120.0), (68.2, 57.3, 166.2), (61.1, 57.8, 180.0)]
TABLE_II = [0.0, 3.6, 36.0, 90.0, 180.0]


def test_rashidi_krantz_shaft_angles_and_mesh_phase():
    rows = []
    pinion = []
    for a1, a2, ap in TABLE_I:
        orbit, axial, dte = split_torque_orbits({"alpha_1": a1, "alpha_2": a2, "alpha_p": ap, "mesh_phase_difference": 0.0})
        pinion.append(orbit["pinion"])
        rows.append(("I", f"alpha_1 {a1} alpha_2 {a2} alpha_p {ap}", orbit, axial, dte))
    phase_pinion = []
    for phase in TABLE_II:
        orbit, axial, dte = split_torque_orbits({"mesh_phase_difference": phase})
        phase_pinion.append(orbit["pinion"])
        rows.append(("II", f"mesh phase difference {phase}", orbit, axial, dte))
    report = ROOT / "build" / "SplitTorque_tables_I_II.txt"
    with report.open("w") as f:
        f.write("SplitTorque against [Rashidi & Krantz 1992] Tables I and II (orbit radii and DTE in m; the paper's are dimensionless)\n")
        f.write("table | case | orbit c1 c2 pinion bull | axial p-p c1 c2 pinion | max DTE p-c1 p-c2 c1-bull c2-bull\n")
        for table, case, orbit, axial, dte in rows:
            f.write(f"{table} | {case} | " + " ".join(f"{v:.3e}" for v in orbit.values()) + " | "
                    + " ".join(f"{v:.3e}" for v in axial.values()) + " | " + " ".join(f"{v:.3e}" for v in dte.values()) + "\n")
    # Table I(a): the pinion orbit vanishes with the pinion between the compound gears.
    assert pinion[2] * 100 < pinion[0], pinion
    assert pinion[0] > pinion[1] > pinion[2], pinion
    # Table II(a): the pinion orbit grows as the helical meshes go out of phase.
    assert phase_pinion[-1] > phase_pinion[0], phase_pinion


@pytest.mark.parametrize("rpm", [3000.0, 6000.0, 9000.0])
def test_nilsson_dte_spectrum_peaks_at_the_mesh_frequencies(rpm):
    step = 5e-5
    slave = Slave(fmu_path("EvReducer"))
    slave.initialize({"input.speed": rpm * math.pi / 30, "output.torque": -1530.5})
    slave.run(0.02, 1e-3, ["first_contact.dte"])
    t, y = slave.run(0.02 + 0.2, step, ["first_contact.dte", "second_contact.dte"])
    slave.close()
    mesh_frequency = {"first_contact": 19 * rpm / 60, "second_contact": 23 * (19 / 51) * rpm / 60}
    for column, mesh in enumerate(mesh_frequency):
        signal = y[1:, column] - y[1:, column].mean()
        spectrum = np.abs(np.fft.rfft(signal))
        frequencies = np.fft.rfftfreq(len(signal), step)
        bin_width = frequencies[1]
        peak = frequencies[np.argmax(spectrum[1:]) + 1]
        harmonics = mesh_frequency[mesh] * np.arange(1, 5)
        assert np.min(np.abs(harmonics - peak)) <= bin_width, f"{mesh} at {rpm} rpm: peak {peak} Hz, mesh harmonics {harmonics}"


@pytest.mark.parametrize("name", ["GearPair", "EvReducer"])
def test_fmu_agrees_with_the_independent_scipy_peer(name):
    """The bench's peer (xtask/scripts/scipy_peer.py) assembles the equations in numpy from the
    gear-train file and integrates them with scipy; at tight tolerances both give one DTE."""
    import subprocess

    path = fmu_path(name)
    out = subprocess.run([sys.executable, str(ROOT / "xtask/scripts/scipy_peer.py"), path, "0.03", "1e-10"], capture_output=True, text=True, check=True).stdout
    peer = np.array([[float(x) for x in line.split(",")] for line in out.splitlines()[2:]])
    meshes = [v.name for v in read_model_description(path).modelVariables if v.name.endswith(".dte")]
    result = simulate_fmu(path, stop_time=0.03, step_size=1e-3, output_interval=1e-3, output=meshes, start_values={"solver.tolerance": 1e-10})
    for j, mesh in enumerate(meshes):
        dte = result[mesh][1:]
        assert np.max(np.abs(dte - peer[:, j])) < 1e-6 * np.ptp(dte), mesh


def test_planetary_example_through_fmpy_and_libcosimpy():
    # examples/planetary_set: ring braked, carrier driven. Willis: the sun turns at
    # 1 + z_r / z_s = 4 times the carrier; the three planets share the sun's load equally; the
    # modes come in Lin and Parker's simple and double frequencies.
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    path = fmu_path("PlanetarySet")
    assert validate_fmu(path) == []
    meshes = [f"set.sun_planet[{n}].force" for n in (1, 2, 3)]
    r = simulate_fmu(path, stop_time=0.05, output_interval=1e-4, output=["carrier.speed", "sun.speed", "ring.speed"] + meshes)
    tail = r["time"] > 0.02
    assert np.mean(r["sun.speed"][tail]) / np.mean(r["carrier.speed"][tail]) == pytest.approx(4.0, rel=1e-6)
    assert np.max(np.abs(r["ring.speed"][tail])) < 1e-3 * np.mean(r["carrier.speed"][tail])
    forces = [np.mean(r[m][tail]) for m in meshes]
    assert max(forces) - min(forces) < 1e-6 * forces[0] and forces[0] > 0
    execution = CosimExecution.from_step_size(step_size=int(1e-4 * 1e9))
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name="planetary"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    variables = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    assert execution.simulate_until(target_time=int(0.01 * 1e9))
    modes = observer.last_real_values(index, [variables[f"mode[{n}].frequency"] for n in range(1, 20)])
    pairs = sum(1 for a, b in zip(modes, modes[1:]) if abs(a - b) < 1e-7 * b)
    assert pairs == 6, modes



def test_jin_stiffer_compound_shafts_unbalance_the_split_and_confluence_stages():
    # [Jin et al. 2018] sec. 4.2, Fig. 5: as the compound gear shafts K_ijsjh stiffen, the split-torque
    # and confluence stages share their load worse. Their load sharing comes from the lateral
    # micro-displacements of the gear centres (the two sides turn alike but are mirrored in
    # layout); a stiffer shaft leaves less torsional give to even them out. A compound gear passes
    # its spur's torque to its pinion, so each side's split and confluence stages share alike.
    stiffnesses = [5e4, 2e5, 1e6, 2e6]
    fmu = fmu_path("FaceGearSplit")
    rows = studies.compound_shaft_study(fmu, stiffnesses, progress=False)
    # [Jin et al. 2018] also finds the input stage improving; here it does not (see the note in the
    # preset file): the same load-proportional mismatch over a stiffer loop. What [Jin et al. 2018] gives
    # as the cause, the flexibility of the split-torque shafts K_ifp, does even it out.
    stiff_compound = {s: 2e6 for s in studies.FGS_COMPOUND_SHAFTS}
    soft, _ = studies.stage_shares(fmu, {**stiff_compound, **{s: 5e4 for s in studies.FGS_SPLIT_SHAFTS}}, stop_time=0.0)
    stiff, _ = studies.stage_shares(fmu, {**stiff_compound, **{s: 5e6 for s in studies.FGS_SPLIT_SHAFTS}}, stop_time=0.0)
    report = ROOT / "build" / "FaceGearSplit_load_sharing.txt"
    stages = list(rows[stiffnesses[0]][0])
    with report.open("w") as f:
        f.write("FaceGearSplit against [Jin et al. 2018] Fig. 5: load sharing N max F / sum F per stage (static start | mean over 0.03-0.06 s)\n")
        f.write("compound shaft k (N m/rad)  " + "  ".join(f"{s:>22}" for s in stages) + "\n")
        for k, (static, mean) in rows.items():
            f.write(f"{k:26.3g}  " + "  ".join(f"{static[s]:10.5f} | {mean[s]:9.5f}" for s in stages) + "\n")
        f.write(f"input stage at compound k 2e6, split-torque shafts 5e4 / 5e6: {soft['input_stage']:.5f} / {stiff['input_stage']:.5f}\n")
    for side in ("right", "left"):
        for stage in (f"{side}_split", f"{side}_confluence"):
            for which in (0, 1):
                values = [rows[k][which][stage] for k in stiffnesses]
                assert all(b > a for a, b in zip(values, values[1:])), (stage, which, values)
            assert rows[stiffnesses[-1]][0][stage] > rows[stiffnesses[0]][0][stage] + 0.05, stage
        for k in stiffnesses:
            assert rows[k][0][f"{side}_split"] == pytest.approx(rows[k][0][f"{side}_confluence"], rel=1e-9)
    assert soft["input_stage"] - 1 < 0.5 * (stiff["input_stage"] - 1), (soft, stiff)
