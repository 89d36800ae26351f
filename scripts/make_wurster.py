#!/usr/bin/env python3
"""Write a Wurster coater case from its dimensions (metres, m/s): the LIGGGHTS wall meshes, the
OpenFOAM mesh and boundary fields, and a LIGGGHTS include with the geometry as variables.

The reconstruction (Brandt et al. 2024, section 4.3; the source geometry of Fries et al. 2011
is not available): a cylindrical vessel on a distributor plate at z = 0, a Wurster tube (draft
tube) of inner/outer diameter Di/Do from z = gap to z = gap + tube length, a nozzle on the axis
whose tip is a velocity inlet, the plate cut into concentric velocity-inlet zones (under the
tube, the gap entrance, the down-bed), a pressure outlet on top (a DEM wall seals it), and a
biconical spray zone above the nozzle tip.

  make_wurster.py --out DIR [dimensions...]      (make_wurster.py -h lists them)

DIR receives
  meshes/tube.stl meshes/nozzle.stl meshes/count.stl   DEM walls (vessel side, plate and lid
                                                        are primitive walls) and the disk in
                                                        the tube through which the circulating
                                                        mass flow is counted; the tube's
                                                        segments follow the finest grain
                                                        (--min-grain, tube_segments below)
  meshes/gap.stl        the gap under the tube (a band at the tube wall's mid radius from the
                        plate to the tube's bottom): the constriction of fix mcg/adapt
  constant/polyMesh/*   a Cartesian mesh of cubes (cell size --cell) that keeps the cells that
                        reach into the vessel (a staircase around it) and lie outside the nozzle; the tube is a zero-
                        thickness wall (baffle) on the faces that cross its mean radius. Cubes
                        aligned with the axes are what the porousCube void fraction needs.
  0/U 0/p               inlets ramped linearly from 0 over --ramp seconds
  wurster_geometry.in   LIGGGHTS variables (dimensions, zone radii, spray zone, counting plane)
  geometry.txt          the dimensions used, the snapped values (nozzle, mesh) and the cell count
Bad input (a tube gap smaller than the largest grain, zones outside the vessel, inlet zones that
do not tile the plate, ...) is refused with a message naming the value.
"""
import argparse
import math
import os
import sys

from mcgtools.foam import header as foam_header
from mcgtools.stl import band, ring, write_stl


def fail(msg):
    sys.exit("make_wurster: " + msg)


def disk(r0, r1, z, n, up=True):
    """annulus r0 <= r <= r1 at height z (r0 = 0: a disk), normal +z (up) or -z"""
    tris = []
    o, i = ring(r1, z, n), ring(r0, z, n)
    for k in range(n):
        a, b = o[k], o[(k + 1) % n]
        if r0 > 0:
            c, d = i[k], i[(k + 1) % n]
            t = [(a, b, d), (a, d, c)]
        else:
            t = [(a, b, (0.0, 0.0, z))]
        tris += t if up else [(p, r, q) for p, q, r in t]
    return tris


def parse_zones(text):
    zones = []
    for item in text.split(","):
        try:
            r, v = item.split(":")
            zones.append((float(r), float(v)))
        except ValueError:
            fail("--plate-zones item %r is not RADIUS:VELOCITY" % item)
    return zones


