"""The studies gear engineers run on the gear-train FMUs, with fmpy: a speed sweep with spectra
and a waterfall plot (seed 003 sec. 3.3), a Campbell diagram with labelled modes, seed 001's
load-sharing sensitivity study (eq. 8), seed 002's compound-shaft stiffness study and seed 004's
coupling degree (eq. 18). Importable (`import studies`) and runnable:

    python examples/studies.py sweep        [--speeds 100:12000:100] [--dask [ADDRESS]]
    python examples/studies.py campbell     [--speeds 100:12000:100]
    python examples/studies.py sensitivity  [--dask [ADDRESS]]
    python examples/studies.py coupling     [--dask [ADDRESS]]
    python examples/studies.py compound-shafts [--dask [ADDRESS]]

Every operating point is an independent FMU instance. `--dask` runs the points as tasks of a
dask.distributed cluster: a LocalCluster on this machine, or the scheduler at ADDRESS
(tcp://host:8786); the FMU travels to the workers with the tasks, and so does this module.
Build the FMUs first with `cargo xtask fmu`; results go to build/studies/."""

import argparse
import csv
import functools
import hashlib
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


def train_description(fmu_file):
    """The gear-train file inside an FMU (resources/train.toml), parsed."""
    with zipfile.ZipFile(fmu_file) as z:
        return tomllib.loads(z.read("resources/train.toml").decode())


def start_values(fmu_file):
    return {v.name: float(v.start) for v in read_model_description(fmu_file).modelVariables if v.start is not None}


# ---------------------------------------------------------------------------------------------
# Operating points of EvReducer (seed 003)

EV_RATIO = (51 / 19) * (83 / 23)  # output torque / motor torque of EvReducer (seed 003 sec. 1.2)


# Maximum continuous motor torque of seed 003 Fig. 3.9 at the speeds its text names (rpm, N m):
# 165.5 N m at 100 rpm, 158 N m at 6000 rpm and 102.5 N m at 9000 rpm (sec. 4.1),
# 60 N m at 12000 rpm (sec. 3.3); linear between them (the bench's sweep uses the same points).
MOTOR_CURVE = ([100.0, 6000.0, 9000.0, 12000.0], [165.5, 158.0, 102.5, 60.0])


def motor_torque(rpm):
    """Motor torque on the curve of seed 003 Fig. 3.9, N m."""
    return np.interp(rpm, *MOTOR_CURVE)


def ev_operating_point(rpm):
    """Start values of EvReducer at a motor speed on the torque curve."""
    return {"input.speed": rpm * np.pi / 30, "output.torque": -float(motor_torque(rpm)) * EV_RATIO}


def amplitude_spectrum(signal, step):
    """Single-sided amplitude spectrum (a sinusoid of amplitude A gives A) of a signal minus its
    mean, with a Hann window: frequencies (Hz) and amplitudes."""
    window = np.hanning(len(signal))
    spectrum = np.fft.rfft((signal - signal.mean()) * window)
    return np.fft.rfftfreq(len(signal), step), 2 * np.abs(spectrum) / window.sum()


# 40 kHz: Nyquist 20 kHz lies above every natural frequency of EvReducer (highest 6.7 kHz) and
# above the 5th mesh harmonic of the first contact at 12000 rpm (19 kHz), so no mesh harmonic of
# interest aliases (seed 003 sec. 5 reports aliasing of its 1 kHz-sampled housing response).
SAMPLE_STEP = 2.5e-5
STOP_TIME = 0.508  # seed 003 sec. 3.3: 0.508 s per operating point
DISCARD = 0.108  # transient left out; the FFT window is the last 0.4 s (2.5 Hz resolution)


def signals(fmu_file):
    """What a sweep records: each mesh's dynamic TE and each bearing's forces."""
    train = train_description(fmu_file)
    names = [f"{m['name']}.dte" for m in train["mesh"]]
    names += [f"{b['name']}.{axis}" for b in train.get("bearing", []) for axis in ("fx", "fy", "fz")]
    return [n for n in names if n in instance(fmu_file).vr]


