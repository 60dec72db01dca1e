/* ----------------------------------------------------------------------
   WOODBEAM: fix beam/load's distributed solves by PETSc (beam_static_solver.h).
   PETSc is initialised on the communicator of the first solver, if no one has
   initialised it yet, and finalised with the last solver only if it was initialised
   here (a host program's PETSc is left alone).
------------------------------------------------------------------------- */

#include "beam_static_solver.h"

#include <string>

#ifndef WOODBEAM_HAVE_PETSC

namespace WoodBeam {
bool have_petsc() { return false; }
struct StaticSolver::Impl {};
StaticSolver::StaticSolver(MPI_Comm, const std::string &, const std::string &, const std::string &)
{
  throw SolverError("this WOODBEAM was built without PETSc");
}
StaticSolver::~StaticSolver() = default;
void StaticSolver::set_pattern(const std::vector<int64_t> &, std::vector<int64_t> &,
                               std::vector<int64_t> &, const std::vector<double> &) {}
void StaticSolver::set_values(const std::vector<double> &) {}
SolveStats StaticSolver::solve(const double *, double *, double)
{
  return SolveStats{};
}
std::vector<std::string> StaticSolver::unused_options() const { return {}; }
void StaticSolver::set_reuse(int) {}
}    // namespace WoodBeam

#else

#include <petscao.h>
#include <petscksp.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace WoodBeam {

bool have_petsc() { return true; }

namespace {

int solvers_alive = 0;
bool initialised_here = false;

void check(PetscErrorCode ierr, const char *what)
{
  if (!ierr) return;
  const char *text = nullptr;
  PetscErrorMessage(ierr, &text, nullptr);
  throw SolverError(std::string("PETSc ") + what + ": " + (text ? text : "error"));
}

void acquire(MPI_Comm comm)
{
  PetscBool done = PETSC_FALSE;
  PetscInitialized(&done);
  if (!done && solvers_alive == 0) {
    PETSC_COMM_WORLD = comm;
    // LAMMPS handles signals and errors: PETSc returns error codes (check()) instead
    PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
    check(PetscInitializeNoArguments(), "initialisation");
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
    initialised_here = true;
  }
  solvers_alive++;
}

void release()
{
  if (--solvers_alive == 0 && initialised_here) {
    PetscPopErrorHandler();
    PetscFinalize();
    initialised_here = false;
  }
}

}    // namespace

struct StaticSolver::Impl {
  MPI_Comm comm;
  std::string solver, prefix;
  Mat K = nullptr;
  Vec b = nullptr, x = nullptr, r = nullptr;
  KSP ksp = nullptr;
  AO ao = nullptr;
  PetscInt nown = 0, first = 0;
  bool changed = true;
  // cholesky: a factor exists / is of the current values; reuse it as CG's preconditioner
  // for new values for up to reuse_its iterations (0: always refactorise)
  bool factored = false, factor_current = false;
  int reuse_its = -1;    // -1: by the size (reuse_cap)
  bool cg_failed = false;    // the last CG on an old factor did not converge: factorise the next one

  // CG iterations on the old factor worth trying: as many as one factorisation costs, so
  // that a CG stopped at the cap (and the matrix factorised) costs at most twice the time.
  // The ratio of a factorisation to one application of the factor, measured on this
  // package's 2D lattices (MUMPS, nested dissection; 1.3e5 unknowns: 0.16 s / 29 ms, 5.5;
  // 3.0e6: 14.2 s / 0.68 s, 21), grows as 0.0366 n^0.425: a rule of the size (not of wall
  // times), so that a run is reproducible
  int reuse_cap() const
  {
    if (reuse_its >= 0) return reuse_its;
    PetscInt n = 0;
    MatGetSize(K, &n, nullptr);
    return (int) std::min(200.0, std::floor(0.0366 * std::pow((double) n, 0.425)));
  }  std::vector<double> xy;

  void destroy()
  {
    if (ksp) KSPDestroy(&ksp);
    if (K) MatDestroy(&K);
    if (b) VecDestroy(&b);
    if (x) VecDestroy(&x);
    if (r) VecDestroy(&r);
    if (ao) AODestroy(&ao);
  }

  // the caller's numbering to PETSc's, in place
  void renumber(std::vector<int64_t> &v)
  {
    std::vector<PetscInt> p(v.begin(), v.end());
    check(AOApplicationToPetsc(ao, (PetscInt) p.size(), p.data()), "AOApplicationToPetsc");
    for (size_t k = 0; k < v.size(); k++) v[k] = p[k];
  }

