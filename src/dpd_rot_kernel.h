/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: rotational dissipative particle dynamics for LAMMPS.

   Per-pair physics of Pan, Caswell & Karniadakis, Langmuir 26 (2010) 133
   (formulation of Pan, Pivkin & Karniadakis, EPL 84 (2008) 10012).

   Header-only and free of LAMMPS types, in the manner of HOOMD-blue's pair
   evaluators: the serial and OpenMP pair styles and the unit tests all call
   evaluate_pair(), so there is exactly one copy of the physics. The exact
   pair update of fix shardlow/rot is its companion, dpd_rot_shardlow.h.
------------------------------------------------------------------------- */

#ifndef DPDROT_KERNEL_H
#define DPDROT_KERNEL_H

#include <cmath>
#include <type_traits>
#include <cstdint>

// what the SIMD loops call must be inlined, or the loop is not vectorised (GCC's inliner
// otherwise decides by the size of the function the loop ends up in)
#if defined(__GNUC__)
#define DPDROT_LANE_INLINE inline __attribute__((always_inline))
#else
#define DPDROT_LANE_INLINE inline
#endif
// what a device port compiles for host and device alike (the pair physics below and the
// exact pair update of dpd_rot_shardlow.h): empty on the host; a CUDA, HIP or Kokkos build
// defines it first (e.g. KOKKOS_INLINE_FUNCTION)
#ifndef DPDROT_HD
#define DPDROT_HD
#endif

namespace DPDRot {

// Conservative force law: none, standard DPD (eq 5), exponential colloid (eq 12).
enum Conservative : uint8_t { CONS_NONE, CONS_LINEAR, CONS_EXP };
// What pair_coeff knows of each law, one row per law in enum order: the keyword that
// selects it after the cutoff ("" for none: the default), the values the keyword takes
// (the steepness b of the exponential law, eq 12).
struct ForceLawTraits {
  Conservative law;
  const char *keyword;
  int nvalues;
};
constexpr ForceLawTraits FORCE_LAWS[] = {
    {CONS_NONE, "", 0},       // F = 0 (a = 0)
    {CONS_LINEAR, "", 0},     // F = a (1 - r/rc)
    {CONS_EXP, "exp", 1},     // F = a (exp(-b r/rc) - exp(-b)) / (1 - exp(-b))
};
static_assert(FORCE_LAWS[CONS_NONE].law == CONS_NONE && FORCE_LAWS[CONS_LINEAR].law == CONS_LINEAR &&
                  FORCE_LAWS[CONS_EXP].law == CONS_EXP,
              "FORCE_LAWS is indexed by Conservative");
constexpr const ForceLawTraits &force_law_traits(Conservative law) { return FORCE_LAWS[law]; }
// the law of a type pair's coefficients: none without amplitude, exponential with a
// steepness b > 0 (its keyword's value), else linear
constexpr Conservative force_law(double a, double b)
{
  return a == 0.0 ? CONS_NONE : b > 0.0 ? CONS_EXP : CONS_LINEAR;
}
// Envelope exponent s of f(r) = (1 - r/rc)^s: the common values avoid pow().
enum Envelope : uint8_t { ENV_ONE, ENV_HALF, ENV_QUARTER, ENV_GENERAL };

// Pairs closer than this have no direction: DPD lets them pass through.
constexpr double RSQ_MIN = 1.0e-20;

// The amplitude of a friction gamma's noise, sqrt(2 kT gamma dt): the random force's
// sigma for dt = 1 (times f xi / sqrt(dt) per step), a random impulse's over a step dt.
DPDROT_HD inline double noise_amplitude(double kT, double gamma, double dt = 1.0)
{
  return std::sqrt(2.0 * kT * gamma * dt);
}

// The part of a unit Gaussian 3-vector xi normal to the unit vector e, xi - (xi.e) e: the
// noise of the two shear modes (independent of the central one, xi.e, for an isotropic xi).
DPDROT_HD DPDROT_LANE_INLINE void normal_part(double xi0, double xi1, double xi2, double ex,
                                             double ey, double ez, double &n0, double &n1,
                                             double &n2)
{
  const double xin = xi0 * ex + xi1 * ey + xi2 * ez;
  n0 = xi0 - xin * ex;
  n1 = xi1 - xin * ey;
  n2 = xi2 - xin * ez;
}

// The relative velocity of the two surface points, less its central part:
// u_perp = v_ij - (v_ij.e) e + r_ij x (lam_ij W_i + lam_ji W_j), with vpar = v_ij.e.
DPDROT_HD inline void surface_velocity(const double del[3], const double dv[3], double vpar,
                                       double ex, double ey, double ez, const double wi[3],
                                       const double wj[3], double lam_ij, double lam_ji,
                                       double u[3])
{
  const double wx = lam_ij * wi[0] + lam_ji * wj[0];
  const double wy = lam_ij * wi[1] + lam_ji * wj[1];
  const double wz = lam_ij * wi[2] + lam_ji * wj[2];
  u[0] = dv[0] - vpar * ex + (del[1] * wz - del[2] * wy);
  u[1] = dv[1] - vpar * ey + (del[2] * wx - del[0] * wz);
  u[2] = dv[2] - vpar * ez + (del[0] * wy - del[1] * wx);
}

// Coefficients of one type pair, precomputed once per init.
struct PairCoeffs {
  double a = 0.0;         // conservative amplitude
  double b = 0.0;         // exponential steepness (CONS_EXP)
  double gammaC = 0.0;    // central friction
  double gammaS = 0.0;    // shear friction
  double sigmaC = 0.0;    // sqrt(2 kT gammaC)
  double sigmaS = 0.0;    // sqrt(2 kT gammaS)
  double s = 1.0;         // envelope exponent
  double rc = 1.0;        // cutoff
  double rcinv = 1.0;     // 1/rc
  double exp_amp = 0.0;   // a / (1 - e^-b)
  double exp_tail = 0.0;  // e^-b

