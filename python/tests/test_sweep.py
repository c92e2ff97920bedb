"""tss_inverse.sweep: threads and a Dask LocalCluster give the same table; rows are the
single solves' outcomes; saturating cases are rows, bad overrides stop it before it starts."""

import math
import subprocess
import sys

import pandas as pd
import pytest

import tss_inverse
from conftest import HOP, ROOT
from tss_inverse.sweep import case_row

# The Python Bo-105's module, importable here and in the Dask workers this process starts
# (they take its sys.path), which unpickle the model.
sys.path.insert(0, str(ROOT / "examples" / "python_model"))

# 8 heights x 6 hop durations = 48 cases, from easy hops to ones beyond the controls' limits
# (every one a trajectory the 30 m/s speed can contain).
GRID = {"trajectory.height": [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0],
        "trajectory.hop_duration": [10.0, 11.0, 12.0, 14.0, 16.0, 18.0]}
MEASURED = ["cpu_seconds"]


@pytest.fixture(scope="module")
def threaded():
    return tss_inverse.sweep(HOP, grid=GRID, threads=2, progress=False)


def test_table_has_a_row_per_case_in_grid_order(threaded):
    assert len(threaded) == 48
    assert list(threaded.columns[:2]) == ["trajectory.height", "trajectory.hop_duration"]
    assert threaded["trajectory.height"].tolist()[:7] == [5.0] * 6 + [10.0]
    assert threaded["trajectory.hop_duration"].tolist()[:7] == GRID["trajectory.hop_duration"] + [10.0]
    # The grid crosses the envelope: both feasible and saturating hops, none an exception.
    statuses = set(threaded["status"])
    assert "ok" in statuses and "saturated" in statuses
    saturated = threaded[threaded["status"] == "saturated"]
    assert saturated["saturated_control"].notna().all()
    assert (saturated["saturation_time_s"] > 0).all()


def test_rows_are_the_single_solves(threaded):
    for index in (0, 20, 47):
        row = threaded.iloc[index]
        result = tss_inverse.solve(HOP, {k: row[k] for k in GRID})
        assert row["status"] == result.status
        assert row["max_error_m"] == result.report["max_position_error_m"]
        assert row["rhs_evaluations"] == result.report["rhs_evaluations"]
        assert row["smallest_control_margin"] == pytest.approx(result.smallest_control_margin)
        assert row["peak_q_deg_s"] == result.report["peak_rates_deg_s"][1]


def test_dask_local_cluster_with_two_processes_gives_the_threads_table(threaded):
    distributed = pytest.importorskip("dask.distributed")
    import dask

    # Dask's own connection timeouts (30 s by default) are clocks too: on a slow or loaded
    # machine two worker processes importing numpy, pandas and the module can take longer, so
    # they are set far beyond any machine's start-up; the assertions are about the table only.
    generous = {"distributed.comm.timeouts.connect": "600s", "distributed.comm.timeouts.tcp": "600s"}
    with dask.config.set(generous), \
            distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                     dashboard_address=None) as cluster, \
            distributed.Client(cluster, timeout="600s") as client:
        on_dask = tss_inverse.sweep(HOP, grid=GRID, client=client, chunk_size=5, progress=False)
        workers = client.run(lambda: __import__("os").getpid())
        # 100 consecutive small sweeps of one Python model on the same client: each sweep's
        # data under keys of its own, none lost to the one before (2 of about 75 failed with
        # "lost dependencies" when sweeps shared content-hash keys).
        from linear_bo105 import LinearBo105
        model = LinearBo105(30.87, ROOT / "data" / "models" / "bo105.yaml")
        short = {"trajectory.hop_duration": 3.0, "trajectory.duration": 4.5}
        for _ in range(100):
            small = tss_inverse.sweep(HOP, grid={"trajectory.height": [0.2, 0.4]}, overrides=short,
                                      client=client, chunk_size=1, progress=False, model=model)
            assert small["status"].tolist() == ["ok", "ok"]
    assert len(set(workers.values())) == 2
    pd.testing.assert_frame_equal(on_dask.drop(columns=MEASURED), threaded.drop(columns=MEASURED))


