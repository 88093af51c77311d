/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: counter-based pair noise (Random123 Philox4x32-10).

   The noise of pair (i,j) at a timestep is a pure function of (seed, stream,
   timestep, min tag, max tag). Every rank and thread that sees the pair draws
   the same numbers, so trajectories do not depend on the decomposition, the
   thread count, newton on/off, the neighbor skin or order, and a restart
   continues the same stream. No LAMMPS dependency.
------------------------------------------------------------------------- */

#ifndef DPDROT_NOISE_H
#define DPDROT_NOISE_H

#include "dpd_rot_kernel.h"    // DPDROT_LANE_INLINE

#include <Random123/philox.h>
#include <Random123/uniform.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace DPDRot {

// Ziggurat tables for the unit normal (Marsaglia & Tsang, J. Stat. Softw. 5 (2000) 8),
// 128 layers: 97.2 % of draws cost one table look-up, a compare and a multiply (the top
// layer, kn[1] = 0, always takes the slow path).
struct ZigguratTables {
  uint32_t kn[128];
  double wn[128], fn[128];
  static constexpr double R = 3.442619855899;    // start of the tail

  ZigguratTables()
  {
    const double m1 = 2147483648.0, vn = 9.91256303526217e-3;
    double dn = R, tn = R;
    const double q = vn / std::exp(-0.5 * dn * dn);
    kn[0] = static_cast<uint32_t>((dn / q) * m1);
    kn[1] = 0;
    wn[0] = q / m1;
    wn[127] = dn / m1;
    fn[0] = 1.0;
    fn[127] = std::exp(-0.5 * dn * dn);
    for (int i = 126; i >= 1; i--) {
      dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
      kn[i + 1] = static_cast<uint32_t>((dn / tn) * m1);
      tn = dn;
      fn[i] = std::exp(-0.5 * dn * dn);
      wn[i] = dn / m1;
    }
  }
};
inline const ZigguratTables ziggurat_tables;

DPDROT_LANE_INLINE uint32_t ziggurat_abs(int32_t h)
{
  return h < 0 ? 0u - static_cast<uint32_t>(h) : static_cast<uint32_t>(h);
}

// The fast path of the word u: its normal, valid where ziggurat_accepts(u). The layer is
// a signed index: GCC gathers from the tables on SIMD lanes only with signed 32-bit offsets.
DPDROT_LANE_INLINE int ziggurat_layer(uint32_t u) { return static_cast<int>(u & 127u); }
DPDROT_LANE_INLINE double ziggurat_fast(uint32_t u)
{
  return static_cast<int32_t>(u) * ziggurat_tables.wn[ziggurat_layer(u)];
}
DPDROT_LANE_INLINE bool ziggurat_accepts(uint32_t u)
{
  return ziggurat_abs(static_cast<int32_t>(u)) < ziggurat_tables.kn[ziggurat_layer(u)];
}

// The rejection branch of ziggurat_normal (2.8 % of draws), kept out of line so that
// the fast path inlines into the pair loops.
template <class Next>
[[gnu::noinline]] double ziggurat_normal_slow(int32_t hz, uint32_t iz, Next &next)
{
  const ZigguratTables &z = ziggurat_tables;
  for (;;) {
    const double x = hz * z.wn[iz];
    if (iz == 0) {    // the tail beyond R (Marsaglia's method)
      double xt, yt;
      do {
        xt = -std::log(r123::u01<double>(next())) / ZigguratTables::R;
        yt = -std::log(r123::u01<double>(next()));
      } while (yt + yt < xt * xt);
      return hz > 0 ? ZigguratTables::R + xt : -ZigguratTables::R - xt;
    }
    if (z.fn[iz] + r123::u01<double>(next()) * (z.fn[iz - 1] - z.fn[iz]) < std::exp(-0.5 * x * x))
      return x;
    const uint32_t v = next();
    hz = static_cast<int32_t>(v);
    iz = v & 127u;
    if (ziggurat_abs(hz) < z.kn[iz]) return hz * z.wn[iz];
  }
}

// One unit normal from the 32-bit word u; the rare rejections draw further words
// from next() (a deterministic stream), so the result is a pure function of the keys.
template <class Next> inline double ziggurat_normal(uint32_t u, Next &&next)
{
  if (ziggurat_accepts(u)) return ziggurat_fast(u);
  return ziggurat_normal_slow(static_cast<int32_t>(u), u & 127u, next);
}

enum NoiseKind : int { NOISE_GAUSSIAN = 0, NOISE_UNIFORM = 1 };

// Independent streams for independent uses of the same seed.
enum NoiseStream : uint32_t { STREAM_PAIR_FORCE = 0x44524f31u, STREAM_PAIR_UPDATE = 0x44524f32u };

class PairNoise {
 public:
  PairNoise(uint32_t seed = 1, uint32_t stream = STREAM_PAIR_FORCE) : key_{{seed, stream}} {}

