/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: a grip's tie beams (pure, no LAMMPS).

   A tie is the beam element of beam_kernel.h between a lattice node (end i) and a
   loading point (end j); fix beam/grip evaluates it on the node's owner from the
   loading point's state (GripPoint, a few doubles broadcast every step) and sums the
   reactions on the loading point (GripSum). The same element, the same reference
   (beam_reference()) as a tie bond of bond_style timoshenko listed node first.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_GRIP_H
#define WOODBEAM_BEAM_GRIP_H

#include "beam_timoshenko.h"

#include <cstdint>

namespace WoodBeam {

// the loading point as every rank sees it: position and quaternion (q0, q1, q2, q3);
// found = 1 on the rank that owns it (the broadcast sums it: exactly one owner)
struct GripPoint {
  double x, y, q[4], found;
};
constexpr int GRIP_POINT_DOUBLES = 7;

// the reaction of a grip's ties on its loading point and their energy
struct GripSum {
  double fx, fy, tz, energy;
};
constexpr int GRIP_SUM_DOUBLES = 4;

// a grip's ties as fix beam/grip holds them (for fix beam/load's static solves): the
// loading point's atom ID, the ties' section, and per local atom its BeamReference as
// NREF doubles (ref[i], L = 0: not tied); tied lists the local atoms with a tie
struct GripTies {
  int64_t lp_tag;
  BeamSection section;
  double *const *ref;
  const int *tied;
  int ntied;
  int hold;    // 1: the grip zeroes its loading point's force itself (keyword hold yes)
};

// reference of the tie node -> loading point from the stress-free geometry;
// (dx, dy) = x_lp - x_node, quaternions of any norm (as bond_style timoshenko stores it)
inline BeamReference grip_reference(double dx, double dy, const double *q_node, const double *q_lp)
{
  double ci, si, cj, sj;
  quat_to_cs(q_node, ci, si);
  quat_to_cs(q_lp, cj, sj);
  return beam_reference(dx, dy, ci, si, cj, sj);
}

// loads of one tie: force (fx, fy) and torque ti on the node, -(fx, fy) and tj on the
// loading point; read as the force loop reads a beam (beam_state_quat)
inline BeamState grip_tie(const BeamSection &sec, const BeamReference &ref, double dx, double dy,
                          const double *q_node, const double *q_lp)
{
  return beam_state_quat(beam_stiffness(sec, ref.L), ref, dx, dy, q_node, q_lp);
}

inline void grip_add(GripSum &s, const BeamState &b)
{
  s.fx -= b.fx;
  s.fy -= b.fy;
  s.tz += b.tj;
  s.energy += b.energy;
}

// the ties' reaction on the loading point's force f[3] and torque tz; hold: its force
// is then set to zero, as fix setforce 0.0 0.0 0.0 sets it (the point moves with its
// velocity), the torque is kept (the point is a hinge)
inline void grip_apply(const GripSum &s, bool hold, double *f, double &tz)
{
  f[0] = hold ? 0.0 : f[0] + s.fx;
  f[1] = hold ? 0.0 : f[1] + s.fy;
  if (hold) f[2] = 0.0;
  tz += s.tz;
}

}    // namespace WoodBeam

#endif
