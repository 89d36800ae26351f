/* liggghts-mcg: geometry-adaptive MCG.  GPL-2.0-or-later, as LIGGGHTS. */

#include "fix_mcg_adapt.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mcg_factor.h"
#include "fix_mcg_refine.h"
#include "fix_mesh_surface.h"
#include "mcg_entities.h"
#include "modify.h"
#include "region.h"
#include "tri_mesh.h"
#include "update.h"

#include "constriction.h"
#include "mcg_args.h"
#include "parse.h"
#include "refine_pattern.h"

using namespace LAMMPS_NS;

namespace {
const char *const KNOWN = "every, region, constriction, ladder, lmax, lmin, width, refine_below, coarsen_above, coarsen, "
                          "search, orient, spin, seed";
}

FixMcgAdapt::FixMcgAdapt(LAMMPS *lmp, int narg, char **arg) :
  FixMcgZone(lmp, narg, arg, false), width_user_(0.0), width_(0.0), n_refine_(15.0), n_coarsen_(40.0), coarsen_(true), search_(2.0),
  nrefined_(0), ncoarsened_(0)
{
  char msg[400];
  const LIGGGHTS_MCG::FixArgs a(error, this, narg, arg);
  std::vector<double> ladder;
  double lmax = 0.0, lmin = 0.0;
  bool have_seed = false, have_coarsen_above = false;
  int iarg = iarg_;
  while (iarg < narg) {
    const char *k = arg[iarg];
    if (strcmp(k, "every") == 0) {
      every_ = a.steps(iarg);
      iarg += 2;
    } else if (strcmp(k, "region") == 0) {
      set_region(a.value(iarg, "a region ID"));
      iarg += 2;
    } else if (strcmp(k, "constriction") == 0) {
      mesh_id_ = a.value(iarg, "the ID of a fix mesh/surface");
      iarg += 2;
    } else if (strcmp(k, "ladder") == 0) {
      ++iarg;
      double v = 0.0;
      while (iarg < narg && mcg::parse_number(arg[iarg], v)) {
        if (!(v >= 1.0)) {
          snprintf(msg, sizeof msg, "keyword 'ladder': a factor must be >= 1, got '%s'", arg[iarg]);
          error->fix_error(FLERR, this, msg);
        }
        ladder.push_back(v);
        ++iarg;
      }
      if (ladder.empty()) error->fix_error(FLERR, this, "keyword 'ladder' needs the factors it may use, e.g. 'ladder 4 2 1'");
    } else if (strcmp(k, "lmax") == 0) {
      lmax = a.at_least(iarg, 1.0, "a factor");
      iarg += 2;
    } else if (strcmp(k, "lmin") == 0) {
      lmin = a.at_least(iarg, 1.0, "a factor");
      iarg += 2;
    } else if (strcmp(k, "width") == 0) {
      width_user_ = a.positive(iarg, "the constriction's width (length)");
      iarg += 2;
    } else if (strcmp(k, "refine_below") == 0) {
      n_refine_ = a.positive(iarg, "a resolution number");
      iarg += 2;
    } else if (strcmp(k, "coarsen_above") == 0) {
      n_coarsen_ = a.positive(iarg, "a resolution number");
      have_coarsen_above = true;
      iarg += 2;
    } else if (strcmp(k, "coarsen") == 0) {
      coarsen_ = !a.second_of(iarg, "yes", "no");
      iarg += 2;
    } else if (strcmp(k, "search") == 0) {
      search_ = a.positive(iarg, "a distance in regular diameters");
      iarg += 2;
    } else if (strcmp(k, "orient") == 0) {
      refine_opt_.random = a.second_of(iarg, "axes", "random");
      iarg += 2;
    } else if (strcmp(k, "spin") == 0) {
      refine_opt_.rigid = a.second_of(iarg, "paper", "rigid");
      iarg += 2;
    } else if (strcmp(k, "seed") == 0) {
      refine_opt_.seed = (unsigned long long)a.integer(iarg, 1, "a positive integer");
      have_seed = true;
      iarg += 2;
    } else {
      snprintf(msg, sizeof msg, "unknown keyword '%s' (known: %s)", k, KNOWN);
      error->fix_error(FLERR, this, msg);
    }
  }
  if (every_ <= 0) error->fix_error(FLERR, this, "keyword 'every' is required");
  if (mesh_id_.empty()) error->fix_error(FLERR, this, "keyword 'constriction' is required (a fix mesh/surface ID)");
  if (!ladder.empty() && (lmax > 0.0 || lmin > 0.0))
    error->fix_error(FLERR, this, "give either 'ladder' or 'lmax' and 'lmin', not both");
  if (ladder.empty()) {
    if (lmax <= 0.0 || lmin <= 0.0) error->fix_error(FLERR, this, "needs 'ladder l1 l2 ...' or both 'lmax' and 'lmin'");
    if (lmin > lmax) {
      snprintf(msg, sizeof msg, "lmin %g is above lmax %g", lmin, lmax);
      error->fix_error(FLERR, this, msg);
    }
    if (!mcg::reachable(lmax, lmin)) {
      snprintf(msg, sizeof msg, "lmax / lmin = %g / %g is not a power of two", lmax, lmin);
      error->fix_error(FLERR, this, msg);
    }
    ladder_ = mcg::Ladder::halving(lmax, lmin);
  } else {
    ladder_ = mcg::Ladder(ladder);
  }
  if (ladder_.size() < 2) error->fix_error(FLERR, this, "the ladder needs at least two factors");
  for (int k = 1; k < ladder_.size(); ++k)
    if (!mcg::reachable(ladder_.level(k - 1), ladder_.level(k))) {
      snprintf(msg, sizeof msg, "ladder factors %g and %g: their cube ratio is not a power of two (refinement makes 2, 4 "
               "or 8 entities)", ladder_.level(k - 1), ladder_.level(k));
      error->fix_error(FLERR, this, msg);
    }
  if (!coarsen_ && have_coarsen_above)
    error->fix_error(FLERR, this, "keyword 'coarsen_above' has no effect with 'coarsen no': give one of them");
  if (coarsen_ && !mcg::ladder_hysteresis_ok(ladder_, n_refine_, n_coarsen_)) {
    snprintf(msg, sizeof msg, "coarsen_above %g must exceed refine_below %g times the ladder's largest step %g (%g): "
             "an entity that has just refined would coarsen again", n_coarsen_, n_refine_, ladder_.largest_step(),
             n_refine_ * ladder_.largest_step());
    error->fix_error(FLERR, this, msg);
  }
  if (have_seed && !refine_opt_.random) error->fix_error(FLERR, this, "keyword 'seed' is only used with 'orient random'");
  if (refine_opt_.random && !have_seed) refine_opt_.seed = 5489;
  target_ = ladder_.finest();  // the level checks: every present factor must reach the finest
  vector_flag = 1;
  size_vector = 3;
  extvector = 0;
}

