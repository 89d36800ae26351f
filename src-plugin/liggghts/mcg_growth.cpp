/* liggghts-mcg: growth of shrunk entities back to their regular size.  GPL-2.0-or-later. */

#include "mcg_growth.h"

#include <cmath>
#include <cstring>
#include <algorithm>
#include <utility>

#include "atom.h"
#include "comm.h"
#include "fix_mcg_factor.h"
#include "fix_mesh_surface.h"
#include "fix_neighlist_mesh.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "mcg_contact_table.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "primitive_wall.h"
#include "tri_mesh.h"
#include "update.h"

using namespace LIGGGHTS_MCG;

static const double SHRUNK = 1.0 - mcg::GROWN_TOL;  // radius below this fraction of the regular one: growing

Growth::Growth(LAMMPS *lmp, FixMcgFactor *factor, const Settings &s) :
  Pointers(lmp), factor_(factor), s_(s), ngrow_global_(0), slack_(0.0), near_ok_(false), walls_dirty_(true),
  max_overlap_ratio_(0.0), work_(0.0), t_(0.0), t_collect_(0.0), last_eval_(-1)
{}

void Growth::init()
{
  primitive_walls_.clear();
  for (int k = 0; k < modify->nfix; ++k)
    if (strncmp(modify->fix[k]->style, "wall/gran", 9) == 0) {
      FixWallGran *w = static_cast<FixWallGran *>(modify->fix[k]);
      if (!w->is_mesh_wall() && w->primitiveWall()) primitive_walls_.push_back(w->primitiveWall());
    }
}

/* normal stiffness of a contact between types and factor levels (the pair model's table) */
double Growth::kn(int itype, int jtype, int li, int lj) const
{
  ContactTable *t = factor_->pair_table();
  return t ? t->kn_levels(itype, jtype, li, lj) : 0.0;
}

void Growth::collect()
{
  const double t0 = MPI_Wtime();
  const int nlocal = atom->nlocal;
  const double *const radius = atom->radius;
  grow_.clear();
  for (int i = 0; i < nlocal; ++i)
    if (radius[i] < factor_->regular_radius(i) * SHRUNK) grow_.push_back(i);
  bigint mine = grow_.size();
  MPI_Allreduce(&mine, &ngrow_global_, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const size_t ng = grow_.size();
  tri_.assign(ng, std::vector<TriRef>());
  hold_.resize(4 * ng);
  walls_dirty_ = true;
  max_overlap_ratio_ = 0.0;
  near_ok_ = false;
  near_start_.assign(ng + 1, 0);
  near_.clear();
  if (ng > 0) {  // nothing more where nothing grows
    slot_.assign(nlocal, -1);
    // regular radii of all local and ghost atoms (they change only with a level, which
    // re-neighbours): a look reads them for every neighbour
    const int nall = nlocal + atom->nghost;
    rreg_.resize(nall);
    for (int j = 0; j < nall; ++j) rreg_[j] = factor_->regular_radius(j);
    // per grower, what its looks read until the next build: its own contact's stiffness and
    // (relax) its growth per step in contact, from the relaxation time of a same-level
    // partner of its mass (levels, masses and the time step change only with a build)
    kii_.resize(ng);
    rate1_.resize(ng);
    const int *const type = atom->type;
    const int *const level = factor_->level();
    for (size_t k = 0; k < ng; ++k) {
      const int i = grow_[k];
      slot_[i] = (int)k;
      for (int d = 0; d < 3; ++d) hold_[4 * k + d] = atom->x[i][d];
      hold_[4 * k + 3] = radius[i];
      kii_[k] = kn(type[i], type[i], level[i], level[i]);
      const double tc = kii_[k] > 0.0 ? M_PI * std::sqrt(0.5 * atom->rmass[i] / kii_[k]) : 0.0;
      rate1_[k] = mcg::relax_rate(s_.rate, rreg_[i], update->dt, tc);
    }
    // the near lists leave a quarter of the skin for motion: they hold until some atom has
    // moved by an eighth of it, a quarter of what a neighbour build allows
    slack_ = 0.25 * neighbor->skin;
    select_near();
  }
  const double dt_collect = MPI_Wtime() - t0;
  t_ += dt_collect;
  t_collect_ += dt_collect;
}

/* grower i's neighbour j (local or ghost, from the pair list) is near when it may come within
   the look's reach before some atom has moved by slack/2 (mcg::near_reach); only where some
   entity grows */
void Growth::select_near()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const double *const xs = atom->x ? atom->x[0] : nullptr;  // contiguous: xs + 3 j is x[j]
  const double *const radius = atom->radius;
  xnear_.assign(xs, xs + 3 * (size_t)nall);
  const size_t ng = grow_.size();
  near_start_.assign(ng + 1, 0);
  near_.clear();
  {
    auto is_near = [&](int i, int j) {
      const double r = radius[i], r_reg = rreg_[i], r_reg_j = rreg_[j];
      const bool growing_j = radius[j] < r_reg_j * SHRUNK;
      const double reach = mcg::near_reach(r, r_reg, radius[j], r_reg_j, growing_j, slack_);
      const double *const xi = xs + 3 * i, *const xj = xs + 3 * j;
      const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
      return dx * dx + dy * dy + dz * dz < reach * reach;
    };
    // the pair's half list (newton off): each local pair once, local-ghost pairs on both
    // ranks. The near pairs in list order, then sorted by grower (stable).
    std::vector<std::pair<int, int> > &pairs = pairs_;  // (grower slot, neighbour); kept: no reallocation
    pairs.clear();
    NeighList *list = force->pair->list;
    for (int ii = 0; ii < list->inum; ++ii) {
      const int i = list->ilist[ii];
      const int *const jlist = list->firstneigh[i];
      const int jnum = list->numneigh[i];
      const int si = slot_[i];
      for (int jj = 0; jj < jnum; ++jj) {
        const int j = jlist[jj] & NEIGHMASK;
        const int sj = j < nlocal ? slot_[j] : -1;
        if (si < 0 && sj < 0) continue;
        if (si >= 0 && is_near(i, j)) pairs.emplace_back(si, j);
        if (sj >= 0 && is_near(j, i)) pairs.emplace_back(sj, i);
      }
    }
    for (const auto &pr : pairs) ++near_start_[pr.first + 1];
    for (size_t k = 0; k < ng; ++k) near_start_[k + 1] += near_start_[k];
    near_.resize(pairs.size());
    fill_.assign(near_start_.begin(), near_start_.end() - 1);
    for (const auto &pr : pairs) near_[fill_[pr.first]++] = pr.second;
  }
  near_ok_ = true;
}

