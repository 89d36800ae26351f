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
#include "mcg_args.h"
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

// relax rule: 0.1 % of the diameter per collision time, chosen on the rectangular hopper
// (validation/README.md): 1.5 % (the paper's threshold as a rate) stirred the bed (+30 %)
static const double DEFAULT_GROWTH_RATE = 0.0003;

int Growth::Settings::parse(const FixArgs &a, char **arg, int iarg)
{
  const char *k = arg[iarg];
  if (strcmp(k, "growth") == 0) {
    threshold = a.number_in(iarg, 0.0, 0.5, "an overlap threshold (a fraction of the diameter)");
  } else if (strcmp(k, "growth_steps") == 0) {
    steps = a.steps(iarg);
  } else if (strcmp(k, "growth_rule") == 0) {
    if (!mcg::parse_growth_rule(a.value(iarg, "'relax', 'threshold' or 'free'"), rule))
      a.fail(std::string("keyword 'growth_rule' expects 'relax', 'threshold' or 'free', got '") + arg[iarg + 1] + "'");
  } else if (strcmp(k, "growth_every") == 0) {
    every = a.steps(iarg);
  } else if (strcmp(k, "growth_spin") == 0) {
    keep_spin = !a.second_of(iarg, "keep", "omega");
  } else if (strcmp(k, "growth_rate") == 0) {
    rate = a.number_in(iarg, 0.0, 1.0, "a fraction of the diameter per collision time", true);
    rate_given = true;
  } else {
    return 0;
  }
  return 2;
}

void Growth::Settings::finish(const FixArgs &a)
{
  if (threshold > 0.0) {
    if (!rate_given) rate = DEFAULT_GROWTH_RATE;
    if (rule == mcg::GrowthRule::Threshold) rate = -1.0;
  } else if (rate_given || steps > 1) {
    a.fail("'growth_rate' and 'growth_steps' need 'growth <threshold>'");
  }
}

Growth::Growth(LAMMPS *lmp, FixMcgFactor *factor, const Settings &s) :
  Pointers(lmp), factor_(factor), s_(s), ngrow_global_(0), slack_(0.0), near_taken_(false), walls_dirty_(true),
  max_overlap_ratio_(0.0), work_(0.0), seconds_(0.0), collect_seconds_(0.0), last_look_(-1)
{}

void Growth::init()
{
  primitive_walls_.clear();
  for (int k = 0; k < modify->nfix; ++k)
    if (strncmp(modify->fix[k]->style, "wall/gran", 9) == 0) {
      FixWallGran *w = static_cast<FixWallGran *>(modify->fix[k]);
      if (!w->is_mesh_wall() && w->primitiveWall()) primitive_walls_.push_back(w->primitiveWall());
    }
  // the radii are restored by the pair's contact model (hooke/cg, hertz/cg) when it starts computing
  // forces, after every fix's pre_force: every list of the build (the pair's, and those of
  // the walls, built in their fixes' pre_force in any order) is built at the regular radii
  active_ = factor_->pair_table() != nullptr;
  inflated_.clear();
  built_ = false;
}

void Growth::inflate()
{
  inflated_.clear();
  if (!active_) return;
  const double t0 = MPI_Wtime();
  double *const radius = atom->radius;
  const int nall = atom->nlocal + atom->nghost;
  for (int j = 0; j < nall; ++j) {
    const double rr = factor_->regular_radius(j);
    if (radius[j] < rr) {
      inflated_.push_back(std::make_pair(j, radius[j]));
      radius[j] = rr;
    }
  }
  built_ = true;
  const double dt = MPI_Wtime() - t0;
  seconds_ += dt;
  collect_seconds_ += dt;
}

bool Growth::restore()
{
  if (!built_) return false;
  built_ = false;
  const double t0 = MPI_Wtime();
  double *const radius = atom->radius;
  for (const std::pair<int, double> &p : inflated_) radius[p.first] = p.second;
  inflated_.clear();
  const double dt = MPI_Wtime() - t0;
  seconds_ += dt;
  collect_seconds_ += dt;
  return true;
}

bigint Growth::count_shrunk() const
{
  bigint mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; ++i) mine += atom->radius[i] < factor_->regular_radius(i) * SHRUNK;
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

