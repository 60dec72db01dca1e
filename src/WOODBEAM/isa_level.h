/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the instruction-set levels of the SIMD loops (beam forces,
   beam_batch.cpp; Gear passes, gear_batch.cpp), one choice for all of them.

   With GCC on x86-64 Linux each loop is compiled once per level, AVX-512
   ("x86-64-v4"), AVX2 + FMA ("x86-64-v3") and SSE2 ("default"), so that one
   binary runs on every x86-64 node; elsewhere only "default". The level is
   chosen once (the best the CPU runs, or isa_select()) and used by every loop.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_ISA_LEVEL_H
#define WOODBEAM_ISA_LEVEL_H

// X(suffix, attribute) for every level of this build, best first: the order of
// isa_level(); a loop file defines one copy per level with it and indexes a table
// of the copies by isa_level()
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(WOODBEAM_NO_CLONES)
#define WOODBEAM_ISA_CLONES 1
#define WOODBEAM_FOR_EACH_ISA(X)                        \
  X(v4, __attribute__((target("arch=x86-64-v4"))))      \
  X(v3, __attribute__((target("arch=x86-64-v3"))))      \
  X(v1, )
#else
#define WOODBEAM_FOR_EACH_ISA(X) X(v1, )
#endif

namespace WoodBeam {

int isa_level();                 // index of the level in use (the best the CPU runs unless selected)
const char *isa_name();          // its name
const char *isa_names();         // every level of this build, best first
// Use level name (nullptr: the best the CPU runs). Returns 0, -1 if this CPU cannot run
// it (the level in use is unchanged), -2 if the build has no level of that name.
int isa_select(const char *name);

}    // namespace WoodBeam

#endif
