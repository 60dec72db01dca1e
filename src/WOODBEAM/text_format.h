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

}    // namespace WoodBeam

#endif
