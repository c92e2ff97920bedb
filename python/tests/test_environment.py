"""The environment from Python: trim in a steady wind equals flight through calm air (an
independent path: the package's trim against itself at the airspeed), the environment of a
solve through overrides (the CSV's wind columns, the report's section, seeded turbulence
repeating), and bad input as the command's located errors."""

import numpy as np
import pytest

import tss_inverse
from conftest import ROOT

HEADWIND = ROOT / "examples" / "environment" / "hurdle_hop_headwind.yaml"


@pytest.mark.parametrize("model", ["bo105", "bo105_nonlinear"])
def test_hover_in_a_headwind_trims_as_forward_flight(model):
    wind = tss_inverse.trim(model, speed_mps=0.0,
                            environment={"wind": {"speed_mps": 10.0, "from_deg": 0.0}})
    calm = tss_inverse.trim(model, speed_mps=10.0)
    for name in ("delta_A", "delta_B", "delta_C", "delta_P"):
        assert wind["controls"][name]["rad"] == pytest.approx(calm["controls"][name]["rad"],
                                                              abs=1e-6)
    assert wind["attitude_deg"]["theta"] == pytest.approx(calm["attitude_deg"]["theta"], abs=1e-4)
    assert wind["environment"]["wind_NED_mps"] == pytest.approx([-10.0, 0.0, 0.0])


def test_a_solve_in_wind_carries_the_air_it_flew_through():
    r = tss_inverse.solve(HEADWIND)
    assert r.ok and r.report["max_position_error_m"] < 0.5
    assert r.column("wind_N_mps") == pytest.approx(-5.144)
    # A headwind from the north: the air moves south, so the velocity through it is
    # (V_N + 5.144, V_E, V_D), faster than over the ground.
    v = r.states[:, :3].copy()
    v[:, 0] += 5.144
    assert r.column("airspeed_mps") == pytest.approx(np.linalg.norm(v, axis=1), abs=1e-5)
    assert (r.column("airspeed_mps") > r.column("V")).all()
    assert r.report["environment"]["wind_speed_mps"] == 5.144
    calm = tss_inverse.solve(HEADWIND, {"environment.wind.speed_mps": 0})
    assert "wind_N_mps" not in calm.columns  # calm air: the original columns
    assert "environment" not in calm.report


def test_seeded_turbulence_repeats_and_another_seed_differs():
    gusty = ROOT / "examples" / "environment" / "hover_in_gusty_wind.yaml"
    a, b = tss_inverse.solve(gusty), tss_inverse.solve(gusty)
    c = tss_inverse.solve(gusty, {"environment.wind.turbulence.seed": 5})
    assert a.ok and c.ok
    assert (a.column("wind_E_mps") == b.column("wind_E_mps")).all()
    assert (a.states == b.states).all()
    assert not (a.column("wind_E_mps") == c.column("wind_E_mps")).all()


def test_bad_environment_is_a_located_error():
    with pytest.raises(ValueError, match=r"environment\.wind\.from_deg: expected a number"):
        tss_inverse.solve(HEADWIND, {"environment.wind.from_deg": "north-ish"})
    with pytest.raises(ValueError, match=r"environment\.altitude_m"):
        tss_inverse.trim("bo105_nonlinear", 0.0, environment={"altitude_m": -3000})
    with pytest.raises(ValueError, match="a linear model is a table of sea-level derivatives"):
        tss_inverse.trim("bo105", 30.0, environment={"altitude_m": 2000})


def test_trim_reports_power_against_the_power_available_hot_and_high():
    """The nonlinear Bo-105's power section: available power is the 626 kW sea-level rating
    times the ISA density ratio (computed here from the standard's formulas, not the
    library's), and the margin is what is left after the engines' power."""
    altitude_m, offset_K = 2500.0, 20.0
    t_std = 288.15 - 0.0065 * altitude_m
    p_ratio = (t_std / 288.15) ** (9.80665 / (0.0065 * 8314.32 / 28.9644))
    sigma = p_ratio * 288.15 / (t_std + offset_K)
    r = tss_inverse.trim("bo105_nonlinear", 0.0,
                         environment={"altitude_m": altitude_m, "temperature_offset_K": offset_K})
    power = r["power"]
    assert power["available_kW"] == pytest.approx(626.0 * sigma, rel=1e-6)
    assert power["margin_kW"] == pytest.approx(power["available_kW"] - power["engine_power_kW"])
    assert 0.0 < power["margin_kW"] < 30.0  # the hover just fits (docs/environment.md)
    assert "power" not in tss_inverse.trim("puma_nonlinear", 0.0)  # no power data
