/* ----------------------------------------------------------------------
   WOODBEAM package: dump beam (see dump_beam.h)

   Rows are the intact beams of compute bond/local, in its order: every bond of
   an owned atom in the group whose partner is in the group (with newton_bond
   off once, from its lower-ID end). Broken beams (negative type; compute
   bond/local lists them with zero state) are left out, so that a crack is a
   gap in the bonds OVITO draws from the file. The values come from bond_style
   timoshenko's single(), named by beam_output.h.
   Header: that of dump local, labelled BONDS and with OVITO's bond property
   names for the atom IDs and type (OVITO opens it without a column mapping).
   Formats (TAGINT_FORMAT for the atom IDs, %d for the type, %g else;
   dump_modify format line / int / float / N, colname, label) and buffer yes/no
   follow dump local.
------------------------------------------------------------------------- */

#include "dump_beam.h"

#include "beam_output.h"
#include "text_format.h"

#include "atom.h"
#include "atom_vec.h"
#include "bond.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "update.h"
#include "variable.h"
#include "woodbeam_compat.h"

#include <cstring>

using namespace LAMMPS_NS;

static constexpr int ONEFIELD = 32;      // characters per value in the text buffer
static constexpr int DELTA = 1048576;    // growth of the text buffer

using WoodBeam::BEAM_OUTPUT_NAMES;
using WoodBeam::NBEAM_OUTPUT;

// the values dump beam adds to those of single()'s svector (sources < 0), with their
// column names: OVITO's standard bond properties (spaces left out, components after a
// dot), which its LAMMPS dump local reader maps by name; the svector values keep their
// keyword as column name
static constexpr struct {
  const char *name;
  int source;
  const char *column;
} OWN_VALUES[] = {{"atom1", DumpBeam::ATOM1, "ParticleIdentifiers.A"},
                  {"atom2", DumpBeam::ATOM2, "ParticleIdentifiers.B"},
                  {"type", DumpBeam::TYPE, "BondType"},
                  {"energy", DumpBeam::ENERGY, "energy"}};

static constexpr int UNKNOWN = -1000;

// the source of a value keyword: one of OWN_VALUES, or its index in the svector
static int value_source(const char *word)
{
  for (const auto &v : OWN_VALUES)
    if (strcmp(word, v.name) == 0) return v.source;
  for (int s = 0; s < NBEAM_OUTPUT; s++)
    if (strcmp(word, BEAM_OUTPUT_NAMES[s]) == 0) return s;
  return UNKNOWN;
}

// the default column name of a value keyword
static const char *column_name(const char *word)
{
  for (const auto &v : OWN_VALUES)
    if (strcmp(word, v.name) == 0) return v.column;
  return word;
}

// "atom1 atom2 ... Mj": the value keywords
static std::string value_keywords()
{
  std::string list;
  for (const auto &v : OWN_VALUES) list += std::string(list.empty() ? "" : " ") + v.name;
  for (const char *name : BEAM_OUTPUT_NAMES) list += std::string(" ") + name;
  return list;
}

// an integer format for the atom IDs: a plain %d (no length modifier) widened to
// TAGINT_FORMAT, as dump custom does for its bigint columns
static std::string tagint_format(const std::string &f)
{
  const auto pct = f.find('%');
  const auto d = (pct == std::string::npos) ? pct : f.find('d', pct);
  if (d == std::string::npos || strchr("hljztLq", f[d - 1])) return f;
  return f.substr(0, d) + (TAGINT_FORMAT + 1) + f.substr(d + 1);
}

// label BONDS: OVITO's dump local reader takes the rows for bonds
DumpBeam::DumpBeam(LAMMPS *lmp, int narg, char **arg) : Dump(lmp, narg, arg), label("BONDS")
{
  if (narg < 6) utils::missing_cmd_args(FLERR, "dump beam", error);
  if (atom->avec->bonds_allow == 0) error->all(FLERR, "Dump beam requires an atom style with bonds");
  if (binary) error->all(FLERR, "Dump beam writes text files only");
  clearstep = 1;
  if (utils::inumeric(FLERR, arg[3], false, lmp) <= 0)
    error->all(FLERR, "Dump beam: output interval must be > 0, got {}", arg[3]);

  std::string fmt;
  for (int iarg = 5; iarg < narg; iarg++) {
    const char *a = arg[iarg];
    const int s = value_source(a);
    if (s == UNKNOWN) error->all(FLERR, "Dump beam: unknown value {} (use {})", a, value_keywords());
    source.push_back(s);
    kind.push_back((s == ATOM1 || s == ATOM2) ? TAG : (s == TYPE) ? INT : FLOAT);
    fmt += (kind.back() == TAG) ? TAGINT_FORMAT " " : (kind.back() == INT) ? "%d " : "%g ";
    if (!columns_default.empty()) columns_default += " ";
    columns_default += column_name(a);
    key2col[a] = iarg - 5;
  }
  size_one = (int) source.size();
  fmt.resize(fmt.size() - 1);
  format_default = utils::strdup(fmt);
  format_column_user = new char *[size_one];
  for (int i = 0; i < size_one; i++) format_column_user[i] = nullptr;
  keyword_user.resize(size_one);
  vformat.resize(size_one);
  vfast.resize(size_one);
  buffer_allow = 1;
  buffer_flag = 1;
}

