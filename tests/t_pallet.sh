#!/bin/sh
# t_pallet.sh BUILD - a pallet pattern of more than one place in every
# dimension (2 rows x 2 cols x 2 layers, batch 8) on the minimal sample's
# cell: the job runs on nx100emu, every part is released in its own slot
# (row first, then column, then layer: doc/cell-file.md), and a slot out of
# reach is reported for the part that goes there.
. "$(dirname "$0")/lib.sh"
GEN=$B/cadolp
EMU=$B/nx100emu
for p in "$GEN" "$EMU"; do
    if [ ! -x "$p" ]; then
        echo "FAILED: $p is missing (run make first)" >&2
        t_check "$p exists" 1
        t_end; exit 1
    fi
done
if ! command -v python3 >/dev/null 2>&1; then
    echo "FAILED: python3 is missing (install it: sh scripts/deps.sh)" >&2
    t_check "python3 exists" 1
    t_end; exit 1
fi

# pallet FILE PITCH: the minimal export with a 2x2x2 pattern of PITCH
# (mm along the pallet frame's x, y, z; layers one formed part apart).
pallet() {
    python3 - samples/minimal/frames.json "$1" "$2" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["cell"]["part"]["batch"] = 8
d["cell"]["pallet"] = {"pose": "pallet", "rows": 2, "cols": 2, "layers": 2,
                       "pitch": [float(v) for v in sys.argv[3].split(",")]}
json.dump(d, open(sys.argv[2], "w"))
PY
}

# --- every part in its own slot (without the collision check: the joint
# move to a slot beside the press swings a later part's flange past the
# punch, which the generator does not route around; this is about the slots)
pallet "$T/pal.json" 620,260,100
"$GEN" --date "2026/12/12 10:30" --no-collisions -o "$T/pal.jbi" "$T/pal.json" 2> "$T/gen.err"
t_check "2x2x2 pallet: cadolp verifies the job (exit $?)" "$?"
grep -q 'END after .* s, 8 parts' "$T/gen.err"
t_check "2x2x2 pallet: the verification ran 8 parts" "$?"
"$EMU" -q --no-collisions --trace "$T/pal.csv" "$T/pal.jbi" 2> "$T/emu.err"
t_check "2x2x2 pallet: nx100emu runs the job without an alarm" "$?"
# the TCP where the gripper lets go of each part on the pallet: part k
# (0-based) goes to row k%2, column (k/2)%2, layer k/4, so its place is
# part 1's plus row * a + column * b + layer * c, |a| 620, |b| 260, |c| 100
python3 - "$T/pal.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
rel = []
for prev, r in zip(rows, rows[1:]):
    if prev["gripper"] == "1" and r["gripper"] == "0" and prev["part"] == "gripper" \
       and any(q["part"] == "pallet" for q in rows[rows.index(r):rows.index(r) + 200]):
        rel.append([float(r[k]) for k in ("x", "y", "z")])
if len(rel) != 8:
    sys.exit("own slot: %d releases on the pallet, expected 8" % len(rel))
sub = lambda p, q: [p[i] - q[i] for i in range(3)]
a, b, c = sub(rel[1], rel[0]), sub(rel[2], rel[0]), sub(rel[4], rel[0])
for v, n in ((a, 620), (b, 260), (c, 100)):
    if abs(math.sqrt(sum(x * x for x in v)) - n) > 0.01:
        sys.exit("own slot: pitch %s is not %g mm long" % (v, n))
bad = 0
for k, p in enumerate(rel):
    r, col, l = k % 2, (k // 2) % 2, k // 4
    want = [rel[0][i] + r * a[i] + col * b[i] + l * c[i] for i in range(3)]
    d = math.sqrt(sum((p[i] - want[i]) ** 2 for i in range(3)))
    if d > 0.01:
        print("own slot: part %d released at %s, its slot (row %d, col %d, layer %d) is %s"
              % (k + 1, p, r + 1, col + 1, l + 1, want), file=sys.stderr)
        bad = 1
sys.exit(bad)
PY
t_check "2x2x2 pallet: every part released in its own slot" "$?"

# --- a slot out of reach: the pitch along the pallet's y turned around
# puts row 2, column 2 (parts 4 and 8) out of reach while rows and columns
# alone are reachable; the error names part 4 (the first one there), with
# the variable and the shift
pallet "$T/far.json" 600,-260,100
"$GEN" --date "2026/12/12 10:30" --no-collisions -o "$T/far.jbi" "$T/far.json" 2> "$T/far.err"; rc=$?
t_check "unreachable slot: exit 2 (got $rc)" "$([ "$rc" -eq 2 ]; echo $?)"
t_check "unreachable slot: no job written" "$([ ! -e "$T/far.jbi" ]; echo $?)"
cat > "$T/far.want" <<EOF
$T/far.json:1:1134: error: step_3:1: pose above the place (P0022) for part 4 moved by (-260.0, -600.0, 0.0) is unreachable: joint U limit (needs -85.9 deg, limits -85.0..150.0)
$T/far.json:1:1134: error: step_3:1: place pose (P0021) for part 4 moved by (-260.0, -600.0, 0.0) is unreachable: joint U limit (needs -87.4 deg, limits -85.0..150.0)
EOF
ok "unreachable slot: reported for part 4, exactly" cmp -s "$T/far.err" "$T/far.want"
cmp -s "$T/far.err" "$T/far.want" || { echo "got:" >&2; cat "$T/far.err" >&2; }

t_end
