"""The study workflows of examples/studies.py: sweep, waterfall and order tracks, Campbell
diagram, the load-sharing sensitivity and coupling-degree studies, the same through a Dask
LocalCluster, the command line on a user's FMU (ports, load, options, what a study needs), and
the FMU documentation."""

import csv
import html.parser
import math
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import ROOT, contact_line_loss_factor, fmu_path

sys.path.insert(0, str(ROOT / "examples"))
import studies  # noqa: E402

SHORT = {"stop_time": 0.2, "discard": 0.05}  # 0.15 s windows: 6.7 Hz bins, enough to find lines


@pytest.fixture(scope="module")
def ev():
    return fmu_path("EvReducer")


@pytest.fixture(scope="module")
def local_cluster():
    client = studies.dask_client("local")
    yield client
    client.close()


def test_dask_sweep_equals_serial_and_ridge_at_mesh_frequency(ev, local_cluster, tmp_path):
    rpms = [1000.0, 3000.0, 5000.0, 7000.0, 9000.0, 11000.0]
    serial = studies.sweep(ev, rpms, progress=False, **SHORT)
    distributed = studies.sweep(ev, rpms, client=local_cluster, progress=False, **SHORT)
    for a, b in zip(serial, distributed):
        assert a["rpm"] == b["rpm"]
        for name in a["spectra"]:
            np.testing.assert_allclose(b["spectra"][name], a["spectra"][name], rtol=1e-12, atol=0)
    # The ridge of mesh order 1: the largest line of the first contact's DTE lies at z rpm / 60
    # (z = 19), within one frequency bin.
    for r in serial:
        f, a = r["frequency"], r["spectra"]["first_contact.dte"]
        peak = f[np.argmax(a)]
        assert abs(peak - 19 * r["rpm"] / 60) <= 1.01 * (f[1] - f[0]), (r["rpm"], peak)
    orders = studies.mesh_orders(ev)
    assert orders["first_contact"] == pytest.approx(19 / 60, rel=1e-9)
    assert orders["second_contact"] == pytest.approx(23 * 19 / 51 / 60, rel=1e-6)
    studies.write_sweep(serial, orders, tmp_path)
    track = (tmp_path / "sweep_orders.csv").read_text().splitlines()
    assert len(track) == 1 + len(rpms) * len(serial[0]["spectra"]) * 2 * 3
    png = tmp_path / "waterfall.png"
    studies.plot_waterfall(serial, orders, png, ["first_contact.dte", "differential_bearing.fy"])
    assert_png(png, min_bytes=20_000, width=1200, height=500)


def test_campbell_crossings_are_where_the_sweep_resonates(ev, tmp_path):
    rpms = list(np.arange(100.0, 12001.0, 500.0))
    modes, orders, crossings = studies.campbell(ev, rpms, progress=False)
    # Mode labels: the highest modes are the tooth-spring (mesh) modes, the lowest the load's
    # torsional mode on the output shaft, as their energies say.
    parts = studies.part_names(ev)
    assert studies.mode_label(modes[0][0], parts) == "torsional shaft-and-pin mode, mostly output"
    assert "mesh mode" in studies.mode_label(modes[0][-1], parts)
    # The first contact's orders crossing a tooth-spring mode of its own gears must show as a
    # resonance peak of that order in its DTE, at the crossing speed within the grid.
    mesh_crossings = [c for c in crossings if c["mesh"] == "first_contact" and "mesh mode" in c["label"] and c["part"] in ("pinion", "wheel")]
    assert len(mesh_crossings) >= 2
    for c in mesh_crossings:
        grid = np.arange(-500.0, 501.0, 100.0) + round(c["rpm"] / 100) * 100
        sweep = studies.sweep(ev, grid, progress=False, **SHORT)
        track = [studies.order_amplitude(r, "first_contact.dte", orders["first_contact"], c["order"]) for r in sweep]
        peak = grid[int(np.argmax(track))]
        assert abs(peak - c["rpm"]) <= 100.0, (c, list(zip(grid, track)))
    studies.write_campbell(rpms, modes, orders, crossings, ev, tmp_path)
    assert len((tmp_path / "campbell_crossings.csv").read_text().splitlines()) == 1 + len(crossings)
    png = tmp_path / "campbell.png"
    studies.plot_campbell(rpms, modes, orders, crossings, ev, png)
    assert_png(png, min_bytes=30_000, width=1200, height=700)


