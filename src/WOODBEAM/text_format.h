/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: fast text of the dump formats "%g" and "%d": the same characters as
   printf in the C locale (std::to_chars with a precision is specified "as if by
   printf"), several times faster than snprintf (no format parsing, no locale, no
   multi-precision digits). The dumps use it for columns whose format is the default
   and snprintf for any other (dump_modify format). Without floating-point to_chars
   (older standard libraries) every column takes snprintf.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_TEXT_FORMAT_H
#define WOODBEAM_TEXT_FORMAT_H

#include <charconv>
#include <cstdio>
#include <cstring>

namespace WoodBeam {

#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
constexpr bool FAST_TEXT = true;
#else
constexpr bool FAST_TEXT = false;
#endif

// the formats with a fast path (a dump's per-column format has a trailing space)
enum TextFormat { TEXT_PRINTF, TEXT_G, TEXT_D };

inline TextFormat text_format(const char *f, bool integer)
{
  if (!FAST_TEXT) return TEXT_PRINTF;
  if (integer && (strcmp(f, "%d ") == 0 || strcmp(f, "%ld ") == 0 || strcmp(f, "%lld ") == 0)) return TEXT_D;
  if (!integer && strcmp(f, "%g ") == 0) return TEXT_G;
  return TEXT_PRINTF;
}

// "%g " of v at p (at least 32 chars of room); returns the end
inline char *put_g(char *p, double v)
{
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  char *e = std::to_chars(p, p + 31, v, std::chars_format::general, 6).ptr;
#else
  char *e = p + snprintf(p, 31, "%g", v);
#endif
  *e = ' ';
  return e + 1;
}

// "%lld " of v at p (at least 32 chars of room); returns the end
inline char *put_d(char *p, long long v)
{
  char *e = std::to_chars(p, p + 31, v).ptr;
  *e = ' ';
  return e + 1;
}

// a column value at p (room until end): the fast text for TEXT_G / TEXT_D, else
// snprintf of fmt (cut at end as snprintf cuts, one char left for the newline); the
// value is v as type T (an integer type for integer columns, double else)
template <class T> char *put_field(char *p, char *end, int fast, const char *fmt, T v)
{
  if (fast == TEXT_G) return put_g(p, static_cast<double>(v));
  if (fast == TEXT_D) return put_d(p, static_cast<long long>(v));
  const int k = snprintf(p, end - p, fmt, v);
  const long room = static_cast<long>(end - p) - 2;
  return p + (k < 0 ? 0 : (k < room ? k : (room > 0 ? room : 0)));
}

// n rows of text, row i by put_row(p, end, i) (-> the row's end; at most row_room
// chars) into buf of size maxbuf, grown by delta chars at a time through
// resize(new size) (which reallocates buf) up to limit; the length of the text, or -1
// if it would exceed limit
template <class PutRow, class Resize>
long text_rows(int n, int row_room, char *&buf, int &maxbuf, long delta, long limit, Resize resize,
               PutRow put_row)
{
  long offset = 0;
  for (int i = 0; i < n; i++) {
    if (offset + row_room > maxbuf) {
      if (offset + row_room + delta > limit) return -1;
      maxbuf = static_cast<int>(offset + row_room + delta);
      resize(maxbuf);
    }
    offset = put_row(buf + offset, buf + maxbuf, i) - buf;
  }
  return offset;
}

// n rows (as text_rows) written to fp through a block of 64 kB (no snapshot-sized text)
template <class PutRow> void write_rows(FILE *fp, int n, int row_room, PutRow put_row)
{
  constexpr int BLOCK = 1 << 16;
  char *text = new char[BLOCK + row_room];
  char *p = text;
  for (int i = 0; i < n; i++) {
    p = put_row(p, text + BLOCK + row_room, i);
    if (p - text >= BLOCK) {
      fwrite(text, 1, p - text, fp);
      p = text;
    }
  }
  fwrite(text, 1, p - text, fp);
  delete[] text;
}

}    // namespace WoodBeam

#endif
