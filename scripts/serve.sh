#!/usr/bin/env bash
# Command 1 of the README: install what is missing, build the web app (Release) and
# serve it on http://127.0.0.1:${PORT:-8080}/ (or the port given as first argument).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
port=${1:-${PORT:-8080}}
case "$port" in ''|*[!0-9]*) echo "serve: port must be a number, got '$port'" >&2; exit 2;; esac
"$here/scripts/setup.sh" web
"$here/scripts/build-web.sh"
site="$here/build/web/site"
echo
echo "Five-Bar Lab is served at  http://127.0.0.1:$port/   (Ctrl-C stops)"
exec python3 -m http.server "$port" --bind 127.0.0.1 --directory "$site"
