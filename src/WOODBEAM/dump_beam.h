/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: dump beam
   Per-beam output of bond_style timoshenko (atom IDs, type, state) of every
   intact beam, packed straight into the dump buffer: the rows of dump local of
   compute bond/local + compute property/local, with one copy of the data in
   memory instead of three. File format and header are those of dump local.
------------------------------------------------------------------------- */

#ifdef DUMP_CLASS
// clang-format off
DumpStyle(beam,DumpBeam);
// clang-format on
#else

#ifndef LMP_DUMP_BEAM_H
#define LMP_DUMP_BEAM_H

#include "dump.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class DumpBeam : public Dump {
 public:
  DumpBeam(class LAMMPS *, int, char **);
  ~DumpBeam() override;

 protected:
  void init_style() override;
  int modify_param(int, char **) override;
  void write_header(bigint) override;
  int count() override;
  void pack(tagint *) override;
  int convert_string(int, double *) override;
  void write_data(int, double *) override;

 public:
  // column sources: atom IDs, bond type, energy, or an entry of the bond's svector
  enum { ATOM1 = -1, ATOM2 = -2, TYPE = -3, ENERGY = -4 };

 private:
  enum Kind { TAG, INT, FLOAT };    // how a column is written: as tagint, int or double
  std::vector<int> source;
  std::vector<Kind> kind;
  std::vector<std::string> vformat;    // per-column format (with a trailing space)
  std::vector<int> vfast;              // per column: WoodBeam::TextFormat of vformat
  std::string columns_default, columns, label;
  int rows(bool fill);
  char *put_row(char *p, char *end, const double *row) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
