#!/usr/bin/env bash
# Fetches a finished case: summary.json to stdout and its series as CSV into a file.
#   clients/curl/results.sh 3 [series.csv]
set -euo pipefail
. "$(dirname "$0")/common.sh"
out=${2:-case-$1-series.csv}
curl -sS --fail-with-body "${auth[@]}" "$AEROEL_URL/v1/cases/$1/results"
curl -sS --fail-with-body "${auth[@]}" -o "$out" "$AEROEL_URL/v1/cases/$1/series?format=csv"
echo "series: $out ($(($(wc -l <"$out") - 1)) rows)" >&2
