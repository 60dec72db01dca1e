/* ----------------------------------------------------------------------
   WOODBEAM: the instruction-set level of the SIMD loops (see isa_level.h)
------------------------------------------------------------------------- */

#include "isa_level.h"

#include <cstring>
#include <string>

namespace WoodBeam {

namespace {

struct Level {
  const char *name;
  bool (*runs_here)();
};

#ifdef WOODBEAM_ISA_CLONES
const Level LEVELS[] = {{"x86-64-v4", [] { return __builtin_cpu_supports("x86-64-v4") > 0; }},
                        {"x86-64-v3", [] { return __builtin_cpu_supports("x86-64-v3") > 0; }},
                        {"default", [] { return true; }}};
#else
const Level LEVELS[] = {{"default", [] { return true; }}};
#endif
constexpr int NLEVEL = sizeof(LEVELS) / sizeof(LEVELS[0]);

int level = -1;    // the level in use (set at the first call)

}    // namespace

int isa_select(const char *name)
{
#ifdef WOODBEAM_ISA_CLONES
  __builtin_cpu_init();
#endif
  for (int l = 0; l < NLEVEL; l++) {
    if (name && std::strcmp(name, LEVELS[l].name) != 0) continue;
    if (!LEVELS[l].runs_here()) {
      if (name) return -1;
      continue;
    }
    level = l;
    return 0;
  }
  return -2;
}

int isa_level()
{
  if (level < 0) isa_select(nullptr);
  return level;
}

const char *isa_name()
{
  return LEVELS[isa_level()].name;
}

const char *isa_names()
{
  static std::string names;
  if (names.empty())
    for (const Level &l : LEVELS) names += (names.empty() ? "" : ", ") + std::string(l.name);
  return names.c_str();
}

}    // namespace WoodBeam
