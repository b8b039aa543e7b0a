#!/bin/sh
# t_gen_cell.sh - a cell of our own against both programs: a 2 x 2 pallet
# turned 90 degrees against the assembly (the pitches run along its own
# axes: read in assembly axes, the second row would lie out of reach), a
# slow press (work_speed 0.5 mm/s: 20 s from the mute point to clamping),
# its own IO map. Moving and turning the whole assembly gives the same job
# byte for byte; the WAIT timeouts are the press model's durations with
# the margin, and agree with what nx100emu measures; the pallet pitch and
# wait_timeout errors, exactly.
. "$(dirname "$0")/lib.sh"
# Without the collision checks: the joint move from the press to the
# turned pallet swings the formed flange under the punch (the verification
# refuses the job, as it should); these tests are about the frames, the
# pallet pattern and the WAIT timeouts.
printf '#!/bin/sh\nexec "%s" --no-collisions "$@"\n' "$B/cadolp" > "$T/cadolp"
printf '#!/bin/sh\nexec "%s" --no-collisions "$@"\n' "$B/nx100emu" > "$T/nx100emu"
chmod +x "$T/cadolp" "$T/nx100emu"
C="$T/cadolp"
E="$T/nx100emu"
DATE="2026/12/12 10:30"
unset SOURCE_DATE_EPOCH

# own.json: the one-bend part of samples/minimal in a cell of our own;
# turned.json: the same cell turned 35 degrees about z and moved by
# (123.4, -250, 40) mm, every frame, obstacle and the ladder with it.
# Further variants for the error cases.
python3 - samples/minimal/frames.json "$T" <<'PY'
import copy, json, math, sys
src, out = sys.argv[1], sys.argv[2]
d = json.load(open(src))
CM = 10.0                                    # the export is in cm


def mat(m):                                  # 16 row-major -> (R, p) in cm
    return [m[0:3], m[4:7], m[8:11]], [m[3], m[7], m[11]]


def unmat(r, p):
    return r[0] + [p[0]] + r[1] + [p[1]] + r[2] + [p[2]] + [0, 0, 0, 1]


def mul(a, b):
    ra, pa = a
    rb, pb = b
    r = [[sum(ra[i][k] * rb[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    p = [sum(ra[i][k] * pb[k] for k in range(3)) + pa[i] for i in range(3)]
    return r, p


def inv(a):
    r, p = a
    rt = [[r[j][i] for j in range(3)] for i in range(3)]
    return rt, [-sum(rt[i][k] * p[k] for k in range(3)) for i in range(3)]


def rotz(deg, p):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]], list(p)


fr = {f["name"]: f for f in d["frames"]}
# the pallet turned 90 degrees (its x along assembly y), the place moved with it
old = mat(fr["pallet:1"]["matrix"])
new = rotz(90, [80.0, 45.0, 90.0])
fr["pallet:1"]["matrix"] = unmat(*new)
fr["step_3:1"]["matrix"] = unmat(*mul(new, mul(inv(old), mat(fr["step_3:1"]["matrix"]))))
c = d["cell"]
c["press"].update({"udp_open": 150.0, "mute": 10.0, "fast_speed": 120.0, "work_speed": 0.5,
                   "return_speed": 150.0, "decompress_time": 0.3, "gauge_time": 1.0})
c["gripper"] = {"grip_time": 0.4, "release_time": 0.25, "reach": 5.0}
c["io"] = {"gripper": "OT#(9)", "beam_down": "OT#(10)", "beam_up": "OT#(11)",
           "reset_cp": "OT#(12)", "reset_eob": "OT#(13)", "change_step": "OT#(14)",
           "clamped": "IN#(21)", "vacuum_ok": "IN#(22)", "press_auto": "IN#(23)",
           "udp": "IN#(24)", "end_bend": "IN#(25)", "gauge_ok": "IN#(26)"}
c["part"]["batch"] = 4
# rows along the pallet's x (assembly y), columns along its y (assembly -x);
# the formed part is 600 x 200 x 70 mm on it
c["pallet"].update({"rows": 2, "cols": 2, "layers": 1, "pitch": [620.0, 230.0, 0.0]})
for o in c["obstacles"]:
    if o["name"] == "pallet":                # under the four places
        o["box"] = {"size": [500.0, 1300.0, 900.0], "pose": [685.0, 810.0, 450.0, 0, 0, 0]}
c["process"].update({"job": "OWNCELL", "comment": "TURNED PALLET SLOW PRESS"})
json.dump(d, open(out + "/own.json", "w"), indent=1)

# the whole assembly turned and moved: frames and work points (cm, the
# work points are assembly points), obstacles (mm), the ladder's pbh
def turned(name, dz):
    T = rotz(35.0, [12.34, -25.0, dz / CM])
    t = copy.deepcopy(d)
    for f in t["frames"]:
        f["matrix"] = unmat(*mul(T, mat(f["matrix"])))
        if "workpoint" in f:
            f["workpoint"] = mul(T, ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], f["workpoint"]))[1]
    for o in t["cell"]["obstacles"]:
        b = o["box"]["pose"]
        p = mul(T, ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [b[0] / CM, b[1] / CM, b[2] / CM]))[1]
        o["box"]["pose"] = [p[0] * CM, p[1] * CM, p[2] * CM, b[3], b[4], b[5] + 35.0]
    t["cell"]["press"]["ladder"]["pbh"] += dz
    json.dump(t, open(out + "/" + name + ".json", "w"), indent=1)


