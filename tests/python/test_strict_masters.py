"""What a strict FMI master asks (OMSimulator ends a run on any status but fmi2OK), the declared
dependencies of the initial unknowns against a probe of the FMU, a coupled initialisation that
follows them, and fmu-manipulation-toolbox's checker and container."""

import ctypes
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import ROOT, Slave, fmu_path, packaged

PRESETS = ["GearPair", "EvReducer", "SplitTorque", "DoubleInputSplit", "FaceGearSplit", "AutomaticD4"]
# The example trains `cargo xtask test` packages into build/, and the others of examples/.
BUILT_EXAMPLES = ["TabulatedPair", "PlanetarySet"]
EXAMPLE_FILES = [
    "minimal/pair.toml",
    "minimal/two_stage.toml",
    "minimal/planetary.toml",
    "minimal/face_gear.toml",
    "minimal/flank_pair.toml",
    "minimal/tilting_pair.toml",
    "cosimulation/FirstStage.toml",
    "cosimulation/SecondStage.toml",
    "cosimulation/TwoStageReference.toml",
]
OK = 0
WARNING = 1


class StrictSlave(Slave):
    """A master that takes nothing but fmi2OK from any call: each call goes through fmpy's raw
    function, whose status is asserted."""

    def call(self, name, *args):
        status = getattr(self.fmu, name)(self.fmu.component, *args)
        assert status == OK, f"{name} returned {status}: {self.messages[-3:]}"

    def initialize(self, values=None, start_time=0.0):
        self.call("fmi2SetupExperiment", 0, 0.0, start_time, 0, 0.0)
        if values:
            self.set(values)
        self.call("fmi2EnterInitializationMode")
        self.call("fmi2ExitInitializationMode")
        self.time = start_time

    def step(self, h):
        self.call("fmi2DoStep", self.time, h, 1)
        self.time += h

    def advice(self):
        return [m for s, c, m in self.messages if s == WARNING and c == "logAdvice"]


@pytest.fixture(scope="module")
def every_train(tmp_path_factory):
    """Every preset and every gear-train file of examples/, packaged."""
    files = [ROOT / "examples" / f for f in EXAMPLE_FILES]
    folder = tmp_path_factory.mktemp("examples")
    command = ["cargo", "xtask", "fmu", "--out", str(folder)]
    for f in files:
        command += ["--config", str(f)]
    subprocess.run(command, cwd=ROOT, check=True)
    built = sorted(str(p) for p in folder.glob("*.fmu"))
    assert len(built) == len(EXAMPLE_FILES), built
    return [fmu_path(n) for n in PRESETS + BUILT_EXAMPLES] + built


@pytest.mark.parametrize("step", [1e-4, 1e-3])
def test_a_strict_master_runs_every_train_for_20_ms(every_train, step):
    for path in every_train:
        slave = StrictSlave(path)
        try:
            slave.initialize()
            reals = [v.valueReference for v in slave.md.modelVariables if v.type == "Real"]
            for _ in range(int(round(0.02 / step))):
                slave.step(step)
                values = slave.fmu.getReal(reals)
            assert np.all(np.isfinite(values)), path
        finally:
            slave.close()


def test_advice_reaches_the_logger_with_its_text_while_the_calls_return_ok(gear_pair):
    # An 8 kg pinion: the plausibility check's advice at initialisation; DoubleInputSplit's
    # start transient: the teeth's advice while stepping (both once made the call fmi2Warning).
    slave = StrictSlave(gear_pair)
    try:
        slave.initialize({"pinion.mass": 8.0})
        slave.step(1e-3)
        advice = slave.advice()
        assert any("pinion" in a and "mass = 8 kg" in a and "steel" in a for a in advice), advice
    finally:
        slave.close()
    slave = StrictSlave(fmu_path("DoubleInputSplit"))
    try:
        slave.initialize()
        for _ in range(20):
            slave.step(1e-4)
        assert any("changed sign" in a and "mesh '" in a for a in slave.advice()), slave.messages
        # The category can be switched off by name, and is then silent.
        slave.call("fmi2SetDebugLogging", 0, 1, (ctypes.c_char_p * 1)(b"logAdvice"))
        heard = len(slave.advice())
        slave.fmu.fmi2Reset(slave.fmu.component)
        slave.initialize()
        for _ in range(20):
            slave.step(1e-4)
        assert len(slave.advice()) == heard
    finally:
        slave.close()


def initial_unknowns(path):
    """(name of each initial unknown, names of the inputs it depends on) from modelDescription."""
    out = {}
    for u in read_model_description(path).initialUnknowns:
        assert u.dependencies is not None, f"{u.variable.name} declares no dependencies"
        out[u.variable.name] = sorted(d.name for d in u.dependencies)
    return out


def initial_values(path, inputs):
    """Every initial unknown after fmi2ExitInitializationMode, the inputs set to `inputs`."""
    md = read_model_description(path)
    slave = StrictSlave(path)
    try:
        slave.initialize(inputs)
        reals = [u.variable.name for u in md.initialUnknowns if u.variable.type == "Real"]
        return dict(zip(reals, slave.get(reals)))
    finally:
        slave.close()


