#!/usr/bin/env python3
"""Writes tutorials/damBreakCylinder3D/constant/geometry/cylinder.stl: a closed, outward-facing ASCII STL of an upright cylinder, the obstacle of
a future dam-break tutorial (copy it to the case's constant/geometry/ and name it with `type stl; file
cylinder.stl;`). Python 3 standard library only.

    etc/geometry/makeCylinderStl.py [--radius R] [--height H] [--segments N] [--centre X Y] [--output FILE]

The side is N quadrilaterals (two triangles each) between the bottom at z = 0 and the top at z = H, the ends
fans of N triangles around their centre points; every triangle is listed counter-clockwise seen from outside.
"""
import argparse
import math
import os


def cylinder_triangles(radius, height, segments, cx, cy):
    ring = [(cx + radius * math.cos(2 * math.pi * i / segments), cy + radius * math.sin(2 * math.pi * i / segments))
            for i in range(segments)]
    triangles = []
    for i in range(segments):
        (x0, y0), (x1, y1) = ring[i], ring[(i + 1) % segments]
        triangles.append(((x0, y0, 0.0), (x1, y1, 0.0), (x1, y1, height)))
        triangles.append(((x0, y0, 0.0), (x1, y1, height), (x0, y0, height)))
        triangles.append(((cx, cy, height), (x0, y0, height), (x1, y1, height)))
        triangles.append(((cx, cy, 0.0), (x1, y1, 0.0), (x0, y0, 0.0)))
    return triangles


def normal(a, b, c):
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = math.sqrt(sum(x * x for x in n))
    return tuple(x / length for x in n)


def ascii_stl(name, triangles):
    lines = ["solid " + name]
    for t in triangles:
        lines.append("  facet normal %.9g %.9g %.9g" % normal(*t))
        lines.append("    outer loop")
        lines += ["      vertex %.9g %.9g %.9g" % p for p in t]
        lines += ["    endloop", "  endfacet"]
    lines.append("endsolid " + name)
    return "\n".join(lines) + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--radius", type=float, default=0.05)
    parser.add_argument("--height", type=float, default=0.3)
    parser.add_argument("--segments", type=int, default=48)
    parser.add_argument("--centre", type=float, nargs=2, default=(0.0, 0.0))
    parser.add_argument("--output", default=os.path.join(here, "..", "..", "tutorials", "damBreakCylinder3D", "constant",
                                                           "geometry", "cylinder.stl"))
    args = parser.parse_args()
    if args.radius <= 0 or args.height <= 0 or args.segments < 3:
        parser.error("radius and height must be positive and segments at least 3")
    with open(args.output, "w") as f:
        f.write(ascii_stl("cylinder", cylinder_triangles(args.radius, args.height, args.segments, *args.centre)))


if __name__ == "__main__":
    main()