  void finalize(double kT)
  {
    sigmaC = noise_amplitude(kT, gammaC);
    sigmaS = noise_amplitude(kT, gammaS);
    rcinv = 1.0 / rc;
    if (b > 0.0) {
      exp_tail = std::exp(-b);
      exp_amp = a / (1.0 - exp_tail);
    } else {
      exp_tail = exp_amp = 0.0;
    }
  }
};

// What a type pair's kernel computes: its conservative law, its envelope and whether it
// has shear friction (torques). The pair style picks it once per init (of()); dispatch()
// turns it into the compile-time parameters of the kernels.
struct Kind {
  Conservative cons = CONS_NONE;
  Envelope env = ENV_ONE;
  bool shear = false;

  static Kind of(const PairCoeffs &c)
  {
    Kind k;
    k.cons = force_law(c.a, c.b);
    if (c.s == 1.0) k.env = ENV_ONE;
    else if (c.s == 0.5) k.env = ENV_HALF;
    else if (c.s == 0.25) k.env = ENV_QUARTER;
    else k.env = ENV_GENERAL;
    k.shear = c.gammaS > 0.0;
    return k;
  }
};

// The compile-time form of a Kind, passed to the callable of dispatch().
template <Conservative CONS, Envelope ENV, bool SHEAR> struct Spec {
  static constexpr Conservative cons = CONS;
  static constexpr Envelope env = ENV;
  static constexpr bool shear = SHEAR;
};

namespace detail {
template <Conservative CONS, Envelope ENV, class F> inline void dispatch_shear(bool shear, F &f)
{
  if (shear) f(Spec<CONS, ENV, true>());
  else f(Spec<CONS, ENV, false>());
}
template <Conservative CONS, class F> inline void dispatch_envelope(const Kind &k, F &f)
{
  switch (k.env) {
    case ENV_ONE: return dispatch_shear<CONS, ENV_ONE>(k.shear, f);
    case ENV_HALF: return dispatch_shear<CONS, ENV_HALF>(k.shear, f);
    case ENV_QUARTER: return dispatch_shear<CONS, ENV_QUARTER>(k.shear, f);
    case ENV_GENERAL: return dispatch_shear<CONS, ENV_GENERAL>(k.shear, f);
  }
}
}    // namespace detail

// Runtime-to-compile-time dispatch: f(Spec<...>()) for the kind, each case an inlined
// specialisation, so a pair pays only for the terms its coefficients switch on.
template <class F> inline void dispatch(const Kind &k, F &&f)
{
  switch (k.cons) {
    case CONS_NONE: return detail::dispatch_envelope<CONS_NONE>(k, f);
    case CONS_LINEAR: return detail::dispatch_envelope<CONS_LINEAR>(k, f);
    case CONS_EXP: return detail::dispatch_envelope<CONS_EXP>(k, f);
  }
}

// The same for the friction and noise alone (envelope and shear; Spec::cons = CONS_NONE).
template <class F> inline void dispatch_friction(const Kind &k, F &&f)
{
  detail::dispatch_envelope<CONS_NONE>(k, f);
}

// The same idiom for run-time switches: f(std::bool_constant<flag>()...) for each flag,
// in order, so that a loop compiled for the scene pays only for what it uses.
template <class F> inline void dispatch_flags(F &&f) { f(); }
template <class F, class... Flags> inline void dispatch_flags(F &&f, bool flag, Flags... rest)
{
  if (flag)
    dispatch_flags([&](auto... tail) { f(std::true_type(), tail...); }, rest...);
  else
    dispatch_flags([&](auto... tail) { f(std::false_type(), tail...); }, rest...);
}

// and for a fixed envelope (not ENV_GENERAL): f(std::integral_constant<Envelope, ENV>())
template <class F> inline void dispatch_fixed_envelope(Envelope env, F &&f)
{
  switch (env) {
    case ENV_ONE: return f(std::integral_constant<Envelope, ENV_ONE>());
    case ENV_HALF: return f(std::integral_constant<Envelope, ENV_HALF>());
    default: return f(std::integral_constant<Envelope, ENV_QUARTER>());
  }
}

// Inputs of one pair. del = x_i - x_j, dv = v_i - v_j; wi, wj angular velocities;
// lam_ij = R_i/(R_i+R_j), lam_ji = 1 - lam_ij; noise_scale = 1/sqrt(dt).
// Noise: xi_par is a unit Gaussian (symmetric in i,j); the perpendicular noise is the
// projection (1 - ee) xi of an independent isotropic unit 3-vector xi (antisymmetric
// in i,j), i.e. a 2-D unit Gaussian in the plane normal to e_ij. Then F~_ji = -F~_ij.
struct PairState {
  double del[3];
  double rsq;
  double dv[3];
  double wi[3];
  double wj[3];
  double lam_ij;
  double lam_ji;
  double xi_par;
  double xi[3];
  double noise_scale;
};

// Result: force on i (on j it is -f), torques on i and j (set only by shear
// kernels), and the conservative energy (set only when ENERGY).
struct PairResult {
  double f[3];
  double ti[3];
  double tj[3];
  double energy;
};

template <Envelope ENV> DPDROT_LANE_INLINE void envelope(double wd, double s, double &f, double &f2)
{
  if (ENV == ENV_ONE) {
    f = wd;
    f2 = wd * wd;
  } else if (ENV == ENV_HALF) {
    f = std::sqrt(wd);
    f2 = wd;
  } else if (ENV == ENV_QUARTER) {
    f2 = std::sqrt(wd);
    f = std::sqrt(f2);
  } else {
    f = std::pow(wd, s);
    f2 = f * f;
  }
}

// Conservative force magnitude F(r) along e_ij (positive = repulsive) and, if
// wanted, the energy that vanishes at rc with dE/dr = -F.
template <Conservative CONS, bool ENERGY>
inline double conservative(const PairCoeffs &c, double r, double wd, double &energy)
{
  if (CONS == CONS_LINEAR) {
    if (ENERGY) energy = 0.5 * c.a * c.rc * wd * wd;
    return c.a * wd;
  } else if (CONS == CONS_EXP) {
    const double ex = std::exp(-c.b * r * c.rcinv);
    if (ENERGY)
      energy = c.exp_amp * ((c.rc / c.b) * (ex - c.exp_tail) - c.exp_tail * (c.rc - r));
    return c.exp_amp * (ex - c.exp_tail);
  }
  if (ENERGY) energy = 0.0;
  return 0.0;
}

// Full pair interaction of eqs (1)-(12), for rsq < rc^2 and r > 0.
//   central:  [F^C - gammaC f^2 (v.e) + sigmaC f xi_par / sqrt(dt)] e
//   shear:    -gammaS f^2 u_perp + sigmaS f (1 - ee) xi / sqrt(dt),
//             u_perp = v_perp + r_ij x (lam_ij W_i + lam_ji W_j)
//   torques:  T_i = -lam_ij r_ij x F,  T_j = -lam_ji r_ij x F  (only the shear part
//             has a moment arm).
// SHEAR = false is standard DPD: no perpendicular force, no torque.
template <Conservative CONS, Envelope ENV, bool SHEAR, bool ENERGY>
inline void evaluate_pair(const PairCoeffs &c, const PairState &p, PairResult &out)
{
  const double r = std::sqrt(p.rsq);
  const double rinv = 1.0 / r;
  const double ex = p.del[0] * rinv, ey = p.del[1] * rinv, ez = p.del[2] * rinv;
  const double wd = 1.0 - r * c.rcinv;
  double f, f2;
  envelope<ENV>(wd, c.s, f, f2);

  const double vpar = p.dv[0] * ex + p.dv[1] * ey + p.dv[2] * ez;
  double energy = 0.0;
  const double fcons = conservative<CONS, ENERGY>(c, r, wd, energy);
  const double fpar = fcons - c.gammaC * f2 * vpar + c.sigmaC * f * p.xi_par * p.noise_scale;

  out.f[0] = fpar * ex;
  out.f[1] = fpar * ey;
  out.f[2] = fpar * ez;
  out.energy = energy;

  if (SHEAR) {
    double u[3], xn[3];
    surface_velocity(p.del, p.dv, vpar, ex, ey, ez, p.wi, p.wj, p.lam_ij, p.lam_ji, u);
    normal_part(p.xi[0], p.xi[1], p.xi[2], ex, ey, ez, xn[0], xn[1], xn[2]);
    const double drag = c.gammaS * f2;
    const double kick = c.sigmaS * f * p.noise_scale;
    const double fsx = -drag * u[0] + kick * xn[0];
    const double fsy = -drag * u[1] + kick * xn[1];
    const double fsz = -drag * u[2] + kick * xn[2];
    out.f[0] += fsx;
    out.f[1] += fsy;
    out.f[2] += fsz;

    // r_ij x F_shear, shared by both torques
    const double mx = p.del[1] * fsz - p.del[2] * fsy;
    const double my = p.del[2] * fsx - p.del[0] * fsz;
    const double mz = p.del[0] * fsy - p.del[1] * fsx;
    out.ti[0] = -p.lam_ij * mx;
    out.ti[1] = -p.lam_ij * my;
    out.ti[2] = -p.lam_ij * mz;
    out.tj[0] = -p.lam_ji * mx;
    out.tj[1] = -p.lam_ji * my;
    out.tj[2] = -p.lam_ji * mz;
  }
}

// lam_ij = R_i/(R_i+R_j), with 1/2 when both radii vanish.
inline double lambda_weight(double ri, double rj)
{
  const double sum = ri + rj;
  return sum > 0.0 ? ri / sum : 0.5;
}

// The full pair interaction of a type pair's kind.
template <bool ENERGY>
inline void evaluate_pair_kind(const Kind &kind, const PairCoeffs &c, const PairState &p,
                               PairResult &out)
{
  dispatch(kind, [&](auto spec) {
    using S = decltype(spec);
    evaluate_pair<S::cons, S::env, S::shear, ENERGY>(c, p, out);
  });
}

// Conservative part only, for pairs whose friction and noise another integrator
// handles (fix shardlow/rot): F^C e_ij, no torque.
template <bool ENERGY>
inline void evaluate_conservative_kind(const Kind &kind, const PairCoeffs &c, const PairState &p,
                                       PairResult &out)
{
  const double r = std::sqrt(p.rsq);
  const double wd = 1.0 - r * c.rcinv;
  double energy = 0.0;
  double fc = 0.0;
  if (kind.cons == CONS_LINEAR) fc = conservative<CONS_LINEAR, ENERGY>(c, r, wd, energy);
  else if (kind.cons == CONS_EXP) fc = conservative<CONS_EXP, ENERGY>(c, r, wd, energy);
  const double scale = fc / r;
  out.f[0] = scale * p.del[0];
  out.f[1] = scale * p.del[1];
  out.f[2] = scale * p.del[2];
  out.energy = energy;
}

}    // namespace DPDRot

#endif
