/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: the exact update of one pair's friction and noise over a time step
   (Shardlow splitting), used by fix shardlow/rot. The explicit evaluator of the
   same physics is dpd_rot_kernel.h; header-only, no LAMMPS dependency.
------------------------------------------------------------------------- */

#ifndef DPDROT_SHARDLOW_H
#define DPDROT_SHARDLOW_H

#include "dpd_rot_kernel.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace DPDRot {

// Inverse masses and inverse moments of inertia of the two particles of a pair, as the
// velocity and spin changes per unit impulse and angular impulse (in LAMMPS units
// ftm2v/m and ftm2v/I, so that kT mu is a velocity variance in any unit system).
struct PairInertia {
  double inv_mi, inv_mj;
  double inv_Ii, inv_Ij;
};
// the moment of inertia factor k of a solid sphere, I = k m R^2: the integrators' default
constexpr double SOLID_SPHERE_INERTIA = 0.4;

// e^(-x) - 1 for 0 <= x <= EXP_SERIES_MAX: its Taylor polynomial of degree 7 (relative
// error < 1e-13), evaluated by Estrin's scheme for short dependency chains
constexpr double EXP_SERIES_MAX = 0.0625;
DPDROT_HD DPDROT_LANE_INLINE double exp_decay_series(double x)
{
  constexpr double c2 = 1.0 / 2, c3 = 1.0 / 6, c4 = 1.0 / 24, c5 = 1.0 / 120, c6 = 1.0 / 720,
                   c7 = 1.0 / 5040;
  const double x2 = x * x;
  const double lo = (1.0 - c2 * x) + x2 * (c3 - c4 * x);
  const double hi = (c5 - c6 * x) + x2 * c7;
  return -x * (lo + x2 * x2 * hi);
}


// sqrt((1 - e^(-2x)) / (2x)) for 0 <= x <= EXP_SERIES_MAX: its Taylor polynomial of
// degree 7 (relative error < 2e-15)
DPDROT_HD DPDROT_LANE_INLINE double noise_factor_series(double x)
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
// The update splits into a part that depends on positions and noise only (the
// coefficients, pair_update: the direction, (e^(-k dt) - 1)/mu of each mode and the
// noise impulse) and a short part that reads the velocities (apply_pair_update). The
// sweep of fix shardlow/rot is sequential through the velocities, so it computes the
// first part for all its pairs beforehand, where the pairs do not wait for each other.
struct PairUpdate {
  double e[3];          // unit vector along r_ij
  double decay_par;     // (e^(-k_par dt) - 1) / mu_par
  double decay_perp;    // (e^(-k_perp dt) - 1) / mu_perp (0 without shear)
  double noise[3];      // the random impulse of both modes
};

// What a pair's update keeps between neighbor builds and steps: per type pair, the
// friction and noise of its modes (mode_constants, when the coefficients or dt change);
// per pair, the inverse masses of its modes (inertia_constants; per atom in LAMMPS:
// masses and radii may differ within a type).
struct ModeConstants {
  double rcinv;
  double s;                    // the envelope exponent (read by ENV_GENERAL only)
  double gammaC, gammaS;       // gammaS = 0 for a pair without shear
  double amp_par, amp_perp;    // sqrt(2 kT gamma dt) of each mode
};
struct InertiaConstants {
  double mu_par, inv_mu_par;   // 1/m_i + 1/m_j and its inverse
  double mu_rot;               // lam_ij^2/I_i + lam_ji^2/I_j: mu_perp = mu_par + r^2 mu_rot
};

inline ModeConstants mode_constants(const PairCoeffs &c, bool shear, double kT, double dt)
{
  ModeConstants k;
  k.rcinv = c.rcinv;
  k.s = c.s;
  k.gammaC = c.gammaC;
  k.gammaS = shear ? c.gammaS : 0.0;
  k.amp_par = noise_amplitude(kT, c.gammaC, dt);
  k.amp_perp = noise_amplitude(kT, k.gammaS, dt);
  return k;
}

inline InertiaConstants inertia_constants(const PairInertia &m, bool shear, double lam_ij,
                                          double lam_ji)
{
  InertiaConstants k;
  k.mu_par = m.inv_mi + m.inv_mj;
  k.inv_mu_par = 1.0 / k.mu_par;
  k.mu_rot = shear ? lam_ij * lam_ij * m.inv_Ii + lam_ji * lam_ji * m.inv_Ij : 0.0;
  return k;
}
inline InertiaConstants inertia_constants(const PairInertia &m, bool shear, double lam_ij)
{
  return inertia_constants(m, shear, lam_ij, 1.0 - lam_ij);
}

