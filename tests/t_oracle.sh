#!/bin/sh
# t_oracle.sh BUILD - every sample and golden job against tests/oracle.py,
# a check that links none of our C (its own HP6 model, ladder, frames and
# handshake, from doc/), and the time breakdown of a run: per step and per
# part the categories add up to the time, and a part's categories are the
# sums of its steps'.
. "$(dirname "$0")/lib.sh"
GEN=$B/cadolp
EMU=$B/nx100emu
PY=
for p in python3 /usr/bin/python3; do
    if command -v "$p" >/dev/null 2>&1 && "$p" -c 'import numpy' 2>/dev/null; then PY=$p; break; fi
done
if [ -z "$PY" ]; then
    echo "FAILED: no python3 with numpy (install python3-numpy: sh scripts/deps.sh)" >&2
    t_check "python3 with numpy" 1
    t_end; exit 1
fi
for p in "$GEN" "$EMU"; do
    [ -x "$p" ] || { echo "FAILED: $p is missing (run make first)" >&2; t_check "$p exists" 1; t_end; exit 1; }
done
DATE="2026/12/12 10:30"
n=0
# oracle NAME EXPORT JOB [--paper]
oracle() {
    nm=$1; shift
    # the same export, job bytes and options give the same verdict: a job
    # identical to one already checked reuses its result
    key=$(cat "$1" "$2" | cksum | tr ' ' _)_$3
    if [ -f "$T/seen.$key" ]; then
        cp "$T/seen.$key" "$T/oracle.out"; rc=$(cat "$T/seen.$key.rc")
    else
        "$PY" tests/oracle.py "$@" > "$T/oracle.out" 2>&1
        rc=$?
        cp "$T/oracle.out" "$T/seen.$key"; echo "$rc" > "$T/seen.$key.rc"
    fi
    # each part passes when it ran (its count line) and found nothing wrong
    for what in "P variables" RCONF handshake; do
        t_check "$nm: oracle $what" "$(grep -q "^oracle: $what: [0-9]" "$T/oracle.out" \
            && ! grep -q "^oracle: $what: [^0-9]" "$T/oracle.out"; echo $?)"
    done
    [ "$rc" -ne 0 ] && { t_check "$nm: oracle agrees (exit $rc)" 1; head -8 "$T/oracle.out" >&2; }
    n=$((n + 1))
}
for s in minimal paper; do
    oracle "golden $s" samples/$s/frames.json tests/expected/$s.jbi
    "$GEN" --date "$DATE" samples/$s/frames.json > "$T/$s.jbi" 2>/dev/null
    t_check "$s: cadolp generates" "$?"
    oracle "$s (generated)" samples/$s/frames.json "$T/$s.jbi"
