#!/usr/bin/env python3
"""oracle.py EXPORT JOB [--paper] - an independent check of a generated job.

Links none of cadolp's C and imports nothing of samples/mksamples.py: the
HP6 is its own Denavit-Hartenberg model, written from the table of
doc/kinematics.md ("Model table"), the frames and the ladder from
doc/conventions.md and doc/steps.md, the signals from doc/signals.md.

1. P variables: for every step frame of the export (the work point as the
   TCP when given; A and B poses mapped down the ladder by z only), the
   TCP in the ROBOT frame, inv(T_A_R) * T_A_tool, must be a P variable
   of the job that a motion instruction of that step's section uses
   (0.002 mm, 0.01 deg: the job's decimals).
2. RCONF: every P variable's flags l, m, n (no-flip, lower arm, rear) are
   those of a joint solution of its flange pose inside the joint limits,
   solved here by damped least squares from many starts.
3. Handshake: the IO instructions of every step section, in order, match
   the sequence written out below by hand for its role (doc/program.md);
   --paper: for a bend, the end of the stroke after the paper's listing.

Prints "oracle: ..." lines and exits 1 on the first kind of mismatch
(all mismatches are listed), 2 on unreadable input.
"""
import json
import re
import sys

import numpy as np

DEG = np.pi / 180.0

# ---- the HP6, standard DH in the Yaskawa joint convention (doc/kinematics.md)
#      joint: theta offset (deg), d (mm), a (mm), alpha (deg)
DH = [(0.0, 0.0, 150.0, -90.0), (-90.0, 0.0, 570.0, 180.0), (0.0, 0.0, 155.0, -90.0),
      (0.0, -635.0, 0.0, 90.0), (0.0, 0.0, 0.0, -90.0), (0.0, -95.0, 0.0, 180.0)]
LO = np.array([-170.0, -90.0, -85.0, -180.0, -135.0, -360.0])
HI = np.array([170.0, 155.0, 150.0, 180.0, 135.0, 360.0])
U_STAR = np.arctan2(635.0, 155.0) / DEG      # atan2(c3, -a2), a2 = -155


def dh(theta, d, a, alpha):
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                     [0.0, sa, ca, d], [0.0, 0.0, 0.0, 1.0]])


def fk(q):
    t = np.eye(4)
    for j in range(6):
        off, d, a, al = DH[j]
        t = t @ dh((q[j] + off) * DEG, d, a, al * DEG)
    return t


