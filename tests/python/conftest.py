"""Shared helpers of the FMU tests: the packaged FMUs (built by `cargo xtask fmu`) and a small
co-simulation loop on fmpy's FMU2Slave that captures the FMU's log messages."""

import math
import pathlib
import shutil
import tempfile
from ctypes import byref

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

ROOT = pathlib.Path(__file__).resolve().parents[2]


def fmu_path(name):
    path = ROOT / "build" / f"{name}.fmu"
    assert path.exists(), f"{path} is missing: run `cargo xtask fmu` first (`cargo xtask test` does)"
    return str(path)


@pytest.fixture(scope="session")
def gear_pair():
    return fmu_path("GearPair")


def contact_line_loss_factor(teeth, module, pressure_angle, helix_angle):
    """pi (u + 1) / (z_1 u cos beta_b) (eps_1^2 + eps_2^2) / eps_alpha: the mean tooth loss over
    mu P_in of a helical pair whose load is uniform along its contact lines (eps_beta > 1; the
    spur sharing of Niemann's H_V puts 1 - eps_alpha + eps_1^2 + eps_2^2 in place of the last
    factor), from its gear data (ISO 21771, no profile shift, angles in rad)."""
    alpha = math.atan(math.tan(pressure_angle) / math.cos(helix_angle))
    beta_b = math.atan(math.tan(helix_angle) * math.cos(alpha))
    pitch = [0.5 * z * module / math.cos(helix_angle) for z in teeth]
    base = [r * math.cos(alpha) for r in pitch]
    base_pitch = math.pi * module / math.cos(helix_angle) * math.cos(alpha)
    eps = [(math.sqrt((r + module) ** 2 - rb**2) - rb * math.tan(alpha)) / base_pitch for r, rb in zip(pitch, base)]
    u = teeth[1] / teeth[0]
    return math.pi * (u + 1) / (teeth[0] * u * math.cos(beta_b)) * (eps[0] ** 2 + eps[1] ** 2) / sum(eps)


def start_values(path):
    """Name -> start value of every variable that has one."""
    md = read_model_description(path)
    return {v.name: float(v.start) for v in md.modelVariables if v.start is not None}


def parameter_values(path):
    """Name -> value of every parameter: the start values, and the calculated parameters (what
    the FMU derives, such as a mass the gear-train file does not give) read from an initialised
    instance."""
    values = start_values(path)
    calculated = [v.name for v in read_model_description(path).modelVariables if v.causality == "calculatedParameter" and v.type == "Real"]
    slave = Slave(path)
    slave.initialize()
    values.update(zip(calculated, slave.get(calculated)))
    slave.close()
    return values


_MESSAGES = {}


def _log(environment, _name, status, category, message):
    _MESSAGES.get(environment, []).append((status, category.decode(), message.decode()))


_LOGGER = fmi2CallbackLoggerTYPE(_log)


class Slave:
    """One FMU instance stepped by hand, with every log message kept in `messages`."""

    def __init__(self, path, instance_name="test"):
        self.md = read_model_description(path)
        self.dir = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []

        # fmpy's native logger proxy keeps the last logger it was given in one global, through
        # which every instance of the process then logs (also after its own was freed). One
        # logger for all, alive for the whole process, sends each message to its instance by
        # the componentEnvironment the FMU passes back.
        _MESSAGES[id(self)] = self.messages
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = _LOGGER
        self.callbacks.componentEnvironment = id(self)
        addLoggerProxy(byref(self.callbacks))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=False)
        self.time = 0.0

    def set(self, values):
        types = {v.name: v.type for v in self.md.modelVariables}
        reals = [n for n in values if types[n] == "Real"]
        integers = [n for n in values if types[n] == "Integer"]
        if reals:
            self.fmu.setReal([self.vr[n] for n in reals], [float(values[n]) for n in reals])
        if integers:
            self.fmu.setInteger([self.vr[n] for n in integers], [int(values[n]) for n in integers])

    def get(self, names):
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def initialize(self, values=None, start_time=0.0):
        self.fmu.setupExperiment(startTime=start_time)
        if values:
            self.set(values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.time = start_time

    def run(self, stop_time, step, names):
        """Steps to stop_time; returns the times and the outputs after every step (and at start)."""
        n = int(round((stop_time - self.time) / step))
        times = [self.time]
        rows = [self.get(names)]
        t0 = self.time
        for i in range(n):
            self.fmu.doStep(self.time, step)
            self.time = t0 + (i + 1) * step
            times.append(self.time)
            rows.append(self.get(names))
        return np.array(times), np.array(rows)

    def errors(self):
        return [m for s, _, m in self.messages if s == 3]

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()
        _MESSAGES.pop(id(self), None)
        shutil.rmtree(self.dir, ignore_errors=True)


@pytest.fixture(scope="session")
def user_pair(tmp_path_factory):
    """A user's FMU: examples/minimal/pair.toml as the train UserPair with its ports renamed
    `motor` (speed-driven) and `load` (torque-driven, -300 N m), packaged by `cargo xtask fmu`:
    no preset's name, ports or load."""
    text = (ROOT / "examples" / "minimal" / "pair.toml").read_text()
    for old, new in (('name = "MinimalPair"', 'name = "UserPair"'), ('name = "input"', 'name = "motor"'), ('name = "output"', 'name = "load"')):
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    config = tmp_path_factory.mktemp("user_pair_file") / "user_pair.toml"
    config.write_text(text)
    return packaged(tmp_path_factory, config, "UserPair")


def packaged(tmp_path_factory, config, name):
    """The FMU `cargo xtask fmu` packages from the gear-train file `config`, named `name`."""
    import subprocess

    folder = tmp_path_factory.mktemp(name)
    subprocess.run(["cargo", "xtask", "fmu", "--config", str(config), "--out", str(folder)], cwd=ROOT, check=True)
    return str(folder / f"{name}.fmu")


@pytest.fixture(scope="session")
def flank_pair(tmp_path_factory):
    """examples/minimal/flank_pair.toml packaged by `cargo xtask fmu`: a helical pair on its flanks
    (tip relief and lead crowning on both gears, 8 um misalignment)."""
    return packaged(tmp_path_factory, ROOT / "examples" / "minimal" / "flank_pair.toml", "FlankPair")


@pytest.fixture(scope="session")
def tilting_pair(tmp_path_factory):
    """examples/minimal/tilting_pair.toml packaged by `cargo xtask fmu`: a helical pair whose
    pinion tilts between two bearings and whose wheel tilts on a bearing's k_tilt."""
    return packaged(tmp_path_factory, ROOT / "examples" / "minimal" / "tilting_pair.toml", "TiltingPair")
