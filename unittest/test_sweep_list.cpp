// The sweep list of fix shardlow/rot (dpdrot_sweep_list.h): phases -> work items -> pairs
// from candidates with buckets, against an independent transcription of its order (a
// stable sort by bucket, then tags, dealt out with the stride), and the fields of every
// pair against the copies they come from.

#include "dpdrot_sweep_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

using namespace DPDRot;

namespace {
struct Scene {
  std::vector<SweepCopy> copies;
  std::vector<SweepCandidate> candidates;
  std::vector<Kind> kinds;
  std::vector<double> cutsq;
  int nphases = 8, ncells = 27;
};

// ntags atoms with two copies each (the second an image), two types (1-1 pairs without
// shear); candidates between random copies in random buckets
Scene scene(int ntags, int npairs, unsigned seed, bool tags_sparse = false)
{
  Scene s;
  std::mt19937 rng(seed);
  const int stride = 3;
  s.kinds.assign(stride * stride, Kind{});
  s.cutsq.assign(stride * stride, 0.0);
  for (int a = 1; a <= 2; a++)
    for (int b = 1; b <= 2; b++) {
      Kind k;
      k.env = ENV_QUARTER;
      k.shear = !(a == 1 && b == 1);
      s.kinds[a * stride + b] = k;
      s.cutsq[a * stride + b] = 1.0 + a + b;
    }
  // copy t + ntags * image: canonical copies [0, ntags) first, then their images
  for (int image = 0; image < 2; image++)
    for (int t = 0; t < ntags; t++) {
      SweepCopy c;
      c.type = t % 5 == 0 ? 2 : 1;
      c.radius = c.type == 2 ? 0.98 : 0.27;
      c.inv_mass = c.type == 2 ? 1.0 / 11.8 : 1.0;
      c.inv_inertia = c.inv_mass / (0.4 * c.radius * c.radius);
      c.canonical = t;
      for (int d = 0; d < 3; d++) c.img[d] = image ? static_cast<int8_t>(d - 1) : 0;
      s.copies.push_back(c);
    }
  const int64_t scale = tags_sparse ? 1000003 : 1;
  std::uniform_int_distribution<int> atom(0, ntags - 1), copy(0, 1),
      bucket(0, s.nphases * s.ncells - 1);
  for (int p = 0; p < npairs; p++) {
    int a = atom(rng), b = atom(rng);
    while (b == a) b = atom(rng);
    if (a > b) std::swap(a, b);
    const int i = a + ntags * copy(rng), j = b + ntags * copy(rng);
    s.candidates.push_back({(a + 1) * scale, (b + 1) * scale, i, j, bucket(rng)});
  }
  return s;
}

// the order of the sweep, transcribed: stable by (bucket, tag_i, tag_j), then each
// bucket's run dealt out with the stride
std::vector<SweepCandidate> reference_order(std::vector<SweepCandidate> c, int stride)
{
  std::stable_sort(c.begin(), c.end(), [](const SweepCandidate &a, const SweepCandidate &b) {
    if (a.bucket != b.bucket) return a.bucket < b.bucket;
    if (a.tag_i != b.tag_i) return a.tag_i < b.tag_i;
    return a.tag_j < b.tag_j;
  });
  std::vector<SweepCandidate> out;
  for (size_t begin = 0; begin < c.size();) {
    size_t end = begin;
    while (end < c.size() && c[end].bucket == c[begin].bucket) end++;
    for (int start = 0; start < stride; start++)
      for (size_t m = begin + start; m < end; m += stride) out.push_back(c[m]);
    begin = end;
  }
  return out;
}

void check(const Scene &s0, bool tags_sparse)
{
  Scene s = s0;
  const int64_t tag_range = tags_sparse ? 1000003LL * 2000 : 2001;
  SweepList list;
  const SweepTypeTables types = {s.kinds.data(), s.cutsq.data(), 3};
  ASSERT_EQ(list.build(s.candidates, tag_range, s.nphases, s.ncells, s.copies.data(), types), -1);
  const std::vector<SweepCandidate> ref = reference_order(s0.candidates, SweepList::STRIDE);
  ASSERT_EQ(list.npairs(), static_cast<int>(ref.size()));
  ASSERT_EQ(list.nphases(), s.nphases);
  // phases -> items -> pairs: items are the non-empty buckets of their phase, in order
  std::set<int> seen_buckets;
  for (int c = 0; c < s.nphases; c++)
    for (int w = list.phase_begin[c]; w < list.phase_begin[c + 1]; w++) {
      ASSERT_LT(list.item_begin[w], list.item_begin[w + 1]);
      const int bucket = ref[list.item_begin[w]].bucket;
      EXPECT_EQ(bucket / s.ncells, c);
      EXPECT_TRUE(seen_buckets.insert(bucket).second);
      for (int k = list.item_begin[w]; k < list.item_begin[w + 1]; k++)
        EXPECT_EQ(ref[k].bucket, bucket);
    }
  EXPECT_EQ(list.item_begin.back(), list.npairs());
  for (int k = 0; k < list.npairs(); k++) {
    const SweepCandidate &r = ref[k];
    const SweepCopy &ci = s.copies[r.i], &cj = s.copies[r.j];
    const int mode = ci.type * 3 + cj.type;
    ASSERT_EQ(list.tag_i[k], r.tag_i) << k;
    ASSERT_EQ(list.tag_j[k], r.tag_j) << k;
    EXPECT_EQ(list.i[k], r.i);
    EXPECT_EQ(list.j[k], r.j);
    EXPECT_EQ(list.mode[k], mode);
    EXPECT_EQ(list.cutsq[k], s.cutsq[mode]);
    EXPECT_EQ(list.shear[k], s.kinds[mode].shear);
    EXPECT_EQ(list.ci[k], ci.canonical);
    EXPECT_EQ(list.cj[k], cj.canonical);
    EXPECT_EQ(list.lam_ij[k], lambda_weight(ci.radius, cj.radius));
    EXPECT_EQ(list.inv_mi[k], ci.inv_mass);
    EXPECT_EQ(list.inv_Ij[k], s.kinds[mode].shear ? cj.inv_inertia : 0.0);
    const InertiaConstants m = inertia_constants(
        {ci.inv_mass, cj.inv_mass, list.inv_Ii[k], list.inv_Ij[k]}, list.shear[k], list.lam_ij[k]);
    EXPECT_EQ(list.mu_par[k], m.mu_par);
    EXPECT_EQ(list.mu_rot[k], m.mu_rot);
    for (int d = 0; d < 3; d++) {
      EXPECT_EQ(list.img[6 * k + d], ci.img[d]);
      EXPECT_EQ(list.img[6 * k + 3 + d], cj.img[d]);
    }
  }
  EXPECT_EQ(list.uniform_env, LANES_PAY ? ENV_QUARTER : ENV_GENERAL);
}
}    // namespace

