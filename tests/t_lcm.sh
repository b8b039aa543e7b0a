#!/bin/sh
# t_lcm.sh BUILD - nx100emu and the pressbrake node on the LCM cell bus, as
# separate processes, inside a private network namespace (unshare -n: only
# lo, the multicast route on lo, ttl=0; nothing can leave the namespace).
#
# 1. The paper sample with the press over LCM (paced with --rate) gives the
#    same trace and report, byte for byte, as the in-process press; also
#    at full speed with the node
#    losing every 4th answer, and while a second publisher floods the bus
#    with its own channel, garbage and other runs' messages on ours (those
#    are ignored and counted by both nodes).
# 2. lcm-logger records the run; the log decodes with the Python lcm
#    package and lcm-gen -p types (not our C code) and shows the same IO
#    edges as the trace and the report's timeline; the Python monitor
#    example prints the same timeline live.
# 3. No press node: alarm A_PRESS_TIMEOUT within the timeout. The node
#    killed mid-cycle (--rate 2): alarm, the emulator exits cleanly; a
#    restarted node and a restarted job complete.
# The namespace needs root (CI runs as root); without it the test fails.
. "$(dirname "$0")/lib.sh"
B=$(cd "$B" && pwd)
top=$(cd "$(dirname "$0")/.." && pwd)

if [ -z "$CADOLP_IN_NETNS" ]; then
    if ! unshare -n true 2>/dev/null; then
        echo "FAILED: t_lcm.sh needs 'unshare -n' (a private network namespace; run as root)" >&2
        t_check unshare_n 1
        t_end; exit
    fi
    rm -rf "$T"
    CADOLP_IN_NETNS=1 exec unshare -n sh "$0" "$@"
fi
ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo
t_check netns_route $?
U='udpm://239.255.76.67:7667?ttl=0'
t_check_rc() { [ "$2" -eq "$3" ]; t_check "$1" $?; }

# The Python lcm package: scripts/deps.sh puts it in .venv (PyPI lcm 1.5.3).
PY=${CADOLP_PY:-}
[ -z "$PY" ] && [ -x "$top/.venv/bin/python" ] && PY=$top/.venv/bin/python
[ -z "$PY" ] && PY=python3
if ! "$PY" -c 'import lcm' 2>/dev/null; then
    echo "FAILED: no Python lcm package for $PY (sh scripts/deps.sh installs it in .venv)" >&2
    t_check python_lcm 1
fi
GENPY=$B/gen/py
[ -f "$GENPY/cellbus/__init__.py" ] || GENPY=$top/build/gen/py
LOGGER=/usr/bin/lcm-logger

cd "$T" || exit 3
"$B/cadolp" -o job.jbi < "$top/samples/paper/frames.json" 2>/dev/null
t_check gen $?

# the reference: the in-process press
"$B/nx100emu" --trace in.csv job.jbi > in.txt 2>/dev/null
t_check inproc_ok $?
"$B/nx100emu" --json job.jbi > in.json 2>/dev/null
n_rows=$(wc -l < in.csv)
[ "$n_rows" -gt 40000 ]; t_check trace_rows $?

# node: start, wait until it is up (its first log line)
start_node() {
    "$B/pressbrake" --lcm "$U" --cell job.cell.json "$@" 2> node.err &
    NODE=$!
    i=0; while ! grep -q serving node.err 2>/dev/null && [ $i -lt 100 ]; do sleep 0.05; i=$((i+1)); done
}
stop_node() { kill -INT "$NODE" 2>/dev/null; wait "$NODE"; }
# wait_for FILE TEXT: until a helper said it listens (at most 10 s)
wait_for() { i=0; while ! grep -q "$2" "$1" 2>/dev/null && [ $i -lt 200 ]; do sleep 0.05; i=$((i+1)); done; }

