/* liggghts-mcg: growth of shrunk entities back to their regular size.  GPL-2.0-or-later.

   The LIGGGHTS side of physics/growth.h, owned by fix mcg/factor (keyword 'growth'): after
   every neighbour build it collects the local shrunk entities with their neighbours (the
   pair's neighbour list) and wall elements; at the end of every step it grows each one as
   far as the chosen rule allows, keeps its angular momentum (I omega) while the radius
   changes, and adds up the elastic energy the growth put into the contacts (the work done
   by growth, J). The owning fix sends the ghosts the new radii.

   The neighbour lists: every list is built with the shrunk atoms at their regular radii
   (inflate() before the build, restore() when the pair style's hooke/cg or hertz/cg model starts
   computing forces), so a grower can never outgrow them and growth never asks for a build.
   Growth therefore needs hooke/cg or hertz/cg as the pair's normal model (active(): the pair's contact
   table is there); without it, a shrunk entity is an error.

   A look visits only each grower's near neighbours: those that may come within its reach
   (its regular radius plus theirs, see step()) before some atom has moved by half a slack
   distance (a quarter of the skin). The pair list holds all within the skin, which the largest
   grains set, so for a fine grower it holds several times as many. Each build gathers every
   grower's pair-list neighbours once (gather_pairs); the near lists are taken from those at
   the build and again whenever a grower or a pair-list neighbour of one has moved by half the
   slack (select_near: the growers' share of the pair list, not the whole list). Likewise a
   look resolves only the primitive walls the grower can reach in that time. What a look
   computes is unchanged: the neighbours and walls left out are exactly ones that it would
   skip. A look tests the neighbours in two passes, both without branches: the first keeps
   those within the wider reach (j growing), the second those within j's own reach, with their
   distances. A grower that a neighbour held at its radius at the last look (an overlap of the
   allowance or more) is tried against that neighbour first: while it still holds it, the rest
   of the look cannot make it grow (GrowthLimit::held), and the look stops there; the pair is
   kept over a neighbour build by the two atoms' IDs. All of this leaves the run the same bit
   for bit; only the overlap reported for a grower stopped early is that neighbour's (f_ID[9]
   is then a lower bound of the largest). */
#ifndef MCG_GROWTH_UNIT_H
#define MCG_GROWTH_UNIT_H

#include <string>
#include <utility>
#include <vector>

#include "lmptype.h"
#include "pointers.h"
#include "growth.h"

namespace LAMMPS_NS {
class FixMcgFactor;
class FixMeshSurface;
class PrimitiveWall;
}

namespace LIGGGHTS_MCG {

class FixArgs;

using namespace LAMMPS_NS;

class Growth : protected Pointers {
 public:
  struct Settings {
    double threshold = 0.0;  // overlap cap, fraction of the current diameter
    mcg::GrowthRule rule = mcg::GrowthRule::Relax;
    double rate = -1.0;      // relax: fraction of the regular diameter per collision time (< 0: threshold)
    int steps = 1;           // at most r_reg / steps per step
    bool keep_spin = true;   // I omega kept while growing (else omega kept: for comparison)
    int every = 10;          // relax and free: growth evaluated every this many steps (and
                             // right after each neighbour build), by the steps since the last look
    bool rate_given = false;

    /* fix mcg/factor's 'growth' and 'growth_*' keywords: reads the one at arg[iarg], returns
       the words it took (0: not one of them) */
    int parse(const FixArgs &a, char **arg, int iarg);
    /* after the last keyword: the defaults that depend on others, and their consistency */
    void finish(const FixArgs &a);
  };

  Growth(LAMMPS *lmp, FixMcgFactor *factor, const Settings &s);

  const Settings &settings() const { return s_; }
  void init();  // the primitive walls of this run; whether the pair's model is a CG model
  /* lists at the regular radii: before a neighbour build (pre_neighbor), every shrunk local
     and ghost atom takes its regular radius; when the pair style starts computing forces
     (after every fix's pre_force, where the walls build their lists), restore() gives the
     radii back. A grower then never outgrows its lists. */
  void inflate();
  bool restore();  // true at the first call after a build (the same on every rank)
  bool active() const { return active_; }  // this run: the pair's model is hooke/cg or hertz/cg
  void collect();  // after a neighbour build: the local growers and their neighbours
  bigint count_shrunk() const;  // entities below their regular size, all ranks (collective)
  /* one growth step of every local grower; returns true when some rank grew (collective:
     then the ghosts need the new radii) */
  bool step();

  bigint growers_global() const { return ngrow_global_; }
  double max_overlap_ratio() const { return max_overlap_ratio_; }
  double work() const { return work_; }         // J, done by all growers so far (same on every rank)
  // J, the change of the growers' rotational energy their growth made so far (negative with
  // I omega kept: L^2 / (2 I) falls as I grows); same on every rank
  double rotational_energy_change() const { return rot_energy_; }
  void set_work(double w) { work_ = w; }        // restart
  void set_rotational_energy_change(double e) { rot_energy_ = e; }  // restart
  bigint last_look() const { return last_look_; }   // step of the last look (-1: none yet)
  void set_last_look(bigint step) { last_look_ = step; }  // restart
  double seconds() const { return seconds_; }                  // collecting and growing
  double collect_seconds() const { return collect_seconds_; }  // of which collecting at builds
  void reset_seconds() { seconds_ = collect_seconds_ = 0.0; }

