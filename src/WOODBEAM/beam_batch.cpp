/* ----------------------------------------------------------------------
   WOODBEAM: the beam force loop over a BeamBatch (see beam_batch.h)
------------------------------------------------------------------------- */

#include "beam_batch.h"

#include "beam_break.h"

// The build compiles this file with -fno-math-errno: with errno semantics GCC does not
// vectorise sqrt (whose argument here is a sum of squares, so errno is never set).
#if defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__) && !defined(__NO_MATH_ERRNO__)
#warning "beam_batch.cpp: compile with -fno-math-errno, or the beam loop is not vectorised"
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

// Gathered inputs and results of one beam (small structs: scalarised when inlined)
struct In {
  double dx, dy, zic, zis, zin, zjc, zjs, zjn, ric, ris, rjc, rjs, L, ka, kb, kc;
};
struct Res {
  double fx, fy, ti, tj, e, flag;
};
struct Thr {
  double inv_eps, inv_rot, peel_coef;
  bool crush;
};

// One beam: kinematics and loads. EXACT: angles by atan2 (any rotation), else by the
// series, valid where the returned flag is 0 or 2 (1 or 3: redo with EXACT).
// flag += 2: a breaking criterion is met (CHECK).
template <bool EXACT, bool CHECK, bool PEEL>
inline __attribute__((always_inline)) Res beam_one(const In &b, const Thr &th, double tx, double ty)
{
  const double dx = b.dx, dy = b.dy;
  // A = z r conj(d): |A| = |z| l, arg A = end rotation relative to the chord
  const double wic = b.zic * b.ric - b.zis * b.ris, wis = b.zic * b.ris + b.zis * b.ric;
  const double wjc = b.zjc * b.rjc - b.zjs * b.rjs, wjs = b.zjc * b.rjs + b.zjs * b.rjc;
  const double Ci = wic * dx + wis * dy, Si = wis * dx - wic * dy;
  const double Cj = wjc * dx + wjs * dy, Sj = wjs * dx - wjc * dy;
  const double l = std::sqrt(dx * dx + dy * dy);
  double linv, phi_i, phi_j;
  Res r;
  if (EXACT) {
    linv = 1.0 / l;
    phi_i = std::atan2(Si, Ci);
    phi_j = std::atan2(Sj, Cj);
    r.flag = 0.0;
  } else {
    const double Di = b.zin * l + Ci, Dj = b.zjn * l + Cj;
    const double q = 1.0 / (l * Di * Dj);
    linv = Di * Dj * q;
    const double t_i = Si * l * Dj * q, t_j = Sj * l * Di * q;
    // |t| < 0.1 implies Re A > 0; NaN (l = 0) fails the comparison as well
    r.flag = (std::fabs(t_i) < 0.1) ? ((std::fabs(t_j) < 0.1) ? 0.0 : 1.0) : 1.0;
    phi_i = two_atan_series(t_i);
    phi_j = two_atan_series(t_j);
  }
  const double u = l - b.L;
  const double Mi = b.kb * phi_i + b.kc * phi_j, Mj = b.kb * phi_j + b.kc * phi_i;
  const double a = b.ka * u * linv, v = (Mi + Mj) * linv * linv;
  r.fx = a * dx + v * dy;
  r.fy = a * dy - v * dx;
  r.ti = -Mi;
  r.tj = -Mj;
  r.e = 0.5 * (b.ka * u * u + b.kb * (phi_i * phi_i + phi_j * phi_j)) + b.kc * phi_i * phi_j;
  if (CHECK) {
    const double rm = rupture_measure_inv(u / b.L, phi_i, phi_j, th.inv_eps, th.inv_rot, th.crush);
    double hit = rm >= 1.0 ? 2.0 : 0.0;
    if (PEEL) {    // peel_measure N |e.t| = a |d.t| >= peel_coef eps_d
      const double pull = a * std::fabs(dx * tx + dy * ty);
      hit = (pull * th.inv_eps >= th.peel_coef) ? 2.0 : hit;
    }
    r.flag += hit;
  }
  return r;
}

struct Ptrs {
  const int *i, *j;
  const double *L, *ka, *kb, *kc, *ric, *ris, *rjc, *rjs, *x, *q;
  double *fx, *fy, *ti, *tj, *e, *flag;
};

inline __attribute__((always_inline)) In gather(const Ptrs &p, int n)
{
  const int i = p.i[n], j = p.j[n];
  double zi[3], zj[3];
  node_rotation(p.q + 4 * i, zi);
  node_rotation(p.q + 4 * j, zj);
  return In{p.x[3 * j] - p.x[3 * i], p.x[3 * j + 1] - p.x[3 * i + 1], zi[0], zi[1], zi[2],
            zj[0], zj[1], zj[2], p.ric[n], p.ris[n], p.rjc[n], p.rjs[n], p.L[n],
            p.ka[n], p.kb[n], p.kc[n]};
}