// How a mode's e^(-x) is evaluated: the library's exp (the scalar passes), or exp_neg
// below (no library call: SIMD lanes, and a device)
struct ExpLibrary {
  static double eval(double x) { return std::exp(-x); }
};
struct ExpLanes {
  DPDROT_HD static DPDROT_LANE_INLINE double eval(double x);
};

// One mode over the step, x = k dt: the decay d / mu with d = e^(-x) - 1 (its series
// where x is small, which keeps u' - u accurate), and the noise impulse
// sqrt(kT (1 - e^(-2x)) / mu): for small x, amp_f sqrt((1 - e^(-2x))/(2x)) with
// amp_f = sqrt(2 kT gamma dt) f (series, no square root waiting for d), else from
// 1 - e^(-2x) = -d (2 + d): one transcendental per mode either way. BRANCHLESS evaluates
// both branches and keeps one (SIMD lanes: the loop has no branch).
template <class Exp, bool BRANCHLESS>
DPDROT_HD DPDROT_LANE_INLINE void ou_mode(double x, double inv_mu, double amp_f, double kT,
                                         double &decay, double &noise)
{
  const bool series = x <= EXP_SERIES_MAX;
  if (BRANCHLESS) {
    const double d = series ? exp_decay_series(x) : Exp::eval(x) - 1.0;
    decay = d * inv_mu;
    // (the unselected lanes' values may be anything: clamped so that none is a NaN; a
    // comparison, not std::fmax, which does not vectorize)
    const double var = -kT * inv_mu * d * (2.0 + d);
    const double exact = std::sqrt(var > 0.0 ? var : 0.0);
    noise = series ? amp_f * noise_factor_series(x) : exact;
  } else if (series) {
    decay = exp_decay_series(x) * inv_mu;
    noise = amp_f * noise_factor_series(x);
  } else {
    const double d = Exp::eval(x) - 1.0;
    decay = d * inv_mu;
    noise = std::sqrt(-kT * inv_mu * d * (2.0 + d));
  }
}

// The coefficients of one pair's update (the one evaluation of the exact pair update:
// the scalar passes, the SIMD lanes and the tests call it): from the separation (dx, dy,
// dz; rsq = r^2), the pair's constants (the fields of ModeConstants and InertiaConstants,
// as scalars so that a SIMD loop keeps them in registers), the noise (xi_par, xi: unit
// Gaussians) and the step, the fields of PairUpdate. SHEAR = false leaves the tangential
// modes out (decay_perp = 0).
template <Envelope ENV, class Exp, bool BRANCHLESS, bool SHEAR>
DPDROT_HD DPDROT_LANE_INLINE void pair_update(
    double dx, double dy, double dz, double rsq, double rcinv, double s, double gammaC,
    double gammaS, double amp_par, double amp_perp, double mu_par, double inv_mu_par,
    double mu_rot, double kT, double dt, double xi_par, double xi0, double xi1, double xi2,
    double &e0, double &e1, double &e2, double &decay_par, double &decay_perp, double &n0,
    double &n1, double &n2)
{
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  const double ex = dx * rinv, ey = dy * rinv, ez = dz * rinv;
  e0 = ex;
  e1 = ey;
  e2 = ez;
  double f, f2;
  envelope<ENV>(1.0 - r * rcinv, s, f, f2);
  double noise_par;
  ou_mode<Exp, BRANCHLESS>(gammaC * f2 * mu_par * dt, inv_mu_par, amp_par * f, kT, decay_par,
                           noise_par);
  const double jnoise = noise_par * xi_par;
  if (SHEAR) {
    const double mu_perp = mu_par + rsq * mu_rot;
    double amp, p0, p1, p2;
    ou_mode<Exp, BRANCHLESS>(gammaS * f2 * mu_perp * dt, 1.0 / mu_perp, amp_perp * f, kT,
                             decay_perp, amp);
    normal_part(xi0, xi1, xi2, ex, ey, ez, p0, p1, p2);
    n0 = jnoise * ex + amp * p0;
    n1 = jnoise * ey + amp * p1;
    n2 = jnoise * ez + amp * p2;
  } else {
    decay_perp = 0.0;
    n0 = jnoise * ex;
    n1 = jnoise * ey;
    n2 = jnoise * ez;
  }
}
template <Envelope ENV, class Exp, bool BRANCHLESS, bool SHEAR>
DPDROT_HD inline void pair_update(double dx, double dy, double dz, double rsq,
                                  const ModeConstants &k, const InertiaConstants &m, double kT,
                                  double dt, double xi_par, double xi0, double xi1, double xi2,
                                  PairUpdate &out)
{
  pair_update<ENV, Exp, BRANCHLESS, SHEAR>(
      dx, dy, dz, rsq, k.rcinv, k.s, k.gammaC, k.gammaS, k.amp_par, k.amp_perp, m.mu_par,
      m.inv_mu_par, m.mu_rot, kT, dt, xi_par, xi0, xi1, xi2, out.e[0], out.e[1], out.e[2],
      out.decay_par, out.decay_perp, out.noise[0], out.noise[1], out.noise[2]);
}