def operating_point(fmu, values, stop_time=STOP_TIME, discard=DISCARD, step=SAMPLE_STEP):
    """One sweep point: runs the FMU from `values`, discards the transient and returns the
    spectrum of every recorded signal with the gear speeds (rad/s)."""
    fmu_file = local_fmu(fmu)
    inst = instance(fmu_file)
    names = signals(fmu_file)
    inst.start(values)
    rows = inst.record(stop_time, step, names)[int(round(discard / step)):]
    train = train_description(fmu_file)
    speeds = inst.get([f"{g['name']}.speed" for g in train["gear"]])
    frequency, _ = amplitude_spectrum(rows[:, 0], step)
    spectra = {name: amplitude_spectrum(rows[:, i], step)[1] for i, name in enumerate(names)}
    return {"values": dict(values), "frequency": frequency, "spectra": spectra, "speeds": speeds}


def mesh_orders(fmu_file):
    """Mesh frequency per rpm of the speed input of every mesh: z_driver ratio_driver / 60, from
    the tooth counts of the train file and the gear speeds the FMU reports at start."""
    train = train_description(fmu_file)
    inst = instance(fmu_file)
    inst.start({})
    speed_in = inst.get(["input.speed"])["input.speed"]
    teeth = {g["name"]: g["teeth"] for g in train["gear"]}
    speeds = inst.get([f"{name}.speed" for name in teeth])
    return {m["name"]: teeth[m["gears"][0]] * speeds[f"{m['gears'][0]}.speed"] / speed_in * (np.pi / 30) / (2 * np.pi) for m in train["mesh"]}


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


def sweep(fmu_file, rpms, client=None, progress=True, stop_time=STOP_TIME, discard=DISCARD):
    """The seed 003 sweep: EvReducer at each speed on the motor torque curve."""
    task = functools.partial(_sweep_task, stop_time=stop_time, discard=discard)
    return run_points(fmu_file, task, list(rpms), client, progress, "sweep")


def _sweep_task(fmu, rpm, stop_time, discard):
    result = operating_point(fmu, ev_operating_point(rpm), stop_time, discard)
    result["rpm"] = rpm
    return result


def order_amplitude(result, signal, mesh_per_rpm, order, bins=2):
    """Amplitude of `signal` at `order` times the mesh frequency (largest within +-bins bins:
    the Hann window spreads a line over neighbouring bins)."""
    f, a = result["frequency"], result["spectra"][signal]
    k = int(round(order * mesh_per_rpm * result["rpm"] / (f[1] - f[0])))
    return float(a[max(k - bins, 0):k + bins + 1].max()) if k < len(a) else float("nan")


