"""tss_inverse.solve against the command: the same CSV byte for byte, the same report, the
same errors; arrays against the CSV and the definitions they claim."""

import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest
import yaml

import tss_inverse
import tss_inverse._paths
from conftest import HOP, MANEUVERS, ROOT, SATURATION

# Report fields that are measurements of the run, not results.
TIMING_FIELDS = {"cpu_seconds", "cpu_seconds_slow", "cpu_seconds_fast", "cpu_seconds_verification"}


def run_command(command, maneuver, tmp_path, *arguments):
    csv, report = tmp_path / "command.csv", tmp_path / "command.json"
    done = subprocess.run([command, str(maneuver), "-q", "-o", str(csv), "--report", str(report),
                           *arguments], capture_output=True, text=True, check=False)
    return done, csv, report


def test_every_shipped_maneuver_gives_the_commands_csv_byte_for_byte(command, tmp_path):
    assert len(MANEUVERS) >= 11
    for maneuver in MANEUVERS:
        done, csv, report = run_command(command, maneuver, tmp_path)
        assert done.returncode == 0, done.stderr
        result = tss_inverse.solve(maneuver)
        assert result.ok, (maneuver, result.message)
        result.to_csv(tmp_path / "python.csv")
        assert (tmp_path / "python.csv").read_bytes() == csv.read_bytes(), maneuver.name
        expected = json.loads(report.read_text())
        got = result.report
        for key in TIMING_FIELDS:
            expected.pop(key), got.pop(key)
        assert got == expected, maneuver.name


@pytest.mark.parametrize("method", ["lo", "integration"])
def test_method_override_is_the_commands_method_option(command, tmp_path, method):
    done, csv, _ = run_command(command, SATURATION / "hurdle_hop_60m_10s.yaml", tmp_path,
                               "--method", method)
    # Hold mode: flown to the end; not back on the 60 m path by then, which the run says (exit 3).
    assert done.returncode in (0, 3), done.stderr
    assert csv.read_text().splitlines()[-1].startswith("25.000000"), "flown to the end"
    result = tss_inverse.solve(SATURATION / "hurdle_hop_60m_10s.yaml", {"solver.method": method})
    result.to_csv(tmp_path / "python.csv")
    assert (tmp_path / "python.csv").read_bytes() == csv.read_bytes()


def test_overrides_are_the_file_edited(command, tmp_path):
    document = yaml.safe_load(HOP.read_text())
    document["trajectory"]["height"] = 25.0
    document["trajectory"]["hop_duration"] = 14.0
    document["solver"]["method"] = "lo"
    edited = tmp_path / "edited.yaml"
    edited.write_text(yaml.safe_dump(document))
    done, csv, _ = run_command(command, edited, tmp_path)
    assert done.returncode == 0, done.stderr
    result = tss_inverse.solve(HOP, {"trajectory.height": 25, "trajectory.hop_duration": 14.0},
                               solver__method="lo")
    result.to_csv(tmp_path / "python.csv")
    assert (tmp_path / "python.csv").read_bytes() == csv.read_bytes()
    # Dotted keys unpacked as keywords are the same overrides.
    unpacked = tss_inverse.solve(HOP, **{"trajectory.height": 25, "trajectory.hop_duration": 14.0,
                                         "solver.method": "lo"})
    unpacked.to_csv(tmp_path / "unpacked.csv")
    assert (tmp_path / "unpacked.csv").read_bytes() == csv.read_bytes()
    # A dict of the same shape is the same maneuver.
    from_dict = tss_inverse.solve(document)
    from_dict.to_csv(tmp_path / "dict.csv")
    assert (tmp_path / "dict.csv").read_bytes() == csv.read_bytes()


