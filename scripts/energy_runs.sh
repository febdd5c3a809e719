#!/usr/bin/env bash
# Runs the three structural presets with ICEC and with the trapezoidal rule and draws their
# energy balance errors into docs/energy.svg (the README's figure). Needs a build, or
# AEROEL=path/to/aeroel; and matplotlib (python3-matplotlib) for the figure.
# The trapezoidal rule fails on flying-beam (exit 3); its partial series is plotted.
set -euo pipefail
cd "$(dirname "$0")/.."
aeroel=${AEROEL:-build/server/aeroel}
[ -x "$aeroel" ] || scripts/build.sh
dirs=()
for preset in cantilever-gravity free-chain flying-beam; do
  for integrator in icec trapezoidal; do
    dir=out/energy/$preset-$integrator
    "$aeroel" run --preset "$preset" --set integrator="$integrator" --out "$dir" 2>/dev/null \
      || echo "$preset with $integrator: exit $? (see $dir/summary.json)" >&2
    dirs+=("$dir")
  done
done
scripts/plot_energy.py "${dirs[@]}" --out docs/energy.svg
echo "wrote docs/energy.svg"