/* the near lists hold while no atom has moved by slack/2 since they were taken (a pair then
   closes by less than the slack); a margin of 1e-9 of the slack keeps the rounding out */
bool Growth::near_valid() const
{
  if (!near_ok_) return false;
  const int nall = atom->nlocal + atom->nghost;
  if (xnear_.size() != 3 * (size_t)nall) return false;
  const double *const xs = atom->x ? atom->x[0] : nullptr;  // contiguous: xs + 3 j is x[j]
  const double *const x0 = xnear_.data();
  const double lim = 0.25 * slack_ * slack_ * (1.0 - 1e-9);
  for (int j = 0; j < nall; ++j) {
    const double *const a = xs + 3 * j, *const b = x0 + 3 * j;
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    if (dx * dx + dy * dy + dz * dz >= lim) return false;
  }
  return true;
}

/* mesh triangles near each grower, from the walls' own neighbour lists (built in pre_force) */
void Growth::collect_wall_neighbours()
{
  walls_dirty_ = false;
  if (grow_.empty()) return;  // slot_ is taken only where something grows
  const int nlocal = atom->nlocal;
  const std::vector<int> &slot = slot_;
  for (int f = 0; f < modify->nfix; ++f) {
    if (strncmp(modify->fix[f]->style, "wall/gran", 9) != 0) continue;
    FixWallGran *w = static_cast<FixWallGran *>(modify->fix[f]);
    if (!w->is_mesh_wall()) continue;
    for (int m = 0; m < w->n_meshes(); ++m) {
      FixMeshSurface *mesh = w->mesh_list()[m];
      FixNeighlistMesh *nl = mesh->meshNeighlist();
      if (!nl) continue;
      const int ntri = mesh->triMesh()->sizeLocal() + mesh->triMesh()->sizeGhost();
      for (int t = 0; t < ntri; ++t) {
        const std::vector<int> &c = nl->get_contact_list(t);
        for (size_t q = 0; q < c.size(); ++q)
          if (c[q] < nlocal && slot[c[q]] >= 0) tri_[slot[c[q]]].push_back(TriRef{mesh, t});
      }
    }
  }
}

