#!/usr/bin/env bash
# The flexible-airfoil study of paper sec. VII (README, docs/flexible-airfoil.md): every
# flexible preset, each pitch/plunge one also as a rigid airfoil ("structure.type": "rigid"),
# every one but the 10-degree release also with the integrated coupling, and
# flexible-pp-u1.81 with the trapezoidal rule, two runs at a time; the static reference on
# regenerated grids (build/bench/static_flexible, into out/flexible/static.txt); then the
# figures in docs/flexible/ and a table of the classifications on stdout. About 9 minutes
# on two cores. The pitch/plunge runs stop at |alpha| = ALPHA_LIMIT_DEG (default 25; the
# presets' own limit is 15).
# Needs a build, or AEROEL=path/to/aeroel and STATIC_FLEXIBLE=path/to/static_flexible; and
# matplotlib (python3-matplotlib) for the figures.
set -uo pipefail
cd "$(dirname "$0")/.."
aeroel=${AEROEL:-build/server/aeroel}
static_flexible=${STATIC_FLEXIBLE:-build/bench/static_flexible}
[ -x "$aeroel" ] || scripts/build.sh
out=out/flexible
mkdir -p "$out" docs/flexible
limit="--set time.alpha_limit_deg=${ALPHA_LIMIT_DEG:-25}"
jobs=()
for p in flexible-fixed-a0 flexible-fixed-a5; do
  jobs+=("$p|$p|")
  jobs+=("$p|$p-integrated|--set coupling.method=integrated")
done
for u in 1.19 1.81 2.42 2.51 2.42-d10; do
  p=flexible-pp-u$u
  jobs+=("$p|$p|$limit")
  jobs+=("$p|$p-rigid|--set structure.type=rigid $limit")
done
for u in 1.19 1.81 2.42 2.51; do
  p=flexible-pp-u$u
  jobs+=("$p|$p-integrated|--set coupling.method=integrated $limit")
done
jobs+=("flexible-pp-u1.81|flexible-pp-u1.81-trapezoidal|--set structure.integrator=trapezoidal $limit")
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} bash -c '
  IFS="|" read -r preset dir extra <<< "{}"
  '"$aeroel"' run --preset "$preset" $extra --out '"$out"'/"$dir" > '"$out"'/"$dir".log 2>&1
  echo "$dir: exit $?"'
[ -x "$static_flexible" ] || scripts/build.sh
"$static_flexible" > $out/static.txt 2>&1
grep -E "converged|method shows" $out/static.txt
scripts/plot_flexible.py shapes $out/flexible-fixed-a0 --amplify 10 --out docs/flexible/fixed-a0-shapes.svg
scripts/plot_flexible.py shapes $out/flexible-fixed-a5 --amplify 10 --out docs/flexible/fixed-a5-shapes.svg
scripts/plot_flexible.py normal $out/flexible-fixed-a0 --out docs/flexible/fixed-a0-normal.svg
scripts/plot_flexible.py normal $out/flexible-fixed-a5 --out docs/flexible/fixed-a5-normal.svg
for u in 1.19 1.81 2.42 2.51; do
  scripts/plot_flexible.py compare $out/flexible-pp-u$u-rigid $out/flexible-pp-u$u \
    --out docs/flexible/pp-u$u-alpha.svg
done
# Fig. 23 (and 26: the 10-degree release, when its steady start converges).
phase=()
for d in flexible-pp-u1.81 flexible-pp-u1.81-rigid flexible-pp-u2.42 flexible-pp-u2.42-rigid \
         flexible-pp-u2.42-d10 flexible-pp-u2.42-d10-rigid; do
  [ "$(wc -l < $out/$d/series.csv)" -gt 2 ] && phase+=("$out/$d")
done
scripts/plot_flexible.py phase "${phase[@]}" --out docs/flexible/pp-phase.svg
scripts/plot_flexible.py shapes $out/flexible-pp-u1.81 --amplify 10 --out docs/flexible/pp-u1.81-shapes.svg
scripts/plot_flexible.py shapes $out/flexible-pp-u2.42 --amplify 10 --out docs/flexible/pp-u2.42-shapes.svg
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
print("| run | status | classification | sigma (per c/a_inf) | LCO amplitude (deg) | max |alpha| (deg) | wall s/step |")
print("|---|---|---|---|---|---|---|")
for d in sorted(os.listdir(out)):
    p = os.path.join(out, d, "summary.json")
    if not os.path.isfile(p):
        continue
    s = json.load(open(p))
    a = [abs(float(l.split(",")[1])) for l in open(os.path.join(out, d, "series.csv")).readlines()[1:]]
    def g(k, f="%.4g"):
        v = s.get(k)
        return f % v if isinstance(v, (int, float)) else "-"
    print("| %s | %s | %s | %s | %s | %.2f | %s |" % (d, s["status"], s.get("classification", "-"),
          g("growth_rate"), g("lco_amplitude_deg", "%.2f"), max(a) if a else 0, g("wall_time_per_step_s", "%.3f")))
PY
