/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the distributed linear solves of fix beam/load (PETSc behind this header).

   One symmetric positive definite system K x = b over an MPI communicator. Rows and
   columns are named by the caller's global numbering (fix beam/load: 3 (atom ID - 1) + k,
   any rank may name any row); each rank lists the rows it owns, which PETSc then holds in
   contiguous blocks (an AO mapping translates). The sparsity is given once as COO pairs
   (row, column; repeated pairs are summed) and kept: the values are set again in the same order for every Newton
   iteration (MatSetValuesCOO), so PETSc's symbolic work (the matrix layout, a direct
   solver's analysis) is done once per pattern. No LAMMPS here: fix beam/load builds the
   pairs and values from the beams and ties of its atoms.

   Solvers (keyword solver of fix beam/load; PETSc options given to the fix override
   their defaults, with the options prefix "<fix-ID>_"):
     cholesky  direct: KSPPREONLY + PCCHOLESKY by MUMPS (null pivot detection on: a
               singular stiffness is reported, not solved); the matrix of a later solve
               (Newton's next tangent) is solved by CG with that factor as preconditioner
               while CG converges within set_reuse() iterations (by default as many as
               a factorisation costs applications of the factor, by a rule of the size),
               else factorised again
     gamg      KSPCG + PCGAMG, the three rigid modes of the plane (x, y, rotation) as
               near-null space, rtol 1e-10
     hypre     KSPCG + BoomerAMG, rtol 1e-10
   Every solve is checked: the normwise backward error of the result against b.
   A build without PETSc (WOODBEAM_HAVE_PETSC undefined) has only have_petsc() == false.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_STATIC_SOLVER_H
#define WOODBEAM_BEAM_STATIC_SOLVER_H

#include <mpi.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace WoodBeam {

bool have_petsc();

// what went wrong in a solve or in PETSc (the message names the cause)
struct SolverError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SolveStats {
  int iterations = 0;            // KSP iterations (1 for a direct solve)
  double backward_error = 0.0;   // |b - K x| / (|K| |x| + |b|), max norms
  int null_pivots = 0;           // a direct solve's null pivots (MUMPS INFOG(28))
  bool factorised = false;       // cholesky: this solve factorised the matrix
  bool reused = false;           // cholesky: solved by CG with an earlier factor
};

class StaticSolver {
 public:
  // comm: LAMMPS' world; solver: cholesky, gamg or hypre; prefix: PETSc options prefix;
  // options: PETSc options for this solver ("-ksp_type cg -pc_type jacobi"), prefixed
  StaticSolver(MPI_Comm comm, const std::string &solver, const std::string &prefix,
               const std::string &options);
  ~StaticSolver();
  StaticSolver(const StaticSolver &) = delete;
  StaticSolver &operator=(const StaticSolver &) = delete;

  // the pattern: owned = the rows owned here (the solution comes back in this order, 3
  // consecutive rows per node); COO pairs (any rank may give pairs of any row; rows and
  // columns are renumbered in place); xy: (x, y) of the owned nodes, for gamg's rigid modes
  void set_pattern(const std::vector<int64_t> &owned, std::vector<int64_t> &rows,
                   std::vector<int64_t> &cols, const std::vector<double> &xy);
  // the values, in the order of the pairs
  void set_values(const std::vector<double> &vals);
  // b and x: the owned rows' right-hand side and solution, in the order of owned.
  // Throws SolverError if the solver fails or the result does not solve the system
  // (backward error above max_backward_error).
  SolveStats solve(const double *b, double *x, double max_backward_error);
  // cholesky: solve new values by CG preconditioned with the last factor, refactorising
  // when CG needs more than this many iterations (0: factorise every new matrix; -1, the
  // default: a factorisation's cost in applications of the factor, 0.0366 n^0.425)
  void set_reuse(int iterations);
  // options given with the prefix that no solve has used (typos, unknown solvers)
  std::vector<std::string> unused_options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl;
};

}    // namespace WoodBeam

#endif
