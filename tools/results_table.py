#!/usr/bin/env python3
"""Runs tss_inverse on the shipped maneuvers and prints the docs' result tables (Markdown).

Usage: python3 tools/results_table.py [BUILD_DIR] [--SECTION ...]   (default build/release;
needs only the standard library). Each figure is read from the command's JSON report. With no
section every table is printed, each after its name; --bo105, --bo105-paper, --vehicles,
--attitude-filter, --attitude-filter-vehicles, --attitude-filter-lead, --methods, --lo-delay,
--fast-control-forces and --nonlinear (the paper's maneuvers on the Helisim-level models,
three methods) print one each: the docs' blocks, checked by tools/doc_figures.py.
"""
import sys

from _fly import ROOT, command, fly

ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
EXE = command(ARGS[0] if ARGS else "build/release")
MANEUVERS = ["hurdle_hop", "slalom_sideslip", "slalom_heading", "side_step",
             "turn_left_40s", "turn_right_40s", "turn_left_20s", "turn_right_20s"]


def run(yaml_text, stem, *args, with_csv=False):
    code, report, rows = fly(None, *args, exe=EXE, text=yaml_text, stem=stem,
                             read_csv=read_csv if with_csv else None)
    return (report, code, rows) if with_csv else (report, code)


def read_csv(path):
    lines = path.read_text().splitlines()
    names = lines[0].split(",")
    cols = {n: [] for n in names}
    for line in lines[1:]:
        for n, v in zip(names, line.split(",")):
            cols[n].append(float(v))
    return cols


def oscillation(cols, name, t_from):
    """Half peak-to-peak amplitude (deg) and mean period (s, from zero crossings about the
    mean) of a CSV column after t_from; period '-' when it does not oscillate."""
    v = [x for t, x in zip(cols["t"], cols[name]) if t >= t_from]
    t = [t for t in cols["t"] if t >= t_from]
    if len(v) < 4:
        return float("nan"), "-"
    mean = sum(v) / len(v)
    crossings = [t[i] for i in range(1, len(v)) if (v[i - 1] - mean) * (v[i] - mean) < 0]
    amp = (max(v) - min(v)) / 2
    period = f"{2 * (crossings[-1] - crossings[0]) / (len(crossings) - 1):.2f}" if len(crossings) >= 3 else "-"
    return amp, period


def variant(name, solver_extra="", model=None):
    text = (ROOT / "data/maneuvers" / f"{name}.yaml").read_text()
    if model:
        text = text.replace("builtin: bo105", f"builtin: {model}")
    if solver_extra:
        text = "\n".join(l for l in text.splitlines() if not l.strip().startswith("attitude_filter_frequency"))
        text += "\n" + "".join(f"  {kv}\n" for kv in solver_extra.split(";"))
    return text


def row(label, r, code):
    rates = "/".join(f"{v:.1f}" for v in r["peak_rates_deg_s"])
    return (f"| {label} | {r['status'] if code in (0, 3) else 'exit ' + str(code)} | "
            f"{r['max_position_error_m']:.2f} | {r['final_position_error_m']:.2f} | {rates} | "
            f"{max(r['final_rates_deg_s']):.2f} | {max(r['control_sign_changes_per_s']):.2f} | "
            f"{r['cpu_seconds'] * 1e3:.1f} | {r['rhs_evaluations']} |")


HEADER = ("| {} | status | max error (m) | final error (m) | peak p/q/r (deg/s) | "
          "rates last 2 s (deg/s) | sign changes (1/s) | CPU (ms) | derivative evaluations |\n"
          "|---|---|---|---|---|---|---|---|---|")


def nonlinear():
    print(HEADER.format("vehicle / maneuver / method"))
    for heli in ["bo105_nonlinear", "lynx_nonlinear", "puma_nonlinear"]:
        maneuvers = MANEUVERS if heli == "bo105_nonlinear" else ["hurdle_hop", "side_step", "slalom_sideslip", "turn_left_40s"]
        for m in maneuvers:
            for label, args in [("tss", []), ("tss paper", ["--no-drift-correction", "--set", "solver.predictor=helix"]), ("lo", ["--method", "lo"])]:
                r, code = run(variant(m, model=heli), m, *args)
                print(row(f"{heli} {m} {label}", r, code))


def bo105(args):
    print(HEADER.format("maneuver"))
    for m in MANEUVERS:
        r, code = run(variant(m), m, *args)
        print(row(m, r, code))


def vehicles():
    print(HEADER.format("vehicle / maneuver"))
    for heli in ["bo105", "lynx", "puma"]:
        for m in ["hurdle_hop", "side_step", "slalom_sideslip", "turn_left_40s"]:
            r, code = run(variant(m, model=heli), m)
            print(row(f"{heli} {m}", r, code))


def attitude_filter():
    print("| maneuver | scheme | omega_n (rad/s) | lag 2 zeta/omega_n (s) | max error (m) | final error (m) | peak p/q/r (deg/s) |")
    print("|---|---|---|---|---|---|---|")
    for m in ["hurdle_hop", "slalom_sideslip", "side_step", "turn_left_20s"]:
        for args, scheme in [([], "drift"), (["--no-drift-correction", "--set", "solver.predictor=helix"], "paper")]:
            for wn in [10, 20, 30]:
                r, code = run(variant(m, f"attitude_filter_frequency: {wn}"), m, *args)
                rates = "/".join(f"{v:.1f}" for v in r["peak_rates_deg_s"])
                status = "" if r["status"] == "ok" else f" ({r['status']})"
                print(f"| {m} | {scheme} | {wn} | {2 / wn:.3f} | {r['max_position_error_m']:.2f}{status} | "
                      f"{r['final_position_error_m']:.2f} | {rates} |")


