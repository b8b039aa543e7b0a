#!/usr/bin/env python3
"""replay_check.py - checks of an nx100emu --html page, for tests/t_html.sh.

  replay_check.py data PAGE TRACE.csv RUN.json LIB...
      the page is self-contained (no src/href to anything, no http(s) URL
      outside the inlined library files LIB...), and its embedded run equals
      the run: every tick of the trace within the stated tolerances of the
      line between the samples kept, every sample a tick of the trace, the
      steps, alarms and IO edges those of --json.
  replay_check.py state DOM.html [T]
      the state block of a page dumped by Chromium: the scene built, no
      errors; with T, shown at time T.
  replay_check.py png A.png B.png
      both screenshots show the robot's colour, and they differ.
Exit 0 when every check holds; the failures on stderr.
"""
import bisect
import csv
import json
import re
import struct
import sys
import zlib


def fail(msg):
    sys.stderr.write("replay_check: " + msg + "\n")
    sys.exit(1)


def page_run(text):
    m = re.search(r'<script type="application/json" id="run">\n(.*?)\n</script>', text, re.S)
    if not m:
        fail("no run block")
    return json.loads(m.group(1))


def check_data(page, trace, runjson, libs):
    text = open(page, encoding="utf-8").read()
    rest = text
    for lib in libs:
        body = open(lib, encoding="utf-8").read()
        if body not in rest:
            fail("library %s not inlined verbatim" % lib)
        rest = rest.replace(body, "")
    if re.search(r"https?://", rest):
        fail("an http(s) URL outside the inlined library: %s" % re.search(r".{40}https?://.{40}", rest, re.S).group(0))
    if re.search(r"<(script|img|link|iframe)[^>]*\b(src|href)\s*=", text, re.I):
        fail("an element loads another file")
    if "@THREE" in text or "@RUN_JSON@" in text:
        fail("a template mark left in the page")
    run = page_run(text)
    ref = json.load(open(runjson))
    S = run["samples"]
    n = S["n"]
    if n < 2 or len(S["t"]) != n or len(S["q"]) != n or len(S["pts"]) != n or len(S["tcp"]) != n:
        fail("sample arrays of unequal length (n=%d)" % n)
    rows = list(csv.DictReader(open(trace)))
    if len(rows) < n:
        fail("fewer trace rows (%d) than samples (%d)" % (len(rows), n))
    tol = run["tol"]["q_deg"] + 1.1e-4        # samples and trace print 4 decimals
    times = [float(r["t"]) for r in rows]
    names = ["S", "L", "U", "R", "B", "T"]
    # every sample is a tick of the run, with its joints and TCP
    for i in range(n):
        k = bisect.bisect_left(times, S["t"][i] - 1e-6)
        if k >= len(times) or abs(times[k] - S["t"][i]) > 1e-6:
            fail("sample %d at t=%s is no tick of the trace" % (i, S["t"][i]))
        r = rows[k]
        for j, nm in enumerate(names):
            if abs(float(r[nm]) - S["q"][i][j]) > 1.2e-4:
                fail("sample %d t=%s: %s %s, trace %s" % (i, S["t"][i], nm, S["q"][i][j], r[nm]))
        for j, nm in enumerate("xyz"):
            if abs(float(r[nm]) - S["tcp"][i][j]) > 0.02:
                fail("sample %d t=%s: TCP %s %s, trace %s" % (i, S["t"][i], nm, S["tcp"][i][j], r[nm]))
    # every tick lies on the line between the samples kept around it
    worst = 0.0
    for r, t in zip(rows, times):
        i = bisect.bisect_right(S["t"], t + 1e-9) - 1
        i = max(0, min(i, n - 2))
        t0, t1 = S["t"][i], S["t"][i + 1]
        f = min(max((t - t0) / (t1 - t0), 0.0), 1.0)
        for j, nm in enumerate(names):
            v = S["q"][i][j] + (S["q"][i + 1][j] - S["q"][i][j]) * f
            d = abs(v - float(r[nm]))
            worst = max(worst, d)
            if d > tol:
                fail("t=%s %s: page %.5f, run %s (tolerance %g)" % (t, nm, v, r[nm], tol))
    if abs(S["t"][-1] - times[-1]) > 1e-6:
        fail("the samples end at %s, the run at %s" % (S["t"][-1], times[-1]))
    # steps, alarms, IO edges: those of --json
    st, rs = run["steps"], ref["steps"]
    if [s["name"] for s in st] != [s["name"] for s in rs] or len(st) == 0:
        fail("steps differ from --json")
    for a, b in zip(st, rs):
        if abs(a["start"] - b["start_s"]) > 1e-4 or abs(a["end"] - b["end_s"]) > 1e-4:
            fail("step %s times differ" % a["name"])
        if a["what"] != b.get("what"):
            fail("step %s does %r in the page, %r in --json" % (a["name"], a["what"], b.get("what")))
    if [(a["code"], a["line"]) for a in run["alarms"]] != [(a["code"], a["line"]) for a in ref["alarms"]]:
        fail("alarms differ from --json")
    if len(run["events"]) != len(ref["timeline"]):
        fail("%d IO edges in the page, %d in --json" % (len(run["events"]), len(ref["timeline"])))
    for e, r in zip(run["events"], ref["timeline"]):
        sig = run["signals"][e[1]]
        if abs(e[0] - r["time_s"]) > 1e-4 or sig["io"] != r["signal"] or e[2] != r["value"]:
            fail("IO edge %s differs from --json %s" % (e, r))
    print("samples %d of %d ticks, worst joint deviation %.5f deg" % (n, len(rows), worst))


