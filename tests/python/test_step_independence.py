"""A result does not depend on how the master steps: a flanks mesh solves its contact where the
integrator is, and tables that follow the load, the misalignment of tilting gears and ISO/TR
14179-2's friction coefficient are taken on the FMU's own schedule (every 0.5 ms from the
start), not at the master's communication points. Runs at 1 and 5 ms steps against 0.1 ms, at
common times every 5 ms: DTE within 0.3 % and forces within 0.5 % of their p-p."""

import numpy as np
from fmpy import read_model_description, simulate_fmu

from conftest import fmu_path

STEPS = [1e-4, 1e-3, 5e-3]
STOP = 0.05
COMMON = 5e-3


def run(path, step, start_values):
    md = read_model_description(path)
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.name.endswith((".dte", ".force", ".fx", ".fy", ".fz"))]
    result = simulate_fmu(path, stop_time=STOP, step_size=step, output_interval=step, output=outputs, start_values=start_values)
    every = int(round(COMMON / step))
    return outputs, result, result[::every]


def deviations(path, start_values=None):
    """Per output, the largest difference at the common times (every 5 ms) of the runs at 1 and
    5 ms steps against the run at 0.1 ms, over that run's peak-to-peak (or, for a force that
    barely moves, such as a helical pair's axial bearing force, a hundredth of its size)."""
    outputs, fine, fine_common = run(path, STEPS[0], start_values or {})
    out = {}
    for step in STEPS[1:]:
        _, _, coarse = run(path, step, start_values or {})
        assert np.allclose(coarse["time"], fine_common["time"]), (coarse["time"], fine_common["time"])
        for name in outputs:
            pp = max(np.ptp(fine[name]), 0.01 * np.max(np.abs(fine[name])))
            if pp == 0.0:
                continue
            out[(name, step)] = np.max(np.abs(coarse[name] - fine_common[name])) / pp
    return out


def check(deviation):
    for (name, step), d in deviation.items():
        bound = 3e-3 if name.endswith(".dte") else 5e-3
        assert d < bound, f"{name} at {step} s steps: {100 * d:.3f} % of its p-p (bound {100 * bound:.1f} %)"


def test_iso_tr_14179_2_friction_does_not_depend_on_the_masters_step():
    # EvReducer with a 30 mPa s oil on 0.4 um flanks: each mesh's coefficient follows its load.
    values = {f"{m}.{k}": v for m in ("first_contact", "second_contact") for k, v in (("oil_viscosity", 0.03), ("roughness", 4e-7))}
    deviation = deviations(fmu_path("EvReducer"), values)
    check(deviation)
    # Taken on the schedule, the coefficient is the same at every step the master takes: what
    # is left is the integrator's tolerance (each communication point starts it afresh), under
    # 0.1 % of the p-p; taken at the communication points it was 0.18 % of the DTE's and 0.35 %
    # of the mesh force's at 1 ms.
    worst = max(deviation.values())
    assert worst < 1.5e-3, f"{100 * worst:.3f} % of the p-p"


def check_integrators_error(path):
    """A train whose runs at the default tolerance 1e-5 differ between steps by more than the
    bounds only by the integrator's error: at 1e-7 they are within them, and the difference
    shrinks with the tolerance."""
    fine = deviations(path, {"solver.tolerance": 1e-7})
    check(fine)
    coarse = deviations(path, {"solver.tolerance": 1e-5})
    assert max(coarse.values()) > 2.0 * max(fine.values()), (coarse, fine)


def test_a_flanks_mesh_does_not_depend_on_the_masters_step(flank_pair):
    # examples/minimal/flank_pair.toml: tip relief, lead crowning, 8 um misalignment. Its contact
    # is solved where the integrator is; what differs between steps is the integrator's error,
    # which the points of the slices entering and leaving the contact (kinks in the force) make
    # larger than a smooth mesh's: at 1e-5 the runs at 1 ms read 0.5 % of the DTE's p-p and
    # 1.7 % of the force's apart.
    check_integrators_error(flank_pair)


def test_a_tilting_mesh_does_not_depend_on_the_masters_step(tilting_pair):
    # examples/minimal/tilting_pair.toml (contact lines, gears that tilt): at 1e-5 its bearing
    # forces read up to 0.49 % of their p-p apart.
    check_integrators_error(tilting_pair)