def test_arrays_hold_the_csv_values_and_their_definitions(tmp_path):
    result = tss_inverse.solve(HOP)
    result.to_csv(tmp_path / "hop.csv")
    csv = np.genfromtxt(tmp_path / "hop.csv", delimiter=",", names=True)
    n = len(csv)
    assert result.time.shape == (n,)
    assert result.states.shape == (n, 12)
    assert result.controls.shape == (n, 4)
    assert result.model_states.shape == (n, 0)  # the linear-aero model has none
    np.testing.assert_allclose(result.time, csv["t"], atol=1e-6)
    np.testing.assert_allclose(result.controls[:, 2], csv["delta_C"], atol=1e-8)
    # The states are the rigid body's: position from R_N.., attitude in rad from the degrees.
    np.testing.assert_allclose(result.states[:, 9:12], result.position, atol=0)
    np.testing.assert_allclose(np.degrees(result.states[:, 7]), csv["theta_deg"], atol=1e-6)
    # The position error is the distance from the desired path.
    np.testing.assert_allclose(
        result.position_error,
        np.linalg.norm(result.position - result.desired_position, axis=1), atol=1e-12)
    assert result.report["max_position_error_m"] == pytest.approx(result.position_error.max())
    # Fractions: delta_C is 0..1 of its range, so it grows with the collective.
    c, f = result.controls[:, 2], result.control_fractions[:, 2]
    slope = np.polyfit(c, f, 1)[0]
    assert slope > 0 and np.allclose(f, np.polyval(np.polyfit(c, f, 1), c), atol=1e-9)
    assert 0.0 < result.smallest_control_margin < 0.5
    margins = np.minimum((result.control_fractions + 1) / 2, 1 - (result.control_fractions + 1) / 2)
    margins[:, 2] = np.minimum(f, 1 - f)
    # The last row repeats the control before it, so the rows hold every flown control.
    assert result.smallest_control_margin == pytest.approx(margins.min(), abs=1e-9)


def test_nonlinear_model_states_come_after_the_contract():
    result = tss_inverse.solve(MANEUVERS[1])  # hurdle_hop_bo105_nonlinear
    internal = [c for c in result.columns if c.startswith("x_internal_")]
    assert result.model_states.shape == (len(result.time), len(internal))


def test_a_saturating_maneuver_is_a_result_with_its_status(tmp_path, command):
    maneuver = SATURATION / "hurdle_hop_60m_10s.yaml"
    result = tss_inverse.solve(maneuver, {"solver.saturation": "stop"})
    assert not result.ok and result.status == "saturated" and result.flown
    assert result.report["saturated_control"] == "delta_C"
    done, csv, _ = run_command(command, maneuver, tmp_path, "--saturation", "stop")
    assert done.returncode == 3
    result.to_csv(tmp_path / "python.csv")  # the partial rows, as the command writes them
    assert (tmp_path / "python.csv").read_bytes() == csv.read_bytes()


@pytest.mark.parametrize("overrides, names", [
    ({"trajectory.heigth": 30}, ["override trajectory.heigth=30", "unknown key 'heigth'"]),
    ({"trajectory.height": "high"}, ["override trajectory.height=\"high\"", "trajectory.height"]),
    ({"trajectory.duration": -5}, ["override trajectory.duration=-5", "must be positive"]),
    ({"solver.method": "fast"}, ["override solver.method=\"fast\"", "solver.method"]),
    ({"trajectory.kind.x": 1}, ["override trajectory.kind.x=1", "trajectory.kind is not a mapping"]),
    ({"solver..method": "lo"}, ["override solver..method", "a key part is empty"]),
])
def test_bad_overrides_raise_value_error_naming_the_key(overrides, names):
    with pytest.raises(ValueError) as raised:
        tss_inverse.solve(HOP, overrides)
    message = str(raised.value)
    assert message.startswith(f"error: {HOP}:0: ")
    for name in names:
        assert name in message