def check_state(dom, t):
    text = open(dom, encoding="utf-8", errors="replace").read()
    m = re.search(r'<pre id="state"[^>]*>(.*?)</pre>', text, re.S)
    if not m or not m.group(1).strip():
        fail("no state: the page's script did not run")
    s = json.loads(m.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    if s.get("errors"):
        fail("page errors: %s" % s["errors"])
    if s.get("resources"):
        fail("the page loaded other files: %s" % s["resources"])
    if s.get("ready") != 1:
        fail("the scene did not build")
    if t is not None and abs(s["t"] - float(t)) > 1e-6:
        fail("shown at t=%s, not %s" % (s["t"], t))
    print(json.dumps(s))


def png_rgb(path):
    d = open(path, "rb").read()
    if d[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + ": not a PNG")
    pos, idat, w = 8, b"", 0
    while pos < len(d):
        ln, typ = struct.unpack(">I4s", d[pos:pos + 8])
        body = d[pos + 8:pos + 8 + ln]
        if typ == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            if depth != 8 or ctype not in (2, 6):
                fail(path + ": not 8-bit RGB(A)")
            bpp = 3 if ctype == 2 else 4
        elif typ == b"IDAT":
            idat += body
        pos += 12 + ln
    raw = zlib.decompress(idat)
    stride = w * bpp
    out, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out.append(bytes(line))
        prev = line
    return w, h, bpp, out


def robot_mask(img):
    """Pixels of the robot's blue (0x2f6fdf, shaded): blue well above red and green."""
    w, h, bpp, rows = img
    m = set()
    for y, row in enumerate(rows):
        for x in range(0, w * bpp, bpp * 2):
            r, g, b = row[x], row[x + 1], row[x + 2]
            if b > 120 and b - r > 90 and b - g > 50:
                m.add((x, y))
    return m


def check_png(a, b):
    ia, ib = png_rgb(a), png_rgb(b)
    if ia[:2] != ib[:2]:
        fail("screenshots of different sizes")
    colours = set()
    for row in ia[3][::8]:
        for x in range(0, len(row), ia[2] * 8):
            colours.add(row[x:x + 3])
    if len(colours) < 50:
        fail("%s: %d colours, the picture is blank" % (a, len(colours)))
    ma, mb = robot_mask(ia), robot_mask(ib)
    na, nb = len(ma), len(mb)
    if na < 200 or nb < 200:
        fail("the robot's colour is missing (%d, %d pixels)" % (na, nb))
    moved = len(ma ^ mb)
    if moved < 300:
        fail("the robot's pixels hardly moved (%d)" % moved)
    diff = 0
    for ra, rb in zip(ia[3], ib[3]):
        for x in range(0, len(ra), ia[2] * 2):
            if abs(ra[x] - rb[x]) + abs(ra[x + 1] - rb[x + 1]) + abs(ra[x + 2] - rb[x + 2]) > 60:
                diff += 1
    if diff < 500:
        fail("the screenshots hardly differ (%d pixels)" % diff)
    print("colours %d, robot pixels %d / %d (%d moved), differing %d" % (len(colours), na, nb, moved, diff))


if __name__ == "__main__":
    if len(sys.argv) >= 5 and sys.argv[1] == "data":
        check_data(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:])
    elif len(sys.argv) in (3, 4) and sys.argv[1] == "state":
        check_state(sys.argv[2], sys.argv[3] if len(sys.argv) == 4 else None)
    elif len(sys.argv) == 4 and sys.argv[1] == "png":
        check_png(sys.argv[2], sys.argv[3])
    else:
        fail("usage: see the opening comment")
