/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the tangent stiffness of the corotational beam (pure, no LAMMPS).

   The exact Hessian of the element energy of beam_timoshenko.h,
     U = 1/2 ka u^2 + 1/2 kb (phi_i^2 + phi_j^2) + kc phi_i phi_j,   u = l - L,
     phi_i = theta_i - psi + const,  phi_j = theta_j - psi + const,  psi = arg(d),
   in the degrees of freedom q = (x_i, y_i, theta_i, x_j, y_j, theta_j), d = x_j - x_i,
   e = d / l, n = z x e = (-e_y, e_x). The gradients
     du/dq      = (-e, 0,  e, 0)
     dphi_i/dq  = ( n/l, 1, -n/l, 0),   dphi_j/dq = ( n/l, 0, -n/l, 1)
   and the curvatures in d (pulled back to q by B = [-I 0 I 0])
     d2l/dd2 = n n^T / l,   d2phi/dd2 = -d2psi/dd2 = (e n^T + n e^T) / l^2
   give
     K = ka gu gu^T + kb (gi gi^T + gj gj^T) + kc (gi gj^T + gj gi^T)
         + B^T [ N n n^T / l + (M_i + M_j) (e n^T + n e^T) / l^2 ] B,
   N = ka u, M = dU/dphi: the material part and the geometric (initial-stress) part.
   K is the derivative of minus the element's forces (fx, fy, ti, -fx, -fy, tj) of
   beam_kernel(): unittest/cpp/test_beam_tangent.cpp checks it against central
   differences of the kernel. Used by fix beam/load's static solves.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_TANGENT_H
#define WOODBEAM_BEAM_TANGENT_H

#include "beam_kernel.h"

namespace WoodBeam {

// K[6][6] (row-major, symmetric) of the beam with inputs b in its state s = beam_kernel(b)
// (unit node rotations).
inline void beam_tangent(const BeamInput &b, const BeamState &s, double K[36])
{
  const double l = s.l, il = s.linv;
  const double ex = b.dx * il, ey = b.dy * il, nx = -ey, ny = ex;
  const double gu[6] = {-ex, -ey, 0.0, ex, ey, 0.0};
  const double gi[6] = {nx * il, ny * il, 1.0, -nx * il, -ny * il, 0.0};
  const double gj[6] = {nx * il, ny * il, 0.0, -nx * il, -ny * il, 1.0};
  for (int r = 0; r < 6; r++)
    for (int c = 0; c < 6; c++)
      K[6 * r + c] = b.ka * gu[r] * gu[c] + b.kb * (gi[r] * gi[c] + gj[r] * gj[c]) +
          b.kc * (gi[r] * gj[c] + gj[r] * gi[c]);
  // geometric part: H (2x2, in d), added as +H to the ii and jj blocks, -H to ij and ji
  const double a = s.N / l, m = (s.Mi + s.Mj) / (l * l);
  const double H[2][2] = {{a * nx * nx + 2.0 * m * ex * nx, a * nx * ny + m * (ex * ny + nx * ey)},
                          {a * ny * nx + m * (ey * nx + ny * ex), a * ny * ny + 2.0 * m * ey * ny}};
  for (int r = 0; r < 2; r++)
    for (int c = 0; c < 2; c++) {
      K[6 * r + c] += H[r][c];
      K[6 * (r + 3) + c + 3] += H[r][c];
      K[6 * r + c + 3] -= H[r][c];
      K[6 * (r + 3) + c] -= H[r][c];
    }
}

// The element's forces and torques (minus dU/dq) in the order of q.
inline void beam_forces(const BeamState &s, double F[6])
{
  F[0] = s.fx;
  F[1] = s.fy;
  F[2] = s.ti;
  F[3] = -s.fx;
  F[4] = -s.fy;
  F[5] = s.tj;
}

}    // namespace WoodBeam

#endif
