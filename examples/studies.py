"""The studies gear engineers run on the gear-train FMUs of this project, with fmpy:

    sweep            speed sweep: spectra, waterfall and order tracks of every mesh and bearing
    campbell         Campbell diagram: natural frequencies, mesh orders and their crossings
    sensitivity      sensitivity of the load sharing to each support and torsional stiffness
    compound-shafts  load sharing against the torsional stiffness of the compound gear shafts
    coupling         coupling degree of each excitation source with one mesh's dynamic TE
    efficiency       efficiency map: efficiency and losses over speed and load torque

    python examples/studies.py COMMAND [--fmu PATH] [options]     (COMMAND --help: all of them)

Every command takes any FMU that `cargo xtask fmu` packages (`--fmu PATH`); without it, the
preset the study was written for. What a study needs it reads from the FMU: the ports from
modelDescription.xml (the input is the speed-driven port, `--input-port` picks one when there
are several; the others follow in proportion to their start speeds), the gears, meshes, stages
and shafts from its gear-train file (resources/train.toml). The load is the FMU's own start
torque unless `--load-curve` gives a torque-speed curve; a preset's own curve is used only when
the FMU is that preset, and the command says so. A study that needs a structure the FMU lacks
(parallel paths, compound gears, a second mesh) says what is missing.

Every operating point is an independent FMU instance. `--dask` runs the points as tasks of a
dask.distributed cluster: a LocalCluster on this machine, or the scheduler at ADDRESS
(tcp://host:8786); the FMU travels to the workers with the tasks, and so does this module.
Importable (`import studies`). Results go to build/studies/. Units are SI inside and in the
CSV files (m, N, N m, Hz); speeds are given and shown in rpm, transmission errors shown in um.

Sources (full citations in docs/references.md):
  [Nilsson 2013]               the speed sweep (sec. 3.4, 3.4.2), its FFT and aliasing (sec. 2.8,
                               4.3), the EvReducer motor torque curve (sec. 3.2, Fig. 3.9)
  [Double-input split n.d.]    the load sharing coefficient (eq. 10-12), its sensitivity (eq. 8,
                               Figs. 5, 6, 9, 10)
  [Jin et al. 2018]            load sharing against the compound-shaft stiffness (sec. 4.2, Fig. 5)
  [Su et al. 2019]             the coupling degree (eq. 18, Tables 3, 4)
  [ISO/TR 14179-2]             the tooth and bearing losses behind the efficiency map"""

import argparse
import csv
import dataclasses
import functools
import hashlib
import math
import os
import pathlib
import sys
import tempfile
import tomllib
import zipfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT = ROOT / "build" / "studies"


class StudyError(ValueError):
    """A study asked of an FMU that lacks what it needs, or given names the FMU does not have."""


# ---------------------------------------------------------------------------------------------
# Running one FMU instance per process


class Instance:
    """One FMU instance, kept per process and reset between operating points (a sweep point
    costs no unzip and no library load). Values are set and read by variable name."""

    def __init__(self, fmu_file):
        self.md = read_model_description(fmu_file)
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.vr = {name: v.valueReference for name, v in self.variables.items()}
        self.dir = extract(fmu_file)
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="study")
        self.slave.instantiate()
        self.fresh = True

    def start(self, values):
        if not self.fresh:
            self.slave.reset()
        self.fresh = False
        self.slave.setupExperiment(startTime=0.0)
        reals = [n for n in values if self.variables[n].type == "Real"]
        self.slave.setReal([self.vr[n] for n in reals], [float(values[n]) for n in reals])
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def get(self, names):
        reals = [n for n in names if self.variables[n].type == "Real"]
        ints = [n for n in names if self.variables[n].type == "Integer"]
        values = dict(zip(reals, self.slave.getReal([self.vr[n] for n in reals]))) if reals else {}
        values.update(zip(ints, self.slave.getInteger([self.vr[n] for n in ints])) if ints else {})
        return values

    def record(self, stop_time, step, names):
        """Steps to stop_time; the outputs after every step, one row per step."""
        n = int(round(stop_time / step))
        vrs = [self.vr[name] for name in names]
        rows = np.empty((n, len(names)))
        for i in range(n):
            self.slave.doStep(i * step, step)
            rows[i] = self.slave.getReal(vrs)
        return rows


def local_fmu(fmu):
    """The FMU as a file in this process: a path is used as it is; the bytes of an FMU (as a
    Dask task receives them) are written once per process to a file named by their hash."""
    if isinstance(fmu, (str, os.PathLike)):
        return str(fmu)
    path = pathlib.Path(tempfile.gettempdir()) / f"geartrain-{hashlib.sha256(fmu).hexdigest()[:16]}.fmu"
    if not path.exists():
        partial = path.with_suffix(f".{os.getpid()}.part")
        partial.write_bytes(fmu)
        partial.replace(path)
    return str(path)


@functools.lru_cache(maxsize=8)
def instance(fmu_file):
    return Instance(fmu_file)


@functools.lru_cache(maxsize=32)
def train_description(fmu_file):
    """The gear-train file inside an FMU (resources/train.toml), parsed."""
    with zipfile.ZipFile(fmu_file) as z:
        return tomllib.loads(z.read("resources/train.toml").decode())


@functools.lru_cache(maxsize=32)
def variables(fmu_file):
    """The FMU's variables by name, from its modelDescription.xml."""
    return {v.name: v for v in read_model_description(fmu_file).modelVariables}


def train_name(fmu_file):
    return train_description(fmu_file)["name"]


def start_values(fmu_file):
    """Name -> start value of every Real variable that has one."""
    return {n: float(v.start) for n, v in variables(fmu_file).items() if v.start is not None and v.type == "Real"}


def listing(names):
    return ", ".join(names) if names else "none"


# ---------------------------------------------------------------------------------------------
# What the studies take from the paper behind a preset


# Maximum continuous motor torque of EvReducer at the speeds [Nilsson 2013] names (rpm, N m):
# 165.5 N m at 100 rpm and 158 N m at 6000 rpm (sec. 4.1.1), 102.5 N m at 9000 rpm (sec. 4.1.2),
# 60 N m at 12000 rpm (sec. 3.2), the points of its Fig. 3.9; linear between them (the bench's
# sweep uses the same points).
MOTOR_CURVE = ([100.0, 6000.0, 9000.0, 12000.0], [165.5, 158.0, 102.5, 60.0])

# DoubleInputSplit in the order of [Double-input split n.d.] Figs. 5-6, supports K_Rp, K_R1,
# K_R2, K_Lp, K_L1, K_L2, K_B (x then y), and Figs. 9-10, torsional stiffnesses K_RDp, K_R1s1h,
# K_R2s2h, K_LDp, K_L1s1h, K_L2s2h, K_Bo.
DIS_SUPPORTS = [f"{body}_support.{k}" for body in ("right_pinion", "right_1", "right_2", "left_pinion", "left_1", "left_2", "output") for k in ("kx", "ky")]
DIS_SHAFTS = ["right_input.shaft_k", "right_1_shaft.k", "right_2_shaft.k", "left_input.shaft_k", "left_1_shaft.k", "left_2_shaft.k", "rotor.shaft_k"]
# Manufacturing errors in one path of each side (the paper models errors in every mesh).
DIS_ERRORS = {"right_split_1.ste_mean": 20e-6, "left_confluence_2.ste_mean": 20e-6}

# FaceGearSplit: the compound gear shafts K_ijsjh that [Jin et al. 2018] sec. 4.2 varies, and the
# split-torque shafts K_ifp between each face gear and its split pinion.
FGS_COMPOUND_SHAFTS = ["right_1_shaft.k", "right_2_shaft.k", "left_1_shaft.k", "left_2_shaft.k"]
FGS_SPLIT_SHAFTS = ["right_split_torsion.k", "left_split_torsion.k"]

# Per preset (the train's name): its study settings and the variables they name. An FMU gets
# them only when it is that preset: its train has that name and every one of those variables.
PRESETS = {
    "EvReducer": {"input_port": "input", "load_port": "output", "motor_curve": MOTOR_CURVE, "requires": ["input.speed", "output.torque"]},
    "DoubleInputSplit": {"stiffnesses": DIS_SUPPORTS + DIS_SHAFTS, "errors": DIS_ERRORS, "requires": DIS_SUPPORTS + DIS_SHAFTS + list(DIS_ERRORS)},
    "FaceGearSplit": {"compound_shafts": FGS_COMPOUND_SHAFTS, "shaft_stiffnesses": [5e4, 1e5, 2e5, 5e5, 1e6, 2e6], "requires": FGS_COMPOUND_SHAFTS},
    "AutomaticD4": {"target": "G47", "requires": ["G47.dte"]},
}


def preset(fmu_file):
    """The PRESETS settings of the FMU when it is that preset, else {}."""
    settings = PRESETS.get(train_name(fmu_file), {})
    return settings if all(n in variables(fmu_file) for n in settings.get("requires", [])) else {}


# ---------------------------------------------------------------------------------------------
# Ports and operating points


def ports(fmu_file):
    """The FMU's ports by drive, from modelDescription.xml: a port is speed-driven when
    `<port>.speed` is an input, torque-driven when `<port>.torque` is. Returns
    ({speed-driven port: start speed, rad/s}, {torque-driven port: start torque, N m})."""
    speed, torque = {}, {}
    for name, v in variables(fmu_file).items():
        port, _, quantity = name.rpartition(".")
        if v.causality == "input" and quantity in ("speed", "torque"):
            (speed if quantity == "speed" else torque)[port] = float(v.start)
    return speed, torque


def pick_port(fmu_file, candidates, name, drive, option):
    """The port `name` among `candidates` (the ports of one drive), or the only candidate."""
    fmu = pathlib.Path(fmu_file).name
    if name is not None:
        if name not in candidates:
            raise StudyError(f"{option} {name}: {fmu} has no {drive}-driven port of that name; its {drive}-driven ports: {listing(candidates)}")
        return name
    if len(candidates) == 1:
        return next(iter(candidates))
    if not candidates:
        raise StudyError(f"this study needs a {drive}-driven port; {fmu} has none")
    raise StudyError(f"{fmu} has {len(candidates)} {drive}-driven ports ({listing(candidates)}): choose one with {option} NAME")


@dataclasses.dataclass
class Drive:
    """How a study runs an FMU at a speed (rpm) of its input port: the input port at that
    speed, each other speed-driven port at `followers` times it, every torque-driven port at
    `torques` (its start torque, N m) but `load` when there is a `curve` (rpm, N m: linear
    between its points, held beyond its ends). `source` says where the load comes from."""

    input: str
    followers: dict
    torques: dict
    load: str | None
    curve: tuple | None
    source: str

    def values(self, rpm):
        w = rpm * math.pi / 30
        values = {f"{self.input}.speed": w, **{f"{p}.speed": r * w for p, r in self.followers.items()}}
        values.update({f"{p}.torque": t for p, t in self.torques.items()})
        if self.curve is not None:
            values[f"{self.load}.torque"] = float(np.interp(rpm, *self.curve))
        return values


