"""Two of our FMUs coupled in a co-simulation: FirstStage (a gearbox whose output port is
torque-driven: torque in, speed out) and SecondStage (a gearbox whose input port is speed-driven:
speed in, the port shaft's torque out). docs/co-simulation.md explains the coupling, its signs
and the communication step it allows; this script is its example and made its tables.

Package the FMUs first (nothing here packages them):

    cargo xtask fmu --config examples/cosimulation/FirstStage.toml \\
        --config examples/cosimulation/SecondStage.toml \\
        --config examples/cosimulation/TwoStageReference.toml

then, with the project's virtual environment:

    .venv/bin/python examples/cosimulation/two_fmus.py                      # couple at 0.05 ms, print the steady result
    .venv/bin/python examples/cosimulation/two_fmus.py --reference          # and compare with the single-FMU reference
    .venv/bin/python examples/cosimulation/two_fmus.py --steps 0.05,0.1,0.2,0.5,1,2,5   # error against step (ms)

The coupling: libcosim's fixed-step algorithm (both FMUs step over the same interval, then the
outputs go to the inputs: a Jacobi scheme) with the connections of an OSP system structure,

    FirstStage.output.speed   ->  SecondStage.input.speed
    SecondStage.input.torque  ->  x (-1)  ->  FirstStage.output.torque

the second through a LinearTransformation of factor -1: the torque the quill shaft applies to
the second stage's pinion is the reaction on the first stage's flange. `--algorithm ports`
makes the same coupling in one line, a VariableGroupConnection of the two ports' OSP groups
(the <modelName>_OspModelDescription.xml that `cargo xtask fmu` writes beside each FMU), in
which SecondStage offers input.reaction_torque, the torque with its sign for FirstStage. `--algorithm
gauss-seidel` steps the two in sequence instead (first stage, then the second stage with the
first stage's new speed) on fmpy, for the comparison in the guide: libcosim's fixed-step
algorithm has no sequential mode. `--algorithm jacobi-ramped` steps them in parallel on fmpy
and ramps each input over the step with the other FMU's output derivative.
"""

import argparse
import math
import pathlib
import shutil
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = ROOT / "build"

# The coupling ports, and the other port of each FMU.
FIRST_COUPLING, FIRST_DRIVE = "output", "input"  # torque-driven flange; speed-driven motor
SECOND_COUPLING, SECOND_LOAD = "input", "output"  # speed-driven quill shaft; torque-driven load
Z = {"pinion": 19, "wheel": 51, "pinion2": 23, "ring": 83}
RATIO = Z["wheel"] / Z["pinion"] * Z["ring"] / Z["pinion2"]  # 9.687, motor to differential

# What each FMU reports at every communication point, and the same quantity's name in the
# single-FMU reference TwoStageReference (whose coupling flange is the gear `flange`).
# The first entry of each is the coupling variable; the inputs the master does not connect
# (motor speed, load torque) are read back as they are.
FIRST_OUTPUTS = {"output.speed": "flange.speed", "input.speed": None, "input.torque": "input.torque", "first_contact.dte": "first_contact.dte"}
SECOND_OUTPUTS = {"input.torque": None, "output.speed": "output.speed", "output.torque": None, "second_contact.dte": "second_contact.dte"}

# The settings the coupling study varies, with the reference's parameters that must follow them.
J_PINION2 = 6.745035316615807e-4  # kg m^2, SecondStage pinion2.inertia (derived from its blank)


