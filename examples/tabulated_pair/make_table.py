"""Writes mesh.csv: a synthetic loaded-tooth-contact table for the first contact of [Nilsson 2013]
(its sec. 3.3 and 4.1), shaped like its Fig. 3.10 and scaled to its ranges:
50 positions per mesh cycle, one block per motor torque of its Fig. 3.9 (60, 102.5, 158 and
165.5 N m), mean stiffness near 4.19e8 N/m with 2.3e7 N/m peak-to-peak, and an unloaded
error whose peak-to-peak grows with torque from 0.12 to 0.68 um (Fig. 4.2). The TE column is
the loaded TE (deflection F/k included), as LDP writes it. Not LDP output: a stand-in with the
same structure, for the example and the tests."""

import math
import pathlib

R_B1 = 0.025770259909396832  # GearPair pinion base radius, m
COS_BETA_B = math.cos(math.radians(30.0))
TORQUES = [60.0, 102.5, 158.0, 165.5]
TE_PP = {60.0: 0.12e-6, 102.5: 0.35e-6, 158.0: 0.62e-6, 165.5: 0.68e-6}

rows = ["# synthetic stand-in for an LDP table of [Nilsson 2013]: see make_table.py", "torque,position,stiffness,ste"]
for torque in TORQUES:
    force = torque / (R_B1 * COS_BETA_B)
    for i in range(50):
        p = i / 50
        # Contact-line-like stiffness: 3.43 pairs, a smooth step near 58 % of the cycle (Fig. 3.10).
        k = 4.19e8 + 1.15e7 * math.tanh(8 * math.cos(2 * math.pi * (p - 0.29))) / math.tanh(8)
        error = 0.5 * TE_PP[torque] * math.cos(2 * math.pi * p + 0.4)
        rows.append(f"{torque},{p:.2f},{k:.6e},{force / k + error:.6e}")
pathlib.Path(__file__).with_name("mesh.csv").write_text("\n".join(rows) + "\n")
