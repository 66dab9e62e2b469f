"""The study workflows of examples/studies.py: sweep and waterfall, Campbell diagram,
seed 001's sensitivity study, the same through a Dask LocalCluster, and the FMU documentation."""

import html.parser
import math
import sys
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import ROOT, fmu_path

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
    assert studies.mode_label(modes[0][0], parts) == "torsional shaft mode, mostly output"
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


def test_sensitivity_ranking_of_seed_001(tmp_path):
    fmu = fmu_path("DoubleInputSplit")
    table = studies.sensitivity(fmu, progress=False)
    assert list(table) == studies.DIS_SUPPORTS + studies.DIS_SHAFTS
    assert all(math.isfinite(s) and s >= 0 for row in table.values() for s in row.values())

    def largest(keys, stages):
        return max(table[k][s] for k in keys for s in stages)

    # Seed 001 (abstract, sec. 4): load sharing is most sensitive to the compound ("duplicate")
    # gear shafts' torsional and support stiffnesses, little to the input and output shafts;
    # and a side's stiffnesses barely affect the other side's stages. In a force-closed path
    # the compound shaft's twist and its bearings' give decide how a path error is shared.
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
    assert parser.svg == 1
    names = {v.name for v in read_model_description(path).modelVariables}
    assert names <= set(parser.code), sorted(names - set(parser.code))[:5]
    # The schematic names every gear, bearing and port of the train file, and every carrier.
    for key in ("gear", "bearing", "port"):
        for item in train.get(key, []):
            assert f">{item['name']}<" in page, item["name"]
    for s in train.get("planetary", []):
        assert f">{s['carrier']}<" in page and f">{s['name']}.planet[1]<" in page, s["name"]
    assert "sources" in page.lower() and "seed" in page


def assert_png(path, min_bytes, width, height):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) >= min_bytes, len(data)
    w, h = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert (w, h) == (width, height), (w, h)


def test_coupling_degree_of_seed_004_follows_the_load_paths():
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
    # Seed 004 Tables 3 and 4 on AutomaticD4: the six other excitation sources (three parallel
    # pairs, three planetary sets with all their meshes) each change the dynamic TE of G47,
    # since in D4 every element carries load. Without backlash the model is linear but for the
    # mesh phases, which follow the bodies' angles: the response to all the added path errors
    # is the sum of the responses to each to second order (measured: 4e-4 of the p-p).
    fmu = fmu_path("AutomaticD4")
    sources = studies.excitation_sources(fmu, "G47")
    assert sorted(sources) == ["G211", "G58", "G61", "P1", "P2", "P3"], sorted(sources)
    assert len(sources["P1"]) == 6
    te1, rows = studies.coupling_degrees(fmu, "G47", sources, progress=False)
    assert all(abs(d) > 0.1 for _, d in rows.values()), rows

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
