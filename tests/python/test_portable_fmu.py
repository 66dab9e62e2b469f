"""The FMU where its users are: a Linux binary that loads on glibc 2.17, a source FMU that builds
offline on the user's machine into the same results, and OSP port groups that libcosim connects."""

import os
import pathlib
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import ROOT

BUILD = ROOT / "build"
OSP = "{https://open-simulation-platform.com/OspModelDescription/1.0.0}"


def packaged_fmus():
    """The FMUs `cargo xtask test` packages: every preset (one checked-in modelDescription
    each) and the example trains the tests drive."""
    names = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml")) + ["TabulatedPair", "PlanetarySet"]
    return [BUILD / f"{name}.fmu" for name in names]


def glibc_versions(binary):
    """The GLIBC symbol versions a shared library needs, as tuples."""
    symbols = subprocess.run(["objdump", "-T", str(binary)], capture_output=True, text=True, check=True).stdout
    return {tuple(int(p) for p in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+[0-9])", symbols)}


@pytest.mark.parametrize("fmu", packaged_fmus(), ids=lambda p: p.stem)
def test_the_linux_binary_needs_at_most_glibc_2_17(fmu, tmp_path):
    # The dynamic loader refuses a library that names a GLIBC symbol version newer than the
    # system's: the versions it names are what decides where it loads.
    with zipfile.ZipFile(fmu) as z:
        name = next(n for n in z.namelist() if n.startswith("binaries/linux64/"))
        binary = tmp_path / "binary.so"
        binary.write_bytes(z.read(name))
    versions = glibc_versions(binary)
    assert versions, "no GLIBC symbol version read"
    assert max(versions) <= (2, 17), f"{fmu.name} needs GLIBC_{'.'.join(map(str, max(versions)))}"


@pytest.mark.parametrize("fmu", packaged_fmus(), ids=lambda p: p.stem)
def test_every_port_is_an_osp_group_of_one_input_and_one_output(fmu):
    # The OSP description beside the FMU (where libcosim looks, named by modelName) and its
    # copy in the archive: each port of the train an AngularMechanicalPort of a torque and a
    # speed, one of them an input and the other an output, so that a group connection of two
    # ports carries one value each way.
    md = read_model_description(str(fmu))
    beside = fmu.with_name(f"{md.modelName}_OspModelDescription.xml")
    assert beside.exists(), f"{beside.name} is missing beside {fmu.name}"
    with zipfile.ZipFile(fmu) as z:
        assert z.read("OspModelDescription.xml") == beside.read_bytes()
    causality = {v.name: v.causality for v in md.modelVariables}
    # A port is what has an angle and a speed (a gear has a speed and no angle, a beam an angle
    # and no speed).
    names = set(causality)
    ports = {n[: -len(".angle")] for n in names if n.endswith(".angle") and n[: -len(".angle")] + ".speed" in names}
    groups = ET.parse(beside).getroot().find(f"{OSP}VariableGroups")
    found = {}
    for group in groups.findall(f"{OSP}AngularMechanicalPort"):
        torque, speed = (group.find(f"{OSP}{kind}/{OSP}Variable").get("ref") for kind in ("Torque", "AngularVelocity"))
        assert speed == f"{group.get('name')}.speed"
        assert {causality[torque], causality[speed]} == {"input", "output"}, (torque, speed)
        found[group.get("name")] = torque
    assert set(found) == ports
    for port, torque in found.items():
        # A speed-driven port offers the torque the train applies to what drives it.
        assert torque == (f"{port}.reaction_torque" if causality[f"{port}.speed"] == "input" else f"{port}.torque")


def test_a_source_fmu_builds_offline_into_bit_identical_results(tmp_path):
    out = tmp_path / "packaged"
    subprocess.run(["cargo", "xtask", "fmu", "--preset", "GearPair", "--sources", "--out", str(out)], cwd=ROOT, check=True)
    packaged = out / "GearPair.fmu"
    # fmu-manipulation-toolbox's checker takes the source FMU as compliant.
    check = subprocess.run([str(ROOT / ".venv" / "bin" / "fmutool"), "-input", str(packaged), "-check"], capture_output=True, text=True)
    assert check.returncode == 0 and "CRITICAL" not in check.stdout + check.stderr and "No semantic error" in check.stdout + check.stderr, check.stdout + check.stderr
    unpacked = tmp_path / "GearPair"
    with zipfile.ZipFile(packaged) as z:
        z.extractall(unpacked)
    shutil.rmtree(unpacked / "binaries")
    # An empty cargo home: no registry cache and no network, only what the FMU carries.
    env = dict(os.environ, CARGO_HOME=str(tmp_path / "empty-cargo-home"), CARGO_NET_OFFLINE="true")
    env.pop("CARGO_TARGET_DIR", None)
    rebuilt = tmp_path / "rebuilt.fmu"
    sources = unpacked / "extra" / "rust-sources"
    assert not (unpacked / "sources").exists(), "sources/ is for C sources that FMI tools compile"
    command = (sources / "README.md").read_text()
    assert "cargo run --release --offline -p fmu-binary" in command
    subprocess.run(["cargo", "run", "--release", "--offline", "-p", "fmu-binary", "--", "--fmu", str(rebuilt)], cwd=sources, env=env, check=True)
    assert (unpacked / "binaries" / "linux64" / "GearPair.so").exists()
    outputs = [v.name for v in read_model_description(str(packaged)).modelVariables if v.causality == "output"]
    a = simulate_fmu(str(packaged), stop_time=0.05, output_interval=1e-4, output=outputs)
    b = simulate_fmu(str(rebuilt), stop_time=0.05, output_interval=1e-4, output=outputs)
    assert len(a) == len(b) == 501
    for name in ["time", *outputs]:
        assert np.array_equal(a[name], b[name]), name
