"""Models written in Python (tss_inverse.python_model): the paper's linear Bo-105 re-written in
Python from its data file (examples/python_model/linear_bo105.py, which calls nothing of the
library) flies the C++ model's CSV; trim, analyze and sweep take a Python model; whatever the
model's function does wrong is a result with status "aborted" and the message, never a crash."""

import math
import sys

import numpy as np
import pytest

import tss_inverse
from tss_inverse import CommandFailed

from conftest import HOP, ROOT

sys.path.insert(0, str(ROOT / "examples" / "python_model"))
from linear_bo105 import LinearBo105  # noqa: E402

MODEL_FILE = ROOT / "data" / "models" / "bo105.yaml"
TRIM_SPEED = 30.87  # hurdle_hop.yaml's model.trim_speed: the 60 kt table


@pytest.fixture(scope="module")
def bo105():
    return LinearBo105(TRIM_SPEED, MODEL_FILE)


@pytest.fixture(scope="module")
def flown(bo105):
    return tss_inverse.solve(HOP, model=bo105), tss_inverse.solve(HOP)


def test_the_python_bo105_flies_the_cpp_models_csv(flown):
    python_run, cpp_run = flown
    assert python_run.ok and cpp_run.ok, (python_run.message, cpp_run.message)
    a, b = python_run.to_dataframe(), cpp_run.to_dataframe()
    assert list(a.columns) == list(b.columns)
    assert len(a) == len(b) == 961  # 30 s at the 1/32 s integration step
    # Two implementations in different floating-point order, through iterative solvers that
    # stop at their tolerances: the same numbers to 1e-5 in the CSV's units (m, deg, deg/s);
    # measured: 9.3e-7 at most (q_deg_s), examples/python_model/fly_hurdle_hop.py.
    for column in b.columns:
        if column == "cpu_seconds":
            continue
        assert np.max(np.abs(a[column] - b[column])) < 1e-5, column
    assert python_run.report["model"] == "MBB Bo-105 (Python)"
    # The same work, up to an iteration here and there that roundoff adds or saves.
    assert python_run.report["rhs_evaluations"] == pytest.approx(
        cpp_run.report["rhs_evaluations"], rel=0.02)


def test_trim_and_analyze_take_a_python_model(bo105):
    python_trim = tss_inverse.trim(bo105, speed_mps=TRIM_SPEED)
    cpp_trim = tss_inverse.trim(str(MODEL_FILE), speed_mps=TRIM_SPEED)
    assert python_trim["model"] == "MBB Bo-105 (Python)"
    for angle in ("phi", "theta", "psi"):
        assert python_trim["attitude_deg"][angle] == pytest.approx(
            cpp_trim["attitude_deg"][angle], abs=1e-8)
    for control, values in cpp_trim["controls"].items():
        assert python_trim["controls"][control]["deg"] == pytest.approx(values["deg"], abs=1e-8)
    python_poles = tss_inverse.analyze(bo105, speed_mps=TRIM_SPEED)["poles"]
    cpp_poles = tss_inverse.analyze(str(MODEL_FILE), speed_mps=TRIM_SPEED)["poles"]
    assert len(python_poles) == len(cpp_poles) == 12
    for p, c in zip(python_poles, cpp_poles):
        assert p["real"] == pytest.approx(c["real"], abs=1e-5)
        assert p["imag"] == pytest.approx(c["imag"], abs=1e-5)


def test_a_sweep_flies_a_python_model(bo105):
    table = tss_inverse.sweep(HOP, grid={"trajectory.height": [20, 40]}, model=bo105, threads=2,
                              progress=False)
    assert list(table["model"]) == ["MBB Bo-105 (Python)"] * 2
    assert table["ok"].all(), list(table["message"])
    hop_40 = tss_inverse.solve(HOP, model=bo105, **{"trajectory.height": 40})
    assert table["max_error_m"][1] == hop_40.report["max_position_error_m"]


class Failing(LinearBo105):
    """The Bo-105 whose derivative goes wrong after `calls` calls, in one way."""

    def __init__(self, how, calls):
        super().__init__(TRIM_SPEED, MODEL_FILE)
        self.name = "failing"
        self.how, self.calls, self.count = how, calls, 0

    def derivative(self, x, u):
        x_dot = super().derivative(x, u)
        self.count += 1
        if self.count <= self.calls:
            return x_dot
        if self.how == "raise":
            raise ZeroDivisionError("the user's model divided by zero")
        if self.how == "shape":
            return x_dot[:11]
        if self.how == "nan":
            x_dot[4] = math.nan
            return x_dot
        return None  # "none"