// The same from a pair's coefficients, state (del, rsq, lam_ij, lam_ji, xi_par, xi; not
// the velocities, not noise_scale) and inverse masses: its constants, then pair_update.
template <Envelope ENV, bool SHEAR>
inline void pair_update_coefficients(const PairCoeffs &c, double kT, double dt,
                                     const PairState &p, const PairInertia &m, PairUpdate &out)
{
  pair_update<ENV, ExpLibrary, false, SHEAR>(
      p.del[0], p.del[1], p.del[2], p.rsq, mode_constants(c, SHEAR, kT, dt),
      inertia_constants(m, SHEAR, p.lam_ij, p.lam_ji), kT, dt, p.xi_par, p.xi[0], p.xi[1],
      p.xi[2], out);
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
    double u[3];
    surface_velocity(del, dv, upar, pu.e[0], pu.e[1], pu.e[2], wi, wj, lam_ij, lam_ji, u);
    J[0] += pu.decay_perp * u[0];
    J[1] += pu.decay_perp * u[1];
    J[2] += pu.decay_perp * u[2];
  }
}

// e^(-x) for x >= 0 without a library call, so that it runs on SIMD lanes: x = k ln2 + r
// with |r| <= ln2/2 (ln2 in two parts, Cody and Waite), e^(-r) from its Taylor polynomial of
// degree 13 (truncation < 5e-18) by Estrin's scheme, and 2^(-k) built in the exponent
// bits. Relative error within a few units in the last place; x is clamped at 700, where
// e^(-x) < 1e-304 (so e^(-x) - 1 = -1 in double precision beyond, as the exact value).
DPDROT_HD DPDROT_LANE_INLINE double exp_neg(double x)
{
  constexpr double log2e = 1.4426950408889634, ln2_hi = 0.693147180369123816490,
                   ln2_lo = 1.90821492927058770002e-10, shift = 4503599627370496.0;    // 2^52
  x = x < 700.0 ? x : 700.0;
  const double k = std::floor(x * log2e + 0.5);
  const double r = (k * ln2_hi - x) + k * ln2_lo;    // -x - k ln2 ... as +r: e^(-x) = 2^-k e^r
  constexpr double c2 = 1.0 / 2, c3 = 1.0 / 6, c4 = 1.0 / 24, c5 = 1.0 / 120, c6 = 1.0 / 720,
                   c7 = 1.0 / 5040, c8 = 1.0 / 40320, c9 = 1.0 / 362880, c10 = 1.0 / 3628800,
                   c11 = 1.0 / 39916800, c12 = 1.0 / 479001600, c13 = 1.0 / 6227020800;
  const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const double p01 = 1.0 + r, p23 = c2 + c3 * r, p45 = c4 + c5 * r, p67 = c6 + c7 * r,
               p89 = c8 + c9 * r, p1011 = c10 + c11 * r, p1213 = c12 + c13 * r;
  const double p03 = p01 + r2 * p23, p47 = p45 + r2 * p67, p811 = p89 + r2 * p1011;
  const double p07 = p03 + r4 * p47, p813 = p811 + r4 * p1213;
  const double er = p07 + r8 * p813;
  // 2^(-k): 1023 - k in the low bits of 2^52 + (1023 - k), shifted into the exponent field
  double biased = shift + (1023.0 - k);
  uint64_t bits;
  std::memcpy(&bits, &biased, sizeof bits);
  bits <<= 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return er * scale;
}

DPDROT_HD DPDROT_LANE_INLINE double ExpLanes::eval(double x) { return exp_neg(x); }

