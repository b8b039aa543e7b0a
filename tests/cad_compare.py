#!/usr/bin/env python3
"""cad_compare.py EXPORT REFERENCE [IGNORED,...] - compare an exporter's
cadolp-frames/1 output with a reference, frame by frame (tests/t_cad.sh).

REFERENCE is either another export (names compared as cadolp does: one
':n' suffix stripped, ASCII letters lowered, unless both carry a suffix)
or a mkcad.py .expect.json ({name: {"matrix": 16, "workpoint": 3|null}},
names compared exactly). Every rotation entry, translation and work point
must agree within 1e-6 (mm after the units are applied), a work point on
both sides or on neither; the sets of frames must be equal, but for the
reference's IGNORED names (decoration the exporter does not write).
Prints one line per difference and the number of frames compared; exit 1
on any difference."""
import json
import re
import sys

UNIT = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "in": 25.4}
TOL = 1e-6


def key(name):
    name = re.sub(r":\d+$", "", name)
    return "".join(c.lower() if "A" <= c <= "Z" else c for c in name)


def load(path):
    with open(path) as f:
        d = json.load(f)
    if "frames" not in d:
        return {n: (v["matrix"], v["workpoint"]) for n, v in d.items()}, True
    s = UNIT[d["units"]]
    out = {}
    for fr in d["frames"]:
        m = [float(v) for v in fr["matrix"]]
        for i in (3, 7, 11):
            m[i] *= s
        wp = fr.get("workpoint")
        out[fr["name"]] = (m, [float(v) * s for v in wp] if wp is not None else None)
    return out, False


def main():
    got, _ = load(sys.argv[1])
    ref, exact = load(sys.argv[2])
    ignored = set(key(n) for n in sys.argv[3].split(",")) if len(sys.argv) > 3 else set()
    kf = (lambda n: n) if exact else key
    g = {kf(n): (n, v) for n, v in got.items()}
    r = {kf(n): (n, v) for n, v in ref.items()}
    bad = 0
    for k in sorted(set(g) | set(r)):
        if k not in g:
            if key(k) not in ignored:
                print("missing from the export: %s" % r[k][0])
                bad += 1
            continue
        if k not in r:
            print("not in the reference: %s" % g[k][0])
            bad += 1
            continue
        (gm, gw), (rm, rw) = g[k][1], r[k][1]
        d = max(abs(a - b) for a, b in zip(gm, rm))
        if len(gm) != 16 or d > TOL:
            print("%s: matrix differs by %.3g" % (g[k][0], d))
            bad += 1
        if (gw is None) != (rw is None):
            print("%s: work point %s in the export, %s in the reference" % (
                g[k][0], "given" if gw else "absent", "given" if rw else "absent"))
            bad += 1
        elif gw is not None and max(abs(a - b) for a, b in zip(gw, rw)) > TOL:
            print("%s: work point differs by %.3g" % (
                g[k][0], max(abs(a - b) for a, b in zip(gw, rw))))
            bad += 1
    print("compared %d frames, %d differences" % (len(set(g) & set(r)), bad))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
