#!/usr/bin/env bash
# Queues a case document from a file: clients/curl/submit-file.sh case.json
set -euo pipefail
. "$(dirname "$0")/common.sh"
curl -sS --fail-with-body "${auth[@]}" -H 'Content-Type: application/json' \
  --data-binary @"$1" "$AEROEL_URL/v1/cases"
echo