turned("turned", 40.0)
# turned and moved in the plane only, for the emulator (which puts the die
# top at pbh above the press frame's origin, not at assembly z = pbh)
turned("turned_xy", 0.0)


def variant(name, **kw):
    v = copy.deepcopy(d)
    for path, val in kw.items():
        node = v["cell"]
        keys = path.split("__")
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = val
    json.dump(v, open(out + "/" + name + ".json", "w"), indent=1)


variant("short", process__wait_timeout=10.0)
variant("long_enough", process__wait_timeout=21.15)
variant("zero_pitch", pallet__pitch=[0.0, 230.0, 0.0])
variant("small_pitch", pallet__pitch=[620.0, 150.0, 0.0])
PY
t_check "the own cells are written" "$?"

# ---- the job, and the same job from the turned and moved assembly ----
"$C" --date "$DATE" "$T/own.json" > "$T/own.jbi" 2> "$T/own.err"
t_check "own cell generates" "$?"
[ -s "$T/own.err" ] && head -3 "$T/own.err" >&2
"$C" --date "$DATE" "$T/turned.json" > "$T/turned.jbi" 2> "$T/turned.err"
t_check "turned cell generates" "$?"
[ -s "$T/turned.err" ] && head -3 "$T/turned.err" >&2
ok "turned and moved assembly: the same job byte for byte" cmp "$T/own.jbi" "$T/turned.jbi"
"$C" --date "$DATE" "$T/turned_xy.json" > "$T/turned_xy.jbi" 2> "$T/turned_xy.err"
t_check "assembly turned in the plane generates" "$?"
ok "turned in the plane: the same job byte for byte" cmp "$T/own.jbi" "$T/turned_xy.jbi"
ok "the job walks the 2 x 2 pattern" grep -q '^JUMP \*PLNEXT IF I001<2' "$T/own.jbi"
# the row pitch along the pallet's x is assembly +y, which the robot frame
# (robot_base turned -90 degrees) sees as -x; the column pitch along the
# pallet's y is assembly -x, robot -y
ok "row pitch along the pallet frame's x" grep -q '^P[0-9]*=-620.000,0.000,0.000,0.00,0.00,0.00' "$T/own.jbi"
ok "column pitch along the pallet frame's y" grep -q '^P[0-9]*=0.000,-230.000,0.000,0.00,0.00,0.00' "$T/own.jbi"

# ---- both run on nx100emu to the end: four parts on the pallet, no WAIT times out ----
for v in own turned_xy; do
    "$E" --json --cell "$T/$v.json" "$T/$v.jbi" > "$T/$v.emu.json" 2> "$T/$v.emu.err"
    t_check "$v: nx100emu runs the job without an alarm" "$?"
    grep -q A_WAIT_TIMEOUT "$T/$v.emu.json" "$T/$v.emu.err"
    t_check "$v: no A_WAIT_TIMEOUT" "$([ $? -ne 0 ]; echo $?)"
done

# ---- the generator's timeouts against the durations nx100emu measures ----
# For every WAIT the emulator saw end (the input's ON edge while the WAIT
# line runs), the duration since the output that started it, D, must give
# the job's T= by the margin of doc/generator.md 5.6: T = 1.5 D + 1.0 s
# rounded up to 0.01 (D to a 4 ms tick).
python3 - "$T/own.jbi" "$T/own.emu.json" > "$T/cmp.out" <<'PY'
import json, math, sys
lines = open(sys.argv[1], newline="").read().split("\r\n")
rep = json.load(open(sys.argv[2]))
start = {"clamped": "beam_down", "end_bend": "reset_cp", "udp": "reset_eob",
         "gauge_ok": "change_step", "vacuum_ok": "gripper"}
model = {"clamped": (150 - 12) / 120.0 + 10 / 0.5, "end_bend": 8 / 0.5,
         "udp": 0.3 + 156 / 150.0, "gauge_ok": 1.0, "vacuum_ok": 0.4}