FAILURES = {
    "raise": "model failing: derivative(x, u) raised ZeroDivisionError: the user's model divided by zero",
    "shape": "model failing: derivative(x, u) returned 11 values, expected the model's state_size 12",
    "nan": "model failing: derivative not finite: d/dt q = nan",
    "none": "model failing: derivative(x, u) returned NoneType, not a 1-D array of 12 floats",
}


@pytest.mark.parametrize("how", sorted(FAILURES))
@pytest.mark.parametrize("calls", [0, 3000], ids=["in_trim", "in_the_solve"])
def test_a_failing_python_model_is_an_aborted_result_with_the_message(how, calls):
    result = tss_inverse.solve(HOP, model=Failing(how, calls))
    assert result.status == "aborted"
    assert not result.ok
    assert FAILURES[how] in result.message
    with pytest.raises(CommandFailed, match="aborted") as failure:
        tss_inverse.trim(Failing(how, 0), speed_mps=TRIM_SPEED)
    assert FAILURES[how] in str(failure.value)


class FailingBeyond(LinearBo105):
    """The Bo-105 whose derivative is NaN (or raises) once it is north of 500 m, about 16.8 s
    into the 30 m/s hurdle-hop: a model whose data ends there."""

    def __init__(self, how):
        super().__init__(TRIM_SPEED, MODEL_FILE)
        self.name = "failing beyond"
        self.how = how

    def derivative(self, x, u):
        x_dot = super().derivative(x, u)
        if x[9] > 500.0:
            if self.how == "raise":
                raise ValueError("no table beyond 500 m")
            x_dot[4] = math.nan
        return x_dot


@pytest.mark.parametrize("how", ["nan", "raise"])
def test_a_failure_mid_flight_keeps_the_flight_up_to_it(how, tmp_path):
    result = tss_inverse.solve(HOP, model=FailingBeyond(how))
    assert result.status == "aborted"
    assert "inverse simulation aborted at t = " in result.message
    assert result.flown
    failure = result.report["failure_time_s"]
    assert 12.0 < failure < 17.5  # the hop passes 500 m at about 16.8 s (its path climbs)
    assert len(result.time) > 100 and result.time[-1] <= failure + 1e-9
    assert result.position[-1, 0] < 501.0
    result.to_csv(tmp_path / "partial.csv")
    assert len((tmp_path / "partial.csv").read_text().splitlines()) == len(result.time) + 1


class Stopping(LinearBo105):
    """The Bo-105 whose derivative raises `stop` (KeyboardInterrupt: a Ctrl-C inside it) after
    `calls` calls, counted over every thread."""

    def __init__(self, stop, calls):
        super().__init__(TRIM_SPEED, MODEL_FILE)
        self.stop, self.calls, self.count = stop, calls, 0

    def derivative(self, x, u):
        self.count += 1
        if self.count > self.calls:
            raise self.stop("stop here")
        return super().derivative(x, u)


@pytest.mark.parametrize("stop", [KeyboardInterrupt, SystemExit, MemoryError])
def test_a_stop_inside_a_model_leaves_solve_as_raised(stop):
    with pytest.raises(stop, match="stop here"):
        tss_inverse.solve(HOP, model=Stopping(stop, 3000))
    with pytest.raises(stop):  # in the trim too
        tss_inverse.trim(Stopping(stop, 3), speed_mps=TRIM_SPEED)
    assert tss_inverse.solve(HOP).ok  # nothing left behind that stops the next solve


def test_a_stop_inside_one_case_stops_every_thread_of_solve_many():
    import threading
    import time
    model = Stopping(KeyboardInterrupt, 8000)  # in the first cases' solves (about 20000 each)
    threads_before = threading.active_count()
    with pytest.raises(KeyboardInterrupt):
        tss_inverse.solve_many([HOP] * 6, threads=2, model=model)
    calls = model.count
    time.sleep(0.3)
    assert model.count == calls  # no solve still calling the model
    assert threading.active_count() == threads_before
    assert tss_inverse.solve_many([HOP] * 2, threads=2)[1].ok  # and the next ones run


