#!/usr/bin/env bash
# A long fuzz run of one Python loader (tests/fuzz/fuzz_loaders.py, atheris):
#   bash bench/fuzz_loaders.sh TARGET SECONDS [more libFuzzer options]
# TARGET: ros pgm png npy movingai text scen campaign (or "all": each for SECONDS in turn).
# The corpus grows in build/fuzz-py/corpus/TARGET (kept across runs), the seeds are the
# repository's maps and campaign files, findings go to build/fuzz-py/artifacts/TARGET/ (keep them
# in tests/data/fuzz/TARGET/ with the fix), the log to build/fuzz-py/TARGET-<date>.log.
# PYTHON names the interpreter (one with acoga and atheris installed). Runs under nice -n 10.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
[ $# -ge 2 ] || { sed -n 2,9p "$0"; exit 2; }
target=$1 seconds=$2
shift 2
if [ "$target" = all ]; then
  worst=0  # a finding in one target does not stop the others
  for t in ros pgm png npy movingai text scen campaign; do bash "$0" "$t" "$seconds" "$@" || worst=$?; done
  exit $worst
fi
out=build/fuzz-py
mkdir -p "$out/corpus/$target" "$out/artifacts/$target"
"$PY" tests/fuzz/fuzz_loaders.py seed "$target" "$out/seeds/$target" >/dev/null
log="$out/$target-$(date -u +%Y%m%dT%H%M%S).log"
regressions=()
[ -d "tests/data/fuzz/$target" ] && regressions=("tests/data/fuzz/$target")
# 3 GB: above what loading the largest map a loader accepts takes (bench/README.md), below harm.
status=0
nice -n 10 "$PY" tests/fuzz/fuzz_loaders.py run "$target" -max_total_time="$seconds" -timeout=10 \
  -rss_limit_mb=3072 -max_len=65536 -print_final_stats=1 -dict=tests/fuzz/loaders.dict \
  -artifact_prefix="$out/artifacts/$target/" "$@" "$out/corpus/$target" "$out/seeds/$target" \
  "${regressions[@]}" >"$log" 2>&1 || status=$?
grep -E "^(#[0-9]+ *DONE|Done|stat::number_of_executed_units|stat::peak_rss_mb|stat::new_units_added)" "$log" || true
grep -E "^#[0-9]+" "$log" | tail -n 1 || true
echo "$target: exit $status, log $log"
exit $status
