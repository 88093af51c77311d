// Unit tests of the per-pair evaluator (dpd_rot_kernel.h), the pair noise
// (dpd_rot_noise.h) and the exact pair update (dpd_rot_shardlow.h) against an
// independent Eigen transcription of the paper's matrix equations (Pan, Caswell &
// Karniadakis 2010, eqs 1-11).

#include "dpd_rot_kernel.h"
#include "dpd_rot_noise.h"
#include "dpd_rot_shardlow.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <random>
#include <vector>

using Eigen::Matrix3d;
using Eigen::Vector3d;
using namespace DPDRot;

namespace {

struct Case {
  PairCoeffs c;
  Vector3d del, dv, wi, wj;
  double ri, rj;
  Matrix3d dW;    // Wiener increments over dt
  double dt;
};

// The paper's equations in matrix form, written independently of the kernel.
struct Reference {
  Vector3d f, ti, tj;
};

Reference paper_matrix_form(const Case &k, Conservative cons)
{
  const double r = k.del.norm();
  const Vector3d e = k.del / r;
  const double w = 1.0 - r / k.c.rc;
  const double env = std::pow(w, k.c.s);
  const double A = k.c.gammaS * env * env;
  const double B = (k.c.gammaC - k.c.gammaS) * env * env;
  const Matrix3d T = A * Matrix3d::Identity() + B * e * e.transpose();    // eq 6
  const double lij = (k.ri + k.rj) > 0 ? k.ri / (k.ri + k.rj) : 0.5;     // eq 2
  const double lji = 1.0 - lij;
  double fc = 0.0;
  if (cons == CONS_LINEAR) fc = k.c.a * (1.0 - r / k.c.rc);    // eq 5
  if (cons == CONS_EXP)                                       // eq 12
    fc = k.c.a / (1.0 - std::exp(-k.c.b)) * (std::exp(-k.c.b * r / k.c.rc) - std::exp(-k.c.b));
  const Vector3d FC = fc * e;
  const Vector3d FT = -T * k.dv;                                    // eq 4b
  const Vector3d FR = -T * k.del.cross(lij * k.wi + lji * k.wj);    // eq 4c
  const double sC = std::sqrt(2.0 * k.c.gammaC);                    // kT = 1
  const double sS = std::sqrt(2.0 * k.c.gammaS);
  const Matrix3d dWA = 0.5 * (k.dW - k.dW.transpose());
  const Vector3d Frand =
      env * (sC / std::sqrt(3.0) * k.dW.trace() * Matrix3d::Identity() + std::sqrt(2.0) * sS * dWA) *
      e / k.dt;    // eq 11
  Reference out;
  out.f = FC + FT + FR + Frand;
  out.ti = -lij * k.del.cross(out.f);    // eq 1
  out.tj = -lji * k.del.cross(out.f);
  return out;
}

Case random_case(std::mt19937_64 &gen, double s, bool shear)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.1, 2.0);
  std::normal_distribution<double> g(0.0, 1.0);
  Case k;
  k.c.a = 25.0 * pos(gen);
  k.c.b = 3.0 * pos(gen);
  k.c.gammaC = 4.5 * pos(gen);
  k.c.gammaS = shear ? 18.0 * pos(gen) : 0.0;
  k.c.s = s;
  k.c.rc = 1.0 + pos(gen);
  k.c.finalize(1.0);
  do {
    k.del = Vector3d(u(gen), u(gen), u(gen)) * k.c.rc;
  } while (k.del.norm() >= k.c.rc || k.del.norm() < 1e-3);
  k.dv = Vector3d(g(gen), g(gen), g(gen));
  k.wi = Vector3d(g(gen), g(gen), g(gen)) * 3.0;
  k.wj = Vector3d(g(gen), g(gen), g(gen)) * 3.0;
  k.ri = pos(gen);
  k.rj = pos(gen);
  k.dt = 0.001 * pos(gen);
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) k.dW(a, b) = g(gen) * std::sqrt(k.dt);
  return k;
}

// The kernel's noise inputs implied by a Wiener matrix: xi_par = tr(dW)/sqrt(3 dt),
// xi = sqrt(2) dW^A e / sqrt(dt) (already normal to e).
PairState kernel_state(const Case &k)
{
  PairState p;
  const double r = k.del.norm();
  const Vector3d e = k.del / r;
  const Matrix3d dWA = 0.5 * (k.dW - k.dW.transpose());
  const Vector3d xi = std::sqrt(2.0) * dWA * e / std::sqrt(k.dt);
  for (int d = 0; d < 3; d++) {
    p.del[d] = k.del[d];
    p.dv[d] = k.dv[d];
    p.wi[d] = k.wi[d];
    p.wj[d] = k.wj[d];
    p.xi[d] = xi[d];
  }
  p.rsq = r * r;
  p.lam_ij = lambda_weight(k.ri, k.rj);
  p.lam_ji = 1.0 - p.lam_ij;
  p.xi_par = k.dW.trace() / std::sqrt(3.0 * k.dt);
  p.noise_scale = 1.0 / std::sqrt(k.dt);
  return p;
}

double rel_err(const Vector3d &a, const Vector3d &b)
{
  return (a - b).norm() / std::max(1.0, b.norm());
}

Vector3d vec(const double *v) { return Vector3d(v[0], v[1], v[2]); }

}    // namespace

