# mkdoc.py - build a FreeCAD document of a cell from its cadolp-frames/1
# export (doc/cad.md), the way a designer would draw it:
#
#   bending_cell (App::Part)
#     robot (App::Part at robot_base)  robot_base (LCS), a column for the robot
#     press (App::Part at press_brake) press_brake (LCS)
#     ladder (App::Part)               the real and the virtual bending lines,
#                                      each with its working band
#     supports                         stack, regrasp, pallet (LCS)
#     obstacles                        the cell's obstacle boxes
#     targets (App::Part)              step_* : an App::Link to the tool model
#                                      gripper_flange (origin on the mounting
#                                      face, LCS 'workpoint' at the tip) where
#                                      the export gives a work point, else an
#                                      LCS with a link to gripper_tip (origin
#                                      at the tip) bound to it by expression
#   cell.json (text object)            the export's cell (doc/cell-file.md)
#
# Run through cad/freecad/mkdoc FRAMES.json OUT.FCStd [OUT.svg]; freecadcmd
# passes no arguments, so they come in CADOLP_FRAMES, CADOLP_OUT, CADOLP_SVG.
# The .FCStd is written with fixed dates and ids, so that one export always
# gives the same bytes.

import json
import math
import os
import re
import sys
import zipfile

import FreeCAD as App

UNIT = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "in": 25.4}
V = App.Vector
UID = "6f1d3c2a-8e4b-4c7d-9a15-2b3c4d5e6f70"   # fixed, for the same bytes every build
DECORATION = ("ladder_model", "gripper_model")   # drawn from the cell instead


def base_name(n):
    return re.sub(r":\d+$", "", n)


def placement(m16, scale):
    m = [float(x) for x in m16]
    if len(m) == 12:
        m += [0.0, 0.0, 0.0, 1.0]
    for i in (3, 7, 11):
        m[i] *= scale
    return App.Placement(App.Matrix(*m))


def add(doc, parent, typ, name, label, pl=None):
    o = doc.addObject(typ, name)
    o.Label = label
    if pl is not None:
        o.Placement = pl
    if parent is not None:
        parent.addObject(o)
    return o


def tool_model(doc, label, shift, length):
    """A small vacuum gripper: a column and a cup along z, a flat x marker at
    the tip (the tool's x axis), shifted by `shift` along z."""
    part = add(doc, None, "App::Part", "Tool", label)
    col = add(doc, part, "Part::Cylinder", "Column", label + "_column",
              App.Placement(V(0, 0, shift), App.Rotation()))
    col.Radius, col.Height = 20.0, length - 30.0
    cup = add(doc, part, "Part::Cone", "Cup", label + "_cup",
              App.Placement(V(0, 0, shift + length - 30.0), App.Rotation()))
    cup.Radius1, cup.Radius2, cup.Height = 8.0, 30.0, 30.0
    mark = add(doc, part, "Part::Box", "Mark", label + "_x",
               App.Placement(V(0, -3, shift + length - 6.0), App.Rotation()))
    mark.Length, mark.Width, mark.Height = 60.0, 6.0, 6.0
    part.Visibility = False      # the model itself; its links show it
    return part