def test_explicit_cases_and_common_overrides():
    table = tss_inverse.sweep(HOP, cases=[{"trajectory.height": 10}, {"solver.method": "lo"}],
                              overrides={"trajectory.hop_duration": 10.0}, progress=False)
    assert len(table) == 2
    assert table["trajectory.hop_duration"].tolist() == [10.0, 10.0]
    assert math.isnan(table["trajectory.height"].iloc[1]) or table["trajectory.height"].iloc[1] is None


@pytest.mark.parametrize("grid, words", [
    ({"trajectory.heigth": [1, 2]}, ["sweep case 0", "trajectory.heigth", "unknown key"]),
    ({"trajectory.height": [10, "x"]}, ["sweep case 1", "trajectory.height", "expected a number"]),
    ({"trajectory.hop_duration": [15, -1]}, ["sweep case 1", "trajectory.hop_duration"]),
])
def test_bad_overrides_raise_before_anything_is_solved(grid, words):
    with pytest.raises(ValueError) as raised:
        tss_inverse.sweep(HOP, grid=grid, progress=False)
    for word in words:
        assert word in str(raised.value)


def test_command_line_sweep_writes_csv_and_parquet(tmp_path):
    sweep_file = tmp_path / "sweep.yaml"
    sweep_file.write_text(
        f"maneuver: {HOP}\n"
        "overrides: {solver.method: tss}\n"
        "grid:\n"
        "  trajectory.height: {start: 10, stop: 70, num: 4}\n"
        "  model.builtin: [bo105, puma]\n")
    for name in ("table.csv", "table.parquet"):
        out = tmp_path / name
        done = subprocess.run([sys.executable, "-m", "tss_inverse", "sweep", str(sweep_file),
                               "-o", str(out)], capture_output=True, text=True, check=False)
        assert done.returncode == 0, done.stderr
        table = pd.read_csv(out) if name.endswith(".csv") else pd.read_parquet(out)
        assert len(table) == 8
        assert table["trajectory.height"].tolist()[::2] == [10.0, 30.0, 50.0, 70.0]
        assert "8 cases" in done.stdout
    sweep_file.write_text(f"maneuver: {HOP}\ngrid: {{trajectory.heigth: [1]}}\n")
    done = subprocess.run([sys.executable, "-m", "tss_inverse", "sweep", str(sweep_file)],
                          capture_output=True, text=True, check=False, cwd=tmp_path)
    assert done.returncode == 2 and "trajectory.heigth" in done.stderr


@pytest.mark.parametrize("text, words", [
    ("grid:\n  trajectory.height: [10]\n  trajectory.height: [20]\n",
     ":4: trajectory.height: given twice (first at line 3)"),
    ("grid: {trajectory.height: [10]}\n---\ngrid: {trajectory.height: [20]}\n",
     "expected a single document"),
])
def test_a_sweep_file_gives_each_key_once_in_one_document(tmp_path, text, words):
    sweep_file = tmp_path / "sweep.yaml"
    sweep_file.write_text(f"maneuver: {HOP}\n" + text)
    done = subprocess.run([sys.executable, "-m", "tss_inverse", "sweep", str(sweep_file),
                           "-o", str(tmp_path / "t.csv")], capture_output=True, text=True,
                          check=False)
    assert done.returncode == 2, done.stderr
    assert words in done.stderr, done.stderr
    assert not (tmp_path / "t.csv").exists()


def test_cases_the_format_refuses_can_be_rows():
    grid = {"trajectory.height": [10.0, 60.0], "trajectory.hop_duration": [4.0, 18.0]}
    with pytest.raises(ValueError, match="sweep case 2 .*trajectory.speed"):
        tss_inverse.sweep(HOP, grid=grid, progress=False)
    table = tss_inverse.sweep(HOP, grid=grid, invalid="row", progress=False)
    assert table["status"].tolist() == ["saturated", "ok", "invalid_input", "saturated"]
    assert "desired speed is smaller" in table["message"].iloc[2]
    assert math.isnan(table["max_error_m"].iloc[2])


