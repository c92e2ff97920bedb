#!/usr/bin/env python3
"""Regenerate data/models/{bo105,lynx,puma}.yaml from data/sources/helisim-linear-models.yaml.

The published A and B tables are copied verbatim; the conversion to aerodynamic derivatives
happens in C++ (include/tss/model/padfield_table.hpp), where it is tested. This script adds the
absolute trim controls and the control ranges, which the tables do not give (see ASSUMPTIONS).
Usage: python3 tools/make_model_files.py [SOURCE.yaml [OUT_DIR]]
  (defaults: data/sources/helisim-linear-models.yaml and data/models; needs PyYAML)
"""
import pathlib
import sys

import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
ASSUMED_LIMITS_DEG = {  # no source in the source data: a stated assumption, the same for all
    "theta_0": (0.0, 24.0),
    "theta_1s": (-12.0, 12.0),
    "theta_1c": (-8.0, 8.0),
    "theta_0tr": (-10.0, 25.0),
}
# No source gives actuator rates for these helicopters either: each control's full range per
# second, an order of magnitude of helicopter primary servos and pilot inputs, far above the
# 0.1-10 deg/s the shipped maneuvers demand (docs, actuator limits), so that they bind only
# where a study makes them tighter (model.control_rate_limits_deg_s in a maneuver).
ASSUMED_RATE_LIMITS_DEG_S = {n: hi - lo for n, (lo, hi) in ASSUMED_LIMITS_DEG.items()}
NATIVE = ["theta_0", "theta_1s", "theta_1c", "theta_0tr"]


def interp_linear_extrapolated(x, xs, ys):
    if x <= xs[0]:
        i = 0
    elif x >= xs[-1]:
        i = len(xs) - 2
    else:
        i = max(k for k in range(len(xs) - 1) if xs[k] <= x)
    s = (x - xs[i]) / (xs[i + 1] - xs[i])
    return ys[i] + s * (ys[i + 1] - ys[i])


def fmt_row(row):
    return "[" + ", ".join(f"{v:.4f}" for v in row) + "]"


def main():
    source = sys.argv[1] if len(sys.argv) > 1 else ROOT / "data/sources/helisim-linear-models.yaml"
    out_dir = sys.argv[2] if len(sys.argv) > 2 else ROOT / "data/models"
    data = yaml.safe_load(open(source))
    flight_test = data["bo105_flight_test_trim_deg"]
    for key, heli in data["helicopters"].items():
        inertia = heli["inertia_kgm2"]
        out = []
        out.append(f"# {heli['name']}: Helisim linearised model for tss-inverse.")
        out.append(f"# A and B: {heli['source']} (Padfield, Helicopter Flight Dynamics, 2nd ed., 2007,")
        out.append("# App. 4B.3), copied verbatim from data/sources/helisim-linear-models.yaml (a transcription")
        out.append("# of the public HEROES toolbox data files). Mass and inertias: Padfield App. 4B.1.")
        out.append("# Units SI; angles rad. Regenerate with tools/make_model_files.py.")
        out.append("# Orders (Padfield): states [u, w, q, theta, v, p, phi, r];")
        out.append("#   rows [X, Z, M, theta_dot, Y, L, phi_dot, N]; controls [theta_0, theta_1s, theta_1c, theta_0tr].")
        out.append("# Roles (include/tss/model/padfield_table.hpp): delta_A = theta_1c, delta_B = theta_1s,")
        out.append("#   delta_C = theta_0, delta_P = theta_0tr, native signs kept (theta_1c > 0 rolls left,")
        out.append("#   theta_0tr > 0 yaws nose right: opposite to the paper's stick conventions for A and P).")
        out.append("# The A rows contain trim kinematic and gravity terms; the loader removes them.")
        out.append("#")
        out.append("# ASSUMPTION (no source): control ranges below are not published with these tables.")
        out.append("#   They are the same assumed blade-pitch ranges for all three helicopters.")
        out.append("# ASSUMPTION (no source): control rate limits below are each control's full range per")
        out.append("#   second (order of magnitude of helicopter primary servos; docs, actuator limits).")
        if key == "bo105":
            out.append("# trim_controls_deg: Bo-105 flight-test trim (Padfield Ch. 4 figures, digitised in")
            out.append("#   data/sources/helisim-linear-models.yaml), interpolated linearly in speed,")
            out.append("#   extrapolated linearly past 100 kt.")
        else:
            out.append("# ASSUMPTION (no source): absolute trim controls of this helicopter are not in the source")
            out.append("#   data; trim_controls_deg reuse the Bo-105 flight-test trim at the same speed as a")
            out.append("#   stand-in. They only set where the assumed ranges sit; the linear model uses deviations.")
        out.append(f"name: \"{heli['name']}\"")
        out.append(f"source: \"{heli['source']}\"")
        out.append(f"gravity_mps2: {data['g']}")
        out.append(f"mass_kg: {heli['mass_kg']}")
        out.append("inertia_kgm2: {" + ", ".join(f"{k}: {inertia[k]}" for k in ["Ixx", "Iyy", "Izz", "Ixz"]) + "}")
        out.append("control_limits_deg:  # [min, max], ASSUMED (see header)")
        for n in NATIVE:
            lo, hi = ASSUMED_LIMITS_DEG[n]
            out.append(f"  {n}: [{lo}, {hi}]")
        out.append("control_rate_limits_deg_s:  # largest |d/dt| per control, ASSUMED (see header)")
        for n in NATIVE:
            out.append(f"  {n}: {ASSUMED_RATE_LIMITS_DEG_S[n]}")
        out.append("flight_conditions:")
        for fc in heli["flight_conditions"]:
            kt = fc["speed_kt"]
            trim = {n: interp_linear_extrapolated(kt, flight_test[n]["speed_kt"], flight_test[n]["value"])
                    for n in NATIVE}
            out.append(f"  - speed_kt: {kt}")
            out.append("    trim_controls_deg: {" + ", ".join(f"{n}: {trim[n]:.4f}" for n in NATIVE) + "}")
            out.append("    A:")
            out.extend(f"      - {fmt_row(r)}" for r in fc["A"])
            out.append("    B:")
            out.extend(f"      - {fmt_row(r)}" for r in fc["B"])
        with open(f"{out_dir}/{key}.yaml", "w") as f:
            f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