FixMcgAdapt::~FixMcgAdapt() {}  // here, where mcg::Constriction is complete

void FixMcgAdapt::init()
{
  FixMcgZone::init();
  factor_->announce_level(ladder_.finest());  // the time step is checked for both ends at setup
  factor_->announce_level(ladder_.coarsest());
  const int k = modify->find_fix(mesh_id_.c_str());
  char msg[300];
  if (k < 0 || !dynamic_cast<FixMeshSurface *>(modify->fix[k])) {
    snprintf(msg, sizeof msg, "constriction '%s' is not a fix mesh/surface", mesh_id_.c_str());
    error->fix_error(FLERR, this, msg);
  }
  refiners_.clear();
  for (int q = 0; q < modify->nfix; ++q)
    if (FixMcgRefine *r = dynamic_cast<FixMcgRefine *>(modify->fix[q])) refiners_.push_back(r);
}

/* the constriction's triangles from every rank (each owns some), once a run: meshes are set
   up and distributed by then */
void FixMcgAdapt::read_constriction()
{
  FixMeshSurface *f = static_cast<FixMeshSurface *>(modify->fix[modify->find_fix(mesh_id_.c_str())]);
  TriMesh *m = f->triMesh();
  std::vector<double> mine;
  const int n = m->sizeLocal();
  double node[3];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j) {
      m->node(i, j, node);
      mine.insert(mine.end(), node, node + 3);
    }
  std::vector<int> from;
  const std::vector<double> all = LIGGGHTS_MCG::allgather_rows(world, mine, 9, from);
  std::vector<mcg::Triangle> tris(from.size());
  for (size_t t = 0; t < tris.size(); ++t)
    for (int d = 0; d < 3; ++d) {
      tris[t].a[d] = all[9 * t + d];
      tris[t].b[d] = all[9 * t + 3 + d];
      tris[t].c[d] = all[9 * t + 6 + d];
    }
  constriction_.reset(new mcg::Constriction(tris));
  char msg[300];
  if (constriction_->empty()) {
    snprintf(msg, sizeof msg, "constriction '%s' has no triangles", mesh_id_.c_str());
    error->fix_error(FLERR, this, msg);
  }
  width_ = width_user_ > 0.0 ? width_user_ : constriction_->width();
  if (!(width_ > 0.0)) {
    snprintf(msg, sizeof msg, "constriction '%s' is a line or a point: give its width ('width w')", mesh_id_.c_str());
    error->fix_error(FLERR, this, msg);
  }
}

