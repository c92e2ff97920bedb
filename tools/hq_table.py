#!/usr/bin/env python3
"""The small-amplitude criteria of the shipped models (docs/hq.md): `tss_inverse hq MODEL
--speed-kt V --equivalent-delay D --json` per model, speed and delay, as Markdown tables.

  python3 tools/hq_table.py [--models bo105,...] [--speeds-kt 0,60] [--delays 0,0.1]
        [--response-type FILE]
  python3 tools/hq_table.py --sweep [--models ...] [--speeds-kt 0,60] [--sweep-duration S]
  python3 tools/hq_table.py --levels [--models ...] [--speeds-kt 0] [--delays 0.1]

One table per axis (roll, pitch, yaw): bandwidth (the lesser of gain and phase bandwidth for a
bare airframe, a rate response), phase bandwidth, omega_180 and phase delay, "-" where the
criterion is undefined (docs/hq.md says why); then the heave fit and the couplings. With
--sweep: per model, speed and axis, how far the frequency response identified from simulated
sweeps of the model is from the linearisation's (`tss_inverse hq --sweep`). With --levels: the
predicted Level of each chart of the shipped boundaries file, with its mark. Standard library
only (tools/_fly.py has the command's path)."""
import argparse
import json
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from _fly import command  # noqa: E402

MODELS = "bo105,lynx,puma,bo105_nonlinear,lynx_nonlinear,puma_nonlinear"


def hq(model, speed_kt, delay, response_type, extra=()):
    args = [str(command()), "hq", model, "--speed-kt", str(speed_kt),
            "--equivalent-delay", str(delay), "--json", *extra]
    if response_type:
        args += ["--response-type", response_type]
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode not in (0, 3):
        sys.exit(f"hq_table.py: {' '.join(args)}: {done.stderr.strip()}")
    return json.loads(done.stdout)


def cell(value, digits):
    return "-" if value is None else f"{value:.{digits}f}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--models", default=MODELS)
    p.add_argument("--speeds-kt", default="0,60")
    p.add_argument("--delays", default="0,0.1")
    p.add_argument("--response-type", default="")
    p.add_argument("--sweep", action="store_true")
    p.add_argument("--sweep-duration", default="120")
    p.add_argument("--levels", action="store_true")
    a = p.parse_args()
    if a.levels:
        levels_table(a)
        return
    if a.sweep:
        sweep_table(a)
        return
    runs = []
    for model in a.models.split(","):
        for speed in a.speeds_kt.split(","):
            for delay in a.delays.split(","):
                runs.append((model, speed, delay, hq(model, float(speed), float(delay),
                                                     a.response_type)))
    for axis in ("roll", "pitch", "yaw"):
        print(f"**{axis}**\n")
        print("| model | speed (kt) | delay (s) | omega_bw (rad/s) | phase bw (rad/s) | "
              "gain bw (rad/s) | omega_180 (rad/s) | tau_p (s) |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
        for model, speed, delay, r in runs:
            b = r["bandwidth"][axis]
            print(f"| {model} | {speed} | {delay} | {cell(b['omega_bw_rad_s'], 2)} | "
                  f"{cell(b['omega_bw_phase_rad_s'], 2)} | {cell(b['omega_bw_gain_rad_s'], 2)} | "
                  f"{cell(b['omega_180_rad_s'], 2)} | {cell(b['phase_delay_s'], 3)} |")
        print()
    print("**heave and couplings**\n")
    print("| model | speed (kt) | delay (s) | T_hdot_eq (s) | tau_hdot_eq (s) | "
          "pitch due to roll | roll due to pitch | yaw rate per collective, 3 s |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for model, speed, delay, r in runs:
        h, c = r["heave"], r["coupling"]
        T = f"ramp (> {10 * h['fit_duration_s']:.0f})" if "note" in h else f"{h['T_hdot_eq_s']:.2f}"
        print(f"| {model} | {speed} | {delay} | {T} | {h['tau_hdot_eq_s']:.3f} | "
              f"{cell(c['pitch_due_to_roll'], 2)} | {cell(c['roll_due_to_pitch'], 2)} | "
              f"{cell(c['yaw_rate_per_collective_rad_s_per_control_unit'], 2)} |")


def levels_table(a):
    rows, header = [], None
    for model in a.models.split(","):
        for speed in a.speeds_kt.split(","):
            for delay in a.delays.split(","):
                levels = hq(model, float(speed), float(delay), a.response_type)["levels"]
                cells, names = [], []
                for axis in ("roll", "pitch", "yaw", "heave"):
                    for e in levels[axis]:
                        short = {"target_acquisition_and_tracking": "tracking",
                                 "all_other_mtes": "other", "all": ""}[e["mte_category"]]
                        names.append(f"{axis} {short} ({e['mark']})".replace(" ()", "").replace("  ", " "))
                        cells.append("-" if e["level"] is None else str(e["level"]))
                header = names
                rows.append(f"| {model} | {speed} | {delay} | " + " | ".join(cells) + " |")
    print("| model | speed (kt) | delay (s) | " + " | ".join(header) + " |")
    print("|---|---:|---:|" + "---:|" * len(header))
    print("\n".join(rows))


def sweep_table(a):
    print("| model | speed (kt) | axis | points compared | largest gain difference (dB) | "
          "largest phase difference (deg) |")
    print("|---|---:|---|---:|---:|---:|")
    for model in a.models.split(","):
        for speed in a.speeds_kt.split(","):
            s = hq(model, float(speed), 0.0, "", ["--sweep", "--sweep-duration",
                                                  a.sweep_duration])["sweep"]
            for axis in ("roll", "pitch", "yaw"):
                x = s[axis]
                print(f"| {model} | {speed} | {axis} | {x['compared_points']} | "
                      f"{cell(x['largest_gain_difference_dB'], 2)} | "
                      f"{cell(x['largest_phase_difference_deg'], 1)} |")


if __name__ == "__main__":
    main()
