#!/usr/bin/env bash
# Runs the railnoise commands on every shipped scenario and writes their CSV and JSON outputs
# into a folder; with two folders, compares them file by file, byte for byte.
#
#   scripts/compare-outputs.sh run BINARY DIR      # outputs of BINARY into DIR
#   scripts/compare-outputs.sh compare OLD NEW     # every file of OLD against NEW
#
# Build the old revision in a worktree of its own (`git worktree add /tmp/old REV`,
# `cargo build --release -p railnoise-cli`), run both, compare. Time histories are written
# whole (`--history full`, where the binary has it), so that they compare step by step.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"

run_all() {
    local bin="$1" out="$2"
    mkdir -p "$out"
    local history=()
    if "$bin" run --help | grep -q -- '--history'; then history=(--history full); fi
    for scenario in "$here"/scenarios/*.toml; do
        name=$(basename "$scenario" .toml)
        "$bin" run "$scenario" "${history[@]}" --out "$out/run-$name" >/dev/null
    done
    "$bin" sweep "$here/scenarios/flats-fig13.toml" --speeds-kmh 10:200:10 --out "$out/sweep13" >/dev/null
    "$bin" track --out "$out/track" >/dev/null
    "$bin" track "$here/scenarios/table-1-track.toml" --out "$out/track-t1" >/dev/null
    "$bin" wheel --out "$out/wheel" >/dev/null
    "$bin" hybrid-check --out "$out/hybrid" >/dev/null
    "$bin" hybrid-check --grid --out "$out/hybrid-grid" >/dev/null
    "$bin" wheel-modes --out "$out/wheel-modes" >/dev/null
}

compare() {
    local old="$1" new="$2" same=0 differ=0
    while IFS= read -r file; do
        if [ ! -f "$new/$file" ]; then
            echo "only in $old: $file"; differ=$((differ + 1))
        elif cmp -s "$old/$file" "$new/$file"; then
            same=$((same + 1))
        else
            echo "differs: $file"; differ=$((differ + 1))
        fi
    done < <(cd "$old" && find . \( -name '*.csv' -o -name '*.json' \) | sort)
    while IFS= read -r file; do
        [ -f "$old/$file" ] || echo "only in $new: $file"
    done < <(cd "$new" && find . \( -name '*.csv' -o -name '*.json' \) | sort)
    echo "$same identical, $differ different or missing"
}

case "${1:-}" in
    run) run_all "$2" "$3" ;;
    compare) compare "$2" "$3" ;;
    *) sed -n '2,10p' "$0"; exit 1 ;;
esac