// 1. Kernel == paper's matrix form for every specialisation, on random inputs, with the
// kind the pair style picks from the coefficients.
TEST(Kernel, MatchesPaperMatrixForm)
{
  std::mt19937_64 gen(12345);
  const std::pair<double, Envelope> envs[] = {
      {1.0, ENV_ONE}, {0.5, ENV_HALF}, {0.25, ENV_QUARTER}, {0.37, ENV_GENERAL}};
  for (Conservative cons : {CONS_NONE, CONS_LINEAR, CONS_EXP})
    for (const auto &[s, env] : envs)
      for (const bool shear : {false, true})
        for (int trial = 0; trial < 200; trial++) {
          Case k = random_case(gen, s, shear);
          if (cons == CONS_NONE) k.c.a = 0.0;
          if (cons != CONS_EXP) k.c.b = 0.0;
          k.c.finalize(1.0);
          const Kind kind = Kind::of(k.c);
          ASSERT_EQ(kind.cons, cons);
          ASSERT_EQ(kind.env, env);
          ASSERT_EQ(kind.shear, shear);
          const PairState p = kernel_state(k);
          PairResult res;
          evaluate_pair_kind<true>(kind, k.c, p, res);
          const Reference ref = paper_matrix_form(k, cons);
          // round-off: the random force (noise_scale 1/sqrt(dt) ~ 30) and the friction
          // cancel to a force up to 100 x smaller, and on hosts with FMA Eigen's vectorised
          // products round differently from the kernel's (which contracts none)
          ASSERT_LT(rel_err(vec(res.f), ref.f), 1e-11) << "cons " << cons << " s " << s;
          if (shear) {
            ASSERT_LT(rel_err(vec(res.ti), ref.ti), 1e-11);
            ASSERT_LT(rel_err(vec(res.tj), ref.tj), 1e-11);
          } else {
            // standard DPD: the specialisation without shear computes a central force,
            // the one the general kernel (pow envelope, shear terms) gives with gammaS = 0,
            // whose torques vanish
            const double fmax = std::max(1.0, vec(res.f).norm());
            ASSERT_LT(vec(res.f).cross(k.del).norm(), 1e-12 * k.del.norm() * fmax);
            PairResult general;
            evaluate_pair_kind<true>(Kind{cons, ENV_GENERAL, true}, k.c, p, general);
            ASSERT_LT(rel_err(vec(res.f), vec(general.f)), 1e-13);
            ASSERT_EQ(res.energy, general.energy);
            ASSERT_EQ(vec(general.ti).norm(), 0.0);
            ASSERT_EQ(vec(general.tj).norm(), 0.0);
          }
        }
}

// The covariance of the kernel's random force, with the pair noise, is that of the
// paper's Wiener form: <F~ F~^T> dt = f^2 [sigmaC^2 ee + sigmaS^2 (1 - ee)], with
// sigma^2 = 2 kT gamma; its mean vanishes. Monte Carlo over timesteps, for both noise
// kinds, with a tolerance of 5 standard errors.
TEST(Kernel, WienerFormCovariance)
{
  std::mt19937_64 gen(777);
  Case k = random_case(gen, 0.25, true);
  k.dv.setZero();
  k.wi.setZero();
  k.wj.setZero();
  k.c.a = 0.0;
  const double kT = 1.7;
  k.c.finalize(kT);
  const Kind kind = Kind::of(k.c);
  const double r = k.del.norm();
  const Vector3d e = k.del / r;
  const double env = std::pow(1.0 - r / k.c.rc, k.c.s);
  const Matrix3d P = e * e.transpose();
  const Matrix3d expect = env * env * 2.0 * kT *
      (k.c.gammaC * P + k.c.gammaS * (Matrix3d::Identity() - P));
  const int n = 200000;
  for (int noise_kind : {int(NOISE_GAUSSIAN), int(NOISE_UNIFORM)}) {
    PairNoise noise(2024);
    PairState p = kernel_state(k);
    Matrix3d cov = Matrix3d::Zero();
    Vector3d mean = Vector3d::Zero();
    for (int t = 0; t < n; t++) {
      if (noise_kind == NOISE_GAUSSIAN)
        noise.draw<NOISE_GAUSSIAN, true>(t, 17, 4711, p.xi_par, p.xi);
      else
        noise.draw<NOISE_UNIFORM, true>(t, 17, 4711, p.xi_par, p.xi);
      PairResult res;
      evaluate_pair_kind<false>(kind, k.c, p, res);
      const Vector3d F = vec(res.f);
      cov += F * F.transpose() * k.dt;
      mean += F * std::sqrt(k.dt);
    }
    cov /= n;
    mean /= n;
    // each entry's standard error is at most sqrt(2/n) times the largest variance (the
    // fourth moment of the uniform noise is smaller than the Gaussian's)
    const double var_max = expect.diagonal().maxCoeff();
    EXPECT_LT((cov - expect).cwiseAbs().maxCoeff(), 5.0 * std::sqrt(2.0 / n) * var_max)
        << "noise kind " << noise_kind << "\n" << cov << "\n" << expect;
    EXPECT_LT(mean.cwiseAbs().maxCoeff(), 5.0 * std::sqrt(var_max / n)) << noise_kind;
  }
}