template <bool ENERGY, bool CHECK, bool PEEL>
inline __attribute__((always_inline)) void batch_loop(const Ptrs &p, const BeamBatchCheck &c, int nb)
{
  // plain restrict locals: GCC does not vectorise through the struct
  const int *__restrict I = p.i, *__restrict J = p.j;
  const double *__restrict X = p.x, *__restrict Q = p.q;
  const double *__restrict L = p.L, *__restrict KA = p.ka,
               *__restrict KB = p.kb, *__restrict KC = p.kc;
  const double *__restrict RIC = p.ric, *__restrict RIS = p.ris, *__restrict RJC = p.rjc,
               *__restrict RJS = p.rjs;
  const double *__restrict IE = c.inv_eps;
  const double inv_p2 = c.inv_p2, peel_coef = c.peel_coef;
  const bool crush = c.crush != 0;
  double *__restrict FX = p.fx, *__restrict FY = p.fy, *__restrict TI = p.ti, *__restrict TJ = p.tj,
         *__restrict E = p.e, *__restrict FL = p.flag;
  const double tx = c.tx, ty = c.ty;
#pragma omp simd
  for (int n = 0; n < nb; n++) {
    const int i = I[n], j = J[n];
    const double qi0 = Q[4 * i], qi3 = Q[4 * i + 3], qj0 = Q[4 * j], qj3 = Q[4 * j + 3];
    const In b{X[3 * j] - X[3 * i], X[3 * j + 1] - X[3 * i + 1],
               qi0 * qi0 - qi3 * qi3, 2.0 * qi0 * qi3, qi0 * qi0 + qi3 * qi3,
               qj0 * qj0 - qj3 * qj3, 2.0 * qj0 * qj3, qj0 * qj0 + qj3 * qj3,
               RIC[n], RIS[n], RJC[n], RJS[n], L[n], KA[n], KB[n], KC[n]};
    const double ie = CHECK ? IE[n] : 0.0;
    const Thr th{ie, ie * inv_p2, peel_coef, crush};
    const Res r = beam_one<false, CHECK, PEEL>(b, th, tx, ty);
    FX[n] = r.fx;
    FY[n] = r.fy;
    TI[n] = r.ti;
    TJ[n] = r.tj;
    if (ENERGY) E[n] = r.e;
    FL[n] = r.flag;
  }
}

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && !defined(WOODBEAM_NO_CLONES)
// one binary for every x86-64 cluster node: AVX-512 / AVX2+FMA / SSE2 chosen at load time
#define WOODBEAM_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define WOODBEAM_CLONES
#endif

WOODBEAM_CLONES
void loop_dispatch(const Ptrs &p, const BeamBatchCheck &c, int nb, int mode)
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

// the same beam with atan2; returns its flag (0 or 2)
double exact_one(const Ptrs &p, const BeamBatchCheck &c, int n, int mode)
{
  const In b = gather(p, n);
  const double ie = c.inv_eps ? c.inv_eps[n] : 0.0;
  const Thr th{ie, ie * c.inv_p2, c.peel_coef, c.crush != 0};
  Res r;
  if (!(mode & 2)) r = beam_one<true, false, false>(b, th, c.tx, c.ty);
  else if (!(mode & 4)) r = beam_one<true, true, false>(b, th, c.tx, c.ty);
  else r = beam_one<true, true, true>(b, th, c.tx, c.ty);
  p.fx[n] = r.fx;
  p.fy[n] = r.fy;
  p.ti[n] = r.ti;
  p.tj[n] = r.tj;
  if (mode & 1) p.e[n] = r.e;
  return r.flag;
}

}    // namespace

void beam_batch_forces(const BeamBatch &b, int first, int last, const double *x, const double *q,
                       bool energy, const BeamBatchCheck *check, BeamBatchOut &out)
{
  const int nb = last - first;
  out.resize(nb);
  if (energy) out.energy.resize(nb);
  out.slow.clear();
  out.hits.clear();
  if (nb <= 0) return;
  // pointers shifted so that index first of the batch is index 0 of the outputs
  const Ptrs p{b.i.data() + first,   b.j.data() + first,   b.L.data() + first,
               b.ka.data() + first,  b.kb.data() + first,
               b.kc.data() + first,  b.ric.data() + first, b.ris.data() + first,
               b.rjc.data() + first, b.rjs.data() + first, x,
               q,                    out.fx.data(),        out.fy.data(),
               out.ti.data(),        out.tj.data(),        energy ? out.energy.data() : nullptr,
               out.flag.data()};
  BeamBatchCheck c = check ? *check : BeamBatchCheck{};
  if (check) {
    c.inv_eps += first;
  }
  const int mode = (energy ? 1 : 0) | (check ? 2 : 0) | (check && check->peel ? 4 : 0);
  loop_dispatch(p, c, nb, mode);
  // flags are 0 for almost every beam: a vectorised sum first (a reduction inside the
  // beam loop keeps GCC from vectorising some of its variants)
  const double *flag = out.flag.data();
  double any = 0.0;
#pragma omp simd reduction(+ : any)
  for (int n = 0; n < nb; n++) any += flag[n];
  if (any == 0.0) return;
  for (int n = 0; n < nb; n++) {
    if (flag[n] == 0.0) continue;
    double f = flag[n];
    if (f == 1.0 || f == 3.0) {    // large end rotation: the same beam again with atan2
      out.slow.push_back(first + n);
      f = exact_one(p, c, n, mode);
    }
    if (f >= 2.0) out.hits.push_back(first + n);
  }
}

}    // namespace WoodBeam