class Lagged(LinearBo105):
    """13 states: the Bo-105 and a first-order lag of the collective that feeds nothing back."""

    state_size = 13
    TAU_S = 0.5

    def initial_trim_guess(self, speed_mps):
        return {**super().initial_trim_guess(speed_mps), "internal": [self.u_e[2]]}

    def derivative(self, x, u):
        return np.append(super().derivative(x[:12], u), (u[2] - x[12]) / self.TAU_S)


def test_trim_reports_a_python_models_own_states():
    # The lag's equilibrium is the collective it follows.
    trim = tss_inverse.trim(Lagged(TRIM_SPEED, MODEL_FILE), speed_mps=TRIM_SPEED)
    assert len(trim["internal_states"]) == 1
    assert trim["internal_states"][0] == pytest.approx(trim["controls"]["delta_C"]["value"],
                                                       abs=1e-9)
    assert tss_inverse.trim(LinearBo105(TRIM_SPEED, MODEL_FILE), speed_mps=TRIM_SPEED)[
        "internal_states"] == []


def test_a_python_models_own_states_follow_the_rigid_body(bo105, flown):
    lagged = tss_inverse.solve(HOP, model=Lagged(TRIM_SPEED, MODEL_FILE))
    assert lagged.ok, lagged.message
    np.testing.assert_allclose(lagged.states, flown[0].states, atol=1e-6)
    lag = lagged.model_states[:, 0]
    collective = lagged.controls[:, 2]  # rad
    # The lag starts at the trim collective and follows its own equation: over each step h,
    # exactly lag' = c + (lag - c) exp(-h / tau) for a collective c held at its mean.
    assert lag[0] == pytest.approx(collective[0], abs=1e-9)
    h = np.diff(lagged.time)
    mean = 0.5 * (collective[1:] + collective[:-1])
    predicted = mean + (lag[:-1] - mean) * np.exp(-h / Lagged.TAU_S)
    assert np.max(np.abs(lag[1:] - predicted)) < 1e-3 * np.ptp(collective)


@pytest.mark.parametrize("change, field", [
    (lambda m: delattr_class(m, "state_size"), "model.state_size"),
    (lambda m: setattr(m, "state_size", 17), "model.state_size: 17 is not between 12"),
    (lambda m: m.control_limits.pop("delta_P"), "model.control_limits.delta_P: missing"),
    (lambda m: m.control_limits.update(delta_Q=(0, 1)), "model.control_limits.delta_Q: not a control"),
    (lambda m: m.control_limits.update(delta_C=(1, 0)), "model.control_limits.delta_C: expected finite min < max"),
    (lambda m: m.control_rate_limits.update(delta_A=0), "model.control_rate_limits.delta_A: expected a positive rate"),
    (lambda m: setattr(m, "derivative", None), "model.derivative: missing"),
    (lambda m: setattr(m, "control_unit", "deg"), "model.control_unit: expected one of rad, normalised"),
    (lambda m: setattr(m, "state_size", "abc"), "model.state_size: expected an integer, got 'abc'"),
    (lambda m: setattr(m, "state_size", "12"), "model.state_size: expected an integer, got '12'"),
    (lambda m: setattr(m, "state_size", math.nan), "model.state_size: expected an integer, got nan"),
    (lambda m: setattr(m, "state_size", math.inf), "model.state_size: expected an integer, got inf"),
    (lambda m: setattr(m, "state_size", [12]), r"model.state_size: expected an integer, got \[12\]"),
    (lambda m: setattr(m, "state_size", 12.5), "model.state_size: expected an integer, got 12.5"),
])
def test_a_model_that_breaks_the_protocol_is_a_value_error_naming_the_attribute(change, field):
    model = LinearBo105(TRIM_SPEED, MODEL_FILE)
    change(model)
    with pytest.raises(ValueError, match=field.replace(".", r"\.")):
        tss_inverse.solve(HOP, model=model)