# ---- 1. same trace over LCM, with the logger recording
start_node
$LOGGER --lcm-url="$U" -f run.lcmlog > logger.out 2>&1 &
LOG=$!
PYTHONPATH=$GENPY "$PY" "$top/samples/lcm/monitor.py" "$U" > monitor.txt 2> monitor.err &
MON=$!
wait_for logger.out "Opening log file"
wait_for monitor.err "monitor: listening"
sleep 0.2
# paced (--rate 40: 4.4 s of wall time): lcm-logger 1.3.1 listens with LCM's
# default queue of 30 messages, which a stall of the machine overruns at
# full speed (the emulator's own queues are unlimited)
"$B/nx100emu" --lcm "$U" --press lcm --rate 40 --state-rate 2 --trace lcm.csv job.jbi > lcm.txt 2> lcm.err
t_check lcm_ok $?
# the monitor ends by itself at the final robot state (the last message)
i=0; while kill -0 $MON 2>/dev/null && [ $i -lt 100 ]; do sleep 0.05; i=$((i+1)); done
kill $MON 2>/dev/null; wait $MON
sleep 0.2
kill -INT $LOG; wait $LOG
stop_node
t_check node_exit_0 $?
cmp -s in.csv lcm.csv; t_check same_trace $?
cmp -s in.txt lcm.txt; t_check same_report $?
grep -q "ignored 0 malformed and" lcm.err; t_check emu_nothing_malformed $?
rt=$(sed -n 's/.*sent, \([0-9]*\) press round trips.*/\1/p' lcm.err)
[ -n "$rt" ] && [ "$rt" -gt 40 ] && [ "$rt" -lt "$((n_rows / 50))" ]; t_check few_round_trips $?

# ---- 2. the log, decoded in Python: the IO edges of the trace
"$PY" "$top/tests/lcm_log.py" "$GENPY" run.lcmlog > log.txt 2> log.err
t_check py_decode $?
grep -q "^gaps 0$" log.txt; t_check log_no_gaps $?
grep -q "^undecodable 0$" log.txt; t_check log_decodes $?
grep -q "NX100_STATE=" log.txt && grep -q "PRESS_CMD=" log.txt && grep -q "PRESS_STATE=" log.txt
t_check log_channels $?
# edges from the trace: every change of an IO column between two rows,
# against the log's edges (same signal and value, time inside that tick)
"$PY" - in.csv log.txt in.json > edges.txt <<'EOF'
import csv, json, sys
rows = list(csv.reader(open(sys.argv[1])))
head = rows[0]
cols = head[15:27]
edges = []
for a, b in zip(rows[1:], rows[2:]):
    for k, name in enumerate(cols):
        if a[15 + k] != b[15 + k]:
            edges.append((name, int(b[15 + k]), float(a[0]), float(b[0])))
log = [l.split() for l in open(sys.argv[2]) if l.startswith("io ")]
mapped = [l for l in log if l[5] != "-"]
# the log has every edge (also those inside one tick that cancel out);
# the trace shows the net change per tick: match each trace edge with the
# log's last edge of that signal inside its tick
bad = 0
for name, v, t0, t1 in edges:
    inside = [l for l in mapped if l[5] == name and t0 - 1e-9 < float(l[2]) <= t1 + 1e-9]
    if not inside or int(inside[-1][6]) != v:
        bad += 1
tl = json.load(open(sys.argv[3]))["timeline"]
same = len(tl) == len(log) and all(
    abs(e["time_s"] - float(l[2])) < 1e-6 and e["line"] == int(l[3]) and e["signal"] == l[4]
    and e["value"] == int(l[6]) for e, l in zip(tl, log))
