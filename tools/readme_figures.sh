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
