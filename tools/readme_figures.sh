#!/usr/bin/env bash
# Regenerates the README's figures in docs/figures: the hurdle-hop (tss and lo overlaid) and
# the sideslip-constrained slalom (tss), from the release build.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=build/release/apps/tss_inverse/tss_inverse
python=/usr/bin/python3  # Debian's, which has python3-matplotlib (scripts/setup)
[ -x "$python" ] || python=python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$exe" data/maneuvers/hurdle_hop.yaml --method tss -o "$work/hop_tss.csv" --quiet
"$exe" data/maneuvers/hurdle_hop.yaml --method lo -o "$work/hop_lo.csv" --quiet
"$exe" data/maneuvers/slalom_sideslip.yaml -o "$work/slalom_tss.csv" --quiet
"$python" tools/plot_run.py "$work/hop_tss.csv" "$work/hop_lo.csv" --label tss --label lo \
  --name hurdle_hop -o docs/figures
"$python" tools/plot_run.py "$work/slalom_tss.csv" --label tss --name slalom -o docs/figures
# The figures the README quotes about these plots.
"$python" - "$work" <<'PY'
import sys
sys.path.insert(0, "tools")
import plot_run
d = sys.argv[1]
tss, lo = plot_run.load_run(f"{d}/hop_tss.csv"), plot_run.load_run(f"{d}/hop_lo.csv")
slalom = plot_run.load_run(f"{d}/slalom_tss.csv")
def worst(a, b):
    return max(abs(x - y) for x, y in zip(a, b))
controls = [c + "_frac" for c in ("delta_A", "delta_B", "delta_C", "delta_P")]
print(f"hurdle-hop: largest tss-lo control difference "
      f"{max(worst(tss[c], lo[c]) for c in controls):.4f} of full range; altitude error "
      f"tss {worst(tss['R_D'], tss['R_D_des']):.3f} m, lo {worst(lo['R_D'], lo['R_D_des']):.3f} m")
print(f"slalom: bank {min(slalom['phi_deg']):.1f} to {max(slalom['phi_deg']):.1f} deg, pitch "
      f"within {worst(slalom['theta_deg'], slalom['theta_cmd_deg']):.3f} deg of its command, "
      f"altitude error {worst(slalom['R_D'], slalom['R_D_des']):.3f} m")
PY
"$python" tools/plot_trim_validation.py -o docs/figures  # the nonlinear Bo-105 trim
