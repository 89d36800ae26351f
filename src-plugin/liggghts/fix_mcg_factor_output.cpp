/* liggghts-mcg: what fix mcg/factor reports: thermo values, the run-end lines, the log
   lines on inheritance.  GPL-2.0-or-later, as LIGGGHTS. */

#include "fix_mcg_factor.h"
#include "mcg_log.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "comm.h"
#include "modify.h"
#include "update.h"

#include "mcg_growth.h"

using namespace LAMMPS_NS;

/* where zones create entities, the log says once how each property is inherited (again
   when that changes between runs) */
void FixMcgFactor::log_inherited()
{
  if (!modify->find_fix_style("mcg/refine", 0) && !modify->find_fix_style("mcg/coarsen", 0) &&
      !modify->find_fix_style("mcg/adapt", 0))
    return;
  std::string line = "mcg/factor: new entities inherit fix property/atom";
  const mcg::Inherit kinds[4] = {mcg::Inherit::Intensive, mcg::Inherit::Extensive, mcg::Inherit::State,
                                 mcg::Inherit::Reset};
  bool any = false;
  for (mcg::Inherit k : kinds) {
    std::string ids;
    for (const LIGGGHTS_MCG::InheritedProperty &q : inherited_)
      if (q.rule == k) ids += std::string(" ") + q.fix->id;
    if (ids.empty()) continue;
    line += std::string(any ? ";" : "") + " " + mcg::inherit_name(k) + ":" + ids;
    any = true;
  }
  if (!any) line += " (none)";
  if (line == inherited_logged_) return;
  inherited_logged_ = line;
  if (comm->me == 0) mcg_log_line(screen, logfile, line.c_str());
}

void FixMcgFactor::post_run()
{
  if (growth_ <= 0.0) return;
  const double total = MPI_Wtime() - t_run_start_;
  // the slowest rank's collecting and growing times (each its own maximum)
  const double tc = growth_unit_->collect_seconds();
  double tl[2] = {tc, growth_unit_->seconds() - tc}, tm[2] = {0.0, 0.0};
  const double w = growth_unit_->work();
  MPI_Allreduce(tl, tm, 2, MPI_DOUBLE, MPI_MAX, world);
  const double t[2] = {tm[0] + tm[1], tm[0]};
  if (comm->me == 0 && total > 0.0) {
    char line[500];
    snprintf(line, sizeof line, "mcg/factor %s: growth rule %s, %.3g s in growth (%.2f%% of the run: %.2f%% collecting "
             "growers' neighbours at the builds, %.2f%% growing), work done by growth %.4g J; %ld refinements, %ld "
             "coarsenings so far",
             id, mcg::growth_rule_name(growth_unit_->settings().rule), t[0], 100.0 * t[0] / total,
             100.0 * t[1] / total, 100.0 * (t[0] - t[1]) / total, w, (long)nrefine_, (long)ncoarsen_);
    mcg_log_line(screen, logfile, line);
  }
  report_exits();  // collective
  reduce_audit();  // collective
  if (comm->me == 0)
    for (int k = 0; k < 2; ++k) {
      if (audit_all_[k].events == 0) continue;
      char line[600];
      audit_line(k == 0 ? "refinements" : "coarsenings", audit_all_[k], line, sizeof line);
      mcg_log_line(screen, logfile, line);
    }
  if (comm->me == 0 && (audit_all_[0].events > 0 || audit_all_[1].events > 0)) {
    char line[300];
    snprintf(line, sizeof line, "mcg/factor %s: growth so far changed the growers' rotational energy by %.4g J and "
             "did %.4g J of work on their contacts", id, growth_unit_->rotational_energy_change(), growth_unit_->work());
    mcg_log_line(screen, logfile, line);
  }
}

/* what the deleting outlets took, and how much of it was still shrunk; a warning where that
   share is large: children of a bed refined at rest (a hopper's opening) still growing, zones
   too close to the outlet for growth to finish, or growers held below their size by a cap
   below the overlaps the bed's own load makes (a Hertz material at the linear default)
   (collective) */
void FixMcgFactor::report_exits()
{
  if (ledger_.outlets().empty()) return;
  double ex[3];
  ledger_.exits(ex);
  if (comm->me != 0 || ex[0] <= 0.0 || !ledger_.counts_exits()) return;
  char line[700];
  const double share = ex[1] / ex[0];
  snprintf(line, sizeof line, "mcg/factor %s: the outlets deleted %.4g kg so far, %.3g%% of it (%ld entities) still "
           "shrunk", id, ex[0], 100.0 * share, (long)(ex[2] + 0.5));
  mcg_log_line(screen, logfile, line);
  if (share > EXIT_SHRUNK_WARN && ex[2] >= EXIT_SHRUNK_MIN) {
    snprintf(line, sizeof line, "fix mcg/factor %s: %.3g%% of the mass through the outlets left still shrunk, "
             "smaller than the grains it stands for: a zone that refined a bed at rest (its children grow for some "
             "0.1 s), zones too close to the outlet, or a growth cap (%g) below the overlaps the bed's load makes",
             id, 100.0 * share, growth_);
    error->warning(FLERR, line);
  }
}

/* the audit's sums over the ranks (collective) */
void FixMcgFactor::reduce_audit()
{
  double al[2 * mcg::Change::COUNT], ag[2 * mcg::Change::COUNT];
  audit_[0].pack(al);
  audit_[1].pack(al + mcg::Change::COUNT);
  MPI_Allreduce(al, ag, 2 * mcg::Change::COUNT, MPI_DOUBLE, MPI_SUM, world);
  audit_all_[0].unpack(ag);
  audit_all_[1].unpack(ag + mcg::Change::COUNT);
}

