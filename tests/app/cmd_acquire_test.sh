#!/usr/bin/env bash
# tunnellab acquire / devices from the outside: exit codes, messages, JSON keys, determinism.
set -u
TL=$1
SRC=$2
source "$SRC/tests/support/lib.sh"
tmp=$work

# A Comedi device that is not there: a clear message and exit status 1, not a crash.
"$TL" acquire --device /dev/comedi_tunnellab_absent >"$tmp/out" 2>"$tmp/err"
rc=$?
[ $rc -eq 1 ] || fail "missing device: exit $rc, expected 1"
grep -q "comedi_open: No such file or directory" "$tmp/err" || fail "missing device: no comedilib words: $(cat "$tmp/err")"
grep -q "tunnellab devices" "$tmp/err" || fail "missing device: no advice"
[ -s "$tmp/out" ] && fail "missing device: printed a point anyway"
if [ ! -e /dev/comedi0 ]; then
  "$TL" acquire --device /dev/comedi0 >/dev/null 2>&1
  [ $? -eq 1 ] || fail "no /dev/comedi0: expected exit 1"
fi

# Bad input is exit status 2 and names the field.
"$TL" acquire --channels 0-9 >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] || fail "channel 9 of 8: expected exit 2"
grep -q "channels" "$tmp/err" || fail "channel 9 of 8: the message does not name the field"

# NaN and infinity parse as numbers; the mock must not turn them into a saturated "point".
for bad in "--speed nan" "--speed inf" "--speed -3" "--load 1,2,nan,0,0,0" "--load 0,0,0,0,0,inf"; do
  # shellcheck disable=SC2086
  "$TL" acquire --device mock --samples 10 $bad >"$tmp/out" 2>"$tmp/err"
  rc=$?
  [ $rc -eq 2 ] || fail "acquire $bad: exit $rc, expected 2"
  grep -q -- "${bad%% *}" "$tmp/err" || fail "acquire $bad: the message does not name the option: $(cat "$tmp/err")"
  grep -q "finite" "$tmp/err" || fail "acquire $bad: the message does not say what was expected"
  [ -s "$tmp/out" ] && fail "acquire $bad: printed a point anyway"
done

# One point as JSON, with the keys a session reads.
"$TL" acquire --device mock --samples 100 --rate 100 --channels 0-5 --json --seed 3 >"$tmp/a.json" || fail "mock acquire failed"
python3 - "$tmp/a.json" <<'PY' || fail "JSON content"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["channels"] == [0, 1, 2, 3, 4, 5], j["channels"]
assert j["samples"] == 100 and j["rate_hz"] == 100
for key in ("mean_v", "std_v", "min_v", "max_v", "out_of_range"):
    assert len(j[key]) == 6, key
# No load and the tunnel off: each cell reads its zero offset (12 bits: within 3 mV).
for m, off in zip(j["mean_v"], (0.12, -0.08, 0.05, 0.21, -0.15, 0.03)):
    assert abs(m - off) < 3e-3, (m, off)
PY
"$TL" acquire --device mock --samples 100 --json --seed 3 >"$tmp/b.json"
grep -v elapsed_s "$tmp/a.json" >"$tmp/a2"; grep -v elapsed_s "$tmp/b.json" >"$tmp/b2"
cmp -s "$tmp/a2" "$tmp/b2" || fail "same seed gave a different point"

# Ctrl-C during a long point cancels it: exit status 130, a message, no point printed. (A
# background job starts with SIGINT ignored; the command must catch it all the same.)
"$TL" acquire --device mock --samples 100000 --rate 100 --realtime >"$tmp/out" 2>"$tmp/err" &
pid=$!
sleep 2
kill -INT "$pid"
for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2>/dev/null; then kill -KILL "$pid"; fail "Ctrl-C: acquire still running 10 s later"; fi
wait "$pid"
rc=$?
[ $rc -eq 130 ] || fail "Ctrl-C: exit $rc, expected 130"
grep -q "tunnellab: mock: point cancelled, nothing was recorded" "$tmp/err" || fail "Ctrl-C: no message: $(cat "$tmp/err")"
[ -s "$tmp/out" ] && fail "Ctrl-C: printed a point anyway"

# No Comedi devices is not an error.
mkdir "$tmp/dev"
"$TL" devices --dir "$tmp/dev" >"$tmp/out" 2>&1
[ $? -eq 0 ] || fail "devices with none present: non-zero exit"
grep -q "No Comedi devices found" "$tmp/out" || fail "devices: no 'none found' message"
echo "cli ok"
