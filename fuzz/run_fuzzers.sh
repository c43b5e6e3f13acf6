#!/usr/bin/env bash
# Runs every fuzz target for SECONDS each (default 60) from the seed corpus
# (problems/, measurements/, tests/data/), in BUILD_DIR (default build-fuzz,
# configured with -DRINGSIM_BUILD_FUZZERS=ON and clang; docs/reliability.md).
# New inputs go to a scratch corpus, not into the repository; a finding
# leaves its input as crash-*/timeout-*/oom-* in WORK and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${2:-build-fuzz}
work=${3:-$(mktemp -d)}
mkdir -p "$work"

declare -A seeds=(
  [fuzz_problem]="problems"
  [fuzz_csv]="measurements tests/data/io tests/data/inverse problems/data"
  [fuzz_tables]="tests/data/io problems/data"
  [fuzz_study_sections]="problems tests/data/inverse tests/data/optimisation"
)
root=$PWD
status=0
for target in fuzz_problem fuzz_csv fuzz_tables fuzz_study_sections; do
  corpus="$work/corpus_$target"
  mkdir -p "$corpus"
  dirs=()
  for d in ${seeds[$target]}; do dirs+=("$root/$d"); done
  echo "== $target: ${seconds} s"
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: 4 GB.
  if ! (cd "$work" && "$root/$build/fuzz/$target" -max_total_time="$seconds" -timeout=10 \
          -rss_limit_mb=4096 -print_final_stats=1 "$corpus" "${dirs[@]}"); then
    echo "== $target: FINDING (inputs in $work)"
    status=1
  fi
done
exit $status
