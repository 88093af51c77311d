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

// e^(-x) - 1 for 0 <= x <= EXP_SERIES_MAX: its Taylor polynomial of degree 7 (relative
// error < 1e-13), evaluated by Estrin's scheme for short dependency chains
constexpr double EXP_SERIES_MAX = 0.0625;
DPDROT_LANE_INLINE double exp_decay_series(double x)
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
DPDROT_LANE_INLINE double noise_factor_series(double x)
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

// e^(-x) for x >= 0 without a library call, so that it runs on SIMD lanes: x = k ln2 + r
// with |r| <= ln2/2 (ln2 in two parts, Cody and Waite), e^(-r) from its Taylor polynomial of
// degree 13 (truncation < 5e-18) by Estrin's scheme, and 2^(-k) built in the exponent
// bits. Relative error within a few units in the last place; x is clamped at 700, where
// e^(-x) < 1e-304 (so e^(-x) - 1 = -1 in double precision beyond, as the exact value).
DPDROT_LANE_INLINE double exp_neg(double x)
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

// The same coefficients for many pairs at once, on SIMD lanes (the sweep's coefficient
// pass: square roots, divisions and exponentials, no pair waiting for another). What stays
// fixed between neighbor builds is gathered from ModeConstants and InertiaConstants; a batch
// holds n pairs as arrays (UpdateLanes) and pair_update_lanes fills their PairUpdate
// fields with the operations of pair_update_coefficients in its order, both branches of
// each mode evaluated and one selected (exp_neg for std::exp: the results agree to a few
// units in the last place).
// Whether the lanes pay on this build: vectors of four doubles or more (AVX and later);
// narrower builds (SSE2, the portable default on x86-64) take the scalar passes.
#if defined(__AVX__)
constexpr bool LANES_PAY = true;
#else
constexpr bool LANES_PAY = false;
#endif

// What a pair's update keeps between neighbor builds and steps: per type pair, the
// friction and noise of its modes; per pair, the inverse masses of its modes (per atom in
// LAMMPS: masses and radii may differ within a type).
struct ModeConstants {
  double rcinv;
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
  k.gammaC = c.gammaC;
  k.gammaS = shear ? c.gammaS : 0.0;
  k.amp_par = std::sqrt(2.0 * kT * c.gammaC * dt);
  k.amp_perp = std::sqrt(2.0 * kT * k.gammaS * dt);
  return k;
}

inline InertiaConstants inertia_constants(const PairInertia &m, bool shear, double lam_ij)
{
  const double lam_ji = 1.0 - lam_ij;
  InertiaConstants k;
  k.mu_par = m.inv_mi + m.inv_mj;
  k.inv_mu_par = 1.0 / k.mu_par;
  k.mu_rot = shear ? lam_ij * lam_ij * m.inv_Ii + lam_ji * lam_ji * m.inv_Ij : 0.0;
  return k;
}

// write access to the constants of the lanes, through restrict pointers
struct LaneConstants {
  double *__restrict rcinv, *__restrict gammaC, *__restrict gammaS, *__restrict mu_par,
      *__restrict inv_mu_par, *__restrict mu_rot, *__restrict amp_par, *__restrict amp_perp;
  void set(size_t a, const ModeConstants &k, const InertiaConstants &m) const
  {
    rcinv[a] = k.rcinv;
    gammaC[a] = k.gammaC;
    gammaS[a] = k.gammaS;
    amp_par[a] = k.amp_par;
    amp_perp[a] = k.amp_perp;
    mu_par[a] = m.mu_par;
    inv_mu_par[a] = m.inv_mu_par;
    mu_rot[a] = m.mu_rot;
  }
};

struct UpdateLanes {
  // inputs: geometry, constants, unit normals (xi = 0 for a pair without shear)
  std::vector<double> dx, dy, dz, rsq;
  std::vector<double> rcinv, gammaC, gammaS, mu_par, inv_mu_par, mu_rot, amp_par, amp_perp;
  std::vector<double> xi_par, xi0, xi1, xi2;
  // outputs: the fields of PairUpdate
  std::vector<double> e0, e1, e2, decay_par, decay_perp, n0, n1, n2;

