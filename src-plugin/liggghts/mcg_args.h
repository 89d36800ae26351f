/* liggghts-mcg: reading a fix's keyword values, with errors that name the fix, the keyword
   and the bad value.  GPL-2.0-or-later, as LIGGGHTS.

   LIGGGHTS' force->numeric() stops a run with "Expected floating point parameter in input
   script or data file", naming neither the command nor the keyword, and atof-style parsing
   takes "1e-3x" as 0.001. Every fix of this package reads its values through FixArgs:

     FixArgs a(error, this, narg, arg);
     growth_ = a.number_in(iarg, 0.0, 0.5, "growth", "an overlap threshold");   // (0, 0.5)
     every_  = a.steps(iarg, "every");                                           // >= 1

   iarg is the index of the keyword; the value is arg[iarg + 1]. The messages read
   "fix ID (style): keyword 'every' needs a number of steps" and
   "fix ID (style): 'every' must be >= 1, got '0'". */
#ifndef MCG_ARGS_H
#define MCG_ARGS_H

#include "error.h"
#include "fix.h"

#include "parse.h"

#include <cstdio>
#include <string>

namespace LIGGGHTS_MCG {

class FixArgs {
 public:
  FixArgs(LAMMPS_NS::Error *error, LAMMPS_NS::Fix *fix, int narg, char **arg) :
    error_(error), fix_(fix), narg_(narg), arg_(arg)
  {}

  /* stop the run with msg, prefixed by the fix's ID and style */
  void fail(const std::string &msg) const { error_->fix_error(FLERR, fix_, msg.c_str()); }

  /* the value after the keyword at iarg ("keyword 'K' needs WHAT" when there is none) */
  const char *value(int iarg, const char *what) const
  {
    if (iarg + 1 >= narg_) fail(std::string("keyword '") + arg_[iarg] + "' needs " + what);
    return arg_[iarg + 1];
  }

  /* any finite number */
  double number(int iarg, const char *what) const
  {
    const char *s = value(iarg, what);
    double v = 0.0;
    if (!mcg::parse_number(s, v)) fail(std::string("keyword '") + arg_[iarg] + "' needs " + what + ", got '" + s + "'");
    return v;
  }

  /* a number > 0 */
  double positive(int iarg, const char *what) const
  {
    const double v = number(iarg, what);
    if (!(v > 0.0)) bad(iarg, "must be > 0");
    return v;
  }

  /* a number >= lo */
  double at_least(int iarg, double lo, const char *what) const
  {
    const double v = number(iarg, what);
    if (!(v >= lo)) bad(iarg, "must be >= " + fmt(lo));
    return v;
  }

  /* a number in the open interval (lo, hi), or (lo, hi] with hi_closed */
  double number_in(int iarg, double lo, double hi, const char *what, bool hi_closed = false) const
  {
    const double v = number(iarg, what);
    if (!(v > lo && (hi_closed ? v <= hi : v < hi)))
      bad(iarg, std::string("must be in (") + fmt(lo) + ", " + fmt(hi) + (hi_closed ? "]" : ")"));
    return v;
  }

  /* an integer >= lo (a number of steps: lo = 1) */
  int integer(int iarg, int lo, const char *what) const
  {
    const char *s = value(iarg, what);
    int v = 0;
    if (!mcg::parse_int(s, v)) fail(std::string("keyword '") + arg_[iarg] + "' needs " + what + ", got '" + s + "'");
    if (v < lo) bad(iarg, "must be >= " + std::to_string(lo));
    return v;
  }

  int steps(int iarg, const char *what = "a number of steps") const { return integer(iarg, 1, what); }

  /* one of two words: true for the second ("keyword 'K' expects 'A' or 'B', got 'V'") */
  bool second_of(int iarg, const char *first, const char *second) const
  {
    const std::string v = iarg + 1 < narg_ ? arg_[iarg + 1] : "";
    if (v != first && v != second)
      fail(std::string("keyword '") + arg_[iarg] + "' expects '" + first + "' or '" + second + "', got '" + v + "'");
    return v == second;
  }

 private:
  void bad(int iarg, const std::string &rule) const
  {
    fail(std::string("'") + arg_[iarg] + "' " + rule + ", got '" + arg_[iarg + 1] + "'");
  }
  static std::string fmt(double x)
  {
    char b[32];
    snprintf(b, sizeof b, "%g", x);
    return b;
  }

  LAMMPS_NS::Error *error_;
  LAMMPS_NS::Fix *fix_;
  int narg_;
  char **arg_;
};

}  // namespace LIGGGHTS_MCG

#endif