def test_bad_file_raises_the_commands_message(command, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(HOP.read_text().replace("duration: 30", "duration: -30"))
    done, _, _ = run_command(command, bad, tmp_path)
    assert done.returncode == 2
    with pytest.raises(ValueError) as raised:
        tss_inverse.solve(bad)
    assert str(raised.value) == done.stderr.strip()
    # The file's own error is found at its line even when overrides are given too.
    with pytest.raises(ValueError) as raised:
        tss_inverse.solve(bad, {"trajectory.height": 30})
    assert str(raised.value) == done.stderr.strip()
    with pytest.raises(ValueError, match="cannot read maneuver file"):
        tss_inverse.solve(tmp_path / "absent.yaml")


def test_solve_many_on_threads_gives_the_sequential_results():
    cases = [(HOP, {"trajectory.height": h, "solver.method": m})
             for h in (10, 20, 30) for m in ("tss", "lo")]
    sequential = tss_inverse.solve_many(cases, threads=1)
    parallel = tss_inverse.solve_many(cases, threads=2)
    for a, b in zip(sequential, parallel):
        assert a._run.csv_text() == b._run.csv_text()
    assert sequential[0].report["max_position_error_m"] != sequential[2].report["max_position_error_m"]


def test_trim_and_analyze_start_no_process(monkeypatch):
    def no_process(*args, **kwargs):
        raise AssertionError("trim/analyze started a process")
    for name in ("Popen", "run", "call", "check_output"):
        monkeypatch.setattr(subprocess, name, no_process)
    monkeypatch.setattr(os, "fork", no_process)
    monkeypatch.setattr(os, "posix_spawn", no_process)
    assert tss_inverse.trim("bo105_nonlinear", speed_mps=20.0)["rotor"]["total_power_kW"] > 0
    assert tss_inverse.analyze(HOP)["outputs"] == "R_N, R_E, R_D, beta"


def test_trim_and_analyze_are_what_the_command_prints():
    # The package's reports and the command's --json come from one C++ function: the same
    # numbers, compared here with the command run as a user would.
    for arguments, report in (
            (["trim", "--model", "lynx", "--speed", "40", "--json"],
             tss_inverse.trim("lynx", speed_mps=40.0)),
            (["analyze", str(HOP), "--json"], tss_inverse.analyze(HOP))):
        printed = subprocess.run([str(tss_inverse._paths.COMMAND), *arguments],
                                 capture_output=True, text=True, check=True).stdout
        assert json.loads(printed) == report


def test_trim_and_analyze_are_the_commands_subcommands():
    # The hurdle-hop starts level at 30 m/s (aerodynamics of the 60 kt table, the nearest).
    trim = tss_inverse.trim("bo105", speed_mps=30.0)
    assert trim["status"] == "converged"
    # The solver's initial trim, found inside solve(), is the command's trim.
    result = tss_inverse.solve(HOP)
    for i, name in enumerate(tss_inverse.CONTROL_NAMES):
        assert result.initial_trim_controls[i] == pytest.approx(trim["controls"][name]["rad"],
                                                                abs=1e-9)
    assert np.degrees(result.initial_trim_state[7]) == pytest.approx(
        trim["attitude_deg"]["theta"], abs=1e-7)
    # ... and the flight starts from it: the first applied controls are within 0.01 rad of it.
    assert np.abs(result.controls[0] - result.initial_trim_controls).max() < 0.01
    analysis = tss_inverse.analyze("bo105", speed_mps=30.0)
    assert len(analysis["poles"]) == len(trim["poles"])
    with pytest.raises(ValueError, match="unknown model|not found|cannot read"):
        tss_inverse.trim("no_such_helicopter")


GIL_PROBE = """
import os, sys, threading
import tss_inverse
import tss_inverse._paths
fifo, model = sys.argv[1], sys.argv[2]
maneuver = {"model": {"file": fifo}, "trajectory": {"kind": "hurdle_hop"}}
results = []
worker = threading.Thread(target=lambda: results.append(tss_inverse.solve(maneuver)))
worker.start()
# The solve opens and reads the model file, a named pipe, inside the compiled call; this thread
# writes the model into the pipe. It can only do so while the solve has released the GIL:
# held, the solve waits for the writer and the writer for the GIL, for ever.
with open(fifo, "w") as pipe:
    pipe.write(open(model).read())
worker.join()
print(results[0].status)
"""


def test_a_solve_releases_the_gil(tmp_path):
    # Decided by what can happen, not by how fast: no clock in the assertion. The timeout is
    # only a guard that turns the deadlock of a held GIL into a failure instead of a hang (the
    # probe itself waits for nothing once the GIL is released; it takes well under a second).
    import sys

    fifo = tmp_path / "model.yaml"
    os.mkfifo(fifo)
    model = ROOT / "data" / "models" / "bo105.yaml"
    try:
        done = subprocess.run([sys.executable, "-c", GIL_PROBE, str(fifo), str(model)],
                              capture_output=True, text=True, timeout=600)
    except subprocess.TimeoutExpired:
        pytest.fail("the solve kept the GIL while reading its model file (deadlock)")
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "ok"


def test_state_and_control_names_are_the_librarys(tmp_path):
    # One source of truth: the compiled module's names are the header's table...
    header = (ROOT / "include" / "tss" / "core" / "state.hpp").read_text()
    for table, names in (("kStateNames", tss_inverse.STATE_NAMES),
                         ("kControlNames", tss_inverse.CONTROL_NAMES)):
        found = re.search(table + r" = \{(.*?)\};", header, re.S)
        assert found, table
        assert names == tuple(re.findall(r'"(\w+)"', found.group(1)))
    assert tss_inverse.STATE_NAMES[:3] == ("V_N", "V_E", "V_D")
    # ... and each name means what the CSV column of that name says. The slalom banks and
    # turns (psi over 10 deg), so body-axis velocities would not pass the velocity check.
    result = tss_inverse.solve(ROOT / "data" / "maneuvers" / "slalom_sideslip.yaml")
    assert result.ok, result.message
    x, t = result.states, result.time
    assert np.ptp(result.column("psi_deg")) > 10.0
    for i, name in enumerate(tss_inverse.STATE_NAMES):
        if name.startswith("R_"):
            assert np.abs(x[:, i] - result.column(name)).max() < 1e-6, name
        elif name in ("phi", "theta", "psi"):
            assert np.abs(np.degrees(x[:, i]) - result.column(name + "_deg")).max() < 1e-5, name
        elif name in ("p", "q", "r"):
            assert np.abs(np.degrees(x[:, i]) - result.column(name + "_deg_s")).max() < 1e-5, name
        else:  # V_N, V_E, V_D: the time derivative of R_N, R_E, R_D (central differences)
            position = result.column("R_" + name[2])
            rate = (position[2:] - position[:-2]) / (t[2:] - t[:-2])
            assert np.abs(rate - x[1:-1, i]).max() < 0.02, name
    speed = np.linalg.norm(x[:, :3], axis=1)
    assert np.abs(speed - result.column("V")).max() < 1e-5
    for i, name in enumerate(tss_inverse.CONTROL_NAMES):
        assert np.abs(result.controls[:, i] - result.column(name)).max() == 0.0, name


def test_progress_reports_the_flown_time_as_the_solve_advances(capsys):
    seen = []
    result = tss_inverse.solve(HOP, progress=lambda t, total: seen.append((t, total)))
    assert result.ok
    times = [t for t, _ in seen]
    assert all(total == 30.0 for _, total in seen)
    assert times == sorted(times) and times[-1] == pytest.approx(30.0)
    assert len(seen) >= 30  # at least once per slow interval (0.5 s) or control step
    tss_inverse.solve(HOP, progress=True)
    assert "30.00/30.00 s" in capsys.readouterr().err
    with pytest.raises(ValueError, match="progress: expected True, False or a callable"):
        tss_inverse.solve(HOP, progress="yes")


def test_a_stop_in_the_progress_callback_stops_the_solve():
    def stop(t, total):
        if t > 5.0:
            raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        tss_inverse.solve(HOP, progress=stop)


def test_the_compiled_modules_type_stubs_are_the_modules(tmp_path):
    # python/tss_inverse/_core.pyi (with py.typed: the package is typed) is nanobind's stubgen
    # of the built module; regenerated and compared, so a changed binding fails here until the
    # stub is regenerated: .venv/bin/python -m nanobind.stubgen -m tss_inverse._core \
    #     -o python/tss_inverse/_core.pyi
    pytest.importorskip("nanobind.stubgen")
    fresh = tmp_path / "_core.pyi"
    subprocess.run([sys.executable, "-m", "nanobind.stubgen", "-m", "tss_inverse._core",
                    "-o", str(fresh), "-q"], check=True)
    assert fresh.read_text() == (ROOT / "python" / "tss_inverse" / "_core.pyi").read_text()
    assert (ROOT / "python" / "tss_inverse" / "py.typed").exists()