done
oracle "golden paper_handshake" samples/paper/frames.json tests/expected/paper_handshake.jbi --paper
"$GEN" --date "$DATE" --handshake paper samples/paper/frames.json > "$T/ph.jbi" 2>/dev/null
oracle "paper handshake (generated)" samples/paper/frames.json "$T/ph.jbi" --paper
# the oracle itself fails on hand-broken copies of the minimal golden job:
# the stroke's end swapped (reset_eob ON before beam_down OFF), the A pose
# 1 mm off, the pick's RCONF turned to the rear
G=tests/expected/minimal.jbi
awk '{ if ($0 ~ /^DOUT OT#\(2\) OFF\r$/ && !d && NR > 30) { h = $0; getline x; print x; print h; d = 1 } else print }' "$G" > "$T/swap.jbi"
sed 's/^P0002=650.000,/P0002=651.000,/' "$G" > "$T/moved.jbi"
awk '{ if ($0 ~ /^\/\/\/RCONF/ && !d) { sub(/^\/\/\/RCONF 1,0,0/, "///RCONF 1,0,1"); d = 1 } print }' "$G" > "$T/rear.jbi"
for c in "swap:handshake: STEP 2" "moved:P variables: step_2a" "rear:RCONF: P0000"; do
    f=${c%%:*}; want=${c#*:}
    "$PY" tests/oracle.py samples/minimal/frames.json "$T/$f.jbi" > "$T/$f.out" 2>&1; rc=$?
    t_check "the oracle refuses the $f job with 'oracle: $want'" \
        "$([ "$rc" -eq 1 ] && ! cmp -s "$T/$f.jbi" "$G" && grep -q "^oracle: $want" "$T/$f.out"; echo $?)"
done
t_check "the oracle ran on 6 jobs (ran $n)" "$([ "$n" -eq 6 ]; echo $?)"

# the time breakdown of the generated minimal job with a batch of 3
# (without the collision check: the joint move to the second slot swings
# the flange past the punch, which the generator does not route around)
python3 - samples/minimal/frames.json "$T/b3.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["cell"]["part"]["batch"] = 3
d["cell"]["pallet"] = {"pose": "pallet", "rows": 1, "cols": 3, "layers": 1, "pitch": [0, 260, 0]}
json.dump(d, open(sys.argv[2], "w"))
PY
"$GEN" --date "$DATE" --no-collisions -o "$T/b3.jbi" "$T/b3.json" 2>/dev/null
t_check "batch of 3 generates" "$?"
"$EMU" --json --no-collisions "$T/b3.jbi" > "$T/b3.out" 2>/dev/null
t_check "batch of 3 runs" "$?"
python3 - "$T/b3.out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cats = ["motion", "wait_press", "press", "gripper", "timer", "other"]
bad = []
if len(d["parts"]) != 3 or len(d["steps"]) != 9:
    bad.append("%d parts, %d steps (want 3, 9)" % (len(d["parts"]), len(d["steps"])))
for s in d["steps"]:
    if abs(sum(s[c] for c in cats) - s["time_s"]) > 1e-3:
        bad.append("step %s of part %d: categories %.4f, time %.4f" % (s["name"], s["part"], sum(s[c] for c in cats), s["time_s"]))
for p in d["parts"]:
    if abs(sum(p[c] for c in cats) - p["cycle_time_s"]) > 1e-3:
        bad.append("per-part breakdown: part %d: categories %.4f, cycle %.4f" % (p["part"], sum(p[c] for c in cats), p["cycle_time_s"]))
    for c in cats:
        st = sum(s[c] for s in d["steps"] if s["part"] == p["part"])
        if abs(st - p[c]) > 1e-3:
            bad.append("per-part breakdown: part %d %s %.4f, its steps %.4f" % (p["part"], c, p[c], st))
# by hand (the minimal sample's cell: gripper.grip_time 0.3 s, release_time
# 0.2 s): STEP 1 grips once (0.3), STEP 2 lets go on the die and grips at B
# (0.2 + 0.3), STEP 3 lets go on the pallet (0.2): 1.0 s of gripper a part;
# no TIMER of its own and nothing else
hand = {"STEP 1": 0.3, "STEP 2": 0.5, "STEP 3": 0.2}
for s in d["steps"]:
    if abs(s["gripper"] - hand.get(s["name"], -1)) > 1e-9 or s["timer"] != 0 or s["other"] != 0:
        bad.append("step %s of part %d: gripper %.4f (by hand %s), timer %.4f, other %.4f"
                   % (s["name"], s["part"], s["gripper"], hand.get(s["name"]), s["timer"], s["other"]))
for p in d["parts"]:
    if abs(p["gripper"] - 1.0) > 1e-9:
        bad.append("per-part breakdown: part %d gripper %.4f, by hand 1.0" % (p["part"], p["gripper"]))
if abs(sum(d["breakdown"][c] for c in cats) - d["cycle_time_s"]) > 1e-3:
    bad.append("breakdown: categories %.4f, cycle %.4f" % (sum(d["breakdown"][c] for c in cats), d["cycle_time_s"]))
for b in bad:
    print("FAILED: " + b, file=sys.stderr)
sys.exit(1 if bad else 0)
PY
t_check "per-part breakdown: categories add up per step, per part and in total" "$?"
t_end