def build(frames_path, out):
    with open(frames_path, encoding="utf-8") as f:
        ex = json.load(f)
    scale = UNIT[ex["units"]]
    cellj = ex.get("cell")
    doc = App.newDocument("cell")
    frames = [(base_name(fr["name"]), fr) for fr in ex["frames"]]
    frames = [(n, fr) for n, fr in frames if n not in DECORATION]
    pose = {n: placement(fr["matrix"], scale) for n, fr in frames}

    # the tool offset (flange to TCP) from the first work point, else the cell's tool
    tool_len = 200.0
    if cellj and isinstance(cellj.get("robot", {}).get("tool"), list):
        tool_len = float(cellj["robot"]["tool"][2])
    for n, fr in frames:
        if "workpoint" in fr:
            wp = V(*[float(x) * scale for x in fr["workpoint"]])
            loc = pose[n].inverse().multVec(wp)
            if abs(loc.x) > 1e-6 or abs(loc.y) > 1e-6:
                raise SystemExit("mkdoc: %s: work point off the tool axis" % n)
            tool_len = loc.z
            break
    flange = tool_model(doc, "gripper_flange", 0.0, tool_len)
    wpt = add(doc, flange, "PartDesign::CoordinateSystem", "LCS", "workpoint",
              App.Placement(V(0, 0, tool_len), App.Rotation()))
    tip = tool_model(doc, "gripper_tip", -tool_len, tool_len)
    del wpt

    cell = add(doc, None, "App::Part", "Cell", "bending_cell")
    roles = {}
    if cellj:
        for sect, key in (("robot", "base"), ("press", "frame"), ("stack", "pose"),
                          ("regrasp", "pose"), ("pallet", "pose")):
            v = cellj.get(sect, {}).get(key)
            if isinstance(v, str):
                roles[base_name(v)] = sect
    roles.setdefault("robot_base", "robot")
    roles.setdefault("press_brake", "press")

    supports = add(doc, cell, "App::Part", "Supports", "supports")
    targets = add(doc, cell, "App::Part", "Targets", "targets")
    for n, fr in frames:
        pl = pose[n]
        if n.lower().startswith("step_"):
            if "workpoint" in fr:
                lk = add(doc, targets, "App::Link", "Target", n, pl)
                lk.LinkedObject = flange
            else:
                lcs = add(doc, targets, "PartDesign::CoordinateSystem", "Target", n, pl)
                lk = add(doc, targets, "App::Link", "Tool", "tool_" + n[5:])
                lk.LinkedObject = tip
                lk.setExpression("Placement", lcs.Name + ".Placement")
        elif roles.get(n) == "robot":
            robot = add(doc, cell, "App::Part", "Robot", "robot", pl)
            add(doc, robot, "PartDesign::CoordinateSystem", "Frame", n)
            col = add(doc, robot, "Part::Cylinder", "RobotColumn", "robot_column",
                      App.Placement(V(0, 0, -pl.Base.z), App.Rotation()))
            col.Radius, col.Height = 150.0, pl.Base.z
        elif roles.get(n) == "press":
            press = add(doc, cell, "App::Part", "Press", "press", pl)
            add(doc, press, "PartDesign::CoordinateSystem", "Frame", n)
        else:
            add(doc, supports, "PartDesign::CoordinateSystem", "Frame", n, pl)

    if cellj:
        txt = add(doc, None, "App::TextDocument", "CellText", "cell.json")
        txt.Text = json.dumps(cellj, indent=2) + "\n"
        draw_ladder(doc, cell, cellj, pose)
        obst = add(doc, cell, "App::Part", "Obstacles", "obstacles")
        for ob in cellj.get("obstacles", []):
            bx = ob.get("box")
            if not bx:
                continue
            sx, sy, sz = [float(v) for v in bx["size"]]
            x, y, z, rx, ry, rz = [float(v) for v in bx["pose"]]
            centre = App.Placement(V(x, y, z), App.Rotation(rz, ry, rx))
            b = add(doc, obst, "Part::Box", "Obstacle", "obstacle_" + ob["name"],
                    centre.multiply(App.Placement(V(-sx / 2, -sy / 2, -sz / 2), App.Rotation())))
            b.Length, b.Width, b.Height = sx, sy, sz
    doc.recompute()
    if os.path.exists(out):
        os.remove(out)           # else FreeCAD keeps the old one as OUT.FCStd1
    doc.saveAs(out)
    return doc


