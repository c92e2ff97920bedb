"""JSBSim's AH-1S through the package (docs/jsbsim.md): needs the package built with the
optional adapter (scripts/install-python-package --jsbsim); skipped otherwise, with the
reason the package gives (tested in the default build: the name says there is no adapter)."""
import pytest

import tss_inverse

NO_ADAPTER = "this build has no JSBSim adapter"


def _has_adapter() -> bool:
    try:
        tss_inverse.trim("jsbsim:ah1s", speed_mps=30.87)
        return True
    except ValueError as e:
        if NO_ADAPTER in str(e):
            return False
        raise


HAS_ADAPTER = _has_adapter()
needs_adapter = pytest.mark.skipif(not HAS_ADAPTER, reason="package built without JSBSim")


@pytest.mark.skipif(HAS_ADAPTER, reason="package built with JSBSim")
def test_without_the_adapter_the_name_says_so():
    with pytest.raises(ValueError, match=NO_ADAPTER):
        tss_inverse.trim("jsbsim:ah1s")
    maneuver = {"model": {"builtin": "jsbsim:ah1s"}, "trajectory": {"kind": "hurdle_hop"}}
    with pytest.raises(ValueError, match=NO_ADAPTER):
        tss_inverse.solve(maneuver)


@needs_adapter
def test_the_package_trims_the_ah1s_in_range():
    report = tss_inverse.trim("jsbsim:ah1s", speed_mps=30.87)
    assert report["model"] == "JSBSim ah1s"
    assert report["status"] == "converged"
    fractions = {name: c["fraction"] for name, c in report["controls"].items()}
    assert all(-1.0 <= f <= 1.0 for f in fractions.values()), fractions
    assert 0.0 <= fractions["delta_C"] <= 1.0  # the AH-1S's collective range is 0..1


@needs_adapter
def test_the_package_flies_a_short_hop_on_the_ah1s():
    maneuver = {
        "name": "short hop on the AH-1S",
        "model": {"builtin": "jsbsim:ah1s"},
        "trajectory": {"kind": "hurdle_hop", "speed": 30.87, "height": 0.5, "start": 1,
                       "hop_duration": 4, "duration": 6},
        "constraint": {"sideslip_deg": 0},
    }
    result = tss_inverse.solve(maneuver)
    assert result.status == "ok", result.message
    assert result.report["max_position_error_m"] < 1.0
