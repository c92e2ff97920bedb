"""tss_inverse.hq: the small-amplitude criteria (docs/hq.md) through the package, against
closed forms written here from their definitions and against the command's --json."""

import json
import math
import subprocess

import numpy as np
import pytest

import tss_inverse
import tss_inverse._paths
from conftest import ROOT


class LaggedRollAxis:
    """A 13-state model whose roll attitude to lateral cyclic is L / (s (s + a) (tau s + 1)):
    roll damping a, an actuator lag tau (the 13th state); the other axes first order, all
    trimmed at zero. Linear, so its linearisation is exact up to the differences' rounding."""

    state_size = 13
    name = "lagged roll axis"
    control_limits = {c: (-1.0, 1.0) for c in tss_inverse.CONTROL_NAMES}
    L, a, tau = 10.0, 2.0, 0.05

    def derivative(self, x, u):
        d = np.zeros(13)
        d[0] = -9.81 * x[7]               # V_N: pitch tilts the thrust
        d[1] = 9.81 * x[6]                # V_E: roll tilts it
        d[2] = -5.0 * u[2] - 0.3 * x[2]   # V_D: collective
        d[3] = -self.a * x[3] + self.L * x[12]  # p: roll damping, the actuator's output
        d[4] = -3.0 * x[4] + 8.0 * u[1]   # q
        d[5] = -0.5 * x[5] + 4.0 * u[3]   # r
        d[6], d[7], d[8] = x[3], x[4], x[5]
        d[9], d[10], d[11] = x[0], x[1], x[2]
        d[12] = (u[0] - x[12]) / self.tau  # the actuator
        return d


def closed_forms(L, a, tau):
    w180 = math.sqrt(a / tau)
    # atan(w/a) + atan(w tau) = pi/4  <=>  (tau/a) w^2 + (1/a + tau) w - 1 = 0
    A, B = tau / a, 1.0 / a + tau
    w135 = (-B + math.sqrt(B * B + 4.0 * A)) / (2.0 * A)
    phase = lambda w: -math.pi / 2 - math.atan(w / a) - math.atan(w * tau)
    tau_p = -(phase(2 * w180) + math.pi) / (2 * w180)
    return w180, w135, tau_p


def test_a_python_model_with_a_known_roll_response_gives_its_closed_forms():
    model = LaggedRollAxis()
    report = tss_inverse.hq(model)
    roll = report["bandwidth"]["roll"]
    w180, w135, tau_p = closed_forms(model.L, model.a, model.tau)
    assert roll["omega_180_rad_s"] == pytest.approx(w180, rel=1e-4)
    assert roll["omega_bw_phase_rad_s"] == pytest.approx(w135, rel=1e-4)
    assert roll["phase_delay_s"] == pytest.approx(tau_p, rel=1e-4)
    # Heave: V_D' = -5 delta_C - 0.3 V_D, so hdot = (5 / 0.3) (1 - exp(-0.3 t)).
    assert report["heave"]["T_hdot_eq_s"] == pytest.approx(1 / 0.3, rel=1e-3)
    assert report["heave"]["tau_hdot_eq_s"] == pytest.approx(0.0, abs=1e-3)
    # An equivalent delay d adds -omega d to the phase: at the new crossing the closed form
    # holds with it (a factor of 2 in the delay would move this crossing by about 20 %).
    d = 0.05
    delayed = tss_inverse.hq(model, equivalent_delay_s=d)["bandwidth"]["roll"]
    w = delayed["omega_180_rad_s"]
    assert -math.pi / 2 - math.atan(w / model.a) - math.atan(w * model.tau) - w * d == \
        pytest.approx(-math.pi, abs=1e-6)


def test_an_acah_response_type_gives_the_command_models_bandwidth():
    report = tss_inverse.hq("bo105_nonlinear", response_type={
        "roll": {"type": "attitude", "natural_frequency_rad_s": 3.0, "damping": 0.7}})
    roll = report["bandwidth"]["roll"]
    assert roll["response"] == "attitude command (ACAH) model"
    assert roll["omega_bw_rad_s"] == pytest.approx(3.0 * (0.7 + math.sqrt(0.7**2 + 1)), rel=1e-4)
    assert roll["omega_180_rad_s"] is None and roll["phase_delay_s"] is None
    assert report["bandwidth"]["pitch"]["response"] == "bare airframe"


