"""A result does not depend on how the master steps: tables that follow the load, the
misalignment of tilting gears and ISO/TR 14179-2's friction coefficient are taken on the FMU's
own schedule (every 0.5 ms from the start), not at the master's communication points. (A flanks
mesh still reads 0.7 % of its DTE's p-p and 2-6 % of its forces' apart at 1 and 5 ms steps, a
difference that grows from rounding in its first 15 ms: the contact between the tables' points
is the next step, and its test comes with it.)"""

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
    5 ms steps against the run at 0.1 ms, over that run's peak-to-peak."""
    outputs, fine, fine_common = run(path, STEPS[0], start_values or {})
    out = {}
    for step in STEPS[1:]:
        _, _, coarse = run(path, step, start_values or {})
        assert np.allclose(coarse["time"], fine_common["time"]), (coarse["time"], fine_common["time"])
        for name in outputs:
            pp = np.ptp(fine[name])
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