def check(a):
    R = 0.5 * a.vessel_diameter
    ri, ro = 0.5 * a.tube_inner, 0.5 * a.tube_outer
    top = a.gap + a.tube_length
    if a.vessel_diameter <= 0 or a.vessel_height <= 0:
        fail("vessel diameter %g and height %g must be > 0" % (a.vessel_diameter, a.vessel_height))
    if not 0 < a.tube_inner < a.tube_outer < a.vessel_diameter:
        fail("need 0 < tube inner %g < tube outer %g < vessel diameter %g" % (a.tube_inner, a.tube_outer, a.vessel_diameter))
    if not 0 < a.min_grain <= a.max_grain:
        fail("need 0 < --min-grain %g <= --max-grain %g" % (a.min_grain, a.max_grain))
    if a.tube_segments != 0 and a.tube_segments < 8:
        fail("--tube-segments %d: at least 8 (or 0: from --min-grain)" % a.tube_segments)
    if a.gap < a.max_grain:
        fail("tube gap %g m is smaller than the largest grain %g m: nothing passes under the tube" % (a.gap, a.max_grain))
    if R - ro < a.max_grain:
        fail("annulus between tube (outer radius %g) and vessel (radius %g) is narrower than the largest grain %g" % (ro, R, a.max_grain))
    if a.tube_length <= 0 or top >= a.vessel_height:
        fail("tube from z = %g to %g must end inside the vessel height %g" % (a.gap, top, a.vessel_height))
    if not 0 < a.nozzle_diameter < a.tube_inner:
        fail("nozzle diameter %g must lie in (0, tube inner %g)" % (a.nozzle_diameter, a.tube_inner))
    if not 0 < a.nozzle_height < top:
        fail("nozzle height %g must lie in (0, tube top %g)" % (a.nozzle_height, top))
    zones = parse_zones(a.plate_zones)
    rn = 0.5 * a.nozzle_diameter
    last = rn
    for r, v in zones:
        if r <= last:
            fail("plate zones must have increasing outer radii above the nozzle radius %g: %g after %g" % (rn, r, last))
        if v < 0:
            fail("plate zone velocity %g must be >= 0" % v)
        last = r
    if abs(last - R) > 1e-9 * R:
        fail("plate zones do not tile the plate: the last outer radius %g must equal the vessel radius %g" % (last, R))
    # spray zone: a double cone on the axis from the nozzle tip, inside the tube
    zs = a.nozzle_height + a.spray_length
    rs = 0.5 * a.spray_length * math.tan(math.radians(0.5 * a.spray_angle))
    if not 0 < a.spray_angle < 180 or a.spray_length <= 0:
        fail("spray zone angle %g (0..180 deg) and length %g (> 0) " % (a.spray_angle, a.spray_length))
    if rs >= ri or zs > top:
        fail("spray zone (radius %g, top z = %g) lies outside the tube (radius %g, top %g)" % (rs, zs, ri, top))
    dz, hz = a.refine_zone
    if not (0 < dz <= a.vessel_diameter and 0 < hz <= a.vessel_height):
        fail("refinement zone %g x %g (diameter x height) lies outside the vessel %g x %g" % (dz, hz, a.vessel_diameter, a.vessel_height))
    for hc in (a.count_height, a.count_height2 or a.count_height):
        if not 0 < hc < top - a.gap or hc + a.gap <= a.nozzle_height:
            fail("counting plane at %g above the tube entrance must lie inside the tube, above the nozzle" % hc)
    if a.fill <= 0 or a.fill >= a.vessel_height:
        fail("fill height %g must lie in (0, vessel height %g)" % (a.fill, a.vessel_height))
    if a.cell <= 0 or a.cell > 0.5 * a.gap:
        fail("cell size %g must lie in (0, gap / 2 = %g): the gap needs two cells" % (a.cell, 0.5 * a.gap))
    return zones