def test_hold_rows_carry_the_recovery_time():
    """recovery_time_s is the report's (hold mode), NaN where the report has none."""
    held_hop = ROOT / "examples" / "saturation" / "hurdle_hop_60m_10s.yaml"
    table = tss_inverse.sweep(held_hop, grid={"trajectory.height": [50.0, 60.0]}, threads=1,
                              progress=False)
    for _, row in table.iterrows():
        report = tss_inverse.solve(held_hop, {"trajectory.height": row["trajectory.height"]}).report
        assert report["recovery_time_s"] is not None
        assert row["recovery_time_s"] == report["recovery_time_s"]
        assert row["recovery_time_s"] < 10.0  # back on the path (docs, actuator limits)
    stop = tss_inverse.sweep(HOP, grid={"trajectory.height": [10.0]}, threads=1, progress=False)
    assert math.isnan(stop["recovery_time_s"].iloc[0])


def test_the_limit_kind_comes_from_the_result_field_not_the_message():
    # The hurdle-hop flown by the integration method rate-saturates delta_A at 14.44 s.
    result = tss_inverse.solve(ROOT / "data" / "maneuvers" / "hurdle_hop.yaml", {"solver.method": "integration"})
    assert result.report["saturated_limit"] == "rate"
    class Reworded:  # the result, with a message that says nothing of the limit
        message = "(reworded)"

        def __getattr__(self, name):
            return getattr(result, name)

    reworded = Reworded()
    row = case_row(reworded)
    assert row["saturated_control"] == "delta_A" and row["saturation_limit"] == "rate"


class Interrupting:
    """The Python Bo-105 that, on its `AT`-th derivative call counted over every copy, sends the
    main thread a SIGINT (what Ctrl-C does to a script waiting on a Dask sweep), or raises
    `RAISES` inside the model (on the worker). Class attributes: a copy shipped to an in-process
    worker counts in the same place."""

    AT = 0
    RAISES = None
    calls = 0

    def __init__(self):
        from linear_bo105 import LinearBo105
        self.inner = LinearBo105(30.87, ROOT / "data" / "models" / "bo105.yaml")
        self.state_size, self.control_limits = 12, self.inner.control_limits
        self.initial_trim_guess = self.inner.initial_trim_guess

    def derivative(self, x, u):
        Interrupting.calls += 1
        if Interrupting.calls == Interrupting.AT:
            if Interrupting.RAISES is None:
                import signal
                import threading
                signal.pthread_kill(threading.main_thread().ident, signal.SIGINT)
            else:
                raise Interrupting.RAISES("stop here")
        return self.inner.derivative(x, u)


SHORT_HOP = {"trajectory.hop_duration": 3.0, "trajectory.duration": 4.5}


@pytest.mark.parametrize("raises", [None, KeyboardInterrupt, SystemExit])
def test_a_stop_cancels_the_rest_of_a_dask_sweep(raises):
    # Ctrl-C while the client waits (a SIGINT to the main thread), or a stop raised by the model
    # on a worker: the sweep raises it, the chunks not started are cancelled and the running one
    # stops at its next case (20 cases in chunks of 5 on one worker thread).
    distributed = pytest.importorskip("dask.distributed")
    grid = {"trajectory.height": [0.1 + 0.01 * i for i in range(20)]}
    Interrupting.AT, Interrupting.RAISES, Interrupting.calls = 0, None, 0
    tss_inverse.solve(HOP, {**SHORT_HOP, "trajectory.height": 0.2}, model=Interrupting())
    per_case = Interrupting.calls  # about the same for every case of the grid
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        # The first case runs here, then the Dask part: stopped in its second case.
        Interrupting.AT, Interrupting.RAISES = int(2.5 * per_case), raises
        Interrupting.calls = 0
        with pytest.raises(raises or KeyboardInterrupt):
            tss_inverse.sweep(HOP, grid=grid, overrides=SHORT_HOP, client=client, chunk_size=5,
                              progress=False, model=Interrupting())
        for _ in range(10000):  # until the worker is idle (bounded, not timed)
            if not any(client.processing().values()):
                break
            __import__("time").sleep(0.01)
        assert not any(client.processing().values())
        # The case running at the stop finished, perhaps one more that started before the stop
        # reached the worker: far from the grid's 20.
        assert Interrupting.calls < Interrupting.AT + 2.5 * per_case
        # The client works on: the next sweep is whole.
        Interrupting.AT = 0
        again = tss_inverse.sweep(HOP, grid={"trajectory.height": [0.2, 0.4]},
                                  overrides=SHORT_HOP, client=client, progress=False,
                                  model=Interrupting())
        assert again["status"].tolist() == ["ok", "ok"]