def test_campbell_of_a_train_whose_shafts_tilt_labels_and_plots_its_tilt_modes(tilting_pair, tmp_path):
    # examples/minimal/tilting_pair.toml: its pinion tilts between two bearings; the study
    # once stopped at the first tilt mode (KeyError: 'tilt'), with its CSVs written and no plot.
    rpms = [1000.0, 3000.0, 5000.0]
    modes, orders, crossings = studies.campbell(tilting_pair, rpms, progress=False)
    labels = [studies.mode_label(m, studies.part_names(tilting_pair)) for m in modes[0]]
    assert any(label.startswith("tilt ") for label in labels), labels
    png = tmp_path / "campbell.png"
    studies.plot_campbell(rpms, modes, orders, crossings, tilting_pair, png)
    assert_png(png, min_bytes=30_000, width=1200, height=700)


def test_sensitivity_ranking_of_the_double_input_split_paper(tmp_path):
    fmu = fmu_path("DoubleInputSplit")
    table = studies.sensitivity(fmu, progress=False)
    assert list(table) == studies.DIS_SUPPORTS + studies.DIS_SHAFTS
    assert all(math.isfinite(s) and s >= 0 for row in table.values() for s in row.values())

    def largest(keys, stages):
        return max(table[k][s] for k in keys for s in stages)

    # [Double-input split n.d.] (its abstract, sec. 4): load sharing is most sensitive to the
    # compound ("duplicate") gear shafts' torsional and support stiffnesses, little to the input
    # and output shafts; and a side's stiffnesses barely affect the other side's stages. In a
    # force-closed path the compound shaft's twist and its bearings' give decide how a path
    # error is shared.
    for side, other in (("right", "left"), ("left", "right")):
        own = [f"{side}_split", f"{side}_confluence"]
        others = [f"{other}_split", f"{other}_confluence"]
        compound = [k for k in table if k.startswith((f"{side}_1", f"{side}_2"))]
        ends = [f"{side}_pinion_support.kx", f"{side}_pinion_support.ky", f"{side}_input.shaft_k", "output_support.kx", "output_support.ky", "rotor.shaft_k"]
        assert largest(compound, own) > 5 * largest(ends, own), side
        assert largest(compound, others) < 0.2 * largest(compound, own), side
    studies.write_sensitivity(table, tmp_path)
    assert len((tmp_path / "sensitivity.csv").read_text().splitlines()) == 1 + len(table)
    png = tmp_path / "sensitivity.png"
    studies.plot_sensitivity(table, png)
    assert_png(png, min_bytes=30_000, width=1600, height=700)


def test_dask_sensitivity_equals_serial(local_cluster):
    fmu = fmu_path("DoubleInputSplit")
    keys = ["right_1_shaft.k", "left_2_support.ky"]
    serial = studies.sensitivity(fmu, keys, progress=False)
    distributed = studies.sensitivity(fmu, keys, client=local_cluster, progress=False)
    assert serial == distributed


class _Page(html.parser.HTMLParser):
    """Collects the text of <code> elements and checks that every opened tag is closed."""

    VOID = {"meta", "br", "img", "hr", "link", "input", "circle", "line", "rect", "path", "polyline", "polygon"}

    def __init__(self):
        super().__init__()
        self.stack, self.code, self.in_code, self.svg = [], [], False, 0

    def handle_starttag(self, tag, attrs):
        if tag == "svg":
            self.svg += 1
        if tag not in self.VOID:
            self.stack.append(tag)
        self.in_code = tag == "code"

    def handle_startendtag(self, tag, attrs):
        pass

    def handle_endtag(self, tag):
        if tag in self.VOID:
            return
        assert self.stack and self.stack[-1] == tag, f"</{tag}> closes <{self.stack[-1] if self.stack else None}>"
        self.stack.pop()
        self.in_code = False

    def handle_data(self, data):
        if self.in_code:
            self.code.append(data)


@pytest.mark.parametrize("name", ["GearPair", "EvReducer", "SplitTorque", "DoubleInputSplit", "FaceGearSplit", "AutomaticD4"])
def test_documentation_lists_every_variable_and_draws_the_train(name):
    path = fmu_path(name)
    with zipfile.ZipFile(path) as z:
        page = z.read("documentation/index.html").decode()
        train = studies.tomllib.loads(z.read("resources/train.toml").decode())
    parser = _Page()
    parser.feed(page)
    parser.close()
    assert parser.stack == [], f"unclosed tags {parser.stack}"
    # The transverse schematic, and a side view for a train with coaxial members.
    assert parser.svg == (2 if "<h2>Side view</h2>" in page else 1)
    assert ("<h2>Side view</h2>" in page) == (name == "AutomaticD4")
    names = {v.name for v in read_model_description(path).modelVariables}
    assert names <= set(parser.code), sorted(names - set(parser.code))[:5]
    # The schematic names every gear, bearing and port of the train file, and every carrier.
    for key in ("gear", "bearing", "port"):
        for item in train.get(key, []):
            assert f">{item['name']}<" in page, item["name"]
    for s in train.get("planetary", []):
        assert f">{s['carrier']}<" in page and f">{s['name']}.planet[1]<" in page, s["name"]
    assert "sources" in page.lower()


