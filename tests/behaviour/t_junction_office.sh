#!/bin/sh
# Behaviour check: the T-junction office (scenarios/behaviour/t_junction_office.json), a drawing of
# the kind a new user makes in the studio. The robot turns left into a 1.6 m cross corridor past a
# standing colleague (1 m to pass) while another walks the cross corridor. 30 trials of each
# method (`sfgm evaluate`, seed 1): the shipped policy and the fixed mid levels must each bring the
# pair to the goal in at least 24 of 30 trials (80 %), and no trial may time out or lose the partner.
# What they do is stated in docs/SCENARIO.md ("Behaviour checks"); a change of either figure is a
# change of behaviour to look at, not noise: the run is deterministic.
# Usage: t_junction_office.sh SFGM SOURCE_DIR
set -eu
sfgm=$1
src=$2
dir=$(mktemp -d "${TMPDIR:-/tmp}/sfgm-tjunction.XXXXXX")
trap 'rm -rf "$dir"' EXIT
out=$dir/report  # sfgm evaluate wants a new or empty directory
"$sfgm" evaluate "$src/scenarios/behaviour/t_junction_office.json" --policy "$src/assets/ql-sfgm.policy" \
  --trials 30 --seed 1 --out "$out" >"$dir/log" 2>&1 || { cat "$dir/log"; exit 1; }
# trials.csv: method (2nd column), success (5th), status (8th).
awk -F, 'NR > 1 { n[$2]++; ok[$2] += $5; if ($8 == "timeout" || $8 == "partner_lost") bad[$2]++ }
  END {
    fail = 0
    split("ql-sfgm fixed-mid", methods, " ")
    for (i = 1; i <= 2; ++i) {
      m = methods[i]
      printf "%s: %d of %d succeeded, %d timed out or lost the partner\n", m, ok[m], n[m], bad[m]
      if (n[m] != 30 || ok[m] < 24 || bad[m] > 0) fail = 1
    }
    exit fail
  }' "$out/trials.csv"