// 2. Pair antisymmetry with the real noise: F_ji = -F_ij; torque identity
// T_i + T_j = -r_ij x F_ij; the lambda-weighted split of that moment.
TEST(Kernel, PairAntisymmetryAndTorqueIdentity)
{
  std::mt19937_64 gen(99);
  PairNoise noise(4242);
  for (int trial = 0; trial < 1000; trial++) {
    Case k = random_case(gen, 0.25, true);
    const Kind kind{Conservative(trial % 3), ENV_QUARTER, true};
    const uint64_t ti = 1 + trial, tj = 5000 - trial;
    PairState pij = kernel_state(k), pji = kernel_state(k);
    for (int d = 0; d < 3; d++) {
      pji.del[d] = -k.del[d];
      pji.dv[d] = -k.dv[d];
      pji.wi[d] = k.wj[d];
      pji.wj[d] = k.wi[d];
    }
    pji.lam_ij = pij.lam_ji;
    pji.lam_ji = pij.lam_ij;
    noise.draw<NOISE_GAUSSIAN, true>(17, ti, tj, pij.xi_par, pij.xi);
    noise.draw<NOISE_GAUSSIAN, true>(17, tj, ti, pji.xi_par, pji.xi);
    PairResult a, b;
    evaluate_pair_kind<false>(kind, k.c, pij, a);
    evaluate_pair_kind<false>(kind, k.c, pji, b);
    EXPECT_LT(rel_err(vec(b.f), -vec(a.f)), 1e-13);
    // torques on the same particle agree whichever side computes the pair
    EXPECT_LT(rel_err(vec(b.tj), vec(a.ti)), 1e-13);
    EXPECT_LT(rel_err(vec(b.ti), vec(a.tj)), 1e-13);
    const Vector3d moment = -k.del.cross(vec(a.f));
    EXPECT_LT(rel_err(vec(a.ti) + vec(a.tj), moment), 1e-13);
    EXPECT_NEAR((vec(a.ti) - pij.lam_ij * moment).norm(), 0.0, 1e-12 * (1.0 + moment.norm()));
  }
}

// Angular momentum of the pair: d/dt (r_i x p_i + r_j x p_j + S_i + S_j) = 0, i.e.
// x_i x F + x_j x (-F) + T_i + T_j = 0 for any origin.
TEST(Kernel, PairConservesAngularMomentum)
{
  std::mt19937_64 gen(5);
  for (int trial = 0; trial < 200; trial++) {
    Case k = random_case(gen, 1.0, true);
    const Vector3d xj(0.3, -1.2, 2.5), xi = xj + k.del;
    PairResult a;
    evaluate_pair_kind<false>(Kind{CONS_EXP, ENV_ONE, true}, k.c, kernel_state(k), a);
    const Vector3d L = xi.cross(vec(a.f)) - xj.cross(vec(a.f)) + vec(a.ti) + vec(a.tj);
    EXPECT_LT(L.norm(), 1e-12 * (1.0 + vec(a.f).norm()));
  }
}

// The specialised envelopes equal the generic pow() path.
TEST(Kernel, EnvelopeSpecialisationsMatchPow)
{
  for (double wd = 1e-6; wd <= 1.0; wd *= 1.7) {
    double f, f2, g, g2;
    envelope<ENV_ONE>(wd, 1.0, f, f2);
    envelope<ENV_GENERAL>(wd, 1.0, g, g2);
    EXPECT_NEAR(f, g, 1e-15);
    EXPECT_NEAR(f2, g2, 1e-15);
    envelope<ENV_HALF>(wd, 0.5, f, f2);
    envelope<ENV_GENERAL>(wd, 0.5, g, g2);
    EXPECT_NEAR(f, g, 1e-14);
    EXPECT_NEAR(f2, g2, 1e-14);
    envelope<ENV_QUARTER>(wd, 0.25, f, f2);
    envelope<ENV_GENERAL>(wd, 0.25, g, g2);
    EXPECT_NEAR(f, g, 1e-14);
    EXPECT_NEAR(f2, g2, 1e-14);
  }
}

// e^(-x) - 1 of the exact pair update's mode (its decay for mu = 1) against expm1, across
// both branches, scalar (library exp, branch) and lane (exp_neg, both branches evaluated).
TEST(Kernel, ExpDecayMinusOneMatchesExpm1)
{
  auto decay = [](auto exp, auto branchless, double x) {
    double d, noise;
    ou_mode<decltype(exp), decltype(branchless)::value>(x, 1.0, 1.0, 1.0, d, noise);
    return d;
  };
  for (double x = 1e-12; x < 50.0; x *= 1.13) {
    const double ref = std::expm1(-x);
    EXPECT_NEAR(decay(ExpLibrary{}, std::false_type{}, x), ref, 1e-12 * std::fabs(ref)) << x;
    EXPECT_NEAR(decay(ExpLanes{}, std::true_type{}, x), ref, 1e-12 * std::fabs(ref)) << x;
  }
  EXPECT_EQ(decay(ExpLibrary{}, std::false_type{}, 0.0), 0.0);
}

// The noise factor sqrt((1 - e^-2x)/(2x)) of the exact update's series branch.
TEST(Kernel, NoiseFactorSeriesMatchesExpm1)
{
  for (double x = 1e-12; x <= EXP_SERIES_MAX; x *= 1.07) {
    const double ref = std::sqrt(-std::expm1(-2.0 * x) / (2.0 * x));
    EXPECT_NEAR(noise_factor_series(x), ref, 1e-14 * ref) << x;
  }
}

