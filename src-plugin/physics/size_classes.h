/* liggghts-mcg: candidate pairs of a polydisperse set of spheres, binned by size class.
 *
 * Pure C++. One grid of bins sized for the largest grain makes every fine grain scan the
 * volume of the coarsest contact: in an MCG scene with factors 8/4/2 a grain at l = 2 looks
 * at some 25 times the candidates it would in a bed of its own size. Here the grains are
 * split into size classes (radii within a ratio `ratio` of each other, at most `max_classes`),
 * each class binned on its own grid whose bins are half the class's own contact cutoff, over
 * the bounding box of that class's grains only. A grain i looks into class k's grid within
 * (r_i + R_k) f + skin (R_k the largest radius of class k, f the contact distance factor),
 * which bounds every pair distance (r_i + r_j) f + skin with j in k; bins out of that sphere
 * are left out row by row. The candidates j of i are those with j > i (each pair once, from
 * the lower index, the side that sees it whichever classes the two are in).
 *
 * The pair test itself, (r_i + r_j) f + skin, is the caller's: the grid only bounds it.
 * Classes are taken afresh at every build from the radii present, so grains that grow, refine
 * or coarsen between builds need nothing; a class whose grid would have more bins than
 * 4 x its grains + 64 (a few fine grains strewn over a coarse bed) gets larger bins.
 */
#ifndef MCG_SIZE_CLASSES_H
#define MCG_SIZE_CLASSES_H

#include <algorithm>
#include <cmath>
#include <vector>

namespace mcg {

class SizeClassGrid {
 public:
  /* ratio > 1: the radius span of one class; max_classes >= 1 */
  explicit SizeClassGrid(double ratio = 2.0, int max_classes = 8) : ratio_(ratio), max_classes_(max_classes) {}

  /* bin n spheres (centres x[i][0..2], radii r[i] > 0) for pair cutoffs (r_i + r_j) f + skin */
  void build(int n, const double *const *x, const double *r, double f, double skin)
  {
    f_ = f;
    skin_ = skin;
    cls_.assign(n, 0);
    next_.assign(n, -1);
    classes_.clear();
    if (n == 0) return;
    double rmax = r[0];
    for (int i = 1; i < n; ++i) rmax = std::max(rmax, r[i]);
    // class of each sphere: k with rmax / ratio^(k+1) < r <= rmax / ratio^k, the last one open
    std::vector<int> count(max_classes_, 0);
    const double lr = std::log(ratio_);
    for (int i = 0; i < n; ++i) {
      int k = static_cast<int>(std::floor(std::log(rmax / r[i]) / lr));
      k = std::min(std::max(k, 0), max_classes_ - 1);
      cls_[i] = k;
      ++count[k];
    }
    // occupied classes only, renumbered from the coarsest
    std::vector<int> slot(max_classes_, -1);
    for (int k = 0; k < max_classes_; ++k) {
      if (!count[k]) continue;
      slot[k] = static_cast<int>(classes_.size());
      classes_.emplace_back();
      classes_.back().count = count[k];
    }
    for (int i = 0; i < n; ++i) {
      Class &c = classes_[slot[cls_[i]]];
      cls_[i] = slot[cls_[i]];
      if (c.rmax < 0.0) {
        c.rmax = r[i];
        for (int d = 0; d < 3; ++d) c.lo[d] = c.hi[d] = x[i][d];
      } else {
        c.rmax = std::max(c.rmax, r[i]);
        for (int d = 0; d < 3; ++d) {
          c.lo[d] = std::min(c.lo[d], x[i][d]);
          c.hi[d] = std::max(c.hi[d], x[i][d]);
        }
      }
    }
    std::size_t nbins = 0;
    for (Class &c : classes_) {
      c.bin = 0.5 * (2.0 * c.rmax * f + skin);
      const double cap = 4.0 * c.count + 64.0;
      for (;;) {
        c.inv = 1.0 / c.bin;
        double cells = 1.0;
        for (int d = 0; d < 3; ++d) {
          c.n[d] = static_cast<int>((c.hi[d] - c.lo[d]) * c.inv) + 1;
          cells *= c.n[d];
        }
        if (cells <= cap) break;
        c.bin *= std::max(1.05, 0.95 * std::cbrt(cells / cap));
      }
      c.first = nbins;
      nbins += static_cast<std::size_t>(c.n[0]) * c.n[1] * c.n[2];
    }
    head_.assign(nbins, -1);
    // in reverse, so that each bin lists its spheres in increasing index
    for (int i = n - 1; i >= 0; --i) {
      const Class &c = classes_[cls_[i]];
      int b[3];
      for (int d = 0; d < 3; ++d) b[d] = std::min(static_cast<int>((x[i][d] - c.lo[d]) * c.inv), c.n[d] - 1);
      const std::size_t at = c.first + (static_cast<std::size_t>(b[2]) * c.n[1] + b[1]) * c.n[0] + b[0];
      next_[i] = head_[at];
      head_[at] = i;
    }
  }

