#!/usr/bin/env bash
# Follows a case's events as they come (Server-Sent Events: status, sample, done).
#   clients/curl/watch.sh 3          # from the start
#   clients/curl/watch.sh 3 120      # resume after step 120 (Last-Event-ID)
set -euo pipefail
. "$(dirname "$0")/common.sh"
resume=()
if [ -n "${2:-}" ]; then resume=(-H "Last-Event-ID: $2"); fi
exec curl -sS -N "${auth[@]}" "${resume[@]}" "$AEROEL_URL/v1/cases/$1/events"
