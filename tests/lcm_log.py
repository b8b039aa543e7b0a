#!/usr/bin/env python3
"""lcm_log.py GENPY LOG - decode an lcm-logger log of an nx100emu run with
the Python lcm package and the lcm-gen -p types (GENPY: build/gen/py), not
with our C code. Prints one line per IO edge, in seq order:

    io SEQ T LINE IN#(n)|OT#(n) NAME VALUE

then 'alarm T LINE CODE', then 'channels NAME=COUNT ...' and
'gaps N' (IO sequence numbers missing from the log)."""
import sys

import lcm

sys.path.insert(0, sys.argv[1])
from cellbus import alarm_t, io_t, press_cmd_t, press_state_t, robot_state_t  # noqa: E402

TYPES = {"NX100_IO": io_t, "NX100_ALARM": alarm_t, "NX100_STATE": robot_state_t,
         "PRESS_CMD": press_cmd_t, "PRESS_STATE": press_state_t}

ios, alarms, counts, bad = {}, [], {}, 0
for ev in lcm.EventLog(sys.argv[2], "r"):
    counts[ev.channel] = counts.get(ev.channel, 0) + 1
    t = TYPES.get(ev.channel)
    if t is None:
        continue
    try:
        m = t.decode(ev.data)
    except ValueError:
        bad += 1                      # a foreign message on our channel
        continue
    if t is io_t:
        ios[m.seq] = m
    elif t is alarm_t:
        alarms.append(m)
for s in sorted(ios):
    m = ios[s]
    sig = ("IN#(%d)" if m.kind == io_t.KIND_IN else "OT#(%d)") % m.n
    print("io %d %.6f %d %s %s %d" % (m.seq, m.t, m.line, sig, m.name or "-", m.value))
for a in alarms:
    print("alarm %.3f %d %s" % (a.t, a.line, a.code))
print("channels " + " ".join("%s=%d" % kv for kv in sorted(counts.items())))
print("undecodable %d" % bad)
print("gaps %d" % ((max(ios) - len(ios)) if ios else 0))