// Conservative laws: F = -dE/dr (central differences), F(rc) = E(rc) = 0, F(0) = a.
TEST(Kernel, ConservativeForceIsMinusEnergyGradient)
{
  PairCoeffs c;
  c.a = 25.0;
  c.b = 4.0;
  c.rc = 1.6;
  c.finalize(1.0);
  double e0, e1, e2;
  const double h = 1e-6;
  for (double r = 0.01; r < c.rc - 2 * h; r += 0.01) {
    for (int cons : {int(CONS_LINEAR), int(CONS_EXP)}) {
      auto F = [&](double rr, double &e) {
        return cons == CONS_LINEAR ? conservative<CONS_LINEAR, true>(c, rr, 1 - rr / c.rc, e)
                                   : conservative<CONS_EXP, true>(c, rr, 1 - rr / c.rc, e);
      };
      const double f = F(r, e0);
      F(r + h, e1);
      F(r - h, e2);
      EXPECT_NEAR(f, -(e1 - e2) / (2 * h), 1e-6 * c.a);
    }
  }
  const double f_exp_rc = conservative<CONS_EXP, true>(c, c.rc, 0.0, e0);
  EXPECT_NEAR(f_exp_rc, 0.0, 1e-13);
  EXPECT_NEAR(e0, 0.0, 1e-13);
  const double f_exp_0 = conservative<CONS_EXP, true>(c, 0.0, 1.0, e0);
  const double f_lin_0 = conservative<CONS_LINEAR, true>(c, 0.0, 1.0, e0);
  EXPECT_NEAR(f_exp_0, c.a, 1e-12);
  EXPECT_NEAR(f_lin_0, c.a, 1e-12);
}

// Noise: unit variance, zero mean, xi_par symmetric and xi antisymmetric in (i,j),
// independent of each other, and different pairs/steps give different numbers.
TEST(Noise, MomentsAndSymmetry)
{
  for (int kind : {int(NOISE_GAUSSIAN), int(NOISE_UNIFORM)}) {
    PairNoise noise(31337);
    const int n = 400000;
    double m[4] = {0, 0, 0, 0}, v[4] = {0, 0, 0, 0}, c01 = 0, m4 = 0;
    for (int t = 0; t < n; t++) {
      double xp, xi[3], yp, yi[3];
      const uint64_t a = 1 + t % 1000, b = 2000 + t / 1000;
      if (kind == NOISE_GAUSSIAN) {
        noise.draw<NOISE_GAUSSIAN, true>(t % 7, a, b, xp, xi);
        noise.draw<NOISE_GAUSSIAN, true>(t % 7, b, a, yp, yi);
      } else {
        noise.draw<NOISE_UNIFORM, true>(t % 7, a, b, xp, xi);
        noise.draw<NOISE_UNIFORM, true>(t % 7, b, a, yp, yi);
      }
      ASSERT_EQ(xp, yp);
      for (int d = 0; d < 3; d++) ASSERT_EQ(xi[d], -yi[d]);
      const double s[4] = {xp, xi[0], xi[1], xi[2]};
      for (int d = 0; d < 4; d++) {
        m[d] += s[d];
        v[d] += s[d] * s[d];
      }
      c01 += xp * xi[0];
      m4 += xp * xp * xp * xp;
    }
    const double se = 1.0 / std::sqrt(double(n));
    for (int d = 0; d < 4; d++) {
      EXPECT_NEAR(m[d] / n, 0.0, 5 * se);
      EXPECT_NEAR(v[d] / n, 1.0, 5 * std::sqrt(2.0) * se * 1.5);
    }
    EXPECT_NEAR(c01 / n, 0.0, 5 * se);
    // fourth moment tells the two distributions apart: 3 (Gaussian), 9/5 (uniform)
    EXPECT_NEAR(m4 / n, kind == NOISE_GAUSSIAN ? 3.0 : 1.8, 0.05);
  }
  PairNoise noise(1);
  double p1, p2, x[3];
  noise.draw<NOISE_GAUSSIAN, false>(10, 1, 2, p1, x);
  noise.draw<NOISE_GAUSSIAN, false>(11, 1, 2, p2, x);
  EXPECT_NE(p1, p2);
  noise.draw<NOISE_GAUSSIAN, false>(10, 1, 3, p2, x);
  EXPECT_NE(p1, p2);
  PairNoise other(2);
  other.draw<NOISE_GAUSSIAN, false>(10, 1, 2, p2, x);
  EXPECT_NE(p1, p2);
}

// The Gaussian is a unit normal: its empirical CDF matches Phi within a
// Kolmogorov-Smirnov bound at 1e-3 significance, including the tails that the
// ziggurat's rejection branches produce.
TEST(Noise, GaussianDistribution)
{
  PairNoise noise(2718);
  const int n = 1000000;
  std::vector<double> x;
  x.reserve(4 * n / 1000 * 1000);
  for (int t = 0; t < n / 4; t++) {
    double p, xi[3];
    noise.draw<NOISE_GAUSSIAN, true>(t / 1000, 1 + t % 1000, 7777, p, xi);
    x.push_back(p);
    x.push_back(xi[0]);
    x.push_back(xi[1]);
    x.push_back(xi[2]);
  }
  std::sort(x.begin(), x.end());
  const double m = double(x.size());
  double dmax = 0.0;
  for (size_t k = 0; k < x.size(); k += 97) {
    const double phi = 0.5 * std::erfc(-x[k] / std::sqrt(2.0));
    dmax = std::max(dmax, std::fabs((k + 0.5) / m - phi));
  }
  EXPECT_LT(dmax, 1.95 / std::sqrt(m));
  // tail mass beyond 3 and beyond the ziggurat's base layer R = 3.44
  auto tail = [&](double c) {
    return double(std::count_if(x.begin(), x.end(), [c](double v) { return std::fabs(v) > c; })) / m;
  };
  for (double c : {3.0, 3.442619855899, 4.0}) {
    const double expect = std::erfc(c / std::sqrt(2.0));
    EXPECT_NEAR(tail(c), expect, 5.0 * std::sqrt(expect / m)) << c;
  }
}