  void resize(size_t n)
  {
    for (auto *v : {&dx, &dy, &dz, &rsq, &rcinv, &gammaC, &gammaS, &mu_par, &inv_mu_par,
                    &mu_rot, &amp_par, &amp_perp, &xi_par, &xi0, &xi1, &xi2, &e0, &e1, &e2,
                    &decay_par, &decay_perp, &n0, &n1, &n2})
      if (v->size() < n) v->resize(n);
  }
  LaneConstants constants()
  {
    return {rcinv.data(), gammaC.data(), gammaS.data(), mu_par.data(), inv_mu_par.data(),
            mu_rot.data(), amp_par.data(), amp_perp.data()};
  }
  void set_constants(size_t a, const ModeConstants &k, const InertiaConstants &m)
  {
    constants().set(a, k, m);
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

// One mode on a lane, as pair_update_coefficients' mode(): x = k dt, the decay
// (e^(-x) - 1)/mu and the noise amplitude (amp = sqrt(2 kT gamma dt)); both branches are
// evaluated and one is kept, so that the loop has no branch
DPDROT_LANE_INLINE void mode_lane(double x, double inv_mu, double amp_f, double kT, double &decay,
                      double &noise)
{
  const bool series = x <= EXP_SERIES_MAX;
  const double d = series ? exp_decay_series(x) : exp_neg(x) - 1.0;
  decay = d * inv_mu;
  // (the unselected lanes' values may be anything: clamped so that none is a NaN; a
  // comparison, not std::fmax, which does not vectorize)
  const double var = -kT * inv_mu * d * (2.0 + d);
  const double exact = std::sqrt(var > 0.0 ? var : 0.0);
  noise = series ? amp_f * noise_factor_series(x) : exact;
}

// Lanes [0, n) of L, one envelope for all (not ENV_GENERAL, whose pow() is scalar).
template <Envelope ENV> inline void pair_update_lanes(int n, double kT, double dt, UpdateLanes &L)
{
  static_assert(ENV != ENV_GENERAL, "the lanes evaluate fixed envelopes only");
  const double *__restrict dx = L.dx.data(), *__restrict dy = L.dy.data(),
                           *__restrict dz = L.dz.data(), *__restrict rsq = L.rsq.data();
  const double *__restrict rcinv = L.rcinv.data(), *__restrict gC = L.gammaC.data(),
                           *__restrict gS = L.gammaS.data(), *__restrict mu_par = L.mu_par.data(),
                           *__restrict inv_mu_par = L.inv_mu_par.data(),
                           *__restrict mu_rot = L.mu_rot.data(),
                           *__restrict amp_par = L.amp_par.data(),
                           *__restrict amp_perp = L.amp_perp.data();
  const double *__restrict xp = L.xi_par.data(), *__restrict x0 = L.xi0.data(),
                           *__restrict x1 = L.xi1.data(), *__restrict x2 = L.xi2.data();
  double *__restrict e0 = L.e0.data(), *__restrict e1 = L.e1.data(), *__restrict e2 = L.e2.data(),
                     *__restrict dpar = L.decay_par.data(), *__restrict dperp = L.decay_perp.data(),
                     *__restrict n0 = L.n0.data(), *__restrict n1 = L.n1.data(),
                     *__restrict n2 = L.n2.data();
#pragma omp simd
  for (int a = 0; a < n; a++) {
    const double r = std::sqrt(rsq[a]);
    const double rinv = 1.0 / r;
    const double ex = dx[a] * rinv, ey = dy[a] * rinv, ez = dz[a] * rinv;
    double f, f2;
    envelope<ENV>(1.0 - r * rcinv[a], 0.0, f, f2);
    double decay_par, noise_par, decay_perp, amp;
    mode_lane(gC[a] * f2 * mu_par[a] * dt, inv_mu_par[a], amp_par[a] * f, kT, decay_par,
              noise_par);
    const double mu_perp = mu_par[a] + rsq[a] * mu_rot[a];
    mode_lane(gS[a] * f2 * mu_perp * dt, 1.0 / mu_perp, amp_perp[a] * f, kT, decay_perp, amp);
    const double jnoise = noise_par * xp[a];
    const double xin = x0[a] * ex + x1[a] * ey + x2[a] * ez;
    e0[a] = ex;
    e1[a] = ey;
    e2[a] = ez;
    dpar[a] = decay_par;
    dperp[a] = decay_perp;
    n0[a] = jnoise * ex + amp * (x0[a] - xin * ex);
    n1[a] = jnoise * ey + amp * (x1[a] - xin * ey);
    n2[a] = jnoise * ez + amp * (x2[a] - xin * ez);
  }
}

}    // namespace DPDRot

#endif
