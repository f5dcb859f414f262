#!/usr/bin/env bash
# `sfgm train` and `sfgm evaluate` check everything before any work (docs/OUTPUTS.md, "Checks
# before any work"): an --out that can never be published (under a file, a dangling link, a
# read-only directory, a mount point) and a bad --validate-on file are refused at once,
# naming the place, where a run would take minutes (1000 trials per method, a CMA-ES tuning).
# Each refusal must come within a few seconds with status 1 and its message.
# Usage: plan_before_work.sh SFGM SOURCE_DIR
set -uo pipefail
sfgm=$1
src=$2
scratch=$(mktemp -d "${TMPDIR:-/tmp}/sfgm-plan.XXXXXX")
chmod 755 "$scratch"
trap 'chmod -R u+w "$scratch" 2>/dev/null; rm -rf "$scratch"' EXIT
status=0
policy=$src/assets/ql-sfgm.policy
tests=("$src"/scenarios/test_*.json)
train_scenario=$src/scenarios/train_narrow.json

# expect NAME PATTERN COMMAND...: status 1 within 20 s and PATTERN in what it printed.
expect() {
  local name=$1 pattern=$2
  shift 2
  local begin end out code
  begin=$(date +%s)
  out=$(timeout 60 "$@" 2>&1)
  code=$?
  end=$(date +%s)
  if ((code != 1)) || ! grep -qF -- "$pattern" <<<"$out" || ((end - begin > 20)); then
    echo "FAIL $name: status $code after $((end - begin)) s, expected 1 at once with '$pattern'; got:" >&2
    tail -5 <<<"$out" >&2
    status=1
  else
    echo "ok   $name: $(tail -1 <<<"$out")"
  fi
}

evaluate=("$sfgm" evaluate "${tests[@]}" --policy "$policy" --trials 1000 --out)
train=("$sfgm" train "$train_scenario" --episodes 5000 --quiet --out)

echo x >"$scratch/file"
ln -s "$scratch/missing" "$scratch/dangling"
echo '{"version": 2, "name": ' >"$scratch/bad.json"

expect "evaluate --out under a file" "cannot create directory $scratch/file (Not a directory)" \
  "${evaluate[@]}" "$scratch/file/report"
expect "evaluate --out a dangling link" "is a symbolic link to $scratch/missing, which does not exist" \
  "${evaluate[@]}" "$scratch/dangling"
expect "train --out under a file" "cannot be written: no directory $scratch/file" "${train[@]}" "$scratch/file/p.policy"
expect "train --out a dangling link" "is a symbolic link to $scratch/missing, which does not exist" \
  "${train[@]}" "$scratch/dangling"
# The held-out scenarios are read before the tuning (minutes of CMA-ES), not after it.
expect "train --validate-on a bad file" "bad.json: line 2, column 1" "${train[@]}" "$scratch/p.policy" --validate-on "$scratch/bad.json"
expect "train --seeds --validate-on a bad file" "bad.json: line 2, column 1" \
  "${train[@]}" "$scratch/p.policy" --seeds 1-4 --validate-on "$scratch/bad.json"
expect "train --tune-method unknown" "--tune-method must be cmaes, sga or random-local" \
  "${train[@]}" "$scratch/p.policy" --no-tune-baseline --tune-method annealing
[[ -e $scratch/p.policy || -e $scratch/p.seed1.policy ]] && echo "FAIL: a refused training wrote a policy" >&2 && status=1

# A read-only directory: root writes anywhere, so as root the commands run as nobody.
as_user=()
if ((EUID == 0)); then
  if command -v setpriv >/dev/null; then
    as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  else
    echo "note: no setpriv to drop root: the read-only cases are skipped"
  fi
fi
if ((EUID != 0)) || ((${#as_user[@]} > 0)); then
  mkdir -m 777 "$scratch/open"
  mkdir -m 555 "$scratch/open/ro" "$scratch/open/ro-out"
  evaluate_as=("${as_user[@]}" "${evaluate[@]}")
  train_as=("${as_user[@]}" "${train[@]}")
  expect "evaluate --out in a read-only directory" "Permission denied" "${evaluate_as[@]}" "$scratch/open/ro/report"
  expect "evaluate --out a read-only directory" "not writable" "${evaluate_as[@]}" "$scratch/open/ro-out"
  expect "train --out in a read-only directory" "not writable" "${train_as[@]}" "$scratch/open/ro/p.policy"
fi

# A mount point: made in a mount namespace of our own where the system allows one.
if unshare -rm true 2>/dev/null; then
  mkdir "$scratch/mnt"
  touch "$scratch/a.policy" "$scratch/b.policy"
  mounted=(unshare -rm sh -c 'mount -t tmpfs none "$1" && mount --bind "$2" "$3" && shift 3 && exec "$@"' sh
    "$scratch/mnt" "$scratch/a.policy" "$scratch/b.policy")
  expect "evaluate --out a mount point" "is a mount point" "${mounted[@]}" "${evaluate[@]}" "$scratch/mnt"
  expect "train --out a mount point" "is a mount point" "${mounted[@]}" "${train[@]}" "$scratch/b.policy"
else
  echo "note: no mount namespace here: the mount-point cases are left to test_output_paths (/ is one)"
fi
exit $status
