"""Figures of one or two tss_inverse runs, in the arrangement of the paper's Figs. 2-11.

    python -m tss_inverse.plot RUN.csv [OTHER.csv] [-o DIR] [--label NAME ...] [--name STEM]

Writes DIR/STEM_controls.{png,svg} (the four controls as fractions of full range, with the
slow-timescale values of the cyclic and pedals where the run has them, and the spans a
control was held at or asked beyond a limit shaded, from the delta_X_sat columns of
solver.saturation: hold) and
DIR/STEM_states.{png,svg} (speed, Euler angles against the attitude commands, altitude and
ground track against the desired path). With two CSVs (say tss and lo) both
runs are overlaid; the desired path is the first run's. Runs in the package's environment
(.venv, made by scripts/setup), whatever python3 comes first on PATH. Exit 2 on an
unreadable or malformed CSV.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

# The columns every run CSV has (docs/maneuver-format.md).
REQUIRED = ["t", "R_N", "R_E", "R_D", "R_N_des", "R_E_des", "R_D_des", "V",
            "phi_deg", "theta_deg", "psi_deg",
            "delta_A_frac", "delta_B_frac", "delta_C_frac", "delta_P_frac"]

# Panels of the control figure: (column, slow-timescale column or None, axis label).
CONTROL_PANELS = [
    ("delta_C_frac", None, "collective $\\delta_C$"),
    ("delta_B_frac", "delta_B_bar_frac", "longitudinal cyclic $\\delta_B$"),
    ("delta_A_frac", "delta_A_bar_frac", "lateral cyclic $\\delta_A$"),
    ("delta_P_frac", "delta_P_bar_frac", "pedals $\\delta_P$"),
]
RUN_COLOURS = ["tab:blue", "tab:red"]


class CsvError(Exception):
    pass


def load_run(path):
    """Columns of a run CSV as lists of floats, keyed by header name."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise CsvError(f"{path}: cannot read: {e.strerror}") from e
    if not rows:
        raise CsvError(f"{path}:1: empty file, expected a header row")
    header = rows[0]
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        raise CsvError(f"{path}:1: missing column(s) {', '.join(missing)}")
    columns = {name: [] for name in header}
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise CsvError(f"{path}:{line}: {len(row)} cells, header has {len(header)}")
        for name, cell in zip(header, row):
            try:
                columns[name].append(float(cell))
            except ValueError as e:
                raise CsvError(f"{path}:{line}: column {name}: not a number: '{cell}'") from e
    if not columns["t"]:
        raise CsvError(f"{path}:2: no data rows")
    return columns


def has_values(run, column):
    return column in run and any(not math.isnan(v) for v in run[column])


def saturated_spans(run, column):
    """(start, end) times where the run held this control at a limit: its `delta_X_sat`
    column (solver.saturation: hold) is 1 from the row at start to the row before end."""
    sat = column.replace("_frac", "_sat")
    if sat not in run:
        return []
    spans, start = [], None
    t = run["t"]
    for k, flag in enumerate(run[sat]):
        if flag >= 0.5 and start is None:
            start = t[k]
        if flag < 0.5 and start is not None:
            spans.append((start, t[k]))
            start = None
    if start is not None:
        spans.append((start, t[-1]))
    return spans


def controls_figure(runs, labels):
    fig, axes = plt.subplots(len(CONTROL_PANELS), 1, sharex=True, figsize=(7, 8))
    for ax, (column, slow_column, title) in zip(axes, CONTROL_PANELS):
        for run, label, colour in zip(runs, labels, RUN_COLOURS):
            for i, (start, end) in enumerate(saturated_spans(run, column)):
                ax.axvspan(start, end, color=colour, alpha=0.15, linewidth=0,
                           label=f"{label}, saturated (held, or asked beyond a limit)" if i == 0 else None)
            ax.plot(run["t"], run[column], color=colour, label=label)
            if slow_column and has_values(run, slow_column):
                ax.plot(run["t"], run[slow_column], color=colour, linestyle="--", linewidth=0.9,
                        label=f"{label}, slow timescale")
        ax.set_ylabel(title + "\n(fraction)")
        ax.grid(True, alpha=0.3)
    # The cyclic panel has every kind of line (the collective has no slow-timescale value);
    # shaded spans can be on any panel.
    handles, names = axes[1].get_legend_handles_labels()
    for ax in axes:
        for h, n in zip(*ax.get_legend_handles_labels()):
            if n not in names:
                handles.append(h)
                names.append(n)
    axes[0].legend(handles, names, fontsize="small", loc="best")
    axes[-1].set_xlabel("t (s)")
    fig.suptitle("Controls, fraction of full range")
    fig.tight_layout()
    return fig