void FixMcgAdapt::setup(int vflag)
{
  FixMcgZone::setup(vflag);
  read_constriction();
  if (comm->me == 0) {
    char line[400];
    int n = snprintf(line, sizeof line, "%s %s: constriction %s (%d triangles), width %g, ladder", style, id,
                     mesh_id_.c_str(), constriction_->size(), width_);
    for (int k = 0; k < ladder_.size() && n < (int)sizeof line - 20; ++k) n += snprintf(line + n, sizeof line - n, " %g", ladder_.level(k));
    if (coarsen_)
      snprintf(line + n, sizeof line - n, "; refine where N < %g, coarsen where N > %g", n_refine_, n_coarsen_);
    else
      snprintf(line + n, sizeof line - n, "; refine where N < %g, never coarsen", n_refine_);
    if (screen) fprintf(screen, "%s\n", line);
    if (logfile) fprintf(logfile, "%s\n", line);
  }
}

/* full-size entities on the ladder: a grower waits until it has its regular size */
bool FixMcgAdapt::wants(int i) const
{
  return ladder_.contains(factor_->factor()[i]) && atom->radius[i] >= factor_->regular_radius(i) * (1.0 - mcg::GROWN_TOL);
}

/* a refinement zone of the user's would refine the grain a merge makes here */
bool FixMcgAdapt::refined_by_zone(int i, double l_after)
{
  for (FixMcgRefine *r : refiners_)
    if ((atom->mask[i] & r->groupbit) && l_after > r->target() * (1.0 + mcg::TARGET_TOL) && r->inside(atom->x[i])) return true;
  return false;
}

/* the decision for local atom i; most entities are decided from the bounding sphere alone */
mcg::AdaptDecision FixMcgAdapt::decide(int i)
{
  const double l = factor_->factor()[i];
  const double dp = factor_->primary_diameter(atom->type[i]);
  double lo = 0.0, hi = 0.0;
  constriction_->bounds(atom->x[i], lo, hi);
  const double d_ref = mcg::refine_distance(n_refine_, width_, l, dp);
  const double d_coa = mcg::coarsen_distance(n_coarsen_, width_, l, dp);
  const bool can_refine = ladder_.finer(l) > 0.0, can_coarsen = coarsen_ && ladder_.coarser(l) > 0.0;
  if (ladder_.is_level(l) && (!can_refine || lo >= d_ref) && (!can_coarsen || hi <= d_coa)) return {mcg::AdaptAction::Keep, l};
  const double s = constriction_->distance(atom->x[i]);
  mcg::AdaptDecision d = mcg::adapt_decision(ladder_, l, mcg::resolution_number(s, width_, l, dp), n_refine_, n_coarsen_);
  if (d.action == mcg::AdaptAction::Coarsen && (!coarsen_ || refined_by_zone(i, mcg::bundled_factor(l))))
    d.action = mcg::AdaptAction::Keep;
  return d;
}

bool FixMcgAdapt::selects(int i) { return wants(i) && inside(atom->x[i]) && decide(i).action != mcg::AdaptAction::Keep; }

/* the decisions first (creation appends atoms at nlocal, deletion waits for finish()); then
   the pairs (collective) and the refinements */
int FixMcgAdapt::apply(LIGGGHTS_MCG::Entities &e)
{
  std::vector<int> parents, cand;
  std::vector<double> targets;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit) || marked(i) || !wants(i) || !inside(atom->x[i])) continue;
    const mcg::AdaptDecision d = decide(i);
    if (d.action == mcg::AdaptAction::Refine) {
      parents.push_back(i);
      targets.push_back(d.target);
    } else if (d.action == mcg::AdaptAction::Coarsen) {
      cand.push_back(i);
    }
  }
  const int merged = LIGGGHTS_MCG::coarsen_candidates(lmp, factor_, e, cand, search_);
  for (size_t k = 0; k < parents.size(); ++k) LIGGGHTS_MCG::refine_entity(lmp, factor_, e, parents[k], targets[k], refine_opt_);
  bigint mine[2] = {(bigint)parents.size(), (bigint)merged}, all[2] = {0, 0};
  MPI_Allreduce(mine, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  nrefined_ += all[0];
  ncoarsened_ += all[1];
  factor_->count_operations(FixMcgFactor::ZoneOp::Refine, all[0]);
  factor_->count_operations(FixMcgFactor::ZoneOp::Coarsen, all[1]);
  return (int)(parents.size() + merged);
}

double FixMcgAdapt::max_rad(int type)
{
  if (!factor_) factor_ = static_cast<FixMcgFactor *>(modify->find_fix_style("mcg/factor", 0));
  if (!factor_ || type < 1 || type > atom->ntypes) return 0.0;
  return 0.5 * ladder_.coarsest() * factor_->primary_diameter(type);
}

double FixMcgAdapt::compute_vector(int n)
{
  if (n == 0) return (double)nrefined_;
  if (n == 1) return (double)ncoarsened_;
  return width_;
}