def assert_png(path, min_bytes, width, height):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) >= min_bytes, len(data)
    w, h = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert (w, h) == (width, height), (w, h)


def test_coupling_degree_follows_the_load_paths():
    # DoubleInputSplit: the two sides meet only at the output gear. A path error added to a
    # mesh of the right side changes the dynamic TE of right_confluence_1 far more than one on
    # the left side: the excitation reaches it through the shared pinion and compound shafts.
    fmu = fmu_path("DoubleInputSplit")
    target = "right_confluence_1"
    sources = {m["name"]: [m["name"]] for m in studies.train_description(fmu)["mesh"] if m["name"] != target}
    te1, rows = studies.coupling_degrees(fmu, target, sources, progress=False)
    assert te1 > 0 and all(math.isfinite(d) for _, d in rows.values())
    right = [abs(rows[s][1]) for s in sources if s.startswith("right")]
    left = [abs(rows[s][1]) for s in sources if s.startswith("left")]
    assert min(right) > 2 * max(left), rows


def test_coupling_of_the_d4_sources_to_g47_superposes():
    # [Su et al. 2019] Tables 3 and 4 on AutomaticD4: the six other excitation sources (three
    # parallel pairs, three planetary sets with all their meshes) each change the dynamic TE of
    # G47, since in D4 every element carries load. Without backlash the model is linear but for
    # the mesh phases, which follow the bodies' angles: the response to all the added path
    # errors is the sum of the responses to each to second order (measured: 4e-4 of the p-p).
    fmu = fmu_path("AutomaticD4")
    sources = studies.excitation_sources(fmu, "G47")
    assert sorted(sources) == ["G211", "G58", "G61", "P1", "P2", "P3"], sorted(sources)
    assert len(sources["P1"]) == 6
    te1, rows = studies.coupling_degrees(fmu, "G47", sources, progress=False)
    # Measured: 0.04 % (P1) to 5.9 % (P3); the integration's own noise is near 1e-3 %.
    assert all(abs(d) > 0.01 for _, d in rows.values()), rows

    def dte(values):
        # A tight tolerance: the runs' integration errors stay far below the sum's test.
        inst = studies.instance(fmu)
        inst.start({**values, "solver.tolerance": 1e-10})
        return inst.record(0.02, 2.5e-5, ["G47.dte"])[:, 0]

    change = {f"{m}.te_amplitude": 1e-6 for meshes in sources.values() for m in meshes}
    base = dte({})
    each = sum(dte({f"{m}.te_amplitude": 1e-6 for m in meshes}) - base for meshes in sources.values())
    together = dte(change) - base
    assert np.max(np.abs(together - each)) < 2e-3 * np.ptp(base), np.max(np.abs(together - each))


