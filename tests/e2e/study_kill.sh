#!/usr/bin/env bash
# A rank killed with kill -9 in the middle of a study on 3 ranks, then the study run again:
# every case is in the notebook exactly once, the cases stored before the kill were not
# recomputed, the rows equal a one-process run's, and db check passes.
set -euo pipefail
TL=$1
SRC=$2
source "$SRC/tests/support/lib.sh"
source "$SRC/tests/e2e/study_lib.sh"

# 2 vehicles x 2 pitches x 12 gaps = 48 cases at 20x48 with the error estimate's coarser
# meshes, some 50 ms each at rest: long enough to kill a rank in the middle, a few seconds in
# all (at 12x30 the faster engine of issue 14 stored all 48 before the poll saw the first 6).
write_small_study "0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0" '"20x48"'
"${MPIRUN[@]}" -n 3 "$TL" study small.toml --db t.db > killed.txt 2>&1 &
job=$!
# Wait for some cases to be stored, then kill one rank other than 0 (its environment says which).
victim=""
for _ in $(seq 1 600); do
  n=0  # (sqlite3 would create t.db before the study's rank 0 does)
  [ -s t.db ] && n=$(sqlite3 t.db "SELECT count(*) FROM predictions" 2>/dev/null || echo 0)
  if [ "$n" -ge 6 ]; then
    for pid in $(pgrep -f "tunnellab-mpi study small.toml" || true); do
      if tr '\0' '\n' < /proc/$pid/environ 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=[12]'; then
        victim=$pid
        break
      fi
    done
    [ -n "$victim" ] && break
  fi
  kill -0 $job 2>/dev/null || break
  sleep 0.02
done
[ -n "$victim" ] || { cat killed.txt; fail "no worker rank to kill (the study ended first?)"; }
kill -9 "$victim"
status=0
wait $job || status=$?
[ $status -ne 0 ] || fail "mpirun exited 0 after a rank was killed"
before=$(sqlite3 t.db "SELECT count(*) FROM predictions")
[ "$before" -lt 48 ] || fail "every case was stored before the kill: it proved nothing"
"$TL" db check --db t.db > check.txt || { cat check.txt; fail "db check after the kill"; }
ids_before=$(sqlite3 t.db "SELECT group_concat(id || ':' || cs) FROM predictions")

"${MPIRUN[@]}" -n 3 "$TL" study small.toml --db t.db --csv resumed.csv > resumed.txt 2>&1 \
  || { cat resumed.txt; fail "the rerun"; }
grep -q "$((48 - before)) computed, $before already in t.db" resumed.txt \
  || fail "the rerun did not resume ($before stored before): $(head -1 resumed.txt)"
[ "$(sqlite3 t.db "SELECT count(*) FROM predictions")" -eq 48 ] || fail "not 48 predictions"
dup=$(sqlite3 t.db "SELECT count(*) FROM (SELECT 1 FROM predictions GROUP BY vehicle_sha256,
       panels_nt, panels_nx, gap_over_d, pitch_rad HAVING count(*) > 1)")
[ "$dup" -eq 0 ] || fail "$dup cases stored twice"
# What was stored before the kill is unchanged (the same ids with the same values).
[ "$(sqlite3 t.db "SELECT group_concat(id || ':' || cs) FROM predictions WHERE id <= (SELECT max(id) FROM predictions) AND id IN (SELECT id FROM predictions ORDER BY id LIMIT $before)")" = "$ids_before" ] \
  || fail "the predictions stored before the kill changed"
"$TL" db check --db t.db > check.txt || { cat check.txt; fail "db check after the rerun"; }
"$TL" study small.toml --db one.db --csv one.csv > /dev/null
same_rows one.csv resumed.csv || fail "the resumed rows differ from one process's"
echo "killed rank $victim after $before of 48 cases; resumed; ok"
