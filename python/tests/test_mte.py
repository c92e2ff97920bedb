"""ADS-33 courses from Python: the assessment and HQ metrics of a flown run against an
independent computation from its CSV, the agility boundary, and the fleet study on threads and
on a Dask LocalCluster giving the same table."""

import numpy as np
import pandas as pd
import pytest

import tss_inverse
from conftest import ROOT

MTE = ROOT / "examples" / "mte"
TURN = MTE / "ads33_hovering_turn.yaml"


@pytest.fixture(scope="module")
def turn():
    return tss_inverse.solve(TURN)


def test_assessment_of_a_flown_course(turn):
    assert turn.ok
    a = turn.mte
    assert a["mte"] == "hovering_turn" and a["has_standard"] and a["feasible"]
    items = {i["item"]: i for i in a["items"]}
    assert set(items) == {"horizontal_position", "altitude", "final_heading",
                          "time_to_stable_hover"}
    assert items["horizontal_position"]["basis"] == "tracked"
    assert items["horizontal_position"]["rating"] == "desired"
    assert items["time_to_stable_hover"]["basis"] == "flown"
    # The heading is within 3 deg of the final one before the 10 s turn ends.
    assert 0 < items["time_to_stable_hover"]["value"] <= 10.0
    # Not an MTE: no assessment, but the HQ metrics of any run.
    hop = tss_inverse.solve(ROOT / "data" / "maneuvers" / "hurdle_hop.yaml")
    assert hop.mte is None and "control_margins" in hop.hq_metrics


def test_margins_and_quickness_against_the_csv(turn, tmp_path):
    turn.to_csv(tmp_path / "turn.csv")
    csv = pd.read_csv(tmp_path / "turn.csv")
    hq = turn.hq_metrics
    for name in tss_inverse.CONTROL_NAMES:
        frac = csv[f"{name}_frac"].to_numpy()  # -1..1 (delta_C: 0..1) of the range
        unit = frac if name == "delta_C" else 0.5 * (frac + 1.0)
        smallest = np.minimum(unit, 1.0 - unit).min()
        # The CSV's fractions have 6 decimals.
        assert hq["control_margins"][name]["smallest_fraction"] == pytest.approx(smallest, abs=2e-6)
    # The turn's yaw change: 180 deg, its peak yaw rate the CSV's largest |r| over it.
    yaw = max(hq["attitude_quickness"]["yaw"], key=lambda c: abs(c["change_deg"]))
    during = csv[(csv.t >= yaw["start_s"]) & (csv.t <= yaw["end_s"])]
    assert abs(yaw["change_deg"]) == pytest.approx(
        abs(during.psi_deg.iloc[-1] - during.psi_deg.iloc[0]), abs=1e-5)
    assert abs(yaw["change_deg"]) == pytest.approx(180.0, abs=0.5)
    assert yaw["peak_rate_deg_s"] == pytest.approx(during.r_deg_s.abs().max(), abs=1e-5)
    assert yaw["quickness_1_s"] == pytest.approx(
        yaw["peak_rate_deg_s"] / abs(yaw["change_deg"]), rel=1e-12)


def test_control_rates_are_changes_per_control_step(turn, tmp_path):
    """The HQ control rates from the definition, on the CSV: the cyclic and pedals change once
    per control step, so a rate is a change between step starts over the step (a factor of 2
    too high when taken between the CSV's samples, which are half a step apart)."""
    turn.to_csv(tmp_path / "turn.csv")
    csv = pd.read_csv(tmp_path / "turn.csv")
    h = turn.report["control_step_s"]
    assert h == pytest.approx(0.0625)
    t = csv.t.to_numpy()
    at_step = np.abs(t / h - np.round(t / h)) < 1e-6
    assert 0.4 < at_step.mean() < 0.6  # the samples are half a control step apart
    hq = turn.hq_metrics
    checked = 0
    for name in ("delta_A", "delta_B", "delta_P"):
        unit = 0.5 * (csv[f"{name}_frac"].to_numpy()[at_step] + 1.0)
        ts = t[at_step]
        rate = np.diff(unit) / h
        rms = np.sqrt(np.sum(rate ** 2 * h) / (ts[-1] - ts[0]))
        assert hq["rms_control_rate_fraction_per_s"][name] == pytest.approx(rms, rel=2e-3, abs=1e-5)
        for c in hq["control_quickness"][name]:
            inside = (ts[:-1] >= c["start_s"] - 1e-9) & (ts[:-1] < c["end_s"] - 1e-9)
            assert c["peak_rate_fraction_per_s"] == pytest.approx(
                np.abs(rate[inside]).max(), abs=5e-5)
            checked += 1
    assert checked > 0