  void near_null_space()
  {
    // translations in x and y, the rotation about the origin (-y, x, 1), per node
    Vec modes[3];
    for (auto &m : modes) check(VecDuplicate(x, &m), "near-null space");
    PetscScalar *a[3];
    for (int k = 0; k < 3; k++) check(VecGetArray(modes[k], &a[k]), "near-null space");
    for (PetscInt n = 0; 3 * n < nown; n++) {
      const double px = xy[2 * n], py = xy[2 * n + 1];
      const double v[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {-py, px, 1.0}};
      for (int k = 0; k < 3; k++)
        for (int d = 0; d < 3; d++) a[k][3 * n + d] = v[k][d];
    }
    for (int k = 0; k < 3; k++) check(VecRestoreArray(modes[k], &a[k]), "near-null space");
    check(VecNormalize(modes[0], nullptr), "near-null space");
    check(VecNormalize(modes[1], nullptr), "near-null space");
    // orthogonalise the rotation against the translations
    PetscScalar d[2];
    check(VecMDot(modes[2], 2, modes, d), "near-null space");
    for (int k = 0; k < 2; k++) check(VecAXPY(modes[2], -d[k], modes[k]), "near-null space");
    check(VecNormalize(modes[2], nullptr), "near-null space");
    MatNullSpace ns;
    check(MatNullSpaceCreate(comm, PETSC_FALSE, 3, modes, &ns), "near-null space");
    check(MatSetNearNullSpace(K, ns), "near-null space");
    MatNullSpaceDestroy(&ns);
    for (auto &m : modes) VecDestroy(&m);
  }

  void setup_ksp()
  {
    check(KSPCreate(comm, &ksp), "KSPCreate");
    check(KSPSetOptionsPrefix(ksp, prefix.c_str()), "options prefix");
    PC pc;
    check(KSPGetPC(ksp, &pc), "KSPGetPC");
    if (solver == "cholesky") {
      check(KSPSetType(ksp, KSPPREONLY), "KSPSetType");
      check(PCSetType(pc, PCCHOLESKY), "PCSetType");
      check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "MUMPS");
    } else {
      check(KSPSetType(ksp, KSPCG), "KSPSetType");
      check(KSPSetTolerances(ksp, 1e-10, 0.0, PETSC_DEFAULT, 5000), "KSPSetTolerances");
      if (solver == "gamg") {
        check(PCSetType(pc, PCGAMG), "PCSetType gamg");
      } else {
        check(PCSetType(pc, PCHYPRE), "PCSetType hypre");
      }
    }
    check(KSPSetFromOptions(ksp), "KSPSetFromOptions");
  }
};

StaticSolver::StaticSolver(MPI_Comm comm, const std::string &solver, const std::string &prefix,
                           const std::string &options) :
    impl(new Impl)
{
  if (solver != "cholesky" && solver != "gamg" && solver != "hypre")
    throw SolverError("unknown solver '" + solver + "' (cholesky, gamg or hypre)");
  acquire(comm);
  impl->comm = comm;
  impl->solver = solver;
  impl->prefix = prefix;
  if (!options.empty()) {
    try {
      check(PetscOptionsPrefixPush(nullptr, prefix.c_str()), "options prefix");
      const PetscErrorCode ierr = PetscOptionsInsertString(nullptr, options.c_str());
      PetscOptionsPrefixPop(nullptr);
      check(ierr, "options");
    } catch (...) {
      release();
      throw;
    }
  }
}

StaticSolver::~StaticSolver()
{
  impl->destroy();
  release();
}

