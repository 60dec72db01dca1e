/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: dump custom/fast
   dump custom with the text of its default formats ("%g", "%d") written by
   text_format.h instead of snprintf/fprintf: the same files, several times faster
   (the per-atom frames of a paper-size test). Everything else is dump custom's.
------------------------------------------------------------------------- */

#ifdef DUMP_CLASS
// clang-format off
DumpStyle(custom/fast,DumpCustomFast);
// clang-format on
#else

#ifndef LMP_DUMP_CUSTOM_FAST_H
#define LMP_DUMP_CUSTOM_FAST_H

#include "dump_custom.h"

#include <vector>

namespace LAMMPS_NS {

class DumpCustomFast : public DumpCustom {
 public:
  DumpCustomFast(class LAMMPS *, int, char **);

 protected:
  void init_style() override;
  int count() override;
  int convert_string(int, double *) override;
  void write_data(int, double *) override;

 private:
  std::vector<int> vfast;    // per column: WoodBeam::TextFormat, -1 for a text column
  bool text_columns;         // a column of type names: dump custom's own writer
  char *put_row(char *p, char *end, const double *row) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
