#!/bin/sh
# `mpirun -n 2 intervote experiment ... --mpi` against `--jobs 1` on a small sweep of two worlds:
# the same rows, a resume that computes nothing, an interrupted run's rank file merged first,
# the configuration on rank 0's standard input, a shard over the ranks, a configuration error
# said once, and a failing rank that ends the job with its message (not a hang).
#   mpi_sweep.sh INTERVOTE MPIEXEC PYTHON
set -eu
bin=$1 mpiexec=$2 python=$3
dir=$(mktemp -d "${TMPDIR:-/tmp}/intervote-mpi.XXXXXX")
trap 'rm -rf "$dir"' EXIT
fail() { echo "mpi_sweep: $*" >&2; exit 1; }

mpi="$mpiexec --oversubscribe -n 2"
[ "$(id -u)" -ne 0 ] || mpi="$mpi --allow-run-as-root"  # CI runs as root
# OpenMPI never frees some of its own memory, which AddressSanitizer's leak check would report.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
# A bound, so a rank that waits for ever fails the test instead of hanging it.
run_mpi() { timeout 120 $mpi "$bin" experiment "$@"; }

cat >"$dir/sweep.json" <<'EOF'
{"sim": {"width": 12, "height": 12, "step_limit": 60},
 "worlds": [{"name": "invisible-edge"},
            {"name": "obstacle-edge", "sim": {"edge": "obstacle"}}],
 "methods": ["no-indiff-1", "median-after"], "rates": [5, 25], "runs": 3, "seed": 5}
EOF

# The deterministic columns of every run, with its experiment's parameters, as a sorted list.
same_rows() {
  "$python" - "$@" <<'EOF' || fail "rows differ: $*"
import sqlite3, sys
def rows(path):
    db = sqlite3.connect(path)
    assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok", path
    return sorted(db.execute(
        "SELECT e.parameters, e.seed, r.method, r.rate, r.run, r.seed, r.success, r.steps, "
        "r.locked_no_action, r.locked_blocked, r.agenda_mean, r.agenda_max, r.smoothness, "
        "r.clearance_min FROM runs r JOIN experiments e ON r.experiment = e.id").fetchall())
expected = rows(sys.argv[1])
assert len(expected) == 24, len(expected)
assert len({r[0] for r in expected}) == 2  # one experiment per world
for other in sys.argv[2:]:
    assert rows(other) == expected, other
EOF
}
no_rank_files() {
  for f in "$dir"/*.rank-*; do [ -e "$f" ] && fail "left behind: $f"; done
  return 0
}

"$bin" experiment "$dir/sweep.json" --db "$dir/one.sqlite" --jobs 1 >"$dir/one.out" 2>"$dir/one.err" ||
  fail "--jobs 1: $(cat "$dir/one.err")"

run_mpi "$dir/sweep.json" --db "$dir/mpi.sqlite" --mpi >"$dir/mpi.out" 2>"$dir/mpi.err" ||
  fail "--mpi: $(cat "$dir/mpi.err")"
grep -q "24 runs computed, 0 already stored, in .* s on 2 ranks" "$dir/mpi.err" ||
  fail "report: $(cat "$dir/mpi.err")"
same_rows "$dir/one.sqlite" "$dir/mpi.sqlite"
no_rank_files
# The summary: the same worlds, methods and rates (its decision times are the clock's).
[ "$(cut -c1-40 "$dir/mpi.out")" = "$(cut -c1-40 "$dir/one.out")" ] ||
  fail "summary: $(cat "$dir/mpi.out")"
grep -q "^world obstacle-edge$" "$dir/mpi.out" || fail "summary: $(cat "$dir/mpi.out")"

# Resumed: nothing left to compute.
run_mpi "$dir/sweep.json" --db "$dir/mpi.sqlite" --mpi >/dev/null 2>"$dir/again.err" ||
  fail "again: $(cat "$dir/again.err")"
grep -q "0 runs computed, 24 already stored" "$dir/again.err" || fail "again: $(cat "$dir/again.err")"

# An interrupted run's rank file (here half the plan, written as a shard): merged first, so only
# the other half is computed.
"$bin" experiment "$dir/sweep.json" --db "$dir/part.sqlite.rank-3" --shard 1/2 >/dev/null \
  2>"$dir/shard.err" || fail "shard: $(cat "$dir/shard.err")"
run_mpi "$dir/sweep.json" --db "$dir/part.sqlite" --mpi --jobs 2 >/dev/null 2>"$dir/part.err" ||
  fail "after a rank file: $(cat "$dir/part.err")"
grep -q "resuming: 12 of 24 runs already stored (12 runs from an interrupted run's rank files)" \
  "$dir/part.err" || fail "rank file: $(cat "$dir/part.err")"
grep -q "12 runs computed, 12 already stored" "$dir/part.err" || fail "rank file: $(cat "$dir/part.err")"
same_rows "$dir/one.sqlite" "$dir/part.sqlite"
no_rank_files

# The configuration on standard input, which only rank 0 reads.
run_mpi - --db "$dir/stdin.sqlite" --mpi <"$dir/sweep.json" >/dev/null 2>"$dir/stdin.err" ||
  fail "stdin: $(cat "$dir/stdin.err")"
same_rows "$dir/one.sqlite" "$dir/stdin.sqlite"

# A shard of the sweep, dealt out over the ranks: half of the runs.
run_mpi "$dir/sweep.json" --db "$dir/half.sqlite" --mpi --shard 2/2 >/dev/null 2>"$dir/half.err" ||
  fail "--shard: $(cat "$dir/half.err")"
grep -q "12 runs computed, 0 already stored" "$dir/half.err" || fail "--shard: $(cat "$dir/half.err")"

# A configuration error: said once, exit status 2.
status=0
run_mpi "$dir/sweep.json" --db "$dir/bad.sqlite" --mpi --methods nope >/dev/null 2>"$dir/bad.err" ||
  status=$?
[ "$status" -eq 2 ] || fail "bad method: status $status: $(cat "$dir/bad.err")"
[ "$(grep -c "unknown method 'nope'" "$dir/bad.err")" -eq 1 ] || fail "bad method: $(cat "$dir/bad.err")"

# Rank 1's run fails (rate 99 would move more obstacles than there are free cells), rank 0's does
# not: the job fails with rank 1's message.
cat >"$dir/fails.json" <<'EOF'
{"sim": {"obstacle_share": 0.6, "step_limit": 20}, "methods": ["no-indiff-1"], "rates": [5, 99],
 "runs": 1}
EOF
status=0
run_mpi "$dir/fails.json" --db "$dir/fails.sqlite" --mpi >/dev/null 2>"$dir/fails.err" || status=$?
[ "$status" -ne 0 ] && [ "$status" -ne 124 ] || fail "failing rank: status $status: $(cat "$dir/fails.err")"
grep -q "intervote: rank 1 of 2: .*rate 99, run 0" "$dir/fails.err" ||
  fail "failing rank: $(cat "$dir/fails.err")"
echo "mpi_sweep: ok"