void StaticSolver::set_pattern(const std::vector<int64_t> &owned, std::vector<int64_t> &rows,
                               std::vector<int64_t> &cols, const std::vector<double> &xy)
{
  Impl &m = *impl;
  m.destroy();
  m.nown = (PetscInt) owned.size();
  PetscInt before = 0;
  MPI_Exscan(&m.nown, &before, 1, MPIU_INT, MPI_SUM, m.comm);
  int me;
  MPI_Comm_rank(m.comm, &me);
  m.first = me ? before : 0;
  m.xy = xy;
  std::vector<PetscInt> app(owned.begin(), owned.end()), pet(owned.size());
  for (PetscInt k = 0; k < m.nown; k++) pet[k] = m.first + k;
  check(AOCreateMapping(m.comm, m.nown, app.data(), pet.data(), &m.ao), "AOCreateMapping");
  m.renumber(rows);
  m.renumber(cols);
  check(MatCreate(m.comm, &m.K), "MatCreate");
  check(MatSetSizes(m.K, m.nown, m.nown, PETSC_DETERMINE, PETSC_DETERMINE), "MatSetSizes");
  check(MatSetType(m.K, MATAIJ), "MatSetType");
  check(MatSetOptionsPrefix(m.K, m.prefix.c_str()), "options prefix");
  check(MatSetBlockSize(m.K, 3), "MatSetBlockSize");
  std::vector<PetscInt> ci(rows.begin(), rows.end()), cj(cols.begin(), cols.end());
  check(MatSetPreallocationCOO(m.K, (PetscCount) ci.size(), ci.data(), cj.data()),
        "MatSetPreallocationCOO");
  check(MatSetOption(m.K, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
  check(MatSetOption(m.K, MAT_SPD, PETSC_TRUE), "MatSetOption");
  check(MatCreateVecs(m.K, &m.x, &m.b), "MatCreateVecs");
  check(VecDuplicate(m.b, &m.r), "VecDuplicate");
  if (m.solver == "gamg") m.near_null_space();
  m.setup_ksp();
  m.changed = true;
  m.factored = m.factor_current = false;
}

void StaticSolver::set_values(const std::vector<double> &vals)
{
  check(MatSetValuesCOO(impl->K, vals.data(), INSERT_VALUES), "MatSetValuesCOO");
  impl->changed = true;
}

SolveStats StaticSolver::solve(const double *bin, double *xout, double max_backward_error)
{
  Impl &m = *impl;
  SolveStats st;
  PetscScalar *ba;
  check(VecGetArray(m.b, &ba), "VecGetArray");
  for (PetscInt k = 0; k < m.nown; k++) ba[k] = bin[k];
  check(VecRestoreArray(m.b, &ba), "VecRestoreArray");
  if (m.changed) {
    check(KSPSetOperators(m.ksp, m.K, m.K), "KSPSetOperators");
    m.changed = false;
    m.factor_current = false;
  }
  PC pc;
  check(KSPGetPC(m.ksp, &pc), "KSPGetPC");
  bool solved = false;
  const int cap = m.reuse_cap();
  const bool try_cg = !m.cg_failed;
  m.cg_failed = false;
  if (m.solver == "cholesky" && m.factored && !m.factor_current && cap >= 2 && try_cg) {
    // the last factor as the preconditioner of CG on the new values (a Newton step's
    // tangent, the lattice without a few walls: a small change), to a relative residual of
    // 1e-10 (Newton's outer loop sets the equilibrium's residual); refactorised if CG needs
    // more than reuse_its iterations
    check(KSPSetType(m.ksp, KSPCG), "KSPSetType");
    check(KSPSetReusePreconditioner(m.ksp, PETSC_TRUE), "KSPSetReusePreconditioner");
    check(KSPSetTolerances(m.ksp, 1e-10, 0.0, PETSC_DEFAULT, cap), "KSPSetTolerances");
    check(KSPSolve(m.ksp, m.b, m.x), "KSPSolve");
    KSPConvergedReason reason;
    check(KSPGetConvergedReason(m.ksp, &reason), "KSPGetConvergedReason");
    solved = reason > 0;
    m.cg_failed = !solved;
    st.reused = solved;
  }
  if (m.solver == "cholesky" && !solved) {
    check(KSPSetType(m.ksp, KSPPREONLY), "KSPSetType");
    check(KSPSetReusePreconditioner(m.ksp, PETSC_FALSE), "KSPSetReusePreconditioner");
    // a singular stiffness must be reported, not solved: MUMPS' null pivot detection
    // (ICNTL(24) = 1; PETSc options of the fix may set it otherwise)
    Mat F;
    MatSolverType type;
    check(PCFactorSetUpMatSolverType(pc), "PCFactorSetUpMatSolverType");
    check(PCFactorGetMatSolverType(pc, &type), "PCFactorGetMatSolverType");
    check(PCFactorGetMatrix(pc, &F), "PCFactorGetMatrix");
    // the factor reads its options (-mat_mumps_...) with this solver's prefix too
    check(MatSetOptionsPrefix(F, m.prefix.c_str()), "MatSetOptionsPrefix");
    // and room for the delayed pivots that detection brings: ICNTL(14), the workspace over
    // MUMPS' estimate, 80 % instead of 20 % (20 % ran out on 4 ranks of a 6 820-node lattice)
    const bool mumps = std::string(type) == MATSOLVERMUMPS;
    const std::pair<int, int> icntl[2] = {{24, 1}, {14, 80}};
    for (const auto &ic : icntl) {
      PetscBool set = PETSC_FALSE;
      const std::string name = "-mat_mumps_icntl_" + std::to_string(ic.first);
      check(PetscOptionsHasName(nullptr, m.prefix.c_str(), name.c_str(), &set), "options");
      if (mumps && !set) check(MatMumpsSetIcntl(F, ic.first, ic.second), "MUMPS ICNTL");
    }
    check(PCSetUp(pc), "factorisation");
    if (!m.factor_current) st.factorised = true;
    m.factored = m.factor_current = true;
    if (std::string(type) == MATSOLVERMUMPS) {
      PetscInt npiv = 0;
      check(MatMumpsGetInfog(F, 28, &npiv), "MUMPS INFOG(28)");
      st.null_pivots = (int) npiv;
    }
    PCFailedReason why;
    check(PCGetFailedReason(pc, &why), "PCGetFailedReason");
    if (why == PC_FACTOR_OUTMEMORY)
      throw SolverError("the factorisation ran out of its workspace (PCFailedReason "
                        "FACTOR_OUTMEMORY): raise MUMPS' ICNTL(14) with keyword petsc "
                        "\"-mat_mumps_icntl_14 200\", or choose solver gamg");
    if (st.null_pivots > 0 || why == PC_FACTOR_NUMERIC_ZEROPIVOT || why == PC_FACTOR_STRUCT_ZEROPIVOT)
      throw SolverError("the stiffness matrix is singular (" +
                        (st.null_pivots > 0 ? std::to_string(st.null_pivots) + " null pivots"
                                            : std::string(PCFailedReasons[why])) +
                        "): a part of the specimen is not tied to the held and pulled groups");
    if (why != PC_NOERROR) {
      std::string info;
      if (mumps) {
        PetscInt g1 = 0, g2 = 0;
        MatMumpsGetInfog(F, 1, &g1);
        MatMumpsGetInfog(F, 2, &g2);
        info = ", MUMPS INFOG(1) = " + std::to_string((long long) g1) + ", INFOG(2) = " +
            std::to_string((long long) g2) + " (MUMPS' user guide, section 8)";
      }
      throw SolverError("the factorisation failed (PCFailedReason " + std::string(PCFailedReasons[why]) +
                        info + "): check the PETSc options of keyword petsc, or choose another solver");
    }
  }
  if (!solved) check(KSPSolve(m.ksp, m.b, m.x), "KSPSolve");
  KSPConvergedReason reason;
  check(KSPGetConvergedReason(m.ksp, &reason), "KSPGetConvergedReason");
  PetscInt its = 0;
  KSPGetIterationNumber(m.ksp, &its);
  st.iterations = (int) its;
  if (reason < 0)
    throw SolverError(std::string("the linear solve did not converge (") +
                      KSPConvergedReasons[reason] + " after " + std::to_string(its) +
                      " iterations): choose another solver or PETSc options");
  // the result's normwise backward error (max norms)
  check(MatMult(m.K, m.x, m.r), "MatMult");
  check(VecAYPX(m.r, -1.0, m.b), "VecAYPX");
  PetscReal rn, xn, bn, kn;
  VecNorm(m.r, NORM_INFINITY, &rn);
  VecNorm(m.x, NORM_INFINITY, &xn);
  VecNorm(m.b, NORM_INFINITY, &bn);
  MatNorm(m.K, NORM_INFINITY, &kn);
  const double scale = kn * xn + bn;
  st.backward_error = scale > 0.0 ? rn / scale : 0.0;
  if (!(st.backward_error <= max_backward_error))
    throw SolverError("the linear solve left a backward error " + std::to_string(st.backward_error) +
                      " > " + std::to_string(max_backward_error) +
                      " (a singular or indefinite stiffness, or too loose solver tolerances)");
  const PetscScalar *a;
  check(VecGetArrayRead(m.x, &a), "VecGetArrayRead");
  for (PetscInt k = 0; k < m.nown; k++) xout[k] = a[k];
  VecRestoreArrayRead(m.x, &a);
  return st;
}

void StaticSolver::set_reuse(int iterations)
{
  impl->reuse_its = iterations;
}

std::vector<std::string> StaticSolver::unused_options() const
{
  std::vector<std::string> out;
  PetscInt n = 0;
  char **names = nullptr, **values = nullptr;
  if (PetscOptionsLeftGet(nullptr, &n, &names, &values)) return out;
  for (PetscInt k = 0; k < n; k++) {
    const std::string name = names[k];
    if (name.compare(0, impl->prefix.size(), impl->prefix) == 0) out.push_back("-" + name);
  }
  PetscOptionsLeftRestore(nullptr, &n, &names, &values);
  return out;
}

}    // namespace WoodBeam

#endif
