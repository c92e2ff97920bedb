"""The HQ report of one aircraft (docs/hq.md "The HQ report"): a page in Markdown and HTML with
its figures as PNG, from the library's own numbers:

- per flight condition and configuration (the bare airframe, then each response type given):
  the small-amplitude criteria (tss_inverse.hq) with their predicted Levels and marks;
- the ADS-33-style charts: attitude bandwidth against phase delay per axis and the heave
  T against tau, with the boundary lines of the Level file (default the shipped
  data/hq/ads33e_small_amplitude.yaml, not certification data) and the aircraft's points;
- the Bode plots of the linearisation and of the simulated sweep (hq(sweep=True)), with the
  coherence;
- the ADS-33 courses flown at their files' aggressiveness: their assessment, the first limit,
  and the attitude quickness of every attitude change against its size.

    python -m tss_inverse hq-report MODEL --report-dir DIR [--speed-kt KT ...]
        [--response-type FILE ...] [--equivalent-delay S] [--boundaries FILE] [--no-sweep]
        [--no-courses]
    tss_inverse.hq_report(model, report_dir, ...)

The numbers are those of hq() and solve(); this module only lays them out.
"""

from __future__ import annotations

import html
import math
import os
from pathlib import Path
from typing import Any, Optional, Sequence

import yaml

from ._paths import DATA_DIR
from .commands import hq
from .kinds import trajectory_kinds
from .python_model import adapter_of
from .solving import solve

AXES = ("roll", "pitch", "yaw")
KNOT_MPS = 1852.0 / 3600.0
DEFAULT_BOUNDARIES = DATA_DIR / "hq" / "ads33e_small_amplitude.yaml"


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt

    return plt


def _number(value: Any, digits: int = 3) -> str:
    return "-" if value is None or (isinstance(value, float) and not math.isfinite(value)) \
        else f"{value:.{digits}f}"


def _levels_text(levels: Sequence[dict]) -> str:
    """'1 (L) / 2 (L)': the Level of each chart that judges the value, with its mark."""
    return " / ".join(f"{e.get('level') or '-'} ({e.get('mark', '?')}, "
                      f"{e.get('mte_category', '')})" for e in levels) or "-"


class _Page:
    """Markdown and HTML written side by side."""

    def __init__(self, title: str):
        self.md = [f"# {title}", ""]
        self.html = ["<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
                     f"<title>{html.escape(title)}</title>",
                     "<style>body{font-family:sans-serif;max-width:70em;margin:auto}"
                     "table{border-collapse:collapse}td,th{border:1px solid #999;"
                     "padding:2px 6px}img{max-width:100%}</style></head><body>",
                     f"<h1>{html.escape(title)}</h1>"]

    def heading(self, text: str) -> None:
        self.md += [f"## {text}", ""]
        self.html.append(f"<h2>{html.escape(text)}</h2>")

    def paragraph(self, text: str) -> None:
        self.md += [text, ""]
        self.html.append(f"<p>{html.escape(text)}</p>")

    def table(self, header: Sequence[str], rows: Sequence[Sequence[str]]) -> None:
        self.md.append("| " + " | ".join(header) + " |")
        self.md.append("|" + "---|" * len(header))
        self.md += ["| " + " | ".join(r) + " |" for r in rows]
        self.md.append("")
        cells = "".join(f"<th>{html.escape(h)}</th>" for h in header)
        body = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>"
                       for r in rows)
        self.html.append(f"<table><tr>{cells}</tr>{body}</table>")

    def figure(self, name: str, caption: str) -> None:
        self.md += [f"![{caption}]({name})", ""]
        self.html.append(f"<figure><img src=\"{html.escape(name)}\" alt=\"{html.escape(caption)}\">"
                         f"<figcaption>{html.escape(caption)}</figcaption></figure>")

    def write(self, directory: Path) -> tuple[Path, Path]:
        md, page = directory / "index.md", directory / "index.html"
        md.write_text("\n".join(self.md) + "\n", encoding="utf-8")
        page.write_text("\n".join(self.html + ["</body></html>"]) + "\n", encoding="utf-8")
        return md, page


