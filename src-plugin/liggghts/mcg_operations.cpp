/* liggghts-mcg: the two level changes, shared by the zone fixes and fix mcg/adapt.
   GPL-2.0-or-later, as LIGGGHTS. */

#include "mcg_operations.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mcg_factor.h"
#include "mcg_entities.h"
#include "update.h"

#include "audit.h"
#include "pairing.h"
#include "refine_pattern.h"
#include "split_spin.h"

namespace LIGGGHTS_MCG {

void refine_entity(LAMMPS *lmp, FixMcgFactor *factor, Entities &e, int p, double target, const RefineOptions &opt)
{
  Atom *atom = lmp->atom;
  const double l = factor->factor()[p];
  mcg::RefinePattern pat = opt.touching ? mcg::refine_pattern_touching(l, target) : mcg::refine_pattern(l, target);
  if (pat.k <= 0) return;  // unreachable targets are refused by the callers' level checks
  if (opt.random)
    mcg::rotate_pattern(pat, mcg::pattern_rotation(opt.seed, (unsigned long long)atom->tag[p],
                                                   (unsigned long long)lmp->update->ntimestep));
  // copies: the atom arrays may be reallocated by create_atom
  const double R = atom->radius[p], m = atom->rmass[p];
  const double xp[3] = {atom->x[p][0], atom->x[p][1], atom->x[p][2]};
  const double v[3] = {atom->v[p][0], atom->v[p][1], atom->v[p][2]};
  const double r_reg = 0.5 * pat.child_factor * factor->primary_diameter(atom->type[p]);
  // the pattern is laid out at the parent's current radius R: a parent still growing (shrunk)
  // gives children that start smaller, inside its current sphere (no new overlap)
  const double rs = std::min(pat.start_radius * R, r_reg);
  // the paper's spin rule (omega l_parent / l_child) holds at the regular sizes; growth keeps
  // I omega, so a shrunk parent spins (R_reg / R)^2 faster than it will at its regular size,
  // and a child is born spinning (r_reg / rs)^2 faster than it will once grown
  // (spin rigid: the children turn with the parent as one rigid body, keeping its angular
  // momentum, never faster than it: split_spin.h)
  const double R_reg = factor->regular_radius(p);
  const double s = l / pat.child_factor *
                   (factor->keeps_spin() ? (r_reg / rs) * (r_reg / rs) * (R / R_reg) * (R / R_reg) : 1.0);
  double w[3] = {atom->omega[p][0] * s, atom->omega[p][1] * s, atom->omega[p][2] * s};
  if (opt.rigid) {
    const Eigen::Vector3d wr =
        mcg::rigid_split_spin(pat, rs / R, Eigen::Vector3d(atom->omega[p][0], atom->omega[p][1], atom->omega[p][2]));
    for (int d = 0; d < 3; ++d) w[d] = wr[d];
  }
  mcg::Change audit;  // about the parent's centre, which is the children's
  audit.events = 1;
  audit.add(-1.0, m, xp, v, atom->omega[p], R, xp);
  double m_left = m;
  for (int c = 0; c < pat.k; ++c) {
    const double xc[3] = {xp[0] + R * pat.pos[c][0], xp[1] + R * pat.pos[c][1], xp[2] + R * pat.pos[c][2]};
    const double mc = (c == pat.k - 1) ? m_left : m / pat.k;  // the masses add up to m exactly
    m_left -= mc;
    double vc[3] = {v[0], v[1], v[2]};
    if (opt.rigid) {  // v + w x d
      const double d[3] = {xc[0] - xp[0], xc[1] - xp[1], xc[2] - xp[2]};
      vc[0] += w[1] * d[2] - w[2] * d[1];
      vc[1] += w[2] * d[0] - w[0] * d[2];
      vc[2] += w[0] * d[1] - w[1] * d[0];
    }
    e.create_from(p, xc, rs, pat.child_factor, mc, vc, w);
    audit.add(1.0, mc, xc, vc, w, rs, xp);
  }
  e.remove(p);
  factor->audit(FixMcgFactor::ZoneOp::Refine, audit);
}

std::vector<double> allgather_rows(MPI_Comm world, const std::vector<double> &mine, int width, std::vector<int> &from)
{
  int nprocs = 1;
  MPI_Comm_size(world, &nprocs);
  int count = (int)mine.size();
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; ++p) displs[p] = displs[p - 1] + counts[p - 1];
  const int total = displs[nprocs - 1] + counts[nprocs - 1];
  std::vector<double> all(total);
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, world);
  from.clear();
  for (int p = 0; p < nprocs; ++p)
    for (int k = 0; k < counts[p] / width; ++k) from.push_back(p);
  return all;
}

/* The candidates of every rank are gathered (position, key, search radius, tag, radius: 7
   numbers each), and every rank pairs the same global set by the same rule (physics/pairing.h, in
   tag order, minimum-image distances along periodic axes): the pairs do not depend on the
   decomposition, and a pair across a rank boundary or a periodic boundary is made like any
   other. The owner of the lower-tag partner a makes the grain, at the place and with the
   radius of the partner `place` picks (b's place: a's plus the minimum-image distance to b;
   the grain may then lie on another rank, and the exchange that follows moves it there); the
   owner of b sends b's record (mass, velocities, groups, properties) to it and deletes b. */