void Growth::collect()
{
  const double t0 = MPI_Wtime();
  const int nlocal = atom->nlocal;
  const double *const radius = atom->radius;
  // the growers held at their last look, by the IDs of grower and neighbour (the build has
  // renumbered the atoms): each is tried against the same neighbour first at its next look
  holder_tags_before_.clear();
  for (size_t k = 0; k < holder_.size(); ++k)
    if (holder_[k] >= 0) holder_tags_before_.push_back(holder_tags_[k]);
  holder_.clear();
  growers_.clear();
  for (int i = 0; i < nlocal; ++i)
    if (radius[i] < factor_->regular_radius(i) * SHRUNK) growers_.push_back(i);
  bigint mine = growers_.size();
  MPI_Allreduce(&mine, &ngrow_global_, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const size_t ng = growers_.size();
  mesh_tris_.assign(ng, std::vector<TriRef>());
  walls_dirty_ = true;
  max_overlap_ratio_ = 0.0;
  near_taken_ = false;
  near_start_.assign(ng + 1, 0);
  near_.clear();
  if (ng > 0) {  // nothing more where nothing grows
    grower_slot_.assign(nlocal + atom->nghost, -1);  // a ghost is never a grower here
    // regular radii of all local and ghost atoms (they change only with a level, which
    // re-neighbours): a look reads them for every neighbour
    const int nall = nlocal + atom->nghost;
    regular_radius_.resize(nall);
    for (int j = 0; j < nall; ++j) regular_radius_[j] = factor_->regular_radius(j);
    contact_keys();
    // per grower, what its looks read until the next build: its own contact's stiffness and
    // (relax) its growth per step in contact, from the relaxation time of a same-level
    // partner of its mass (levels, masses and the time step change only with a build)
    holder_.assign(ng, -1);  // atom indices: valid until the next build
    holder_tags_.resize(ng);
    own_key_.resize(ng);
    relax_step_.resize(ng);
    const int *const type = atom->type;
    const int *const level = factor_->level();
    for (size_t k = 0; k < ng; ++k) {
      const int i = growers_[k];
      grower_slot_[i] = (int)k;
      ContactTable *const t = factor_->pair_table();
      own_key_[k] = t ? t->row(type[i], level[i]) + t->column(type[i], level[i]) : 0;
      const double tc = t ? t->own_collision_time(type[i], level[i], atom->rmass[i], regular_radius_[i]) : 0.0;
      relax_step_[k] = mcg::relax_rate(s_.rate, regular_radius_[i], update->dt, tc);
    }
    // the held ones carried over: any image of the neighbour will do (a look stops at it only
    // while it holds the grower, and the whole look would then stop the grower too)
    if (atom->map_style) {
      for (const std::pair<int, int> &p : holder_tags_before_) {
        if (p.first <= 0 || p.first > atom->map_tag_max || p.second <= 0 || p.second > atom->map_tag_max) continue;
        const int i = atom->map(p.first);
        if (i < 0 || i >= nlocal || grower_slot_[i] < 0) continue;
        const int j = atom->map(p.second);
        if (j < 0 || j == i) continue;
        holder_[grower_slot_[i]] = j;
        holder_tags_[grower_slot_[i]] = p;
      }
    }
    // the near lists leave a quarter of the skin for motion: they hold until some atom has
    // moved by an eighth of it, a quarter of what a neighbour build allows
    slack_ = 0.25 * neighbor->skin;
    gather_pairs();
    select_near();
  }
  const double dt_collect = MPI_Wtime() - t0;
  seconds_ += dt_collect;
  collect_seconds_ += dt_collect;
}

/* where the pair model's table keeps each contact's stiffness: a row per grower, a column per
   local and ghost atom (types and levels change only with a build; the table is built again
   when a level appears) */
void Growth::contact_keys()
{
  ContactTable *const t = factor_->pair_table();
  if (!t) return;
  t->refresh();
  const int nall = atom->nlocal + atom->nghost;
  const int *const type = atom->type;
  const int *const level = factor_->level();
  table_col_.resize(nall);
  for (int j = 0; j < nall; ++j) table_col_[j] = t->column(type[j], level[j]);
  table_row_.resize(growers_.size());
  for (size_t k = 0; k < growers_.size(); ++k) table_row_[k] = t->row(type[growers_[k]], level[growers_[k]]);
  kversion_ = t->version();
}

/* after a neighbour build: every grower's pair-list neighbours (local or ghost), from both
   halves of the pair's list, in list order and then sorted by grower (stable); the near lists
   are taken from these until the next build (a near list is part of the pair list), and the
   atoms whose motion can change one are these and the growers (near_valid) */
void Growth::gather_pairs()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const size_t ng = growers_.size();
  is_local_grower_.assign(nall, 0);
  is_watched_.assign(nall, 0);
  for (size_t k = 0; k < ng; ++k) is_local_grower_[growers_[k]] = is_watched_[growers_[k]] = 1;
  // the pair's half list (newton off): each local pair once, local-ghost pairs on both ranks.
  // A pair (i, j) is grower i's and, where j is a local grower too, j's; whether j is a
  // grower is a coin toss along a list: the pairs are written and counted without a branch
  std::vector<std::pair<int, int> > &pairs = pair_scratch_;  // (grower slot, neighbour); kept: no reallocation
  size_t n = 0;
  const int *const slot = grower_slot_.data();
  const char *const grower = is_local_grower_.data();
  char *const watched = is_watched_.data();
  NeighList *list = force->pair->list;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int *const jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    if (pairs.size() < n + 2 * (size_t)jnum) pairs.resize(std::max(2 * pairs.size(), n + 2 * (size_t)jnum));
    std::pair<int, int> *const out = pairs.data();
    if (grower[i]) {
      const int si = slot[i];
      for (int jj = 0; jj < jnum; ++jj) {
        const int j = jlist[jj] & NEIGHMASK;
        watched[j] = 1;
        out[n++] = std::make_pair(si, j);
        out[n] = std::make_pair(slot[j], i);
        n += grower[j];
      }
    } else {
      char any = 0;
      for (int jj = 0; jj < jnum; ++jj) {
        const int j = jlist[jj] & NEIGHMASK;
        const char gj = grower[j];
        any |= gj;
        out[n] = std::make_pair(slot[j], i);
        n += gj;
      }
      watched[i] |= any;
    }
  }
  watched_.clear();
  for (int j = 0; j < nall; ++j)
    if (watched[j]) watched_.push_back(j);
  // (pair_scratch_ keeps its length between builds: the first n entries are this one's)
  pair_start_.assign(ng + 1, 0);
  for (size_t q = 0; q < n; ++q) ++pair_start_[pairs[q].first + 1];
  for (size_t k = 0; k < ng; ++k) pair_start_[k + 1] += pair_start_[k];
  pair_nb_.resize(n);
  fill_scratch_.assign(pair_start_.begin(), pair_start_.end() - 1);
  for (size_t q = 0; q < n; ++q) pair_nb_[fill_scratch_[pairs[q].first]++] = pairs[q].second;
  x_at_near_.resize(4 * (size_t)nall);
  is_shrunk_.resize(nall);
  grower_reach_.resize(2 * (size_t)nall);
}