// ---------------------------------------------------------------------------
// Exact pair update (fix shardlow/rot): the impulse J changes v by +-J/m and the
// spins by -lam r x J / I. Checked here on two rigid spheres, written out with Eigen.

namespace {

struct TwoSpheres {
  double mi, mj, Ii, Ij, lam_ij;
  Vector3d vi, vj, wi, wj;

  void apply(const Vector3d &del, const Vector3d &J)
  {
    vi += J / mi;
    vj -= J / mj;
    wi -= lam_ij * del.cross(J) / Ii;
    wj -= (1.0 - lam_ij) * del.cross(J) / Ij;
  }
  // relative surface velocity u = v_ij + r_ij x (lam_ij W_i + lam_ji W_j)
  Vector3d u(const Vector3d &del) const
  {
    return (vi - vj) + del.cross(lam_ij * wi + (1.0 - lam_ij) * wj);
  }
};

// The whole update of one pair: the impulse J on i. Returns false if the pair carries
// no friction.
bool exact_pair_impulse(const Kind &kind, const PairCoeffs &c, double kT, double dt,
                        const PairState &p, const PairInertia &m, double J[3])
{
  dispatch_friction(kind, [&](auto spec) {
    using S = decltype(spec);
    PairUpdate pu;
    pair_update_coefficients<S::env, S::shear>(c, kT, dt, p, m, pu);
    apply_pair_update<S::shear>(pu, p.del, p.dv, p.wi, p.wj, p.lam_ij, p.lam_ji, J);
  });
  return c.gammaC > 0.0 || (kind.shear && c.gammaS > 0.0);
}

// friction-only coefficients of one type pair (no conservative force), kT = 1
PairCoeffs friction_coeffs(double gammaC, double gammaS, double s, double rc)
{
  PairCoeffs c;
  c.gammaC = gammaC;
  c.gammaS = gammaS;
  c.s = s;
  c.rc = rc;
  c.finalize(1.0);
  return c;
}

PairState pair_state(const Vector3d &del, const TwoSpheres &b, const double xi_par,
                     const Vector3d &xi)
{
  PairState p;
  for (int d = 0; d < 3; d++) {
    p.del[d] = del[d];
    p.dv[d] = b.vi[d] - b.vj[d];
    p.wi[d] = b.wi[d];
    p.wj[d] = b.wj[d];
    p.xi[d] = xi[d];
  }
  p.rsq = del.squaredNorm();
  p.lam_ij = b.lam_ij;
  p.lam_ji = 1.0 - b.lam_ij;
  p.xi_par = xi_par;
  p.noise_scale = 0.0;
  return p;
}

}    // namespace

TEST(ExactPairUpdate, ModeVariancesMomentumAndAngularMomentum)
{
  // a solvent (R 0.27, m 1) and a colloid (R 0.98, m 11.8) with the paper's frictions
  const PairCoeffs c = friction_coeffs(500.0, 1800.0, 0.25, 1.33);
  const double kT = 1.0, ri = 0.27, rj = 0.98;
  const Vector3d del(0.7, -0.5, 0.6);
  const Vector3d e = del.normalized();
  TwoSpheres body{1.0, 11.8, 0.4 * 1.0 * ri * ri, 0.4 * 11.8 * rj * rj, ri / (ri + rj), {},
                  {}, {}, {}};
  const PairInertia inertia{1.0 / body.mi, 1.0 / body.mj, 1.0 / body.Ii, 1.0 / body.Ij};
  const double mu_par = 1.0 / body.mi + 1.0 / body.mj;
  const double mu_perp = mu_par + del.squaredNorm() *
      (body.lam_ij * body.lam_ij / body.Ii + (1 - body.lam_ij) * (1 - body.lam_ij) / body.Ij);
  const double f2 = std::sqrt(1.0 - del.norm() / c.rc);
  const Kind kind{CONS_NONE, ENV_QUARTER, true};

  for (double dt : {1e-4, 2e-3, 5e-2}) {
    const double kpar = c.gammaC * f2 * mu_par, kperp = c.gammaS * f2 * mu_perp;
    const double var_par = kT * mu_par * (1 - std::exp(-2 * kpar * dt));
    const double var_perp = kT * mu_perp * (1 - std::exp(-2 * kperp * dt));
    std::mt19937_64 rng(11);
    std::normal_distribution<double> gauss;
    const int n = 40000;
    double s_par = 0.0, s_perp = 0.0, worst_p = 0.0, worst_l = 0.0;
    for (int k = 0; k < n; k++) {
      TwoSpheres b = body;
      b.vi = Vector3d(0.3, -0.1, 0.2);    // any start: the update is relative to it
      b.vj = b.vi;
      b.wi = Vector3d::Zero();
      b.wj = Vector3d::Zero();
      const Vector3d xi(gauss(rng), gauss(rng), gauss(rng));
      const PairState p = pair_state(del, b, gauss(rng), xi);
      double J[3];
      ASSERT_TRUE(exact_pair_impulse(kind, c, kT, dt, p, inertia, J));
      // positions of i and j: the momentum moment r x p is taken about the origin
      const Vector3d xi_pos(1.0, 2.0, 3.0), xj_pos = xi_pos - del;
      const Vector3d P0 = b.mi * b.vi + b.mj * b.vj;
      const Vector3d L0 = xi_pos.cross(b.mi * b.vi) + xj_pos.cross(b.mj * b.vj) + b.Ii * b.wi +
          b.Ij * b.wj;
      b.apply(del, Vector3d(J[0], J[1], J[2]));
      const Vector3d P1 = b.mi * b.vi + b.mj * b.vj;
      const Vector3d L1 = xi_pos.cross(b.mi * b.vi) + xj_pos.cross(b.mj * b.vj) + b.Ii * b.wi +
          b.Ij * b.wj;
      worst_p = std::max(worst_p, (P1 - P0).norm());
      worst_l = std::max(worst_l, (L1 - L0).norm());
      const Vector3d u = b.u(del);
      const double upar = u.dot(e);
      s_par += upar * upar;
      s_perp += (u - upar * e).squaredNorm() / 2.0;    // per tangential component
    }
    // the variance estimate of n unit Gaussians has relative SE sqrt(2/n) = 0.7 %
    const double tol = 5.0 * std::sqrt(2.0 / n);
    EXPECT_NEAR(s_par / n / var_par, 1.0, tol) << "dt " << dt;
    EXPECT_NEAR(s_perp / n / var_perp, 1.0, tol / std::sqrt(2.0)) << "dt " << dt;
    EXPECT_LT(worst_p, 1e-12);
    EXPECT_LT(worst_l, 1e-12);
  }
}