print("trace_edges %d log_edges %d unmatched %d timeline_same %d" % (len(edges), len(log), bad, same))
EOF
grep -q " unmatched 0 timeline_same 1$" edges.txt; t_check log_edges_are_trace_edges $?
ne=$(sed -n 's/^trace_edges \([0-9]*\).*/\1/p' edges.txt)
[ -n "$ne" ] && [ "$ne" -gt 100 ]; t_check trace_edges_count $?
# the monitor printed the same timeline live
nm=$(grep -c ' O[NF]F*$' monitor.txt)
nl=$(grep -c '^io ' log.txt)
[ "$nm" -eq "$nl" ] && [ "$nl" -gt 100 ]; t_check monitor_timeline $?
awk '{print $1, $2, $3, $5}' monitor.txt | head -3 > mon3.txt
awk '$1 == "io" {printf "%.3f %s %s %s\n", $3, $4, $5, ($7 == 1 ? "ON" : "OFF")}' log.txt | head -3 > log3.txt
awk '{printf "%.3f %s %s %s\n", $1, $2, $3, $4}' mon3.txt | cmp -s - log3.txt; t_check monitor_lines $?

# ---- 1b. lost answers (every 4th) and a flooding second publisher
start_node --drop 4
"$PY" "$top/tests/lcm_flood.py" "$GENPY" "$U" 2 > flood.txt 2> flood.err &
FLOOD=$!
wait_for flood.err "flood started"
"$B/nx100emu" --lcm "$U" --press lcm --trace flood.csv job.jbi > flood_rep.txt 2> flood_emu.err
t_check flood_ok $?
wait $FLOOD
stop_node
cmp -s in.csv flood.csv; t_check same_trace_flood_drop $?
cmp -s in.txt flood_rep.txt; t_check same_report_flood_drop $?
grep -q "flood sent" flood.txt; t_check flood_ran $?
res=$(sed -n 's/.* \([0-9]*\) resent;.*/\1/p' flood_emu.err)
[ -n "$res" ] && [ "$res" -gt 10 ]; t_check emu_resent $?
em=$(sed -n 's/.*ignored \([0-9]*\) malformed and \([0-9]*\) foreign.*/\1 \2/p' flood_emu.err)
set -- $em
[ "${1:-0}" -gt 0 ] && [ "${2:-0}" -gt 0 ]; t_check emu_counted_foreign $?
nm_=$(sed -n 's/.*ignored \([0-9]*\) malformed and \([0-9]*\) foreign.*/\1 \2/p' node.err)
set -- $nm_
[ "${1:-0}" -gt 0 ] && [ "${2:-0}" -gt 0 ]; t_check node_counted_foreign $?

# ---- 3. no node: alarm within the timeout, exit 1
"$B/nx100emu" --lcm "$U" --press lcm --press-timeout 0.5 -q job.jbi 2> nonode.err
t_check_rc nonode_exit_1 $? 1
grep -q 'alarm\[A_PRESS_TIMEOUT\]: the press-brake node did not answer within 0.5 s (last output: none yet; command 1 at t=0.000 s)' nonode.err
t_check nonode_alarm $?

# node killed mid-cycle, paced at 2 x wall time: the first stroke starts
# at 5.8 s virtual, the kill comes at 7 s virtual
start_node
"$B/nx100emu" --lcm "$U" --press lcm --rate 2 --press-timeout 0.5 --json job.jbi > kill.json 2> kill.err &
EMU=$!
sleep 3.5
kill -KILL "$NODE"; wait "$NODE" 2>/dev/null
wait $EMU
t_check_rc killed_exit_1 $? 1
grep -q 'alarm\[A_PRESS_TIMEOUT\]: the press-brake node did not answer within 0.5 s (last output: ' kill.err
t_check killed_alarm $?
grep -q '"result": *"alarm"' kill.json; t_check killed_json $?
# restarted node, restarted job: complete, same trace
start_node
"$B/nx100emu" --lcm "$U" --press lcm --trace again.csv job.jbi > again.txt 2> again.err
t_check restarted_ok $?
# --json (idle ticks skipped: no trace): the same but for the count of
# skipped ticks, which follows the rounding of the press's next event
"$B/nx100emu" --lcm "$U" --press lcm --json job.jbi > again.json 2> /dev/null
t_check restarted_json_ok $?
stop_node
cmp -s in.csv again.csv; t_check restarted_same_trace $?
sed 's/"ticks_skipped": [0-9]*//' in.json > in_j.txt
sed 's/"ticks_skipped": [0-9]*//' again.json > again_j.txt
cmp -s in_j.txt again_j.txt; t_check same_json $?