def test_hq_is_what_the_command_prints():
    printed = subprocess.run(
        [str(tss_inverse._paths.COMMAND), "hq", "bo105_nonlinear", "--speed", "0", "--json"],
        capture_output=True, text=True, check=True).stdout
    assert json.loads(printed) == tss_inverse.hq("bo105_nonlinear", speed_mps=0.0)


@pytest.mark.parametrize("response_type, field", [
    ({"roll": {"type": "acah"}}, "response_type.roll.type"),
    ({"pitch": {"type": "rate", "time_constant_s": -0.3}}, "response_type.pitch.time_constant_s"),
    ({"roll": {"type": "attitude", "natural_frequency_rad_s": 4, "damping": 0}},
     "response_type.roll.damping"),
    ({"heave": {"type": "rate"}}, "response_type.heave.time_constant_s"),
])
def test_bad_response_types_are_located_errors(response_type, field):
    with pytest.raises(ValueError, match=field.replace(".", r"\.")):
        tss_inverse.hq("bo105", response_type=response_type)


def test_bad_numbers_are_errors():
    with pytest.raises(ValueError, match="equivalent_delay_s"):
        tss_inverse.hq("bo105", equivalent_delay_s=-0.1)
    with pytest.raises(ValueError, match="speed_mps"):
        tss_inverse.hq("bo105", speed_mps=float("nan"))


@pytest.mark.parametrize("speed_mps", [0.0, 60 * 1852 / 3600])
def test_the_sweep_of_the_nonlinear_bo105_agrees_with_its_linearisation(speed_mps):
    # The second route (docs/hq.md): frequency responses identified from simulated sweeps of the
    # nonlinear model (one per control, multi-input conditioning) against the linearisation's,
    # within 1 dB and 5 deg between 1 and 20 rad/s where the coherence is at least 0.8.
    report = tss_inverse.hq("bo105_nonlinear", speed_mps=speed_mps, sweep=True)
    sweep = report["sweep"]
    assert sweep["largest_attitude_excursion_deg"] < 0.5  # small amplitude: the linear regime
    for axis in ("roll", "pitch", "yaw"):
        a = sweep[axis]
        w = np.array(a["omega_rad_s"])
        coherent = (np.array(a["coherence"]) >= 0.8) & (w >= 1.0) & (w <= 20.0)
        assert coherent.sum() >= 20, axis  # most of the band is trusted
        dg = np.abs(np.array(a["sweep_gain_dB"]) - np.array(a["linear_gain_dB"]))[coherent]
        dp = np.abs(np.array(a["sweep_phase_deg"]) - np.array(a["linear_phase_deg"]))[coherent]
        assert dg.max() <= 1.0 and dp.max() <= 5.0, (axis, dg.max(), dp.max())
        assert a["largest_gain_difference_dB"] == pytest.approx(dg.max(), abs=1e-9)


def test_levels_come_with_their_marks_and_a_users_file_is_read(tmp_path):
    report = tss_inverse.hq("bo105_nonlinear", equivalent_delay_s=0.1)
    levels = report["levels"]
    assert levels["boundaries"].startswith("data/hq/ads33e_small_amplitude.yaml")
    assert [e["level"] for e in levels["roll"]] == [1, 1] and levels["roll"][0]["mark"] == "L"
    # A user's chart whose Level 1 needs 5 rad/s: the same roll bandwidth (4.58) is Level 2.
    f = tmp_path / "strict.yaml"
    f.write_text("charts:\n"
                 "  - {criterion: attitude_bandwidth, axes: [roll], mte_category: all_other_mtes,\n"
                 "     better: right_below, mark: L, source: a test,\n"
                 "     boundaries: {level_1: [[5.0, 0.0], [.inf, 0.2]], level_2: [[1.0, 0.0], [1.0, .inf]]}}\n")
    strict = tss_inverse.hq("bo105_nonlinear", equivalent_delay_s=0.1, boundaries=f)["levels"]
    assert [e["level"] for e in strict["roll"]] == [2] and strict["pitch"] == []
    f.write_text("charts:\n  - {criterion: heave, mte_category: all, better: left_below, mark: M,\n"
                 "     source: s, boundaries: {level_1: [[0, 0.2]], level_2: null}}\n")
    with pytest.raises(ValueError, match=r"strict\.yaml:3: .*level_1: expected a list of at least two"):
        tss_inverse.hq("bo105", boundaries=f)


