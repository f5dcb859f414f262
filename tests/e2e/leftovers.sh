#!/usr/bin/env bash
# No leftovers (docs/OUTPUTS.md): a killed single-file save's temporary is removed by the next
# save of that file (only names of the form FILE.tmp.PID.N of a process that is gone, never a
# user's file); `generate` writes its files as one output set; and `train --seeds` children
# die with their parent, so none outlives a kill -9 of it or publishes afterwards.
# Usage: leftovers.sh SFGM_BINARY SOURCE_DIR
set -euo pipefail
sfgm=$1
src=$2
tmp=$(mktemp -d)
children=()
cleanup() {
  for pid in "${children[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "leftovers: $*" >&2; exit 1; }

# A process id that is certainly gone: a child that has exited and been waited for.
sh -c 'exit 0' & dead=$!
wait "$dead"

# --record: a stale temporary of r.jsonl goes; a live process's, a user's look-alike and
# another file's stay.
touch "$tmp/r.jsonl.tmp.$dead.0" "$tmp/r.jsonl.tmp.$$.0" "$tmp/r.jsonl.tmp.notes" "$tmp/other.jsonl.tmp.$dead.0"
"$sfgm" run "$src/scenarios/test_narrow.json" --record "$tmp/r.jsonl" >/dev/null
[ -f "$tmp/r.jsonl" ] || fail "no recording written"
[ ! -e "$tmp/r.jsonl.tmp.$dead.0" ] || fail "the killed save's temporary of r.jsonl is still there"
for kept in "r.jsonl.tmp.$$.0" r.jsonl.tmp.notes "other.jsonl.tmp.$dead.0"; do
  [ -e "$tmp/$kept" ] || fail "$kept was removed, but it is no stale temporary of r.jsonl"
done

# generate: one output set. A killed run's staging directory and a killed single save's
# temporary are removed by the next run; --overwrite replaces the whole set.
mkdir "$tmp/gen"
"$sfgm" generate corridor --count 2 --seed 1 --out "$tmp/gen" >"$tmp/first.txt"
first=$(head -n 1 "$tmp/first.txt")
mkdir "$first.set-tmp.$dead.0"
touch "$first.set-tmp.$dead.0/partial.json" "$first.tmp.$dead.7"
"$sfgm" generate corridor --count 2 --seed 2 --out "$tmp/gen" --overwrite >"$tmp/second.txt"
[ ! -e "$first.set-tmp.$dead.0" ] || fail "a killed generate's staging directory is still there"
[ ! -e "$first.tmp.$dead.7" ] || fail "a killed save's temporary of $first is still there"
leftover=$(find "$tmp/gen" -name '*.tmp.*' -o -name '*.set-tmp.*')
[ -z "$leftover" ] || fail "temporaries left in the output: $leftover"
cmp -s "$tmp/first.txt" "$tmp/second.txt" || fail "the second set has other file names"
"$sfgm" validate $(cat "$tmp/second.txt") >/dev/null || fail "the new set does not validate"

# train --seeds: kill -9 the parent; every child must be gone at once, and no set published.
"$sfgm" train "$src/scenarios/train_narrow.json" --episodes 100000 --no-tune-baseline --quiet \
    --seeds 1-2 --jobs 2 --out "$tmp/p.policy" >/dev/null 2>&1 &
parent=$!
for _ in $(seq 1 100); do
  mapfile -t children < <(ps -o pid= --ppid "$parent" | tr -d ' ')
  [ "${#children[@]}" -ge 2 ] && break
  sleep 0.1
done
[ "${#children[@]}" -ge 2 ] || fail "the two training processes did not start"
sleep 1  # the children are training now
kill -9 "$parent"
wait "$parent" 2>/dev/null || true
for _ in $(seq 1 50); do
  alive=()
  for pid in "${children[@]}"; do
    # A zombie no longer runs; ps shows state Z until init reaps it.
    state=$(ps -o stat= -p "$pid" 2>/dev/null || true)
    [ -n "$state" ] && [ "${state:0:1}" != Z ] && alive+=("$pid")
  done
  [ "${#alive[@]}" -eq 0 ] && break
  sleep 0.1
done
[ "${#alive[@]}" -eq 0 ] || fail "training processes ${alive[*]} outlived their parent"
sleep 0.5
published=$(find "$tmp" -maxdepth 1 -name 'p.seed*' ! -name '*.set-tmp.*')
[ -z "$published" ] || fail "a child published after its parent was killed: $published"
echo "leftovers: no stale temporary survives the next run, and no training outlives its parent"
