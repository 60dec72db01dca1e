/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: the frame rule of fix beam/frames, independent of LAMMPS.
   Frames follow the events: a decision every few steps writes a frame when the progress
   p = p0 + (q - q0) / m, q = load / dd + broken / dn, has crossed an integer since the
   last decision. The budget counts the first and the final frame; the final one is the
   deck's (write_dump after the run), so a run writes at most budget - 1. Once 3/4 of the
   budget is used (7/8, 15/16, ... after each doubling) the spacing m doubles, p rebased
   so that it stays continuous: a run that breaks more than expected thins out instead
   of stopping its frames early. See doc/fix_beam_frames.rst.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_FRAMES_H
#define WOODBEAM_BEAM_FRAMES_H

#include <cmath>

namespace WoodBeam {

// the state of the rule (restart files keep it whole)
struct FrameBudget {
  double budget = 100.0;    // frames per family, first and final included
  double p0 = 0.0, q0 = 0.0, m = 1.0;
  double p_last = 0.0;      // progress at the last decision
  double used = 0.0;        // frames written in the run (first included)
};

// the first frame, at progress q
inline void frames_start(FrameBudget &s, double q)
{
  s.p0 = 0.0;
  s.q0 = q;
  s.m = 1.0;
  s.p_last = 0.0;
  s.used = 1.0;
}

// a decision at progress q: true if this step is a frame
inline bool frames_decide(FrameBudget &s, double q)
{
  const double p = s.p0 + (q - s.q0) / s.m;
  const bool frame = std::floor(p) != std::floor(s.p_last) && s.used < s.budget - 1.0;
  s.p_last = p;
  if (frame) s.used += 1.0;
  if (s.used >= s.budget * (1.0 - 0.25 / s.m)) {
    s.p0 = p;
    s.q0 = q;
    s.m *= 2.0;
  }
  return frame;
}

}    // namespace WoodBeam

#endif