def test_the_pilot_stick_is_the_command_models_inverse_of_the_flown_attitude():
    # Recomputed from the CSV by the definition (ACAH: stick = (phi'' + 2 zeta w phi' +
    # w^2 (phi - phi_0)) / (K w^2)) with NumPy's finite differences, independently of the
    # library's spline; a stick wrong by a factor of 2 is far outside the tolerance.
    w, zeta, gain = 3.0, 0.75, 0.4
    side_step = ROOT / "data" / "maneuvers" / "side_step.yaml"
    r = tss_inverse.solve(side_step, {"response_type.roll": {
        "type": "attitude", "natural_frequency_rad_s": w, "damping": zeta,
        "attitude_per_stick_rad": gain}})
    assert r.ok, r.message
    table = r.to_dataframe()
    t, phi = table["t"].to_numpy(), np.radians(table["phi_deg"].to_numpy())
    d1 = np.gradient(phi, t, edge_order=2)
    d2 = np.gradient(d1, t, edge_order=2)
    expected = (d2 + 2 * zeta * w * d1 + w * w * (phi - phi[0])) / (gain * w * w)
    stick = table["stick_lateral"].to_numpy()
    inner = slice(10, -10)
    assert np.max(np.abs(stick)) > 0.05
    assert np.max(np.abs(stick[inner] - expected[inner])) < 0.02 * np.max(np.abs(stick))
    report = r.report["pilot_stick"]["axes"]["stick_lateral"]
    assert report["command_model"] == "attitude (ACAH)"
    assert report["peak_deflection"] == pytest.approx(np.max(np.abs(stick)), abs=1e-6)
    # Without the section: no stick columns, the same flight.
    plain = tss_inverse.solve(side_step)
    assert "stick_lateral" not in plain.to_dataframe().columns
    assert np.array_equal(plain.to_dataframe()["delta_A"], table["delta_A"])


class _PageCheck(__import__("html.parser").parser.HTMLParser):
    """Collects the page's images and checks that every element it opens is closed in order."""

    VOID = {"meta", "img", "br", "hr", "link", "input"}

    def __init__(self):
        super().__init__()
        self.open, self.images, self.problems = [], [], []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.images.append(dict(attrs).get("src"))
        if tag not in self.VOID:
            self.open.append(tag)

    def handle_endtag(self, tag):
        if not self.open or self.open[-1] != tag:
            self.problems.append(f"</{tag}> closes {self.open[-1:] or 'nothing'}")
        else:
            self.open.pop()


def _check_page(directory):
    page = directory / "index.html"
    checker = _PageCheck()
    checker.feed(page.read_text(encoding="utf-8"))
    assert checker.problems == [] and checker.open == [], (checker.problems, checker.open)
    assert len(checker.images) >= 5
    for name in checker.images:
        figure = directory / name
        assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name  # a PNG, not a stub
    markdown = (directory / "index.md").read_text(encoding="utf-8")
    for name in checker.images:
        assert f"]({name})" in markdown
    return page.read_text(encoding="utf-8")


def test_the_hq_report_page_is_valid_html_with_its_figures(tmp_path):
    # The page's numbers are hq()'s: the roll bandwidth of the bare airframe at hover, and the
    # response type's command model beside it.
    response_type = ROOT / "examples" / "hq" / "acah_response_types.yaml"
    page = tss_inverse.hq_report("bo105_nonlinear", tmp_path / "report",
                                 response_types=[response_type], courses=False)
    text = _check_page(tmp_path / "report")
    roll = tss_inverse.hq("bo105_nonlinear", equivalent_delay_s=0.1)["bandwidth"]["roll"]
    assert f"{roll['omega_bw_rad_s']:.3f}" in text
    assert "attitude command (ACAH) model" in text and "NOT CERTIFICATION DATA" in text
    assert page == tmp_path / "report" / "index.html"


def test_the_command_writes_the_hq_report_through_the_package(tmp_path):
    import os
    import sys
    done = subprocess.run([str(tss_inverse._paths.COMMAND), "hq", "bo105", "--report-dir",
                           str(tmp_path / "page")], capture_output=True, text=True,
                          env={**os.environ, "TSS_PYTHON": sys.executable}, check=False)
    assert done.returncode == 0, done.stderr
    text = _check_page(tmp_path / "page")
    assert "ADS-33 courses" in text and "ads33_pirouette" in text
    # Without an interpreter that has the package, the command says how to get it (exit 2).
    missing = subprocess.run([str(tss_inverse._paths.COMMAND), "hq", "bo105", "--report-dir",
                              str(tmp_path / "none")], capture_output=True, text=True,
                             env={**os.environ, "TSS_PYTHON": "/nonexistent/python"},
                             check=False)
    assert missing.returncode == 2 and "TSS_PYTHON" in missing.stderr
