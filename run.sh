#!/usr/bin/env bash
# Installs what is missing, builds, and starts the aeroeld service on 127.0.0.1:8080 with
# the database ./var/aeroel.db. Extra arguments go to aeroeld (e.g. --listen 127.0.0.1:9000,
# --workers 4, --token SECRET); `build/server/aeroeld --help` lists them. Ctrl-C (SIGINT) or
# SIGTERM stops it cleanly: running cases go back to the queue and run at the next start.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh
scripts/build.sh
echo "run.sh: starting aeroeld; open the URL below in a browser (Ctrl-C stops it)" >&2
exec ./build/server/aeroeld --listen 127.0.0.1:8080 --db ./var/aeroel.db "$@"
