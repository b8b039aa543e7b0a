# t_coll.sh - nx100emu's collision checks as a user meets them: the
# sample jobs and what they hit (doc/emulator-models.md "Collisions"), an
# obstacle put into the path of the minimal job, --all-collisions in the
# JSON, --no-collisions, bad collision keys in a cell.
. tests/lib.sh
E=$B/nx100emu
G=$B/cadolp

jget() { python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); v=d
for k in sys.argv[2].split("."):
    v = v[int(k)] if isinstance(v, list) else v[k]
print(v)' "$@"; }

for s in paper minimal; do
    "$G" -o "$T/$s.jbi" < samples/$s/frames.json || t_check "$s: cadolp" 1
done

# The sample jobs collide (the samples' geometry, not the check): the
# first contact, its line and bodies; the same jobs pass without checks.
# paper: MOVJ to the approach of bend 2 sweeps the formed lip through die T2.
# minimal: the B pose on the rising flange puts the forearm over the upper beam.
for c in "paper 120 part 1 flange 2 and die T2 collide in STEP 3" \
         "minimal 61 forearm and upper[ _]beam come within"; do
    set -- $c; s=$1; line=$2; shift 2; want="$*"
    "$E" --json --collisions --cell samples/$s/frames.json "$T/$s.jbi" > "$T/$s.json" 2> "$T/$s.err"
    t_check "$s: exit 1 on the collision" $([ $? -eq 1 ]; echo $?)
    [ "$(jget "$T/$s.json" alarms.0.code)" = A_COLLISION ]; t_check "$s: A_COLLISION" $?
    [ "$(jget "$T/$s.json" alarms.0.line)" = "$line" ]; t_check "$s: on line $line" $?
    jget "$T/$s.json" alarms.0.message | grep -q "^$want"; t_check "$s: '$want'" $?
    grep -q "^$T/$s.jbi:$line:1: alarm\[A_COLLISION\]: $want" "$T/$s.err"
    t_check "$s: the alarm line on stderr" $?
    "$E" -q --no-collisions --cell samples/$s/frames.json "$T/$s.jbi"
    t_check "$s: --no-collisions runs to the end" $?
done

# --all-collisions runs on and lists every contact; the first is the alarm
"$E" --json --all-collisions --cell samples/paper/frames.json "$T/paper.jbi" > "$T/all.json" 2> /dev/null
t_check "all: exit 1" $([ $? -eq 1 ]; echo $?)
python3 - "$T/all.json" "$T/paper.json" <<'EOF'
import json, sys
a = json.load(open(sys.argv[1])); f = json.load(open(sys.argv[2]))
cs = a["collisions"]
assert len(cs) > 10, len(cs)
assert a["alarms"][0]["code"] == "A_COLLISION"
assert cs[0]["bodies"] == f["collisions"][0]["bodies"] or cs[0]["time_s"] <= f["collisions"][0]["time_s"]
assert all(x["time_s"] <= y["time_s"] for x, y in zip(cs, cs[1:])), "contacts in time order"
assert all(c["depth_max_mm"] >= c["depth_mm"] for c in cs)
assert any(c["bodies"] == ["forearm", "upper beam"] for c in cs)
assert a["steps"][-1]["name"] == "STEP 8", "ran to the end"
assert f["collisions"][0]["line"] == 120
EOF
t_check "all: every contact listed, in time order, the run went to the end" $?
"$E" --json --no-collisions --cell samples/paper/frames.json "$T/paper.jbi" > "$T/off.json"
[ "$(jget "$T/off.json" collisions)" = None ]; t_check "--no-collisions: collisions null" $?
"$E" -q --no-collisions --all-collisions "$T/paper.jbi" 2> /dev/null
t_check "--no-collisions with --all-collisions: exit 2" $([ $? -eq 2 ]; echo $?)

# An obstacle moved into the path of the minimal job's first move (line
# 37, MOVJ from home): the gripper hits it there; behind the press it does not.
for y in 484.0 -1500; do
    python3 - samples/minimal/frames.json "$T/pillar.json" $y <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
d["cell"].setdefault("obstacles", []).append(
    {"name": "pillar", "box": {"size": [80, 80, 80], "pose": [-489.7, float(sys.argv[3]), 1303.7, 0, 0, 0]}})
