"""ASCII STL surfaces for mesh walls and counting faces (fix mesh/surface, fix massflow/mesh)."""
import math


def stl_text(tris, name="surface"):
    """ASCII STL of triangles ((x, y, z), (x, y, z), (x, y, z)); each facet's normal from its
    vertex order (right-hand rule)"""
    out = ["solid %s" % name]
    for a, b, c in tris:
        u = [b[i] - a[i] for i in range(3)]
        v = [c[i] - a[i] for i in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        ln = math.sqrt(sum(x * x for x in n)) or 1.0
        out.append("facet normal %.9g %.9g %.9g" % tuple(x / ln for x in n))
        out.append(" outer loop")
        out += ["  vertex %.9g %.9g %.9g" % tuple(p) for p in (a, b, c)]
        out.append(" endloop")
        out.append("endfacet")
    out.append("endsolid %s" % name)
    return "\n".join(out) + "\n"


def write_stl(path, tris, name="surface"):
    with open(path, "w") as f:
        f.write(stl_text(tris, name))


def rect(x0, x1, y0, y1, z):
    """the rectangle [x0, x1] x [y0, y1] at height z, normal +z: two triangles"""
    return [((x0, y0, z), (x1, y0, z), (x1, y1, z)), ((x0, y0, z), (x1, y1, z), (x0, y1, z))]


def square_x(x, half):
    """the square |y|, |z| <= half in the plane at x, normal +x: two triangles"""
    h = half
    p = [(x, -h, -h), (x, h, -h), (x, h, h), (x, -h, h)]
    return [(p[0], p[1], p[2]), (p[0], p[2], p[3])]


def ring(r, z, n):
    """n points on the circle of radius r about the z axis at height z"""
    return [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n), z) for k in range(n)]


def band(r0, z0, r1, z1, n):
    """a conical (or cylindrical) band of n segments, cut into rings so that no triangle is
    more than about 20 times as long as it is wide (LIGGGHTS refuses slivers)"""
    width = 2 * math.pi * max(r0, r1) / n
    length = math.hypot(r1 - r0, z1 - z0)
    nz = max(1, int(math.ceil(length / (20.0 * width))))
    tris = []
    for j in range(nz):
        f0, f1 = j / nz, (j + 1) / nz
        a = ring(r0 + f0 * (r1 - r0), z0 + f0 * (z1 - z0), n)
        b = ring(r0 + f1 * (r1 - r0), z0 + f1 * (z1 - z0), n)
        for k in range(n):
            k1 = (k + 1) % n
            tris += [(a[k], a[k1], b[k1]), (a[k], b[k1], b[k])]
    return tris