REFERENCE_RPM = 1000.0  # the input speed of the starts that read the train's kinematics


def operating_drive(fmu_file, input_port=None, load_port=None, load_curve=None):
    """The Drive of a study on this FMU. Input port: `input_port`, or the only speed-driven
    port. Load: `load_curve` (a CSV file, see read_load_curve, or (rpm, N m) sequences) on
    `load_port` or the only torque-driven port; else the preset's motor curve when the FMU is
    that preset (carried to its load port through the speed ratio, losses neglected); else the
    FMU's start torques. Raises StudyError naming the candidates when a port is ambiguous."""
    speed, torque = ports(fmu_file)
    settings = preset(fmu_file)
    input_port = pick_port(fmu_file, speed, input_port, "speed", "--input-port")
    start = speed[input_port]
    others = {p: s for p, s in speed.items() if p != input_port}
    if start == 0 and any(others.values()):
        raise StudyError(f"the start speed of {input_port} is 0 while {listing([p for p, s in others.items() if s])} turn: the start speeds give no ratio for the other speed-driven ports")
    followers = {p: (s / start if start else 0.0) for p, s in others.items()}
    drive = Drive(input_port, followers, dict(torque), None, None, "")
    if load_curve is not None:
        drive.load = pick_port(fmu_file, torque, load_port, "torque", "--load-port")
        name = "the given curve"
        if isinstance(load_curve, (str, os.PathLike)):
            name = str(load_curve)
            load_curve = read_load_curve(load_curve)
        drive.curve = (list(map(float, load_curve[0])), list(map(float, load_curve[1])))
        drive.source = f"{drive.load}.torque from {name} (N m against rpm of {input_port}, {len(drive.curve[0])} points)"
    elif "motor_curve" in settings and input_port == settings["input_port"] and load_port in (None, settings["load_port"]):
        drive.load = settings["load_port"]
        inst = instance(fmu_file)
        inst.start(drive.values(REFERENCE_RPM))
        w = inst.get([f"{input_port}.speed", f"{drive.load}.speed"])
        ratio = w[f"{input_port}.speed"] / w[f"{drive.load}.speed"]
        rpm, motor = settings["motor_curve"]
        drive.curve = (list(rpm), [-m * ratio for m in motor])
        drive.source = f"{drive.load}.torque from the motor torque curve of the {train_name(fmu_file)} preset ([Nilsson 2013] Fig. 3.9) times its speed ratio {ratio:.4f}"
    else:
        if load_port is not None:
            drive.load = pick_port(fmu_file, torque, load_port, "torque", "--load-port")
        drive.source = "the FMU's start values: " + (listing([f"{p}.torque = {t:g} N m" for p, t in torque.items()]) if torque else "no torque-driven port")
    return drive


def read_load_curve(path):
    """A torque-speed curve from a CSV file: rows rpm,torque (speed of the input port in rpm,
    torque on the load port in N m, negative for a load as the FMU's `<port>.torque`), rpm
    ascending; an optional header row, blank lines and lines starting with # are skipped.
    Returns (rpm, N m) lists; raises ValueError saying what is wrong where."""
    rpm, torque, first = [], [], True
    with open(path, newline="") as fh:
        for n, row in enumerate(csv.reader(fh), start=1):
            if not row or not "".join(row).strip() or row[0].lstrip().startswith("#"):
                continue
            header, first = first, False
            try:
                if len(row) != 2:
                    raise ValueError
                r, t = float(row[0]), float(row[1])
            except ValueError:
                if header:
                    continue
                raise ValueError(f"{path}, line {n}: expected two numbers rpm,torque (N m on the load port), got {','.join(row)!r}") from None
            if not (math.isfinite(r) and math.isfinite(t)) or (rpm and r <= rpm[-1]):
                raise ValueError(f"{path}, line {n}: rpm must be finite and ascending, got {','.join(row)!r}")
            rpm.append(r)
            torque.append(t)
    if not rpm:
        raise ValueError(f"{path}: no rpm,torque rows")
    return rpm, torque


# ---------------------------------------------------------------------------------------------
# Speed sweep ([Nilsson 2013] sec. 3.4)


def amplitude_spectrum(signal, step):
    """Single-sided amplitude spectrum (a sinusoid of amplitude A gives A) of a signal minus its
    mean, with a Hann window: frequencies (Hz) and amplitudes."""
    window = np.hanning(len(signal))
    spectrum = np.fft.rfft((signal - signal.mean()) * window)
    return np.fft.rfftfreq(len(signal), step), 2 * np.abs(spectrum) / window.sum()


SAMPLE_STEP = 2.5e-5  # 40 kHz: Nyquist 20 kHz, enough for the presets up to 12000 rpm (sample_step)
STOP_TIME = 0.508  # [Nilsson 2013] sec. 3.4.2: 0.508 s per operating point
DISCARD = 0.108  # transient left out; the FFT window is the last 0.4 s (2.5 Hz resolution)
ORDERS = (1, 2, 3)  # the mesh-frequency harmonics tracked


def meshes(fmu_file):
    """Every mesh of the FMU (the names of its `<mesh>.dte` outputs), planet meshes included."""
    return [n[: -len(".dte")] for n, v in variables(fmu_file).items() if n.endswith(".dte") and v.causality == "output"]


def signals(fmu_file):
    """What a sweep analyses: each mesh's dynamic TE and each bearing's forces."""
    bearings = [b["name"] for b in train_description(fmu_file).get("bearing", [])]
    names = [f"{m}.dte" for m in meshes(fmu_file)] + [f"{b}.{axis}" for b in bearings for axis in ("fx", "fy", "fz")]
    return [n for n in names if n in variables(fmu_file)]


def natural_frequencies(inst):
    """The natural frequencies (Hz) of an initialised instance, `mode[n].frequency`."""
    names = []
    while f"mode[{len(names) + 1}].frequency" in inst.vr:
        names.append(f"mode[{len(names) + 1}].frequency")
    return [inst.get(names)[n] for n in names]


def operating_point(fmu, values, stop_time=STOP_TIME, discard=DISCARD, step=SAMPLE_STEP):
    """One sweep point: runs the FMU from `values`, discards the transient and returns the
    spectrum of every signal, the mean of every signal and mesh force over the window, and the
    natural frequencies at this point (Hz)."""
    fmu_file = local_fmu(fmu)
    inst = instance(fmu_file)
    names = signals(fmu_file)
    forces = [f"{m}.force" for m in meshes(fmu_file)]
    inst.start(values)
    modes = natural_frequencies(inst)
    rows = inst.record(stop_time, step, names + forces)[int(round(discard / step)):]
    frequency, _ = amplitude_spectrum(rows[:, 0], step)
    spectra = {name: amplitude_spectrum(rows[:, i], step)[1] for i, name in enumerate(names)}
    mean = dict(zip(names + forces, map(float, rows.mean(axis=0))))
    return {"values": dict(values), "frequency": frequency, "spectra": spectra, "mean": mean, "modes": modes}


def mesh_orders(fmu_file, drive=None):
    """Mesh frequency per rpm of the input port (Hz/rpm): for a gear pair z of its driving gear
    times that gear's speed over the input's, / 60; for a planetary set z of its sun times the
    sun's speed relative to the carrier (the frequency of all its sun and ring meshes, keyed by
    the set's name). The speeds are those the FMU reports at a start."""
    drive = drive or operating_drive(fmu_file)
    train = train_description(fmu_file)
    teeth = {g["name"]: g["teeth"] for g in train["gear"]}
    members = {m["name"]: (m["gears"][0], None) for m in train.get("mesh", [])}
    members.update({s["name"]: (s["sun"], s["carrier"]) for s in train.get("planetary", [])})
    if not members:
        raise StudyError(f"this study needs an FMU with a mesh; {pathlib.Path(fmu_file).name} has none")
    inst = instance(fmu_file)
    values = drive.values(REFERENCE_RPM)
    inst.start(values)
    speeds = inst.get(sorted({f"{x}.speed" for pair in members.values() for x in pair if x}))
    w_in = values[f"{drive.input}.speed"]
    return {name: teeth[gear] * abs(speeds[f"{gear}.speed"] - (speeds[f"{carrier}.speed"] if carrier else 0.0)) / w_in / 60 for name, (gear, carrier) in members.items()}


def sample_step(fmu_file, drive, top_rpm, orders=None):
    """The sampling step of a sweep up to top_rpm: SAMPLE_STEP, or shorter so that the Nyquist
    frequency lies above the fifth harmonic of the fastest mesh and above every natural
    frequency at top_rpm, so that no mesh harmonic of interest and no resonance aliases
    ([Nilsson 2013] sec. 4.3 finds mesh harmonics above its 3 kHz Nyquist frequency aliased)."""
    orders = orders or mesh_orders(fmu_file, drive)
    needed = max(5 * max(orders.values()) * top_rpm, max(m["frequency"] for m in modes_at(fmu_file, drive.values(top_rpm))))
    rate = math.ceil(2.1 * needed / 1e3) * 1e3  # whole kHz, 5 % above twice the highest frequency
    return min(SAMPLE_STEP, 1 / rate)


def run_points(fmu_file, task, points, client=None, progress=True, label="points"):
    """task(fmu, point) for every point: in this process, or as Dask tasks on `client`, each
    task an independent FMU instance. Results in the order of `points`."""
    from tqdm import tqdm

    bar = tqdm(total=len(points), desc=label, unit="pt", disable=not progress, file=sys.stderr)
    if client is None:
        results = []
        for p in points:
            results.append(task(fmu_file, p))
            bar.update()
    else:
        import cloudpickle
        from distributed import as_completed

        cloudpickle.register_pickle_by_value(sys.modules[__name__])
        fmu = client.scatter(pathlib.Path(fmu_file).read_bytes(), broadcast=True)
        futures = [client.submit(task, fmu, p, pure=False) for p in points]
        for _ in as_completed(futures):
            bar.update()
        results = client.gather(futures)
    bar.close()
    return results


def sweep(fmu_file, rpms, client=None, progress=True, stop_time=STOP_TIME, discard=DISCARD, drive=None, step=None):
    """The speed sweep: the FMU at each speed (rpm) of its input port, driven by `drive`
    (operating_drive(fmu_file) when None: the preset's motor curve for EvReducer, the FMU's
    start torques otherwise), sampled every `step` (sample_step when None). One result of
    operating_point per speed, with its "rpm"."""
    drive = drive or operating_drive(fmu_file)
    step = step or sample_step(fmu_file, drive, max(rpms))
    task = functools.partial(_sweep_task, drive=drive, stop_time=stop_time, discard=discard, step=step)
    return run_points(fmu_file, task, list(rpms), client, progress, "sweep")


def _sweep_task(fmu, rpm, drive, stop_time, discard, step):
    result = operating_point(fmu, drive.values(rpm), stop_time, discard, step)
    result["rpm"] = rpm
    return result


