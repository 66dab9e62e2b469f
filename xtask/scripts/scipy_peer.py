"""The peer a gear engineer would write: the lumped model of a parallel-axis train with Fourier
mesh waveforms, assembled in numpy from the FMU's gear-train file (topology, resources/train.toml)
and its parameters (the numbers: start values in modelDescription.xml, derived ones read from an
instance), integrated with scipy's
solve_ivp (DOP853). Written from the equations (the README's equation of motion, What it is, with the reaction of the tooth springs' phase-dependent energy on
the driving gears; [Rashidi & Krantz 1992] eq. 4-8, [Double-input split n.d.] eq. 5), not from the Rust code. `cargo xtask bench` times it beside the native run.

    python scipy_peer.py FMU DURATION RTOL

prints `wall <s>`, `rhs <evaluations>` and then the DTE of every mesh every 1 ms, one line per
sample. Coordinates are the deviations u = q - r Omega t from the rigid rotation at the constant
input speed; the initial state is the static equilibrium under mean stiffness."""

import math
import sys
import time
import tomllib
import zipfile
from collections import deque

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from scipy.integrate import solve_ivp


def numbers(fmu):
    """The FMU's numbers: the start values of its parameters, and its calculated parameters (what
    it derives where the file gives none, such as a blank's mass), read after initialisation."""
    md = read_model_description(fmu)
    p = {v.name: float(v.start) for v in md.modelVariables if v.start is not None}
    calculated = [v for v in md.modelVariables if v.causality == "calculatedParameter" and v.type == "Real"]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="peer")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    p.update(zip((v.name for v in calculated), slave.getReal([v.valueReference for v in calculated])))
    slave.terminate()
    slave.freeInstance()
    return p


