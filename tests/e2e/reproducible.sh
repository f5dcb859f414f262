#!/usr/bin/env bash
# A shortened scripts/regenerate: two identical trainings give byte-identical policy and
# learning-curve files, and two identical evaluations give identical trials and report.
# Usage: reproducible.sh SFGM_BINARY SOURCE_DIR
set -euo pipefail
sfgm=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
train=("$src/scenarios/train_narrow.json" "$src/scenarios/train_indoor.json")
for run in a b; do
  "$sfgm" train "${train[@]}" --episodes 12 --seed 3 --tune-budget 16 --tune-episodes 1 --quiet \
      --out "$tmp/$run.policy" >/dev/null
done
cmp "$tmp/a.policy" "$tmp/b.policy"
cmp "$tmp/a.policy.curve.csv" "$tmp/b.policy.curve.csv"
cmp "$tmp/a.policy.curve.svg" "$tmp/b.policy.curve.svg"
# Each evaluation from its own directory with the same relative --out, so the command line
# the report quotes is the same.
for run in a b; do
  mkdir "$tmp/eval_$run"
  (cd "$tmp/eval_$run" && "$sfgm" evaluate "$src/scenarios/test_narrow.json" --policy "$tmp/a.policy" \
      --trials 2 --seed 1 --out report >/dev/null)
done
cmp "$tmp/eval_a/report/trials.csv" "$tmp/eval_b/report/trials.csv"
cmp "$tmp/eval_a/report/report.md" "$tmp/eval_b/report/report.md"
echo "reproducible: training and evaluation outputs are byte-identical"