TEST(ExactPairUpdate, StationaryAndSmallStepLimit)
{
  const PairCoeffs c = friction_coeffs(4.5, 4.5, 0.25, 1.0);
  const double R = 0.27, m = 1.0, I = 0.4 * m * R * R;
  const Vector3d del(0.3, 0.4, -0.2);
  const Vector3d e = del.normalized();
  const PairInertia inertia{1 / m, 1 / m, 1 / I, 1 / I};
  const double mu_par = 2 / m, mu_perp = mu_par + del.squaredNorm() * 0.5 / I;
  const Kind kind{CONS_NONE, ENV_QUARTER, true};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss;

  // from the stationary distribution (u ~ N(0, kT mu) per mode) it stays stationary
  const int n = 40000;
  double s_par = 0.0, s_perp = 0.0;
  for (int k = 0; k < n; k++) {
    TwoSpheres b{m, m, I, I, 0.5, {}, {}, {}, {}};
    // velocities drawn per particle from Maxwell-Boltzmann: u is then N(0, kT mu)
    for (int d = 0; d < 3; d++) {
      b.vi[d] = gauss(rng) / std::sqrt(m);
      b.vj[d] = gauss(rng) / std::sqrt(m);
      b.wi[d] = gauss(rng) / std::sqrt(I);
      b.wj[d] = gauss(rng) / std::sqrt(I);
    }
    const PairState p =
        pair_state(del, b, gauss(rng), Vector3d(gauss(rng), gauss(rng), gauss(rng)));
    double J[3];
    exact_pair_impulse(kind, c, 1.0, 0.5, p, inertia, J);
    b.apply(del, Vector3d(J[0], J[1], J[2]));
    const Vector3d u = b.u(del);
    s_par += u.dot(e) * u.dot(e);
    s_perp += (u - u.dot(e) * e).squaredNorm() / 2.0;
  }
  EXPECT_NEAR(s_par / n / mu_par, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(s_perp / n / mu_perp, 1.0, 5.0 * std::sqrt(1.0 / n));

  // for k dt -> 0 the impulse is the explicit force of evaluate_pair times dt: the
  // friction alone (relative error O(k dt)), then the noise alone (it scales as sqrt dt)
  TwoSpheres b{m, m, I, I, 0.5, {0.2, -0.4, 0.1}, {-0.3, 0.1, 0.5}, {1.0, -2.0, 0.5},
               {0.3, 0.7, -1.1}};
  const double dt = 1e-7;
  for (const bool noise_only : {false, true}) {
    PairState p = noise_only ? pair_state(del, TwoSpheres{m, m, I, I, 0.5, {}, {}, {}, {}},
                                          0.8, Vector3d(-0.3, 1.2, 0.4))
                             : pair_state(del, b, 0.0, Vector3d::Zero());
    double J[3];
    exact_pair_impulse(kind, c, 1.0, dt, p, inertia, J);
    p.noise_scale = 1.0 / std::sqrt(dt);
    PairResult ref;
    evaluate_pair_kind<false>(kind, c, p, ref);
    const double scale = Vector3d(ref.f[0], ref.f[1], ref.f[2]).norm() * dt;
    ASSERT_GT(scale, 0.0);
    for (int d = 0; d < 3; d++) EXPECT_NEAR(J[d], ref.f[d] * dt, 1e-5 * scale) << noise_only;
  }
}

TEST(ExactPairUpdate, FrozenSpinIsTheInfiniteInertiaLimit)
{
  // a solvent (i) beside a colloid whose spin is frozen (j, inv_Ij = 0, fix nospin): the
  // tangential modes keep only i's rotational mobility, the impulse is the limit of an
  // ever heavier spin, momentum is conserved, and orbital + free spin changes by exactly
  // the angular impulse the frozen spin absorbs (-lam_ji r_ij x J)
  const PairCoeffs c = friction_coeffs(500.0, 1800.0, 0.25, 1.33);
  const double kT = 1.0, ri = 0.27, rj = 0.98, mi = 1.0, mj = 11.8;
  const Vector3d del(0.7, -0.5, 0.6);
  const Vector3d e = del.normalized();
  const double Ii = 0.4 * mi * ri * ri, lam_ij = ri / (ri + rj), lam_ji = 1.0 - lam_ij;
  const PairInertia frozen{1.0 / mi, 1.0 / mj, 1.0 / Ii, 0.0};
  const double mu_par = 1.0 / mi + 1.0 / mj;
  const double mu_perp = mu_par + del.squaredNorm() * lam_ij * lam_ij / Ii;
  const double f2 = std::sqrt(1.0 - del.norm() / c.rc);
  const Kind kind{CONS_NONE, ENV_QUARTER, true};
  std::mt19937_64 rng(23);
  std::normal_distribution<double> gauss;

  // the limit: a spin 1e12 times heavier gives the same impulse to 1e-10
  TwoSpheres moving{mi, mj, Ii, HUGE_VAL, lam_ij, {0.2, -0.4, 0.1}, {-0.3, 0.1, 0.5},
                    {1.0, -2.0, 0.5}, {0.3, 0.7, -1.1}};
  const PairState p0 = pair_state(del, moving, 0.4, Vector3d(-0.3, 1.2, 0.4));
  PairInertia heavy = frozen;
  heavy.inv_Ij = 1e-12 / (0.4 * mj * rj * rj);
  double Jf[3], Jh[3];
  ASSERT_TRUE(exact_pair_impulse(kind, c, kT, 0.005, p0, frozen, Jf));
  ASSERT_TRUE(exact_pair_impulse(kind, c, kT, 0.005, p0, heavy, Jh));
  const Vector3d jf(Jf[0], Jf[1], Jf[2]), jh(Jh[0], Jh[1], Jh[2]);
  EXPECT_LT((jf - jh).norm(), 1e-10 * jf.norm());

  const double dt = 2e-3;
  const double kpar = c.gammaC * f2 * mu_par, kperp = c.gammaS * f2 * mu_perp;
  const double var_par = kT * mu_par * (1 - std::exp(-2 * kpar * dt));
  const double var_perp = kT * mu_perp * (1 - std::exp(-2 * kperp * dt));
  const int n = 40000;
  double s_par = 0.0, s_perp = 0.0, worst_p = 0.0, worst_l = 0.0;
  for (int k = 0; k < n; k++) {
    TwoSpheres b{mi, mj, Ii, HUGE_VAL, lam_ij, {0.3, -0.1, 0.2}, {0.3, -0.1, 0.2},
                 Vector3d::Zero(), Vector3d::Zero()};
    const PairState p =
        pair_state(del, b, gauss(rng), Vector3d(gauss(rng), gauss(rng), gauss(rng)));
    double J[3];
    exact_pair_impulse(kind, c, kT, dt, p, frozen, J);
    const Vector3d jv(J[0], J[1], J[2]);
    const Vector3d xi_pos(1.0, 2.0, 3.0), xj_pos = xi_pos - del;
    auto free_momenta = [&](Vector3d &P, Vector3d &L) {
      P = b.mi * b.vi + b.mj * b.vj;
      L = xi_pos.cross(b.mi * b.vi) + xj_pos.cross(b.mj * b.vj) + b.Ii * b.wi;
    };
    Vector3d P0, L0, P1, L1;
    free_momenta(P0, L0);
    b.apply(del, jv);    // 1 / Ij = 0: the frozen spin keeps its value
    free_momenta(P1, L1);
    worst_p = std::max(worst_p, (P1 - P0).norm());
    worst_l = std::max(worst_l, (L1 - L0 - lam_ji * del.cross(jv)).norm());
    const Vector3d u = b.u(del);
    s_par += u.dot(e) * u.dot(e);
    s_perp += (u - u.dot(e) * e).squaredNorm() / 2.0;
  }
  const double tol = 5.0 * std::sqrt(2.0 / n);
  EXPECT_NEAR(s_par / n / var_par, 1.0, tol);
  EXPECT_NEAR(s_perp / n / var_perp, 1.0, tol / std::sqrt(2.0));
  EXPECT_LT(worst_p, 1e-12);
  EXPECT_LT(worst_l, 1e-12);
}

// ---------------------------------------------------------------------------
// The sweep's SIMD passes against the scalar evaluators they replace.

// e^(-x) on lanes: a few units in the last place from std::exp over the whole range
// (series side, exp side, the clamp); exactly 1 at 0.
TEST(Lanes, ExpNegMatchesExp)
{
  EXPECT_EQ(exp_neg(0.0), 1.0);
  for (double x = 1e-14; x < 700.0; x *= 1.011)
    EXPECT_NEAR(exp_neg(x), std::exp(-x), 1e-15 * std::exp(-x)) << x;
  EXPECT_LT(exp_neg(800.0), 1e-300);
}

// The noise lanes give the very numbers of draw(): both tag orders, 64-bit tags, steps
// beyond 2^32, pairs with and without shear, the rejection path included (about 10.6 % of
// the pairs of 4 words).
TEST(Lanes, GaussianLanesMatchDraw)
{
  PairNoise noise(90210, STREAM_PAIR_UPDATE);
  std::mt19937_64 rng(5);
  const int n = 20000;
  PairNoise::Lanes L;
  L.resize(n);
  std::vector<double> xp(n), x0(n), x1(n), x2(n);
  for (const uint64_t step : {uint64_t(0), uint64_t(123456), (uint64_t(3) << 32) + 17}) {
    for (int a = 0; a < n; a++) {
      L.tag_i[a] = 1 + rng() % (a % 7 == 0 ? (uint64_t(1) << 40) : 100000);
      L.tag_j[a] = 1 + rng() % (a % 5 == 0 ? (uint64_t(1) << 40) : 100000);
      L.shear[a] = a % 3 != 0;
    }
    noise.gaussian_lanes(n, step, L, xp.data(), x0.data(), x1.data(), x2.data());
    for (int a = 0; a < n; a++) {
      double p, xi[3] = {0.0, 0.0, 0.0};
      if (L.shear[a]) noise.draw<NOISE_GAUSSIAN, true>(step, L.tag_i[a], L.tag_j[a], p, xi);
      else noise.draw<NOISE_GAUSSIAN, false>(step, L.tag_i[a], L.tag_j[a], p, xi);
      ASSERT_EQ(xp[a], p) << a;
      ASSERT_EQ(x0[a], xi[0]) << a;
      ASSERT_EQ(x1[a], xi[1]) << a;
      ASSERT_EQ(x2[a], xi[2]) << a;
    }
  }
}

// The coefficient lanes against pair_update_coefficients, field by field, for the
// production set's three type pairs (solvent R 0.27 m 1, colloid R 0.98 m 11.8) at
// dt 0.005 and 0.05 (both branches of every mode), shear and none, each fixed envelope:
// equal to round-off (1e-13 of each field's scale).
TEST(Lanes, CoefficientLanesMatchScalar)
{
  struct TypePair {
    double gammaC, gammaS, rc, ri, rj, mi, mj;
  };
  const TypePair types[] = {{4.5, 4.5, 1.0, 0.27, 0.27, 1.0, 1.0},
                            {500.0, 1800.0, 1.33, 0.27, 0.98, 1.0, 11.8},
                            {0.045, 0.045, 2.05, 0.98, 0.98, 11.8, 11.8}};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> gauss;
  const double kT = 1.0;
  for (const Envelope env : {ENV_ONE, ENV_HALF, ENV_QUARTER}) {
    const double s = env == ENV_ONE ? 1.0 : env == ENV_HALF ? 0.5 : 0.25;
    for (const double dt : {0.005, 0.05}) {
      const int n = 3000;
      UpdateLanes L;
      L.resize(n);
      std::vector<PairUpdate> ref(n);
      // each lane its own pair (in reverse order: gathered by index) and type pair
      std::vector<int> pair(n), mode(n);
      std::vector<ModeConstants> modes(n);
      std::vector<double> mu_par(n), inv_mu_par(n), mu_rot(n);
      for (int a = 0; a < n; a++) {
        const TypePair &t = types[a % 3];
        const bool shear = a % 4 != 0;
        PairCoeffs c = friction_coeffs(t.gammaC, shear ? t.gammaS : 0.0, s, t.rc);
        Kind kind = Kind::of(c);
        PairInertia m{1.0 / t.mi, 1.0 / t.mj, shear ? 1.0 / (0.4 * t.mi * t.ri * t.ri) : 0.0,
                      shear ? 1.0 / (0.4 * t.mj * t.rj * t.rj) : 0.0};
        PairState p;
        Vector3d del;
        do del = Vector3d(unit(rng), unit(rng), unit(rng)) * t.rc;
        while (del.norm() >= t.rc || del.norm() < 0.05);
        for (int d = 0; d < 3; d++) p.del[d] = del[d];
        p.rsq = del.squaredNorm();
        p.lam_ij = t.ri / (t.ri + t.rj);
        p.lam_ji = 1.0 - p.lam_ij;
        p.xi_par = gauss(rng);
        for (double &x : p.xi) x = shear ? gauss(rng) : 0.0;
        dispatch_friction(kind, [&](auto spec) {
          using S = decltype(spec);
          pair_update_coefficients<S::env, S::shear>(c, kT, dt, p, m, ref[a]);
        });
        L.dx[a] = p.del[0];
        L.dy[a] = p.del[1];
        L.dz[a] = p.del[2];
        L.rsq[a] = p.rsq;
        const int k = n - 1 - a;
        pair[a] = k;
        mode[k] = a;
        modes[a] = mode_constants(c, kind.shear, kT, dt);
        const InertiaConstants mc = inertia_constants(m, kind.shear, p.lam_ij);
        mu_par[k] = mc.mu_par;
        inv_mu_par[k] = mc.inv_mu_par;
        mu_rot[k] = mc.mu_rot;
        L.xi_par[a] = p.xi_par;
        L.xi0[a] = p.xi[0];
        L.xi1[a] = p.xi[1];
        L.xi2[a] = p.xi[2];
      }
      const LaneSources src = {pair.data(), mode.data(), modes.data(), mu_par.data(),
                               inv_mu_par.data(), mu_rot.data()};
      if (env == ENV_ONE) pair_update_lanes<ENV_ONE>(n, kT, dt, src, L);
      else if (env == ENV_HALF) pair_update_lanes<ENV_HALF>(n, kT, dt, src, L);
      else pair_update_lanes<ENV_QUARTER>(n, kT, dt, src, L);
      for (int a = 0; a < n; a++) {
        PairUpdate got;
        L.get(a, got);
        const PairUpdate &r = ref[a];
        const double dscale = std::fabs(r.decay_par) + std::fabs(r.decay_perp) + 1e-300;
        const double nscale = std::fabs(r.noise[0]) + std::fabs(r.noise[1]) +
                              std::fabs(r.noise[2]) + 1e-300;
        for (int d = 0; d < 3; d++) {
          EXPECT_NEAR(got.e[d], r.e[d], 1e-15) << a;
          EXPECT_NEAR(got.noise[d], r.noise[d], 1e-13 * nscale) << a << " env " << env;
        }
        EXPECT_NEAR(got.decay_par, r.decay_par, 1e-13 * dscale) << a << " env " << env;
        EXPECT_NEAR(got.decay_perp, r.decay_perp, 1e-13 * dscale) << a << " env " << env;
      }
    }
  }
}