def draw_ladder(doc, cell, cellj, pose):
    """The ladder (doc/steps.md#ladder): the real bending line at assembly
    z = pbh and nl virtual lines dbl apart, along the press frame's x, each
    with its working band lwa..uwa drawn as a rectangle in the press's xz
    plane."""
    lad = cellj.get("press", {}).get("ladder", {})
    pname = base_name(str(cellj.get("press", {}).get("frame", "press_brake")))
    press = pose.get(pname, App.Placement())
    xs = [x for s in cellj.get("press", {}).get("stations", []) for x in s["x"]] or [-800, 800]
    x0, x1 = min(xs) - 50.0, max(xs) + 50.0
    part = add(doc, cell, "App::Part", "Ladder", "ladder")
    ax = press.Rotation.multVec(V(1, 0, 0))
    ax.z = 0.0
    rz = math.degrees(math.atan2(ax.y, ax.x))
    for n in range(int(lad.get("nl", 0)) + 1):
        z = float(lad["pbh"]) + n * float(lad.get("dbl", 0.0))
        o = V(press.Base.x, press.Base.y, z)
        pl = App.Placement(o, App.Rotation(rz, 0, 0))
        line = add(doc, part, "Part::Line", "Line", "bending_line_%d" % n, pl)
        line.X1, line.Y1, line.Z1 = x0, 0.0, 0.0
        line.X2, line.Y2, line.Z2 = x1, 0.0, 0.0
        band = add(doc, part, "Part::Plane", "Band", "band_%d" % n,
                   pl.multiply(App.Placement(V(x0, 0, float(lad["lwa"])),
                                             App.Rotation(V(1, 0, 0), 90))))
        band.Length, band.Width = x1 - x0, float(lad["uwa"]) - float(lad["lwa"])


def normalise(path):
    """Rewrite the .FCStd (a zip) with fixed entry dates and the document's
    volatile properties (dates, ids, the saving user) blanked: the same
    export gives the same bytes."""
    with zipfile.ZipFile(path) as z:
        items = [(i.filename, z.read(i.filename)) for i in z.infolist()]
    fixed = []
    for name, data in items:
        if name == "Document.xml":
            t = data.decode("utf-8")
            for prop in ("CreationDate", "LastModifiedDate", "Uid", "Id", "CreatedBy",
                         "LastModifiedBy", "FileName", "TransientDir"):
                t = re.sub(r'(<Property name="%s" type="[^"]*"[^>]*>\s*<(?:String|Uuid) value=")[^"]*"'
                           % prop, r'\1"', t)
            t = t.replace('<Uuid value=""/>', '<Uuid value="%s"/>' % UID)
            ids = iter(range(1, 1 << 30))
            t = re.sub(r'(<Object type="[^"]*" name="[^"]*" id=")\d+"',
                       lambda m: '%s%d"' % (m.group(1), next(ids)), t)
            head, sep, rest = t.partition("<Objects ")
            head = re.sub(r'(<Property name="Label" type="App::PropertyString"[^>]*>\s*<String value=")[^"]*"',
                          r'\1cell"', head, count=1)
            t = head + sep + rest
            t = re.sub(r'(<Document SchemaVersion="\d+" ProgramVersion=")[^"]*"', r'\1"', t)
            data = t.encode("utf-8")
        fixed.append((name, data))
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in fixed:
            info = zipfile.ZipInfo(name, date_time=(2026, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            z.writestr(info, data)


def main():
    try:
        out = os.environ["CADOLP_OUT"]
        doc = build(os.environ["CADOLP_FRAMES"], out)
        normalise(out)
        svg = os.environ.get("CADOLP_SVG")
        if svg:
            import cadolp_svg
            with open(svg, "w", encoding="utf-8") as f:
                f.write(cadolp_svg.draw(App.openDocument(out)))
    except SystemExit as e:
        sys.stderr.write("%s\n" % e)
        sys.stderr.flush()
        os._exit(2)
    except BaseException:
        import traceback
        traceback.print_exc()
        sys.stderr.flush()
        os._exit(3)
    sys.stderr.flush()
    os._exit(0)


main()