def test_min_time_brackets_the_boundary():
    b = tss_inverse.min_time(TURN, tolerance=0.05)
    assert b["status"] == "found"
    feasible, infeasible = b["feasible"], b["infeasible"]
    assert feasible["feasible"] and not infeasible["feasible"]
    assert infeasible["completion_time_s"] < feasible["completion_time_s"] < 10.0
    assert infeasible["limit"]["control"] in tss_inverse.CONTROL_NAMES
    assert b["assessment"]["mte"] == "hovering_turn"
    with pytest.raises(ValueError, match="not a mission task element"):
        tss_inverse.min_time(ROOT / "data" / "maneuvers" / "hurdle_hop.yaml")


def test_a_python_model_has_the_same_boundary_as_the_cpp_model_it_rewrites():
    # The Python Bo-105 (examples/python_model, written from the data file) at the hover table
    # against the same file's C++ model held at that table: the same search, flight by flight.
    import sys
    sys.path.insert(0, str(ROOT / "examples" / "python_model"))
    from linear_bo105 import LinearBo105
    model_file = ROOT / "data" / "models" / "bo105.yaml"
    import yaml
    course = yaml.safe_load(TURN.read_text())
    course["model"] = {"file": str(model_file), "trim_speed": 0}
    cpp = tss_inverse.min_time(course, tolerance=0.05)
    python = tss_inverse.min_time(TURN, tolerance=0.05, model=LinearBo105(0.0, model_file))
    assert python["status"] == cpp["status"] == "found"
    assert len(python["flights"]) == len(cpp["flights"])
    for p, c in zip(python["flights"], cpp["flights"]):
        assert p["feasible"] == c["feasible"]
        assert p["completion_time_s"] == pytest.approx(c["completion_time_s"], rel=1e-9)
    assert python["infeasible"]["limit"]["control"] == cpp["infeasible"]["limit"]["control"]
    study = tss_inverse.agility_study([TURN], [LinearBo105(0.0, model_file)], threads=1,
                                      tolerance=0.05)
    assert study["model"][0] == "MBB Bo-105 (Python)"
    assert study["boundary_time_s"][0] == pytest.approx(cpp["feasible"]["completion_time_s"],
                                                        rel=1e-9)


def test_agility_study_on_threads_and_dask_agree():
    distributed = pytest.importorskip("dask.distributed")
    import dask

    files = [TURN, MTE / "ads33_vertical.yaml"]
    threaded = tss_inverse.agility_study(files, ["bo105", "lynx"], threads=2, tolerance=0.05)
    assert list(threaded["mte"]) == ["hovering_turn"] * 2 + ["vertical"] * 2
    assert (threaded["status"] == "found").all()
    assert (threaded["infeasible_time_s"] < threaded["boundary_time_s"]).all()
    generous = {"distributed.comm.timeouts.connect": "600s", "distributed.comm.timeouts.tcp": "600s"}
    with dask.config.set(generous), \
            distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                     dashboard_address=None) as cluster, \
            distributed.Client(cluster, timeout="600s") as client:
        on_dask = tss_inverse.agility_study(files, ["bo105", "lynx"], client=client,
                                            tolerance=0.05)
    pd.testing.assert_frame_equal(on_dask.drop(columns=["search"]),
                                  threaded.drop(columns=["search"]))
