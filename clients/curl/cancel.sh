#!/usr/bin/env bash
# Cancels a queued or running case (idempotent); with --purge deletes a finished one.
#   clients/curl/cancel.sh 3 [--purge]
set -euo pipefail
. "$(dirname "$0")/common.sh"
query=""
if [ "${2:-}" = "--purge" ]; then query="?purge=true"; fi
curl -sS --fail-with-body "${auth[@]}" -X DELETE "$AEROEL_URL/v1/cases/$1$query"
echo