def test_a_model_says_the_unit_of_its_controls():
    # Angles (the default): rad and deg; a simulator's normalised inputs: the value alone, and
    # the run's report says which the CSV's control columns are.
    angles = LinearBo105(TRIM_SPEED, MODEL_FILE)
    trim = tss_inverse.trim(angles, speed_mps=TRIM_SPEED)
    assert trim["control_unit"] == "rad"
    collective = trim["controls"]["delta_C"]
    assert collective["value"] == collective["rad"] == pytest.approx(math.radians(collective["deg"]))
    normalised = LinearBo105(TRIM_SPEED, MODEL_FILE)
    normalised.control_unit = "normalised"
    trim = tss_inverse.trim(normalised, speed_mps=TRIM_SPEED)
    assert trim["control_unit"] == "normalised"
    assert trim["controls"]["delta_C"]["unit"] == "normalised"
    assert "rad" not in trim["controls"]["delta_C"] and "deg" not in trim["controls"]["delta_C"]
    assert trim["controls"]["delta_C"]["value"] == pytest.approx(collective["value"], abs=1e-12)
    run = tss_inverse.solve(HOP, model=normalised)
    assert run.report["control_unit"] == "normalised"
    # A rate in deg/s means nothing for normalised inputs: refused, located.
    with pytest.raises(ValueError, match=r"model\.control_rate_limits_deg_s: the model's controls "
                                         r"are normalised inputs"):
        tss_inverse.solve(HOP, {"model.control_rate_limits_deg_s.theta_0": 10}, model=normalised)


class Returning(LinearBo105):
    """The Bo-105 whose derivative's values come back converted by `convert`."""

    def __init__(self, convert):
        super().__init__(TRIM_SPEED, MODEL_FILE)
        self.convert = convert

    def derivative(self, x, u):
        return self.convert(super().derivative(x, u))


@pytest.mark.parametrize("convert, words", [
    (lambda v: [str(value) for value in v], "returned values of type <U"),
    (lambda v: v.astype(complex), "returned values of type complex128, not real floats"),
    (lambda v: v + 0j, "returned values of type complex128, not real floats"),
])
def test_a_derivative_must_return_real_numbers(convert, words):
    result = tss_inverse.solve(HOP, model=Returning(convert))
    assert result.status == "aborted"
    assert words in result.message


def test_lists_and_other_real_arrays_are_read_as_floats():
    assert tss_inverse.solve(HOP, model=Returning(list)).ok
    assert tss_inverse.solve(HOP, model=Returning(tuple)).ok


class Impure(LinearBo105):
    """The Bo-105 with a call counter in its answer: not a function of (x, u)."""

    def __init__(self):
        super().__init__(TRIM_SPEED, MODEL_FILE)
        self.calls = 0

    def derivative(self, x, u):
        self.calls += 1
        return super().derivative(x, u) + 1e-9 * self.calls


def test_a_derivative_that_is_not_a_function_of_its_arguments_is_refused():
    with pytest.raises(ValueError, match=r"model\.derivative: two calls with the same \(x, u\) "
                                         r"gave different answers .*must be a pure function"):
        tss_inverse.solve(HOP, model=Impure())
    with pytest.raises(ValueError, match="must be a pure function"):
        tss_inverse.trim(Impure(), speed_mps=TRIM_SPEED)


class Keeping(LinearBo105):
    """The Bo-105 that keeps its own Results (a cycle: model -> Result -> the run)."""

    def __init__(self):
        super().__init__(TRIM_SPEED, MODEL_FILE)
        self.results = []


def test_a_python_model_and_its_results_are_freed_when_dropped():
    import gc
    import weakref
    model = LinearBo105(TRIM_SPEED, MODEL_FILE)
    kept = tss_inverse.solve(HOP, model=model)
    model_ref = weakref.ref(model)
    del model
    gc.collect()
    assert model_ref() is None, "the Result kept its model alive"
    assert kept.ok and len(kept.time) == 961  # the Result works without it
    refs = []
    for _ in range(3):
        keeping = Keeping()
        keeping.results.append(tss_inverse.solve(HOP, model=keeping))
        refs += [weakref.ref(keeping), weakref.ref(keeping.results[0])]
        del keeping
    gc.collect()
    assert all(r() is None for r in refs), "a model and its Results were not collected"


def test_the_documented_patterns_leave_no_nanobind_leak_report_at_exit(tmp_path):
    import subprocess
    script = tmp_path / "keep.py"
    script.write_text(f"""
import sys
sys.path.insert(0, {str(ROOT / "examples" / "python_model")!r})
import tss_inverse
from linear_bo105 import LinearBo105

class Own(LinearBo105):
    def derivative(self, x, u):
        return super().derivative(x, u)

MODEL = Own({TRIM_SPEED}, {str(MODEL_FILE)!r})
RESULT = tss_inverse.solve({str(HOP)!r}, model=MODEL)  # kept at module level
MODEL.results = [RESULT]
print(RESULT.status)
""")
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "ok"
    assert "leaked" not in run.stderr, run.stderr


