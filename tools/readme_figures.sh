#!/usr/bin/env bash
# Regenerates the docs' figures in docs/figures: the hurdle-hop (tss and lo overlaid), the
# sideslip-constrained slalom (tss) and the hurdle-hop beyond the collective in hold mode,
# from the release build, drawn by the package's plot module in .venv (scripts/setup); and the
# hurdle-hop envelope study (examples/agility).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=build/release/apps/tss_inverse/tss_inverse
python=.venv/bin/python  # the package's environment (scripts/setup)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$exe" data/maneuvers/hurdle_hop.yaml --method tss -o "$work/hop_tss.csv" --quiet
"$exe" data/maneuvers/hurdle_hop.yaml --method lo -o "$work/hop_lo.csv" --quiet
"$exe" data/maneuvers/slalom_sideslip.yaml -o "$work/slalom_tss.csv" --quiet
"$python" -m tss_inverse.plot "$work/hop_tss.csv" "$work/hop_lo.csv" --label tss --label lo \
  --name hurdle_hop -o docs/figures
"$python" -m tss_inverse.plot "$work/slalom_tss.csv" --label tss --name slalom -o docs/figures
# The hurdle-hop beyond the collective, held at the limits (docs, actuator limits): with
# the model file's rate limits (the figure), on the nonlinear Bo-105 too, and with position
# limits only (numbers only).
"$exe" examples/saturation/hurdle_hop_60m_10s_position_limits.yaml -o "$work/hop_held.csv" \
  --report "$work/hop_held.json" --quiet
"$exe" examples/saturation/hurdle_hop_60m_10s.yaml -o "$work/hop_held_rates.csv" \
  --report "$work/hop_held_rates.json" --quiet
sed 's/builtin: bo105$/builtin: bo105_nonlinear/' examples/saturation/hurdle_hop_60m_10s.yaml \
  > "$work/hop_nonlinear.yaml"
"$exe" "$work/hop_nonlinear.yaml" -o "$work/hop_held_rates_nonlinear.csv" \
  --report "$work/hop_held_rates_nonlinear.json" --quiet
"$exe" examples/saturation/side_step_slow_cyclic.yaml -o "$work/side_step_held.csv" \
  --report "$work/side_step_held.json" --quiet
"$python" -m tss_inverse.plot "$work/hop_held_rates.csv" --label "tss, hold" \
  --name hurdle_hop_held -o docs/figures
# The figures the README quotes about these plots.
"$python" - "$work" <<'PY'
import sys
from tss_inverse import plot as plot_run
d = sys.argv[1]
tss, lo = plot_run.load_run(f"{d}/hop_tss.csv"), plot_run.load_run(f"{d}/hop_lo.csv")
slalom = plot_run.load_run(f"{d}/slalom_tss.csv")
def worst(a, b):
    return max(abs(x - y) for x, y in zip(a, b))
controls = [c + "_frac" for c in ("delta_A", "delta_B", "delta_C", "delta_P")]
print(f"hurdle-hop: largest tss-lo control difference "
      f"{max(worst(tss[c], lo[c]) for c in controls):.4f} of full range; altitude error "
      f"tss {worst(tss['R_D'], tss['R_D_des']):.3f} m, lo {worst(lo['R_D'], lo['R_D_des']):.3f} m")
import json
def held_summary(name):
    r = json.load(open(f"{d}/{name}.json"))
    back = r["recovery_time_s"]
    kinds = sorted({(s["control"], s["limit"]) for s in r["saturation_intervals"]})
    print(f"{name}: max error {r['max_position_error_m']:.2f} m, final "
          f"{r['final_position_error_m']:.3f} m, {len(r['saturation_intervals'])} intervals "
          f"({', '.join(c + ' ' + k for c, k in kinds)}), back within 1 m "
          + (f"{back:.2f} s after the last" if back is not None else "never"))
for name in ("hop_held", "hop_held_rates", "hop_held_rates_nonlinear", "side_step_held"):
    held_summary(name)
for name in ("hop_held", "hop_held_rates", "hop_held_rates_nonlinear"):
    held = plot_run.load_run(f"{d}/{name}.csv")
    print(f"{name}: pitch {min(held['theta_deg']):.1f} to {max(held['theta_deg']):.1f} deg")
print(f"slalom: bank {min(slalom['phi_deg']):.1f} to {max(slalom['phi_deg']):.1f} deg, pitch "
      f"within {worst(slalom['theta_deg'], slalom['theta_cmd_deg']):.3f} deg of its command, "
      f"altitude error {worst(slalom['R_D'], slalom['R_D_des']):.3f} m")
PY
"$python" tools/plot_trim_validation.py -o docs/figures  # the nonlinear Bo-105 trim
"$python" examples/agility/envelope.py  # the hurdle-hop envelope (docs, Python package)