TEST(SweepList, OrderAndFieldsDenseTags) { check(scene(2000, 20000, 3), false); }

TEST(SweepList, OrderAndFieldsSparseTags) { check(scene(2000, 3000, 4, true), true); }

// a rebuild with fewer pairs leaves no trace of the last one
TEST(SweepList, RebuildReplaces)
{
  SweepList list;
  Scene big = scene(2000, 20000, 5), small = scene(300, 900, 6);
  const SweepTypeTables types = {big.kinds.data(), big.cutsq.data(), 3};
  list.build(big.candidates, 2001, big.nphases, big.ncells, big.copies.data(), types);
  ASSERT_EQ(list.build(small.candidates, 2001, small.nphases, small.ncells, small.copies.data(),
                       types), -1);
  EXPECT_EQ(list.npairs(), 900);
  EXPECT_EQ(list.item_begin.back(), 900);
}

// a pair with shear friction and an atom of zero radius is reported, not swept
TEST(SweepList, ZeroRadiusShearPairReported)
{
  Scene s = scene(50, 200, 7);
  for (SweepCopy &c : s.copies) c.inv_inertia = -1.0;
  const SweepTypeTables types = {s.kinds.data(), s.cutsq.data(), 3};
  SweepList list;
  const int bad = list.build(s.candidates, 51, s.nphases, s.ncells, s.copies.data(), types);
  ASSERT_GE(bad, 0);
  EXPECT_TRUE(list.shear[bad]);
}