def test_the_helix_slope_coupling_of_d4_on_its_flanks_acts_through_the_flanks(tmp_path):
    # [Su et al. 2019] Table 2 changes the helix slope deviation f_Hbeta of one source's gears by
    # 1 um at a time; its Table 3 finds planetary sets changing G47's dynamic TE the most. On
    # AutomaticD4 with its meshes on their flanks a planetary set leads too, and its effect is the
    # flank contact's: in full contact the separation enters the loaded TE linearly, so twice the
    # deviation changes G47's DTE signal twice as much, and the opposite deviation the opposite
    # way. The planets' tilt on the preset's pins misaligns their flanks by some 1.5 um, which
    # parts the ends of their contact lines at some phases (the response is then no longer
    # linear: 24 % off at 2 um); supports stiff in tilt keep the contact whole. (The p-p the
    # coupling degree takes is no linear measure: its peaks trade places.)
    fmu = studies.flank_variant(fmu_path("AutomaticD4"), tmp_path)
    assert studies.train_name(fmu) == "AutomaticD4Flanks"
    sources = studies.excitation_sources(fmu, "G47", "helix_slope")
    assert sources["G58"] == ["G5"] and sources["P1"] == [f"P1.planet[{n}]" for n in (1, 2, 3)], sources
    te1, rows = studies.coupling_degrees(fmu, "G47", sources, progress=False, parameter="helix_slope")
    assert te1 > 0 and all(math.isfinite(d) for _, d in rows.values()), rows
    leader = max(rows, key=lambda s: abs(rows[s][1]))
    assert leader.startswith("P"), rows
    # 1e6 N m/rad on the pins, 1e7 on the bearings: tilt modes below 100 kHz, steps as before.
    names = [v.name for v in read_model_description(fmu).modelVariables]
    stiff = {name: 1e6 if name.endswith(".pin_k_tilt") else 1e7 for name in names if name.endswith("k_tilt")}

    def dte(change):
        inst = studies.instance(fmu)
        inst.start({**stiff, **{f"{gear}.helix_slope": change for gear in sources[leader]}})
        rows = inst.record(0.05, 1e-4, ["G47.dte"])
        return rows[len(rows) // 2 :, 0]

    base = dte(0.0)
    up, twice, down = dte(1e-6) - base, dte(2e-6) - base, base - dte(-1e-6)
    assert np.abs(up).max() > 1e-9, np.abs(up).max()
    assert np.abs(twice - 2 * up).max() < 0.05 * np.abs(twice).max() and np.abs(down - up).max() < 0.05 * np.abs(up).max()
    with pytest.raises(studies.StudyError, match="needs meshes with waveform"):
        studies.excitation_sources(fmu_path("AutomaticD4"), "G47", "helix_slope")


# ---------------------------------------------------------------------------------------------
# The command line on any FMU


def run_command(argv, capsys):
    """studies.main(argv): (exit code, stdout, stderr)."""
    code = 0
    try:
        studies.main(argv)
    except SystemExit as e:
        code = e.code
    out, err = capsys.readouterr()
    return code, out, err


def read_rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def parameters(fmu):
    """Every parameter and calculated parameter of the FMU (teeth, base radii, modes, ...) as
    an initialised instance reports it. Read through the studies' own instance: a conftest
    Slave, once closed, leaves fmpy's process-wide logger proxy pointing at its freed logger,
    and the next message an FMU logs would crash the process."""
    inst = studies.instance(fmu)
    inst.start({})
    return inst.get([n for n, v in studies.variables(fmu).items() if v.causality in ("parameter", "calculatedParameter")])


def normal_force(fmu, torque):
    """The mean tooth force along the normal of a helical pair that balances `torque` on its
    wheel: F = |T| / (r_b cos beta_b), from the FMU's calculated base radius and base helix
    angle."""
    p = parameters(fmu)
    return abs(torque) / (p["wheel.base_radius"] * math.cos(p["mesh.base_helix_angle"]))


def test_user_fmu_sweep_applies_its_own_load_and_balances_it(user_pair, tmp_path, capsys):
    # Ports `motor`/`load` and a -300 N m load: the sweep sets the motor's speed, keeps the
    # FMU's own load (no preset curve) and says so; the mean tooth force then balances that
    # load on the wheel's base circle, and the order tracks lie at z n / 60.
    code, out, err = run_command(["sweep", "--fmu", user_pair, "--speeds", "1000:3000:1000", "--stop-time", "0.2", "--discard", "0.05", "--out", str(tmp_path)], capsys)
    assert code == 0, err
    assert "speed set on motor" in out and "load: the FMU's start values: load.torque = -300 N m" in out, out
    rows = read_rows(tmp_path / "sweep_mean.csv")
    assert [float(r["rpm"]) for r in rows] == [1000.0, 2000.0, 3000.0]
    force = normal_force(user_pair, -300.0)
    for r in rows:
        assert float(r["load.torque_Nm"]) == -300.0
        assert float(r["mesh.force_SI"]) == pytest.approx(force, rel=1e-3), (r["rpm"], r["mesh.force_SI"], force)
    teeth = parameters(user_pair)["pinion.teeth"]
    tracks = [r for r in read_rows(tmp_path / "sweep_orders.csv") if r["signal"] == "mesh.dte"]
    assert {(r["mesh"], int(r["order"])) for r in tracks} == {("mesh", k) for k in (1, 2, 3)}
    for r in tracks:
        assert float(r["frequency_Hz"]) == pytest.approx(int(r["order"]) * teeth * float(r["rpm"]) / 60, rel=1e-6)
    for png, size in (("UserPair_waterfall.png", (1200, 500)), ("UserPair_order_tracks.png", (1200, 450))):
        assert_png(tmp_path / png, min_bytes=20_000, width=size[0], height=size[1])


def test_load_curve_sets_the_load_port_torque_at_each_speed(user_pair, tmp_path, capsys):
    # rpm,torque rows with a header: linear between them, held beyond the last; the mean tooth
    # force follows the load torque of each speed.
    curve = tmp_path / "curve.csv"
    curve.write_text("rpm,torque_Nm\n1000,-100\n2500,-250\n")
    code, out, err = run_command(["sweep", "--fmu", user_pair, "--speeds", "1000:3000:1000", "--stop-time", "0.1", "--discard", "0.05", "--load-curve", str(curve), "--out", str(tmp_path)], capsys)
    assert code == 0, err
    assert f"load.torque from {curve}" in out, out
    for r, torque in zip(read_rows(tmp_path / "sweep_mean.csv"), (-100.0, -200.0, -250.0)):
        assert float(r["load.torque_Nm"]) == torque
        assert float(r["mesh.force_SI"]) == pytest.approx(normal_force(user_pair, torque), rel=2e-3), r


def test_the_preset_curve_applies_only_to_the_preset(ev, user_pair):
    # EvReducer itself: the motor torque curve through the ratio (51/19)(83/23); any other FMU:
    # its own start torque at every speed.
    drive = studies.operating_drive(ev)
    assert "motor torque curve of the EvReducer preset" in drive.source
    assert drive.values(6000.0)["output.torque"] == pytest.approx(-158.0 * (51 / 19) * (83 / 23), rel=1e-9)
    assert drive.values(12000.0)["output.torque"] == pytest.approx(-60.0 * (51 / 19) * (83 / 23), rel=1e-9)
    user = studies.operating_drive(user_pair)
    assert user.curve is None and user.input == "motor"
    assert user.values(7000.0) == {"motor.speed": pytest.approx(7000 * math.pi / 30), "load.torque": -300.0}


def test_ports_are_found_or_asked_for(ev, user_pair, tmp_path, capsys):
    dis = fmu_path("DoubleInputSplit")
    # Two speed-driven engines: the command asks which one the speeds are of, naming both.
    code, _, err = run_command(["sweep", "--fmu", dis, "--speeds", "1000:2000:1000", "--out", str(tmp_path)], capsys)
    assert code == 2 and "right_input, left_input" in err and "--input-port NAME" in err and "Traceback" not in err, err
    # Chosen, the other engine follows at its start-speed ratio.
    drive = studies.operating_drive(dis, input_port="left_input")
    assert drive.followers == {"right_input": 1.0}
    assert drive.values(3000.0)["right_input.speed"] == pytest.approx(3000 * math.pi / 30)
    # A name the FMU lacks lists the ports it has.
    code, _, err = run_command(["campbell", "--fmu", user_pair, "--input-port", "input", "--out", str(tmp_path)], capsys)
    assert code == 2 and "no speed-driven port of that name" in err and "speed-driven ports: motor" in err, err
    curve = tmp_path / "curve.csv"
    curve.write_text("1000,-10\n")
    code, _, err = run_command(["sweep", "--fmu", ev, "--load-port", "wheels", "--load-curve", str(curve), "--out", str(tmp_path)], capsys)
    assert code == 2 and "torque-driven ports: output" in err, err


@pytest.mark.parametrize(
    "argv, expected",
    [
        (["sweep", "--speeds", "100-200"], "expected start:stop:step in rpm"),
        (["sweep", "--speeds", "2000:1000:100"], "0 < start <= stop"),
        (["campbell", "--speeds", "100:200:0"], "step > 0"),
        (["campbell", "--range", "3000"], "expected start:stop in rpm"),
        (["sweep", "--stop-time", "-1"], "expected a positive number"),
        (["sweep", "--fmu", "no/such.fmu"], "no/such.fmu does not exist"),
        (["compound-shafts", "--stiffnesses", "1e5,soft"], "positive numbers separated by commas"),
        (["sweep", "--load-curve", "no/such.csv"], "cannot read no/such.csv"),
    ],
)
def test_bad_options_exit_2_with_the_expected_form(argv, expected, capsys):
    code, _, err = run_command(argv, capsys)
    assert code == 2 and expected in err and "Traceback" not in err, err


def test_bad_speeds_from_the_shell_give_a_message_not_a_traceback():
    run = subprocess.run([sys.executable, str(ROOT / "examples" / "studies.py"), "sweep", "--speeds", "100-200"], capture_output=True, text=True)
    assert run.returncode == 2, run.stderr
    assert "argument --speeds: expected start:stop:step in rpm, such as 100:12000:100; got '100-200'" in run.stderr
    assert "Traceback" not in run.stderr


def test_bad_load_curve_names_the_line(tmp_path, capsys):
    curve = tmp_path / "curve.csv"
    curve.write_text("rpm,torque\n1000,-10\n900,-20\n")
    code, _, err = run_command(["sweep", "--load-curve", str(curve)], capsys)
    assert code == 2 and "line 3: rpm must be finite and ascending" in err, err


@pytest.mark.parametrize(
    "command, outputs",
    [
        ("sweep", ["sweep_orders.csv", "sweep_mean.csv", "sweep_spectrum_<signal>.csv", "_waterfall.png", "_order_tracks.png", "dB re 1 um", "--load-curve", "--input-port"]),
        ("campbell", ["campbell_modes.csv", "campbell_crossings.csv", "_campbell.png", "10 %", "--range"]),
        ("sensitivity", ["sensitivity.csv", "_sensitivity.png", "7.5 %", "parallel paths"]),
        ("compound-shafts", ["compound_shafts.csv", "N m/rad", "compound gear"]),
        ("coupling", ["coupling_degree.csv", "um", "--target"]),
        ("efficiency", ["efficiency_map.csv", "efficiency_table.csv", "_efficiency.png", "--torques", "--friction", "--oil-viscosity", "ISO/TR 14179-2"]),
    ],
)
def test_help_of_every_command_says_what_it_computes_and_writes(command, outputs, capsys):
    code, out, _ = run_command([command, "--help"], capsys)
    assert code == 0
    text = " ".join(out.split())
    for word in outputs + ["--fmu PATH", "--out DIR", "--dask"]:
        assert " ".join(word.split()) in text, (command, word)


def mesh_mode(fmu):
    """The frequency (Hz) of the mode with the largest mesh strain, from the FMU's
    `mode[n].frequency` and `mode[n].mesh_strain`."""
    p = parameters(fmu)
    n = max(range(1, 100), key=lambda i: p.get(f"mode[{i}].mesh_strain", -1))
    return p[f"mode[{n}].frequency"]


def test_order_tracks_peak_where_mesh_orders_cross_the_mesh_mode(user_pair, tmp_path, capsys):
    # UserPair's tooth-spring mode (11.3 kHz) meets mesh order 3 at 10.8 krpm and order 2 at
    # 16.2 krpm (z = 21): in the order tracks of the dynamic TE that the sweep writes each of
    # these orders peaks there, within one speed step, well above the rest of its track.
    f_mesh, teeth = mesh_mode(user_pair), parameters(user_pair)["pinion.teeth"]
    code, _, err = run_command(["sweep", "--fmu", user_pair, "--speeds", "9000:18000:500", "--stop-time", "0.15", "--discard", "0.05", "--out", str(tmp_path)], capsys)
    assert code == 0, err
    rows = [r for r in read_rows(tmp_path / "sweep_orders.csv") if r["signal"] == "mesh.dte"]
    for order in (2, 3):
        crossing = f_mesh / (order * teeth / 60)
        track = sorted((float(r["rpm"]), float(r["amplitude_SI"])) for r in rows if int(r["order"]) == order)
        rpm, amplitude = np.array(track).T
        peak = rpm[np.argmax(amplitude)]
        assert abs(peak - crossing) <= 500, (order, crossing, track)
        assert amplitude.max() > 5 * np.median(amplitude), (order, track)
        # The plot marks the same crossing, from the frequencies the CSV holds for the order
        # (as plot_order_tracks reads them): each row's frequency is the order times the mesh
        # frequency at its speed.
        rpms, frequency, _ = studies.read_order_tracks(tmp_path / "sweep_orders.csv")[("mesh.dte", "mesh", order)]
        np.testing.assert_allclose(frequency, order * teeth / 60 * rpms, rtol=1e-9)
        per_rpm = frequency[-1] / rpms[-1] / order
        assert any(abs(x - crossing) < 1 for x, _ in studies.order_crossings(per_rpm, order, [f_mesh], rpm.min(), rpm.max()))
    assert studies.read_order_tracks(tmp_path / "sweep_orders.csv")[("mesh.dte", "mesh", 2)][0].tolist() == list(np.arange(9000.0, 18001.0, 500.0))
    assert_png(tmp_path / "UserPair_order_tracks.png", min_bytes=20_000, width=1200, height=450)


@pytest.mark.parametrize("extra, lo, hi", [([], 9000.0, 12000.0), (["--range", "10000:11000"], 10000.0, 11000.0)])
def test_campbell_lists_the_crossings_in_or_near_the_speed_range(user_pair, tmp_path, capsys, extra, lo, hi):
    # Every crossing of mesh orders 1-3 with a natural frequency of the FMU inside the range of
    # interest or within 10 % of it, none further away; each marked inside or near.
    code, out, err = run_command(["campbell", "--fmu", user_pair, "--speeds", "9000:12000:500", "--out", str(tmp_path), *extra], capsys)
    assert code == 0, err
    p = parameters(user_pair)
    per_rpm = p["pinion.teeth"] / 60
    expected = {}
    for n in range(1, 100):
        if f"mode[{n}].frequency" in p:
            for order in (1, 2, 3):
                rpm = p[f"mode[{n}].frequency"] / (order * per_rpm)
                if 0.9 * lo <= rpm <= 1.1 * hi:
                    expected[(n, order)] = (rpm, "inside" if lo <= rpm <= hi else "near")
    assert expected
    if not extra:
        assert "near" in {w for _, w in expected.values()}, expected
    rows = read_rows(tmp_path / "campbell_crossings.csv")
    assert {(int(r["mode"]), int(r["order"])) for r in rows} == set(expected), (rows, expected)
    for r in rows:
        rpm, where = expected[(int(r["mode"]), int(r["order"]))]
        assert float(r["rpm"]) == pytest.approx(rpm, abs=1.0) and r["where"] == where, r
    lines = out.splitlines()
    table = lines[[i for i, line in enumerate(lines) if line.split()[:2] == ["rpm", "mesh"]][0] + 1 : -1]
    assert sorted((int(line.split()[3]), int(line.split()[2]), line.split()[6]) for line in table) == sorted((n, k, w) for (n, k), (_, w) in expected.items()), out
    assert_png(tmp_path / "UserPair_campbell.png", min_bytes=30_000, width=1200, height=700)


def test_waterfall_is_readable(user_pair):
    # Decibels re 1 um (TE) and 1 N (force) over 50 dB from the panel's largest line; the mesh
    # orders and natural frequencies thin, dashed or dotted, behind the data; units on the axes.
    results = studies.sweep(user_pair, [1000.0, 2000.0, 3000.0], progress=False, stop_time=0.1, discard=0.05)
    orders = studies.mesh_orders(user_pair)
    fig = studies.waterfall_figure(results, orders, ["mesh.dte", "wheel_bearing.fy"], max_frequency=4e3)
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == ["mesh.dte", "wheel_bearing.fy"]
    for ax, unit, scale in zip(panels, ("um", "N"), (1e6, 1.0)):
        mesh = ax.collections[0]
        low, high = mesh.get_clim()
        assert high - low == pytest.approx(50.0)
        peak = max(r["spectra"][ax.get_title()].max() for r in results) * scale
        assert 20 * math.log10(peak) <= high < 20 * math.log10(peak) + 5
        assert mesh.colorbar.ax.get_ylabel() == f"amplitude [dB re 1 {unit}]"
        assert ax.get_xlabel() == "frequency [kHz]" and ax.get_ylabel() == "input speed [rpm]"
        guides = ax.get_lines()
        assert len(guides) == 3 * len(orders) + sum(f <= 4e3 for f in results[1]["modes"])
        for line in guides:
            assert line.get_zorder() < mesh.get_zorder() and line.get_linewidth() <= 0.8 and line.get_linestyle() in ("--", ":"), line
    studies.pyplot().close(fig)


def test_studies_say_what_an_fmu_lacks(ev, user_pair, tmp_path, capsys):
    for argv, expected in [
        (["sensitivity", "--fmu", user_pair], "this study needs an FMU with a stage of two or more parallel paths ([[stage]] or [[planetary]] in its gear-train file); UserPair.fmu has none"),
        (["compound-shafts", "--fmu", user_pair], "stage of two or more parallel paths"),
        (["compound-shafts", "--fmu", fmu_path("PlanetarySet")], "this study needs an FMU with compound gears (two gears on one body joined by a [[shaft]]); PlanetarySet.fmu has none"),
        (["coupling", "--fmu", user_pair], "this study needs an FMU with two meshes or more (the target and an excitation source); UserPair.fmu has mesh"),
        (["coupling", "--fmu", ev, "--target", "G47"], "EvReducer.fmu has no mesh G47; its meshes: first_contact, second_contact"),
        (["sweep", "--fmu", user_pair, "--signals", "wheel.dte"], "UserPair.fmu records no signal wheel.dte; its signals: mesh.dte, pinion_bearing.fx"),
    ]:
        code, _, err = run_command([*argv, "--out", str(tmp_path)], capsys)
        assert code == 2 and expected in " ".join(err.split()) and "Traceback" not in err, (argv, err)
    # A train of another kind with what a study needs: PlanetarySet's planets share its load,
    # so the sensitivity study runs on its own bearings (kept isotropic, as the FMU requires in
    # the carrier frame) and port shafts. Its planets sit equally spaced on one carrier with no
    # error, so whatever the stiffnesses they share the load equally: S = 0.
    table = studies.sensitivity(fmu_path("PlanetarySet"), progress=False)
    assert list(table) == ["sun_bearing.kx+sun_bearing.ky", "ring_bearing.kx+ring_bearing.ky", "carrier_bearing.kx+carrier_bearing.ky", "input.shaft_k", "output.shaft_k"]
    assert all(list(row) == ["set.planets"] and row["set.planets"] < 1e-6 for row in table.values()), table
    # With a 20 um error on one planet's sun mesh the supports of the central members decide
    # how much of it that planet takes; the port shafts, carrying the whole set's torque, do not.
    table = studies.sensitivity(fmu_path("PlanetarySet"), base={"set.sun_planet[1].ste_mean": 20e-6}, progress=False)
    assert min(table[k]["set.planets"] for k in table if "_bearing." in k) > 0.5, table
    assert max(table[k]["set.planets"] for k in ("input.shaft_k", "output.shaft_k")) < 1e-6, table


def test_efficiency_map_of_the_ev_reducer(ev, tmp_path):
    # With one constant mu each stage loses mu H_V of the power it passes, H_V its contact
    # lines' loss factor: the map is flat at (1 - mu H_1)(1 - mu H_2), the dampers' few watts
    # aside.
    mu = 0.05
    drive = studies.operating_drive(ev)
    results = studies.efficiency_map(ev, [2000.0, 6000.0, 10000.0], [-400.0, -1530.5], progress=False, drive=drive, extra=studies.loss_values(ev, friction=mu))
    h = [contact_line_loss_factor(z, 2.5e-3, math.radians(20.0), math.radians(32.1467)) for z in ((19, 51), (23, 83))]
    expected = (1 - mu * h[0]) * (1 - mu * h[1])
    for r in results:
        assert r["efficiency"] == pytest.approx(expected, abs=3e-4), (r["rpm"], r["torque"])
        assert r["power_in"] - r["power_out"] == pytest.approx(r["loss"], rel=0.01)
    studies.write_efficiency(results, tmp_path)
    table = list(csv.reader(open(tmp_path / "efficiency_table.csv")))
    assert [row[0] for row in table[1:]] == ["-400", "-1530.5"] and len(table[0]) == 4
    png = tmp_path / "map.png"
    studies.plot_efficiency(results, png)
    assert_png(png, min_bytes=20_000, width=1000, height=600)


def test_the_efficiency_map_draws_levels_a_person_reads():
    # A map flat to 0.0144 points (EvReducer's at one mu) once drew its colour scale over
    # 99.2848-99.2992 % with contours of noise: now it says it is flat; a map of 97.8-98.9 %
    # gets levels every 0.1 %, labelled with one decimal.
    levels, _, note = studies.efficiency_levels(np.array([[99.2848, 99.2992], [99.29, 99.2901]]))
    assert levels is None and note.startswith("flat within 0.014 %"), note
    levels, decimals, note = studies.efficiency_levels(np.array([[97.83, 98.41], [98.12, 98.87]]))
    assert decimals == 1 and np.allclose(np.diff(levels), 0.1) and levels[0] <= 97.83 and levels[-1] >= 98.87, levels
    assert np.allclose(levels * 10, np.round(levels * 10)), levels
    assert note == "from 97.8 to 98.9 %", note


def test_iso_friction_makes_the_map_follow_speed_and_load(ev, tmp_path, capsys):
    # ISO/TR 14179-2's coefficient grows with the load (F^0.2) and falls with the sliding speed
    # (v^-0.2): the first stage's tooth loss over the input power by (1500/200)^0.2 = 1.50 from
    # 200 to 1500 N m and by 11^-0.2 = 0.62 from 1000 to 11000 rpm; the input bearing's drag
    # torque loses T_0 omega.
    argv = ["efficiency", "--fmu", ev, "--out", str(tmp_path), "--speeds", "1000:11000:5000", "--torques=-200,-1500", "--oil-viscosity", "0.03", "--roughness", "4e-7", "--set", "input_bearing.drag_torque=0.1"]
    code, out, _ = run_command(argv, capsys)
    assert code == 0, out
    rows = list(csv.DictReader(open(tmp_path / "efficiency_map.csv")))
    point = {(float(r["rpm"]), float(r["load_torque_Nm"])): r for r in rows}
    share = {k: float(r["first_contact.power_loss_W"]) / float(r["power_in_W"]) for k, r in point.items()}
    assert share[(1000.0, -1500.0)] / share[(1000.0, -200.0)] == pytest.approx((1500 / 200) ** 0.2, rel=0.05)
    assert share[(11000.0, -1500.0)] / share[(1000.0, -1500.0)] == pytest.approx(11**-0.2, rel=0.05)
    for (rpm, _), r in point.items():
        assert float(r["input_bearing.power_loss_W"]) == pytest.approx(0.1 * rpm * math.pi / 30, rel=0.01)
    assert (tmp_path / "EvReducer_efficiency.png").exists()
    code, _, err = run_command(["efficiency", "--fmu", ev, "--out", str(tmp_path), "--oil-viscosity", "0.03"], capsys)
    assert code == 2 and "--roughness" in err, err