def assemble(fmu):
    with zipfile.ZipFile(fmu) as z:
        train = tomllib.loads(z.read("resources/train.toml").decode())
    p = numbers(fmu)
    gears = [g["name"] for g in train["gear"]]
    gear = {g["name"]: g for g in train["gear"]}
    body = {g: gear[g].get("body", g) for g in gears}
    for m in train["mesh"]:
        if m.get("waveform", "fourier") != "fourier" or m.get("line_of_action", "pressure_angle") != "pressure_angle" or m.get("table"):
            raise SystemExit(f"the peer covers Fourier waveforms on the pressure-angle line of action only (mesh {m['name']})")
    lossy = [m["name"] for m in train["mesh"] if m.get("friction_coefficient", 0) or m.get("oil_viscosity", 0)]
    lossy += [b["name"] for b in train.get("bearing", []) if b.get("drag_torque", 0) or b.get("friction_coefficient", 0)]
    if lossy:
        raise SystemExit(f"the peer covers trains without friction only ({', '.join(lossy)})")
    if train.get("beam") or any(gear[g].get("internal") for g in gears):
        raise SystemExit("the peer covers external parallel-axis pairs without balance beams only")
    places = {}
    for b in train.get("bearing", []):
        places.setdefault(body[b["gear"]], set()).add(b.get("axial_position", 0.0))
    if any("k_tilt" in b for b in train.get("bearing", [])) or any(len(p) > 1 for p in places.values()):
        raise SystemExit("the peer covers bodies rigid in tilt only (no k_tilt, each body's bearings at one axial position)")
    # Coordinates: gear rotations, body translations that some bearing holds, torque-port nodes.
    index, mass = {}, []

    def coordinate(key, m):
        index[key] = len(mass)
        mass.append(m)

    for g in gears:
        coordinate(("rot", g), p[f"{g}.inertia"])
    bodies = list(dict.fromkeys(body[g] for g in gears))
    for b in bodies:
        m_body = sum(p[f"{g}.mass"] for g in gears if body[g] == b)
        for axis, k in enumerate(("kx", "ky", "kz")):
            if any(body[br["gear"]] == b and f"{br['name']}.{k}" in p for br in train.get("bearing", [])):
                coordinate(("tr", b, axis), m_body)
    ports = train["port"]
    for port in ports:
        if port["drive"] == "torque":
            coordinate(("node", port["name"]), p[f"{port['name']}.inertia"])
    n = len(mass)
    mass = np.array(mass)
    K, C = np.zeros((n, n)), np.zeros((n, n))

    def spring(i, j, k, c):
        for a, b, s in ((i, i, 1), (j, j, 1), (i, j, -1), (j, i, -1)):
            if a is not None and b is not None:
                K[a, b] += s * k
                C[a, b] += s * c

    for br in train.get("bearing", []):
        for axis, k in enumerate(("kx", "ky", "kz")):
            if f"{br['name']}.{k}" in p:
                i = index[("tr", body[br["gear"]], axis)]
                spring(i, None, p[f"{br['name']}.{k}"], 2 * p[f"{br['name']}.damping_ratio"] * math.sqrt(p[f"{br['name']}.{k}"] * mass[i]))
    for s in train.get("shaft", []):
        a, b = (index[("rot", g)] for g in s["gears"])
        j_eq = mass[a] * mass[b] / (mass[a] + mass[b])
        spring(a, b, p[f"{s['name']}.k"], 2 * p[f"{s['name']}.damping_ratio"] * math.sqrt(p[f"{s['name']}.k"] * j_eq))
    torques = np.zeros(n)
    reference = next(port for port in ports if port["drive"] == "speed")
    for port in ports:
        g = index[("rot", port["gear"])]
        k, zeta = p[f"{port['name']}.shaft_k"], p[f"{port['name']}.shaft_damping_ratio"]
        if port["drive"] == "speed":
            spring(g, None, k, 2 * zeta * math.sqrt(k * mass[g]))
        else:
            node = index[("node", port["name"])]
            spring(g, node, k, 2 * zeta * math.sqrt(k * mass[g] * mass[node] / (mass[g] + mass[node])))
            torques[node] = p[f"{port['name']}.torque"]
    # Speed ratios and senses from the reference port's gear (+1: counter-clockwise).
    ratio, sense = {reference["gear"]: 1.0}, {reference["gear"]: 1.0}
    queue = deque([reference["gear"]])
    while queue:
        g = queue.popleft()
        links = [(m["gears"], p[f"{m['gears'][0]}.teeth"] / p[f"{m['gears'][1]}.teeth"], -1.0) for m in train["mesh"]]
        links += [(s["gears"], 1.0, 1.0) for s in train.get("shaft", [])]
        for (a, b), r, s in links:
            for x, y, rr in ((a, b, r), (b, a, 1 / r)):
                if x == g and y not in ratio:
                    ratio[y], sense[y] = ratio[x] * rr, sense[x] * s
                    queue.append(y)
    meshes = []
    for m in train["mesh"]:
        a, b = m["gears"]
        name = m["name"]
        beta = p[f"{a}.helix_angle"]
        alpha_t = math.atan(math.tan(p[f"{a}.normal_pressure_angle"]) / math.cos(beta))
        r_b = [0.5 * p[f"{g}.teeth"] * p[f"{g}.normal_module"] / math.cos(beta) * math.cos(alpha_t) for g in (a, b)]
        beta_b = math.atan(math.tan(beta) * math.cos(alpha_t))
        # Working pressure angle from the centre distance: cos alpha_wt = (r_b1 + r_b2) / a_w.
        reference_distance = sum(0.5 * p[f"{g}.teeth"] * p[f"{g}.normal_module"] / math.cos(beta) for g in (a, b))
        if any(p.get(f"{g}.profile_shift", 0.0) for g in (a, b)):
            raise SystemExit("the peer covers pairs without profile shift only")
        alpha_w = math.acos(sum(r_b) / p.get(f"{name}.center_distance", reference_distance))
        # Line of action leaves the centre line at psi + s_a (90 deg - alpha_wt); axial share
        # -s_a h_a sin(beta_b), h = +1 for a right-hand driving gear.
        lam = p[f"{name}.installation_angle"] + sense[a] * (math.pi / 2 - alpha_w)
        hand = {"right": 1.0, "left": -1.0}.get(gear[a].get("hand"), 0.0)
        normal = [math.cos(beta_b) * math.cos(lam), math.cos(beta_b) * math.sin(lam), -sense[a] * hand * math.sin(beta_b)]
        v = np.zeros(n)
        v[index[("rot", a)]] += math.cos(beta_b) * r_b[0]
        v[index[("rot", b)]] -= math.cos(beta_b) * r_b[1]
        for axis in range(3):
            for g, s in ((a, 1.0), (b, -1.0)):
                key = ("tr", body[g], axis)
                if key in index:
                    v[index[key]] += s * normal[axis]
        ia, ib = mass[index[("rot", a)]], mass[index[("rot", b)]]
        # The mass of the mesh deflection along the tooth normal on rigid supports: the
        # transverse equivalent mass over cos^2(beta_b), so that damping_ratio is its mode's.
        m_eq = ia * ib / (ia * r_b[1] ** 2 + ib * r_b[0] ** 2) / math.cos(beta_b) ** 2
        k_mean = p[f"{name}.k_mean"]
        harmonics = lambda key: np.array([p[f"{name}.{key}[{i}]"] for i in range(1, 100) if f"{name}.{key}[{i}]" in p])
        meshes.append({
            "v": v, "k_mean": k_mean, "c": 2 * p[f"{name}.damping_ratio"] * math.sqrt(k_mean * m_eq),
            "k_cos": harmonics("stiffness_cos"), "k_sin": harmonics("stiffness_sin"),
            "e_mean": p.get(f"{name}.ste_mean", 0.0), "e_cos": harmonics("ste_cos"), "e_sin": harmonics("ste_sin"),
            "driver": index[("rot", a)], "z": p[f"{a}.teeth"], "ratio": ratio[a], "phase": p.get(f"{name}.phase", 0.0) / (2 * math.pi),
        })
    omega = p[f"{reference['name']}.speed"]
    # Error scale per coordinate: 1 um along the tooth normal (rotations over their gear's
    # reference radius), velocities at the highest natural frequency.
    length = np.ones(n)
    for g in gears:
        length[index[("rot", g)]] = 0.5 * p[f"{g}.teeth"] * p[f"{g}.normal_module"] / math.cos(p[f"{g}.helix_angle"])
    for port in ports:
        if ("node", port["name"]) in index:
            length[index[("node", port["name"])]] = length[index[("rot", port["gear"])]]
    k_mean = K + sum(m["k_mean"] * np.outer(m["v"], m["v"]) for m in meshes)
    omega_max = math.sqrt(max(np.linalg.eigvalsh(k_mean / np.sqrt(np.outer(mass, mass)))))
    scale = np.concatenate([1e-6 / length, omega_max * 1e-6 / length])
    return mass, K, C, torques, meshes, omega, scale