# ---- 4. a cell of our own: the minimal sample's part with a slow press
# (work speed 2 mm/s, back gauge 1.5 s, decompression 0.7 s) and its own IO
# map; same trace over the bus. A node with another cell, and one in
# manual mode, are alarms that name why.
"$PY" - "$top/samples/minimal/frames.json" own.json <<'EOF2'
import json, sys
d = json.load(open(sys.argv[1]))
c = d["cell"]
c["press"].update({"udp_open": 120.0, "mute": 8.0, "fast_speed": 100.0, "work_speed": 2.0,
                   "return_speed": 130.0, "decompress_time": 0.7, "gauge_time": 1.5})
c["io"] = {"gripper": "OT#(9)", "beam_down": "OT#(10)", "beam_up": "OT#(11)",
           "reset_cp": "OT#(12)", "reset_eob": "OT#(13)", "change_step": "OT#(14)",
           "clamped": "IN#(21)", "vacuum_ok": "IN#(22)", "press_auto": "IN#(23)",
           "udp": "IN#(24)", "end_bend": "IN#(25)", "gauge_ok": "IN#(26)"}
c["process"].update({"job": "OWNLCM"})
json.dump(d, open(sys.argv[2], "w"), indent=1)
EOF2
"$B/cadolp" -o OWNLCM.JBI own.json 2>/dev/null; t_check own_gen $?
"$B/nx100emu" --trace own_in.csv OWNLCM.JBI > own_in.txt 2>/dev/null; t_check own_inproc_ok $?
"$B/pressbrake" --lcm "$U" --cell OWNLCM.cell.json 2> node.err &
NODE=$!
i=0; while ! grep -q serving node.err 2>/dev/null && [ $i -lt 100 ]; do sleep 0.05; i=$((i+1)); done
"$B/nx100emu" --lcm "$U" --press lcm --trace own_lcm.csv OWNLCM.JBI > own_lcm.txt 2>/dev/null
t_check own_lcm_ok $?
"$B/nx100emu" --lcm "$U" --press lcm -q job.jbi 2> other.err
t_check_rc other_cell_exit_1 $? 1
stop_node
cmp -s own_in.csv own_lcm.csv; t_check own_same_trace $?
cmp -s own_in.txt own_lcm.txt; t_check own_same_report $?
grep -q 'press  *slow closing' own_in.txt || grep -q 'slow closing' own_in.csv; t_check own_slow_closing $?
grep -q 'alarm\[A_PRESS_CELL\]: the press-brake node runs cell [0-9a-f]\{16\}, the emulator.s cell is [0-9a-f]\{16\}: start pressbrake with the job.s cell' other.err
t_check other_cell_alarm $?
start_node --manual
"$B/nx100emu" --lcm "$U" --press lcm -q job.jbi 2> manual.err
t_check_rc manual_exit_1 $? 1
stop_node
grep -q 'alarm\[A_PRESS_AUTO\]: beam down requested, press not in automatic' manual.err
t_check manual_alarm $?

# bad use: --press lcm without a bus, a cell without a press, no cell
"$B/nx100emu" --press lcm job.jbi 2> e1.err; t_check_rc press_needs_lcm $? 2
grep -q "^nx100emu: error: --press lcm needs --lcm URL" e1.err; t_check press_needs_lcm_msg $?
"$B/pressbrake" --lcm "$U" 2> e2.err; t_check_rc node_needs_cell $? 2
t_end