last_on = {}
seen = {}
bad = 0
for e in rep["timeline"]:
    if e["value"] == 1:
        last_on[e["name"]] = e["time_s"]
    n = e["name"]
    if n in start and e["value"] == 1 and e["line"] > 0:
        text = lines[e["line"] - 1]
        if not text.startswith("WAIT "):
            continue
        tj = float(text.split("T=")[1])
        dur = e["time_s"] - last_on[start[n]]
        want = math.ceil((1.5 * dur + 1.0) * 100 - 1e-6) / 100
        if abs(tj - want) > 0.02 or abs(dur - model[n]) > 0.005 or not dur < tj:
            print("mismatch %s line %d: T=%.2f, emulated %.3f s, model %.3f s" % (n, e["line"], tj, dur, model[n]))
            bad += 1
        seen[n] = seen.get(n, 0) + 1
print("seen", " ".join("%s=%d" % kv for kv in sorted(seen.items())))
sys.exit(1 if bad or any(seen.get(k, 0) < 4 for k in ("clamped", "end_bend", "udp", "vacuum_ok")) else 0)
PY
t_check "T= of every WAIT = the margin on the emulated duration (and the emulated = the model)" "$?"
grep "mismatch" "$T/cmp.out" | head -3 >&2
grep -q "^seen clamped=4 end_bend=4 .*udp=4 vacuum_ok=8" "$T/cmp.out"
t_check "the emulator saw every CLAMPED, END_BEND, UDP and VACUUM_OK WAIT end" "$?"
# the slow closing: 1.15 s fast + 20 s slow = 21.15 s -> T = 32.73 s
ok "CLAMPED waits 1.5 x 21.15 + 1 s" grep -q '^WAIT IN#(21)=ON T=32.73' "$T/own.jbi"
ok "END_BEND waits 1.5 x 16 + 1 s" grep -q '^WAIT IN#(25)=ON T=25.00' "$T/own.jbi"
ok "VACUUM_OK waits 1.5 x 0.4 + 1 s" grep -q '^WAIT IN#(22)=ON T=1.60' "$T/own.jbi"

# ---- a process.wait_timeout shorter than the press needs ----
"$C" --date "$DATE" "$T/short.json" > "$T/short.jbi" 2> "$T/short.err"; rc=$?
t_check "wait_timeout 10 s on the slow press: exit 2" "$([ $rc -eq 2 ]; echo $?)"
ok "wait_timeout error: nothing on stdout" test ! -s "$T/short.jbi"
printf '%s\n' "$T/short.json: error: process.wait_timeout: 10 s is shorter than the 21.15 s the press needs at step_2A:1 from beam down to the clamping point (138.0 mm at press.fast_speed 120 mm/s, 10.0 mm at press.work_speed 0.5 mm/s)" > "$T/short.want"
ok "wait_timeout error text" cmp "$T/short.want" "$T/short.err"
"$C" --date "$DATE" "$T/long_enough.json" > "$T/long.jbi" 2> "$T/long.err"
t_check "wait_timeout equal to the longest wait generates" "$?"
ok "every WAIT then has the given T=" sh -c "! tr -d '\r' < '$T/long.jbi' | grep '^WAIT' | grep -qv 'T=21.15\$'"

# ---- pallet pitch: zero in a dimension with two places, smaller than the part ----
"$C" --date "$DATE" "$T/zero_pitch.json" > /dev/null 2> "$T/zero.err"; rc=$?
t_check "zero pitch: exit 2" "$([ $rc -eq 2 ]; echo $?)"
col=$(python3 -c "import sys; s=open(sys.argv[1]).read(); i=s.index('[', s.index('\"pitch\"')); l=s.count(chr(10),0,i)+1; print('%d:%d' % (l, i-s.rfind(chr(10),0,i)))" "$T/zero_pitch.json")
printf '%s\n' "$T/zero_pitch.json:$col: error: pallet.pitch: pitch[0] is 0 but pallet.rows is 2 (the step along the pallet frame's x)" > "$T/zero.want"
ok "zero pitch error text" cmp "$T/zero.want" "$T/zero.err"
"$C" --date "$DATE" "$T/small_pitch.json" > /dev/null 2> "$T/small.err"; rc=$?
t_check "small pitch: exit 2" "$([ $rc -eq 2 ]; echo $?)"
loc=$(python3 -c "import sys; s=open(sys.argv[1]).read(); i=s.index('{', s.index('\"step_3:1\"')-20); i=s.rindex('{',0,s.index('\"step_3:1\"')); l=s.count(chr(10),0,i)+1; print('%d:%d' % (l, i-s.rfind(chr(10),0,i)))" "$T/small_pitch.json")
printf '%s\n' "$T/small_pitch.json:$loc: error: step_3:1: pallet.pitch[1] = 150 mm (cols, along the pallet's y) is smaller than the formed part's extent of 200.0 mm along the pallet's y" > "$T/small.want"
ok "small pitch error text" cmp "$T/small.want" "$T/small.err"

t_end
