// WOODBEAM as a LAMMPS plugin: `plugin load woodbeamplugin.so` registers the
// same styles that a LAMMPS built with the WOODBEAM package has built in, except
// dump beam and dump custom/fast: neither LAMMPS 4Feb2025 nor 4Jul2026 loads dump styles from plugins
// (their PLUGIN/plugin.cpp knows pair ... command, and 4Jul2026 run and min, no dump).
#include "lammpsplugin.h"
#include "version.h"

#include <cstring>

#include "bond_timoshenko.h"
#include "fix_beam_break.h"
#include "fix_beam_grip.h"
#include "fix_beam_frames.h"
#include "fix_beam_load.h"
#include "fix_gear.h"

using namespace LAMMPS_NS;

template <class T> static Bond *bond_creator(LAMMPS *lmp) { return new T(lmp); }
template <class T> static Fix *fix_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

static void reg(void *lmp, void *handle, void *regfunc, const char *style, const char *name,
                void *creator)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = "WOODBEAM beam-lattice styles for wood (Wittel et al.)";
  plugin.author = "WOODBEAM developers";
  if (strcmp(style, "fix") == 0)
    plugin.creator.v2 = (lammpsplugin_factory2 *) creator;
  else
    plugin.creator.v1 = (lammpsplugin_factory1 *) creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  reg(lmp, handle, regfunc, "bond", "timoshenko", (void *) &bond_creator<BondTimoshenko>);
  reg(lmp, handle, regfunc, "fix", "gear", (void *) &fix_creator<FixGear>);
  reg(lmp, handle, regfunc, "fix", "beam/break", (void *) &fix_creator<FixBeamBreak>);
  reg(lmp, handle, regfunc, "fix", "beam/grip", (void *) &fix_creator<FixBeamGrip>);
  reg(lmp, handle, regfunc, "fix", "beam/load", (void *) &fix_creator<FixBeamLoad>);
  reg(lmp, handle, regfunc, "fix", "beam/frames", (void *) &fix_creator<FixBeamFrames>);
}
