"""The main job: simulate the GearPair FMU (the first contact of [Nilsson 2013]) with fmpy at its default
operating point (6000 rpm, 158 N m at the motor, [Nilsson 2013] Fig. 3.9) and report what a
gear-whine study looks at first. Run by `cargo xtask demo`."""

import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = ROOT / "build" / "GearPair.fmu"
PLOT = ROOT / "build" / "GearPair_dte.png"


def main():
    md = read_model_description(str(FMU))
    modes = [v.name for v in md.modelVariables if v.name.startswith("mode[") and v.name.endswith(".frequency")]
    k_mean = next(float(v.start) for v in md.modelVariables if v.name == "mesh.k_mean")
    outputs = ["mesh.dte", "mesh.ste", "mesh.force", "input.speed", "input.torque", "output.torque"] + modes
    step = 2e-5  # 26 samples per mesh period at 1900 Hz
    result = simulate_fmu(str(FMU), output=outputs, step_size=step, output_interval=step)
    t = result["time"]
    rpm = result["input.speed"][-1] * 30 / np.pi
    z_pinion = 19
    mesh_frequency = z_pinion * rpm / 60
    # Steady state: the last 100 whole mesh periods.
    samples = int(round(100 / mesh_frequency / step))
    window = slice(len(t) - samples, len(t))
    dte = result["mesh.dte"][window]
    print(f"GearPair at {rpm:.0f} rpm, motor torque {result['input.torque'][window].mean():.1f} N m, "
          f"load {-result['output.torque'][-1]:.1f} N m, mesh frequency {mesh_frequency:.0f} Hz")
    print(f"  dynamic TE: mean {dte.mean() * 1e6:.3f} um, peak-to-peak {np.ptp(dte) * 1e6:.3f} um")
    print(f"  mean mesh force: {result['mesh.force'][window].mean() / 1e3:.3f} kN")
    lowest = ", ".join(f"{result[m][-1]:.1f}" for m in modes[:5])
    print(f"  lowest natural frequencies: {lowest} Hz")
    PLOT.parent.mkdir(exist_ok=True)
    fig, ax = plt.subplots(figsize=(9, 4))
    last = slice(len(t) - int(round(10 / mesh_frequency / step)), len(t))
    ax.plot(t[last] * 1e3, result["mesh.dte"][last] * 1e6, label="dynamic TE")
    ax.plot(t[last] * 1e3, (result["mesh.ste"][last] + result["mesh.force"][last].mean() / k_mean) * 1e6,
            "--", label="static TE e(phi) + F_mean / k_mean")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("transmission error [um]")
    ax.set_title(f"GearPair, {rpm:.0f} rpm: dynamic TE over the last 10 mesh periods")
    ax.legend()
    fig.tight_layout()
    fig.savefig(PLOT, dpi=120)
    print(f"  plot: {PLOT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
