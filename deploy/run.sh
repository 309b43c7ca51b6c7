#!/usr/bin/env bash
# Sets up, builds Release and starts the Repose service on 127.0.0.1:8080 with its embedded
# default store (./var/repose.db, SQLite) and local workers. Extra arguments go to `repose serve`
# and override those defaults (e.g. ./deploy/run.sh --port 9000 --db /srv/repose/repose.db).
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/setup.sh
./deploy/build.sh release --target repose
mkdir -p var
echo "run: starting repose serve (default http://127.0.0.1:8080, db ./var/repose.db); Ctrl-C stops it"
exec ./build/release/server/repose serve "$@"