class Mesh:
    """an OpenFOAM polyMesh of kept cubes of a Cartesian grid, with baffles"""

    def __init__(self, nx, ny, nz, h, x0, y0, keep, baffle):
        self.nx, self.ny, self.nz, self.h, self.x0, self.y0 = nx, ny, nz, h, x0, y0
        self.cid = {}
        cells = []
        for k in range(nz):
            for j in range(ny):
                for i in range(nx):
                    if keep(*self.centre(i, j, k)):
                        self.cid[(i, j, k)] = len(cells)
                        cells.append((i, j, k))
        self.cells = cells
        self.baffle = baffle
        self.pid = {}
        self.points = []

    def centre(self, i, j, k):
        h = self.h
        return (self.x0 + (i + 0.5) * h, self.y0 + (j + 0.5) * h, (k + 0.5) * h)

    def point(self, i, j, k):
        key = (i, j, k)
        p = self.pid.get(key)
        if p is None:
            p = self.pid[key] = len(self.points)
            self.points.append((self.x0 + i * self.h, self.y0 + j * self.h, k * self.h))
        return p

    def face(self, i, j, k, d, side):
        """points of the face of cell (i,j,k) normal to axis d on side -1/+1, ordered so the
        normal points out of the cell"""
        c = [i, j, k]
        if side > 0:
            c[d] += 1
        e1, e2 = (d + 1) % 3, (d + 2) % 3
        corners = []
        for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
            q = list(c)
            q[e1] += a
            q[e2] += b
            corners.append(self.point(*q))
        return corners if side > 0 else corners[::-1]

    def build(self, patch_of):
        """internal faces (owner < neighbour, ordered by owner then neighbour) and boundary
        faces grouped by patch; patch_of(centre of the face, axis, side, kind) names the patch
        of a boundary face (kind: 'out' = no neighbour cell, 'baffle')"""
        internal, bnd = [], {}
        for c, (i, j, k) in enumerate(self.cells):
            for d in range(3):
                for side in (-1, 1):
                    q = [i, j, k]
                    q[d] += side
                    n = self.cid.get(tuple(q))
                    fc = list(self.centre(i, j, k))
                    fc[d] += 0.5 * side * self.h
                    if n is not None and d < 2 and self.baffle(fc, self.centre(i, j, k), self.centre(*q)):
                        bnd.setdefault(patch_of(fc, d, side, "baffle"), []).append((self.face(i, j, k, d, side), c))
                    elif n is None:
                        bnd.setdefault(patch_of(fc, d, side, "out"), []).append((self.face(i, j, k, d, side), c))
                    elif n > c:
                        internal.append((c, n, self.face(i, j, k, d, side)))
        internal.sort(key=lambda t: (t[0], t[1]))
        return internal, bnd

    def write(self, folder, patch_order, patch_types):
        internal, bnd = self.build(self.patch_of)
        unknown = set(bnd) - set(patch_order)
        if unknown:
            raise RuntimeError("faces in unnamed patches %s" % sorted(unknown))
        os.makedirs(folder, exist_ok=True)
        faces = [f for _, _, f in internal]
        owner = [o for o, _, _ in internal]
        neigh = [n for _, n, _ in internal]
        starts = []
        for name in patch_order:
            starts.append((name, len(faces), len(bnd.get(name, []))))
            for f, o in bnd.get(name, []):
                faces.append(f)
                owner.append(o)
        note = "note \"nPoints:%d nCells:%d nFaces:%d nInternalFaces:%d\";" % (
            len(self.points), len(self.cells), len(faces), len(internal))

        def header(cls, obj, extra=""):
            return ("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    %s\n"
                    "    location \"constant/polyMesh\";\n    object %s;\n}\n" % (cls, extra, obj))
        with open(os.path.join(folder, "points"), "w") as f:
            f.write(header("vectorField", "points"))
            f.write("%d\n(\n" % len(self.points))
            f.writelines("(%.10g %.10g %.10g)\n" % p for p in self.points)
            f.write(")\n")
        with open(os.path.join(folder, "faces"), "w") as f:
            f.write(header("faceList", "faces"))
            f.write("%d\n(\n" % len(faces))
            f.writelines("4(%d %d %d %d)\n" % tuple(q) for q in faces)
            f.write(")\n")
        for name, vals in (("owner", owner), ("neighbour", neigh)):
            with open(os.path.join(folder, name), "w") as f:
                f.write(header("labelList", name, note))
                f.write("%d\n(\n" % len(vals))
                f.writelines("%d\n" % v for v in vals)
                f.write(")\n")
        with open(os.path.join(folder, "boundary"), "w") as f:
            f.write(header("polyBoundaryMesh", "boundary"))
            f.write("%d\n(\n" % len(starts))
            for name, start, n in starts:
                f.write("    %s\n    {\n        type %s;\n        nFaces %d;\n        startFace %d;\n    }\n"
                        % (name, patch_types[name], n, start))
            f.write(")\n")
        return {name: n for name, _, n in starts}


FINE_SEGMENTS = 48  # the tube's segments for 2 mm grains (the primary size of the example)


