/* liggghts-mcg: `neighbor SKIN multi` for granular pair styles: the pair list built by size
 * class (src-plugin/physics/size_classes.h).  GPL-2.0-or-later.
 *
 * LIGGGHTS-PUBLIC selects Neighbor::granular_multi_no_newton for a granular pair style under
 * `neighbor ... multi` but ships it empty; scripts/patches/0006 removes the empty body so that
 * this file supplies it. The list it builds is the one granular_bin_no_newton builds (newton
 * off: each own/own pair once, own/ghost pairs on both ranks; the contact history carried
 * over), only the candidates come from a grid per size class instead of one grid sized for the
 * largest grain. The regular bins are still filled: the mesh walls' lists read them.
 */

#include "atom.h"
#include "error.h"
#include "fix_contact_history.h"
#include "my_page.h"
#include "neigh_list.h"
#include "neigh_multi_level_grid.h"
#include "neighbor.h"
#include "size_classes.h"

namespace {

/* the grid kept between builds (its vectors keep their capacity), owned by Neighbor::mlg */
class SizeClassHolder : public LAMMPS_NS::MultiLevelGrid {
 public:
  mcg::SizeClassGrid grid;
};

}  // namespace

namespace LAMMPS_NS {

void Neighbor::stencil_gran_multi_3d_no_newton(NeighList *, int, int, int)
{
  // each grain's reach into each class is worked out at the build (SizeClassGrid::candidates)
}

void Neighbor::granular_multi_no_newton(NeighList *list)
{
  if (includegroup)
    error->all(FLERR, "neighbor multi with a granular pair style: neigh_modify include is not supported, use "
                      "neighbor ... bin");
  bin_atoms();  // the regular bins, for fix neighlist/mesh
  if (!mlg) mlg = new SizeClassHolder;
  mcg::SizeClassGrid &grid = static_cast<SizeClassHolder *>(mlg)->grid;

  double **x = atom->x;
  double *radius = atom->radius;
  int *tag = atom->tag;
  int *type = atom->type;
  int *mask = atom->mask;
  int *molecule = atom->molecule;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  grid.build(nall, x, radius, contactDistanceFactor, skin);

  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  MyPage<int> *ipage = list->ipage;
  ipage->reset();

  // contact history: a pair that overlaps takes over its stored history, any other starts at zero
  FixContactHistory *history = list->fix_history;
  NeighList *hlist = history ? list->listgranhistory : NULL;
  const int dnum = hlist ? hlist->dnum : 0;
  if (hlist) {
    hlist->ipage->reset();
    hlist->dpage->reset();
  }

  int inum = 0;
  for (int i = 0; i < nlocal; i++) {
    int *neigh = ipage->vget();
    int *touch = NULL;
    double *hist = NULL;
    if (hlist) {
      touch = hlist->ipage->vget();
      hist = hlist->dpage->vget();
      if (!touch || !hist) error->one(FLERR, "Neighbor list overflow, boost neigh_modify one");
    }
    const double *xi = x[i];
    const double ri = radius[i];
    int n = 0, nh = 0;
    grid.candidates(i, xi, ri, [&](int j) {
      if (exclude && exclusion(i, j, type[i], type[j], mask, molecule)) return;
      const double dx = xi[0] - x[j][0], dy = xi[1] - x[j][1], dz = xi[2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = (ri + radius[j]) * contactDistanceFactor;
      if (rsq > (radsum + skin) * (radsum + skin)) return;
      neigh[n] = j;
      if (hlist) {
        int m = history->npartner_[i];
        if (rsq < radsum * radsum) {
          for (m = 0; m < history->npartner_[i]; m++)
            if (history->partner_[i][m] == tag[j]) break;
        }
        const bool kept = m < history->npartner_[i];
        touch[n] = kept ? 1 : 0;
        for (int d = 0; d < dnum; d++) hist[nh++] = kept ? history->contacthistory_[i][m * dnum + d] : 0.0;
      }
      n++;
    });
    ilist[inum++] = i;
    firstneigh[i] = neigh;
    numneigh[i] = n;
    ipage->vgot(n);
    if (ipage->status()) error->one(FLERR, "Neighbor list overflow, boost neigh_modify one");
    if (hlist) {
      hlist->firstneigh[i] = touch;
      hlist->firstdouble[i] = hist;
      hlist->ipage->vgot(n);
      hlist->dpage->vgot(nh);
    }
  }
  list->inum = inum;
}

}  // namespace LAMMPS_NS
