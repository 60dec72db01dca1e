/* ----------------------------------------------------------------------
   WOODBEAM: the SIMD passes of fix gear (see gear_batch.h)
------------------------------------------------------------------------- */

#include "gear_batch.h"

#include "isa_level.h"
#include "planar_rotation.h"

#include <cfloat>
#include <cmath>
#include <vector>

// The build compiles this file with -ffp-contract=off (no FMA at any level: the passes
// give the bits of the per-atom functions) and -fno-trapping-math (GCC if-converts the
// selects of the rare cases only without trap semantics; values are the same).
#if defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__) && !defined(__NO_TRAPPING_MATH__)
#warning "gear_batch.cpp: compile with -fno-trapping-math -ffp-contract=off, or the Gear passes are not vectorised"
#endif

namespace WoodBeam {
namespace Gear {

namespace {

#define WB_INLINE inline __attribute__((always_inline))

// the atoms a loop updates: every one, those of the group (the corrector: without the
// start jerk pending), those of the group with the start jerk pending
enum Select { EVERY, GROUP, START };

struct Sums {
  int nonfinite = 0, fallback = 0;
  double runaway2 = 0.0;
};

template <int SEL>
WB_INLINE bool selected(int mask, int groupbit, signed char flag)
{
  if (SEL == EVERY) return true;
  if (SEL == GROUP) return (mask & groupbit) && flag != FLAG_START;
  return (mask & groupbit) && flag == FLAG_START;
}

// the quaternion (q0, 0, 0, q3) of theta by the series where act; returns 1 if theta is
// beyond it (quaternion then by fix_quaternions())
WB_INLINE int store_quat(double *__restrict Q, int i, bool act, double th)
{
  double c, s;
  const bool ok = cos_sin_half_branchless(th, c, s);
  Q[4 * i] = act ? c : Q[4 * i];
  Q[4 * i + 1] = act ? 0.0 : Q[4 * i + 1];
  Q[4 * i + 2] = act ? 0.0 : Q[4 * i + 2];
  Q[4 * i + 3] = act ? s : Q[4 * i + 3];
  return (act && !ok) ? 1 : 0;
}

// predictor of the atoms of the group (SEL = EVERY: every atom is), translation and
// rotation in two loops (they share no array: fewer registers, no extra memory traffic);
// x, y, z (unchanged) of an atom are stored together, as v and omega, for whole-vector stores
template <int SEL> WB_INLINE void predict_translation(const Atoms &a, const PassParams &p)
{
  double *__restrict X = a.x, *__restrict V = a.v;
  double *__restrict SAX = a.s[AX], *__restrict SAY = a.s[AY], *__restrict SBX = a.s[BX],
         *__restrict SBY = a.s[BY];
  const double *__restrict SCX = a.s[CX], *__restrict SCY = a.s[CY];
  const int *__restrict M = a.mask;
  const int n = a.n, gb = p.groupbit;
  const Coeffs k = p.k;
#pragma omp simd
  for (int i = 0; i < n; i++) {
    const bool act = selected<SEL>(M[i], gb, FLAG_RUNNING);
    const double x0 = X[3 * i], y0 = X[3 * i + 1], z0 = X[3 * i + 2];
    const double vx0 = V[3 * i], vy0 = V[3 * i + 1], vz0 = V[3 * i + 2];
    const double ax0 = SAX[i], bx0 = SBX[i], ay0 = SAY[i], by0 = SBY[i];
    double x = x0, y = y0, vx = vx0, vy = vy0, ax = ax0, bx = bx0, ay = ay0, by = by0;
    predict(k, x, vx, ax, bx, SCX[i]);
    predict(k, y, vy, ay, by, SCY[i]);
    X[3 * i] = act ? x : x0;
    X[3 * i + 1] = act ? y : y0;
    X[3 * i + 2] = z0;
    V[3 * i] = act ? vx : vx0;
    V[3 * i + 1] = act ? vy : vy0;
    V[3 * i + 2] = vz0;
    SAX[i] = act ? ax : ax0;
    SBX[i] = act ? bx : bx0;
    SAY[i] = act ? ay : ay0;
    SBY[i] = act ? by : by0;
  }
}

template <int SEL> WB_INLINE int predict_rotation(const Atoms &a, const PassParams &p)
{
  double *__restrict W = a.omega, *__restrict Q = a.quat;
  double *__restrict STH = a.s[TH], *__restrict STA = a.s[TA], *__restrict STB = a.s[TB];
  const double *__restrict STC = a.s[TC];
  const int *__restrict M = a.mask;
  const int n = a.n, gb = p.groupbit;
  const Coeffs k = p.k;
  int fallback = 0;
#pragma omp simd reduction(+ : fallback)
  for (int i = 0; i < n; i++) {
    const bool act = selected<SEL>(M[i], gb, FLAG_RUNNING);
    const double wx0 = W[3 * i], wy0 = W[3 * i + 1], w0 = W[3 * i + 2];
    const double th0 = STH[i], ta0 = STA[i], tb0 = STB[i];
    double w = w0, th = th0, ta = ta0, tb = tb0;
    predict(k, th, w, ta, tb, STC[i]);
    W[3 * i] = wx0;
    W[3 * i + 1] = wy0;
    W[3 * i + 2] = act ? w : w0;
    STH[i] = act ? th : th0;
    STA[i] = act ? ta : ta0;
    STB[i] = act ? tb : tb0;
    fallback += store_quat(Q, i, act, th);
  }
  return fallback;
}

template <int SEL> WB_INLINE int predict_loop(const Atoms &a, const PassParams &p)
{
  predict_translation<SEL>(a, p);
  return predict_rotation<SEL>(a, p);
}

// the corrector of the atoms SEL selects: drag and 2d constraint (as fix viscous,
// viscous/sphere and enforce2d do in post_force, in that order), start jerk (SEL = START),
// corrector, quaternion; CHECK: blow-up measures. Translation and rotation in two loops as
// the predictor; the translation's part of the measures goes to the rotation's loop in pt
// (x + y + vx + vy, summed in the order of the finite test) and rv (squared runaway ratio).
// TWOD is a template parameter and the drag a per-atom mask (db = 0: none): GCC does not
// vectorise selects on a loop-invariant bool. PRED: the predictor of the next step follows
// the corrector in the same loop (predict_loop's arithmetic on the corrected values, one
// pass over the atoms instead of two); f and torque are then left without the drag and
// the quaternion is that of the predicted theta (nothing reads the corrected state).
template <int SEL, bool CHECK, bool TWOD, bool PRED>
WB_INLINE void correct_translation(const Atoms &a, const PassParams &p, double dt2,
                                   double *__restrict pt, double *__restrict rv)
{
  double *__restrict X = a.x, *__restrict V = a.v, *__restrict F = a.f;
  double *__restrict SAX = a.s[AX], *__restrict SAY = a.s[AY], *__restrict SBX = a.s[BX],
         *__restrict SBY = a.s[BY], *__restrict SCX = a.s[CX], *__restrict SCY = a.s[CY];
  const double *__restrict RM = a.rmass, *__restrict RAD = a.radius;
  const int *__restrict M = a.mask;
  const signed char *__restrict FL = a.flag;
  const int n = a.n, gb = p.groupbit, db = p.damp ? p.damp_bit : 0;
  const double gt = p.gamma_t, ftm2v = p.ftm2v;
  const Coeffs k = p.k;
#pragma omp simd
  for (int i = 0; i < n; i++) {
    const bool act = selected<SEL>(M[i], gb, SEL == EVERY ? FLAG_RUNNING : FL[i]);
    const bool dmp = (M[i] & db) != 0;
    const double f0 = F[3 * i], f1 = F[3 * i + 1], f2 = F[3 * i + 2];
    const double vx0 = V[3 * i], vy0 = V[3 * i + 1], vz0 = V[3 * i + 2];
    const double fx = dmp ? f0 - gt * vx0 : f0, fy = dmp ? f1 - gt * vy0 : f1;
    const double fz = TWOD ? 0.0 : (dmp ? f2 - gt * vz0 : f2);
    if (!PRED) {
      F[3 * i] = act ? fx : f0;
      F[3 * i + 1] = act ? fy : f1;
      F[3 * i + 2] = act ? fz : f2;
    }
    const double minv = ftm2v / RM[i];
    const double ax = fx * minv, ay = fy * minv;
    const double x0 = X[3 * i], y0 = X[3 * i + 1], z0 = X[3 * i + 2];
    const double sx0 = SAX[i], sx1 = SBX[i], sx2 = SCX[i], sy0 = SAY[i], sy1 = SBY[i],
                 sy2 = SCY[i];
    double x = x0, y = y0, vx = vx0, vy = vy0;
    double ax_ = sx0, bx = sx1, cx = sx2, ay_ = sy0, by = sy1, cy = sy2;
    if (SEL == START) {
      start_jerk(k, ax, x, vx, ax_, bx);
      start_jerk(k, ay, y, vy, ay_, by);
    }
    correct(k, ax, x, vx, ax_, bx, cx);
    correct(k, ay, y, vy, ay_, by, cy);
    if (CHECK) {
      pt[i] = ((x + y) + vx) + vy;
      rv[i] = (vx * vx + vy * vy) * dt2 / (RAD[i] * RAD[i]);
    }
    if (PRED) {
      predict(k, x, vx, ax_, bx, cx);
      predict(k, y, vy, ay_, by, cy);
    }
    X[3 * i] = act ? x : x0;
    X[3 * i + 1] = act ? y : y0;
    X[3 * i + 2] = z0;
    V[3 * i] = act ? vx : vx0;
    V[3 * i + 1] = act ? vy : vy0;
    V[3 * i + 2] = (act && TWOD) ? 0.0 : vz0;
    SAX[i] = act ? ax_ : sx0;
    SBX[i] = act ? bx : sx1;
    SCX[i] = act ? cx : sx2;
    SAY[i] = act ? ay_ : sy0;
    SBY[i] = act ? by : sy1;
    SCY[i] = act ? cy : sy2;
  }
}

template <int SEL, bool CHECK, bool TWOD, bool PRED>
WB_INLINE Sums correct_rotation(const Atoms &a, const PassParams &p, double dt2,
                                const double *__restrict pt, const double *__restrict rv)
{
  double *__restrict W = a.omega, *__restrict Q = a.quat, *__restrict T = a.torque;
  double *__restrict STH = a.s[TH], *__restrict STA = a.s[TA], *__restrict STB = a.s[TB],
         *__restrict STC = a.s[TC];
  const double *__restrict RM = a.rmass, *__restrict RAD = a.radius;
  const int *__restrict M = a.mask;
  signed char *__restrict FL = a.flag;
  const int n = a.n, gb = p.groupbit, db = p.damp ? p.damp_bit : 0;
  const double gr = p.gamma_r, ftm2v = p.ftm2v, inertia = p.inertia;
  const Coeffs k = p.k;
  int nonfinite = 0, fallback = 0;
  double runaway2 = 0.0;
#pragma omp simd reduction(+ : nonfinite, fallback) reduction(max : runaway2)
  for (int i = 0; i < n; i++) {
    const bool act = selected<SEL>(M[i], gb, SEL == EVERY ? FLAG_RUNNING : FL[i]);
    const bool dmp = (M[i] & db) != 0;
    const double t0 = T[3 * i], t1 = T[3 * i + 1], t2 = T[3 * i + 2];
    const double wx0 = W[3 * i], wy0 = W[3 * i + 1], w0 = W[3 * i + 2];
    const double tz = dmp ? t2 - gr * w0 : t2;
    const double tx = TWOD ? 0.0 : (dmp ? t0 - gr * wx0 : t0);
    const double ty = TWOD ? 0.0 : (dmp ? t1 - gr * wy0 : t1);
    if (!PRED) {
      T[3 * i] = act ? tx : t0;
      T[3 * i + 1] = act ? ty : t1;
      T[3 * i + 2] = act ? tz : t2;
    }
    const double minv = ftm2v / RM[i];
    const double at = tz * minv / (inertia * RAD[i] * RAD[i]);
    const double th0 = STH[i], st0 = STA[i], st1 = STB[i], st2 = STC[i];
    double w = w0, th = th0, ta = st0, tb = st1, tc = st2;
    if (SEL == START) start_jerk(k, at, th, w, ta, tb);
    correct(k, at, th, w, ta, tb, tc);
    if (CHECK) {
      const bool fin = std::fabs((pt[i] + w) + th) <= DBL_MAX;    // isfinite of the sum
      nonfinite += (act && !fin) ? 1 : 0;
      const double rw2 = w * w * dt2;
      const double r2 = (act && fin) ? (rv[i] > rw2 ? rv[i] : rw2) : 0.0;
      runaway2 = runaway2 > r2 ? runaway2 : r2;
    }
    if (PRED) predict(k, th, w, ta, tb, tc);
    W[3 * i] = (act && TWOD) ? 0.0 : wx0;
    W[3 * i + 1] = (act && TWOD) ? 0.0 : wy0;
    W[3 * i + 2] = act ? w : w0;
    STH[i] = act ? th : th0;
    STA[i] = act ? ta : st0;
    STB[i] = act ? tb : st1;
    STC[i] = act ? tc : st2;
    if (SEL == START) FL[i] = act ? (signed char) FLAG_RUNNING : FL[i];
    fallback += store_quat(Q, i, act, th);
  }
  Sums s;
  s.nonfinite = nonfinite;
  s.runaway2 = runaway2;
  s.fallback = fallback;
  return s;
}

// the check's per-atom values between the two loops (this thread's, grown as needed)
double *check_scratch(int n)
{
  static thread_local std::vector<double> scratch;
  if (scratch.size() < 2 * (size_t) n) scratch.resize(2 * (size_t) n);
  return scratch.data();
}

template <int SEL, bool CHECK, bool TWOD, bool PRED = false>
WB_INLINE Sums correct_loop(const Atoms &a, const PassParams &p, double dt2)
{
  double *pt = CHECK ? check_scratch(a.n) : nullptr, *rv = CHECK ? pt + a.n : nullptr;
  correct_translation<SEL, CHECK, TWOD, PRED>(a, p, dt2, pt, rv);
  return correct_rotation<SEL, CHECK, TWOD, PRED>(a, p, dt2, pt, rv);
}

WB_INLINE int count_start(const Atoms &a, int groupbit)
{
  const int *__restrict M = a.mask;
  const signed char *__restrict FL = a.flag;
  int nstart = 0;
#pragma omp simd reduction(+ : nstart)
  for (int i = 0; i < a.n; i++) nstart += ((M[i] & groupbit) && FL[i] == FLAG_START) ? 1 : 0;
  return nstart;
}

WB_INLINE int predict_of(const Atoms &a, const PassParams &p)
{
  return p.group_all ? predict_loop<EVERY>(a, p) : predict_loop<GROUP>(a, p);
}

template <bool CHECK, bool TWOD>
WB_INLINE Sums correct_check(const Atoms &a, const PassParams &p, double dt2)
{
  const int nstart = p.maybe_start ? count_start(a, p.groupbit) : 0;
  Sums s = (p.group_all && nstart == 0) ? correct_loop<EVERY, CHECK, TWOD>(a, p, dt2)
                                        : correct_loop<GROUP, CHECK, TWOD>(a, p, dt2);
  if (nstart) {
    const Sums t = correct_loop<START, CHECK, TWOD>(a, p, dt2);
    s.nonfinite += t.nonfinite;
    s.runaway2 = s.runaway2 > t.runaway2 ? s.runaway2 : t.runaway2;
    s.fallback += t.fallback;
  }
  return s;
}

WB_INLINE Sums correct_of(const Atoms &a, const PassParams &p, bool check, double dt2)
{
  if (p.twod) return check ? correct_check<true, true>(a, p, dt2) : correct_check<false, true>(a, p, dt2);
  return check ? correct_check<true, false>(a, p, dt2) : correct_check<false, false>(a, p, dt2);
}

// corrector and the next step's predictor in one pass (no start jerk pending)
template <bool CHECK, bool TWOD>
WB_INLINE Sums correct_predict_check(const Atoms &a, const PassParams &p, double dt2)
{
  return p.group_all ? correct_loop<EVERY, CHECK, TWOD, true>(a, p, dt2)
                     : correct_loop<GROUP, CHECK, TWOD, true>(a, p, dt2);
}

WB_INLINE Sums correct_predict_of(const Atoms &a, const PassParams &p, bool check, double dt2)
{
  if (p.twod)
    return check ? correct_predict_check<true, true>(a, p, dt2) : correct_predict_check<false, true>(a, p, dt2);
  return check ? correct_predict_check<true, false>(a, p, dt2) : correct_predict_check<false, false>(a, p, dt2);
}

// one copy of the passes per instruction-set level (isa_level.h)
struct GearLevel {
  int (*predict)(const Atoms &, const PassParams &);
  Sums (*correct)(const Atoms &, const PassParams &, bool, double);
  Sums (*correct_predict)(const Atoms &, const PassParams &, bool, double);
};

#define WOODBEAM_LEVEL(NAME, ATTR)                                                           \
  ATTR int predict_##NAME(const Atoms &a, const PassParams &p) { return predict_of(a, p); }   \
  ATTR Sums correct_##NAME(const Atoms &a, const PassParams &p, bool check, double dt2)     \
  {                                                                                          \
    return correct_of(a, p, check, dt2);                                                     \
  }                                                                                          \
  ATTR Sums correct_predict_##NAME(const Atoms &a, const PassParams &p, bool check, double dt2) \
  {                                                                                          \
    return correct_predict_of(a, p, check, dt2);                                             \
  }
#define WOODBEAM_LEVEL_ENTRY(NAME, ATTR) {predict_##NAME, correct_##NAME, correct_predict_##NAME},
WOODBEAM_FOR_EACH_ISA(WOODBEAM_LEVEL)
const GearLevel LEVELS[] = {WOODBEAM_FOR_EACH_ISA(WOODBEAM_LEVEL_ENTRY)};
#undef WOODBEAM_LEVEL
#undef WOODBEAM_LEVEL_ENTRY

// the quaternions the series does not give: beyond its range, or all (exact)
void fix_quaternions(const Atoms &a, const PassParams &p)
{
  for (int i = 0; i < a.n; i++) {
    if (!(a.mask[i] & p.groupbit)) continue;
    const double th = a.s[TH][i];
    if (p.exact || !(std::fabs(0.5 * th) <= SERIES_MAX_HALF_ANGLE))
      quat_from_theta(th, a.quat + 4 * i);
  }
}

// the quaternions the pass left to libm, and the measures of a corrector pass
BlowupMeasures finish_correct(const Atoms &a, const PassParams &p, const Sums &s)
{
  if (s.fallback > 0 || p.exact) fix_quaternions(a, p);
  BlowupMeasures m;
  m.nonfinite = s.nonfinite;
  m.runaway2 = s.runaway2;
  return m;
}

}    // namespace

void predict_atoms(const Atoms &a, const PassParams &p)
{
  if (a.n <= 0) return;
  const int fallback = LEVELS[isa_level()].predict(a, p);
  if (fallback > 0 || p.exact) fix_quaternions(a, p);
}

BlowupMeasures correct_atoms(const Atoms &a, const PassParams &p, bool check, double dt2)
{
  if (a.n <= 0) return BlowupMeasures();
  return finish_correct(a, p, LEVELS[isa_level()].correct(a, p, check, dt2));
}

BlowupMeasures correct_predict_atoms(const Atoms &a, const PassParams &p, bool check, double dt2)
{
  if (a.n <= 0) return BlowupMeasures();
  return finish_correct(a, p, LEVELS[isa_level()].correct_predict(a, p, check, dt2));
}

}    // namespace Gear
}    // namespace WoodBeam
