/* liggghts-mcg: strict reading of numbers from input words (pure C++).

   strtod and atof take a prefix ("1e-3x" reads as 0.001, "abc" as 0): an input script's
   typo would run silently wrong. These accept a word only when all of it is the number. */
#ifndef MCG_PARSE_H
#define MCG_PARSE_H

#include <cerrno>
#include <climits>
#include <cstdlib>

namespace mcg {

/* the whole of s is one finite number */
inline bool parse_number(const char *s, double &v)
{
  if (!s || !*s) return false;
  char *end = NULL;
  errno = 0;
  const double x = strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !(x - x == 0.0)) return false;
  v = x;
  return true;
}

/* the whole of s is one integer that fits an int */
inline bool parse_int(const char *s, int &v)
{
  if (!s || !*s) return false;
  char *end = NULL;
  errno = 0;
  const long x = strtol(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE || x < INT_MIN || x > INT_MAX) return false;
  v = static_cast<int>(x);
  return true;
}

}  // namespace mcg

#endif