int coarsen_candidates(LAMMPS *lmp, FixMcgFactor *factor, Entities &e, const std::vector<int> &candidates, double search,
                       mcg::Placement place)
{
  Atom *atom = lmp->atom;
  Domain *domain = lmp->domain;
  MPI_Comm world = lmp->world;
  const int me = lmp->comm->me;
  const int ntypes = atom->ntypes;
  const int NC = 7;
  std::vector<double> mine;
  for (int i : candidates) {
    const double l = factor->factor()[i];
    const double rec[NC] = {atom->x[i][0], atom->x[i][1], atom->x[i][2],
                            (double)mcg::pairing_key(l, atom->type[i], ntypes),
                            search * l * factor->primary_diameter(atom->type[i]), (double)atom->tag[i],
                            atom->radius[i]};
    mine.insert(mine.end(), rec, rec + NC);
  }
  std::vector<int> from;  // owner rank of every gathered candidate
  const std::vector<double> all = allgather_rows(world, mine, NC, from);
  const int n = (int)from.size();
  if (n < 2) return 0;
  std::vector<mcg::Candidate> cand(n);
  std::vector<double> radius(n);
  for (int k = 0; k < n; ++k) {
    radius[k] = all[(size_t)NC * k + 6];
    const double *r = &all[(size_t)NC * k];
    mcg::Candidate &c = cand[k];
    for (int d = 0; d < 3; ++d) c.x[d] = r[d];
    c.key = (long long)r[3];
    c.search = r[4];
    c.id = (long)r[5];
  }
  mcg::PairBox box;
  for (int d = 0; d < 3; ++d) {
    box.periodic[d] = domain->periodicity[d] != 0;
    box.lo[d] = domain->boxlo[d];
    box.len[d] = domain->prd[d];
  }
  const std::vector<std::pair<int, int>> pairs = mcg::pair_nearest(cand, box);

  // this rank's candidates are a contiguous block of the gathered list
  int first = 0;
  while (first < n && from[first] != me) ++first;
  auto local = [&](int k) { return candidates[k - first]; };

  // records of the partners b whose a lives on another rank
  const int NR = e.record_size();
  std::vector<double> out;
  for (const std::pair<int, int> &pr : pairs) {
    if (from[pr.second] != me || from[pr.first] == me) continue;
    const int b = local(pr.second);
    out.push_back((double)atom->tag[b]);
    out.resize(out.size() + NR);
    e.pack_record(b, &out[out.size() - NR]);
  }
  std::vector<int> rfrom;
  const std::vector<double> remote = allgather_rows(world, out, NR + 1, rfrom);
  std::unordered_map<long, const double *> by_tag;
  for (size_t q = 0; q < rfrom.size(); ++q) by_tag[(long)remote[q * (NR + 1)]] = &remote[q * (NR + 1) + 1];
  std::vector<double> brec(NR);
  int made = 0;

  for (const std::pair<int, int> &pr : pairs) {
    if (from[pr.second] == me) e.remove(local(pr.second));
    if (from[pr.first] != me) continue;
    const int a = local(pr.first);  // the lower tag, processed first
    const double *rb = nullptr;
    if (from[pr.second] == me) {
      e.pack_record(local(pr.second), brec.data());
      rb = brec.data();
    } else {
      const auto it = by_tag.find(cand[pr.second].id);
      if (it != by_tag.end()) rb = it->second;
      if (!rb) lmp->error->one(FLERR, "MCG coarsening: the record of a partner on another rank did not arrive");
    }
    const Record B(rb);
    const double ma = atom->rmass[a], mb = B.mass(), m = ma + mb;
    // the grain's place and start radius: those of a or of b
    const bool at_b = place == mcg::Placement::Random && mcg::place_at_second(cand[pr.first].id, cand[pr.second].id);
    double xg[3] = {atom->x[a][0], atom->x[a][1], atom->x[a][2]};
    if (at_b)
      for (int d = 0; d < 3; ++d) {
        double dx = cand[pr.second].x[d] - cand[pr.first].x[d];
        if (box.periodic[d]) dx -= box.len[d] * std::round(dx / box.len[d]);
        xg[d] += dx;
      }
    const double rg = at_b ? radius[pr.second] : atom->radius[a];
    const double l = mcg::bundled_factor(factor->factor()[a]);
    // the paper's rule w = (w1 + w2) / (2 cbrt 2) holds at the regular size; growth from the
    // start radius keeps I omega, so the grain is born (r_reg / r_start)^2 faster
    const double r_reg = 0.5 * l * factor->primary_diameter(atom->type[a]);
    const double w_scale = 1.0 / (2.0 * std::cbrt(2.0)) * (factor->keeps_spin() ? (r_reg / rg) * (r_reg / rg) : 1.0);
    double v[3], w[3];
    for (int d = 0; d < 3; ++d) {
      v[d] = (ma * atom->v[a][d] + mb * B.v()[d]) / m;
      w[d] = (atom->omega[a][d] + B.omega()[d]) * w_scale;
    }
    // the audit about the partners' centre of mass (b at its minimum-image place beside a)
    double xb[3], c[3];
    for (int d = 0; d < 3; ++d) {
      double dx = cand[pr.second].x[d] - cand[pr.first].x[d];
      if (box.periodic[d]) dx -= box.len[d] * std::round(dx / box.len[d]);
      xb[d] = atom->x[a][d] + dx;
      c[d] = (ma * atom->x[a][d] + mb * xb[d]) / m;
    }
    mcg::Change audit;
    audit.events = 1;
    audit.add(-1.0, ma, atom->x[a], atom->v[a], atom->omega[a], atom->radius[a], c);
    audit.add(-1.0, mb, xb, B.v(), B.omega(), radius[pr.second], c);
    audit.add(1.0, m, xg, v, w, rg, c);
    factor->audit(FixMcgFactor::ZoneOp::Coarsen, audit);
    e.create_merged(a, rb, xg, rg, l, v, w);
    e.remove(a);
    ++made;
  }
  return made;
}

}  // namespace LIGGGHTS_MCG