DumpBeam::~DumpBeam()
{
  for (int i = 0; i < size_one; i++) delete[] format_column_user[i];
  delete[] format_column_user;
}

void DumpBeam::init_style()
{
  if (force->bond == nullptr || !force->bond_match("timoshenko"))
    error->all(FLERR, "Dump beam requires bond_style timoshenko");
  if (force->bond->single_extra < NBEAM_OUTPUT)
    error->all(FLERR, "Dump beam: the bond style gives {} state values, needs {}",
               force->bond->single_extra, (int) NBEAM_OUTPUT);
  if (sort_flag && sortcol == 0) error->all(FLERR, "Dump beam cannot sort by atom ID");

  // column labels: defaults, or dump_modify colname
  columns.clear();
  int icol = 0;
  for (const auto &item : utils::split_words(columns_default)) {
    if (!columns.empty()) columns += " ";
    columns += keyword_user[icol].empty() ? item : keyword_user[icol];
    ++icol;
  }

  // formats, lowest to highest priority: line, int/float, column
  delete[] format;
  format = utils::strdup(format_line_user ? format_line_user : format_default);
  auto words = utils::split_words(format);
  if ((int) words.size() < size_one) error->all(FLERR, "Dump_modify format line is too short: {}", format);
  for (int i = 0; i < size_one; i++) {
    if (format_column_user[i]) vformat[i] = format_column_user[i];
    else if (kind[i] != FLOAT && format_int_user) vformat[i] = format_int_user;
    else if (kind[i] == FLOAT && format_float_user) vformat[i] = format_float_user;
    else vformat[i] = words[i];
    if (kind[i] == TAG) vformat[i] = tagint_format(vformat[i]);
    vformat[i] += " ";
    vfast[i] = WoodBeam::text_format(vformat[i].c_str(), kind[i] != FLOAT);
  }

  domain->boundary_string(boundstr);
  if (multifile == 0) openfile();
}

int DumpBeam::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "label") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "dump_modify label", error);
    label = arg[1];
    return 2;
  }
  if (strcmp(arg[0], "format") == 0) {
    if (narg >= 2 && strcmp(arg[1], "none") == 0) {
      for (int i = 0; i < size_one; i++) {
        delete[] format_column_user[i];
        format_column_user[i] = nullptr;
      }
      return 2;
    }
    if (narg < 3) utils::missing_cmd_args(FLERR, "dump_modify format", error);
    if (strcmp(arg[1], "int") == 0) {
      delete[] format_int_user;
      format_int_user = utils::strdup(arg[2]);
    } else if (strcmp(arg[1], "float") == 0) {
      delete[] format_float_user;
      format_float_user = utils::strdup(arg[2]);
    } else {
      const int i = utils::inumeric(FLERR, arg[1], false, lmp) - 1;
      if (i < 0 || i >= size_one) error->all(FLERR, "Dump_modify format column {} out of range", arg[1]);
      delete[] format_column_user[i];
      format_column_user[i] = utils::strdup(arg[2]);
    }
    return 3;
  }
  return 0;
}

// the header of dump local
void DumpBeam::write_header(bigint ndump)
{
  if (me != 0) return;
  if (unit_flag && !unit_count) {
    ++unit_count;
    utils::print(fp, "ITEM: UNITS\n{}\n", update->unit_style);
  }
  if (time_flag) utils::print(fp, "ITEM: TIME\n{:.16}\n", compute_time());
  utils::print(fp, "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF {}\n{}\n", update->ntimestep, label, ndump);
  if (domain->triclinic)
    utils::print(fp,
                 "ITEM: BOX BOUNDS xy xz yz {}\n{:>1.16e} {:>1.16e} {:>1.16e}\n{:>1.16e} {:>1.16e} "
                 "{:>1.16e}\n{:>1.16e} {:>1.16e} {:>1.16e}\n",
                 boundstr, boxxlo, boxxhi, boxxy, boxylo, boxyhi, boxxz, boxzlo, boxzhi, boxyz);
  else
    utils::print(fp, "ITEM: BOX BOUNDS {}\n{:>1.16e} {:>1.16e}\n{:>1.16e} {:>1.16e}\n{:>1.16e} {:>1.16e}\n",
                 boundstr, boxxlo, boxxhi, boxylo, boxyhi, boxzlo, boxzhi);
  utils::print(fp, "ITEM: {} {}\n", label, columns);
}

