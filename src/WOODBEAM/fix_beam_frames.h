/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: fix beam/frames
   Frames that follow the events: a global flag, 1 on the steps a frame is due, for
   dump_modify skip; spaced by a loading progress and by broken walls within a frame
   budget (the rule: beam_frames.h). See doc/fix_beam_frames.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(beam/frames,FixBeamFrames);
// clang-format on
#else

#ifndef LMP_FIX_BEAM_FRAMES_H
#define LMP_FIX_BEAM_FRAMES_H

#include "fix.h"

#include "beam_frames.h"

#include <string>

namespace LAMMPS_NS {

class FixBeamFrames : public Fix {
 public:
  FixBeamFrames(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  std::string load_name, broken_name;    // equal-style variables (without v_)
  int load_var, broken_var;
  double load_span, broken_span;         // expected over the run
  double dd, dn;                         // progress units: load per frame, broken walls per frame
  WoodBeam::FrameBudget state;
  int started;
  bigint frame_step;                     // the last step that is a frame (-1: none)
  bigint first_step;

  double progress();
};

}    // namespace LAMMPS_NS

#endif
#endif
