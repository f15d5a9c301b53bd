#!/usr/bin/env bash
# A closed terminal (SIGHUP) or a closed pipe (`record … | head`, SIGPIPE) stops a recording as
# Ctrl-C does: every reported point stored, the run closed (not left "open"), exit status 3.
set -euo pipefail
TL=$1
SRC=$2
source "$SRC/tests/support/lib.sh"

write_paced_run  # 20 points, 50 ms each, calibrated in t.db

last_run_says() {  # status and measurement points of the newest run
  sqlite3 t.db "SELECT status, (SELECT count(*) FROM points p WHERE p.run_id = r.id AND
                p.kind = 'measurement') FROM runs r ORDER BY id DESC LIMIT 1"
}

# SIGHUP after a few points.
"$TL" record run.toml --db t.db --quiet > out.txt 2>err.txt &
pid=$!
for _ in $(seq 1 600); do
  [ "$(grep -c '^\[' out.txt || true)" -ge 3 ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
kill -HUP "$pid"
rc=0; wait "$pid" || rc=$?
[ "$rc" -eq 3 ] || fail "SIGHUP: exit status $rc, expected 3 (stopped); stderr: $(cat err.txt)"
reported=$(grep -c '^\[' out.txt || true)
IFS='|' read -r status stored <<<"$(last_run_says)"
[ "$status" != open ] || fail "SIGHUP: the run was left open"
[ "$reported" -lt 20 ] || fail "SIGHUP: the run had ended before the signal; it proved nothing"
[ "$stored" -ge "$reported" ] || fail "SIGHUP: $reported points reported, $stored stored"
echo "SIGHUP after $reported points: run $status, $stored stored"

# The reader of the pipe goes away after three lines.
set +o pipefail
"$TL" record run.toml --db t.db 2>err.txt | head -n 3 > head.txt
rc=${PIPESTATUS[0]}
set -o pipefail
[ "$rc" -eq 3 ] || fail "closed pipe: exit status $rc, expected 3 (stopped), not a death by SIGPIPE (141); stderr: $(cat err.txt)"
IFS='|' read -r status stored <<<"$(last_run_says)"
[ "$status" != open ] || fail "closed pipe: the run was left open"
[ "$stored" -ge 1 ] && [ "$stored" -lt 20 ] || fail "closed pipe: $stored points stored, expected some but not all"
"$TL" db check --db t.db > check.txt || { cat check.txt; fail "db check after the signals"; }
echo "closed pipe: run $status, $stored stored; ok"
