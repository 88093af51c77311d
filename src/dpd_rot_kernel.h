/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: rotational dissipative particle dynamics for LAMMPS.

   Per-pair physics of Pan, Caswell & Karniadakis, Langmuir 26 (2010) 133
   (formulation of Pan, Pivkin & Karniadakis, EPL 84 (2008) 10012).

   Header-only and free of LAMMPS types, in the manner of HOOMD-blue's pair
   evaluators: the serial and OpenMP pair styles and the unit tests all call
   evaluate_pair(), so there is exactly one copy of the physics.
------------------------------------------------------------------------- */

#ifndef DPDROT_KERNEL_H
#define DPDROT_KERNEL_H

#include <cmath>

namespace DPDRot {

// Conservative force law: none, standard DPD (eq 5), exponential colloid (eq 12).
enum Conservative : int { CONS_NONE = 0, CONS_LINEAR = 1, CONS_EXP = 2, CONS_COUNT = 3 };
// Envelope exponent s of f(r) = (1 - r/rc)^s: the common values avoid pow().
enum Envelope : int { ENV_ONE = 0, ENV_HALF = 1, ENV_QUARTER = 2, ENV_GENERAL = 3, ENV_COUNT = 4 };

inline int envelope_kind(double s)
{
  if (s == 1.0) return ENV_ONE;
  if (s == 0.5) return ENV_HALF;
  if (s == 0.25) return ENV_QUARTER;
  return ENV_GENERAL;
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
    sigmaC = std::sqrt(2.0 * kT * gammaC);
    sigmaS = std::sqrt(2.0 * kT * gammaS);
    rcinv = 1.0 / rc;
    if (b > 0.0) {
      exp_tail = std::exp(-b);
      exp_amp = a / (1.0 - exp_tail);
    } else {
      exp_tail = exp_amp = 0.0;
    }
  }
};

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

template <int ENV> inline void envelope(double wd, double s, double &f, double &f2)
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
template <int CONS, bool ENERGY>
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
template <int CONS, int ENV, bool SHEAR, bool ENERGY>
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
    // spin contribution w = lam_ij W_i + lam_ji W_j, then u_perp = v - (v.e)e + r_ij x w
    const double wx = p.lam_ij * p.wi[0] + p.lam_ji * p.wj[0];
    const double wy = p.lam_ij * p.wi[1] + p.lam_ji * p.wj[1];
    const double wz = p.lam_ij * p.wi[2] + p.lam_ji * p.wj[2];
    const double ux = p.dv[0] - vpar * ex + (p.del[1] * wz - p.del[2] * wy);
    const double uy = p.dv[1] - vpar * ey + (p.del[2] * wx - p.del[0] * wz);
    const double uz = p.dv[2] - vpar * ez + (p.del[0] * wy - p.del[1] * wx);
    const double drag = c.gammaS * f2;
    const double kick = c.sigmaS * f * p.noise_scale;
    const double xin = p.xi[0] * ex + p.xi[1] * ey + p.xi[2] * ez;
    const double fsx = -drag * ux + kick * (p.xi[0] - xin * ex);
    const double fsy = -drag * uy + kick * (p.xi[1] - xin * ey);
    const double fsz = -drag * uz + kick * (p.xi[2] - xin * ez);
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

// Runtime-to-compile-time dispatch: one switch per pair, each case an inlined
// specialisation, so a pair pays only for the terms its coefficients switch on.
inline int kernel_kind(int cons, int env, bool shear)
{
  return (cons * ENV_COUNT + env) * 2 + (shear ? 1 : 0);
}
constexpr int KERNEL_KINDS = CONS_COUNT * ENV_COUNT * 2;

template <bool ENERGY>
inline void evaluate_pair_kind(int kind, const PairCoeffs &c, const PairState &p, PairResult &out)
{
#define DPDROT_CASE(CONS, ENV)                                         \
  case (CONS * ENV_COUNT + ENV) * 2:                                   \
    evaluate_pair<CONS, ENV, false, ENERGY>(c, p, out);                \
    break;                                                             \
  case (CONS * ENV_COUNT + ENV) * 2 + 1:                               \
    evaluate_pair<CONS, ENV, true, ENERGY>(c, p, out);                 \
    break;
#define DPDROT_CASES(CONS)                                             \
  DPDROT_CASE(CONS, ENV_ONE)                                           \
  DPDROT_CASE(CONS, ENV_HALF)                                          \
  DPDROT_CASE(CONS, ENV_QUARTER)                                       \
  DPDROT_CASE(CONS, ENV_GENERAL)
  switch (kind) {
    DPDROT_CASES(CONS_NONE)
    DPDROT_CASES(CONS_LINEAR)
    DPDROT_CASES(CONS_EXP)
    default:
      break;
  }
#undef DPDROT_CASES
#undef DPDROT_CASE
}

inline bool kind_has_shear(int kind) { return (kind & 1) != 0; }

