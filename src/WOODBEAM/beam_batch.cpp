/* ----------------------------------------------------------------------
   WOODBEAM: the beam force loop over a BeamBatch (see beam_batch.h)
------------------------------------------------------------------------- */

#include "beam_batch.h"
#include "isa_level.h"


// The build compiles this file with -fno-math-errno and -fno-trapping-math (values are
// the same): with errno semantics GCC does not vectorise sqrt (whose argument here is a
// sum of squares, so errno is never set); with trap semantics it does not if-convert the
// breaking check (a multiply it moves under a select "could trap"), so the checking loop
// vectorises only in the AVX-512 copy, which has masked instructions.
#if defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__) && \
    (!defined(__NO_MATH_ERRNO__) || !defined(__NO_TRAPPING_MATH__))
#warning "beam_batch.cpp: compile with -fno-math-errno -fno-trapping-math, or the beam loop is not vectorised"
#endif

namespace WoodBeam {

void BeamBatch::clear()
{
  for (auto *v : {&i, &j}) v->clear();
  for (auto *v : {&L, &ka, &kb, &kc, &ric, &ris, &rjc, &rjs}) v->clear();
}

void BeamBatch::reserve(int n)
{
  if (n <= (int) i.capacity()) return;
  const std::size_t cap = (std::size_t) n + n / 32;
  for (auto *v : {&i, &j}) v->reserve(cap);
  for (auto *v : {&L, &ka, &kb, &kc, &ric, &ris, &rjc, &rjs}) v->reserve(cap);
}

void BeamBatch::add(int ia, int ja, const BeamReference &ref, const BeamStiffness &k)
{
  i.push_back(ia);
  j.push_back(ja);
  L.push_back(ref.L);
  ka.push_back(k.ka);
  kb.push_back(k.kb);
  kc.push_back(k.kc);
  ric.push_back(ref.ric);
  ris.push_back(ref.ris);
  rjc.push_back(ref.rjc);
  rjs.push_back(ref.rjs);
}

void BeamBatchOut::resize(int n)
{
  for (auto *v : {&fx, &fy, &ti, &tj}) v->resize(n);
  flag.resize(n);
}

namespace {

struct Ptrs {
  const int *i, *j;
  const double *L, *ka, *kb, *kc, *ric, *ris, *rjc, *rjs, *x, *q;
  double *fx, *fy, *ti, *tj, *e, *flag;
};

inline __attribute__((always_inline)) BeamInput gather(const Ptrs &p, int n)
{
  const int i = p.i[n], j = p.j[n];
  double zi[3], zj[3];
  node_rotation(p.q + 4 * i, zi);
  node_rotation(p.q + 4 * j, zj);
  return BeamInput{p.x[3 * j] - p.x[3 * i], p.x[3 * j + 1] - p.x[3 * i + 1], zi[0], zi[1], zi[2],
                   zj[0], zj[1], zj[2], p.ric[n], p.ris[n], p.rjc[n], p.rjs[n], p.L[n],
                   p.ka[n], p.kb[n], p.kc[n]};
}

// The peel load N |e.t| of an evaluated beam, from N/l and the chord d (0 without PEEL).
template <bool PEEL>
inline __attribute__((always_inline)) double pull_of(const BeamInput &b, const BeamState &r,
                                                     const BreakParams &bp)
{
  return PEEL ? peel_measure(r.Nl, b.dx, b.dy, bp.tx, bp.ty) : 0.0;
}

template <bool ENERGY, bool CHECK, bool PEEL>
inline __attribute__((always_inline)) void batch_loop(const Ptrs &p, const BreakCheckRequest &c, int nb)
{
  // plain restrict locals: GCC does not vectorise through the struct
  const int *__restrict I = p.i, *__restrict J = p.j;
  const double *__restrict X = p.x, *__restrict Q = p.q;
  const double *__restrict L = p.L, *__restrict KA = p.ka,
               *__restrict KB = p.kb, *__restrict KC = p.kc;
  const double *__restrict RIC = p.ric, *__restrict RIS = p.ris, *__restrict RJC = p.rjc,
               *__restrict RJS = p.rjs;
  const double *__restrict IE = c.inv_eps;
  BreakParams bp = c.params;
  bp.peel = PEEL ? 1 : 0;
  double *__restrict FX = p.fx, *__restrict FY = p.fy, *__restrict TI = p.ti, *__restrict TJ = p.tj,
         *__restrict E = p.e, *__restrict FL = p.flag;
#pragma omp simd
  for (int n = 0; n < nb; n++) {
    const int i = I[n], j = J[n];
    const double qi0 = Q[4 * i], qi3 = Q[4 * i + 3], qj0 = Q[4 * j], qj3 = Q[4 * j + 3];
    const BeamInput b{X[3 * j] - X[3 * i], X[3 * j + 1] - X[3 * i + 1],
                      qi0 * qi0 - qi3 * qi3, 2.0 * qi0 * qi3, qi0 * qi0 + qi3 * qi3,
                      qj0 * qj0 - qj3 * qj3, 2.0 * qj0 * qj3, qj0 * qj0 + qj3 * qj3,
                      RIC[n], RIS[n], RJC[n], RJS[n], L[n], KA[n], KB[n], KC[n]};
    const BeamState r = beam_kernel<false>(b);
    FX[n] = r.fx;
    FY[n] = r.fy;
    TI[n] = r.ti;
    TJ[n] = r.tj;
    if (ENERGY) E[n] = r.energy;
    // + 2 x the breaking decision (bp.peel = PEEL)
    FL[n] = CHECK ? r.slow + 2.0 * break_mechanism<double>(r.strain, r.phi_i, r.phi_j,
                                                           pull_of<PEEL>(b, r, bp), IE[n], bp)
                  : r.slow;
  }
}

// The record of a beam that meets a criterion: the mechanism mech decided for it and
// the values it was decided from.
inline __attribute__((always_inline)) BreakCandidate record(const Ptrs &p, const BreakCheckRequest &c, int n,
                                                            int mech, const BeamState &s, double pull)
{
  const double measure =
      break_measure((BreakMechanism) mech, s.strain, s.phi_i, s.phi_j, pull, c.inv_eps[n], c.params);
  return BreakCandidate{n, p.i[n], p.j[n], mech, s.strain, s.phi_i, s.phi_j, s.N, pull, measure, s.energy};
}

inline __attribute__((always_inline)) void loop_modes(const Ptrs &p, const BreakCheckRequest &c, int nb,
                                                      int mode)
{
  switch (mode) {
    case 0: batch_loop<false, false, false>(p, c, nb); break;
    case 1: batch_loop<true, false, false>(p, c, nb); break;
    case 2: batch_loop<false, true, false>(p, c, nb); break;
    case 3: batch_loop<true, true, false>(p, c, nb); break;
    case 6: batch_loop<false, true, true>(p, c, nb); break;
    default: batch_loop<true, true, true>(p, c, nb); break;
  }
}

// A series-path beam the loop found breaking (mech): evaluated again by the same code,
// compiled for the same instruction set as the loop, for its record.
inline __attribute__((always_inline)) BreakCandidate series_record_of(const Ptrs &p, const BreakCheckRequest &c,
                                                                      int n, int mech)
{
  const BeamInput b = gather(p, n);
  const BeamState s = beam_kernel<false>(b);
  return record(p, c, n, mech, s, c.params.peel ? pull_of<true>(b, s, c.params) : 0.0);
}

// The largest break_criticality() of the beams (0 for none): a second pass over them, on
// the steps fix beam/break asks for it (BreakCheckRequest::want_max), by the same code at
// the same instruction-set level as the loop, the exact path for the beams the loop
// flagged for it.
inline __attribute__((always_inline)) double max_criticality_of(const Ptrs &p, const BreakCheckRequest &c, int nb)
{
  double m = 0.0;
  for (int n = 0; n < nb; n++) {
    const BeamInput b = gather(p, n);
    const BeamState r = ((int) p.flag[n] & 1) ? beam_kernel<true>(b) : beam_kernel<false>(b);
    const double pull = c.params.peel ? pull_of<true>(b, r, c.params) : 0.0;
    const double k = break_criticality(break_measures(r.strain, r.phi_i, r.phi_j, pull, c.inv_eps[n], c.params),
                                       c.params);
    m = k > m ? k : m;
  }
  return m;
}

// One copy of the loop and of its record per instruction-set level (isa_level.h),
// the one in use chosen once for every SIMD loop of the package.
struct IsaLevel {
  void (*loop)(const Ptrs &, const BreakCheckRequest &, int, int);
  BreakCandidate (*series_record)(const Ptrs &, const BreakCheckRequest &, int, int);
  double (*max_criticality)(const Ptrs &, const BreakCheckRequest &, int);
};

#define WOODBEAM_LEVEL(NAME, ATTR)                                                               \
  ATTR void loop_##NAME(const Ptrs &p, const BreakCheckRequest &c, int nb, int mode)             \
  {                                                                                              \
    loop_modes(p, c, nb, mode);                                                                  \
  }                                                                                              \
  ATTR BreakCandidate series_record_##NAME(const Ptrs &p, const BreakCheckRequest &c, int n, int mech) \
  {                                                                                              \
    return series_record_of(p, c, n, mech);                                                      \
  }                                                                                              \
  ATTR double max_criticality_##NAME(const Ptrs &p, const BreakCheckRequest &c, int nb)         \
  {                                                                                              \
    return max_criticality_of(p, c, nb);                                                         \
  }
#define WOODBEAM_LEVEL_ENTRY(NAME, ATTR) {loop_##NAME, series_record_##NAME, max_criticality_##NAME},
WOODBEAM_FOR_EACH_ISA(WOODBEAM_LEVEL)
const IsaLevel LEVELS[] = {WOODBEAM_FOR_EACH_ISA(WOODBEAM_LEVEL_ENTRY)};
#undef WOODBEAM_LEVEL
#undef WOODBEAM_LEVEL_ENTRY

const IsaLevel &level_in_use()
{
  return LEVELS[WoodBeam::isa_level()];
}

// The same beam with atan2 (loads into the outputs); returns its flag (0, 2, 4) and, for
// a beam that meets a criterion, its record (from this one evaluation).
double exact_one(const Ptrs &p, const BreakCheckRequest &c, int n, int mode, BreakCandidate &rec)
{
  const BeamInput b = gather(p, n);
  const BeamState r = beam_kernel<true>(b);
  p.fx[n] = r.fx;
  p.fy[n] = r.fy;
  p.ti[n] = r.ti;
  p.tj[n] = r.tj;
  if (mode & 1) p.e[n] = r.energy;
  if (!(mode & 2)) return 0.0;
  const bool peel = (mode & 4) != 0;
  const double pull = peel ? pull_of<true>(b, r, c.params) : 0.0;
  const double mech = break_mechanism<double>(r.strain, r.phi_i, r.phi_j, pull, c.inv_eps[n], c.params);
  if (mech != 0.0) rec = record(p, c, n, (int) mech, r, pull);
  return 2.0 * mech;
}

}    // namespace

int beam_batch_select_isa(const char *name)
{
  return isa_select(name);
}

const char *beam_batch_isa()
{
  return isa_name();
}

const char *beam_batch_isa_names()
{
  return isa_names();
}

void beam_batch_forces(const BeamBatch &b, int first, int last, const double *x, const double *q,
                       bool energy, const BreakCheckRequest *check, BeamBatchOut &out)
{
  const int nb = last - first;
  out.resize(nb);
  if (energy) out.energy.resize(nb);
  out.slow.clear();
  out.hits.clear();
  out.crit_max = 0.0;
  if (nb <= 0) return;
  // pointers shifted so that index first of the batch is index 0 of the outputs
  const Ptrs p{b.i.data() + first,   b.j.data() + first,   b.L.data() + first,
               b.ka.data() + first,  b.kb.data() + first,
               b.kc.data() + first,  b.ric.data() + first, b.ris.data() + first,
               b.rjc.data() + first, b.rjs.data() + first, x,
               q,                    out.fx.data(),        out.fy.data(),
               out.ti.data(),        out.tj.data(),        energy ? out.energy.data() : nullptr,
               out.flag.data()};
  BreakCheckRequest c = check ? *check : BreakCheckRequest{};
  if (check) c.inv_eps += first;
  if (!check) c.params.peel = 0;
  const int mode = (energy ? 1 : 0) | (check ? 2 : 0) | (c.params.peel ? 4 : 0);
  level_in_use().loop(p, c, nb, mode);
  // flags are 0 for almost every beam: a vectorised sum first (a reduction inside the
  // beam loop keeps GCC from vectorising some of its variants)
  double *flag = out.flag.data();
  double any = 0.0;
#pragma omp simd reduction(+ : any)
  for (int n = 0; n < nb; n++) any += flag[n];
  const bool want_max = check && check->want_max;
  if (any == 0.0) {
    if (want_max) out.crit_max = level_in_use().max_criticality(p, c, nb);
    return;
  }
  BreakCandidate h;
  for (int n = 0; n < nb; n++) {
    if (flag[n] == 0.0) continue;
    const bool exact = ((int) flag[n] & 1) != 0;
    if (exact) {    // large end rotation: the same beam again with atan2
      out.slow.push_back(first + n);
      flag[n] = 1.0 + exact_one(p, c, n, mode, h);
    }
    const int mech = (int) flag[n] >> 1;
    if (mech == BREAK_NONE) continue;
    if (!exact) h = level_in_use().series_record(p, c, n, mech);
    h.bond += first;
    out.hits.push_back(h);
  }
  if (want_max) out.crit_max = level_in_use().max_criticality(p, c, nb);
}

}    // namespace WoodBeam
