#!/usr/bin/env bash
# Builds the fuzz preset (clang++, libFuzzer, ASan, UBSan) and runs every harness of tests/fuzz for a
# bounded time, each on a copy of its committed seed corpus (new inputs never go into the
# committed corpus). Exits non-zero on any finding; the input that caused it is kept in
# build-fuzz/findings/<harness>/ and the harness's log is printed.
#   DRIFTLESS_FUZZ_SECONDS  seconds per harness (default 30)
#   DRIFTLESS_FUZZ_RUNS     executions per harness instead (the long runs of docs/reliability.md)
#   DRIFTLESS_FUZZ_ONLY     space-separated harness names to run (default: every corpus/<harness>)
#   DRIFTLESS_FUZZ_KEEP     a folder to keep each harness's grown corpus and log in (default: none)
#   DRIFTLESS_FUZZ_TIMEOUT  seconds one input may take before it counts as a hang (default 10); the
#                           time is wall time, so a long run sharing its cores needs more
# Reproduce a finding: build-fuzz/fuzz/<harness> build-fuzz/findings/<harness>/crash-…
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
seconds=${DRIFTLESS_FUZZ_SECONDS:-30}
[[ "$seconds" =~ ^[0-9]+$ && "$seconds" -gt 0 ]] || { echo "fuzz: DRIFTLESS_FUZZ_SECONDS must be a whole number of seconds" >&2; exit 2; }
runs=${DRIFTLESS_FUZZ_RUNS:-}
[[ -z "$runs" || ( "$runs" =~ ^[0-9]+$ && "$runs" -gt 0 ) ]] || { echo "fuzz: DRIFTLESS_FUZZ_RUNS must be a whole number of executions" >&2; exit 2; }
if [[ -n "$runs" ]]; then bound=(-runs="$runs" -max_total_time=0); else bound=(-max_total_time="$seconds"); fi
timeout=${DRIFTLESS_FUZZ_TIMEOUT:-10}
[[ "$timeout" =~ ^[0-9]+$ && "$timeout" -gt 0 ]] || { echo "fuzz: DRIFTLESS_FUZZ_TIMEOUT must be a whole number of seconds" >&2; exit 2; }

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"

harnesses=${DRIFTLESS_FUZZ_ONLY:-$(ls tests/fuzz/corpus)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
if [[ -n "$runs" ]]; then printf 'fuzz: %s executions per harness\n' "$runs"; else printf 'fuzz: %s s per harness\n' "$seconds"; fi
printf '%-24s %12s %8s %8s %8s  %s\n' harness executions cov ft corpus result
for name in $harnesses; do
  exe=build-fuzz/fuzz/$name
  [[ -x "$exe" && -d tests/fuzz/corpus/$name ]] || { echo "fuzz: no harness or corpus named $name" >&2; exit 2; }
  mkdir -p "$work/$name/corpus" "$work/$name/artifacts"
  cp tests/fuzz/corpus/"$name"/* "$work/$name/corpus/"
  log=$work/$name/log
  status=0
  # Leak checks stay on; -timeout and -rss_limit_mb turn a hang or a memory blow-up into a finding.
  start=$SECONDS
  "$exe" "${bound[@]}" -timeout="$timeout" -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/$name/artifacts/" "$work/$name/corpus" >"$log" 2>&1 || status=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corpus=$(sed -n 's/.* corp: \([0-9]*\/[^ ]*\).*/\1/p' <<<"$last")
  if [[ "$status" -eq 0 ]]; then
    result=ok
    passed=$((passed + 1))
  else
    result="FINDING (exit $status)"
    failed=$((failed + 1))
    mkdir -p build-fuzz/findings/"$name"
    cp "$work/$name"/artifacts/* build-fuzz/findings/"$name"/ 2>/dev/null || true
  fi
  printf '%-24s %12s %8s %8s %8s  %s (%d s)\n' "$name" "${executions:-?}" "${cov:-?}" "${ft:-?}" "${corpus:-?}" "$result" $((SECONDS - start))
  if [[ "$status" -ne 0 ]]; then
    echo "---- $name: end of its log (the input is in build-fuzz/findings/$name/) ----"
    tail -n 60 "$log"
    echo "----"
  fi
  if [[ -n "${DRIFTLESS_FUZZ_KEEP:-}" ]]; then
    mkdir -p "$DRIFTLESS_FUZZ_KEEP/$name"
    cp -r "$work/$name/corpus" "$DRIFTLESS_FUZZ_KEEP/$name/"
    cp "$log" "$DRIFTLESS_FUZZ_KEEP/$name/log"
  fi
done
echo "fuzz: $passed passed, $failed failed"
[[ "$failed" -eq 0 ]]