def attitude_filter_vehicles():
    print("| vehicle | omega_n (rad/s) | hurdle-hop max error (m) | side-step max error (m) |")
    print("|---|---|---|---|")
    for heli in ["bo105", "lynx", "puma"]:
        for wn in [10, 20, 30]:
            cells = []
            for m in ["hurdle_hop", "side_step"]:
                r, code = run(variant(m, f"attitude_filter_frequency: {wn}", model=heli), m)
                cells.append(f"{r['max_position_error_m']:.2f}" + ("" if r["status"] == "ok" else
                             f" ({r['status']} at {r['failure_time_s']:.1f} s)"))
            print(f"| {heli} | {wn} | {cells[0]} | {cells[1]} |")


def attitude_filter_lead():
    print("| vehicle | maneuver | scheme | lead | status | max error (m) | final error (m) | rates last 2 s (deg/s) |")
    print("|---|---|---|---|---|---|---|---|")
    for heli in ["bo105", "puma"]:
        for m in ["hurdle_hop", "slalom_sideslip", "side_step", "turn_left_20s"]:
            for args, scheme in [([], "drift"), (["--no-drift-correction", "--set", "solver.predictor=helix"], "paper")]:
                for lead in ["false", "true"]:
                    text = variant(m, model=heli) + f"  attitude_filter_lead: {lead}\n"
                    r, code = run(text, m, *args)
                    status = r["status"] if r["status"] == "ok" else f"{r['status']} at {r['failure_time_s']:.1f} s"
                    print(f"| {heli} | {m} | {scheme} | {lead} | {status} | {r['max_position_error_m']:.2f} | "
                          f"{r['final_position_error_m']:.2f} | {max(r['final_rates_deg_s']):.2f} |")


ENDS = {"hurdle_hop": 21.0, "slalom_sideslip": 35.0, "side_step": 11.0}


def methods():
    print("| maneuver | method | status | max error (m) | final error (m) | peak p/q/r (deg/s) | "
          "sign changes (1/s) | CPU (ms) | derivative evaluations | after the maneuver: roll amplitude (deg) / period (s) | yaw amplitude (deg) / period (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for m, t_end in ENDS.items():
        for method in ["tss", "lo", "integration"]:
            r, code, cols = run(variant(m), m, "--method", method, with_csv=True)
            status = r["status"] if r["status"] == "ok" else f"{r['status']} at {r['failure_time_s']:.2f} s"
            rates = "/".join(f"{v:.1f}" for v in r["peak_rates_deg_s"])
            ra, rp = oscillation(cols, "phi_deg", t_end + 1.0)
            ya, yp = oscillation(cols, "psi_deg", t_end + 1.0)
            print(f"| {m} | {method} | {status} | {r['max_position_error_m']:.3f} | {r['final_position_error_m']:.3f} | "
                  f"{rates} | {max(r['control_sign_changes_per_s']):.2f} | {r['cpu_seconds'] * 1e3:.1f} | "
                  f"{r['rhs_evaluations']} | {ra:.4f} / {rp} | {ya:.4f} / {yp} |")


def lo_delay():
    print("| maneuver | delta_tau (s) | status | max error (m) | sign changes (1/s) | roll amplitude after (deg) / period (s) | CPU (ms) |")
    print("|---|---|---|---|---|---|---|")
    for m, t_end in ENDS.items():
        for tau in [0.0625, 0.125, 0.25, 0.5, 1.0]:
            r, code, cols = run(variant(m, f"lo_delay: {tau}"), m, "--method", "lo", with_csv=True)
            status = r["status"] if r["status"] == "ok" else f"{r['status']} at {r['failure_time_s']:.2f} s"
            ra, rp = oscillation(cols, "phi_deg", t_end + 1.0)
            print(f"| {m} | {tau} | {status} | {r['max_position_error_m']:.3f} | "
                  f"{max(r['control_sign_changes_per_s']):.2f} | {ra:.4f} / {rp} | {r['cpu_seconds'] * 1e3:.1f} |")


def fast_control_forces():
    print("| maneuver | u_F_bar forces | max error (m) | final error (m) | rates last 2 s (deg/s) |")
    print("|---|---|---|---|---|")
    for m in ["turn_left_40s", "turn_right_40s", "turn_left_20s", "turn_right_20s"]:
        for label, extra in [("included", ""), ("neglected", "neglect_fast_control_forces: true")]:
            text = variant(m, extra) if extra else variant(m)
            r, code = run(text, m, "--no-drift-correction", "--set", "solver.predictor=helix")
            print(f"| {m} | {label} | {r['max_position_error_m']:.2f} | {r['final_position_error_m']:.2f} | "
                  f"{max(r['final_rates_deg_s']):.2f} |")


SECTIONS = {
    "bo105": lambda: bo105([]),
    "bo105-paper": lambda: bo105(["--no-drift-correction", "--set", "solver.predictor=helix"]),
    "vehicles": vehicles,
    "attitude-filter": attitude_filter,
    "attitude-filter-vehicles": attitude_filter_vehicles,
    "attitude-filter-lead": attitude_filter_lead,
    "methods": methods,
    "lo-delay": lo_delay,
    "fast-control-forces": fast_control_forces,
    "nonlinear": nonlinear,
}


def main():
    chosen = [a.removeprefix("--") for a in sys.argv[1:] if a.startswith("--")]
    for name in chosen or SECTIONS:
        if name not in SECTIONS:
            sys.exit(f"results_table.py: unknown section --{name} (known: --{', --'.join(SECTIONS)})")
        if not chosen:
            print(f"\n--{name}\n")
        SECTIONS[name]()


if __name__ == "__main__":
    main()