  // Fill xi_par (symmetric in i,j) and, if SHEAR, the 3-vector xi whose sign flips
  // with the order of the tags (antisymmetric in i,j). All unit variance.
  template <int NOISE, bool SHEAR>
  inline void draw(uint64_t step, uint64_t tag_i, uint64_t tag_j, double &xi_par,
                   double *xi) const
  {
    const bool ordered = tag_i < tag_j;
    const uint64_t lo = ordered ? tag_i : tag_j;
    const uint64_t hi = ordered ? tag_j : tag_i;
    // 64-bit tags fold their upper halves into the step word: collisions then need
    // tags beyond 2^32 and timesteps beyond 2^32 at once.
    const r123::Philox4x32::ctr_type ctr = {
        {static_cast<uint32_t>(lo), static_cast<uint32_t>(hi), static_cast<uint32_t>(step),
         static_cast<uint32_t>(step >> 32) ^ static_cast<uint32_t>(lo >> 32) ^
             (static_cast<uint32_t>(hi >> 32) << 16)}};
    const r123::Philox4x32::ctr_type rnd = philox_(ctr, key_);
    const double sign = ordered ? 1.0 : -1.0;

    if (NOISE == NOISE_GAUSSIAN) {
      RejectionWords extra = {ctr, {{0, 0, 0, 0}}, 4};    // no block drawn yet
      extra.ctr[3] ^= REJECTION_FLIP;
      gaussian_words<SHEAR>(rnd, sign, extra, xi_par, xi);
    } else {
      // uniform on (-sqrt 3, sqrt 3): zero mean, unit variance
      constexpr double root3 = 1.7320508075688772;
      xi_par = root3 * r123::uneg11<double>(rnd[0]);
      if (SHEAR) {
        const double s = sign * root3;
        xi[0] = s * r123::uneg11<double>(rnd[1]);
        xi[1] = s * r123::uneg11<double>(rnd[2]);
        xi[2] = s * r123::uneg11<double>(rnd[3]);
      }
    }
  }

  // The Gaussian draw of many pairs at once (the sweep's noise pass): lanes [0, n) get
  // xi_par and, where shear[a], xi (else 0), the very numbers of draw<NOISE_GAUSSIAN>. The
  // counters, Philox4x32-10 and the ziggurat's fast path run on SIMD lanes; a pair with a
  // rejection among its words (10 % of the pairs with shear) then takes the slow path on
  // the words already drawn, its first block of rejection words also drawn on lanes.
  struct Lanes {
    std::vector<uint64_t> tag_i, tag_j;
    std::vector<uint8_t> shear, rejected;
    std::vector<uint32_t> c0, c1, c3, r0, r1, r2, r3;
    std::vector<int> redraw;                  // the rejected lanes, in order
    std::vector<uint32_t> e0, e1, e2, e3;    // their first blocks of rejection words
    void resize(size_t n)
    {
      for (auto *v : {&tag_i, &tag_j}) if (v->size() < n) v->resize(n);
      for (auto *v : {&shear, &rejected}) if (v->size() < n) v->resize(n);
      for (auto *v : {&c0, &c1, &c3, &r0, &r1, &r2, &r3, &e0, &e1, &e2, &e3})
        if (v->size() < n) v->resize(n);
      if (redraw.size() < n) redraw.resize(n);
    }
  };
  void gaussian_lanes(int n, uint64_t step, Lanes &L, double *__restrict xi_par,
                      double *__restrict xi0, double *__restrict xi1, double *__restrict xi2) const
  {
    const uint64_t *__restrict ti = L.tag_i.data(), *__restrict tj = L.tag_j.data();
    const uint8_t *__restrict shear = L.shear.data();
    uint8_t *__restrict rejected = L.rejected.data();
    uint32_t *__restrict c0 = L.c0.data(), *__restrict c1 = L.c1.data(), *__restrict c3 = L.c3.data();
    uint32_t *__restrict r0 = L.r0.data(), *__restrict r1 = L.r1.data(),
                         *__restrict r2 = L.r2.data(), *__restrict r3 = L.r3.data();
    int *__restrict redraw = L.redraw.data();
    uint32_t *__restrict e0 = L.e0.data(), *__restrict e1 = L.e1.data(),
                         *__restrict e2 = L.e2.data(), *__restrict e3 = L.e3.data();
    const uint32_t c2 = static_cast<uint32_t>(step), step_hi = static_cast<uint32_t>(step >> 32);
    // the counters of draw()
#pragma omp simd
    for (int a = 0; a < n; a++) {
      const uint64_t lo = ti[a] < tj[a] ? ti[a] : tj[a], hi = ti[a] < tj[a] ? tj[a] : ti[a];
      c0[a] = static_cast<uint32_t>(lo);
      c1[a] = static_cast<uint32_t>(hi);
      c3[a] = step_hi ^ static_cast<uint32_t>(lo >> 32) ^ (static_cast<uint32_t>(hi >> 32) << 16);
    }
    // their blocks
#pragma omp simd
    for (int a = 0; a < n; a++) philox_lane(c0[a], c1[a], c2, c3[a], r0[a], r1[a], r2[a], r3[a]);
    // the ziggurat's fast path on every lane, without branches (table gathers); a lane
    // without shear rejects only by xi_par's word, as in draw()
#pragma omp simd
    for (int a = 0; a < n; a++) {
      const double sign = ti[a] < tj[a] ? 1.0 : -1.0;
      const bool sh = shear[a];
      xi_par[a] = ziggurat_fast(r0[a]);
      xi0[a] = sh ? sign * ziggurat_fast(r1[a]) : 0.0;
      xi1[a] = sh ? sign * ziggurat_fast(r2[a]) : 0.0;
      xi2[a] = sh ? sign * ziggurat_fast(r3[a]) : 0.0;
      const bool shear_ok =
          ziggurat_accepts(r1[a]) & ziggurat_accepts(r2[a]) & ziggurat_accepts(r3[a]);
      rejected[a] = !(ziggurat_accepts(r0[a]) & (!sh | shear_ok));
    }
    // the rejected lanes without a branch per lane (a tenth of them, at random)
    int m = 0;
    for (int a = 0; a < n; a++) {
      redraw[m] = a;
      m += rejected[a];
    }
    // their first blocks of rejection words (draw() draws them on the first rejection: one
    // of each pair's words needs the slow path, whose first step takes a word)
    const uint32_t rejection_c2 = c2 + REJECTION_STEP;
#pragma omp simd
    for (int k = 0; k < m; k++) {
      const int a = redraw[k];
      philox_lane(c0[a], c1[a], rejection_c2, c3[a] ^ REJECTION_FLIP, e0[k], e1[k], e2[k], e3[k]);
    }
    // the slow path, word by word as in draw()
    for (int k = 0; k < m; k++) {
      const int a = redraw[k];
      RejectionWords extra = {{{c0[a], c1[a], rejection_c2, c3[a] ^ REJECTION_FLIP}},
                              {{e0[k], e1[k], e2[k], e3[k]}}, 0};
      const r123::Philox4x32::ctr_type rnd = {{r0[a], r1[a], r2[a], r3[a]}};
      const double sign = ti[a] < tj[a] ? 1.0 : -1.0;
      double xi[3] = {0.0, 0.0, 0.0};
      if (shear[a]) gaussian_words<true>(rnd, sign, extra, xi_par[a], xi);
      else gaussian_words<false>(rnd, sign, extra, xi_par[a], xi);
      xi0[a] = xi[0];
      xi1[a] = xi[1];
      xi2[a] = xi[2];
    }
  }