/* grower i's pair-list neighbour j is near when it may come within the look's reach before
   some atom has moved by slack/2 (mcg::near_reach); only where some entity grows. Reads and
   refreshes only the atoms gather_pairs watches: a selection between two builds costs the
   growers' share of the pair list, not the whole list */
void Growth::select_near()
{
  const double *const xs = atom->x ? atom->x[0] : nullptr;  // contiguous: xs + 3 j is x[j]
  const double *const radius = atom->radius;
  const size_t ng = growers_.size();
  // per watched atom, side by side: its position (held for near_valid) and the part of the near
  // reach it brings as a neighbour, max(r_j, r_reg_j) + slack; a byte for "grows" (its
  // grower's part of the reach is then 2 r_reg - r instead of r_reg)
  for (const int j : watched_) {
    double *const p = &x_at_near_[4 * (size_t)j];
    p[0] = xs[3 * j];
    p[1] = xs[3 * j + 1];
    p[2] = xs[3 * j + 2];
    p[3] = mcg::near_reach_neighbour(radius[j], regular_radius_[j], slack_);
    is_shrunk_[j] = radius[j] < regular_radius_[j] * SHRUNK;
  }
  // per local grower, its part of the near reach as j is still or grows (near_reach_grower)
  for (size_t k = 0; k < ng; ++k) {
    const int g = growers_[k];
    grower_reach_[2 * g] = mcg::near_reach_grower(radius[g], regular_radius_[g], false);
    grower_reach_[2 * g + 1] = mcg::near_reach_grower(radius[g], regular_radius_[g], true);
  }
  // the near neighbours in the order of the growers' pair-list neighbours, written and counted
  // without a branch (whether j grows, and whether it is near, go either way along a list)
  const double *const xn = x_at_near_.data();
  const char *const growing = is_shrunk_.data();
  const double *const greach = grower_reach_.data();
  near_start_.assign(ng + 1, 0);
  near_.resize(pair_nb_.size());
  int *const out = near_.data();
  int n = 0;
  for (size_t k = 0; k < ng; ++k) {
    const int g = growers_[k];
    const double *const pg = xn + 4 * g;
    const double xg0 = pg[0], xg1 = pg[1], xg2 = pg[2];
    const double *const reach_g = greach + 2 * g;
    for (int q = pair_start_[k]; q < pair_start_[k + 1]; ++q) {
      const int j = pair_nb_[q];
      const double *const pj = xn + 4 * j;
      const double dx = xg0 - pj[0], dy = xg1 - pj[1], dz = xg2 - pj[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      const double reach = reach_g[(int)growing[j]] + pj[3];
      out[n] = j;
      n += d2 < reach * reach;
    }
    near_start_[k + 1] = n;
  }
  near_.resize(n);
  // the primitive walls each grower may reach before the near lists are taken again: a plane's
  // or a cylinder's distance changes by at most the grower's displacement (< slack/2), and a
  // wall at h >= r_reg changes nothing in a look (GrowthLimit::wall, the work tally)
  wall_start_.assign(ng + 1, 0);
  walls_in_reach_.clear();
  max_near_ = 0;
  for (size_t k = 0; k < ng; ++k) {
    const int i = growers_[k];
    double delta[3];
    for (size_t w = 0; w < primitive_walls_.size(); ++w) {
      const double h = primitive_walls_[w]->resolveContact(atom->x[i], radius[i], delta) + radius[i];
      if (h < regular_radius_[i] + slack_) walls_in_reach_.push_back((int)w);
    }
    wall_start_[k + 1] = (int)walls_in_reach_.size();
    max_near_ = std::max(max_near_, near_start_[k + 1] - near_start_[k]);
  }
  candidates_.resize(max_near_);
  near_taken_ = true;
}

/* the near lists hold while no grower and no pair-list neighbour of one has moved by slack/2
   since they were taken (a pair then closes by less than the slack; the others are in no
   grower's pair list until the next build); a margin of 1e-9 of the slack keeps the rounding out */
bool Growth::near_valid() const
{
  if (!near_taken_) return false;
  const int nall = atom->nlocal + atom->nghost;
  if (x_at_near_.size() != 4 * (size_t)nall) return false;
  const double *const xs = atom->x ? atom->x[0] : nullptr;  // contiguous: xs + 3 j is x[j]
  const double *const x0 = x_at_near_.data();                    // x, y, z, reach part
  const double lim = 0.25 * slack_ * slack_ * (1.0 - 1e-9);
  for (const int j : watched_) {
    const double *const a = xs + 3 * j, *const b = x0 + 4 * j;
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    if (dx * dx + dy * dy + dz * dz >= lim) return false;
  }
  return true;
}

/* mesh triangles near each grower, from the walls' own neighbour lists (built in pre_force) */
void Growth::collect_wall_neighbours()
{
  walls_dirty_ = false;
  if (growers_.empty()) return;  // grower_slot_ is taken only where something grows
  const int nlocal = atom->nlocal;
  const std::vector<int> &slot = grower_slot_;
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
          if (c[q] < nlocal && slot[c[q]] >= 0) mesh_tris_[slot[c[q]]].push_back(TriRef{mesh, t});
      }
    }
  }
}