def fourier(cos, sin, phi):
    """sum_n cos_n cos(2 pi n phi) + sin_n sin(2 pi n phi) and its d/dphi."""
    value, slope = 0.0, 0.0
    for n, c in enumerate(cos, start=1):
        value += c * math.cos(2 * math.pi * n * phi)
        slope -= 2 * math.pi * n * c * math.sin(2 * math.pi * n * phi)
    for n, s in enumerate(sin, start=1):
        value += s * math.sin(2 * math.pi * n * phi)
        slope += 2 * math.pi * n * s * math.cos(2 * math.pi * n * phi)
    return value, slope


def main():
    fmu, duration, rtol = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    mass, K, C, torques, meshes, omega, scale = assemble(fmu)
    n = len(mass)
    # Static equilibrium under mean stiffness: (K + sum k_mean v v^T) u = T + sum k_mean e_mean v.
    k_static = K + sum(m["k_mean"] * np.outer(m["v"], m["v"]) for m in meshes)
    u0 = np.linalg.solve(k_static, torques + sum(m["k_mean"] * m["e_mean"] * m["v"] for m in meshes))
    evaluations = [0]

    def rhs(t, y):
        evaluations[0] += 1
        u, du = y[:n], y[n:]
        force = torques - K @ u - C @ du
        for m in meshes:
            rate = m["z"] * (m["ratio"] * omega + du[m["driver"]]) / (2 * math.pi)
            phi = m["z"] * (m["ratio"] * omega * t + u[m["driver"]]) / (2 * math.pi) + m["phase"]
            dk, dk_slope = fourier(m["k_cos"], m["k_sin"], phi)
            de, de_slope = fourier(m["e_cos"], m["e_sin"], phi)
            deflection = m["v"] @ u - (m["e_mean"] + de)
            f = (m["k_mean"] + dk) * deflection + m["c"] * (m["v"] @ du - de_slope * rate)
            force -= f * m["v"]
            # The reaction of the phase-dependent energy k(phi) delta^2 / 2 and of the damping on
            # the driving gear, whose angle the phase follows: F e' - k' delta^2 / 2 per cycle.
            force[m["driver"]] += (f * de_slope - 0.5 * dk_slope * deflection**2) * m["z"] / (2 * math.pi)
        return np.concatenate([du, force / mass])

    samples = np.arange(1, int(round(duration / 1e-3)) + 1) * 1e-3
    start = time.perf_counter()
    solution = solve_ivp(rhs, (0.0, samples[-1]), np.concatenate([u0, np.zeros(n)]), method="DOP853", rtol=rtol, atol=rtol * scale, t_eval=samples)
    wall = time.perf_counter() - start
    print(f"wall {wall}")
    print(f"rhs {evaluations[0]}")
    for column in solution.y.T:
        print(",".join(f"{m['v'] @ column[:n]:.17e}" for m in meshes))


if __name__ == "__main__":
    main()