def write_sweep(results, orders, out=OUT, resolution=10.0, max_frequency=20e3):
    """CSV files: order tracks (orders 1-3 of every mesh, every signal) and, per signal, the
    spectra as rows of speed over frequency bins of `resolution` Hz (peak hold in each bin)."""
    out.mkdir(parents=True, exist_ok=True)
    names = list(results[0]["spectra"])
    with open(out / "sweep_orders.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["rpm", "motor_torque_Nm", "signal", "mesh", "order", "frequency_Hz", "amplitude_SI"])
        for r in results:
            for name in names:
                for mesh, per_rpm in orders.items():
                    for order in (1, 2, 3):
                        w.writerow([r["rpm"], f"{float(motor_torque(r['rpm'])):.3f}", name, mesh, order, f"{order * per_rpm * r['rpm']:.3f}", f"{order_amplitude(r, name, per_rpm, order):.6e}"])
    edges = np.arange(0.0, max_frequency + resolution, resolution)
    for name in names:
        with open(out / f"sweep_spectrum_{name}.csv", "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["rpm \\ frequency_Hz"] + [f"{e:.0f}" for e in edges[:-1]])
            for r in results:
                w.writerow([r["rpm"]] + [f"{v:.4e}" for v in binned(r["frequency"], r["spectra"][name], edges)])


def binned(frequency, amplitude, edges):
    """Largest amplitude in each frequency bin [edges[i], edges[i+1])."""
    index = np.searchsorted(edges, frequency, side="right") - 1
    keep = (index >= 0) & (index < len(edges) - 1)
    out = np.zeros(len(edges) - 1)
    np.maximum.at(out, index[keep], amplitude[keep])
    return out


def plot_waterfall(results, orders, path, signals_to_plot, max_frequency=20e3):
    """Waterfall as a colour map: amplitude (dB re the largest) over frequency and speed, one
    panel per signal, with the mesh-order lines."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rpm = np.array([r["rpm"] for r in results])
    # Peak hold over bins of 1/400 of the range, so that every line stays visible at print size.
    edges = np.linspace(0.0, max_frequency, 401)
    centres = 0.5 * (edges[1:] + edges[:-1])
    fig, axes = plt.subplots(1, len(signals_to_plot), figsize=(6 * len(signals_to_plot), 5), squeeze=False)
    for ax, name in zip(axes[0], signals_to_plot):
        a = np.array([binned(r["frequency"], r["spectra"][name], edges) for r in results])
        db = 20 * np.log10(np.maximum(a, a.max() * 1e-4) / a.max())
        mesh = ax.pcolormesh(centres / 1e3, rpm, db, shading="nearest", cmap="magma", vmin=-60, vmax=0)
        for (m, per_rpm), style in zip(orders.items(), ("c--", "w:")):
            for order in (1, 2, 3):
                ax.plot(order * per_rpm * rpm / 1e3, rpm, style, lw=0.6, alpha=0.6, label=f"{m} orders 1-3" if order == 1 else None)
        ax.set_xlim(0, max_frequency / 1e3)
        ax.set_ylim(rpm.min(), rpm.max())
        ax.set_xlabel("frequency [kHz]")
        ax.set_ylabel("motor speed [rpm]")
        ax.set_title(name)
        ax.legend(loc="lower right", fontsize=7)
        fig.colorbar(mesh, ax=ax, label="amplitude [dB re largest]")
    fig.suptitle("EvReducer speed sweep on the motor torque curve (seed 003 Fig. 3.9)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)


# ---------------------------------------------------------------------------------------------
# Campbell diagram


def modes_at(fmu, values):
    """Natural frequencies and energy fractions after initialisation at `values`."""
    fmu_file = local_fmu(fmu)
    inst = instance(fmu_file)
    inst.start(values)
    modes = []
    n = 1
    while f"mode[{n}].frequency" in inst.vr:
        keys = ["frequency", "torsional", "lateral", "axial", "mesh_strain", "bearing_strain", "part"]
        v = inst.get([f"mode[{n}].{k}" for k in keys])
        modes.append({k: v[f"mode[{n}].{k}"] for k in keys})
        n += 1
    return modes


def part_names(fmu_file):
    """The parts `mode[n].part` counts (1-based): gears, ports, balance beams of the train file."""
    train = train_description(fmu_file)
    return [x["name"] for key in ("gear", "port", "beam") for x in train.get(key, [])]


def mode_label(mode, parts):
    """Where a mode's energy sits, in words: kind of motion, kind of spring, main part."""
    motion = max(("torsional", "lateral", "axial"), key=lambda k: mode[k])
    shaft = 1 - mode["mesh_strain"] - mode["bearing_strain"]
    spring = max((("mesh", mode["mesh_strain"]), ("bearing", mode["bearing_strain"]), ("shaft", shaft)), key=lambda s: s[1])[0]
    return f"{motion} {spring} mode, mostly {parts[int(mode['part']) - 1]}"


def campbell(fmu_file, rpms, client=None, progress=True):
    """Modes at every speed on the torque curve (the mean stiffness of a tabulated mesh follows
    the torque), the mesh frequencies per rpm, and every crossing of a mesh order 1-3 with a
    mode inside the speed range, as rows (rpm, mesh, order, mode number, frequency, label)."""
    modes = run_points(fmu_file, _campbell_task, list(rpms), client, progress, "campbell")
    orders = mesh_orders(fmu_file)
    parts = part_names(fmu_file)
    crossings = []
    for n in range(len(modes[0])):
        f = np.array([m[n]["frequency"] for m in modes])
        for mesh, per_rpm in orders.items():
            for order in (1, 2, 3):
                gap = f - order * per_rpm * np.asarray(rpms)
                for i in np.nonzero(np.sign(gap[:-1]) != np.sign(gap[1:]))[0]:
                    rpm = rpms[i] + (rpms[i + 1] - rpms[i]) * gap[i] / (gap[i] - gap[i + 1])
                    crossings.append({"rpm": rpm, "mesh": mesh, "order": order, "mode": n + 1, "frequency": order * per_rpm * rpm, "part": parts[int(modes[i][n]["part"]) - 1], "label": mode_label(modes[i][n], parts)})
    crossings.sort(key=lambda c: c["rpm"])
    return modes, orders, crossings


def _campbell_task(fmu, rpm):
    return modes_at(fmu, ev_operating_point(rpm))


def write_campbell(rpms, modes, orders, crossings, fmu_file, out=OUT):
    out.mkdir(parents=True, exist_ok=True)
    parts = part_names(fmu_file)
    with open(out / "campbell_modes.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["rpm", "mode", "frequency_Hz", "torsional", "lateral", "axial", "mesh_strain", "bearing_strain", "part", "label"])
        for rpm, ms in zip(rpms, modes):
            for n, m in enumerate(ms):
                w.writerow([rpm, n + 1, f"{m['frequency']:.3f}"] + [f"{m[k]:.4f}" for k in ("torsional", "lateral", "axial", "mesh_strain", "bearing_strain")] + [parts[int(m["part"]) - 1], mode_label(m, parts)])
    with open(out / "campbell_crossings.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["rpm", "mesh", "order", "mode", "frequency_Hz", "label"])
        for c in crossings:
            w.writerow([f"{c['rpm']:.1f}", c["mesh"], c["order"], c["mode"], f"{c['frequency']:.1f}", c["label"]])


def plot_campbell(rpms, modes, orders, crossings, fmu_file, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    parts = part_names(fmu_file)
    rpms = np.asarray(rpms)
    top = 1.15 * max(3 * max(orders.values()) * rpms.max(), 0)
    colours = {"torsional": "tab:blue", "lateral": "tab:green", "axial": "tab:purple"}
    fig, ax = plt.subplots(figsize=(12, 7))
    shown = []
    for n in range(len(modes[0])):
        f = np.array([m[n]["frequency"] for m in modes])
        if f.min() <= top:
            label = mode_label(modes[len(modes) // 2][n], parts)
            ax.plot(rpms, f, color=colours[label.split()[0]], lw=1.2)
            shown.append((f[-1], f"{n + 1}: {f[-1]:.0f} Hz, {label}"))
    # Labels at the right edge, spread so that close modes stay readable.
    spacing, previous = 0.028 * top, -np.inf
    for f, text in sorted(shown):
        y = max(f, previous + spacing)
        ax.annotate(text, (rpms.max(), f), (rpms.max() * 1.02, y), fontsize=7, va="center", annotation_clip=False, arrowprops={"arrowstyle": "-", "lw": 0.4, "color": "0.5"})
        previous = y
    for (mesh, per_rpm), style in zip(orders.items(), ("-", "--")):
        for order, grey in zip((1, 2, 3), ("0.1", "0.4", "0.65")):
            ax.plot(rpms, order * per_rpm * rpms, style, color=grey, lw=0.8, label=f"{mesh} order {order}")
    for c in crossings:
        ax.plot(c["rpm"], c["frequency"], "o", mfc="none", color="tab:red", ms=5)
    ax.set_xlim(rpms.min(), rpms.max())
    ax.set_ylim(0, top)
    ax.set_xlabel("motor speed [rpm]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_title("EvReducer Campbell diagram\nmodes (blue torsional, green lateral, purple axial), mesh orders, crossings (circles)", fontsize=10)
    ax.legend(loc="upper left", fontsize=7)
    fig.subplots_adjust(left=0.07, right=0.62, top=0.9)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)


# ---------------------------------------------------------------------------------------------
# Seed 001 sensitivity study (DoubleInputSplit)

DIS_STAGES = ["right_split", "right_confluence", "left_split", "left_confluence"]
# Seed 001 Fig. 5-6 order: K_Rp, K_R1, K_R2, K_Lp, K_L1, K_L2, K_B (x then y).
DIS_SUPPORTS = [f"{body}_support.{k}" for body in ("right_pinion", "right_1", "right_2", "left_pinion", "left_1", "left_2", "output") for k in ("kx", "ky")]
# Seed 001 Fig. 9-10 order: K_RDp, K_R1s1h, K_R2s2h, K_LDp, K_L1s1h, K_L2s2h, K_Bo.
DIS_SHAFTS = ["right_input.shaft_k", "right_1_shaft.k", "right_2_shaft.k", "left_input.shaft_k", "left_1_shaft.k", "left_2_shaft.k", "rotor.shaft_k"]
# Manufacturing errors in one path of each side (seed 001 models errors in every mesh).
DIS_ERRORS = {"right_split_1.ste_mean": 20e-6, "left_confluence_2.ste_mean": 20e-6}


def load_sharing(fmu, values, stages=DIS_STAGES, stop_time=0.02, step=1e-3):
    """Omega of each stage (seed 001 eq. 10-12) after a run from `values`."""
    inst = instance(local_fmu(fmu))
    inst.start(values)
    names = [f"{s}.load_sharing" for s in stages]
    last = inst.record(stop_time, step, names)[-1]
    return dict(zip(stages, map(float, last)))


def _load_sharing_task(fmu, values):
    return load_sharing(fmu, values)


def sensitivity(fmu_file, stiffnesses=DIS_SUPPORTS + DIS_SHAFTS, base=DIS_ERRORS, perturbation=0.075, client=None, progress=True):
    """Seed 001 eq. 8: S = |((Omega' - Omega) / Omega) / ((K' - K) / K)| x 100 % for each
    stiffness raised by `perturbation`, every other value at `base` (the FMU's start values
    otherwise). Returns {stiffness: {stage: S in %}}."""
    starts = start_values(fmu_file)
    runs = [dict(base)]
    for k in stiffnesses:
        runs.append({**base, k: base.get(k, starts[k]) * (1 + perturbation)})
    omegas = run_points(fmu_file, _load_sharing_task, runs, client, progress, "sensitivity")
    reference = omegas[0]
    return {k: {s: abs((o[s] - reference[s]) / reference[s] / perturbation) * 100 for s in reference} for k, o in zip(stiffnesses, omegas[1:])}


def write_sensitivity(table, out=OUT):
    out.mkdir(parents=True, exist_ok=True)
    stages = list(next(iter(table.values())))
    with open(out / "sensitivity.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["stiffness"] + [f"S_{s}_percent" for s in stages])
        for k, row in table.items():
            w.writerow([k] + [f"{row[s]:.4f}" for s in stages])


def plot_sensitivity(table, path):
    """Bar charts like seed 001 Fig. 5, 6 (supports) and 9, 10 (torsional stiffnesses): one
    panel per stage, one bar per stiffness."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    stages = list(next(iter(table.values())))
    groups = [("support stiffness", [k for k in table if "_support." in k]), ("torsional stiffness", [k for k in table if "_support." not in k])]
    fig, axes = plt.subplots(len(groups), len(stages), figsize=(4 * len(stages), 7), squeeze=False)
    for row, (title, keys) in enumerate(groups):
        for col, stage in enumerate(stages):
            ax = axes[row][col]
            ax.bar(range(1, len(keys) + 1), [table[k][stage] for k in keys], color="tab:blue" if row == 0 else "tab:orange")
            ax.set_xticks(range(1, len(keys) + 1), [k.replace("_support", "").replace(".shaft_k", ".k") for k in keys], rotation=90, fontsize=6)
            ax.set_title(f"{stage}: {title}", fontsize=9)
            ax.set_ylabel("sensitivity S [%]")
    fig.suptitle("DoubleInputSplit: sensitivity of load sharing to +7.5 % stiffness (seed 001 eq. 8)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)


# ---------------------------------------------------------------------------------------------
# Seed 002 compound-shaft stiffness study (FaceGearSplit)

FGS_COMPOUND_SHAFTS = ["right_1_shaft.k", "right_2_shaft.k", "left_1_shaft.k", "left_2_shaft.k"]
FGS_SPLIT_SHAFTS = ["right_split_torsion.k", "left_split_torsion.k"]


def stage_shares(fmu, values, stop_time=0.06, step=2e-5):
    """Load sharing N max_k F_k / sum_k F_k of every stage: of the static start (the FMU's
    `<stage>.load_sharing` before the first step), and of the mesh forces averaged over the
    second half of a run from `values`. Returns (static, mean), each {stage: share}."""
    stages = {st["name"]: st["meshes"] for st in train_description(local_fmu(fmu)).get("stage", [])}
    names = [f"{m}.force" for meshes in stages.values() for m in meshes]
    inst = instance(local_fmu(fmu))
    inst.start(values)
    start = inst.get([f"{st}.load_sharing" for st in stages])
    static = {st: float(start[f"{st}.load_sharing"]) for st in stages}
    rows = inst.record(stop_time, step, names)
    if not len(rows):
        return static, static
    mean = dict(zip(names, rows[len(rows) // 2 :].mean(axis=0)))
    return static, {st: len(meshes) * max(mean[f"{m}.force"] for m in meshes) / sum(mean[f"{m}.force"] for m in meshes) for st, meshes in stages.items()}


def _stage_shares_task(fmu, values):
    return stage_shares(fmu, values)


def compound_shaft_study(fmu_file, stiffnesses, shafts=FGS_COMPOUND_SHAFTS, base=None, client=None, progress=True):
    """Seed 002 sec. 4.2 (its Fig. 5): the stages' load sharing with every shaft of `shafts` at
    each torsional stiffness of `stiffnesses` (N m/rad). Returns {k: (static, mean)}."""
    runs = [{**(base or {}), **{s: k for s in shafts}} for k in stiffnesses]
    return dict(zip(stiffnesses, run_points(fmu_file, _stage_shares_task, runs, client, progress, "compound shafts")))


# ---------------------------------------------------------------------------------------------
# Coupling degree (seed 004 eq. 18)


def dynamic_te(fmu, values, mesh, stop_time=0.04, discard=0.02, step=2.5e-5):
    """Peak-to-peak dynamic TE of `mesh` over the run after `discard`, m."""
    inst = instance(local_fmu(fmu))
    inst.start(values)
    rows = inst.record(stop_time, step, [f"{mesh}.dte"])[int(round(discard / step)):, 0]
    return float(np.ptp(rows))


def _dynamic_te_task(fmu, point):
    values, mesh = point
    return dynamic_te(fmu, values, mesh)


def excitation_sources(fmu_file, target):
    """Seed 004's excitation sources other than `target`: each parallel mesh, and each
    planetary set with all its sun and ring meshes, as {source: [mesh, ...]}."""
    meshes = [v.name[: -len(".te_amplitude")] for v in read_model_description(fmu_file).modelVariables if v.name.endswith(".te_amplitude")]
    sources = {}
    for m in meshes:
        if m != target:
            sources.setdefault(m.split(".")[0], []).append(m)
    return sources


def coupling_degrees(fmu_file, target, sources, change=1e-6, base=None, client=None, progress=True):
    """Seed 004 eq. 18: delta = (TE_dyn2 - TE_dyn1) / TE_dyn2 x 100 %, TE_dyn1 the dynamic TE
    (peak-to-peak) of `target` as it is and TE_dyn2 with one excitation source changed: here a
    path error of `change` (m) at mesh frequency added to every mesh of that source (seed 004
    changes a helix slope deviation by 1 um). `sources` maps a source to its meshes. Returns
    TE_dyn1 and {source: (TE_dyn2, delta in %)}."""
    base = dict(base or {})
    names = list(sources)
    runs = [(base, target)] + [({**base, **{f"{m}.te_amplitude": change for m in sources[s]}}, target) for s in names]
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


def speed_grid(text):
    start, stop, step = (float(x) for x in text.split(":"))
    return list(np.arange(start, stop + step / 2, step))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("study", choices=["sweep", "campbell", "sensitivity", "coupling", "compound-shafts"])
    parser.add_argument("--speeds", default="100:12000:100", help="first:last:step in rpm (sweep, campbell)")
    parser.add_argument("--dask", nargs="?", const="local", metavar="ADDRESS", help="run on a Dask cluster: a LocalCluster, or the scheduler at ADDRESS")
    parser.add_argument("--out", default=str(OUT), help="folder of the CSV and PNG files")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    client = dask_client(args.dask) if args.dask else None
    try:
        if args.study == "sweep":
            fmu = str(ROOT / "build" / "EvReducer.fmu")
            rpms = speed_grid(args.speeds)
            results = sweep(fmu, rpms, client)
            orders = mesh_orders(fmu)
            write_sweep(results, orders, out)
            plot_waterfall(results, orders, out / "EvReducer_waterfall.png", ["first_contact.dte", "second_contact.dte", "differential_bearing.fy"], max_frequency=12e3)
            print(f"{len(rpms)} speeds: {out / 'sweep_orders.csv'}, {out}/sweep_spectrum_<signal>.csv, {out / 'EvReducer_waterfall.png'}")
        elif args.study == "campbell":
            fmu = str(ROOT / "build" / "EvReducer.fmu")
            rpms = speed_grid(args.speeds)
            modes, orders, crossings = campbell(fmu, rpms, client)
            write_campbell(rpms, modes, orders, crossings, fmu, out)
            plot_campbell(rpms, modes, orders, crossings, fmu, out / "EvReducer_campbell.png")
            print("rpm".rjust(8) + "  mesh".ljust(17) + "order  mode  frequency  where the energy sits")
            for c in crossings:
                print(f"{c['rpm']:8.0f}  {c['mesh']:15s}{c['order']:5d}{c['mode']:6d}{c['frequency']:9.0f} Hz  {c['label']}")
        elif args.study == "coupling":
            fmu = str(ROOT / "build" / "AutomaticD4.fmu")
            target = "G47"
            sources = excitation_sources(fmu, target)
            te1, rows = coupling_degrees(fmu, target, sources, client=client)
            out.mkdir(parents=True, exist_ok=True)
            with open(out / "coupling_degree.csv", "w", newline="") as fh:
                w = csv.writer(fh)
                w.writerow(["changed source", "TE_dyn_um", "difference_um", "coupling_degree_percent"])
                w.writerow(["none", f"{te1 * 1e6:.4f}", "0", "0"])
                for s, (te2, degree) in rows.items():
                    w.writerow([s, f"{te2 * 1e6:.4f}", f"{(te2 - te1) * 1e6:.4f}", f"{degree:.3f}"])
            print(f"dynamic TE (p-p) of {target}, AutomaticD4, a 1 um path error added to one excitation source at a time (seed 004 Tables 3, 4)")
            print("condition".ljust(22) + "TE_dyn [um]".rjust(13) + "difference".rjust(12) + "coupling degree [%]".rjust(21))
            print("1 (as it is)".ljust(22) + f"{te1 * 1e6:13.4f}" + f"{0:12.4f}" + f"{0:21.3f}")
            for i, (s, (te2, degree)) in enumerate(rows.items()):
                print(f"{i + 2} ({s})".ljust(22) + f"{te2 * 1e6:13.4f}" + f"{(te2 - te1) * 1e6:12.4f}" + f"{degree:21.3f}")
            order = sorted(rows, key=lambda s: -abs(rows[s][1]))
            print("order of |coupling degree|: " + " > ".join(order))
        elif args.study == "compound-shafts":
            fmu = str(ROOT / "build" / "FaceGearSplit.fmu")
            table = compound_shaft_study(fmu, [5e4, 1e5, 2e5, 5e5, 1e6, 2e6], client=client)
            stages = list(next(iter(table.values()))[0])
            out.mkdir(parents=True, exist_ok=True)
            with open(out / "compound_shafts.csv", "w", newline="") as fh:
                w = csv.writer(fh)
                w.writerow(["compound_shaft_k"] + [f"{st}_{kind}" for st in stages for kind in ("static", "mean")])
                for k, (static, mean) in table.items():
                    w.writerow([f"{k:g}"] + [f"{row[st]:.6f}" for st in stages for row in (static, mean)])
            print("FaceGearSplit: load sharing N max F / sum F per stage against the compound shafts' torsional stiffness (seed 002 Fig. 5)")
            print("static start | mean force over 0.03-0.06 s")
            print("k [N m/rad]".ljust(12) + "".join(st.rjust(22) for st in stages))
            for k, (static, mean) in table.items():
                print(f"{k:<12.3g}" + "".join(f"{static[st]:11.5f} |{mean[st]:9.5f}" for st in stages))
        else:
            fmu = str(ROOT / "build" / "DoubleInputSplit.fmu")
            table = sensitivity(fmu, client=client)
            write_sensitivity(table, out)
            plot_sensitivity(table, out / "DoubleInputSplit_sensitivity.png")
            stages = list(next(iter(table.values())))
            print("stiffness".ljust(26) + "".join(s.rjust(18) for s in stages) + "   (S of seed 001 eq. 8, %)")
            for k, row in table.items():
                print(k.ljust(26) + "".join(f"{row[s]:18.3f}" for s in stages))
    finally:
        if client is not None:
            client.close()


if __name__ == "__main__":
    main()