/* the look's schedule: the relax and free rules need not look every step (a grower moves its
   neighbours by at most rate_step per step), so they look every s_.every steps and at the step
   of each neighbour build (which follows every refinement or bundling), each time by the steps
   since the last look (at most s_.every: a build brings the look forward, it adds no growth);
   the paper's rule re-inflates every step. Returns those steps, 0 where this is no look step. */
int Growth::steps_to_look()
{
  const bool rated = s_.rule != mcg::GrowthRule::Threshold;
  const int every = rated ? s_.every : 1;
  if (every > 1 && neighbor->ago % every != 0) return 0;
  const bigint now = update->ntimestep;
  const int since = last_look_ < 0 ? every : (int)std::min<bigint>(std::max<bigint>(now - last_look_, 1), every);
  last_look_ = now;
  return since;
}

/* what a look reads, brought up to date: the growers' walls, near lists and pair-table keys */
void Growth::prepare_look()
{
  if (walls_dirty_) collect_wall_neighbours();
  if (!growers_.empty() && !near_valid()) select_near();
  ContactTable *const table = factor_->pair_table();
  if (table) {
    table->refresh();
    if (table->version() != kversion_) contact_keys();
  }
}

/* grower k's near neighbours within its look's reach, into candidates_[0 .. returned count), in list
   order (cand[].d: the distance). A neighbour that i cannot touch even at its regular radius (a
   growing one: sharing the gap) changes nothing: the larger of the two reaches is tested first,
   without j's regular radius, and without a branch (the test goes either way about half the
   time); then, again without a branch, j's own reach (it depends on whether j grows: either
   way in a bed). */
