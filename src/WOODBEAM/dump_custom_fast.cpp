/* ----------------------------------------------------------------------
   WOODBEAM package: dump custom/fast (see dump_custom_fast.h)

   Only the text of the rows changes hands: columns whose format is the default
   ("%g" for a float, "%d" for an integer; text_format.h) are written by to_chars,
   any other (dump_modify format) by snprintf as dump custom does. With a column of
   type names (type labels, dump_modify element) or binary output dump custom's own
   writer runs.
------------------------------------------------------------------------- */

#include "dump_custom_fast.h"

#include "input.h"
#include "memory.h"
#include "text_format.h"
#include "variable.h"

#include <cstdio>

using namespace LAMMPS_NS;

static constexpr int ONEFIELD = 32;      // characters per value in the text buffer (as dump custom)
static constexpr int DELTA = 1048576;    // growth of the text buffer (as dump custom)

DumpCustomFast::DumpCustomFast(LAMMPS *lmp, int narg, char **arg) :
    DumpCustom(lmp, narg, arg), text_columns(false)
{
}

void DumpCustomFast::init_style()
{
  DumpCustom::init_style();
  vfast.assign(nfield, -1);
  text_columns = false;
  for (int j = 0; j < nfield; j++) {
    if (vtype[j] == Dump::STRING || vtype[j] == Dump::STRING2) text_columns = true;
    else vfast[j] = WoodBeam::text_format(vformat[j], vtype[j] != Dump::DOUBLE);
  }
}

// a frame that dump_modify skip drops: no rows to select (Dump::write tests the skip
// variable after count(), because dump custom's count() invokes computes, evaluates
// atom-style variables and updates threshold LAST values; with none of these the
// skipped frame does not depend on count())
int DumpCustomFast::count()
{
  if (skipflag && ncompute == 0 && nvariable == 0 && nthreshlast == 0 &&
      input->variable->compute_equal(skipindex) != 0.0)
    return 0;
  return DumpCustom::count();
}

// one row at p (room until end, at least nfield * ONEFIELD + 1 chars); returns its end
char *DumpCustomFast::put_row(char *p, char *end, const double *row) const
{
  for (int j = 0; j < nfield; j++) {
    if (vtype[j] == Dump::INT) p = WoodBeam::put_field(p, end, vfast[j], vformat[j], static_cast<int>(row[j]));
    else if (vtype[j] == Dump::BIGINT)
      p = WoodBeam::put_field(p, end, vfast[j], vformat[j], static_cast<bigint>(row[j]));
    else p = WoodBeam::put_field(p, end, vfast[j], vformat[j], row[j]);
  }
  *p++ = '\n';
  return p;
}

int DumpCustomFast::convert_string(int n, double *mybuf)
{
  if (text_columns) return DumpCustom::convert_string(n, mybuf);
  auto resize = [this](int size) { memory->grow(sbuf, size, "dump:sbuf"); };
  auto row = [this, mybuf](char *p, char *end, int i) { return put_row(p, end, mybuf + (bigint) i * size_one); };
  return (int) WoodBeam::text_rows(n, nfield * ONEFIELD + 1, sbuf, maxsbuf, DELTA, MAXSMALLINT, resize, row);
}

// buffer no: the rows through a small block of text (no snapshot-sized string)
void DumpCustomFast::write_data(int n, double *mybuf)
{
  if (binary || buffer_flag == 1 || text_columns) {
    DumpCustom::write_data(n, mybuf);
    return;
  }
  WoodBeam::write_rows(fp, n, nfield * ONEFIELD + 1,
                       [this, mybuf](char *p, char *end, int i) { return put_row(p, end, mybuf + (bigint) i * size_one); });
}