def delattr_class(model, name):
    """Hides a class attribute from the instance (state_size is the class's)."""
    setattr(model, name, None)


class CalmOnly(LinearBo105):
    """derivative(x, u): a model that does not see the air."""

    def derivative(self, x, u):
        return super().derivative(x, u)


def test_a_python_model_without_the_air_argument_is_refused_in_wind():
    with pytest.raises(ValueError, match="does not see the environment"):
        tss_inverse.solve(HOP, {"environment.wind.speed_mps": 5},
                          model=CalmOnly(TRIM_SPEED, MODEL_FILE))


WIND = {"environment.wind.speed_mps": 5.0, "environment.wind.from_deg": 45.0}


def test_a_python_model_with_the_air_argument_flies_the_wind_as_the_cpp_model_does(bo105):
    # The example's derivative(x, u, air) subtracts air.wind_ned_mps from the velocity, as the
    # C++ linear model does in a wind: the two fly the windy hop alike, as they do the calm one.
    python_run = tss_inverse.solve(HOP, WIND, model=bo105)
    cpp_run = tss_inverse.solve(HOP, WIND)
    calm = tss_inverse.solve(HOP, model=bo105)
    assert python_run.ok and cpp_run.ok, (python_run.message, cpp_run.message)
    a, b = python_run.to_dataframe(), cpp_run.to_dataframe()
    for column in b.columns:
        if column != "cpu_seconds":
            assert np.max(np.abs(a[column] - b[column])) < 1e-5, column
    # And the wind reached the model: 5 m/s moves the controls by far more than 1e-5 rad
    # (measured: 6.6e-3 rad).
    still = calm.to_dataframe()
    assert max(np.max(np.abs(a[c] - still[c])) for c in tss_inverse.CONTROL_NAMES) > 1e-3


class Recording(LinearBo105):
    """Keeps the air of its first call (the trim at the path's start)."""

    def __init__(self):
        super().__init__(TRIM_SPEED, MODEL_FILE)
        self.first_air = None

    def derivative(self, x, u, air):
        if self.first_air is None:
            self.first_air = air
        return super().derivative(x, u, air)


def test_the_air_a_python_model_receives():
    calm = Recording()
    tss_inverse.trim(calm, speed_mps=TRIM_SPEED)
    air = calm.first_air
    assert isinstance(air, tss_inverse.Air)
    assert air.density_kgpm3 == pytest.approx(1.225, abs=1e-6)  # ISA sea level
    assert air.density_ratio == pytest.approx(1.0)
    assert list(air.wind_ned_mps) == [0.0, 0.0, 0.0]
    assert math.isinf(air.height_above_ground_m)

    windy = Recording()
    tss_inverse.trim(windy, speed_mps=TRIM_SPEED, environment={
        "altitude_m": 2000.0, "wind": {"speed_mps": 5.0, "from_deg": 90.0},
        "ground_altitude_m": 1970.0})
    air = windy.first_air
    # ISA at 2000 m, from its definition: T = 288.15 - 0.0065 h, rho = rho_0 (T/T_0)^4.2559.
    temperature = 288.15 - 0.0065 * 2000.0
    assert air.temperature_K == pytest.approx(temperature, abs=1e-9)
    assert air.density_kgpm3 == pytest.approx(1.225 * (temperature / 288.15) ** 4.25588,
                                              rel=1e-4)
    assert air.density_ratio == pytest.approx(air.density_kgpm3 / 1.225, rel=1e-4)
    # A wind from the east blows west: -5 m/s east.
    assert air.wind_ned_mps == pytest.approx([0.0, -5.0, 0.0], abs=1e-12)
    assert air.height_above_ground_m == pytest.approx(30.0)


def test_every_derivative_the_report_counts_is_a_call_of_the_python_function():
    class Counting(LinearBo105):
        calls = 0

        def derivative(self, x, u):
            Counting.calls += 1
            return super().derivative(x, u)

    counted = tss_inverse.solve(HOP, model=Counting(TRIM_SPEED, MODEL_FILE))
    assert counted.ok
    # The report counts the solve's derivatives; the initial trim's are the rest (a few hundred).
    assert 0 <= Counting.calls - counted.report["rhs_evaluations"] < 2000