def tube_segments(dmin):
    """segments of the tube's DEM mesh for a run whose finest grain has the diameter dmin.
    The mesh walls' contact loop (LIGGGHTS' FixWallGran::post_force_mesh) costs per grain and
    triangle within reach, so a coarse run pays for the triangles a fine one needs (in the
    small vessel 77 % of CG 6's DEM step). A polygon of n sides deviates from the circle by
    r (1 - cos(pi / n)) ~ r pi^2 / (2 n^2): n ~ 1 / sqrt(dmin) keeps that deviation the same
    fraction of the finest grain as 48 sides give 2 mm grains. Rounded up to a multiple of 8,
    at least 16; 48 for 2 mm (the reference runs' mesh, unchanged)."""
    n = FINE_SEGMENTS * math.sqrt(0.002 / dmin)
    return max(16, 8 * int(math.ceil(n / 8 - 1e-9)))


def ramp(v, t):
    return "table ((0 (0 0 0)) (%g (0 0 %g)) (1000 (0 0 %g)))" % (t, v, v)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True)
    p.add_argument("--vessel-diameter", type=float, default=0.08)
    p.add_argument("--vessel-height", type=float, default=0.25)
    p.add_argument("--tube-inner", type=float, default=0.030)
    p.add_argument("--tube-outer", type=float, default=0.034)
    p.add_argument("--gap", type=float, default=0.01, help="tube bottom above the plate")
    p.add_argument("--tube-length", type=float, default=0.12)
    p.add_argument("--nozzle-diameter", type=float, default=0.004)
    p.add_argument("--nozzle-height", type=float, default=0.008, help="nozzle tip above the plate")
    p.add_argument("--nozzle-velocity", type=float, default=12.0)
    p.add_argument("--plate-zones", default="0.015:11,0.021:0.9,0.04:0.45",
                   help="OUTER_RADIUS:VELOCITY,... from the axis out; they must tile the plate")
    p.add_argument("--ramp", type=float, default=0.1, help="inlet ramp time [s]")
    p.add_argument("--spray-angle", type=float, default=40.0, help="opening angle of the spray zone [deg]")
    p.add_argument("--spray-length", type=float, default=0.045)
    p.add_argument("--refine-zone", type=float, nargs=2, default=(0.08, 0.05), metavar=("DIAMETER", "HEIGHT"),
                   help="refinement cylinder on the plate (clipped to the vessel in the LIGGGHTS variables)")
    p.add_argument("--count-height", type=float, default=0.06, help="counting disk height above the tube entrance")
    p.add_argument("--count-height2", type=float, default=0.0,
                   help="a second counting disk at this height above the tube entrance (0: none; meshes/count2.stl)")
    p.add_argument("--fill", type=float, default=0.05, help="settled bed height (for the particle count estimate)")
    p.add_argument("--max-grain", type=float, default=0.002, help="largest grain diameter the case will hold")
    p.add_argument("--min-grain", type=float, default=0.002,
                   help="finest grain diameter the case will hold (sets the tube mesh's segments)")
    p.add_argument("--tube-segments", type=int, default=0,
                   help="segments of the tube's DEM mesh (0: from --min-grain, see tube_segments)")
    p.add_argument("--cell", type=float, default=0.004, help="CFD cell size (snapped so a cell sits on the axis)")
    a = p.parse_args(argv)
    zones = check(a)

    R = 0.5 * a.vessel_diameter
    ri, ro = 0.5 * a.tube_inner, 0.5 * a.tube_outer
    rmid = 0.5 * (ri + ro)
    zb, zt = a.gap, a.gap + a.tube_length
    # an odd number of cells across: one cell column on the axis holds the nozzle
    n = int(math.ceil(a.vessel_diameter / a.cell))
    n += 1 - n % 2
    h = a.vessel_diameter / n
    nz = int(round(a.vessel_height / h))
    H = nz * h
    kn = max(1, int(round(a.nozzle_height / h)))
    zn = kn * h
    rn_eq = h / math.sqrt(math.pi)  # the nozzle column's equivalent radius (same area)
    x0 = -R

    def keep(x, y, z):
        # every cell that reaches into the vessel: the CFD domain covers the DEM one (its
        # staircase wall lies at most one cell outside the vessel wall)
        dx, dy = max(abs(x) - 0.5 * h, 0.0), max(abs(y) - 0.5 * h, 0.0)
        return dx * dx + dy * dy < R * R and not (abs(x) < 0.5 * h and abs(y) < 0.5 * h and z < zn)

    def baffle(fc, c1, c2):
        r1, r2 = math.hypot(c1[0], c1[1]), math.hypot(c2[0], c2[1])
        return zb <= fc[2] <= zt and (r1 - rmid) * (r2 - rmid) < 0

    def patch_of(fc, d, side, kind):
        if kind == "baffle":
            return "tube"
        if d == 2 and side < 0 and fc[2] < 0.5 * h:
            r = math.hypot(fc[0], fc[1])
            for q, (rz, _) in enumerate(zones):
                if r <= rz or q == len(zones) - 1:
                    return "plate%d" % q
        if d == 2 and side > 0 and fc[2] > H - 0.5 * h:
            return "outlet"
        if d == 2 and side < 0 and abs(fc[0]) < 0.5 * h and abs(fc[1]) < 0.5 * h and abs(fc[2] - zn) < 0.5 * h:
            return "nozzle"
        return "walls"

    m = Mesh(n, n, nz, h, x0, x0, keep, baffle)
    m.patch_of = patch_of
    plates = ["plate%d" % q for q in range(len(zones))]
    order = plates + ["nozzle", "outlet", "walls", "tube"]
    types = dict({q: "patch" for q in plates}, nozzle="patch", outlet="patch", walls="wall", tube="wall")
    os.makedirs(a.out, exist_ok=True)
    counts = m.write(os.path.join(a.out, "constant", "polyMesh"), order, types)
    for name in order:
        if counts.get(name, 0) == 0:
            fail("patch %s has no face at cell size %g: refine --cell" % (name, h))

    # boundary fields
    os.makedirs(os.path.join(a.out, "0"), exist_ok=True)
    with open(os.path.join(a.out, "0", "U"), "w") as f:
        f.write(foam_header("volVectorField", "U"))
        f.write("dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\nboundaryField\n{\n")
        for q, (_, v) in enumerate(zones):
            f.write("    plate%d { type uniformFixedValue; uniformValue %s; }\n" % (q, ramp(v, a.ramp)))
        f.write("    nozzle { type uniformFixedValue; uniformValue %s; }\n" % ramp(a.nozzle_velocity, a.ramp))
        f.write("    outlet { type pressureInletOutletVelocity; value uniform (0 0 0); }\n")
        f.write("    walls  { type noSlip; }\n    tube   { type noSlip; }\n}\n")
    with open(os.path.join(a.out, "0", "p"), "w") as f:
        f.write(foam_header("volScalarField", "p"))
        f.write("dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\nboundaryField\n{\n")
        for name in order:
            if name == "outlet":
                f.write("    outlet { type fixedValue; value uniform 0; }\n")
            else:
                f.write("    %s { type fixedFluxPressure; value uniform 0; }\n" % name)
        f.write("}\n")

    # k-epsilon fields (used when constant/turbulenceProperties selects RAS kEpsilon)
    walls = ("walls", "tube")
    inlets = plates + ["nozzle"]
    for name, cls, dims, internal, inlet, wall, out in (
            ("k", "volScalarField", "[0 2 -2 0 0 0 0]", 1e-4,
             "type turbulentIntensityKineticEnergyInlet; intensity 0.05; value uniform 1e-4;",
             "type kqRWallFunction; value uniform 1e-4;", "type inletOutlet; inletValue uniform 1e-4; value uniform 1e-4;"),
            ("epsilon", "volScalarField", "[0 2 -3 0 0 0 0]", 1e-3,
             "type turbulentMixingLengthDissipationRateInlet; mixingLength %g; value uniform 1e-3;" % (0.07 * a.tube_inner),
             "type epsilonWallFunction; value uniform 1e-3;", "type inletOutlet; inletValue uniform 1e-3; value uniform 1e-3;"),
            ("nut", "volScalarField", "[0 2 -1 0 0 0 0]", 0,
             "type calculated; value uniform 0;", "type nutkWallFunction; value uniform 0;", "type calculated; value uniform 0;")):
        with open(os.path.join(a.out, "0", name), "w") as f:
            f.write(foam_header(cls, name))
            f.write("dimensions %s;\ninternalField uniform %g;\nboundaryField\n{\n" % (dims, internal))
            for q in inlets:
                f.write("    %s { %s }\n" % (q, inlet))
            for q in walls:
                f.write("    %s { %s }\n" % (q, wall))
            f.write("    outlet { %s }\n}\n" % out)

    # DEM walls
    md = os.path.join(a.out, "meshes")
    os.makedirs(md, exist_ok=True)
    nseg = a.tube_segments or tube_segments(a.min_grain)
    tube = band(ri, zb, ri, zt, nseg) + band(ro, zb, ro, zt, nseg) + disk(ri, ro, zb, nseg, up=False) + disk(ri, ro, zt, nseg)
    write_stl(os.path.join(md, "tube.stl"), tube, "tube")
    rn = 0.5 * a.nozzle_diameter
    write_stl(os.path.join(md, "nozzle.stl"), band(rn, 0.0, rn, zn, 16) + disk(0.0, rn, zn, 16), "nozzle")
    zc = zb + a.count_height
    write_stl(os.path.join(md, "count.stl"), disk(0.0, ri, zc, FINE_SEGMENTS), "count")
    zc2 = zb + a.count_height2 if a.count_height2 else 0.0
    if zc2:
        write_stl(os.path.join(md, "count2.stl"), disk(0.0, ri, zc2, FINE_SEGMENTS), "count2")
    write_stl(os.path.join(md, "gap.stl"), band(0.5 * (ri + ro), 0.0, 0.5 * (ri + ro), zb, FINE_SEGMENTS), "gap")

    # LIGGGHTS variables
    rz = min(0.5 * a.refine_zone[0], R)
    hz = min(a.refine_zone[1], H)
    ls = a.spray_length
    with open(os.path.join(a.out, "wurster_geometry.in"), "w") as f:
        f.write("# written by scripts/make_wurster.py: the geometry of this case (metres)\n")
        for k, v in (("R", R), ("H", H), ("tube_ri", ri), ("tube_ro", ro), ("tube_z0", zb), ("tube_z1", zt),
                     ("nozzle_r", rn), ("nozzle_z", zn), ("spray_z0", zn), ("spray_zm", zn + 0.5 * ls),
                     ("spray_z1", zn + ls), ("spray_r", 0.5 * ls * math.tan(math.radians(0.5 * a.spray_angle))),
                     ("refine_r", rz), ("refine_h", hz), ("count_z", zc), ("count2_z", zc2), ("fill", a.fill), ("cell", h)):
            f.write("variable w_%-9s equal %.9g\n" % (k, v))
    area = math.pi * (R * R - ro * ro + ri * ri)
    nparticles = 0.6 * area * a.fill / (math.pi / 6 * a.max_grain ** 3)
    # paths inside this checkout are written relative to it: the record names no machine
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

    def shown(v):
        p = os.path.abspath(v) if isinstance(v, str) and os.path.isabs(v) else None
        return os.path.relpath(p, root) if p and (p + os.sep).startswith(root + os.sep) else v

    with open(os.path.join(a.out, "geometry.txt"), "w") as f:
        f.write("command: make_wurster.py %s\n" % " ".join(shown(w) for w in (argv if argv is not None else sys.argv[1:])))
        for k, v in sorted(vars(a).items()):
            f.write("%s = %s\n" % (k, shown(v)))
        f.write("snapped: cell %.6g m (%d x %d x %d), vessel height %.6g m, nozzle tip z %.6g m, nozzle column "
                "%.4g m square (equivalent radius %.4g m)\n" % (h, n, n, nz, H, zn, h, rn_eq))
        f.write("cells %d; faces per patch %s\n" % (len(m.cells), counts))
        f.write("tube mesh: %d segments\n" % nseg)
        f.write("particles of %g m in a settled bed (packing 0.6) of height %g m: about %d\n"
                % (a.max_grain, a.fill, nparticles))
    print("make_wurster: %d cells (cell %.4g m), about %d particles of %g m in the bed; written to %s"
          % (len(m.cells), h, nparticles, a.max_grain, a.out))


if __name__ == "__main__":
    main()