 private:
  void collect_wall_neighbours();
  void contact_keys();
  // the stages of a look (step()): its schedule, its inputs brought up to date, and per grower
  // the neighbours within reach, the walls, the growth itself or the neighbour that held it
  struct LookSums { double ratio = 0.0, work = 0.0, rot = 0.0; };  // rot: change of the rotational energy
  int steps_to_look();
  void prepare_look();
  int within_reach(size_t k, int i, double r, double r_reg);
  void limit_by_walls(size_t k, int i, double r, double r_reg, mcg::GrowthLimit &g);
  void grow(size_t k, int i, double r, double r_new, int nr, LookSums &sum);
  void remember_holder(size_t k, int i, double r, int nr, const mcg::GrowthLimit &g);

  FixMcgFactor *factor_;
  Settings s_;
  bigint ngrow_global_;
  void gather_pairs();  // after a build: each grower's pair-list neighbours (pair_start_, pair_nb_)
  void select_near();  // the near lists from those, and the positions they hold for near_valid
  bool near_valid() const;

  std::vector<int> growers_;  // local shrunk atoms
  std::vector<int> grower_slot_;  // per local and ghost atom: its index in growers_, or -1
  std::vector<double> regular_radius_;  // per local and ghost atom: its regular radius
  std::vector<int> holder_;  // per grower: the neighbour that held it at its radius at its last look, or -1
  std::vector<std::pair<int, int> > holder_tags_;  // per grower: (its ID, that neighbour's ID) where holder_ >= 0
  std::vector<std::pair<int, int> > holder_tags_before_;  // collect's scratch: those pairs from before the build
  std::vector<int> own_key_;  // per grower: the pair table's key of its contact with an equal entity (walls)
  std::vector<double> relax_step_;  // per grower: relax growth per step
  std::vector<int> table_row_, table_col_;  // per grower, per local and ghost atom: the pair table's row, column
  int kversion_ = -2;  // the table's version they were taken for
  // the growers' near neighbours (local + ghost), grower k's in near_[near_start_[k] ..
  // near_start_[k + 1])
  std::vector<int> near_start_, near_;
  // grower k's pair-list neighbours (local + ghost) in pair_nb_[pair_start_[k] .. pair_start_[k + 1]],
  // in the pair list's order, until the next build: the near lists are taken from these
  std::vector<int> pair_start_, pair_nb_;
  std::vector<std::pair<int, int> > pair_scratch_;  // gather_pairs' scratch: (grower slot, neighbour)
  std::vector<int> fill_scratch_;  // gather_pairs' scratch
  // x, y, z of every watched atom when near_ was taken, and its part of the near reach,
  // max(r, r_reg) + slack (stride 4)
  std::vector<double> x_at_near_;
  std::vector<char> is_watched_;  // gather_pairs' scratch: 1 for a grower or a pair-list neighbour of one
  std::vector<int> watched_;  // those atoms: near_valid checks their motion only
  std::vector<char> is_shrunk_;  // select_near's scratch: 1 for a shrunk atom, per watched atom
  double slack_;  // distance the near lists leave for motion (0: off)
  bool near_taken_;  // near_ was taken (false until the first collect)
  std::vector<char> is_local_grower_;  // gather_pairs' scratch: 1 for a local grower, per local and ghost atom
  // select_near's scratch: per local grower, its near_reach_grower as j is still, grows
  std::vector<double> grower_reach_;
  // grower k's primitive walls within reach: walls_in_reach_[wall_start_[k] ..]
  std::vector<int> wall_start_, walls_in_reach_;
  int max_near_ = 0;  // longest near list
  struct Cand { int j; int growing; double d, rj; };
  std::vector<Cand> candidates_;  // a look's candidates, then those within its reach (scratch, max_near_ long)
  std::vector<double> wall_gaps_;  // a look's wall distances within reach (scratch)
  struct TriRef { FixMeshSurface *mesh; int tri; };
  std::vector<std::vector<TriRef> > mesh_tris_;
  std::vector<PrimitiveWall *> primitive_walls_;
  bool walls_dirty_;
  double max_overlap_ratio_;
  double work_;
  double rot_energy_ = 0.0;
  double seconds_, collect_seconds_;
  bigint last_look_;  // step of the last growth look (-1: none yet)
  bool active_ = false;  // this run: the pair's contact table is there
  std::vector<std::pair<int, double> > inflated_;  // atoms at their regular radius for a build, and their radius
  bool built_ = false;  // inflated for a build, not yet restored
};

}  // namespace LIGGGHTS_MCG

#endif
