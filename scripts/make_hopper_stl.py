#!/usr/bin/env python3
"""Write the wall meshes (ASCII STL) of the hoppers of Brandt et al. (2024), from their
dimensions (metres).

  make_hopper_stl.py rectangular --width W --depth D --slot S [--periodic-depth] --out DIR
      floor z = 0 of a box [0, W] x [0, D] with a slot |x - W/2| < S/2 across the whole
      depth; outlet.stl: the slot's cross-section at z = -S/2 (discharge counting plane);
      opening.stl: the slot itself at z = 0 (the constriction of fix mcg/adapt);
      --periodic-depth: the meshes span exactly y in [0, D] (one period of a periodic slab)
  make_hopper_stl.py conical --diameter D --height L --cone-angle A --cone-length C
                             --orifice d --orifice-length O --out DIR
      cylinder of diameter D and height L above a cone whose wall makes the angle A
      (degrees) with the horizontal (the paper's 75 deg: 0.0672 m from D 0.04 to d 0.004),
      ending in an orifice tube of diameter d and length O; outlet.stl below it; opening.stl:
      the orifice tube's wall (the constriction of fix mcg/adapt: an entity inside the tube is
      near it, so nothing coarsens on its way out)
Each file holds only triangles; side walls that are planes are left to primitive walls.
"""
import argparse
import math
import os
import sys

from mcgtools.stl import band, rect, ring, write_stl


def rectangular(a):
    if not (0 < a.slot < a.width):
        sys.exit("make_hopper_stl: slot %g must lie in (0, width %g)" % (a.slot, a.width))
    if a.depth <= 0:
        sys.exit("make_hopper_stl: depth must be > 0")
    xl, xr = 0.5 * (a.width - a.slot), 0.5 * (a.width + a.slot)
    m = a.margin  # the floor reaches a little beyond the side walls: no gap at the edges
    my = 0.0 if a.periodic_depth else m  # periodic in y: the floor spans exactly one period
    write_stl(os.path.join(a.out, "floor.stl"), rect(-m, xl, -my, a.depth + my, 0.0) + rect(xr, a.width + m, -my, a.depth + my, 0.0), "floor")
    write_stl(os.path.join(a.out, "outlet.stl"), rect(xl - 0.5 * a.slot, xr + 0.5 * a.slot, -my, a.depth + my, -0.5 * a.slot), "outlet")
    write_stl(os.path.join(a.out, "opening.stl"), rect(xl, xr, -my, a.depth + my, 0.0), "opening")


def conical(a):
    if not (0 < a.orifice < a.diameter):
        sys.exit("make_hopper_stl: orifice %g must lie in (0, diameter %g)" % (a.orifice, a.diameter))
    drop = 0.5 * (a.diameter - a.orifice) * math.tan(math.radians(a.cone_angle))
    if abs(drop - a.cone_length) > 0.02 * a.cone_length:
        print("make_hopper_stl: note: a cone wall at %g deg between diameters %g and %g is %.4g long, "
              "not %.4g; using the angle" % (a.cone_angle, a.diameter, a.orifice, drop, a.cone_length))
    n = a.segments
    z_or = 0.0                 # orifice exit
    z_cone = a.orifice_length  # orifice top = cone bottom
    z_cyl = z_cone + drop
    tris = band(0.5 * a.orifice, z_or, 0.5 * a.orifice, z_cone, n)
    tris += band(0.5 * a.orifice, z_cone, 0.5 * a.diameter, z_cyl, n)
    tris += band(0.5 * a.diameter, z_cyl, 0.5 * a.diameter, z_cyl + a.height, n)
    write_stl(os.path.join(a.out, "hopper.stl"), tris, "hopper")
    r = a.orifice
    c = [(0, 0, -0.5 * a.orifice)]
    out = []
    ro = ring(r, -0.5 * a.orifice, n)
    for k in range(n):
        out.append((c[0], ro[k], ro[(k + 1) % n]))
    write_stl(os.path.join(a.out, "outlet.stl"), out, "outlet")
    # 32 segments: the distance to it is what counts (within 0.5 % of the radius), and its
    # cost grows with its triangles
    write_stl(os.path.join(a.out, "opening.stl"), band(0.5 * a.orifice, z_or, 0.5 * a.orifice, z_cone, 32), "opening")
    print("z_cone_top %.6g z_top %.6g" % (z_cyl, z_cyl + a.height))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="kind", required=True)
    r = sub.add_parser("rectangular")
    r.add_argument("--width", type=float, default=0.04)
    r.add_argument("--depth", type=float, default=0.04)
    r.add_argument("--slot", type=float, default=0.01)
    r.add_argument("--margin", type=float, default=0.0005, help="floor overhang beyond the walls")
    r.add_argument("--periodic-depth", action="store_true", help="the depth is one period of a periodic domain [0, D]")
    r.add_argument("--out", default=".")
    c = sub.add_parser("conical")
    c.add_argument("--diameter", type=float, default=0.04)
    c.add_argument("--height", type=float, default=0.2)
    c.add_argument("--cone-angle", type=float, default=75.0)
    c.add_argument("--cone-length", type=float, default=0.0672)
    c.add_argument("--orifice", type=float, default=0.004)
    c.add_argument("--orifice-length", type=float, default=0.025)
    c.add_argument("--segments", type=int, default=48)
    c.add_argument("--out", default=".")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rectangular(a) if a.kind == "rectangular" else conical(a)


if __name__ == "__main__":
    main()
