#!/usr/bin/env python3
"""The adapt criterion's geometry (physics/constriction.h: Constriction::bounds and distance) at two
revisions of the header, timed in one invocation.

  scripts/bench/geometry.py [--base REV] [--reps 5] [--points 200000]

Compiles one small driver twice, against the working tree's physics/ and against physics/ as
it was at --base (default HEAD), and runs the two interleaved (A B A B ...). The driver builds
the conical example's kind of constriction (a ring band of 96 triangles, 25 mm across) and a
slot (2 triangles), draws points in a box around each, and per point takes the bounds and,
where they do not decide, the distance, as fix mcg/adapt does. Prints the median time per
point of each and their ratio (working tree over base), and a checksum of the distances that
must agree to round-off.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from mcgtools.revision import git_revision, machine  # noqa: E402

DRIVER = r"""
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>
#if __has_include("constriction.h")
#include "constriction.h"
#else
#include "adapt.h"  // before the constriction had its own header
#endif
using namespace mcg;
static Triangle tri(double ax, double ay, double az, double bx, double by, double bz, double cx, double cy, double cz)
{
  Triangle t;
  const double v[9] = {ax, ay, az, bx, by, bz, cx, cy, cz};
  for (int d = 0; d < 3; ++d) { t.a[d] = v[d]; t.b[d] = v[3 + d]; t.c[d] = v[6 + d]; }
  return t;
}
int main(int argc, char **argv)
{
  const int npts = std::atoi(argv[1]);
  std::vector<Triangle> band;
  const int n = 48;
  const double r = 0.0125;
  for (int k = 0; k < n; ++k) {
    const double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n;
    band.push_back(tri(r * cos(a0), r * sin(a0), 0, r * cos(a1), r * sin(a1), 0, r * cos(a1), r * sin(a1), 0.01));
    band.push_back(tri(r * cos(a0), r * sin(a0), 0, r * cos(a1), r * sin(a1), 0.01, r * cos(a0), r * sin(a0), 0.01));
  }
  const Constriction ring(band);
  const Constriction slot({tri(0, 0, 0, 0.01, 0, 0, 0.01, 0.04, 0), tri(0, 0, 0, 0.01, 0.04, 0, 0, 0.04, 0)});
  std::mt19937 g(5);
  std::uniform_real_distribution<double> u(-0.04, 0.04);
  std::vector<double> p(3 * npts);
  for (double &x : p) x = u(g);
  double sum = 0.0;
  const double d_ref = 0.02;  // refine within 20 mm: the bounds decide the far points
  const auto t0 = std::chrono::steady_clock::now();
  for (const Constriction *c : {&ring, &slot})
    for (int i = 0; i < npts; ++i) {
      double lo, hi;
      c->bounds(&p[3 * i], lo, hi);
      sum += lo >= d_ref ? lo : c->distance(&p[3 * i]);
    }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%.9g %.17g\n", s / (2.0 * npts), sum);
  return 0;
}
"""


def build(physics, wd, name):
    src = os.path.join(wd, "driver.cpp")
    with open(src, "w") as f:
        f.write(DRIVER)
    exe = os.path.join(wd, name)
    subprocess.run(["g++", "-O3", "-DNDEBUG", "-std=c++17", "-I", physics, "-I", "/usr/include/eigen3", src, "-o", exe],
                   check=True)
    return exe


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--base", default="HEAD")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--points", type=int, default=200000)
    a = ap.parse_args()
    wd = tempfile.mkdtemp(prefix="mcggeom-")
    base = os.path.join(wd, "base_physics")
    os.makedirs(base)
    names = subprocess.run(["git", "-C", ROOT, "ls-tree", "--name-only", a.base, "src-plugin/physics/"],
                           stdout=subprocess.PIPE, check=True).stdout.decode().split()
    for path in names:
        data = subprocess.run(["git", "-C", ROOT, "show", "%s:%s" % (a.base, path)], stdout=subprocess.PIPE,
                              check=True).stdout
        with open(os.path.join(base, os.path.basename(path)), "wb") as f:
            f.write(data)
    exes = {"base": build(base, wd, "base"), "tree": build(os.path.join(ROOT, "src-plugin", "physics"), wd, "tree")}
    times = {"base": [], "tree": []}
    sums = {}
    for _ in range(a.reps):
        for k in ("base", "tree"):
            t, s = subprocess.run([exes[k], str(a.points)], stdout=subprocess.PIPE, check=True).stdout.split()
            times[k].append(float(t))
            sums[k] = float(s)
    print("adapt geometry, %d points x 2 constrictions, %d repetitions interleaved; %s; base %s, tree %s"
          % (a.points, a.reps, machine(), a.base, git_revision()))
    for k in ("base", "tree"):
        print("  %-4s  median %.4g s per point  (%s)  checksum %.17g" % (k, statistics.median(times[k]),
                                                                         " ".join("%.4g" % t for t in times[k]), sums[k]))
    print("  ratio tree / base: %.3f; checksums differ by %.2g (relative)"
          % (statistics.median(times["tree"]) / statistics.median(times["base"]),
             abs(sums["tree"] - sums["base"]) / abs(sums["base"])))


if __name__ == "__main__":
    main()
