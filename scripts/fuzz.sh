#!/usr/bin/env bash
# The on-demand fuzz run of docs/reliability.md: a million structured scenarios (nine in ten
# through the library, one in ten through a command), or the count given as the first argument.
#   scripts/fuzz.sh            # 1 000 000 cases
#   scripts/fuzz.sh 100000
# Prints the count and the wall time; the full log (every refusal the commands printed) is
# kept in target/fuzz.log.
set -euo pipefail
cd "$(dirname "$0")/.."
cases="${1:-1000000}"
cargo test --release -p railnoise-cli --test fuzz --no-run
log=target/fuzz.log
start=$(date +%s)
status=0
RAILNOISE_FUZZ_CASES="$cases" cargo test --release -p railnoise-cli --test fuzz -- --nocapture \
    >"$log" 2>&1 || status=$?
end=$(date +%s)
grep -aE "^(fuzz:|slow case|test result)|minimal case" "$log" || true
echo "fuzz: $cases cases in $((end - start)) s (log: $log)"
exit "$status"