def order_amplitude(result, signal, mesh_per_rpm, order, bins=2):
    """Amplitude of `signal` at `order` times the mesh frequency (largest within +-bins bins:
    the Hann window spreads a line over neighbouring bins)."""
    f, a = result["frequency"], result["spectra"][signal]
    k = int(round(order * mesh_per_rpm * result["rpm"] / (f[1] - f[0])))
    return float(a[max(k - bins, 0):k + bins + 1].max()) if k < len(a) else float("nan")


def torque_columns(results):
    return [n for n in results[0]["values"] if n.endswith(".torque")]


def write_sweep(results, orders, out=OUT, resolution=10.0, max_frequency=None):
    """CSV files, SI units (m, N, N m, Hz): sweep_orders.csv, the order tracks (orders ORDERS of
    every mesh in every signal, one row each per speed); sweep_mean.csv, the mean of every
    signal and mesh force per speed; and per signal sweep_spectrum_<signal>.csv, the spectra as
    rows of speed over frequency bins of `resolution` Hz (peak hold in each bin) up to
    `max_frequency` (the Nyquist frequency when None)."""
    out.mkdir(parents=True, exist_ok=True)
    names = list(results[0]["spectra"])
    torques = torque_columns(results)
    with open(out / "sweep_orders.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["rpm"] + [f"{t}_Nm" for t in torques] + ["signal", "mesh", "order", "frequency_Hz", "amplitude_SI"])
        for r in results:
            load = [f"{r['values'][t]:.3f}" for t in torques]
            for name in names:
                for mesh, per_rpm in orders.items():
                    for order in ORDERS:
                        w.writerow([r["rpm"], *load, name, mesh, order, f"{order * per_rpm * r['rpm']:.3f}", f"{order_amplitude(r, name, per_rpm, order):.6e}"])
    with open(out / "sweep_mean.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        means = list(results[0]["mean"])
        w.writerow(["rpm"] + [f"{t}_Nm" for t in torques] + [f"{m}_SI" for m in means])
        for r in results:
            w.writerow([r["rpm"]] + [f"{r['values'][t]:.3f}" for t in torques] + [f"{r['mean'][m]:.6e}" for m in means])
    edges = np.arange(0.0, (max_frequency or results[0]["frequency"][-1]) + resolution, resolution)
    for name in names:
        with open(out / f"sweep_spectrum_{name}.csv", "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["rpm \\ frequency_Hz"] + [f"{e:.0f}" for e in edges[:-1]])
            for r in results:
                w.writerow([r["rpm"]] + [f"{v:.4e}" for v in binned(r["frequency"], r["spectra"][name], edges)])


def read_order_tracks(path):
    """The order tracks of sweep_orders.csv: {(signal, mesh, order): (rpm, frequency in Hz,
    amplitude in SI units)}, each an array over the speeds."""
    tracks = {}
    with open(path, newline="") as fh:
        for row in csv.DictReader(fh):
            key = (row["signal"], row["mesh"], int(row["order"]))
            tracks.setdefault(key, []).append((float(row["rpm"]), float(row["frequency_Hz"]), float(row["amplitude_SI"])))
    return {k: tuple(np.array(c) for c in zip(*sorted(v))) for k, v in tracks.items()}


def binned(frequency, amplitude, edges):
    """Largest amplitude in each frequency bin [edges[i], edges[i+1])."""
    index = np.searchsorted(edges, frequency, side="right") - 1
    keep = (index >= 0) & (index < len(edges) - 1)
    out = np.zeros(len(edges) - 1)
    np.maximum.at(out, index[keep], amplitude[keep])
    return out


def display(signal):
    """(scale, unit) a signal is shown in: a transmission error in um, a force in N."""
    return (1e6, "um") if signal.endswith(".dte") else (1.0, "N")


def default_panels(results, count=3):
    """The signals a waterfall shows unless told: the dynamic TE of the first meshes and the
    bearing force with the largest spectral line, `count` in all."""
    names = list(results[0]["spectra"])
    dte = [n for n in names if n.endswith(".dte")]
    forces = [n for n in names if not n.endswith(".dte")]
    panels = dte[: count - 1 if forces else count]
    if forces:
        panels.append(max(forces, key=lambda n: max(r["spectra"][n].max() for r in results)))
    return panels


def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, path):
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    pyplot().close(fig)


def plot_waterfall(results, orders, path, signals_to_plot, max_frequency=20e3, title=None, dynamic_range=50.0):
    """waterfall_figure saved as a PNG file at `path`."""
    save(waterfall_figure(results, orders, signals_to_plot, max_frequency, title, dynamic_range), path)


def waterfall_figure(results, orders, signals_to_plot, max_frequency=20e3, title=None, dynamic_range=50.0):
    """Waterfall as a colour map, one panel per signal: amplitude over frequency and speed in
    dB re 1 um (a TE) or re 1 N (a force), `dynamic_range` dB below the panel's largest line.
    Behind the data, the mesh orders (dashed) and the natural frequencies at the middle speed
    (dotted): a ridge that darkens where it crosses a dotted line is a resonance."""
    plt = pyplot()
    rpm = np.array([r["rpm"] for r in results])
    # Peak hold over bins of 1/150 of the range: a line is some pixels wide at print size.
    edges = np.linspace(0.0, max_frequency, 151)
    centres = 0.5 * (edges[1:] + edges[:-1])
    cmap = plt.get_cmap("magma_r").with_extremes(under=(1, 1, 1, 0))  # below the range: transparent, the guide lines show through
    modes = results[len(results) // 2]["modes"]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, axes = plt.subplots(1, len(signals_to_plot), figsize=(6 * len(signals_to_plot), 5), squeeze=False)
    for ax, name in zip(axes[0], signals_to_plot):
        scale, unit = display(name)
        a = np.array([binned(r["frequency"], r["spectra"][name], edges) for r in results]) * scale
        db = 20 * np.log10(np.maximum(a, 1e-300))
        top = 5 * math.ceil(db.max() / 5)
        for f in modes:
            if f <= max_frequency:
                ax.axvline(f / 1e3, color="0.55", ls=":", lw=0.6, zorder=0)
        for (mesh, per_rpm), colour in zip(orders.items(), colours):
            for order in ORDERS:
                ax.plot(order * per_rpm * rpm / 1e3, rpm, "--", color=colour, lw=0.6, alpha=0.7, zorder=0, label=f"{mesh}: orders {ORDERS[0]}-{ORDERS[-1]}" if order == ORDERS[0] else None)
        mesh = ax.pcolormesh(centres / 1e3, rpm, db, shading="nearest", cmap=cmap, vmin=top - dynamic_range, vmax=top, zorder=1)
        ax.set_xlim(0, max_frequency / 1e3)
        ax.set_ylim(rpm.min(), rpm.max())
        ax.set_xlabel("frequency [kHz]")
        ax.set_ylabel("input speed [rpm]")
        ax.set_title(name)
        fig.colorbar(mesh, ax=ax, label=f"amplitude [dB re 1 {unit}]", extend="min")
    handles, labels = axes[0][0].get_legend_handles_labels()
    handles.append(plt.Line2D([], [], color="0.55", ls=":", lw=0.8))
    labels.append("natural frequencies")
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8, frameon=False)
    fig.suptitle(title or "speed sweep", fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    return fig


def order_crossings(per_rpm, order, modes, lo, hi):
    """Speeds (rpm) within [lo, hi] at which `order` times the mesh frequency equals a natural
    frequency: [(rpm, mode number)]."""
    return [(f / (order * per_rpm), n + 1) for n, f in enumerate(modes) if lo <= f / (order * per_rpm) <= hi]


def plot_order_tracks(csv_path, path, signals_to_plot, modes=(), title=None):
    """Order tracking from sweep_orders.csv: the amplitude of each mesh order against speed,
    one panel per signal (um for a TE, N for a force, logarithmic), with a circle and the mode
    number where the order meets a natural frequency of `modes` (Hz): a resonance shows as a
    peak at a circle. Saved as a PNG file at `path`."""
    plt = pyplot()
    tracks = read_order_tracks(csv_path)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    styles = dict(zip(ORDERS, ("-", "--", ":")))
    fig, axes = plt.subplots(1, len(signals_to_plot), figsize=(6 * len(signals_to_plot), 4.5), squeeze=False)
    for ax, name in zip(axes[0], signals_to_plot):
        scale, unit = display(name)
        mesh_names = list(dict.fromkeys(m for s, m, _ in tracks if s == name))
        for mesh, colour in zip(mesh_names, colours):
            for order in ORDERS:
                rpm, frequency, amplitude = tracks[(name, mesh, order)]
                ax.plot(rpm, amplitude * scale, styles[order], color=colour, lw=1.1, label=f"{mesh} {order}x")
                for x, n in order_crossings(frequency[-1] / rpm[-1] / order, order, modes, rpm.min(), rpm.max()):
                    y = np.interp(x, rpm, amplitude * scale)
                    ax.plot(x, y, "o", mfc="none", color=colour, ms=6)
                    ax.annotate(str(n), (x, y), (2, 4), textcoords="offset points", fontsize=7, color=colour)
        ax.set_yscale("log")
        ax.set_ylim(bottom=max(ax.get_ylim()[0], 1e-4 * ax.get_ylim()[1]))  # four decades: the noise floor left out
        ax.set_xlabel("input speed [rpm]")
        ax.set_ylabel(f"order amplitude [{unit}]")
        ax.set_title(name)
        ax.grid(True, which="major", color="0.9", lw=0.6)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 9), fontsize=8, frameon=False)
    fig.suptitle(title or "order tracks (circles: an order meets natural frequency n)")
    fig.tight_layout(rect=(0, 0.07 * math.ceil(len(labels) / 9), 1, 1))
    save(fig, path)


# ---------------------------------------------------------------------------------------------
# Campbell diagram


MODE_KEYS = ["frequency", "torsional", "lateral", "axial", "tilt", "mesh_strain", "bearing_strain", "part"]


def modes_at(fmu, values):
    """Natural frequencies and energy fractions after initialisation at `values`."""
    inst = instance(local_fmu(fmu))
    inst.start(values)
    modes = []
    while f"mode[{len(modes) + 1}].frequency" in inst.vr:
        n = len(modes) + 1
        v = inst.get([f"mode[{n}].{k}" for k in MODE_KEYS])
        modes.append({k: v[f"mode[{n}].{k}"] for k in MODE_KEYS})
    return modes


def part_names(fmu_file):
    """The parts `mode[n].part` counts (1-based), as the FMU's description of that variable
    lists them: gears (planets too), port nodes, balance beams, carriers."""
    text = variables(fmu_file)["mode[1].part"].description
    return [item.split(" = ", 1)[1] for item in text.split(": ", 1)[1].split(", ")]


# The kinds of motion of a mode (its share of kinetic energy in each), with their colours.
MOTIONS = {"torsional": "tab:blue", "lateral": "tab:green", "axial": "tab:purple", "tilt": "tab:orange"}


def mode_label(mode, parts):
    """Where a mode's energy sits, in words: kind of motion, kind of spring (the rest of the
    strain energy beside the meshes' and the bearings' lies in the shafts and the planet pins),
    main part."""
    motion = max(MOTIONS, key=lambda k: mode[k])
    shaft = 1 - mode["mesh_strain"] - mode["bearing_strain"]
    spring = max((("mesh", mode["mesh_strain"]), ("bearing", mode["bearing_strain"]), ("shaft-and-pin", shaft)), key=lambda s: s[1])[0]
    return f"{motion} {spring} mode, mostly {parts[int(mode['part']) - 1]}"


def campbell(fmu_file, rpms, client=None, progress=True, drive=None, speed_range=None, margin=0.1):
    """Modes at every speed of `rpms` under `drive` (operating_drive(fmu_file) when None; the
    mean stiffness of a tabulated mesh follows the torque), the mesh frequencies per rpm, and
    the crossings of the mesh orders with the modes within the speed range of interest
    `speed_range` (rpm, the span of `rpms` when None) or within `margin` of it outside, the
    modes there computed as well. Crossings as rows: rpm, mesh, order, mode number, frequency,
    part, label, and where ("inside", or "near" when outside the range)."""
    drive = drive or operating_drive(fmu_file)
    rpms = list(rpms)
    lo, hi = speed_range or (min(rpms), max(rpms))
    edges = [lo * (1 - margin), hi * (1 + margin)]
    computed = run_points(fmu_file, functools.partial(_campbell_task, drive=drive), rpms + edges, client, progress, "campbell")
    modes = computed[: len(rpms)]
    orders = mesh_orders(fmu_file, drive)
    parts = part_names(fmu_file)
    # The speeds of the range and its margins, each with its modes, ascending.
    points = sorted([(r, m) for r, m in zip(rpms, modes) if edges[0] < r < edges[1]] + list(zip(edges, computed[len(rpms):])), key=lambda p: p[0])
    speed = np.array([p[0] for p in points])
    crossings = []
    for n in range(len(modes[0])):
        f = np.array([p[1][n]["frequency"] for p in points])
        for mesh, per_rpm in orders.items():
            for order in ORDERS:
                above = f - order * per_rpm * speed > 0
                for i in np.nonzero(above[:-1] != above[1:])[0]:
                    gap = f[i : i + 2] - order * per_rpm * speed[i : i + 2]
                    rpm = speed[i] + (speed[i + 1] - speed[i]) * gap[0] / (gap[0] - gap[1])
                    mode = points[i if rpm - speed[i] < speed[i + 1] - rpm else i + 1][1][n]
                    where = "inside" if lo <= rpm <= hi else "near"
                    crossings.append({"rpm": rpm, "mesh": mesh, "order": order, "mode": n + 1, "frequency": order * per_rpm * rpm, "part": parts[int(mode["part"]) - 1], "label": mode_label(mode, parts), "where": where})
    crossings.sort(key=lambda c: c["rpm"])
    return modes, orders, crossings


def _campbell_task(fmu, rpm, drive):
    return modes_at(fmu, drive.values(rpm))


def write_campbell(rpms, modes, orders, crossings, fmu_file, out=OUT):
    """campbell_modes.csv (every mode at every speed: frequency in Hz, energy fractions, main
    part, label) and campbell_crossings.csv (the crossings of campbell())."""
    out.mkdir(parents=True, exist_ok=True)
    parts = part_names(fmu_file)
    with open(out / "campbell_modes.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["rpm", "mode", "frequency_Hz", "torsional", "lateral", "axial", "tilt", "mesh_strain", "bearing_strain", "part", "label"])
        for rpm, ms in zip(rpms, modes):
            for n, m in enumerate(ms):
                w.writerow([rpm, n + 1, f"{m['frequency']:.3f}"] + [f"{m[k]:.4f}" for k in ("torsional", "lateral", "axial", "tilt", "mesh_strain", "bearing_strain")] + [parts[int(m["part"]) - 1], mode_label(m, parts)])
    with open(out / "campbell_crossings.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["rpm", "mesh", "order", "mode", "frequency_Hz", "label", "where"])
        for c in crossings:
            w.writerow([f"{c['rpm']:.1f}", c["mesh"], c["order"], c["mode"], f"{c['frequency']:.1f}", c["label"], c["where"]])


def spread(positions, spacing, low, high):
    """Label positions at least `spacing` apart, each as near its own position as the others
    and the bounds [low, high] allow (positions ascending)."""
    out = []
    for y in positions:
        out.append(max(y, low, out[-1] + spacing if out else low))
    for i in range(len(out) - 1, -1, -1):
        out[i] = min(out[i], high if i == len(out) - 1 else out[i + 1] - spacing)
    return out


def plot_campbell(rpms, modes, orders, crossings, fmu_file, path, speed_range=None):
    """The Campbell diagram: each mode's frequency against speed, coloured by its kind of
    motion and labelled at the right edge; the mesh orders, labelled at their ends; the
    crossings (filled inside the speed range of interest, open near it; outside it shaded)."""
    plt = pyplot()
    parts = part_names(fmu_file)
    rpms = np.asarray(rpms)
    left = min([rpms.min()] + [c["rpm"] for c in crossings])
    right = max([rpms.max()] + [c["rpm"] for c in crossings])
    top = 1.15 * ORDERS[-1] * max(orders.values()) * right
    colours = MOTIONS
    fig, ax = plt.subplots(figsize=(12, 7))
    shown = []
    for n in range(len(modes[0])):
        f = np.array([m[n]["frequency"] for m in modes])
        if f.min() <= top:
            label = mode_label(modes[len(modes) // 2][n], parts)
            colour = colours[label.split()[0]]
            ax.plot(rpms, f, color=colour, lw=1.4)
            ax.plot([left, rpms.min()], [f[0]] * 2, ":", color=colour, lw=1)
            ax.plot([rpms.max(), right], [f[-1]] * 2, ":", color=colour, lw=1)
            shown.append((f[-1], f"{n + 1}: {f[-1]:.0f} Hz, {label.replace(' mode, mostly', ',')}", colour))
    shown.sort()
    for (f, text, colour), y in zip(shown, spread([s[0] for s in shown], min(0.04 * top, 1.1 * top / max(len(shown), 1)), 0.0, 1.05 * top)):
        ax.annotate(text, (right, f), (right + 0.02 * (right - left), y), fontsize=8.5, color=colour, va="center", annotation_clip=False, arrowprops={"arrowstyle": "-", "lw": 0.5, "color": "0.6"})
    x = np.array([left, right])
    for (mesh, per_rpm), style in zip(orders.items(), ("-", "--", "-.", ":")):
        for order in ORDERS:
            ax.plot(x, order * per_rpm * x, style, color="0.35", lw=0.8)
            end = min(right, top / (order * per_rpm))
            ax.annotate(f"{order}x {mesh}", (end, order * per_rpm * end), (-4, -4), textcoords="offset points", ha="right", va="top", fontsize=8.5, color="0.2", bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8})
    lo, hi = speed_range or (rpms.min(), rpms.max())
    for a, b in ((left, lo), (hi, right)):
        if b > a:
            ax.axvspan(a, b, color="0.92", zorder=0)
    for c in crossings:
        ax.plot(c["rpm"], c["frequency"], "o", color="tab:red", mfc="tab:red" if c["where"] == "inside" else "none", ms=5)
    ax.set_xlim(left, right)
    ax.set_ylim(0, top)
    ax.set_xlabel("input speed [rpm]", fontsize=11)
    ax.set_ylabel("frequency [Hz]", fontsize=11)
    ax.tick_params(labelsize=10)
    kinds = [plt.Line2D([], [], color=c, lw=1.4) for c in colours.values()]
    marks = [plt.Line2D([], [], marker="o", ls="", color="tab:red"), plt.Line2D([], [], marker="o", ls="", color="tab:red", mfc="none")]
    ax.legend(kinds + marks, [f"{k} mode" for k in colours] + ["crossing in the speed range of interest", "crossing near it, outside"], loc="upper left", fontsize=8.5)
    ax.set_title(f"{train_name(fmu_file)} Campbell diagram: natural frequencies, mesh orders {ORDERS[0]}-{ORDERS[-1]} and their crossings", fontsize=11)
    fig.subplots_adjust(left=0.07, right=0.64, top=0.93, bottom=0.09)
    save(fig, path)


# ---------------------------------------------------------------------------------------------
# Load sharing of parallel paths


def parallel_stages(fmu_file):
    """The FMU's stages of parallel paths, {stage: its meshes}: the [[stage]] tables of its
    train and each planetary set's `<set>.planets` (its sun meshes), those of two meshes or
    more that report `<stage>.load_sharing`. Raises StudyError when there is none."""
    train = train_description(fmu_file)
    found = {st["name"]: st["meshes"] for st in train.get("stage", [])}
    found.update({f"{s['name']}.planets": [f"{s['name']}.sun_planet[{n}]" for n in range(1, s["planets"] + 1)] for s in train.get("planetary", [])})
    found = {st: m for st, m in found.items() if len(m) >= 2 and f"{st}.load_sharing" in variables(fmu_file)}
    if not found:
        raise StudyError(f"this study needs an FMU with a stage of two or more parallel paths ([[stage]] or [[planetary]] in its gear-train file); {pathlib.Path(fmu_file).name} has none")
    return found


def settable(fmu_file, names, what):
    """Raises StudyError unless every name is a parameter of the FMU with a start value."""
    params = {n for n, v in variables(fmu_file).items() if v.causality == "parameter" and v.start is not None}
    unknown = [n for n in names if n not in params]
    if unknown:
        raise StudyError(f"{pathlib.Path(fmu_file).name} has no parameter {listing(unknown)} ({what})")


def load_sharing(fmu, values, stages=None, stop_time=0.02, step=1e-3):
    """Omega of each stage ([Double-input split n.d.] eq. 10-12) after a run from `values`;
    the stages are the FMU's when None."""
    fmu_file = local_fmu(fmu)
    names = list(stages or parallel_stages(fmu_file))
    inst = instance(fmu_file)
    inst.start(values)
    last = inst.record(stop_time, step, [f"{s}.load_sharing" for s in names])[-1]
    return dict(zip(names, map(float, last)))


def _load_sharing_task(fmu, values):
    return load_sharing(fmu, values)


def stiffness_parameters(fmu_file):
    """Every support and torsional stiffness of the FMU, as the parameters that exist (a rigid
    direction has none): its bearings' kx, ky, kz, its shafts' k and its ports' shaft_k. A
    bearing of a planetary set's sun, ring or carrier body gives kx and ky as one pair (a tuple):
    the FMU holds those bodies in the turning carrier frame, where their bearings must stay
    isotropic."""
    train = train_description(fmu_file)
    body = {g["name"]: g.get("body", g["name"]) for g in train["gear"]}
    central = {body.get(m, m) for s in train.get("planetary", []) for m in (s["sun"], s["ring"], s["carrier"])}

    def exists(name):
        return name in variables(fmu_file) and variables(fmu_file)[name].causality == "parameter"

    found = []
    for b in train.get("bearing", []):
        lateral = [f"{b['name']}.{k}" for k in ("kx", "ky") if exists(f"{b['name']}.{k}")]
        found += [tuple(lateral)] if body.get(b["gear"], b["gear"]) in central and len(lateral) == 2 else lateral
        found += [n for n in [f"{b['name']}.kz"] if exists(n)]
    return found + [n for n in [f"{s['name']}.k" for s in train.get("shaft", [])] + [f"{p['name']}.shaft_k" for p in train.get("port", [])] if exists(n)]


def sensitivity(fmu_file, stiffnesses=None, base=None, perturbation=0.075, client=None, progress=True):
    """[Double-input split n.d.] eq. 8: S = |((Omega' - Omega) / Omega) / ((K' - K) / K)| x 100 %
    of every stage for each stiffness raised by `perturbation`, every other value at `base`
    (the FMU's start values otherwise). A stiffness is a parameter name, or a tuple of names
    raised together (keyed "a+b"). The stiffnesses and base are the preset's for
    DoubleInputSplit (its figures' order, a 20 um error in one path of each side) and, for
    another FMU, stiffness_parameters and its own start values. Returns
    {stiffness: {stage: S in %}}."""
    settings = preset(fmu_file)
    parallel_stages(fmu_file)
    groups = [(k,) if isinstance(k, str) else tuple(k) for k in stiffnesses or settings.get("stiffnesses") or stiffness_parameters(fmu_file)]
    base = dict(settings.get("errors", {}) if base is None else base)
    settable(fmu_file, [n for g in groups for n in g] + list(base), "a stiffness or base value of the sensitivity study")
    starts = start_values(fmu_file)
    runs = [dict(base)] + [{**base, **{n: base.get(n, starts[n]) * (1 + perturbation) for n in g}} for g in groups]
    omegas = run_points(fmu_file, _load_sharing_task, runs, client, progress, "sensitivity")
    reference = omegas[0]
    return {"+".join(g): {s: abs((o[s] - reference[s]) / reference[s] / perturbation) * 100 for s in reference} for g, o in zip(groups, omegas[1:])}


def write_sensitivity(table, out=OUT):
    """sensitivity.csv: per stiffness, S of every stage in %."""
    out.mkdir(parents=True, exist_ok=True)
    stage_names = list(next(iter(table.values())))
    with open(out / "sensitivity.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["stiffness"] + [f"S_{s}_percent" for s in stage_names])
        for k, row in table.items():
            w.writerow([k] + [f"{row[s]:.4f}" for s in stage_names])


def plot_sensitivity(table, path, title=None):
    """Bar charts like [Double-input split n.d.] Figs. 5, 6 (supports) and 9, 10 (torsional
    stiffnesses): one panel per stage, one bar per stiffness."""
    plt = pyplot()
    stage_names = list(next(iter(table.values())))
    groups = [("support stiffness", [k for k in table if k.endswith((".kx", ".ky", ".kz"))]), ("torsional stiffness", [k for k in table if not k.endswith((".kx", ".ky", ".kz"))])]
    groups = [g for g in groups if g[1]]
    fig, axes = plt.subplots(len(groups), len(stage_names), figsize=(4 * len(stage_names), 3.5 * len(groups)), squeeze=False)
    for row, (group, keys) in enumerate(groups):
        for col, stage in enumerate(stage_names):
            ax = axes[row][col]
            ax.bar(range(1, len(keys) + 1), [table[k][stage] for k in keys], color="tab:blue" if group.startswith("support") else "tab:orange")
            ax.set_xticks(range(1, len(keys) + 1), [k.replace("_support", "").replace(".shaft_k", ".k") for k in keys], rotation=90, fontsize=6)
            ax.set_title(f"{stage}: {group}", fontsize=9)
            ax.set_ylabel("sensitivity S [%]")
    fig.suptitle(title or "sensitivity of load sharing to each stiffness")
    fig.tight_layout()
    save(fig, path)


def stage_shares(fmu, values, stop_time=0.06, step=2e-5):
    """Load sharing N max_k F_k / sum_k F_k of every stage: of the static start (the FMU's
    `<stage>.load_sharing` before the first step), and of the mesh forces averaged over the
    second half of a run from `values`. Returns (static, mean), each {stage: share}."""
    found = parallel_stages(local_fmu(fmu))
    names = [f"{m}.force" for ms in found.values() for m in ms]
    inst = instance(local_fmu(fmu))
    inst.start(values)
    start = inst.get([f"{st}.load_sharing" for st in found])
    static = {st: float(start[f"{st}.load_sharing"]) for st in found}
    rows = inst.record(stop_time, step, names)
    if not len(rows):
        return static, static
    mean = dict(zip(names, rows[len(rows) // 2 :].mean(axis=0)))
    return static, {st: len(ms) * max(mean[f"{m}.force"] for m in ms) / sum(mean[f"{m}.force"] for m in ms) for st, ms in found.items()}


def _stage_shares_task(fmu, values):
    return stage_shares(fmu, values)


def compound_shafts(fmu_file):
    """The torsional stiffnesses (`<shaft>.k`) of the FMU's compound gears: the [[shaft]]
    tables that join two gears on one body. Raises StudyError when there is none."""
    train = train_description(fmu_file)
    body = {g["name"]: g.get("body", g["name"]) for g in train["gear"]}
    found = [f"{s['name']}.k" for s in train.get("shaft", []) if s["gears"][0] in body and s["gears"][1] in body and body[s["gears"][0]] == body[s["gears"][1]]]
    if not found:
        raise StudyError(f"this study needs an FMU with compound gears (two gears on one body joined by a [[shaft]]); {pathlib.Path(fmu_file).name} has none")
    return found


def compound_shaft_study(fmu_file, stiffnesses=None, shafts=None, base=None, client=None, progress=True):
    """[Jin et al. 2018] sec. 4.2, Fig. 5: the stages' load sharing with every shaft of
    `shafts` at each torsional stiffness of `stiffnesses` (N m/rad). The shafts are the
    preset's four for FaceGearSplit and every compound gear's otherwise; the stiffnesses the
    preset's, or 0.1 to 10 times the shafts' geometric-mean start stiffness. Returns
    {k: (static, mean)} of stage_shares."""
    settings = preset(fmu_file)
    parallel_stages(fmu_file)
    shafts = list(shafts or settings.get("compound_shafts") or compound_shafts(fmu_file))
    settable(fmu_file, shafts, "a shaft stiffness of the compound-shaft study")
    if stiffnesses is None:
        starts = start_values(fmu_file)
        mean = math.exp(np.mean([math.log(starts[s]) for s in shafts]))
        stiffnesses = settings.get("shaft_stiffnesses") or [float(f"{mean * f:.3g}") for f in (0.1, 0.3, 1.0, 3.0, 10.0)]
    runs = [{**(base or {}), **{s: k for s in shafts}} for k in stiffnesses]
    return dict(zip(stiffnesses, run_points(fmu_file, _stage_shares_task, runs, client, progress, "compound shafts")))


# ---------------------------------------------------------------------------------------------
# Coupling degree ([Su et al. 2019] eq. 18)


def dynamic_te(fmu, values, mesh, stop_time=0.04, discard=0.02, step=2.5e-5):
    """Peak-to-peak dynamic TE of `mesh` over the run after `discard`, m."""
    inst = instance(local_fmu(fmu))
    inst.start(values)
    rows = inst.record(stop_time, step, [f"{mesh}.dte"])[int(round(discard / step)):, 0]
    return float(np.ptp(rows))


def _dynamic_te_task(fmu, point):
    values, mesh = point
    return dynamic_te(fmu, values, mesh)


# How the coupling study changes an excitation source ([Su et al. 2019] Table 2 changes a helix
# slope deviation f_Hbeta by 1 um): the parameter it sets, and on what.
SOURCE_CHANGES = {
    "helix_slope": "the helix slope deviation f_Hbeta of the source's driving gears (every planet of a set): flank meshes",
    "path_error": "a path error te_amplitude at mesh frequency on every mesh of the source",
}


def has_flank_meshes(fmu_file):
    return any(n.endswith(".helix_slope") for n in variables(fmu_file))


def excitation_sources(fmu_file, target, change="path_error"):
    """The excitation sources other than `target` in the sense of [Su et al. 2019]: each parallel
    mesh, and each planetary set with all its sun and ring meshes. For change "path_error",
    {source: [mesh, ...]}; for "helix_slope", {source: [gear, ...]}: the driving gear of a
    mesh, the planets of a set, the gears whose f_Hbeta the change sets (flank meshes only).
    Raises StudyError when `target` is no mesh of the FMU or there is no other source."""
    fmu = pathlib.Path(fmu_file).name
    names = [n[: -len(".te_amplitude")] for n in variables(fmu_file) if n.endswith(".te_amplitude")]
    if len(names) < 2:
        raise StudyError(f"this study needs an FMU with two meshes or more (the target and an excitation source); {fmu} has {listing(names)}")
    if target not in names:
        raise StudyError(f"{fmu} has no mesh {target}; its meshes: {listing(names)}")
    sources = {}
    for m in names:
        if m != target:
            sources.setdefault(m.split(".")[0], []).append(m)
    if change == "path_error":
        return sources
    if not has_flank_meshes(fmu_file):
        raise StudyError(f"changing the helix slope needs meshes with waveform = \"flanks\"; {fmu} has none (--flanks studies its flank variant, --change path_error adds a path error instead)")
    driving = {m["name"]: m["gears"][0] for m in train_description(fmu_file).get("mesh", [])}

    def gears_of(mesh):
        # A planet mesh "<set>.sun_planet[n]" or "<set>.ring_planet[n]": the planet "<set>.planet[n]".
        head, _, tail = mesh.partition(".")
        return driving[mesh] if not tail else f"{head}.planet[{tail.split('[')[1]}"

    gears = {s: list(dict.fromkeys(gears_of(m) for m in ms)) for s, ms in sources.items()}
    return {s: [g for g in gs if f"{g}.helix_slope" in variables(fmu_file)] for s, gs in gears.items()}


def flank_variant(fmu_file, folder):
    """The FMU's train with its contact-line and rectangular meshes on their flanks instead,
    packaged by `cargo xtask fmu` into `folder` as <name>Flanks.fmu (tables and all beside it)."""
    import re
    import shutil
    import subprocess

    unpacked = pathlib.Path(extract(fmu_file))
    resources = unpacked / "resources"
    text, count = re.subn(r'waveform\s*=\s*"(contact_lines|rectangular)"', 'waveform = "flanks"', (resources / "train.toml").read_text())
    if count == 0:
        raise StudyError(f"{pathlib.Path(fmu_file).name} has no mesh with waveform = \"contact_lines\" or \"rectangular\" to put on its flanks")
    text = re.sub(r"(?m)^double_pair_ratio\s*=.*$", "", text)
    name = train_name(fmu_file) + "Flanks"
    text = re.sub(r'(?m)^name\s*=\s*"[^"]*"', f'name = "{name}"', text, count=1)
    config = resources / f"{name}.toml"
    config.write_text(text)
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    try:
        subprocess.run(["cargo", "xtask", "fmu", "--config", str(config), "--out", str(folder)], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    finally:
        shutil.rmtree(unpacked, ignore_errors=True)
    return str(folder / f"{name}.fmu")


def coupling_degrees(fmu_file, target, sources, change=1e-6, base=None, client=None, progress=True, parameter="te_amplitude"):
    """[Su et al. 2019] eq. 18: delta = (TE_dyn2 - TE_dyn1) / TE_dyn2 x 100 %, TE_dyn1 the dynamic TE
    (peak-to-peak) of `target` as it is and TE_dyn2 with one excitation source changed: the
    `parameter` of everything the source lists set to `change` (m): "te_amplitude", a path error
    at mesh frequency on its meshes, or "helix_slope", the f_Hbeta of its gears (flank meshes;
    the paper changes it by 1 um). `sources` maps a source to its meshes or gears
    (`excitation_sources`). Returns TE_dyn1 and {source: (TE_dyn2, delta in %)}."""
    base = dict(base or {})
    names = list(sources)
    runs = [(base, target)] + [({**base, **{f"{m}.{parameter}": change for m in sources[s]}}, target) for s in names]
    te = run_points(fmu_file, _dynamic_te_task, runs, client, progress, "coupling")
    return te[0], {s: (t, (t - te[0]) / t * 100) for s, t in zip(names, te[1:])}


# ---------------------------------------------------------------------------------------------
# Command line


def dask_client(address):
    """A dask.distributed Client: a LocalCluster of this machine's cores (address "local") or the
    scheduler at `address`."""
    from distributed import Client, LocalCluster

    if address == "local":
        return Client(LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True, dashboard_address=None))
    return Client(address)


# ---------------------------------------------------------------------------------------------
# Efficiency map

EFFICIENCY_STOP = 0.06  # s per point: the start's transient decays in a few mesh periods
EFFICIENCY_DISCARD = 0.03  # s left out; the means are over the rest
EFFICIENCY_STEP = 2e-4  # communication step, s: the FMU's powers are means over each step
LOAD_FRACTIONS = (0.1, 0.25, 0.5, 0.75, 1.0, 1.25)  # of the start torque, the default load grid


def loss_values(fmu_file, friction=None, oil=None, settings=()):
    """Parameter values of a loss study, on every cylindrical mesh (a face-gear mesh takes no
    friction): `friction` as its constant friction_coefficient, or `oil` = (viscosity, Pa s;
    roughness Ra, m) for ISO/TR 14179-2's coefficient; then `settings` (NAME=VALUE texts, any
    parameter of the FMU). Raises StudyError naming what the FMU lacks."""
    values = {}
    if friction is not None or oil is not None:
        train = train_description(fmu_file)
        face = {g["name"] for g in train["gear"] if "face" in g}
        face_meshes = {m["name"] for m in train.get("mesh", []) if face & set(m["gears"])}
        cylindrical = [m for m in meshes(fmu_file) if m not in face_meshes and f"{m}.friction_coefficient" in variables(fmu_file)]
        if not cylindrical:
            raise StudyError(f"{pathlib.Path(fmu_file).name} has no cylindrical mesh whose friction a study can set")
        for m in cylindrical:
            if oil is None:
                values.update({f"{m}.friction_coefficient": friction, f"{m}.oil_viscosity": 0.0})
            else:
                values.update({f"{m}.friction_coefficient": 0.0, f"{m}.oil_viscosity": oil[0], f"{m}.roughness": oil[1]})
    known = variables(fmu_file)
    for text in settings:
        name, _, value = text.partition("=")
        if name not in known or known[name].causality != "parameter":
            raise StudyError(f"--set {text}: {pathlib.Path(fmu_file).name} has no parameter {name!r}")
        values[name] = float(value)
    return values


def efficiency_point(fmu, point, drive, extra, stop_time=EFFICIENCY_STOP, discard=EFFICIENCY_DISCARD, step=EFFICIENCY_STEP):
    """One point of the map: the FMU at (rpm of the input port, torque of the load port) with
    the parameter values `extra`; the means over the window after `discard` of every port's
    power, every mesh's and bearing's loss and the train's (W), and the efficiency 1 - loss / power
    in (what the ports take out over what they put in at a steady run, without the swing of the
    stored energy that a short window holds)."""
    rpm, torque = point
    fmu_file = local_fmu(fmu)
    inst = instance(fmu_file)
    speed, torques = ports(fmu_file)
    train = train_description(fmu_file)
    losses = [f"{m}.power_loss" for m in meshes(fmu_file)] + [f"{b['name']}.power_loss" for b in train.get("bearing", [])]
    names = [f"{p}.power" for p in [*speed, *torques]] + ["train.power_loss"] + losses
    values = {**drive.values(rpm), f"{drive.load}.torque": torque, **extra}
    inst.start(values)
    rows = inst.record(stop_time, step, names)[int(round(discard / step)):]
    mean = dict(zip(names, map(float, rows.mean(axis=0))))
    powers = [mean[f"{p}.power"] for p in [*speed, *torques]]
    power_in = sum(p for p in powers if p > 0)
    power_out = -sum(p for p in powers if p < 0)
    loss = mean["train.power_loss"]
    return {"rpm": rpm, "torque": torque, "power_in": power_in, "power_out": power_out, "loss": loss, "efficiency": 1 - loss / power_in if power_in > 0 else float("nan"), "losses": {n: mean[n] for n in losses}}


def efficiency_map(fmu_file, rpms, torques, client=None, progress=True, drive=None, extra=None):
    """The efficiency map: efficiency_point at every speed (rpm) and load torque (N m)."""
    drive = drive or operating_drive(fmu_file)
    if drive.load is None:
        _, torque = ports(fmu_file)
        drive.load = pick_port(fmu_file, torque, None, "torque", "--load-port")
    points = [(r, t) for t in torques for r in rpms]
    task = functools.partial(efficiency_point, drive=drive, extra=dict(extra or {}))
    return run_points(fmu_file, task, points, client, progress, "efficiency map")


def write_efficiency(results, out=OUT):
    """efficiency_map.csv: one row per point; efficiency_table.csv: the efficiency as a table,
    load torques down, speeds across (the map a vehicle model looks up)."""
    out.mkdir(parents=True, exist_ok=True)
    losses = list(results[0]["losses"])
    with open(out / "efficiency_map.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["rpm", "load_torque_Nm", "power_in_W", "power_out_W", "loss_W", "efficiency"] + [f"{n}_W" for n in losses])
        for r in results:
            w.writerow([f"{r['rpm']:g}", f"{r['torque']:g}", f"{r['power_in']:.6g}", f"{r['power_out']:.6g}", f"{r['loss']:.6g}", f"{r['efficiency']:.6f}"] + [f"{r['losses'][n]:.6g}" for n in losses])
    rpms = sorted({r["rpm"] for r in results})
    torques = sorted({r["torque"] for r in results}, key=abs)
    table = {(r["rpm"], r["torque"]): r["efficiency"] for r in results}
    with open(out / "efficiency_table.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["load_torque_Nm \\ rpm"] + [f"{x:g}" for x in rpms])
        for t in torques:
            w.writerow([f"{t:g}"] + [f"{table[(x, t)]:.6f}" for x in rpms])


# An efficiency map whose points span less than this (percentage points) is flat: drawn as one
# level and said so, not as contours of its last digits.
FLAT_EFFICIENCY = 0.05


def efficiency_levels(z):
    """Contour levels a person reads for efficiencies z (%): whole steps of 1, 2 or 5 times a
    power of ten, 4 to 12 of them, and the decimals they need; None where the map is flat
    (spans less than FLAT_EFFICIENCY), with the note that says so."""
    low, high = float(np.min(z)), float(np.max(z))
    span = high - low
    if span < FLAT_EFFICIENCY:
        return None, 0, f"flat within {span:.3f} % (from {low:.2f} to {high:.2f} %)"
    for step in (s * 10.0**e for e in range(-3, 3) for s in (1, 2, 5)):
        if span / step <= 12:
            break
    levels = np.arange(math.floor(low / step) * step, math.ceil(high / step) * step + step / 2, step)
    decimals = max(0, -math.floor(math.log10(step) + 1e-9))
    return levels, decimals, f"from {low:.{decimals}f} to {high:.{decimals}f} %"


def plot_efficiency(results, path, title=None):
    """Efficiency (%) over speed (rpm) and load torque (|N m|): filled contours at levels a
    person reads, labelled lines, or one colour and the word where the map is flat."""
    plt = pyplot()
    rpms = sorted({r["rpm"] for r in results})
    torques = sorted({r["torque"] for r in results}, key=abs)
    table = {(r["rpm"], r["torque"]): r["efficiency"] for r in results}
    z = np.array([[100 * table[(x, t)] for x in rpms] for t in torques])
    fig, ax = plt.subplots(figsize=(10, 6))
    x, y = np.array(rpms), np.abs(np.array(torques))
    levels, decimals, note = efficiency_levels(z)
    if len(rpms) > 1 and len(torques) > 1 and levels is not None:
        filled = ax.contourf(x, y, z, levels=levels, cmap="viridis")
        fig.colorbar(filled, ax=ax, label="efficiency, %", format=f"%.{decimals}f")
        lines = ax.contour(x, y, z, levels=levels, colors="white", linewidths=0.6)
        ax.clabel(lines, fmt=f"%.{decimals}f", fontsize=7)
    elif len(rpms) > 1 and len(torques) > 1:
        ax.pcolormesh(x, y, np.zeros_like(z), cmap="viridis", shading="nearest", vmin=-1, vmax=1)
    else:
        ax.plot(x if len(rpms) > 1 else y, z.ravel(), "o-")
    ax.set_xlabel("input speed, rpm")
    ax.set_ylabel("load torque, N m")
    ax.set_title(f"{title or 'efficiency map'}\n{note}")
    save(fig, path)


def number_list(text):
    """argparse type of a comma-separated list of numbers."""
    try:
        values = [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers separated by commas, such as -100,-200,-400; got {text!r}") from None
    if not all(map(math.isfinite, values)):
        raise argparse.ArgumentTypeError(f"expected finite numbers; got {text!r}")
    return values


def speed_grid(text):
    """argparse type of --speeds: start:stop:step in rpm, 0 < start <= stop, step > 0."""
    try:
        start, stop, step = (float(x) for x in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected start:stop:step in rpm, such as 100:12000:100; got {text!r}") from None
    if not (0 < start <= stop and step > 0) or (stop - start) / step > 1e5:
        raise argparse.ArgumentTypeError(f"expected start:stop:step in rpm with 0 < start <= stop, step > 0 and at most 100000 speeds, such as 100:12000:100; got {text!r}")
    return list(np.arange(start, stop + step / 2, step))


def speed_range(text):
    """argparse type of --range: start:stop in rpm, 0 < start <= stop."""
    try:
        start, stop = (float(x) for x in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected start:stop in rpm, such as 2000:6000; got {text!r}") from None
    if not 0 < start <= stop:
        raise argparse.ArgumentTypeError(f"expected start:stop in rpm with 0 < start <= stop, such as 2000:6000; got {text!r}")
    return start, stop


def positive(text):
    """argparse type of a positive number."""
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value > 0 or not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a positive number; got {text!r}")
    return value


def positive_list(text):
    """argparse type of a comma-separated list of positive numbers."""
    try:
        return [positive(x) for x in text.split(",")]
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(f"expected positive numbers separated by commas, such as 5e4,1e5,2e5; got {text!r}") from None


def fmu_argument(text):
    """argparse type of --fmu: an FMU packaged by this project (it holds resources/train.toml)."""
    path = pathlib.Path(text)
    if not path.is_file():
        raise argparse.ArgumentTypeError(f"{text} does not exist (the presets are packaged into build/ by `cargo xtask fmu`, any gear-train file by `cargo xtask fmu --config FILE`)")
    try:
        with zipfile.ZipFile(path) as z:
            names = set(z.namelist())
    except zipfile.BadZipFile:
        raise argparse.ArgumentTypeError(f"{text} is not an FMU (not a zip archive)") from None
    if not {"modelDescription.xml", "resources/train.toml"} <= names:
        raise argparse.ArgumentTypeError(f"{text} is not an FMU packaged by this project (it needs modelDescription.xml and resources/train.toml)")
    return str(path)


def load_curve_argument(text):
    """argparse type of --load-curve: a readable rpm,torque CSV file."""
    try:
        read_load_curve(text)
    except OSError as e:
        raise argparse.ArgumentTypeError(f"cannot read {text}: {e.strerror}") from None
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None
    return text


DRIVE_HELP = """\
The input port is the FMU's speed-driven port (its `<port>.speed` is an input); other
speed-driven ports follow in proportion to their start speeds. The load is every torque-driven
port at the FMU's start torque, unless --load-curve gives one; for the EvReducer preset itself
it is the motor torque curve of [Nilsson 2013] Fig. 3.9 times the speed ratio. The command
prints which load it applies."""


def build_parser():
    formatter = argparse.RawDescriptionHelpFormatter
    paragraphs = __doc__.split("\n\n")
    parser = argparse.ArgumentParser(prog="studies.py", description="Studies of the gear-train FMUs of this project, with fmpy.\n\n" + "\n\n".join(paragraphs[3:5]), epilog=paragraphs[5], formatter_class=formatter)
    commands = parser.add_subparsers(dest="study", required=True, metavar="COMMAND")

    def command(name, preset_name, summary, text):
        p = commands.add_parser(name, help=summary, description=f"{summary}.\n\n{text}", formatter_class=formatter)
        p.add_argument("--fmu", type=fmu_argument, default=str(ROOT / "build" / f"{preset_name}.fmu"), metavar="PATH", help=f"the FMU to study (default: build/{preset_name}.fmu)")
        p.add_argument("--out", type=pathlib.Path, default=OUT, metavar="DIR", help="folder of the CSV and PNG files (default: build/studies)")
        p.add_argument("--dask", nargs="?", const="local", metavar="ADDRESS", help="run the operating points on a Dask cluster: a LocalCluster of this machine, or the scheduler at ADDRESS (tcp://host:8786)")
        p.set_defaults(command=p)
        return p

    def drive_options(p):
        p.add_argument("--speeds", type=speed_grid, default="100:12000:100", metavar="START:STOP:STEP", help="speeds of the input port in rpm (default 100:12000:100)")
        p.add_argument("--input-port", metavar="NAME", help="the speed-driven port whose speed the study sets (needed when the FMU has several)")
        p.add_argument("--load-port", metavar="NAME", help="the torque-driven port the load curve acts on (needed when the FMU has several)")
        p.add_argument("--load-curve", type=load_curve_argument, metavar="FILE.csv", help="torque-speed curve: rows rpm,torque (rpm of the input port; N m on the load port, negative for a load); linear between rows, held beyond the ends; an optional header row")

    p = command("sweep", "EvReducer", "speed sweep: spectra, waterfall and order tracks", f"""\
At each speed the FMU runs for --stop-time s; after the first --discard s every mesh's dynamic
TE (`<mesh>.dte`) and every bearing force (`<bearing>.fx/.fy/.fz`) is sampled (40 kHz, faster
when a fifth mesh harmonic or a natural frequency needs it) and Hann-windowed into an amplitude
spectrum; the mean of each signal and mesh force is kept ([Nilsson 2013] sec. 3.4).

{DRIVE_HELP}

Writes, in --out:
  sweep_orders.csv             order tracks: amplitude of mesh orders 1-3 of every mesh in
                               every signal per speed (rpm; N m; Hz; m for a TE, N for a force)
  sweep_mean.csv               per speed the load torques (N m) and the mean of every signal and
                               mesh force (m, N)
  sweep_spectrum_<signal>.csv  per signal the spectra, speed by 10 Hz peak-hold bins (m or N)
  <train>_waterfall.png        waterfall: dB re 1 um (TE) or 1 N (force) over frequency (kHz) and
                               speed (rpm), 50 dB range, mesh orders and natural frequencies behind
  <train>_order_tracks.png     order amplitude (um or N) against speed (rpm), natural-frequency
                               crossings marked""")
    drive_options(p)
    p.add_argument("--stop-time", type=positive, default=STOP_TIME, metavar="S", help=f"simulated time per speed, s (default {STOP_TIME})")
    p.add_argument("--discard", type=float, default=DISCARD, metavar="S", help=f"start transient left out of the spectra, s (default {DISCARD}); the spectral resolution is 1 / (stop time - discard)")
    p.add_argument("--signals", nargs="+", metavar="SIGNAL", help="signals of the plots (default: the first meshes' dte and the bearing force with the largest line)")

    p = command("campbell", "EvReducer", "Campbell diagram: natural frequencies against speed, mesh orders, crossings", f"""\
At each speed the FMU is initialised under the load below and its natural frequencies
(`mode[n].frequency`, Hz) are read with where each mode's energy sits; a mesh order k crosses a
mode where k times the mesh frequency (teeth times speed) equals its natural frequency. The
crossings inside the speed range of interest (--range, default the span of --speeds) and within
10 % outside it are printed (rpm, mesh, order, mode, Hz, the mode's kind and part), written and
marked.

{DRIVE_HELP}

Writes, in --out:
  campbell_modes.csv      every mode at every speed: rpm, Hz, energy fractions, part, label
  campbell_crossings.csv  the crossings: rpm, mesh, order, mode, Hz, label, inside or near
  <train>_campbell.png    the diagram: Hz against rpm""")
    drive_options(p)
    p.add_argument("--range", type=speed_range, metavar="START:STOP", help="speed range of interest in rpm (default: the span of --speeds)")

    command("sensitivity", "DoubleInputSplit", "sensitivity of the load sharing to each stiffness", """\
The load sharing coefficient Omega of every stage of parallel paths (`<stage>.load_sharing`)
after 0.02 s, with each support and torsional stiffness raised by 7.5 % in turn; the sensitivity
S = |dOmega / Omega| / (dK / K) x 100 % ([Double-input split n.d.] eq. 8). For the
DoubleInputSplit preset the stiffnesses of its Figs. 5, 6, 9, 10 with a 20 um error in one path of each
side; for another FMU every bearing kx, ky, kz, shaft k and port shaft_k with its start values
(kx and ky together for a planetary set's sun, ring and carrier: they must stay isotropic).
Needs an FMU with a stage of two or more parallel paths.

Writes, in --out:
  sensitivity.csv            per stiffness S of every stage, %
  <train>_sensitivity.png    bar charts, one panel per stage""")

    p = command("compound-shafts", "FaceGearSplit", "load sharing against the compound shafts' torsional stiffness", """\
Every compound gear shaft at each stiffness in turn; for every stage the load sharing
N max F / sum F of the static start and of the mesh forces averaged over 0.03-0.06 s ([Jin et
al. 2018] sec. 4.2, Fig. 5). For the FaceGearSplit preset its four compound gear shafts at
5e4-2e6 N m/rad; for another FMU every [[shaft]] joining two gears on one body. Needs an FMU
with a stage of two or more parallel paths and a compound gear.

Writes, in --out:
  compound_shafts.csv    per stiffness (N m/rad) the static and mean share of every stage""")
    p.add_argument("--stiffnesses", type=positive_list, metavar="K1,K2,...", help="torsional stiffnesses, N m/rad (default: the preset's, or 0.1-10 times the shafts' start values)")

    p = command("coupling", "AutomaticD4", "coupling degree of each excitation source with one mesh", """\
The peak-to-peak dynamic TE of the target mesh over 0.02-0.04 s as it is (TE_dyn1) and with one
excitation source changed by 1 um at a time (TE_dyn2): each other mesh of a gear pair, each
planetary set with all its meshes. On flank meshes (waveform = "flanks") the change is the
paper's, the helix slope deviation f_Hbeta of the source's driving gear (every planet of a set);
otherwise, or with --change path_error, a path error at mesh frequency on its meshes. --flanks
puts the FMU's contact-line meshes on their flanks first (packaged beside the results). The
coupling degree (TE_dyn2 - TE_dyn1) / TE_dyn2 x 100 % ([Su et al. 2019] eq. 18, Tables 2-4) is
printed with TE_dyn in um and the sources in order of |coupling degree|. Needs two meshes or more.

Writes, in --out:
  coupling_degree.csv    per changed source TE_dyn (um), its difference (um), coupling degree (%)""")
    p.add_argument("--target", metavar="MESH", help="the mesh whose dynamic TE is watched (default: G47 for AutomaticD4, else the first mesh)")
    p.add_argument("--change", choices=sorted(SOURCE_CHANGES), help="what changes a source by 1 um (default: helix_slope on flank meshes, else path_error)")
    p.add_argument("--flanks", action="store_true", help="study the FMU's variant with its contact-line and rectangular meshes on their flanks")

    p = command("efficiency", "EvReducer", "efficiency map: efficiency and losses over speed and load torque", f"""\
At each input speed and load torque the FMU runs {EFFICIENCY_STOP} s; over the last {EFFICIENCY_STOP - EFFICIENCY_DISCARD:g} s the
mean power of every port (`<port>.power`), the losses of every mesh and bearing
(`<mesh>.power_loss`, `<bearing>.power_loss`) and of the train (`train.power_loss`) are taken;
the efficiency is 1 - loss / power in (the ports' power out over in at a steady run). The losses are the
FMU's: its meshes' friction (friction_coefficient, or ISO/TR 14179-2's coefficient from
oil_viscosity and roughness), its bearings' drag and friction, and every damper. --friction
sets one coefficient on every cylindrical mesh, --oil-viscosity with --roughness ISO/TR
14179-2's, which follows the load and speed; --set any parameter.

{DRIVE_HELP}

Writes, in --out:
  efficiency_map.csv       per point: rpm, load torque (N m), power in and out, loss (W),
                           efficiency, and the loss of every mesh and bearing (W)
  efficiency_table.csv     the efficiency, load torques down, speeds across
  <train>_efficiency.png   the map: efficiency (%) over speed (rpm) and load torque (N m)""")
    p.add_argument("--speeds", type=speed_grid, default="1000:12000:1000", metavar="START:STOP:STEP", help="speeds of the input port in rpm (default 1000:12000:1000)")
    p.add_argument("--torques", type=number_list, metavar="T1,T2,...", help=f"load torques on the load port, N m, as its torque input (negative for a load, written --torques=-200,-400; default {', '.join(map(str, LOAD_FRACTIONS))} times its start torque)")
    p.add_argument("--input-port", metavar="NAME", help="the speed-driven port whose speed the study sets (needed when the FMU has several)")
    p.add_argument("--load-port", metavar="NAME", help="the torque-driven port the torques act on (needed when the FMU has several)")
    p.add_argument("--friction", type=float, metavar="MU", help="constant friction coefficient of every cylindrical mesh (default: the FMU's)")
    p.add_argument("--oil-viscosity", type=positive, metavar="PA_S", help="instead, ISO/TR 14179-2's coefficient on every cylindrical mesh: the oil's dynamic viscosity, Pa s (30 mPa s = 0.03)")
    p.add_argument("--roughness", type=positive, metavar="M", help="with --oil-viscosity: the flanks' mean roughness Ra, m (ground: 4e-7)")
    p.add_argument("--set", nargs="+", default=(), metavar="NAME=VALUE", help="parameters to set at every point, such as input_bearing.drag_torque=0.1")
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        run(args)
    except StudyError as e:
        args.command.error(str(e))


def run(args):
    """Runs the command of parsed arguments; StudyError when the FMU lacks what it needs."""
    fmu, out = args.fmu, args.out
    name = train_name(fmu)
    if args.study in ("sweep", "campbell"):
        drive = operating_drive(fmu, args.input_port, args.load_port, args.load_curve)
        orders = mesh_orders(fmu, drive)
        print(f"{name}: speed set on {drive.input}" + "".join(f", {p} at {r:.4g} x its speed" for p, r in drive.followers.items()) + f"; load: {drive.source}")
    if args.study == "sweep":
        if not 0 <= args.discard < args.stop_time:
            raise StudyError(f"--discard {args.discard} must lie in [0, --stop-time {args.stop_time})")
        panels = args.signals
        unknown = [s for s in panels or [] if s not in signals(fmu)]
        if unknown:
            raise StudyError(f"{pathlib.Path(fmu).name} records no signal {listing(unknown)}; its signals: {listing(signals(fmu))}")
    client = dask_client(args.dask) if args.dask else None
    try:
        if args.study == "sweep":
            rpms = args.speeds
            step = sample_step(fmu, drive, max(rpms), orders)
            results = sweep(fmu, rpms, client, stop_time=args.stop_time, discard=args.discard, drive=drive, step=step)
            write_sweep(results, orders, out)
            panels = panels or default_panels(results)
            top = min(1 / (2 * step), 1.15 * ORDERS[-1] * max(orders.values()) * max(rpms))
            plot_waterfall(results, orders, out / f"{name}_waterfall.png", panels, max_frequency=top, title=f"{name} speed sweep; load: {drive.source}")
            plot_order_tracks(out / "sweep_orders.csv", out / f"{name}_order_tracks.png", panels, results[len(results) // 2]["modes"], title=f"{name} order tracks (circles: an order meets natural frequency n)")
            print(f"{len(rpms)} speeds, sampled at {1 / step / 1e3:.0f} kHz; largest order amplitude per mesh in {panels[0]}:")
            for mesh, per_rpm in orders.items():
                for order in ORDERS:
                    track = [order_amplitude(r, panels[0], per_rpm, order) for r in results]
                    i = int(np.nanargmax(track))
                    scale, unit = display(panels[0])
                    print(f"  {mesh} {order}x: {track[i] * scale:.4g} {unit} at {rpms[i]:.0f} rpm ({order * per_rpm * rpms[i]:.0f} Hz)")
            for mesh in meshes(fmu):
                force = [r["mean"][f"{mesh}.force"] for r in results]
                print(f"  mean force of {mesh}: {min(force):.1f} to {max(force):.1f} N")
            print(f"wrote {out / 'sweep_orders.csv'}, {out / 'sweep_mean.csv'}, {out}/sweep_spectrum_<signal>.csv, {out / f'{name}_waterfall.png'}, {out / f'{name}_order_tracks.png'}")
        elif args.study == "campbell":
            rpms = args.speeds
            modes, orders, crossings = campbell(fmu, rpms, client, drive=drive, speed_range=args.range)
            write_campbell(rpms, modes, orders, crossings, fmu, out)
            plot_campbell(rpms, modes, orders, crossings, fmu, out / f"{name}_campbell.png", args.range)
            lo, hi = args.range or (min(rpms), max(rpms))
            print(f"crossings of mesh orders {ORDERS[0]}-{ORDERS[-1]} with the modes in {lo:.0f}-{hi:.0f} rpm and within 10 % of it:")
            print("rpm".rjust(8) + "  " + "mesh".ljust(16) + "order  mode  frequency  where   the mode")
            for c in crossings:
                print(f"{c['rpm']:8.0f}  {c['mesh']:16s}{c['order']:5d}{c['mode']:6d}{c['frequency']:9.0f} Hz  {c['where']:7s} {c['label']}")
            print(f"wrote {out / 'campbell_modes.csv'}, {out / 'campbell_crossings.csv'}, {out / f'{name}_campbell.png'}")
        elif args.study == "coupling":
            target = args.target or preset(fmu).get("target") or next(iter(meshes(fmu)), None)
            if args.flanks:
                fmu = flank_variant(fmu, out)
                name = train_name(fmu)
            change = args.change or ("helix_slope" if has_flank_meshes(fmu) else "path_error")
            sources = excitation_sources(fmu, target, change)
            parameter = "te_amplitude" if change == "path_error" else "helix_slope"
            te1, rows = coupling_degrees(fmu, target, sources, client=client, parameter=parameter)
            out.mkdir(parents=True, exist_ok=True)
            with open(out / "coupling_degree.csv", "w", newline="") as fh:
                w = csv.writer(fh)
                w.writerow(["changed source", "TE_dyn_um", "difference_um", "coupling_degree_percent"])
                w.writerow(["none", f"{te1 * 1e6:.4f}", "0", "0"])
                for s, (te2, degree) in rows.items():
                    w.writerow([s, f"{te2 * 1e6:.4f}", f"{(te2 - te1) * 1e6:.4f}", f"{degree:.3f}"])
            print(f"dynamic TE (p-p) of {target}, {name}, 1 um of {SOURCE_CHANGES[change]}, one excitation source at a time ([Su et al. 2019] Tables 2-4)")
            print("condition".ljust(22) + "TE_dyn [um]".rjust(13) + "difference".rjust(12) + "coupling degree [%]".rjust(21))
            print("1 (as it is)".ljust(22) + f"{te1 * 1e6:13.4f}" + f"{0:12.4f}" + f"{0:21.3f}")
            for i, (s, (te2, degree)) in enumerate(rows.items()):
                print(f"{i + 2} ({s})".ljust(22) + f"{te2 * 1e6:13.4f}" + f"{(te2 - te1) * 1e6:12.4f}" + f"{degree:21.3f}")
            print("order of |coupling degree|: " + " > ".join(sorted(rows, key=lambda s: -abs(rows[s][1]))))
            print(f"wrote {out / 'coupling_degree.csv'}")
        elif args.study == "compound-shafts":
            table = compound_shaft_study(fmu, args.stiffnesses, client=client)
            stage_names = list(next(iter(table.values()))[0])
            out.mkdir(parents=True, exist_ok=True)
            with open(out / "compound_shafts.csv", "w", newline="") as fh:
                w = csv.writer(fh)
                w.writerow(["compound_shaft_k"] + [f"{st}_{kind}" for st in stage_names for kind in ("static", "mean")])
                for k, (static, mean) in table.items():
                    w.writerow([f"{k:g}"] + [f"{row[st]:.6f}" for st in stage_names for row in (static, mean)])
            print(f"{name}: load sharing N max F / sum F per stage against the compound shafts' torsional stiffness ([Jin et al. 2018] Fig. 5)")
            print("static start | mean force over 0.03-0.06 s")
            print("k [N m/rad]".ljust(12) + "".join(st.rjust(22) for st in stage_names))
            for k, (static, mean) in table.items():
                print(f"{k:<12.3g}" + "".join(f"{static[st]:11.5f} |{mean[st]:9.5f}" for st in stage_names))
            print(f"wrote {out / 'compound_shafts.csv'}")
        elif args.study == "efficiency":
            drive = operating_drive(fmu, args.input_port, args.load_port)
            _, torque = ports(fmu)
            drive.load = pick_port(fmu, torque, args.load_port, "torque", "--load-port")
            torques = args.torques or [f * torque[drive.load] for f in LOAD_FRACTIONS]
            if (args.oil_viscosity is None) != (args.roughness is None):
                raise StudyError("--oil-viscosity and --roughness go together (ISO/TR 14179-2's coefficient needs both)")
            if args.oil_viscosity is not None and args.friction is not None:
                raise StudyError("give --friction (a constant coefficient) or --oil-viscosity with --roughness (ISO/TR 14179-2's), not both")
            oil = (args.oil_viscosity, args.roughness) if args.oil_viscosity is not None else None
            extra = loss_values(fmu, args.friction, oil, args.set)
            results = efficiency_map(fmu, args.speeds, torques, client, drive=drive, extra=extra)
            write_efficiency(results, out)
            how = f" (mu = {args.friction:g})" if args.friction is not None else (f" (ISO/TR 14179-2, {1e3 * oil[0]:g} mPa s, Ra {1e6 * oil[1]:g} um)" if oil else "")
            plot_efficiency(results, out / f"{name}_efficiency.png", f"{name}: efficiency over speed and load{how}")
            best = max(results, key=lambda r: r["efficiency"])
            worst = min(results, key=lambda r: r["efficiency"])
            print(f"{name}: speed on {drive.input}, load on {drive.load}; {len(results)} points")
            print(f"  efficiency {100 * worst['efficiency']:.3f} % at {worst['rpm']:.0f} rpm, {worst['torque']:g} N m to {100 * best['efficiency']:.3f} % at {best['rpm']:.0f} rpm, {best['torque']:g} N m")
            print(f"wrote {out / 'efficiency_map.csv'}, {out / 'efficiency_table.csv'}, {out / f'{name}_efficiency.png'}")
        else:
            table = sensitivity(fmu, client=client)
            write_sensitivity(table, out)
            plot_sensitivity(table, out / f"{name}_sensitivity.png", f"{name}: sensitivity of load sharing to +7.5 % stiffness ([Double-input split n.d.] eq. 8)")
            stage_names = list(next(iter(table.values())))
            print("stiffness".ljust(26) + "".join(s.rjust(18) for s in stage_names) + "   (S of eq. 8, %)")
            for k, row in table.items():
                print(k.ljust(26) + "".join(f"{row[s]:18.3f}" for s in stage_names))
            print(f"wrote {out / 'sensitivity.csv'}, {out / f'{name}_sensitivity.png'}")
    finally:
        if client is not None:
            client.close()


if __name__ == "__main__":
    main()