// The same coefficients for many pairs at once, on SIMD lanes (the sweep's coefficient
// pass: square roots, divisions and exponentials, no pair waiting for another). A batch
// holds n pairs' geometry and noise as arrays (UpdateLanes); each lane gathers its
// constants by index (LaneSources: its pair's inverse masses, its type pair's
// ModeConstants), and pair_update_lanes runs pair_update on each, both branches of each
// mode evaluated and one selected (exp_neg for std::exp: the results agree with the scalar
// passes to a few units in the last place).
// Whether the lanes pay on this build: vectors of four doubles or more (AVX and later);
// narrower builds (SSE2, the portable default on x86-64) take the scalar passes.
#if defined(__AVX__)
constexpr bool LANES_PAY = true;
#else
constexpr bool LANES_PAY = false;
#endif

// where lane a's constants are: pair[a] is its pair, mode[pair] the pair's type pair (an
// index in modes), mu_par, inv_mu_par, mu_rot the pairs' InertiaConstants
struct LaneSources {
  const int *pair;
  const int *mode;
  const ModeConstants *modes;
  const double *mu_par, *inv_mu_par, *mu_rot;
};

struct UpdateLanes {
  // inputs: geometry, unit normals (xi = 0 for a pair without shear)
  std::vector<double> dx, dy, dz, rsq;
  std::vector<double> xi_par, xi0, xi1, xi2;
  // outputs: the fields of PairUpdate
  std::vector<double> e0, e1, e2, decay_par, decay_perp, n0, n1, n2;

  void resize(size_t n)
  {
    for (auto *v : {&dx, &dy, &dz, &rsq, &xi_par, &xi0, &xi1, &xi2, &e0, &e1, &e2,
                    &decay_par, &decay_perp, &n0, &n1, &n2})
      if (v->size() < n) v->resize(n);
  }
  void set(size_t a, const PairUpdate &in)
  {
    e0[a] = in.e[0];
    e1[a] = in.e[1];
    e2[a] = in.e[2];
    decay_par[a] = in.decay_par;
    decay_perp[a] = in.decay_perp;
    n0[a] = in.noise[0];
    n1[a] = in.noise[1];
    n2[a] = in.noise[2];
  }
  void get(size_t a, PairUpdate &out) const
  {
    out.e[0] = e0[a];
    out.e[1] = e1[a];
    out.e[2] = e2[a];
    out.decay_par = decay_par[a];
    out.decay_perp = decay_perp[a];
    out.noise[0] = n0[a];
    out.noise[1] = n1[a];
    out.noise[2] = n2[a];
  }
};

// Lanes [0, n) of L through pair_update (exp_neg, both branches of each mode evaluated),
// one envelope for all (not ENV_GENERAL, whose pow() is scalar).
template <Envelope ENV>
inline void pair_update_lanes(int n, double kT, double dt, const LaneSources &src,
                              UpdateLanes &L)
{
  static_assert(ENV != ENV_GENERAL, "the lanes evaluate fixed envelopes only");
  const double *__restrict dx = L.dx.data(), *__restrict dy = L.dy.data(),
                           *__restrict dz = L.dz.data(), *__restrict rsq = L.rsq.data();
  const int *__restrict pair = src.pair, *__restrict mode = src.mode;
  const ModeConstants *__restrict modes = src.modes;
  const double *__restrict mu_par = src.mu_par, *__restrict inv_mu_par = src.inv_mu_par,
                           *__restrict mu_rot = src.mu_rot;
  const double *__restrict xp = L.xi_par.data(), *__restrict x0 = L.xi0.data(),
                           *__restrict x1 = L.xi1.data(), *__restrict x2 = L.xi2.data();
  double *__restrict e0 = L.e0.data(), *__restrict e1 = L.e1.data(), *__restrict e2 = L.e2.data(),
                     *__restrict dpar = L.decay_par.data(), *__restrict dperp = L.decay_perp.data(),
                     *__restrict n0 = L.n0.data(), *__restrict n1 = L.n1.data(),
                     *__restrict n2 = L.n2.data();
#pragma omp simd
  for (int a = 0; a < n; a++) {
    const int k = pair[a];
    const ModeConstants &c = modes[mode[k]];
    pair_update<ENV, ExpLanes, true, true>(dx[a], dy[a], dz[a], rsq[a], c.rcinv, 0.0, c.gammaC,
                                           c.gammaS, c.amp_par, c.amp_perp, mu_par[k],
                                           inv_mu_par[k], mu_rot[k], kT, dt, xp[a], x0[a], x1[a],
                                           x2[a], e0[a], e1[a], e2[a], dpar[a], dperp[a], n0[a],
                                           n1[a], n2[a]);
  }
}

}    // namespace DPDRot

#endif