def rot_zyx(rx, ry, rz):
    """Yaskawa angles: R = Rz(rz) Ry(ry) Rx(rx), degrees."""
    a, b, c = rx * DEG, ry * DEG, rz * DEG
    Rx = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    Ry = np.array([[np.cos(b), 0, np.sin(b)], [0, 1, 0], [-np.sin(b), 0, np.cos(b)]])
    Rz = np.array([[np.cos(c), -np.sin(c), 0], [np.sin(c), np.cos(c), 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def pose(v):
    t = np.eye(4)
    t[:3, :3] = rot_zyx(v[3], v[4], v[5])
    t[:3, 3] = v[:3]
    return t


def inv(t):
    r = np.eye(4)
    r[:3, :3] = t[:3, :3].T
    r[:3, 3] = -t[:3, :3].T @ t[:3, 3]
    return r


def rot_err(a, b):
    """Angle (deg) between two rotation matrices."""
    c = (np.trace(a.T @ b) - 1.0) / 2.0
    return np.arccos(np.clip(c, -1.0, 1.0)) / DEG


def ik_flags(target):
    """The (l, m, n) flags of every joint solution of flange pose target
    inside the limits, by damped least squares from a grid of starts."""
    found = set()
    sols = []
    s0 = np.arctan2(target[1, 3], target[0, 3]) / DEG
    for s in (s0, s0 + 180.0):
        for u in (0.0, 140.0):
            for b in (-60.0, 60.0):
                q = solve(np.array([s, 30.0, u, 0.0, b, 0.0]), target)
                if q is None:
                    continue
                q = (q + 180.0) % 360.0 - 180.0
                if np.all(q[:5] >= LO[:5] - 1e-6) and np.all(q[:5] <= HI[:5] + 1e-6):
                    f = flags(q)
                    if f not in found:
                        found.add(f)
                        sols.append((f, q))
    return found, sols


def solve(q, target):
    for _ in range(40):
        t = fk(q)
        e = np.concatenate([target[:3, 3] - t[:3, 3],
                            200.0 * 0.5 * (np.cross(t[:3, 0], target[:3, 0]) + np.cross(t[:3, 1], target[:3, 1])
                                           + np.cross(t[:3, 2], target[:3, 2]))])
        if np.linalg.norm(e[:3]) < 1e-6 and rot_err(t[:3, :3], target[:3, :3]) < 1e-7:
            return q
        J = np.zeros((6, 6))
        h = 1e-6
        for j in range(6):
            dq = q.copy()
            dq[j] += h
            t2 = fk(dq)
            d = np.concatenate([t2[:3, 3] - t[:3, 3],
                                200.0 * 0.5 * (np.cross(t[:3, 0], t2[:3, 0]) + np.cross(t[:3, 1], t2[:3, 1])
                                               + np.cross(t[:3, 2], t2[:3, 2]))])
            J[:, j] = d / h
        lam = 1e-3
        q = q + np.linalg.solve(J.T @ J + lam * np.eye(6), J.T @ e)
    return None


def flags(q):
    """l, m, n of doc/kinematics.md "RCONF flags"."""
    l_ = 1 if q[4] < -1e-9 else 0
    m = 1 if ((q[2] - U_STAR + 180.0) % 360.0 - 180.0) >= -1e-9 else 0
    t = fk(q)
    wc = t[:3, 3] - 95.0 * t[:3, 2]          # the wrist centre: c4 back along the flange z
    s = q[0] * DEG
    n = 1 if wc[0] * np.cos(s) + wc[1] * np.sin(s) < -1e-9 else 0
    return (l_, m, n)


# ---- the export and its cell (doc/export.md, doc/cell-file.md)
UNITS = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "in": 25.4}


def read_export(path):
    d = json.load(open(path))
    k = UNITS[d["units"]]
    frames = {}
    for f in d["frames"]:
        name = f["name"].split(":")[0].lower()
        m = np.array(f["matrix"], dtype=float).reshape(4, 4)
        m[:3, 3] *= k
        if "workpoint" in f:
            m[:3, 3] = np.array(f["workpoint"], dtype=float) * k
        frames[name] = m
    return frames, d["cell"]


def frame_or_pose(v, frames):
    return frames[v.lower()] if isinstance(v, str) else pose(v)


# ---- the job
def read_job(path):
    text = open(path, "rb").read().decode("ascii")
    lines = text.split("\r\n")
    pv, rconf, cur = {}, {}, None
    for ln in lines:
        if ln.startswith("///RCONF "):
            cur = tuple(int(x) for x in ln[9:].split(","))
        m = re.match(r"^P(\d{4})=(.*)$", ln)
        if m:
            v = [float(x) for x in m.group(2).split(",")]
            pv[int(m.group(1))] = pose(v)
            rconf[int(m.group(1))] = cur
    return lines, pv, rconf


def sections(lines):
    """Banner n -> the instructions up to the next banner or the end of the part."""
    out, cur = {}, None
    for ln in lines:
        m = re.match(r"^'\*\*\*\*\* STEP (\d+) \*+$", ln)
        if m:
            cur = int(m.group(1))
            out.setdefault(cur, [])
            continue
        if cur is not None and (ln.startswith("*") and not ln.startswith("*WT") and not ln.startswith("*STEP")):
            if ln in ("*DONE",) or ln.startswith("*AL"):
                cur = None
                continue
        if cur is not None:
            out[cur].append(ln)
    return out


IO_DEFAULT = {"gripper": "OT1", "beam_down": "OT2", "beam_up": "OT3", "reset_cp": "OT4",
              "reset_eob": "OT5", "change_step": "OT6", "clamped": "IN1", "vacuum_ok": "IN2",
              "press_auto": "IN3", "udp": "IN4", "end_bend": "IN5", "gauge_ok": "IN6"}

# The bend step, written out by hand from doc/program.md (default handshake):
# take the part first when the previous bend left it there; gauge, stroke,
# clamp; either release and form (then grasp at B when there is one) or keep
# it and ride the flange (bend following); then the end of every stroke.
GRASP = r"(DOUT gripper ON;WAIT vacuum_ok;)"
END = r"DOUT beam_down OFF;DOUT reset_eob ON;WAIT udp;DOUT reset_cp OFF;DOUT reset_eob OFF;PULSE change_step;"
BEND = re.compile(r"^" + GRASP + r"?WAIT gauge_ok;DOUT beam_down ON;WAIT clamped;"
                  r"(DOUT gripper OFF;TIMER;DOUT reset_cp ON;WAIT end_bend;" + GRASP + r"?"
                  r"|DOUT reset_cp ON;WAIT end_bend;)" + END + r"$")
# the paper's form: its listing first (free), then the stroke finished as above
PAPER_END = re.compile(r"DOUT reset_cp ON;WAIT end_bend;" + GRASP + r"?" + END)


def io_tokens(sec, names):
    toks = []
    for ln in sec:
        m = re.match(r"^DOUT OT#\((\d+)\) (ON|OFF)$", ln)
        if m:
            toks.append("DOUT %s %s" % (names.get("OT" + m.group(1), "OT" + m.group(1)), m.group(2)))
        m = re.match(r"^WAIT IN#\((\d+)\)=ON", ln)
        if m:
            toks.append("WAIT %s" % names.get("IN" + m.group(1), "IN" + m.group(1)))
        m = re.match(r"^PULSE OT#\((\d+)\)", ln)
        if m:
            toks.append("PULSE %s" % names.get("OT" + m.group(1), "OT" + m.group(1)))
        if ln.startswith("TIMER "):
            toks.append("TIMER")
    return ";".join(toks) + (";" if toks else "")


def main():
    if len(sys.argv) < 3:
        print("usage: oracle.py EXPORT JOB [--paper]", file=sys.stderr)
        return 2
    paper = "--paper" in sys.argv[3:]
    frames, cell = read_export(sys.argv[1])
    lines, pv, rconf = read_job(sys.argv[2])
    secs = sections(lines)
    T_A_R = frame_or_pose(cell["robot"]["base"], frames)
    tool = pose(cell["robot"]["tool"])
    lad = cell["press"]["ladder"]
    bad = 0

    # 1. every step pose is a P variable of its section
    steps = sorted((k, v) for k, v in frames.items() if k.startswith("step_"))
    if len(steps) < 2:
        print("oracle: %s: %d step frames" % (sys.argv[1], len(steps)))
        return 1
    nchk = 0
    for name, t in steps:
        m = re.match(r"^step_0*(\d+)([abfrg]?)$", name)
        n, kind = int(m.group(1)), m.group(2)
        t = t.copy()
        if kind in ("a", "b"):
            z = t[2, 3]
            for k in range(int(lad["nl"]) + 1):
                zn = z - k * lad.get("dbl", 0.0)
                if lad["pbh"] + lad["lwa"] < zn < lad["pbh"] + lad["uwa"]:
                    t[2, 3] = zn
                    break
            else:
                print("oracle: %s: on no ladder line (z %.3f)" % (name, z))
                bad = 1
                continue
        want = inv(T_A_R) @ t
        used = set(int(x) for ln in secs.get(n, []) for x in re.findall(r"^MOV[JLC] P(\d{4})", ln))
        hit = [p for p in used if np.linalg.norm(pv[p][:3, 3] - want[:3, 3]) < 0.002
               and rot_err(pv[p][:3, :3], want[:3, :3]) < 0.01]
        nchk += 1
        if not hit:
            print("oracle: P variables: %s: no P of STEP %d is its TCP in ROBOT (%.3f, %.3f, %.3f); "
                  "the section moves to %s" % (name, n, *want[:3, 3], sorted(used)))
            bad = 1
    print("oracle: P variables: %d step poses checked" % nchk)

    # 2. RCONF: a solution with the job's flags exists
    nrc = 0
    moved = set(int(x) for ln in lines for x in re.findall(r"^MOV[JLC] P(\d{4})", ln))
    changed = set(int(x) for ln in lines for x in re.findall(r"^(?:ADD|SUB|SET) P(\d{4})", ln))
    for p, t in sorted(pv.items()):
        if p not in moved or p in changed:
            continue                             # offsets, and poses the job shifts at run time
        rc = rconf[p]
        found, _ = ik_flags(t @ inv(tool))
        if rc is None or not found:
            print("oracle: RCONF: P%04d (moved to) has %s" % (p, "no RCONF" if rc is None else
                  "no joint solution inside the limits"))
            bad = 1
            continue
        nrc += 1
        if tuple(rc[:3]) not in found:
            print("oracle: RCONF: P%04d has RCONF %s, its pose solves to l,m,n in %s"
                  % (p, ",".join(map(str, rc)), sorted(found)))
            bad = 1
    print("oracle: RCONF: %d poses solved" % nrc)

    # 3. the handshake of every bend section
    io = dict(IO_DEFAULT)
    io.update({k: v.replace("#(", "").replace(")", "") for k, v in cell.get("io", {}).items()})
    names = {v: k for k, v in io.items()}
    nb = 0
    for n, sec in sorted(secs.items()):
        tok = io_tokens(sec, names)
        if "DOUT beam_down ON" not in tok:
            continue
        nb += 1
        ok = PAPER_END.search(tok) if paper else BEND.match(tok)
        if not ok:
            print("oracle: handshake: STEP %d: %s" % (n, tok))
            bad = 1
    # the other roles (doc/steps.md), by hand: pick, place, re-grasp, free move
    kinds = {}
    for name, _ in steps:
        m = re.match(r"^step_0*(\d+)([abfrg]?)$", name)
        kinds.setdefault(int(m.group(1)), set()).add(m.group(2))
    last = max(kinds)
    tail = r"(WAIT gauge_ok;)?" if paper else ""     # the paper's form waits for the gauge early
    role = {"pick": r"DOUT gripper ON;WAIT vacuum_ok;", "place": r"DOUT gripper OFF;TIMER;",
            "re-grasp": r"DOUT gripper OFF;TIMER;DOUT gripper ON;WAIT vacuum_ok;", "free move": r""}
    nother = 0
    for n, k in sorted(kinds.items()):
        r = ("pick" if n == 1 else "place" if n == last else None) if k == {""} else \
            "re-grasp" if "r" in k else "free move" if "f" in k else None
        if r is None:
            continue
        nother += 1
        tok = io_tokens(secs.get(n, []), names)
        if not re.match("^" + role[r] + tail + "$", tok):
            print("oracle: handshake: STEP %d (%s): %s" % (n, r, tok))
            bad = 1
    print("oracle: handshake: %d bend steps, %d other steps" % (nb, nother))
    if nb == 0 or nrc == 0:
        print("oracle: nothing checked")
        bad = 1
    return bad


if __name__ == "__main__":
    sys.exit(main())
