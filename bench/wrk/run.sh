#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Server benchmark: starts aerocalc-server on a loopback port with a fresh
# SQLite file, drives it with wrk, prints a markdown table. See bench/README.md.
#   bench/wrk/run.sh [BUILD_DIR]     (env: DURATION=5 CONNECTIONS="8 64 256" THREADS=2)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
server=$build/server/aerocalc-server
duration=${DURATION:-5}
connections=${CONNECTIONS:-8 64 256}
wrk_threads=${THREADS:-2}
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$work"' EXIT

start_server() {  # extra flags...
  "$server" --port 0 --db "$work/bench-$RANDOM.db" "$@" >"$work/server.log" 2>&1 &
  server_pid=$!
  for _ in $(seq 200); do
    port=$(grep -o 'listening on http://[0-9.]*:[0-9]*' "$work/server.log" | sed 's/.*://' || true)
    [ -n "$port" ] && return 0
    sleep 0.05
  done
  echo "server did not start" >&2; cat "$work/server.log" >&2; exit 1
}
stop_server() { kill "$server_pid"; wait "$server_pid" 2>/dev/null || true; }

# run LABEL CONNECTIONS URL [lua]
run() {
  local label=$1 c=$2 url=$3 script=${4:-}
  local args=(-t"$wrk_threads" -c"$c" -d"${duration}s" --latency --timeout 2s)
  [ -n "$script" ] && args+=(-s "$here/$script")
  local out
  out=$(wrk "${args[@]}" "$url" 2>&1)
  local rps p50 p99 errors non2xx
  rps=$(awk '/Requests\/sec/ {print $2}' <<<"$out")
  p50=$(awk '$1=="50%" {print $2}' <<<"$out")
  p99=$(awk '$1=="99%" {print $2}' <<<"$out")
  errors=$(grep -o 'Socket errors:.*' <<<"$out" || echo "none")
  non2xx=$(awk '/Non-2xx/ {print $NF}' <<<"$out")
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$label" "$c" "$rps" "$p50" "$p99" "${non2xx:-0}" "$errors"
}

header() {
  echo "| case | connections | requests/s | p50 | p99 | non-2xx | socket errors |"
  echo "|---|---|---|---|---|---|---|"
}

echo "## Endpoints (defaults: $(nproc) cores, wrk -t$wrk_threads, ${duration}s each)"
header
start_server --access-log true
base="http://127.0.0.1:$port"
# Warm the cache for the hit case.
curl -s -o /dev/null -X POST -H 'Content-Type: application/json' \
  --data "$(python3 -c 'print("{\"altitude\":[" + ",".join(str(i * 40) for i in range(256)) + "]}")')" "$base/v1/atmosphere"
for c in $connections; do
  run "GET /healthz" "$c" "$base/healthz"
  run "GET /v1/atmosphere?altitude=1000" "$c" "$base/v1/atmosphere?altitude=1000"
  run "POST /v1/atmosphere 256 alt, miss" "$c" "$base/v1/atmosphere" post_miss.lua
  run "POST /v1/atmosphere 256 alt, hit" "$c" "$base/v1/atmosphere" post_hit.lua
done
stop_server

if [ "${SETTINGS:-1}" = 1 ]; then
  echo
  echo "## Transport settings, GET /v1/atmosphere?altitude=1000 at 64 connections"
  header
  for flags in "" "--tcp-nodelay false" "--keep-alive-max 1" "--threads 8" "--access-log false"; do
    # shellcheck disable=SC2086
    start_server $flags
    run "${flags:-defaults}" 64 "http://127.0.0.1:$port/v1/atmosphere?altitude=1000"
    stop_server
  done
fi