@pytest.mark.parametrize("name", ["GearPair", "DoubleInputSplit", "AutomaticD4", "FirstStage", "SecondStage"])
def test_declared_initial_dependencies_match_a_probe_of_the_fmu(name, tmp_path_factory):
    # Each input moved by a relative 1e-5 (5e-10 where a second speed-driven port must follow
    # the ratios to 1e-9): an initial unknown that changes by more than 1e-11 of its size lists
    # the input, one that changes by less than 1e-13 does not.
    if name in ("FirstStage", "SecondStage"):
        path = packaged(tmp_path_factory, ROOT / "examples" / "cosimulation" / f"{name}.toml", name)
    else:
        path = fmu_path(name)
    md = read_model_description(path)
    declared = initial_unknowns(path)
    inputs = {v.name: float(v.start) for v in md.modelVariables if v.causality == "input"}
    base = initial_values(path, {})
    for name_in, value in inputs.items():
        for step in (1e-5, 5e-10):
            moved = dict(inputs)
            moved[name_in] = value + step * max(abs(value), 1.0)
            try:
                values = initial_values(path, {name_in: moved[name_in]})
                break
            except Exception:  # the train refuses this probe: the smaller one
                continue
        else:
            pytest.fail(f"{name}: no probe of {name_in} starts")
        for unknown, v in values.items():
            b = base[unknown]
            change = abs(v - b) if np.isfinite(v) and np.isfinite(b) else (0.0 if np.isnan(v) == np.isnan(b) else np.inf)
            size = max(abs(v), abs(b))
            lists = name_in in declared[unknown]
            if change > 1e-11 * size:
                assert lists, f"{name}: {unknown} changes with {name_in} by {change:.3g} but does not list it"
            elif change <= 1e-13 * size:
                assert not lists, f"{name}: {unknown} lists {name_in} but does not change with it ({change:.3g})"


def test_a_coupled_initialisation_that_follows_the_dependencies_starts_like_one_fmu(tmp_path_factory):
    # docs/co-simulation.md's pair, initialised as a master that reads InitialUnknowns does:
    # both in initialization mode, each link's value taken from its source once the inputs
    # that source depends on are set, then both leave initialization. No loop: the flange
    # speed follows the motor speed alone, the reaction torque the load alone.
    first_path = packaged(tmp_path_factory, ROOT / "examples" / "cosimulation" / "FirstStage.toml", "FirstStage")
    second_path = packaged(tmp_path_factory, ROOT / "examples" / "cosimulation" / "SecondStage.toml", "SecondStage")
    reference_path = packaged(tmp_path_factory, ROOT / "examples" / "cosimulation" / "TwoStageReference.toml", "TwoStageReference")
    slaves = {"first": StrictSlave(first_path), "second": StrictSlave(second_path)}
    deps = {"first": initial_unknowns(first_path), "second": initial_unknowns(second_path)}
    # (source, output) -> (target, input), with the reaction torque's sign as the OSP example's.
    links = [(("first", "output.speed"), ("second", "input.speed"), 1.0), (("second", "input.torque"), ("first", "output.torque"), -1.0)]
    try:
        for s in slaves.values():
            s.call("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
            s.call("fmi2EnterInitializationMode")
        # Inputs fed by a link are unknown until the link is taken; the others are the files'.
        unset = {target: set() for target in slaves}
        for _, (target, name), _ in links:
            unset[target].add(name)
        pending = list(links)
        while pending:
            ready = [l for l in pending if not (set(deps[l[0][0]][l[0][1]]) & unset[l[0][0]])]
            assert ready, f"a loop of links: {pending}"
            for (source, output), (target, name), sign in ready:
                slaves[target].set({name: sign * slaves[source].get([output])[0]})
                unset[target].discard(name)
                pending.remove(((source, output), (target, name), sign))
        for s in slaves.values():
            s.call("fmi2ExitInitializationMode")
        motor = slaves["first"].get(["input.torque"])[0]
        flange = slaves["second"].get(["input.torque"])[0]
    finally:
        for s in slaves.values():
            s.close()
    # The motor's torque as the one-FMU train's, and the flange's the second stage's static
    # reaction (its load times 23/83: no losses at the static start).
    reference = initial_values(reference_path, {})["input.torque"]
    assert abs(motor - reference) < 1e-3 * abs(reference), (motor, reference)
    assert abs(flange - 1530.5 * 23 / 83) < 1e-2 * abs(flange), flange


@pytest.mark.parametrize("name", PRESETS)
def test_fmutool_finds_every_preset_compliant(name):
    fmutool = ROOT / ".venv" / "bin" / "fmutool"
    result = subprocess.run([str(fmutool), "-input", fmu_path(name), "-check"], capture_output=True, text=True)
    out = result.stdout + result.stderr
    assert result.returncode == 0, out
    assert "CRITICAL" not in out and "ERROR" not in out, out
    assert "No semantic error" in out and "compliant with FMI-2.0" in out, out
