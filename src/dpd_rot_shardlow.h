/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: the exact update of one pair's friction and noise over a time step
   (Shardlow splitting), used by fix shardlow/rot. The explicit evaluator of the
   same physics is dpd_rot_kernel.h; header-only, no LAMMPS dependency.
------------------------------------------------------------------------- */

#ifndef DPDROT_SHARDLOW_H
#define DPDROT_SHARDLOW_H

#include "dpd_rot_kernel.h"

#include <cmath>

namespace DPDRot {

// Inverse masses and inverse moments of inertia of the two particles of a pair, as the
// velocity and spin changes per unit impulse and angular impulse (in LAMMPS units
// ftm2v/m and ftm2v/I, so that kT mu is a velocity variance in any unit system).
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
template <Envelope ENV, bool SHEAR>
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

}    // namespace DPDRot

#endif
