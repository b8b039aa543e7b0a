# cadolp_svg.py - a picture of a cell document, drawn from its geometry
# (FreeCAD headless has no 3D view to screenshot): every shape's edges and
# every exported frame, projected on two views of the assembly frame A,
#   front: seen from the robot toward the press (x right, z up): the ladder
#   top:   seen from above (x right, y up)
# Used by mkdoc.py (cad/freecad/mkdoc FRAMES OUT.FCStd OUT.svg).

import cadolp_export as ce

SCALE = 0.2            # px per mm
PAD = 30.0
COLOURS = {"obstacles": "#9a9a9a", "ladder": "#1f6fb4", "targets": "#303030",
           "robot": "#c07020", "other": "#606060"}
AXES = (("#d62728", 0), ("#2ca02c", 1), ("#1f3fd6", 2))   # x, y, z
AXIS_LEN = 90.0


def category(labels):
    for k in ("obstacles", "ladder", "targets", "robot"):
        if k in labels:
            return k
    return "other"


def shapes(doc):
    """(category, label, shape in A) of every shape, once per occurrence."""
    out = []
    for obj, labels, sub, root, m, _ in ce.occurrences(doc):
        if not sub or obj.TypeId in ce.LCS_TYPES or not obj.isDerivedFrom("Part::Feature"):
            continue
        try:
            shp = root.getSubObject(sub, retType=0)
        except Exception:
            continue
        if shp is None or not hasattr(shp, "Edges") or shp.isNull():
            continue
        out.append((category(labels), obj.Label, obj.TypeId, shp))
    return out


class View:
    def __init__(self, name, u, v, x0, y0, box):
        self.name, self.u, self.v = name, u, v
        self.umin, self.vmax = box[0], box[3]
        self.x0, self.y0 = x0, y0
        self.w = (box[1] - box[0]) * SCALE
        self.h = (box[3] - box[2]) * SCALE

    def pt(self, p):
        return (self.x0 + (p[self.u] - self.umin) * SCALE,
                self.y0 + (self.vmax - p[self.v]) * SCALE)


def poly(view, pts, colour, width, fill="none", dash=None, opacity=1.0):
    d = " ".join("%.1f,%.1f" % view.pt(p) for p in pts)
    extra = ' stroke-dasharray="%s"' % dash if dash else ""
    if opacity < 1.0:
        extra += ' fill-opacity="%.2f"' % opacity
    tag = "polygon" if fill != "none" else "polyline"
    return '<%s points="%s" fill="%s" stroke="%s" stroke-width="%.1f"%s/>' % (
        tag, d, fill, colour, width, extra)


def draw(doc):
    shp = shapes(doc)
    frames = []
    text = ce.export_document(doc)
    import json
    for f in json.loads(text)["frames"]:
        m = f["matrix"]
        o = f.get("workpoint") or [m[3], m[7], m[11]]
        frames.append((f["name"].rsplit(":", 1)[0], o, m))
    pts = [(v.X, v.Y, v.Z) for _, _, _, s in shp for v in s.Vertexes]
    pts += [f[1] for f in frames]
    lo = [min(p[i] for p in pts) - 100.0 for i in range(3)]
    hi = [max(p[i] for p in pts) + 100.0 for i in range(3)]
    front = View("front: seen from the robot (x right, z up), the ladder", 0, 2,
                 PAD, PAD + 20, (lo[0], hi[0], lo[2], hi[2]))
    top = View("top (x right, y up)", 0, 1, PAD * 2 + front.w, PAD + 20,
               (lo[0], hi[0], lo[1], hi[1]))
    W = top.x0 + top.w + PAD
    H = max(front.h, top.h) + PAD * 2 + 40
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
           'viewBox="0 0 %d %d" font-family="sans-serif">' % (W, H, W, H),
           '<rect width="100%" height="100%" fill="white"/>']
    for view in (front, top):
        out.append('<text x="%.1f" y="%.1f" font-size="13">%s</text>' % (
            view.x0, view.y0 - 8, view.name))
        out.append('<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="none" '
                   'stroke="#dddddd"/>' % (view.x0, view.y0, view.w, view.h))
        for cat, label, typ, s in shp:
            col = COLOURS[cat]
            if typ == "Part::Plane":
                for face in s.Faces:
                    w = [(v.X, v.Y, v.Z) for v in face.OuterWire.OrderedVertexes]
                    out.append(poly(view, w, col, 0.5, fill="#9cc6ec", opacity=0.25))
                continue
            for e in s.Edges:
                n = 2 if e.Curve.__class__.__name__ == "Line" else 24
                p = [(v.x, v.y, v.z) for v in e.discretize(Number=n)]
                width = 1.6 if cat == "ladder" else 0.8
                out.append(poly(view, p, col, width))
        for name, o, m in frames:
            for col, k in AXES:
                tip = [o[i] + AXIS_LEN * m[4 * i + k] for i in range(3)]
                out.append(poly(view, [o, tip], col, 1.4))
            x, y = view.pt(o)
            lab = name[5:] if name.lower().startswith("step_") else name
            out.append('<text x="%.1f" y="%.1f" font-size="11" fill="#000000">%s</text>' % (
                x + 4, y - 4, lab))
    out.append('<text x="%.1f" y="%.1f" font-size="11" fill="#555555">frames: x red, '
               'y green, z blue (%d mm); step frames at their TCP, labelled without '
               '"step_"; 1 px = %g mm</text>' % (PAD, H - 12, AXIS_LEN, 1.0 / SCALE))
    out.append("</svg>")
    return "\n".join(out) + "\n"
