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

#include <Random123/boxmuller.hpp>
#include <Random123/philox.h>
#include <Random123/uniform.hpp>

#include <cstdint>

namespace DPDRot {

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
      const r123::float2 g01 = r123::boxmuller(rnd[0], rnd[1]);
      xi_par = g01.x;
      if (SHEAR) {
        const r123::float2 g23 = r123::boxmuller(rnd[2], rnd[3]);
        xi[0] = sign * g01.y;
        xi[1] = sign * g23.x;
        xi[2] = sign * g23.y;
      }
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

 private:
  r123::Philox4x32::key_type key_;
  r123::Philox4x32 philox_;
};

}    // namespace DPDRot

#endif