// Conservative part only, for pairs whose friction and noise another integrator
// handles (fix shardlow/rot): F^C e_ij, no torque.
template <bool ENERGY>
inline void evaluate_conservative_kind(int kind, const PairCoeffs &c, const PairState &p,
                                       PairResult &out)
{
  const double r = std::sqrt(p.rsq);
  const double wd = 1.0 - r * c.rcinv;
  double energy = 0.0;
  const int cons = kind / (2 * ENV_COUNT);
  double fc = 0.0;
  if (cons == CONS_LINEAR) fc = conservative<CONS_LINEAR, ENERGY>(c, r, wd, energy);
  else if (cons == CONS_EXP) fc = conservative<CONS_EXP, ENERGY>(c, r, wd, energy);
  const double scale = fc / r;
  out.f[0] = scale * p.del[0];
  out.f[1] = scale * p.del[1];
  out.f[2] = scale * p.del[2];
  out.energy = energy;
}

// Inverse masses and inverse moments of inertia of the two particles of a pair.
struct PairInertia {
  double inv_mi, inv_mj;
  double inv_Ii, inv_Ij;
};

// e^(-x) - 1 for 0 <= x <= EXP_SERIES_MAX: its Taylor polynomial of degree 7 (relative
// error < 1e-13), evaluated by Estrin's scheme for short dependency chains
constexpr double EXP_SERIES_MAX = 0.0625;
inline double exp_decay_series(double x)
{
  constexpr double c2 = 1.0 / 2, c3 = 1.0 / 6, c4 = 1.0 / 24, c5 = 1.0 / 120, c6 = 1.0 / 720,
                   c7 = 1.0 / 5040;
  const double x2 = x * x;
  const double lo = (1.0 - c2 * x) + x2 * (c3 - c4 * x);
  const double hi = (c5 - c6 * x) + x2 * c7;
  return -x * (lo + x2 * x2 * hi);
}

// e^(-x) - 1 for x >= 0: the series where most pair modes lie at usual time steps,
// exp() above, where the cancellation costs less than 1e-12
inline double exp_decay_minus_one(double x)
{
  return x > EXP_SERIES_MAX ? std::exp(-x) - 1.0 : exp_decay_series(x);
}

// sqrt((1 - e^(-2x)) / (2x)) for 0 <= x <= EXP_SERIES_MAX: its Taylor polynomial of
// degree 7 (relative error < 2e-15)
inline double noise_factor_series(double x)
{
  constexpr double c1 = 1.0 / 2, c2 = 5.0 / 24, c3 = 1.0 / 16, c4 = 79.0 / 5760,
                   c5 = 3.0 / 1280, c6 = 71.0 / 193536, c7 = 113.0 / 1935360;
  const double x2 = x * x;
  const double lo = (1.0 - c1 * x) + x2 * (c2 - c3 * x);
  const double hi = (c4 - c5 * x) + x2 * (c6 - c7 * x);
  return lo + x2 * x2 * hi;
}

// Exact update of one pair's friction and noise over a step dt (Shardlow splitting,
// fix shardlow/rot), derived here: the impulse J on i (-J on j) changes v_i, v_j by
// +-J/m and W_i, W_j by -lam r_ij x J / I, so the relative surface velocity
// u = v_ij + r_ij x (lam_ij W_i + lam_ji W_j) has a central mode (inverse mass
// mu_par = 1/m_i + 1/m_j) and two tangential ones (mu_perp = mu_par +
// r^2 (lam_ij^2/I_i + lam_ji^2/I_j)), each an Ornstein-Uhlenbeck process with rate
// k = gamma f^2 mu and stationary variance kT mu. Its exact solution over dt,
//   u' = e^(-k dt) u + sqrt(kT mu (1 - e^(-2 k dt))) xi,
// gives J = (u'_par - u_par)/mu_par e + (u'_perp - u_perp)/mu_perp.
//
// The update splits into a part that depends on positions and noise only
// (pair_update_coefficients: the direction, (e^(-k dt) - 1)/mu of each mode and the
// noise impulse) and a short part that reads the velocities (apply_pair_update). The
// sweep of fix shardlow/rot is sequential through the velocities, so it computes the
// first part for all its pairs beforehand, where the pairs do not wait for each other.
struct PairUpdate {
  double e[3];          // unit vector along r_ij
  double decay_par;     // (e^(-k_par dt) - 1) / mu_par
  double decay_perp;    // (e^(-k_perp dt) - 1) / mu_perp (0 without shear)
  double noise[3];      // the random impulse of both modes
};