def _chart_lines(boundaries: dict, criterion: str, axis: Optional[str]) -> list[dict]:
    return [c for c in boundaries.get("charts", []) if c.get("criterion") == criterion
            and (axis is None or axis in c.get("axes", []))]


def _draw_boundaries(ax: Any, chart: dict, x_max: float, y_max: float) -> None:
    for level, style in (("level_1", "-"), ("level_2", "--")):
        points = (chart.get("boundaries") or {}).get(level)
        if not points:
            continue
        xs = [min(float(p[0]), x_max) for p in points]
        ys = [min(float(p[1]), y_max) for p in points]
        ax.plot(xs, ys, style, color="k", lw=1,
                label=f"{level.replace('_', ' ')}/{int(level[-1]) + 1} ({chart.get('mark')})")


def _bandwidth_chart(plt: Any, path: Path, axis: str, points: list[tuple[str, dict]],
                     boundaries: dict) -> None:
    charts = _chart_lines(boundaries, "attitude_bandwidth", axis)
    fig, panels = plt.subplots(1, max(1, len(charts)), figsize=(5 * max(1, len(charts)), 4),
                               squeeze=False)
    for ax, chart in zip(panels[0], charts or [{}]):
        x_max, y_max = 8.0, 0.4
        if chart:
            _draw_boundaries(ax, chart, x_max, y_max)
        for label, b in points:
            w, tau = b.get("omega_bw_rad_s"), b.get("phase_delay_s")
            if w is None:
                continue
            ax.plot(min(w, x_max), min(tau if tau is not None else 0.0, y_max), "o",
                    label=label + ("" if tau is not None else " (tau_p undefined: at 0)"))
        ax.set_xlim(0.0, x_max)
        ax.set_ylim(0.0, y_max)
        ax.set_xlabel("bandwidth omega_BW (rad/s)")
        ax.set_ylabel("phase delay tau_p (s)")
        ax.set_title(f"{axis}: {chart.get('mte_category', 'no boundary file entry')}", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _heave_chart(plt: Any, path: Path, points: list[tuple[str, dict]], boundaries: dict) -> None:
    fig, ax = plt.subplots(figsize=(5, 4))
    x_max, y_max = 10.0, 0.5
    for chart in _chart_lines(boundaries, "heave", None):
        _draw_boundaries(ax, chart, x_max, y_max)
    for label, h in points:
        T, tau = h.get("T_hdot_eq_s"), h.get("tau_hdot_eq_s")
        if T is not None and tau is not None:
            ax.plot(min(T, x_max), min(tau, y_max), "o", label=label)
    ax.set_xlim(0.0, x_max)
    ax.set_ylim(0.0, y_max)
    ax.set_xlabel("T_hdot_eq (s)")
    ax.set_ylabel("tau_hdot_eq (s)")
    ax.set_title("heave (hover and low speed)", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _bode_chart(plt: Any, path: Path, sweep: dict, title: str) -> None:
    fig, panels = plt.subplots(3, 3, figsize=(12, 8), sharex=True)
    for column, axis in enumerate(AXES):
        s = sweep.get(axis) or {}
        w = s.get("omega_rad_s") or []
        rows = (("linear_gain_dB", "sweep_gain_dB", "gain (dB)"),
                ("linear_phase_deg", "sweep_phase_deg", "phase (deg)"))
        for row, (linear, swept, name) in enumerate(rows):
            ax = panels[row][column]
            ax.semilogx(w, s.get(linear) or [], "-", label="linearisation")
            ax.semilogx(w, s.get(swept) or [], ".", label="simulated sweep")
            ax.set_ylabel(name)
            ax.grid(True, which="both", alpha=0.3)
            if row == 0:
                ax.set_title(f"{axis} attitude", fontsize=9)
                ax.legend(fontsize=7)
        ax = panels[2][column]
        ax.semilogx(w, s.get("coherence") or [], ".")
        ax.axhline(sweep.get("coherence_needed", 0.8), color="k", lw=0.8)
        ax.set_ylim(0.0, 1.05)
        ax.set_ylabel("coherence")
        ax.set_xlabel("omega (rad/s)")
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _quickness_chart(plt: Any, path: Path, runs: list[tuple[str, dict]]) -> None:
    fig, panels = plt.subplots(1, 3, figsize=(13, 4))
    for ax, axis in zip(panels, AXES):
        series: dict[str, tuple[list[float], list[float]]] = {}  # a label's points, in order
        for label, report in runs:
            changes = (report.get("hq_metrics") or {}).get("attitude_quickness", {}).get(axis, [])
            xs, ys = series.setdefault(label.replace("ads33_", ""), ([], []))
            xs += [abs(c["change_deg"]) for c in changes]
            ys += [c["quickness_1_s"] for c in changes]
        for label, (xs, ys) in series.items():
            if xs:
                ax.plot(xs, ys, "o", ms=4, label=label)
        ax.set_xscale("log")
        ax.set_xlabel(f"{axis} attitude change (deg)")
        ax.set_ylabel("attitude quickness (1/s)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _own_delay(response_type: Any) -> bool:
    """Whether a response_type section (a dict, or a file with that section) sets its delay."""
    if response_type is None:
        return False
    if isinstance(response_type, dict):
        return "equivalent_delay_s" in response_type
    with open(response_type, encoding="utf-8") as f:
        section = (yaml.safe_load(f) or {}).get("response_type") or {}
    return "equivalent_delay_s" in section


def _model_section(model: Any) -> dict:
    """A maneuver's model section for `model`: a built-in name, a model file (by its absolute
    path), or a placeholder a Python model replaces."""
    if not isinstance(model, str):
        return {"builtin": "bo105"}  # solve(model=obj) flies obj instead
    if os.path.exists(model):
        return {"file": os.path.abspath(model)}
    return {"builtin": model}


def _name(model: Any) -> str:
    return model if isinstance(model, str) else adapter_of(model).name


def hq_report(model: Any = "bo105_nonlinear", report_dir: Any = "hq_report",
              speeds_mps: Sequence[float] = (0.0,), response_types: Sequence[Any] = (),
              equivalent_delay_s: float = 0.1, boundaries: Any = None, sweep: bool = True,
              courses: bool = True) -> Path:
    """Writes the HQ report of `model` (a built-in name, a model file or a Python model; or a
    list of them: a fleet on one page, every chart with each aircraft's points) into
    report_dir (index.md, index.html and its PNG figures) and returns the HTML page's path.

    speeds_mps: the trimmed flight conditions of the small-amplitude criteria (level flight);
    response_types: response_type sections (dicts or YAML files, as hq()'s response_type), each
    a configuration beside the bare airframe; equivalent_delay_s: of actuators and rotor, added
    to the bare airframe and to a response type without its own (an explicit input: the
    shipped rotors are quasi-steady, docs/hq.md);
    boundaries: a Level file (default the shipped one); sweep: the Bode plots of the simulated
    sweep beside the linearisation (about 2 s a condition); courses: fly the nine ADS-33 courses
    (their files' aggressiveness) for the assessment and attitude quickness tables."""
    plt = _pyplot()
    models = list(model) if isinstance(model, (list, tuple)) else [model]
    fleet = len(models) > 1
    directory = Path(report_dir)
    directory.mkdir(parents=True, exist_ok=True)
    bounds_path = Path(boundaries) if boundaries is not None else DEFAULT_BOUNDARIES
    with open(bounds_path, encoding="utf-8") as f:
        bounds = yaml.safe_load(f)
    title = "the fleet" if fleet else _name(models[0])
    page = _Page(f"Predicted handling qualities: {title}")
    page.paragraph(
        "Predicted from the model by tss-inverse (docs/hq.md). NOT CERTIFICATION DATA: the Level "
        f"boundaries are {bounds_path.name}'s ({bounds.get('standard', '?')}), each with its "
        "confidence mark (H, M, L). Response types assume ideal model following. The bare "
        f"airframe has an equivalent delay of {equivalent_delay_s:g} s of actuators and rotor "
        "added (the shipped models' rotors are quasi-steady), a response type its section's own "
        "or the same.")

    configurations: list[tuple[str, Any]] = [("bare airframe", None)]
    for i, rt in enumerate(response_types):
        label = Path(rt).name if not isinstance(rt, dict) else f"response type {i + 1}"
        configurations.append((label, rt))
    points: dict[str, list[tuple[str, dict]]] = {axis: [] for axis in AXES}
    heave_points: list[tuple[str, dict]] = []
    figures: list[tuple[str, str]] = []
    for aircraft in models:
        for speed in speeds_mps:
            for label, rt in configurations:
                # A response-type section's own delay is its configuration's.
                delay = None if _own_delay(rt) else equivalent_delay_s
                report = hq(aircraft, speed_mps=speed, response_type=rt,
                            equivalent_delay_s=delay, boundaries=boundaries,
                            sweep=sweep and rt is None)
                tag = (f"{_name(aircraft)}, " if fleet else "") + \
                    f"{label}, {speed / KNOT_MPS:.0f} kt"
                page.heading(f"Small-amplitude criteria: {tag}")
                rows = []
                for axis in AXES:
                    b = report["bandwidth"][axis]
                    rows.append([axis, b.get("response", ""), _number(b.get("omega_bw_rad_s")),
                                 _number(b.get("omega_180_rad_s")),
                                 _number(b.get("phase_delay_s")),
                                 _levels_text(report["levels"].get(axis, [])),
                                 b.get("undefined_because", "")])
                    points[axis].append((tag, b))
                page.table(["axis", "response", "omega_BW (rad/s)", "omega_180 (rad/s)",
                            "tau_p (s)", "Level (mark, MTE category)", "undefined because"], rows)
                h = report["heave"]
                heave_points.append((tag, h))
                page.table(["heave", "T_hdot_eq (s)", "tau_hdot_eq (s)", "Level (mark)"],
                           [[h.get("response", ""), _number(h.get("T_hdot_eq_s")),
                             _number(h.get("tau_hdot_eq_s")),
                             _levels_text(report["levels"].get("heave", []))]])
                if "sweep" in report:
                    stem = f"bode_{len(figures)}.png"
                    _bode_chart(plt, directory / stem, report["sweep"], tag)
                    figures.append((stem, f"Bode plots, {tag}: linearisation and simulated "
                                          "sweep"))

    page.heading("Charts")
    for axis in AXES:
        stem = f"bandwidth_{axis}.png"
        _bandwidth_chart(plt, directory / stem, axis, points[axis], bounds)
        page.figure(stem, f"{axis} attitude bandwidth against phase delay, with the boundary lines")
    _heave_chart(plt, directory / "heave.png", heave_points, bounds)
    page.figure("heave.png", "heave: T_hdot_eq against tau_hdot_eq, with the boundary lines")
    for stem, caption in figures:
        page.figure(stem, caption)

    if courses:
        page.heading("ADS-33 courses at their files' aggressiveness")
        runs: list[tuple[str, dict]] = []
        rows = []
        kinds = [k.name for k in trajectory_kinds() if k.name.startswith("ads33_")]
        for aircraft in models:
            for kind in kinds:
                result = solve({"name": kind, "trajectory": {"kind": kind},
                                "model": _model_section(aircraft)},
                               model=None if isinstance(aircraft, str) else aircraft)
                report = result.report
                runs.append((_name(aircraft) if fleet else kind, report))
                assessment = report.get("mte") or {}
                limit = assessment.get("first_limit")
                rows.append([_name(aircraft), kind, result.status,
                             str(assessment.get("overall", "-")),
                             "-" if not isinstance(limit, dict) else
                             f"{limit['control']} {limit['limit']} at {limit['time_s']:.2f} s",
                             _number(report.get("max_position_error_m"), 2)])
        page.table(["model", "course", "status", "overall", "first limit", "max error (m)"], rows)
        _quickness_chart(plt, directory / "quickness.png", runs)
        page.figure("quickness.png", "attitude quickness against attitude change over the "
                    "courses (no boundary lines: the notes give their shapes only, mark L)")
    return page.write(directory)[1]