// a frame that dump_modify skip drops has no rows to count (Dump::write tests the skip
// variable after count(), which for dump custom invokes computes; dump beam has none)
int DumpBeam::count()
{
  if (skipflag && input->variable->compute_equal(skipindex) != 0.0) return 0;
  return rows(false);
}

void DumpBeam::pack(tagint * /*ids*/)
{
  rows(true);
}

/* ----------------------------------------------------------------------
   count (fill = false) or write the rows into buf, in compute bond/local's order
------------------------------------------------------------------------- */

int DumpBeam::rows(bool fill)
{
  double **x = atom->x;
  tagint *tag = atom->tag;
  int *mask = atom->mask;
  int *num_bond = atom->num_bond;
  tagint **bond_atom = atom->bond_atom;
  int **bond_type = atom->bond_type;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  Bond *bond = force->bond;

  int m = 0;
  for (int i1 = 0; i1 < nlocal; i1++) {
    if (!(mask[i1] & groupbit)) continue;
    for (int k = 0; k < num_bond[i1]; k++) {
      const int btype = bond_type[i1][k];
      const int i2 = atom->map(bond_atom[i1][k]);
      if (i2 < 0 || !(mask[i2] & groupbit)) continue;
      if (newton_bond == 0 && tag[i1] > tag[i2]) continue;
      if (btype <= 0) continue;    // broken
      if (fill) {
        double dx = x[i1][0] - x[i2][0], dy = x[i1][1] - x[i2][1], dz = x[i1][2] - x[i2][2];
        WoodbeamCompat::minimum_image(domain, FLERR, dx, dy, dz);
        double fbond;
        const double energy = bond->single(btype, dx * dx + dy * dy + dz * dz, i1, i2, fbond);
        double *row = buf + (bigint) m * size_one;
        for (int c = 0; c < size_one; c++) {
          const int s = source[c];
          if (s == ATOM1) row[c] = tag[i1];
          else if (s == ATOM2) row[c] = tag[i2];
          else if (s == TYPE) row[c] = btype;
          else if (s == ENERGY) row[c] = energy;
          else row[c] = bond->svector[s];
        }
      }
      m++;
    }
  }
  return m;
}

/* ----------------------------------------------------------------------
   text output: one line per beam (buffer yes: the lines of all ranks as one string)
------------------------------------------------------------------------- */

// one row of text at p (room until end, at least size_one * ONEFIELD + 1 chars); returns its end
char *DumpBeam::put_row(char *p, char *end, const double *row) const
{
  for (int j = 0; j < size_one; j++) {
    const char *f = vformat[j].c_str();
    if (kind[j] == TAG) p = WoodBeam::put_field(p, end, vfast[j], f, static_cast<tagint>(row[j]));
    else if (kind[j] == INT) p = WoodBeam::put_field(p, end, vfast[j], f, static_cast<int>(row[j]));
    else p = WoodBeam::put_field(p, end, vfast[j], f, row[j]);
  }
  *p++ = '\n';
  return p;
}

int DumpBeam::convert_string(int n, double *mybuf)
{
  auto resize = [this](int size) { memory->grow(sbuf, size, "dump:sbuf"); };
  auto row = [this, mybuf](char *p, char *end, int i) { return put_row(p, end, mybuf + (bigint) i * size_one); };
  return (int) WoodBeam::text_rows(n, size_one * ONEFIELD + 1, sbuf, maxsbuf, DELTA, MAXSMALLINT, resize, row);
}

// buffer yes: the text of convert_string; buffer no: the rows through a small block
void DumpBeam::write_data(int n, double *mybuf)
{
  if (buffer_flag == 1) {
    if (mybuf) fwrite(mybuf, sizeof(char), n, fp);
    return;
  }
  WoodBeam::write_rows(fp, n, size_one * ONEFIELD + 1,
                       [this, mybuf](char *p, char *end, int i) { return put_row(p, end, mybuf + (bigint) i * size_one); });
}