def settings(coupling_k=None, coupling_damping=None, flange_inertia=None, stub_damping=None):
    """Parameters of FirstStage, SecondStage and the reference for a quill-shaft stiffness
    (N m/rad), its damping ratio, a flange inertia (kg m^2) and the damping ratio of the
    first stage's stub shaft to the flange; None keeps the file's value."""
    first, second, reference = {}, {}, {}
    if stub_damping is not None:
        # A torque-driven port's damper and a shaft's take the same J_eq: the same ratio.
        first["output.shaft_damping_ratio"] = stub_damping
        reference["stub_shaft.damping_ratio"] = stub_damping
    if flange_inertia is not None:
        first["output.inertia"] = flange_inertia
        reference["flange.inertia"] = flange_inertia
    if coupling_k is not None:
        second["input.shaft_k"] = coupling_k
        reference["quill_shaft.k"] = coupling_k
    if coupling_damping is not None or flange_inertia is not None:
        # The port's damper 2 zeta sqrt(k J_pinion2) is the shaft's 2 zeta' sqrt(k J_eq).
        zeta = 0.01 if coupling_damping is None else coupling_damping
        j_flange = 0.02 if flange_inertia is None else flange_inertia
        second["input.shaft_damping_ratio"] = zeta
        reference["quill_shaft.damping_ratio"] = min(1.0, zeta * math.sqrt(1 + J_PINION2 / j_flange))
    return first, second, reference


def steps_to(stop, step):
    """Whole communication steps up to `stop` (never past it)."""
    return int(math.floor(stop / step + 1e-9))


class Result:
    """The coupled run at its communication points: `t`, a column per output (`first[name]`,
    `second[name]`), `error`, the message that ended it early (None if it ran to the end), and
    the FMUs' warnings (on fmpy; libcosim keeps them in its own log)."""

    def __init__(self, t, first, second, error, warnings=()):
        self.t, self.first, self.second, self.error, self.warnings = t, first, second, error, list(warnings)


# An OSP system structure of the two FMUs around its functions and connections.
OSP = """<?xml version="1.0" encoding="utf-8"?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <BaseStepSize>{{step!r}}</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="first" source="{{first}}"/>
    <Simulator name="second" source="{{second}}"/>
  </Simulators>
{}</OspSystemStructure>
"""

# Variable by variable: the speed across, the torque through a factor -1.
BY_VARIABLES = OSP.format("""  <Functions>
    <LinearTransformation name="reaction" factor="-1" offset="0"/>
  </Functions>
  <Connections>
    <VariableConnection>
      <Variable simulator="first" name="{fc}.speed"/>
      <Variable simulator="second" name="{sc}.speed"/>
    </VariableConnection>
    <SignalConnection>
      <Variable simulator="second" name="{sc}.torque"/>
      <Signal function="reaction" name="in"/>
    </SignalConnection>
    <SignalConnection>
      <Variable simulator="first" name="{fc}.torque"/>
      <Signal function="reaction" name="out"/>
    </SignalConnection>
  </Connections>
""")

# The same coupling as one connection of the two ports' OSP variable groups: libcosim pairs
# FirstStage's output.torque (in) with SecondStage's input.reaction_torque (out) and the speeds.
BY_PORTS = OSP.format("""  <Connections>
    <VariableGroupConnection>
      <VariableGroup simulator="first" name="{fc}"/>
      <VariableGroup simulator="second" name="{sc}"/>
    </VariableGroupConnection>
  </Connections>
""")


