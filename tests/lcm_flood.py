#!/usr/bin/env python3
"""lcm_flood.py GENPY URL SECONDS - a second publisher on the cell bus:
for SECONDS it floods an unrelated channel, and puts garbage and
well-formed messages of other runs on our channels (PRESS_CMD,
PRESS_STATE). Prints how many it sent."""
import sys
import time

import lcm

sys.path.insert(0, sys.argv[1])
from cellbus import press_cmd_t, press_state_t  # noqa: E402

lc = lcm.LCM(sys.argv[2])
end = time.monotonic() + float(sys.argv[3])
st = press_state_t()
st.run, st.seq, st.t, st.code, st.msg = 12345, 1, 0.0, "", ""
cmd = press_cmd_t()
cmd.run, cmd.seq, cmd.t, cmd.dt = 54321, 7, 1.0, 0.004   # a run the node does not know
n = 0
print("flood started", file=sys.stderr, flush=True)
while time.monotonic() < end:
    for _ in range(50):
        lc.publish("FLOOD", b"x" * 200)
        n += 1
    lc.publish("PRESS_STATE", b"\x01\x02garbage")
    lc.publish("PRESS_CMD", b"\xffnot a command")
    st.seq += 1
    lc.publish("PRESS_STATE", st.encode())
    lc.publish("PRESS_CMD", cmd.encode())
    n += 4
    time.sleep(0.0005)
print("flood sent %d" % n)
