#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes resources/examples/biped/: the worked example's bone meshes (docs/gui.md, "A worked
example"), closed boxes wound anticlockwise seen from outside, placed where the bones of a
small two-legged model are (Z up, X forward, the left side at +Y), and its markers as CSV.

The numbers are those tests/gui/tst_workedexample.cpp works by hand: keep them together."""
import pathlib

# Body: (centre, size) in metres.
BOXES = {
    "Pelvis": ((0.0, 0.0, 0.9), (0.2, 0.3, 0.1)),        # z 0.85 to 0.95
    "LeftThigh": ((0.0, 0.1, 0.65), (0.08, 0.08, 0.38)),  # z 0.46 to 0.84
    "LeftShank": ((0.0, 0.1, 0.25), (0.06, 0.06, 0.38)),  # z 0.06 to 0.44
}

# MarkerID, BodyID, world X, Y, Z: the joint centres, a point lateral of each for the hinge
# axes, the foot, and the muscles' attachments.
MARKERS = [
    ("LeftHipCentre", "LeftThigh", 0.0, 0.1, 0.85),
    ("LeftHipLateral", "LeftThigh", 0.0, 0.15, 0.85),
    ("LeftKneeCentre", "LeftShank", 0.0, 0.1, 0.45),
    ("LeftKneeLateral", "LeftShank", 0.0, 0.15, 0.45),
    ("LeftFootCentre", "LeftShank", 0.0, 0.1, 0.06),
    ("LeftHipExtensorOrigin", "Pelvis", -0.1, 0.1, 0.9),
    ("LeftHipExtensorInsertion", "LeftThigh", -0.04, 0.1, 0.7),
    ("LeftKneeExtensorOrigin", "LeftThigh", 0.04, 0.1, 0.75),
    ("LeftKneeExtensorInsertion", "LeftShank", 0.03, 0.1, 0.38),
]


def box_obj(name, centre, size):
    # Corner i has the + side on axis k when bit k of i is set.
    corners = [[centre[k] + (0.5 if i >> k & 1 else -0.5) * size[k] for k in range(3)]
               for i in range(8)]
    lines = [f"# {name}: a box {size[0]} x {size[1]} x {size[2]} m centred on "
             f"({centre[0]}, {centre[1]}, {centre[2]}), made by tools/make-biped-meshes.py",
             f"o {name}"]
    lines += ["v %.10g %.10g %.10g" % tuple(c) for c in corners]
    # Each face's corners in the order that is anticlockwise seen from outside.
    faces = [(1, 3, 7, 5), (0, 4, 6, 2),   # +X, -X
             (2, 6, 7, 3), (0, 1, 5, 4),   # +Y, -Y
             (4, 5, 7, 6), (0, 2, 3, 1)]   # +Z, -Z
    for a, b, c, d in faces:
        lines.append(f"f {a + 1} {b + 1} {c + 1}")
        lines.append(f"f {a + 1} {c + 1} {d + 1}")
    return "\n".join(lines) + "\n"


def main():
    folder = pathlib.Path(__file__).resolve().parent.parent / "resources/examples/biped"
    folder.mkdir(parents=True, exist_ok=True)
    for name, (centre, size) in BOXES.items():
        (folder / f"{name}.obj").write_text(box_obj(name, centre, size))
    rows = ["MarkerID,BodyID,Frame,X,Y,Z"]
    rows += [f"{m},{b},world,{x:g},{y:g},{z:g}" for m, b, x, y, z in MARKERS]
    (folder / "markers.csv").write_text("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