int Growth::within_reach(size_t k, int i, double r, double r_reg)
{
  const double *const xs = atom->x[0];  // contiguous: xs + 3 j is x[j] without the row pointer
  const double *const radius = atom->radius;
  const int *const nb = near_.data() + near_start_[k];
  const int nnb = near_start_[k + 1] - near_start_[k];
  const double xi0 = xs[3 * i], xi1 = xs[3 * i + 1], xi2 = xs[3 * i + 2];
  Cand *const cand = candidates_.data();
  int nc = 0;
  for (int q = 0; q < nnb; ++q) {
    const int j = nb[q];
    const double *const xj = xs + 3 * j;
    const double dx = xi0 - xj[0], dy = xi1 - xj[1], dz = xi2 - xj[2];
    const double d2 = dx * dx + dy * dy + dz * dz;
    const double reach_any = mcg::look_reach(r, r_reg, radius[j], true);
    cand[nc].j = j;
    cand[nc].d = d2;
    nc += d2 < reach_any * reach_any;
  }
  int nr = 0;
  for (int c = 0; c < nc; ++c) {
    const int j = cand[c].j;
    const double d2 = cand[c].d;
    const double rj = radius[j];
    const bool growing_j = rj < regular_radius_[j] * SHRUNK;
    const double reach = mcg::look_reach(r, r_reg, rj, growing_j);
    cand[nr].j = j;
    cand[nr].growing = growing_j;
    cand[nr].d = std::sqrt(d2);
    cand[nr].rj = rj;
    nr += d2 < reach * reach;
  }
  return nr;
}

/* grower k's walls within its regular radius: each limits g; their gaps into wall_gaps_ */
void Growth::limit_by_walls(size_t k, int i, double r, double r_reg, mcg::GrowthLimit &g)
{
  double **const x = atom->x;
  double delta[3];
  wall_gaps_.clear();
  for (int w = wall_start_[k]; w < wall_start_[k + 1]; ++w) {
    const double h = primitive_walls_[walls_in_reach_[w]]->resolveContact(x[i], r, delta) + r;
    g.wall(h);
    if (h < r_reg) wall_gaps_.push_back(h);
  }
  for (const TriRef &t : mesh_tris_[k]) {
    int barysign;
    const double h = t.mesh->triMesh()->resolveTriSphereContact(i, t.tri, r, x[i], delta, barysign) + r;
    g.wall(h);
    if (h < r_reg) wall_gaps_.push_back(h);
  }
}

/* grower k (atom i) from r to r_new: the work done on the contacts of the look (a growing
   neighbour counts its own increment; one out of contact after the jump adds exactly 0) and on
   its walls, and its spin (I omega kept while the moment of inertia 0.4 m r^2 grows, or omega
   kept) with the change of its rotational energy */
