"""The scenes the MCG integration tests share: a periodic box with a floor (base), a poured
bed (fill), single grains, the state and level lines they print, and the energy budget that
every hard case asserts."""
import math
import os
import random
import unittest

from mcgtools import stl

import mcg_harness as H

DP, RHO, KN = 0.001, 2500.0, 1000.0


MP = RHO * math.pi / 6 * DP ** 3  # primary particle mass


def base(lx=0.012, ly=0.012, lz=0.03, boundary="p p f", law="l2", growth=0.015, mu=0.5, gravity=True,
         floor=True, lid=False, dt=3e-6, skin=0.0003, mesh_floor=False, growth_steps=1, rule=None, rate=None, extra=""):
    s = """atom_style    granular
atom_modify   map array
boundary      {boundary}
newton        off
communicate   single vel yes
units         si
region        domain block 0 {lx} 0 {ly} 0 {lz} units box
create_box    2 domain
neighbor      {skin} bin
neigh_modify  delay 0
fix  m1 all property/global kn peratomtypepair 2 {kn} {kn} {kn} {kn}
fix  m2 all property/global kt peratomtypepair 2 {kn} {kn} {kn} {kn}
fix  m3 all property/global coefficientRestitution peratomtypepair 2 0.9 0.9 0.9 0.9
fix  m4 all property/global coefficientFriction peratomtypepair 2 {mu} {mu} {mu} {mu}
fix  cg all mcg/factor dp {dp} growth {growth} growth_steps {gs}{rule}{extra} lost error
pair_style  gran model hooke/cg tangential history/cg scaling {law}
pair_coeff  * *
timestep    {dt}
fix  integr all nve/sphere
compute pl all pair/gran/local delta
compute dmax all reduce max c_pl[1]
compute rke all erotate/sphere
variable etot equal ke+c_rke
variable px equal mass(all)*vcm(all,x)
variable py equal mass(all)*vcm(all,y)
variable pz equal mass(all)*vcm(all,z)
variable pe equal mass(all)*9.81*xcm(all,z)
thermo_style custom step atoms ke c_rke v_etot
thermo 10000
""".format(boundary=boundary, lx=lx, ly=ly, lz=lz, kn=KN, mu=mu, dp=DP, growth=growth, law=law, dt=dt, skin=skin, gs=growth_steps,
           rule=(" growth_rule %s" % rule if rule else "") + (" growth_rate %s" % rate if rate else ""),
           extra=(" " + extra if extra else ""))
    wall = "model hooke/cg tangential history/cg"
    if floor and not mesh_floor:
        s += "fix floor all wall/gran %s primitive type 2 zplane 0.0 scaling %s\n" % (wall, law)
    if mesh_floor:
        s += "fix fmesh all mesh/surface file floor.stl type 2\n"
        s += "fix floor all wall/gran %s mesh n_meshes 1 meshes fmesh scaling %s\n" % (wall, law)
    if lid:
        s += "fix lid all wall/gran %s primitive type 2 zplane %g scaling %s\n" % (wall, lz, law)
    if gravity:
        s += "fix grav all gravity 9.81 vector 0 0 -1\n"
    return s


def fill(d, frac, zlo, zhi, lx=0.012, ly=0.012, seed_k=0):
    primes = [15485863, 15485867, 49979687, 49979693]
    return """fix pts all particletemplate/sphere {p1} atom_type 1 density constant {rho} radius constant {r}
fix pdd all particledistribution/discrete {p2} 1 pts 1.0
region fillr block 0 {lx} 0 {ly} {zlo} {zhi} units box
fix ins all insert/pack seed {p3} distributiontemplate pdd insert_every once overlapcheck yes volumefraction_region {f} region fillr
""".format(p1=primes[seed_k], p2=primes[seed_k + 1], p3=primes[seed_k + 2], rho=RHO, r=d / 2, lx=lx, ly=ly,
           zlo=zlo, zhi=zhi, f=frac)


def floor_stl(lx, ly):
    """a floor at z = 0 reaching 1 mm beyond the box [0, lx] x [0, ly] on each side"""
    return stl.stl_text(stl.rect(-0.001, lx + 0.001, -0.001, ly + 0.001, 0.0), "floor")


STATE = 'run 0 post no\nprint "MCG {tag} $(count(all)) $(mass(all)) $(f_cg[2]) $(f_cg[6]) $(f_cg[7]) $(f_cg[8]) ' \
        '$(v_px) $(v_py) $(v_pz) $(v_etot)"\n'