/* one line of the level-change audit: what the events so far changed, summed */
void FixMcgFactor::audit_line(const char *what, const mcg::Change &c, char *buf, size_t n) const
{
  auto norm = [](const double *a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); };
  const double L[3] = {c.angular(0), c.angular(1), c.angular(2)};
  snprintf(buf, n, "mcg/factor %s: %ld %s so far changed mass by %.3g kg, momentum by %.3g kg m/s, angular momentum "
           "by %.4g kg m^2/s (spin %.4g, orbital %.4g about each event's centre of mass), kinetic energy by %.4g J "
           "translational and %.4g J rotational, sum m x by %.4g kg m",
           id, c.events, what, c.mass, norm(c.momentum), norm(L), norm(c.spin), norm(c.orbital), c.ke_trans, c.ke_rot,
           norm(c.moment));
}

/* ----------------------------------------------------------------------
   thermo output
   vector: 1 entities, 2 represented primary particles (sum of l^3), 3 levels,
           4 smallest factor present, 5 largest factor present, 6 entities still shrunk,
           7 refinements so far, 8 coarsenings so far, 9 largest overlap ratio of a growing
           entity at the last step (overlap / its diameter, global maximum), 10 work done by
           growth so far [J] (elastic energy its radius increments put into contacts),
           11-13 translational and rotational kinetic energy [J] and the norm of the angular
           momentum (spin + orbital about each event's centre of mass) [kg m^2/s] that the
           refinements so far added, 14-16 the same for the coarsenings, 17 the change of the
           growers' rotational kinetic energy their growth made so far [J], 18-20 the change
           of the first moment of mass sum m x (x, y, z) that the level changes so far made
           [kg m] (a coarsening's grain at one partner's place moves the centre of mass),
           21 mass the deleting outlets removed so far [kg], 22 the share of it that left still
           shrunk (0 without growth)
   array:  row k (one per level, in order of appearance): factor, entities, represented
------------------------------------------------------------------------- */

void FixMcgFactor::tally()
{
  if (tally_step_ == update->ntimestep) return;
  tally_step_ = update->ntimestep;
  const int nlev = levels_.size();
  std::vector<double> local(nlev, 0.0), global(nlev, 0.0);
  const double *const l = fix_factor_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int k = levels_.find(l[i]);
    if (k >= 0) local[k] += 1.0;
  }
  if (nlev) MPI_Allreduce(local.data(), global.data(), nlev, MPI_DOUBLE, MPI_SUM, world);
  // shrunk entities and the largest overlap ratio of growers
  double sl[2] = {0.0, growth_unit_ ? growth_unit_->max_overlap_ratio() : 0.0}, sg[2];
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->radius[i] < regular_radius(i) * (1.0 - mcg::GROWN_TOL)) sl[0] += 1.0;
  MPI_Allreduce(&sl[0], &sg[0], 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&sl[1], &sg[1], 1, MPI_DOUBLE, MPI_MAX, world);
  n_shrunk_ = sg[0];
  growth_work_all_ = growth_unit_ ? growth_unit_->work() : 0.0;
  overlap_ratio_all_ = sg[1];
  reduce_audit();
  ledger_.exits(exits_all_);
  n_entities_ = n_represented_ = 0.0;
  std::fill(count_.begin(), count_.end(), 0.0);
  std::fill(represented_.begin(), represented_.end(), 0.0);
  for (int k = 0; k < nlev && k < max_levels_; ++k) {
    count_[k] = global[k];
    represented_[k] = global[k] * levels_.represented(k);
    n_entities_ += count_[k];
    n_represented_ += represented_[k];
  }
}

double FixMcgFactor::compute_vector(int n)
{
  tally();
  switch (n) {
    case 0: return n_entities_;
    case 1: return n_represented_;
    case 2: return levels_.size();
    case 3:
    case 4: {
      double lo = 0.0, hi = 0.0;
      bool any = false;
      for (int k = 0; k < levels_.size() && k < max_levels_; ++k) {
        if (count_[k] <= 0.0) continue;
        const double f = levels_.factor(k);
        if (!any) { lo = hi = f; any = true; }
        lo = std::min(lo, f);
        hi = std::max(hi, f);
      }
      return n == 3 ? lo : hi;
    }
    case 5: return n_shrunk_;
    case 6: return (double)nrefine_;
    case 7: return (double)ncoarsen_;
    case 8: return overlap_ratio_all_;
    case 9: return growth_work_all_;
    case 10: case 13: return audit_all_[n == 10 ? 0 : 1].ke_trans;
    case 11: case 14: return audit_all_[n == 11 ? 0 : 1].ke_rot;
    case 16: return growth_unit_ ? growth_unit_->rotational_energy_change() : 0.0;
    case 20: return exits_all_[0];
    case 21: return exits_all_[0] > 0.0 ? exits_all_[1] / exits_all_[0] : 0.0;
    case 17: case 18: case 19: return audit_all_[0].moment[n - 17] + audit_all_[1].moment[n - 17];
    case 12: case 15: {
      const mcg::Change &c = audit_all_[n == 12 ? 0 : 1];
      return std::sqrt(c.angular(0) * c.angular(0) + c.angular(1) * c.angular(1) + c.angular(2) * c.angular(2));
    }
  }
  return 0.0;
}

double FixMcgFactor::compute_array(int row, int col)
{
  tally();
  if (row >= levels_.size()) return 0.0;
  switch (col) {
    case 0: return levels_.factor(row);
    case 1: return count_[row];
    case 2: return represented_[row];
  }
  return 0.0;
}
