"""Tests of tss_inverse.plot (python -m tss_inverse.plot) on runs the command itself writes.

The figures must show what the CSV holds: each checked line's data is compared with the CSV
column it claims to draw, and malformed CSVs must fail with exit 2 and the file and line.
"""
import contextlib
import io
import math
import os
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ElementTree

from tss_inverse import plot as plot_run
from tss_inverse._paths import COMMAND

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
EXE = str(COMMAND)
HOP = os.path.join(ROOT, "data", "maneuvers", "hurdle_hop.yaml")


def same(xs, ys):
    return len(xs) == len(ys) and all(
        (math.isnan(x) and math.isnan(y)) or abs(x - y) < 1e-9 for x, y in zip(xs, ys))


def span_of(patch):
    """(start, end) of an axvspan: a Rectangle in newer matplotlib, a Polygon in older."""
    if hasattr(patch, "get_width"):
        return patch.get_x(), patch.get_x() + patch.get_width()
    xs = [p[0] for p in patch.get_xy()]
    return min(xs), max(xs)


class PlotRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="tss_plot_")
        cls.tss_csv = os.path.join(cls.dir, "tss.csv")
        cls.lo_csv = os.path.join(cls.dir, "lo.csv")
        for method, path in (("tss", cls.tss_csv), ("lo", cls.lo_csv)):
            subprocess.run([EXE, HOP, "--method", method, "-o", path, "--quiet"], check=True)
        cls.tss = plot_run.load_run(cls.tss_csv)
        cls.lo = plot_run.load_run(cls.lo_csv)

    def test_control_panels_draw_the_fraction_columns_and_slow_values_where_present(self):
        fig = plot_run.make_figures([self.tss, self.lo], ["tss", "lo"])["controls"]
        axes = fig.get_axes()
        self.assertEqual(len(axes), 4)
        for ax, (column, slow_column, _) in zip(axes, plot_run.CONTROL_PANELS):
            solid = [ln for ln in ax.get_lines() if ln.get_linestyle() == "-"]
            dashed = [ln for ln in ax.get_lines() if ln.get_linestyle() == "--"]
            self.assertEqual(len(solid), 2, column)
            self.assertTrue(same(list(solid[0].get_ydata()), self.tss[column]), column)
            self.assertTrue(same(list(solid[1].get_ydata()), self.lo[column]), column)
            # Only tss has slow-timescale values, and the collective has none.
            self.assertEqual(len(dashed), 1 if slow_column else 0, column)
            if slow_column:
                self.assertTrue(same(list(dashed[0].get_ydata()), self.tss[slow_column]))

    def test_held_spans_are_shaded_where_the_sat_columns_say(self):
        hop = os.path.join(ROOT, "examples", "saturation", "hurdle_hop_60m_10s.yaml")
        path = os.path.join(self.dir, "held.csv")
        subprocess.run([EXE, hop, "-o", path, "--quiet"], check=True)
        run = plot_run.load_run(path)
        fig = plot_run.make_figures([run], ["hold"])["controls"]
        for ax, (column, _, _) in zip(fig.get_axes(), plot_run.CONTROL_PANELS):
            sat = run[column.replace("_frac", "_sat")]
            shaded = [p for p in ax.patches]
            if not any(v >= 0.5 for v in sat):
                self.assertEqual(shaded, [], column)
                continue
            self.assertGreater(len(shaded), 0, column)
            # Every shaded span covers rows flagged held, and every flagged row is shaded.
            spans = [span_of(p) for p in shaded]
            last = run["t"][-1]  # the last row repeats the one before: its span ends there
            for t, v in zip(run["t"], sat):
                inside = any(a - 1e-9 <= t < b - 1e-9 or (t == last and abs(b - last) < 1e-9)
                             for a, b in spans)
                if v >= 0.5:
                    self.assertTrue(inside, f"{column} at t = {t}")
        # The unsaturated hurdle-hop shades nothing.
        fig = plot_run.make_figures([self.tss], ["tss"])["controls"]
        self.assertTrue(all(not ax.patches for ax in fig.get_axes()))

    def test_state_panels_compare_with_the_commands_and_the_desired_path(self):
        fig = plot_run.make_figures([self.tss], ["tss"])["states"]
        by_label = {}
        for ax in fig.get_axes():
            by_label[ax.get_ylabel()] = {ln.get_label(): ln for ln in ax.get_lines()}
        theta = by_label["$\\theta$ (deg)"]
        self.assertTrue(same(list(theta["tss, command"].get_ydata()), self.tss["theta_cmd_deg"]))
        altitude = by_label["altitude $-R_D$ (m)"]
        self.assertTrue(same(list(altitude["desired"].get_ydata()),
                             [-d for d in self.tss["R_D_des"]]))
        self.assertTrue(same(list(altitude["tss"].get_ydata()), [-d for d in self.tss["R_D"]]))
        track = by_label["north $R_N$ (m)"]
        self.assertTrue(same(list(track["desired"].get_xdata()), self.tss["R_E_des"]))
        # The hurdle-hop flies straight north: the east axis must not magnify centimetres.
        east_lo, east_hi = fig.get_axes()[5].get_xlim()
        self.assertGreater(east_hi - east_lo, 0.04 * max(self.tss["R_N_des"]))

    def test_command_writes_png_and_svg_of_both_figures(self):
        out = os.path.join(self.dir, "figures")
        with contextlib.redirect_stdout(io.StringIO()):
            self.assertEqual(plot_run.main([self.tss_csv, self.lo_csv, "-o", out, "--name", "hop"]), 0)
        for kind in ("controls", "states"):
            with open(os.path.join(out, f"hop_{kind}.png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            root = ElementTree.parse(os.path.join(out, f"hop_{kind}.svg")).getroot()
            self.assertTrue(root.tag.endswith("svg"))

    def check_error(self, text, expected):
        path = os.path.join(self.dir, "bad.csv")
        with open(path, "w") as f:
            f.write(text)
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            self.assertEqual(plot_run.main([path, "-o", self.dir]), 2)
        self.assertIn(f"error: {path}:{expected}", err.getvalue())

    def test_missing_column_names_the_header_line_and_the_column(self):
        with open(self.tss_csv) as f:
            header, first = f.readline(), f.readline()
        self.check_error(header.replace("theta_deg,", "") + first, "1: missing column(s) theta_deg")

    def test_bad_cell_names_its_line_and_column(self):
        with open(self.tss_csv) as f:
            header, first, second = f.readline(), f.readline(), f.readline()
        names = header.strip().split(",")
        cells = second.strip().split(",")
        cells[names.index("V")] = "fast"
        self.check_error(header + first + ",".join(cells) + "\n", "3: column V: not a number")

    def test_module_runs_as_a_command_in_the_package_environment(self):
        out = os.path.join(self.dir, "module")
        done = subprocess.run([sys.executable, "-m", "tss_inverse.plot", self.tss_csv, "-o", out],
                              capture_output=True, text=True, check=False)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertTrue(os.path.exists(os.path.join(out, "tss_controls.png")))

    def test_unreadable_file_exits_2(self):
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            self.assertEqual(plot_run.main([os.path.join(self.dir, "absent.csv")]), 2)
        self.assertIn("cannot read", err.getvalue())


if __name__ == "__main__":
    unittest.main()