 private:
  // The words a pair's rejections take: Philox blocks on the pair's counter with the top
  // bit of the last word flipped (a set the first draw of a pair never uses) and the third
  // word advanced for every block; block = philox(ctr) once used < 4.
  static constexpr uint32_t REJECTION_FLIP = 0x80000000u, REJECTION_STEP = 0x9E3779B9u;
  struct RejectionWords {
    r123::Philox4x32::ctr_type ctr, block;
    int used;
  };

  // The Gaussian numbers of draw() from the pair's first block rnd.
  template <bool SHEAR>
  inline void gaussian_words(const r123::Philox4x32::ctr_type &rnd, double sign,
                             RejectionWords &extra, double &xi_par, double *xi) const
  {
    auto next = [&]() -> uint32_t {
      if (extra.used == 4) {
        extra.ctr[2] += REJECTION_STEP;
        extra.block = philox_(extra.ctr, key_);
        extra.used = 0;
      }
      return extra.block[extra.used++];
    };
    xi_par = ziggurat_normal(rnd[0], next);
    if (SHEAR) {
      xi[0] = sign * ziggurat_normal(rnd[1], next);
      xi[1] = sign * ziggurat_normal(rnd[2], next);
      xi[2] = sign * ziggurat_normal(rnd[3], next);
    }
  }

  // Philox4x32-10 of the counter (x0, x1, x2, x3) on a SIMD lane (Random123's rounds and
  // key schedule)
  DPDROT_LANE_INLINE void philox_lane(uint32_t x0, uint32_t x1, uint32_t x2, uint32_t x3,
                                      uint32_t &r0, uint32_t &r1, uint32_t &r2,
                                      uint32_t &r3) const
  {
    uint32_t k0 = key_[0], k1 = key_[1];
    for (int round = 0; round < 10; round++) {
      const uint64_t p0 = static_cast<uint64_t>(0xD2511F53u) * x0;
      const uint64_t p1 = static_cast<uint64_t>(0xCD9E8D57u) * x2;
      const uint32_t y0 = static_cast<uint32_t>(p1 >> 32) ^ x1 ^ k0;
      const uint32_t y2 = static_cast<uint32_t>(p0 >> 32) ^ x3 ^ k1;
      x1 = static_cast<uint32_t>(p1);
      x3 = static_cast<uint32_t>(p0);
      x0 = y0;
      x2 = y2;
      k0 += 0x9E3779B9u;
      k1 += 0xBB67AE85u;
    }
    r0 = x0;
    r1 = x1;
    r2 = x2;
    r3 = x3;
  }

  r123::Philox4x32::key_type key_;
  r123::Philox4x32 philox_;
};

}    // namespace DPDRot

#endif