json.dump(d, open(sys.argv[2], "w"))
EOF
    "$E" --json --collisions --cell "$T/pillar.json" "$T/minimal.jbi" > "$T/pillar.out" 2> /dev/null
    l=$(jget "$T/pillar.out" alarms.0.line); m=$(jget "$T/pillar.out" alarms.0.message)
    if [ $y = 484.0 ]; then
        [ "$l" = 37 ]; t_check "pillar: alarm on line 37 (got $l)" $?
        echo "$m" | grep -q "^gripper and pillar "; t_check "pillar: gripper and pillar ($m)" $?
    else
        [ "$l" = 61 ]; t_check "pillar out of the path: the sample's own first contact (got $l)" $?
    fi
done

# Cylinders and capsules: a vertical post (capsule) and a horizontal bar
# (cylinder along A's x) at the same place collide with the gripper on line 37
for sh in '"capsule": {"radius": 40, "length": 300, "pose": [-489.7, 484.0, 1303.7, 0, 0, 0]}' \
          '"cylinder": {"radius": 40, "length": 300, "pose": [-489.7, 484.0, 1303.7, 0, 90, 0]}'; do
    python3 - samples/minimal/frames.json "$T/post.json" "$sh" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
d["cell"].setdefault("obstacles", []).append(json.loads('{"name": "post", ' + sys.argv[3] + '}'))
json.dump(d, open(sys.argv[2], "w"))
EOF
    "$E" --json --collisions --cell "$T/post.json" "$T/minimal.jbi" > "$T/post.out" 2> /dev/null
    m=$(jget "$T/post.out" alarms.0.message); l=$(jget "$T/post.out" alarms.0.line)
    [ "$l" = 37 ] && echo "$m" | grep -q "^gripper and post "; t_check "${sh%%:*} obstacle: line 37, gripper and post ($l: $m)" $?
done
printf '{"obstacles": [{"name": "a", "box": {"size": [1,1,1], "pose": [0,0,0,0,0,0]}, "capsule": {"radius": 1, "length": 1, "pose": [0,0,0,0,0,0]}}]}\n' > "$T/bad3.json"
"$E" -q --collisions --cell "$T/bad3.json" "$T/paper.jbi" 2> "$T/bad3.err"
grep -q 'bad3.json:1:[0-9]*: error: obstacles\[0\]: give one of "box", "cylinder", "capsule" (not several)' "$T/bad3.err"
t_check "two shapes in one obstacle" $?
printf '{"obstacles": [{"name": "a", "cylinder": {"radius": 0, "length": 1, "pose": [0,0,0,0,0,0]}}]}\n' > "$T/bad4.json"
"$E" -q --cell "$T/bad4.json" "$T/paper.jbi" 2> "$T/bad4.err"
grep -q 'error: obstacles\[0\].cylinder: radius 0 must be > 0' "$T/bad4.err"; t_check "cylinder radius 0" $?

# Bad collision keys: file:line:col errors, exit 2
printf '{"gripper": {"body": {"box": [60, 0, 150]}}, "collision": {"padding": -1}}\n' > "$T/bad.json"
"$E" -q --cell "$T/bad.json" "$T/paper.jbi" 2> "$T/bad.err"
t_check "bad keys: exit 2" $([ $? -eq 2 ]; echo $?)
grep -q "gripper.body.box: size 2 must be in (0, 1e7\] mm (got 0)" "$T/bad.err"; t_check "bad gripper box" $?
grep -q "collision.padding: -1 is outside \[0, 100\] mm" "$T/bad.err"; t_check "bad padding" $?
printf '{"obstacles": [{"name": "a", "box": {"size": [1,1,1], "pose": [0,0,0,0,0,0]}, "moves": "up"}]}\n' > "$T/bad2.json"
"$E" -q --cell "$T/bad2.json" "$T/paper.jbi" 2> "$T/bad2.err"
grep -q 'bad2.json:1:[0-9]*: error: obstacles\[0\].moves: expected "ram" or "fixed", got "up"' "$T/bad2.err"
t_check "bad moves" $?

t_end
