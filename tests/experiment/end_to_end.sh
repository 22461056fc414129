#!/bin/sh
# A small experiment end to end, as scripts/run does it: the intervote binary into an SQLite file
# (a shard first, then the whole, which resumes), CSV export, and the plot script's PNG and SVG.
#   end_to_end.sh INTERVOTE PYTHON PLOT_SCRIPT
set -eu
bin=$1 python=$2 plot=$3
dir=$(mktemp -d "${TMPDIR:-/tmp}/intervote-e2e.XXXXXX")
trap 'rm -rf "$dir"' EXIT
fail() { echo "end_to_end: $*" >&2; exit 1; }

db=$dir/experiment.sqlite
args="--runs 3 --rates 5,25 --methods no-indiff-1,median-after --seed 7"

# Half of the plan, then the whole: the second run computes only the other half.
"$bin" experiment --db "$db" $args --shard 1/2 --jobs 2 >"$dir/shard.out" 2>"$dir/shard.err" ||
  fail "experiment --shard 1/2 failed: $(cat "$dir/shard.err")"
grep -q "6 runs computed, 0 already stored" "$dir/shard.err" || fail "shard: $(cat "$dir/shard.err")"
"$bin" experiment --db "$db" $args --jobs 2 >"$dir/summary.txt" 2>"$dir/whole.err" ||
  fail "experiment failed: $(cat "$dir/whole.err")"
grep -q "6 runs computed, 6 already stored" "$dir/whole.err" || fail "resume: $(cat "$dir/whole.err")"

# The summary: a header and one line per method and rate.
[ "$(wc -l <"$dir/summary.txt")" -eq 5 ] || fail "summary: $(cat "$dir/summary.txt")"
grep -q "^method .*success%.*steps.*locked%.*cpu_us_median.*smoothness.*clearance" "$dir/summary.txt" ||
  fail "summary header"
grep -q "^median-after *25 *3 " "$dir/summary.txt" || fail "summary: $(cat "$dir/summary.txt")"

# The file itself: one experiment, twelve runs, each once, with sane columns.
"$python" - "$db" <<'EOF' || fail "database check"
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
assert db.execute("SELECT COUNT(*) FROM experiments").fetchone()[0] == 1
assert db.execute("PRAGMA user_version").fetchone()[0] == 3
rows = db.execute("SELECT method, rate, run, steps, locked_no_action, locked_blocked, "
                  "decision_us_mean, smoothness, clearance_min, decision_cpu_us_median, "
                  "world_seed FROM runs").fetchall()
assert len(rows) == 12, rows
assert len({(m, r, i) for m, r, i, *_ in rows}) == 12, rows
# Both methods meet the same world at each (rate, run): six world seeds, each twice.
worlds = {}
for m, r, i, *rest in rows:
    worlds.setdefault((r, i), set()).add(rest[-1])
assert len(worlds) == 6 and all(len(w) == 1 for w in worlds.values()), worlds
for m, r, i, steps, na, bl, us, smooth, clear, cpu, _ in rows:
    assert m in ("no-indiff-1", "median-after") and r in (5, 25) and i in (0, 1, 2), (m, r, i)
    assert 0 < steps <= 200 and 0 <= na + bl <= steps and us > 0, (m, r, i, steps, na, bl, us)
    assert cpu > 0, (m, r, i, cpu)
    # The default world has 110 obstacles; these runs (seed 7) all move more than twice and pass
    # within 2 of an obstacle.
    assert smooth is not None and 0 <= smooth <= 180, (m, r, i, smooth)
    assert clear is not None and 0 <= clear <= 2, (m, r, i, clear)
EOF

# Tidy CSV: a header and one row per run.
"$bin" export "$db" --csv "$dir/csv" >"$dir/export.out" || fail "export failed"
runs_csv=$(grep 'runs\.csv$' "$dir/export.out") || fail "no runs.csv in $(cat "$dir/export.out")"
[ "$(wc -l <"$runs_csv")" -eq 13 ] || fail "$runs_csv: $(wc -l <"$runs_csv") lines"

# The figures.
"$python" "$plot" "$db" "$dir/figures" >"$dir/plot.out" 2>&1 || fail "plot: $(cat "$dir/plot.out")"
for name in decision_time steps locked success; do
  for ext in png svg; do
    [ -s "$dir/figures/$name.$ext" ] || fail "no $name.$ext: $(cat "$dir/plot.out")"
  done
done
head -c 4 "$dir/figures/locked.png" | grep -q PNG || fail "locked.png is not a PNG"
grep -q "<svg" "$dir/figures/locked.svg" || fail "locked.svg is not an SVG"
echo "end_to_end: ok"
