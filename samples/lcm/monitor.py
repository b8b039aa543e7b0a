#!/usr/bin/env python3
"""monitor.py [URL] - print the IO timeline of an nx100emu run live from
the LCM cell bus (doc/lcm.md), and its alarms. Needs the Python lcm
package and the types that `make` generates with lcm-gen -p:

    PYTHONPATH=build/gen/py python3 samples/lcm/monitor.py 'udpm://239.255.76.67:7667?ttl=0'

One line per IO edge, in virtual time: time, job line, signal, name,
ON/OFF. Stops with Ctrl-C or when the robot state says the job ended."""
import sys

import lcm
from cellbus import alarm_t, io_t, robot_state_t

url = sys.argv[1] if len(sys.argv) > 1 else "udpm://239.255.76.67:7667?ttl=0"
lc = lcm.LCM(url)
done = False


def on_io(channel, data):
    m = io_t.decode(data)
    sig = ("IN#(%d)" if m.kind == io_t.KIND_IN else "OT#(%d)") % m.n
    print("%10.3f %5d  %-8s %-12s %s" % (m.t, m.line, sig, m.name, "ON" if m.value else "OFF"),
          flush=True)


def on_alarm(channel, data):
    m = alarm_t.decode(data)
    print("%10.3f %5d  alarm[%s]: %s" % (m.t, m.line, m.code, m.msg), flush=True)


def on_state(channel, data):
    global done
    m = robot_state_t.decode(data)
    done = m.mode in (robot_state_t.MODE_ENDED, robot_state_t.MODE_ALARM)


for ch, fn in (("NX100_IO", on_io), ("NX100_ALARM", on_alarm), ("NX100_STATE", on_state)):
    lc.subscribe(ch, fn).set_queue_capacity(0)
print("monitor: listening on %s" % url, file=sys.stderr, flush=True)
try:
    while not done:
        lc.handle_timeout(200)
except KeyboardInterrupt:
    pass
