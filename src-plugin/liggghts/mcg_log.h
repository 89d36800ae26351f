/* liggghts-mcg: one line to the screen and the log file (call on rank 0).  GPL-2.0-or-later. */
#ifndef LMP_MCG_LOG_H
#define LMP_MCG_LOG_H

#include <cstdio>

namespace LAMMPS_NS {

inline void mcg_log_line(FILE *screen, FILE *logfile, const char *line)
{
  if (screen) fprintf(screen, "%s\n", line);
  if (logfile) fprintf(logfile, "%s\n", line);
}

}  // namespace LAMMPS_NS

#endif
