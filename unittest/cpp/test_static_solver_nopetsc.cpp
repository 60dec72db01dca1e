// beam_static_solver.cpp compiled without PETSc (WOODBEAM_HAVE_PETSC undefined), as a
// WOODBEAM built on a machine without petsc-dev: have_petsc() is false and a solver cannot
// be made (SolverError naming the cause), which fix beam/load turns into its one
// "WOODBEAM: ... install Debian's petsc-dev" ERROR before any solve.

#include "beam_static_solver.h"

#include <gtest/gtest.h>

#include <string>

using namespace WoodBeam;

TEST(StaticSolverWithoutPetsc, SaysSoAndSolvesNothing)
{
  EXPECT_FALSE(have_petsc());
  try {
    StaticSolver s(MPI_COMM_WORLD, "cholesky", "load_", "");
    FAIL() << "a solver was made without PETSc";
  } catch (const SolverError &e) {
    EXPECT_NE(std::string(e.what()).find("without PETSc"), std::string::npos) << e.what();
  }
}