def widen_narrow_axis(ax, east, north, min_ratio=0.05):
    """Shows at least min_ratio of the north span across, so centimetres of east drift on a
    straight track do not look like a slalom."""
    north_span = max(north) - min(north)
    east_span = max(east) - min(east)
    if east_span < min_ratio * north_span:
        centre = 0.5 * (max(east) + min(east))
        ax.set_xlim(centre - 0.5 * min_ratio * north_span, centre + 0.5 * min_ratio * north_span)


def states_figure(runs, labels):
    fig, axes = plt.subplots(3, 2, figsize=(10, 9))
    panels = {
        "speed": axes[0][0], "phi": axes[0][1], "theta": axes[1][0],
        "psi": axes[1][1], "altitude": axes[2][0], "track": axes[2][1],
    }
    desired = runs[0]
    for run, label, colour in zip(runs, labels, RUN_COLOURS):
        panels["speed"].plot(run["t"], run["V"], color=colour, label=label)
        for angle in ("phi", "theta", "psi"):
            ax = panels[angle]
            ax.plot(run["t"], run[f"{angle}_deg"], color=colour, label=label)
            if has_values(run, f"{angle}_cmd_deg"):
                ax.plot(run["t"], run[f"{angle}_cmd_deg"], color=colour, linestyle="--",
                        linewidth=0.9, label=f"{label}, command")
        panels["altitude"].plot(run["t"], [-d for d in run["R_D"]], color=colour, label=label)
        panels["track"].plot(run["R_E"], run["R_N"], color=colour, label=label)
    panels["altitude"].plot(desired["t"], [-d for d in desired["R_D_des"]], color="black",
                            linestyle=":", label="desired")
    panels["track"].plot(desired["R_E_des"], desired["R_N_des"], color="black", linestyle=":",
                         label="desired")
    titles = {
        "speed": ("t (s)", "V (m/s)"), "phi": ("t (s)", "$\\phi$ (deg)"),
        "theta": ("t (s)", "$\\theta$ (deg)"), "psi": ("t (s)", "$\\psi$ (deg)"),
        "altitude": ("t (s)", "altitude $-R_D$ (m)"), "track": ("east $R_E$ (m)", "north $R_N$ (m)"),
    }
    widen_narrow_axis(panels["track"], desired["R_E_des"], desired["R_N_des"])
    for key, ax in panels.items():
        ax.set_xlabel(titles[key][0])
        ax.set_ylabel(titles[key][1])
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="x-small", loc="best")
    fig.suptitle("States against the specified outputs")
    fig.tight_layout()
    return fig


def make_figures(runs, labels):
    """{'controls': Figure, 'states': Figure} for one or two runs."""
    return {"controls": controls_figure(runs, labels), "states": states_figure(runs, labels)}


def plot_runs(csv_paths, out_dir=".", labels=None, name=None):
    """Draws the figures of one or two run CSVs into out_dir; returns the files written.
    Raises CsvError on an unreadable or malformed CSV."""
    if len(csv_paths) > len(RUN_COLOURS):
        raise ValueError(f"at most {len(RUN_COLOURS)} runs")
    labels = labels or [os.path.splitext(os.path.basename(p))[0] for p in csv_paths]
    if len(labels) != len(csv_paths):
        raise ValueError("give one label per CSV")
    runs = [load_run(p) for p in csv_paths]
    stem = name or os.path.splitext(os.path.basename(csv_paths[0]))[0]
    return save_figures(runs, labels, out_dir, stem)


def save_figures(runs, labels, out_dir, stem):
    """Writes out_dir/STEM_{controls,states}.{png,svg} of runs (columns keyed by CSV header,
    as load_run gives them or Result's columns); returns the files written."""
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for kind, fig in make_figures(runs, labels).items():
        for ext in ("png", "svg"):
            path = os.path.join(out_dir, f"{stem}_{kind}.{ext}")
            # No date in the SVG, so regenerated figures only differ when the run does.
            fig.savefig(path, dpi=110, metadata={"Date": None} if ext == "svg" else None)
            written.append(path)
        plt.close(fig)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="+", help="one or two run CSVs written by tss_inverse")
    parser.add_argument("-o", "--output-dir", default=".", help="directory for the figures")
    parser.add_argument("--label", action="append", help="legend label per run (default: stem)")
    parser.add_argument("--name", help="file stem of the figures (default: the first CSV's stem)")
    args = parser.parse_args(argv)
    if len(args.csv) > len(RUN_COLOURS):
        parser.error(f"at most {len(RUN_COLOURS)} runs")
    labels = args.label or [os.path.splitext(os.path.basename(p))[0] for p in args.csv]
    if len(labels) != len(args.csv):
        parser.error("give one --label per CSV")
    try:
        written = plot_runs(args.csv, args.output_dir, labels, args.name)
    except CsvError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    for path in written:
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