  /* call visit(j) for every candidate j > i of sphere i (centre xi, radius ri): all j whose
   * pair distance can be within (ri + r_j) f + skin, and only few others */
  template <class Visit>
  void candidates(int i, const double *xi, double ri, Visit &&visit) const
  {
    for (const Class &c : classes_) {
      // a relative margin far above round-off keeps pairs at the cutoff itself
      const double cut = ((ri + c.rmax) * f_ + skin_) * (1.0 + 1e-10);
      const double cut2 = cut * cut;
      int lo[3], hi[3];
      bool none = false;
      for (int d = 0; d < 2; ++d) {
        lo[d] = std::max(static_cast<int>(std::floor((xi[d] - cut - c.lo[d]) * c.inv)), 0);
        hi[d] = std::min(static_cast<int>(std::floor((xi[d] + cut - c.lo[d]) * c.inv)), c.n[d] - 1);
        if (lo[d] > hi[d]) none = true;
      }
      if (none) continue;
      for (int by = lo[1]; by <= hi[1]; ++by) {
        const double dy = gap(xi[1], c.lo[1] + by * c.bin, c.bin);
        for (int bx = lo[0]; bx <= hi[0]; ++bx) {
          const double dx = gap(xi[0], c.lo[0] + bx * c.bin, c.bin);
          const double rest = cut2 - dx * dx - dy * dy;
          if (rest < 0.0) continue;
          const double h = std::sqrt(rest);
          const int zlo = std::max(static_cast<int>(std::floor((xi[2] - h - c.lo[2]) * c.inv)), 0);
          const int zhi = std::min(static_cast<int>(std::floor((xi[2] + h - c.lo[2]) * c.inv)), c.n[2] - 1);
          for (int bz = zlo; bz <= zhi; ++bz) {
            for (int j = head_[c.first + (static_cast<std::size_t>(bz) * c.n[1] + by) * c.n[0] + bx]; j >= 0;
                 j = next_[j])
              if (j > i) visit(j);
          }
        }
      }
    }
  }

  int classes() const { return static_cast<int>(classes_.size()); }
  /* class of sphere i, 0 the coarsest occupied */
  int class_of(int i) const { return cls_[i]; }
  int class_count(int k) const { return classes_[k].count; }
  double class_rmax(int k) const { return classes_[k].rmax; }
  double class_bin(int k) const { return classes_[k].bin; }
  std::size_t bins() const { return head_.size(); }

 private:
  struct Class {
    int count = 0;
    double rmax = -1.0;
    double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {0.0, 0.0, 0.0};
    double bin = 0.0, inv = 0.0;
    int n[3] = {1, 1, 1};
    std::size_t first = 0;  // its first bin in head_
  };

  /* distance from coordinate p to the bin [b0, b0 + w] along one axis */
  static double gap(double p, double b0, double w)
  {
    if (p < b0) return b0 - p;
    if (p > b0 + w) return p - b0 - w;
    return 0.0;
  }

  double ratio_;
  int max_classes_;
  double f_ = 1.0, skin_ = 0.0;
  std::vector<Class> classes_;
  std::vector<int> cls_, next_, head_;
};

}  // namespace mcg

#endif