// Uses del, rsq, lam_ij, lam_ji, xi_par, xi of p (not the velocities, not noise_scale).
template <int ENV, bool SHEAR>
inline void pair_update_coefficients(const PairCoeffs &c, double kT, double dt,
                                     const PairState &p, const PairInertia &m, PairUpdate &out)
{
  const double r = std::sqrt(p.rsq);
  const double rinv = 1.0 / r;
  const double ex = p.del[0] * rinv, ey = p.del[1] * rinv, ez = p.del[2] * rinv;
  out.e[0] = ex;
  out.e[1] = ey;
  out.e[2] = ez;
  double f, f2;
  envelope<ENV>(1.0 - r * c.rcinv, c.s, f, f2);

  // each mode, with x = k dt: d = e^(-x) - 1 keeps u' - u accurate when x is small; the
  // noise impulse sqrt(kT (1 - e^(-2x)) / mu) xi is, for small x, sqrt(2 kT gamma dt) f
  // sqrt((1 - e^(-2x))/(2x)) xi (series, no square root waiting for d), else it uses
  // 1 - e^(-2x) = -d (2 + d): one transcendental per mode either way
  auto mode = [&](double gamma, double mu, double &decay, double &noise) {
    const double x = gamma * f2 * mu * dt;
    const double inv_mu = 1.0 / mu;
    const double d = exp_decay_minus_one(x);
    decay = d * inv_mu;
    noise = x <= EXP_SERIES_MAX ? std::sqrt(2.0 * kT * gamma * dt) * f * noise_factor_series(x)
                                : std::sqrt(-kT * inv_mu * d * (2.0 + d));
  };
  const double mu_par = m.inv_mi + m.inv_mj;
  double jnoise;
  mode(c.gammaC, mu_par, out.decay_par, jnoise);
  jnoise *= p.xi_par;
  out.noise[0] = jnoise * ex;
  out.noise[1] = jnoise * ey;
  out.noise[2] = jnoise * ez;
  out.decay_perp = 0.0;
  if (SHEAR) {
    const double mu_perp = mu_par +
        p.rsq * (p.lam_ij * p.lam_ij * m.inv_Ii + p.lam_ji * p.lam_ji * m.inv_Ij);
    double amp;
    mode(c.gammaS, mu_perp, out.decay_perp, amp);
    const double xin = p.xi[0] * ex + p.xi[1] * ey + p.xi[2] * ez;
    out.noise[0] += amp * (p.xi[0] - xin * ex);
    out.noise[1] += amp * (p.xi[1] - xin * ey);
    out.noise[2] += amp * (p.xi[2] - xin * ez);
  }
}

// The impulse J on i from the velocities: dv = v_i - v_j, spins wi, wj.
template <bool SHEAR>
inline void apply_pair_update(const PairUpdate &pu, const double del[3], const double dv[3],
                              const double wi[3], const double wj[3], double lam_ij,
                              double lam_ji, double J[3])
{
  const double upar = dv[0] * pu.e[0] + dv[1] * pu.e[1] + dv[2] * pu.e[2];
  const double jpar = pu.decay_par * upar;
  J[0] = jpar * pu.e[0] + pu.noise[0];
  J[1] = jpar * pu.e[1] + pu.noise[1];
  J[2] = jpar * pu.e[2] + pu.noise[2];
  if (SHEAR) {
    const double wx = lam_ij * wi[0] + lam_ji * wj[0];
    const double wy = lam_ij * wi[1] + lam_ji * wj[1];
    const double wz = lam_ij * wi[2] + lam_ji * wj[2];
    const double ux = dv[0] - upar * pu.e[0] + (del[1] * wz - del[2] * wy);
    const double uy = dv[1] - upar * pu.e[1] + (del[2] * wx - del[0] * wz);
    const double uz = dv[2] - upar * pu.e[2] + (del[0] * wy - del[1] * wx);
    J[0] += pu.decay_perp * ux;
    J[1] += pu.decay_perp * uy;
    J[2] += pu.decay_perp * uz;
  }
}

// The first part dispatched on a kernel kind (its envelope and shear flag).
inline void pair_update_coefficients_kind(int kind, const PairCoeffs &c, double kT, double dt,
                                          const PairState &p, const PairInertia &m,
                                          PairUpdate &out)
{
  const bool shear = kind_has_shear(kind);
#define DPDROT_COEFFS(ENV)                                                            \
  case ENV:                                                                           \
    if (shear) pair_update_coefficients<ENV, true>(c, kT, dt, p, m, out);             \
    else pair_update_coefficients<ENV, false>(c, kT, dt, p, m, out);                  \
    break;
  switch ((kind / 2) % ENV_COUNT) {
    DPDROT_COEFFS(ENV_ONE)
    DPDROT_COEFFS(ENV_HALF)
    DPDROT_COEFFS(ENV_QUARTER)
    DPDROT_COEFFS(ENV_GENERAL)
    default:
      break;
  }
#undef DPDROT_COEFFS
}

// The whole update of one pair. Returns false if the pair carries no friction.
inline bool exact_pair_impulse_kind(int kind, const PairCoeffs &c, double kT, double dt,
                                    const PairState &p, const PairInertia &m, double J[3])
{
  PairUpdate pu;
  pair_update_coefficients_kind(kind, c, kT, dt, p, m, pu);
  const bool shear = kind_has_shear(kind);
  if (shear) apply_pair_update<true>(pu, p.del, p.dv, p.wi, p.wj, p.lam_ij, p.lam_ji, J);
  else apply_pair_update<false>(pu, p.del, p.dv, p.wi, p.wj, p.lam_ij, p.lam_ji, J);
  return c.gammaC > 0.0 || (shear && c.gammaS > 0.0);
}

}    // namespace DPDRot

#endif
