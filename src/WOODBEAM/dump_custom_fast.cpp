/* ----------------------------------------------------------------------
   WOODBEAM package: dump custom/fast (see dump_custom_fast.h)

   Only the text of the rows changes hands: columns whose format is the default
   ("%g" for a float, "%d" for an integer; text_format.h) are written by to_chars,
   any other (dump_modify format) by snprintf as dump custom does. With a column of
   type names (type labels, dump_modify element) or binary output dump custom's own
   writer runs.
------------------------------------------------------------------------- */

#include "dump_custom_fast.h"

#include "memory.h"
#include "text_format.h"

#include <algorithm>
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

// one row at p (room until end, at least nfield * ONEFIELD + 1 chars); returns its end
char *DumpCustomFast::put_row(char *p, char *end, const double *row) const
{
  for (int j = 0; j < nfield; j++) {
    int k;
    if (vfast[j] == WoodBeam::TEXT_G) {
      p = WoodBeam::put_g(p, row[j]);
      continue;
    } else if (vfast[j] == WoodBeam::TEXT_D) {
      p = WoodBeam::put_d(p, static_cast<long long>(row[j]));
      continue;
    } else if (vtype[j] == Dump::INT) k = snprintf(p, end - p, vformat[j], static_cast<int>(row[j]));
    else if (vtype[j] == Dump::BIGINT) k = snprintf(p, end - p, vformat[j], static_cast<bigint>(row[j]));
    else k = snprintf(p, end - p, vformat[j], row[j]);
    p += std::max(0, std::min<int>(k, end - p - 2));
  }
  *p++ = '\n';
  return p;
}

int DumpCustomFast::convert_string(int n, double *mybuf)
{
  if (text_columns) return DumpCustom::convert_string(n, mybuf);
  int offset = 0;
  for (int i = 0; i < n; i++) {
    if (offset + nfield * ONEFIELD + 1 > maxsbuf) {
      if ((bigint) maxsbuf + DELTA > MAXSMALLINT) return -1;
      maxsbuf += DELTA;
      memory->grow(sbuf, maxsbuf, "dump:sbuf");
    }
    offset = put_row(&sbuf[offset], sbuf + maxsbuf, mybuf + (bigint) i * size_one) - sbuf;
  }
  return offset;
}

// buffer no: the rows formatted through a small block of text (no snapshot-sized string)
void DumpCustomFast::write_data(int n, double *mybuf)
{
  if (binary || buffer_flag == 1 || text_columns) {
    DumpCustom::write_data(n, mybuf);
    return;
  }
  constexpr int BLOCK = 1 << 16;
  std::vector<char> text(BLOCK + nfield * ONEFIELD + 1);
  char *p = text.data();
  for (int i = 0; i < n; i++) {
    p = put_row(p, text.data() + text.size(), mybuf + (bigint) i * size_one);
    if (p - text.data() >= BLOCK) {
      fwrite(text.data(), 1, p - text.data(), fp);
      p = text.data();
    }
  }
  fwrite(text.data(), 1, p - text.data(), fp);
}