/* each shrunk entity grows as far as the rule, the overlap cap and the skin allow */
bool Growth::step(bool *reneighbor)
{
  *reneighbor = false;
  if (ngrow_global_ == 0) return false;
  // the relax and free rules need not look every step: a grower moves its neighbours by at
  // most rate_step per step, so it is evaluated every s_.every steps and at the step of each
  // neighbour build (which follows every refinement or bundling), each time by the steps since
  // the last look (at most s_.every: a build brings the look forward, it adds no growth);
  // the paper's rule re-inflates every step
  const bool rated = s_.rule != mcg::GrowthRule::Threshold;
  const int every = rated ? s_.every : 1;
  if (every > 1 && neighbor->ago % every != 0) return false;
  const bigint now = update->ntimestep;
  const int since = last_eval_ < 0 ? every : (int)std::min<bigint>(std::max<bigint>(now - last_eval_, 1), every);
  last_eval_ = now;
  const double t0 = MPI_Wtime();
  int skin_used = 0;
  if (walls_dirty_) collect_wall_neighbours();
  if (!grow_.empty() && !near_valid()) select_near();
  double **const x = atom->x;
  double **const omega = atom->omega;
  double *const radius = atom->radius;
  const int *const type = atom->type;
  const int *const level = factor_->level();
  const double half_skin = 0.5 * neighbor->skin;
  const bool relax = s_.rule == mcg::GrowthRule::Relax;
  ContactTable *const table = factor_->pair_table();
  if (table) table->refresh();
  const bool free_only = s_.rule == mcg::GrowthRule::Free;
  double ratio = 0.0, work = 0.0;
  // the atoms' coordinates are one contiguous array (LAMMPS' 2-d arrays): xs + 3 j is x[j]
  // without the load of the row pointer
  const double *const xs = x ? x[0] : nullptr;
  for (size_t k = 0; k < grow_.size(); ++k) {
    const int i = grow_[k];
    const double r = radius[i], r_reg = rreg_[i];
    if (r >= r_reg) continue;
    const double kii = kii_[k];
    const double rate_step = relax ? since * rate1_[k] : -1.0;
    mcg::GrowthLimit g(r, r_reg, free_only ? 0.0 : s_.threshold, free_only ? 0.0 : rate_step);
    const int *const nb = near_.data() + near_start_[k];
    const int nnb = near_start_[k + 1] - near_start_[k];
    const double xi0 = xs[3 * i], xi1 = xs[3 * i + 1], xi2 = xs[3 * i + 2];
    reach_.clear();  // the neighbours within the look's reach, in list order, with their distances
    for (int q = 0; q < nnb; ++q) {
      const int j = nb[q];
      const double *const xj = xs + 3 * j;
      const double dx = xi0 - xj[0], dy = xi1 - xj[1], dz = xi2 - xj[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      // a neighbour that i cannot touch even at its regular radius (a growing one: sharing
      // the gap) changes nothing: skip it without the square root. The larger of the two
      // reaches is tested first, without looking up j's regular radius.
      const double rj = radius[j];
      const double reach_any = mcg::look_reach(r, r_reg, rj, true);
      if (d2 >= reach_any * reach_any) continue;
      const bool growing_j = rj < rreg_[j] * SHRUNK;
      const double reach = growing_j ? reach_any : mcg::look_reach(r, r_reg, rj, false);
      if (d2 >= reach * reach) continue;
      const double dist = std::sqrt(d2);
      reach_.push_back(Reach{j, dist});
      g.neighbour(dist, rj, growing_j);
    }
    double delta[3];
    hw_.clear();
    for (PrimitiveWall *pw : primitive_walls_) {
      const double h = pw->resolveContact(x[i], r, delta) + r;
      g.wall(h);
      if (h < r_reg) hw_.push_back(h);
    }
    for (const TriRef &t : tri_[k]) {
      int barysign;
      const double h = t.mesh->triMesh()->resolveTriSphereContact(i, t.tri, r, x[i], delta, barysign) + r;
      g.wall(h);
      if (h < r_reg) hw_.push_back(h);
    }
    // the neighbour lists stay valid while displacement + growth since the build <= skin/2
    const double *h = &hold_[4 * k];
    const double disp = std::sqrt((xi0 - h[0]) * (xi0 - h[0]) + (xi1 - h[1]) * (xi1 - h[1]) + (xi2 - h[2]) * (xi2 - h[2]));
    const double budget = h[3] + half_skin - disp - r;
    g.cap(budget);
    if (s_.steps > 1) g.cap(since * r_reg / s_.steps);
    const double r_new = g.radius();
    if (r_new > r) {
      // work done on the contacts (a growing neighbour counts its own increment)
      for (const Reach &n : reach_)
        if (r_new + radius[n.j] > n.dist)
          work += mcg::growth_work(table ? table->kn_current(type[i], type[n.j], level[i], level[n.j]) : 0.0, r, r_new,
                                   radius[n.j], n.dist);
      for (double hh : hw_) work += mcg::growth_work(kii, r, r_new, 0.0, hh);
      // angular momentum kept while the moment of inertia 0.4 m r^2 grows
      if (s_.keep_spin) {
        const double s = mcg::spin_scale(r, r_new);
        for (int d = 0; d < 3; ++d) omega[i][d] *= s;
      }
      radius[i] = r_new;
    }
    // the skin left limited this jump: re-neighbour so that growth can go on
    if (r_new < r_reg && r_new >= r + budget - mcg::RADIUS_ROUNDOFF * r_reg) skin_used = 1;
    ratio = std::max(ratio, g.max_overlap() / (2.0 * r));
  }
  max_overlap_ratio_ = ratio;
  // collective (ngrow_global_ is the same on all ranks): the neighbour lists are rebuilt
  // where growth ran into the skin, but no sooner than reneigh_gap steps after the last
  // build: in a flowing bed some grower is always at its skin, and a build every step would
  // cost more than the whole growth
  double mine[2] = {(double)skin_used, work}, all[2];
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
  work_ += all[1];
  *reneighbor = all[0] > 0.0 && neighbor->ago + 1 >= s_.reneigh_gap;
  t_ += MPI_Wtime() - t0;
  return true;
}