def couple_libcosim(first_fmu, second_fmu, step, stop, first_params=None, second_params=None, by_ports=False):
    """Runs the pair in libcosim's fixed-step (Jacobi) algorithm at communication step `step`
    (s) to `stop` (s); parameters are set as initial values before initialisation. by_ports:
    connected by the ports' OSP variable groups instead of variable by variable."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy._internal import get_last_error_message

    log_output_level(CosimLogLevel.FATAL)  # the FMU's own messages come back as the step's error
    folder = tempfile.mkdtemp(prefix="two_fmus_")
    try:
        text = (BY_PORTS if by_ports else BY_VARIABLES).format(step=step, first=pathlib.Path(first_fmu).resolve().as_uri(), second=pathlib.Path(second_fmu).resolve().as_uri(), fc=FIRST_COUPLING, sc=SECOND_COUPLING)
        (pathlib.Path(folder) / "OspSystemStructure.xml").write_text(text)
        execution = CosimExecution.from_osp_config_file(osp_path=folder)
        first = execution.slave_index_from_instance_name("first")
        second = execution.slave_index_from_instance_name("second")
        refs = [{v.name.decode(): v.reference for v in execution.slave_variables(i)} for i in (first, second)]
        for index, ref, values in ((first, refs[0], first_params), (second, refs[1], second_params)):
            for name, value in (values or {}).items():
                execution.real_initial_value(index, ref[name], float(value))
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer)
        wanted = [[ref[n] for n in names] for ref, names in zip(refs, (FIRST_OUTPUTS, SECOND_OUTPUTS))]
        n = steps_to(stop, step)
        rows, error = [], None
        for i in range(n):
            if not execution.step():
                error = f"t = {i * step:.6g} s: {get_last_error_message()}"
                break
            rows.append([(i + 1) * step, *observer.last_real_values(first, wanted[0]), *observer.last_real_values(second, wanted[1])])
        del execution
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    return to_result(rows, error)


def to_result(rows, error, warnings=()):
    rows = np.array(rows).reshape(-1, 1 + len(FIRST_OUTPUTS) + len(SECOND_OUTPUTS))
    k = len(FIRST_OUTPUTS)
    first = {name: rows[:, 1 + j] for j, name in enumerate(FIRST_OUTPUTS)}
    second = {name: rows[:, 1 + k + j] for j, name in enumerate(SECOND_OUTPUTS)}
    return Result(rows[:, 0], first, second, error, warnings)


# fmpy's native logger proxy keeps the last logger it was given in one global, through which
# every instance logs: one logger for all, routed by the componentEnvironment the FMU passes back.
_MESSAGES = {}


def _log(environment, _name, status, _category, message):
    _MESSAGES.get(environment, []).append((status, message.decode()))


class FmpySlave:
    """One FMU instance on fmpy, stepped by hand, its warnings and errors kept."""

    def __init__(self, path, name):
        from ctypes import byref

        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
        from fmpy.logging import addLoggerProxy

        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.dir = extract(path)
        self.messages = []
        _MESSAGES[id(self)] = self.messages
        if not hasattr(FmpySlave, "logger"):
            FmpySlave.logger = fmi2CallbackLoggerTYPE(_log)
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = FmpySlave.logger
        callbacks.componentEnvironment = id(self)
        addLoggerProxy(byref(callbacks))
        self._callbacks = callbacks
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.dir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(callbacks=callbacks)

    @property
    def errors(self):
        return [m for status, m in self.messages if status >= 3]

    @property
    def warnings(self):
        return [m for status, m in self.messages if status == 1]

    def set(self, values):
        if values:
            self.fmu.setReal([self.vr[n] for n in values], [float(v) for v in values.values()])

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def initialize(self, values=None):
        self.fmu.setupExperiment(startTime=0.0)
        self.set(values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()
        _MESSAGES.pop(id(self), None)
        shutil.rmtree(self.dir, ignore_errors=True)


def couple_fmpy(first_fmu, second_fmu, step, stop, first_params=None, second_params=None, sequential=True, ramped=False):
    """The same coupling on fmpy. sequential: Gauss-Seidel, the first stage with the latest
    torque, then the second stage with the first stage's new speed. Otherwise both step with the
    values of the step's start (Jacobi, as libcosim), and with `ramped` each input also gets the
    other FMU's first-order output derivative (fmi2GetRealOutputDerivatives to
    fmi2SetRealInputDerivatives): the input then ramps over the step instead of holding."""
    a, b = FmpySlave(first_fmu, "first"), FmpySlave(second_fmu, "second")
    a_speed, a_torque = a.vr[f"{FIRST_COUPLING}.speed"], a.vr[f"{FIRST_COUPLING}.torque"]
    b_speed, b_torque = b.vr[f"{SECOND_COUPLING}.speed"], b.vr[f"{SECOND_COUPLING}.torque"]
    rows, error = [], None
    try:
        a.initialize(first_params)
        b.initialize(second_params)
        speed, torque = a.fmu.getReal([a_speed])[0], b.fmu.getReal([b_torque])[0]
        speed_rate = torque_rate = 0.0
        for i in range(steps_to(stop, step)):
            t = i * step
            try:
                a.fmu.setReal([a_torque], [-torque])
                if ramped:
                    a.fmu.setRealInputDerivatives([a_torque], [1], [-torque_rate])
                a.fmu.doStep(t, step)
                ya = a.get(list(FIRST_OUTPUTS))
                if sequential:
                    speed = ya[0]
                b.fmu.setReal([b_speed], [speed])
                if ramped:
                    b.fmu.setRealInputDerivatives([b_speed], [1], [speed_rate])
                b.fmu.doStep(t, step)
                yb = b.get(list(SECOND_OUTPUTS))
            except Exception as e:  # fmpy raises on fmi2Error; the FMU's message says why
                error = f"t = {t:.6g} s: " + ((a.errors + b.errors) or [str(e)])[-1]
                break
            speed, torque = ya[0], yb[0]
            if ramped:
                speed_rate = a.fmu.getRealOutputDerivatives([a_speed], [1])[0]
                torque_rate = b.fmu.getRealOutputDerivatives([b_torque], [1])[0]
            rows.append([t + step, *ya, *yb])
    finally:
        warnings = a.warnings + b.warnings
        a.close()
        b.close()
    return to_result(rows, error, warnings)


def reference_run(reference_fmu, first_fmu, step, stop, reference_params=None, first_params=None):
    """The single-FMU reference at communication step `step`. Its second mesh's phase is set to
    what the coupled pair has: SecondStage counts its pinion's angle from its port node, which
    starts at 0, while in one train the flange starts at the static twist of everything before
    it (FirstStage's output.angle after initialisation), z_pinion2 times that in mesh phase."""
    a = FmpySlave(first_fmu, "first")
    try:
        a.initialize(first_params)
        flange_angle = a.get([f"{FIRST_COUPLING}.angle"])[0]
    finally:
        a.close()
    values = {"second_contact.phase": -Z["pinion2"] * flange_angle, **(reference_params or {})}
    names = [n for n in list(FIRST_OUTPUTS.values()) + list(SECOND_OUTPUTS.values()) if n]
    r = FmpySlave(reference_fmu, "reference")
    try:
        r.initialize(values)
        rows = [[0.0, *r.get(names)]]
        for i in range(steps_to(stop, step)):
            r.fmu.doStep(i * step, step)
            rows.append([(i + 1) * step, *r.get(names)])
    finally:
        r.close()
    rows = np.array(rows)
    return rows[:, 0], {n: rows[:, 1 + j] for j, n in enumerate(names)}


def steady(result, t_from):
    """Means over the steady part of a coupled run (from t_from on)."""
    w = result.t >= t_from - 1e-12
    return {
        "motor torque": result.first["input.torque"][w].mean(),
        "flange speed": result.first["output.speed"][w].mean(),
        "quill shaft torque": result.second["input.torque"][w].mean(),
        "output speed": result.second["output.speed"][w].mean(),
        "motor speed": result.first["input.speed"][w].mean(),
        "load torque": result.second["output.torque"][w].mean(),
        "first_contact.dte": result.first["first_contact.dte"][w],
        "second_contact.dte": result.second["second_contact.dte"][w],
    }


def compare(result, t_ref, ref, t_from):
    """Largest differences from the reference after t_from at the coupled run's communication
    points: output speed and motor torque as fractions of their means, each DTE as a fraction
    of its reference peak-to-peak. NaN where the run ended before t_from."""
    step_ref = t_ref[1] - t_ref[0]
    idx = np.rint(result.t / step_ref).astype(int)
    if len(idx) and (np.max(np.abs(idx * step_ref - result.t)) > 1e-9 or idx[-1] >= len(t_ref)):
        raise ValueError("the reference step must divide the communication step")
    w = result.t >= t_from - 1e-12
    tail = t_ref >= t_from - 1e-12
    out = {}
    for label, series, name, scale in (
        ("output speed", result.second["output.speed"], "output.speed", lambda x: abs(x.mean())),
        ("motor torque", result.first["input.torque"], "input.torque", lambda x: abs(x.mean())),
        ("first_contact.dte", result.first["first_contact.dte"], "first_contact.dte", np.ptp),
        ("second_contact.dte", result.second["second_contact.dte"], "second_contact.dte", np.ptp),
    ):
        out[label] = float(np.max(np.abs(series[w] - ref[name][idx[w]])) / scale(ref[name][tail])) if w.any() else float("nan")
    return out


def growth_rate(result, t_ref, ref, t_from):
    """Growth rate (1/s) of the coupled run's departure from the reference: the slope of the
    logarithm of the largest flange-speed difference in windows after t_from (50 ms, or a
    tenth of the run when that is shorter).
    About 0 (or below) for a coupling that holds: the error a step of this length makes stays
    as it is. Above 0 for one that feeds energy in: the error grows by e every 1/rate seconds,
    however small it still is. NaN for a run too short to tell."""
    step_ref = t_ref[1] - t_ref[0]
    idx = np.rint(result.t / step_ref).astype(int)
    d = np.abs(result.first["output.speed"] - ref["flange.speed"][idx])
    t = result.t
    if not len(t):
        return float("nan")
    window = min(0.05, (t[-1] - t_from) / 10)
    edges = np.arange(t_from, t[-1] + 1e-12, window) if window > 0 else []
    mids, logs = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        seg = d[(t >= a) & (t < b)]
        if len(seg) and seg.max() > 0:
            mids.append(0.5 * (a + b))
            logs.append(math.log(seg.max()))
    if len(mids) < 4:
        return float("nan")
    return float(np.polyfit(mids, logs, 1)[0])


ALGORITHMS = {
    "jacobi": couple_libcosim,
    "ports": lambda *a, **k: couple_libcosim(*a, **k, by_ports=True),
    "jacobi-fmpy": lambda *a, **k: couple_fmpy(*a, **k, sequential=False),
    "gauss-seidel": lambda *a, **k: couple_fmpy(*a, **k, sequential=True),
    "jacobi-ramped": lambda *a, **k: couple_fmpy(*a, **k, sequential=False, ramped=True),
}


def couple(algorithm, *args, **kwargs):
    return ALGORITHMS[algorithm](*args, **kwargs)


def report_steady(result, t_from, step, algorithm):
    print(f"FirstStage + SecondStage, {algorithm} coupling at {step * 1e3:g} ms to {result.t[-1] if len(result.t) else 0:g} s")
    for w in result.warnings:
        print(f"  warning: {w}")
    if result.error:
        print(f"  the run ended early: {result.error}")
        return
    s = steady(result, t_from)
    rpm = 30 / math.pi
    print(f"  steady means from {t_from:g} s on:")
    print(f"    motor torque (FirstStage input.torque)          {s['motor torque']:10.3f} N m")
    print(f"    flange speed (FirstStage output.speed)          {s['flange speed'] * rpm:10.3f} rpm")
    print(f"    quill shaft torque (SecondStage input.torque)   {s['quill shaft torque']:10.3f} N m  (FirstStage output.torque = {-s['quill shaft torque']:.3f} N m)")
    print(f"    output speed (SecondStage output.speed)         {s['output speed'] * rpm:10.3f} rpm")
    print(f"    load torque (SecondStage output.torque)         {s['load torque']:10.3f} N m")
    print(f"  torque ratio -load / motor torque = {-s['load torque'] / s['motor torque']:.5f}   (teeth (51/19)(83/23) = {RATIO:.5f})")
    print(f"  speed ratio motor / output = {s['motor speed'] / s['output speed']:.5f}, flange / output = {s['flange speed'] / s['output speed']:.6f} (83/23 = {Z['ring'] / Z['pinion2']:.6f})")
    for mesh in ("first_contact.dte", "second_contact.dte"):
        d = s[mesh]
        print(f"  {mesh}: mean {d.mean() * 1e6:.4f} um, peak-to-peak {np.ptp(d) * 1e6:.4f} um")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("first", nargs="?", default=str(BUILD / "FirstStage.fmu"), help="FMU with the torque-driven coupling port `output` (default build/FirstStage.fmu)")
    p.add_argument("second", nargs="?", default=str(BUILD / "SecondStage.fmu"), help="FMU with the speed-driven coupling port `input` (default build/SecondStage.fmu)")
    p.add_argument("--step", type=float, default=0.05, help="communication step, ms (default 0.05: below the largest step that holds with libcosim, 0.07 to 0.1 ms)")
    p.add_argument("--stop", type=float, default=0.2, help="end time, s (default 0.2)")
    p.add_argument("--from", dest="t_from", type=float, default=0.02, help="start of the steady part and of the comparison, s (default 0.02)")
    p.add_argument("--algorithm", choices=list(ALGORITHMS), default="jacobi", help="jacobi: libcosim's fixed-step algorithm (default); ports: the same, connected by the ports' OSP variable groups; jacobi-fmpy: the same exchange on fmpy, with the FMUs' warnings; gauss-seidel: in sequence, on fmpy; jacobi-ramped: in parallel on fmpy, each input ramped with the other FMU's output derivative")
    p.add_argument("--reference", nargs="?", const=str(BUILD / "TwoStageReference.fmu"), help="compare with this single-FMU reference (default build/TwoStageReference.fmu)")
    p.add_argument("--steps", help="comma-separated communication steps, ms: a table of the error against the reference at each")
    p.add_argument("--coupling-k", type=float, help="quill shaft stiffness, N m/rad (SecondStage input.shaft_k; default the file's 2e4)")
    p.add_argument("--coupling-damping", type=float, help="its damping ratio (SecondStage input.shaft_damping_ratio; default 0.01)")
    p.add_argument("--flange-inertia", type=float, help="flange inertia, kg m^2 (FirstStage output.inertia; default 0.02)")
    p.add_argument("--stub-damping", type=float, help="damping ratio of the stub shaft to the flange (FirstStage output.shaft_damping_ratio; default 0.01)")
    args = p.parse_args(argv)
    first_params, second_params, reference_params = settings(args.coupling_k, args.coupling_damping, args.flange_inertia, args.stub_damping)
    if args.steps and not args.reference:
        args.reference = str(BUILD / "TwoStageReference.fmu")
    for path in (args.first, args.second, args.reference):
        if path and not pathlib.Path(path).exists():
            sys.exit(f"{path} is missing: package it first (cargo xtask fmu --config examples/cosimulation/<name>.toml)")
    if not args.steps:
        result = couple(args.algorithm, args.first, args.second, args.step * 1e-3, args.stop, first_params, second_params)
        report_steady(result, args.t_from, args.step * 1e-3, args.algorithm)
        if args.reference:
            t_ref, ref = reference_run(args.reference, args.first, args.step * 1e-3, args.stop, reference_params, first_params)
            e = compare(result, t_ref, ref, args.t_from)
            print("  largest difference from the single-FMU reference: " + ", ".join(f"{k} {v:.2e}" for k, v in e.items()))
            print("  (speed and torque as fractions of their means, DTE as fractions of its peak-to-peak)")
        return
    steps = [float(s) * 1e-3 for s in args.steps.split(",")]
    reference = args.reference
    t_ref, ref = reference_run(reference, args.first, min(steps), args.stop, reference_params, first_params)
    print(f"{args.algorithm} coupling to {args.stop:g} s against {pathlib.Path(reference).name}, differences after {args.t_from:g} s")
    print("| step, ms | output speed | motor torque | DTE first_contact, of p-p | DTE second_contact, of p-p | growth rate, 1/s | end |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for h in steps:
        result = couple(args.algorithm, args.first, args.second, h, args.stop, first_params, second_params)
        e = compare(result, t_ref, ref, args.t_from)
        g = growth_rate(result, t_ref, ref, args.t_from) if not result.error else float("nan")
        end = "ran to the end" if not result.error else "fmi2Error " + result.error.split(":")[0]
        cells = " | ".join("-" if math.isnan(v) else f"{v:.1e}" for v in e.values())
        print(f"| {h * 1e3:g} | {cells} | {'-' if math.isnan(g) else f'{g:+.2f}'} | {end} |", flush=True)


if __name__ == "__main__":
    main()