void Growth::grow(size_t k, int i, double r, double r_new, int nr, LookSums &sum)
{
  ContactTable *const table = factor_->pair_table();
  const int krow = table ? table_row_[k] : 0;
  for (int c = 0; c < nr; ++c) {
    const Cand &cd = candidates_[c];
    sum.work += table ? table->growth_work(krow + table_col_[cd.j], r, r_new, cd.rj, cd.d) : 0.0;
  }
  if (table)
    for (double hh : wall_gaps_) sum.work += table->growth_work(own_key_[k], r, r_new, 0.0, hh);
  double *const w = atom->omega[0] + 3 * i;
  const double ke_rot = 0.2 * atom->rmass[i] * r * r * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (s_.keep_spin) {
    const double s = mcg::spin_scale(r, r_new);
    for (int d = 0; d < 3; ++d) w[d] *= s;
    sum.rot += ke_rot * (r * r / (r_new * r_new) - 1.0);  // L^2 / (2 I) with I growing
  } else {
    sum.rot += ke_rot * (r_new * r_new / (r * r) - 1.0);  // omega kept, I growing
  }
  atom->radius[i] = r_new;
}

/* held by a neighbour (or a wall): the first neighbour of the look that holds it alone is
   tried first at the next look */
void Growth::remember_holder(size_t k, int i, double r, int nr, const mcg::GrowthLimit &g)
{
  for (int c = 0; c < nr; ++c)
    if (g.bound_of(candidates_[c].d, candidates_[c].rj, candidates_[c].growing) <= r) {
      holder_[k] = candidates_[c].j;
      holder_tags_[k] = std::make_pair(atom->tag[i], atom->tag[candidates_[c].j]);
      return;
    }
}

/* each shrunk entity grows as far as the rule and the overlap cap allow */
bool Growth::step()
{
  if (ngrow_global_ == 0) return false;
  const int since = steps_to_look();
  if (since == 0) return false;
  const double t0 = MPI_Wtime();
  prepare_look();
  const double *const xs = atom->x ? atom->x[0] : nullptr;
  const double *const radius = atom->radius;
  const bool relax = s_.rule == mcg::GrowthRule::Relax;
  const bool free_only = s_.rule == mcg::GrowthRule::Free;
  const double threshold = free_only ? 0.0 : s_.threshold;
  LookSums sum;
  for (size_t k = 0; k < growers_.size(); ++k) {
    const int i = growers_[k];
    const double r = radius[i], r_reg = regular_radius_[i];
    if (r >= r_reg) continue;
    const double rate = free_only ? 0.0 : (relax ? since * relax_step_[k] : -1.0);
    mcg::GrowthLimit g(r, r_reg, threshold, rate);
    // held at its radius at the last look by neighbour j (an overlap of the allowance or
    // more): while j alone still holds it, it does not grow, whatever the rest of the look
    // would find; the look stops there (the same radius, spin and work as the whole look; only
    // the overlap reported for it is j's)
    if (holder_[k] >= 0) {
      const int j = holder_[k];
      const double *const xi = xs + 3 * i, *const xj = xs + 3 * j;
      const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
      const double rj = radius[j];
      g.neighbour(std::sqrt(dx * dx + dy * dy + dz * dz), rj, rj < regular_radius_[j] * SHRUNK);
      if (g.held()) {
        sum.ratio = std::max(sum.ratio, g.max_overlap() / (2.0 * r));
        continue;
      }
      holder_[k] = -1;
      g = mcg::GrowthLimit(r, r_reg, threshold, rate);
    }
    const int nr = within_reach(k, i, r, r_reg);
    for (int c = 0; c < nr; ++c) g.neighbour(candidates_[c].d, candidates_[c].rj, candidates_[c].growing);
    limit_by_walls(k, i, r, r_reg, g);
    if (s_.steps > 1) g.cap(since * r_reg / s_.steps);
    const double r_new = g.radius();
    if (r_new > r)
      grow(k, i, r, r_new, nr, sum);
    else if (g.held())
      remember_holder(k, i, r, nr, g);
    sum.ratio = std::max(sum.ratio, g.max_overlap() / (2.0 * r));
  }
  max_overlap_ratio_ = sum.ratio;
  // collective (ngrow_global_ is the same on all ranks)
  double mine[2] = {sum.work, sum.rot}, all[2];
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
  work_ += all[0];
  rot_energy_ += all[1];
  seconds_ += MPI_Wtime() - t0;
  return true;
}