def state(out, tag):
    v = H.marked(out, tag)
    return dict(n=v[0], mass=v[1], rep=v[2], shrunk=v[3], nref=v[4], ncoa=v[5], p=v[6:9], e=v[9])


def series(path):
    return H.read_table(path)


def work_bound(n_children, d_child, threshold, z=12, start=2 - math.sqrt(3)):
    """the most work the growth rule can do: every child pushes each of z neighbours with at
    most kn * threshold * d over its radial growth (1 - start) d / 2"""
    return n_children * z * KN * threshold * d_child * 0.5 * (1 - start) * d_child


# what may feed the kinetic energy, sampled with it (columns appended to a track): the work
# growth did on contacts, what the refinements and coarsenings added (the audit, translation
# and rotation), what growth did to the growers' spin, and the potential energy (gravity)
BUDGET = "f_cg[10] f_cg[11] f_cg[12] f_cg[14] f_cg[15] f_cg[17] f_cg[20] v_pe"


G = 9.81  # base(): gravity along -z


def assert_energy_budget(tc, rows, ke_col, e0, pe0, gravity=True, work_col=None):
    """Energy can only be dissipated: at every sample the kinetic energy is at most the initial
    e0, plus growth's work, plus what the level changes added (kinetic energy, and the
    potential energy g sum m z their placements added), plus the potential energy given up
    since (the last 8 columns of each row, BUDGET). Up to 1 % of the largest budget: the
    velocity-Verlet energy error at contacts (measured: 5e-10 J of budgets above 1e-5 J). Break
    caught: an injection of energy that neither the audit nor growth's work accounts for (a
    child born overlapping a neighbour it did not inherit, a spin added without the audit).
    work_col: a column with the work a moving wall did since e0 (added to the budget)."""
    worst, top = -1e300, 0.0
    for r in rows:
        w, kr1, kr2, kc1, kc2, grot, mz, pe = r[-8:]
        budget = e0 + w + kr1 + kr2 + kc1 + kc2 + grot + ((G * mz + pe0 - pe) if gravity else 0.0)
        if work_col is not None:
            budget += r[work_col]
        top = max(top, budget)
        worst = max(worst, r[ke_col] - budget)
    tc.assertLess(worst, 0.01 * top, "kinetic energy above its budget by %g J (budget up to %g J)" % (worst, top))


def gas(n_d, d, frac, lx, ly, lz, seed_k=0):
    return fill(d, frac, 0.0005, lz - 0.0005, lx=lx, ly=ly, seed_k=seed_k)


def single(i, x, y, z, d, vx=0.0, vy=0.0, vz=0.0):
    return ("create_atoms 1 single %.12g %.12g %.12g units box\nset atom %d diameter %.12g density %g\n"
            "set atom %d vx %g vy %g vz %g\n") % (x, y, z, i, d, RHO, i, vx, vy, vz)


def levels_of(out, tag, nlev=6):
    """'MCG tag' line with f_cg[k][1], f_cg[k][2] pairs"""
    v = H.marked(out, tag)
    return {round(v[2 * k], 6): v[2 * k + 1] for k in range(len(v) // 2) if v[2 * k + 1] > 0}


LEVELS = 'run 0 post no\nprint "MCG {tag} ' + " ".join("$(f_cg[%d][1]) $(f_cg[%d][2])" % (k, k) for k in range(1, 9)) + '"\n'


COUNTERS = 'print "MCG {tag} $(f_fine) $(f_cg[10])"\n'


# per-atom angular momentum about z of a sphere, I = 0.4 m r^2
TRACK = """variable lz atom 0.4*mass*r^2*omegaz
compute lzsum all reduce sum v_lz
variable wz atom omegaz
variable ra atom r
compute wmax all reduce max v_wz
compute wmin all reduce min v_wz
compute rmin all reduce min v_ra
variable wmax equal c_wmax
variable wmin equal c_wmin
variable rmin equal c_rmin
variable ket equal ke
variable ker equal c_rke
variable lzt equal c_lzsum
variable nsh equal f_cg[6]
fix track all ave/time 1 1 1 v_ket v_ker v_lzt v_wmax v_wmin v_rmin v_nsh file track.txt
"""


# after one step, every grain is refined toward factor 1 (checked every 10 steps) and tracked
# for 3000 steps; the state is printed as 'MCG after'
REFINE_ALL = "run 1\n" + TRACK + """
region zone block INF INF INF INF INF INF units box
fix ref all mcg/refine region zone target 1 every 10
run 3000
""" + STATE.format(tag="after")
