// Unit tests of the per-type cell lists (dpdrot_cells.h) against a brute-force search:
// every pair within its type pair's range appears exactly once, through one of its
// two periodic representations, as in LAMMPS's half list with newton on.

#include "dpdrot_cells.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <tuple>
#include <vector>

using DPDRot::TypeCells;

namespace {

// owned atoms in a periodic cell spanned by a = (L, 0, 0), b = (xy, L, 0), c = (0, 0, L),
// and their ghost images within g of the box; the shift of each copy in box vectors
struct System {
  std::vector<double> x;
  std::vector<int> type, tag, owner;
  std::vector<std::array<int, 3>> shift;
  int nlocal = 0;
};

System make_system(int n, double L, double xy, double g, double colloid_fraction, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  System s;
  for (int i = 0; i < n; i++) {
    const double f[3] = {u(rng), u(rng), u(rng)};
    s.x.insert(s.x.end(), {f[0] * L + f[1] * xy, f[1] * L, f[2] * L});
    s.type.push_back(u(rng) < colloid_fraction ? 2 : 1);
    s.tag.push_back(i + 1);
    s.owner.push_back(i);
    s.shift.push_back({0, 0, 0});
  }
  s.nlocal = n;
  for (int i = 0; i < n; i++)
    for (int nx = -1; nx <= 1; nx++)
      for (int ny = -1; ny <= 1; ny++)
        for (int nz = -1; nz <= 1; nz++) {
          if (!nx && !ny && !nz) continue;
          const double r[3] = {s.x[3 * i] + nx * L + ny * xy, s.x[3 * i + 1] + ny * L,
                               s.x[3 * i + 2] + nz * L};
          // within g of the box in fractional terms (y, z) and of the tilted x extent
          const double fy = r[1] / L, fz = r[2] / L, fx = (r[0] - fy * xy) / L;
          if (fx < -g / L || fx > 1 + g / L || fy < -g / L || fy > 1 + g / L || fz < -g / L ||
              fz > 1 + g / L)
            continue;
          s.x.insert(s.x.end(), {r[0], r[1], r[2]});
          s.type.push_back(s.type[i]);
          s.tag.push_back(s.tag[i]);
          s.owner.push_back(i);
          s.shift.push_back({nx, ny, nz});
        }
  return s;
}

// a physical pair: the lower tag, the higher one, and the higher one's image shift
// relative to the lower one's
using Key = std::tuple<int, int, int, int, int>;
Key key(const System &s, int i, int j)
{
  int a = i, b = j;
  if (s.tag[a] > s.tag[b]) std::swap(a, b);
  return {s.tag[a], s.tag[b], s.shift[b][0] - s.shift[a][0], s.shift[b][1] - s.shift[a][1],
          s.shift[b][2] - s.shift[a][2]};
}

void check(const System &s, const double range[3][3], bool triclinic, double L, double xy)
{
  const int nall = static_cast<int>(s.type.size());
  std::vector<double> rsq(9, 0.0);
  for (int a = 1; a <= 2; a++)
    for (int b = 1; b <= 2; b++) rsq[a * 3 + b] = range[a][b] * range[a][b];
  TypeCells cells;
  TypeCells::Geometry geo{triclinic, {0.0, 0.0, 0.0}, {L, L, L}};
  (void) xy;
  cells.setup(2, rsq.data(), geo);
  cells.bin(s.x.data(), s.type.data(), nall);

  // brute force: every owned atom against every copy
  std::map<Key, int> expected, found;
  for (int i = 0; i < s.nlocal; i++)
    for (int j = 0; j < nall; j++) {
      if (s.owner[j] == i) continue;
      double r2 = 0.0;
      for (int d = 0; d < 3; d++) r2 += (s.x[3 * i + d] - s.x[3 * j + d]) * (s.x[3 * i + d] - s.x[3 * j + d]);
      if (r2 <= rsq[s.type[i] * 3 + s.type[j]]) expected[key(s, i, j)] = 1;
    }
  std::vector<int> out(4096);
  for (int i = 0; i < s.nlocal; i++) {
    const int n = cells.neighbors(i, s.x.data(), s.type.data(), s.tag.data(), s.nlocal,
                                  out.data(), static_cast<int>(out.size()));
    ASSERT_GE(n, 0);
    for (int k = 0; k < n; k++) {
      const int j = out[k];
      ASSERT_NE(s.owner[j], i);
      double r2 = 0.0;
      for (int d = 0; d < 3; d++) r2 += (s.x[3 * i + d] - s.x[3 * j + d]) * (s.x[3 * i + d] - s.x[3 * j + d]);
      EXPECT_LE(r2, rsq[s.type[i] * 3 + s.type[j]]);
      found[key(s, i, j)]++;
    }
  }
  EXPECT_EQ(found.size(), expected.size());
  int twice = 0, missing = 0;
  for (const auto &f : found) twice += f.second != 1;
  for (const auto &e : expected) missing += !found.count(e.first);
  EXPECT_EQ(twice, 0);
  EXPECT_EQ(missing, 0);
}

// the shipped suspension's list ranges (cutoff + skin 0.3): solvent 1.3, solvent-colloid
// 1.63, colloid-colloid 2.35
const double SUSPENSION[3][3] = {{0, 0, 0}, {0, 1.3, 1.63}, {0, 1.63, 2.35}};

}    // namespace

TEST(Cells, HalfListOrthogonalMatchesBruteForce)
{
  for (unsigned seed = 1; seed <= 3; seed++) {
    const System s = make_system(1500, 7.0, 0.0, 2.35, 0.1, seed);
    check(s, SUSPENSION, false, 7.0, 0.0);
  }
}

TEST(Cells, HalfListTriclinicRulesMatchBruteForce)
{
  // the triclinic rules on an orthogonal box and on a tilted one (Lees-Edwards)
  for (const double xy : {0.0, 2.1, -3.4}) {
    const System s = make_system(1500, 7.0, xy, 2.35, 0.1, 7);
    check(s, SUSPENSION, true, 7.0, xy);
  }
}

TEST(Cells, TypesWithoutPairsAndOneType)
{
  // colloids interact only with the solvent; then a single type
  const double no_cc[3][3] = {{0, 0, 0}, {0, 1.3, 1.63}, {0, 1.63, 0.0}};
  check(make_system(1200, 6.0, 0.0, 2.0, 0.2, 11), no_cc, false, 6.0, 0.0);
  const double one[3][3] = {{0, 0, 0}, {0, 1.3, 1.3}, {0, 1.3, 1.3}};
  check(make_system(1200, 6.0, 0.0, 1.3, 0.0, 12), one, false, 6.0, 0.0);
}

TEST(Cells, OverflowIsReported)
{
  const System s = make_system(800, 5.0, 0.0, 2.35, 0.1, 5);
  std::vector<double> rsq(9, 2.35 * 2.35);
  TypeCells cells;
  cells.setup(2, rsq.data(), TypeCells::Geometry{false, {0, 0, 0}, {5, 5, 5}});
  cells.bin(s.x.data(), s.type.data(), static_cast<int>(s.type.size()));
  int out[4];
  bool overflow = false;
  for (int i = 0; i < s.nlocal && !overflow; i++)
    overflow = cells.neighbors(i, s.x.data(), s.type.data(), s.tag.data(), s.nlocal, out, 4) < 0;
  EXPECT_TRUE(overflow);
}

// every pair of two copies (owned or ghost) within range exactly once, from either side
void check_all_copies(const System &s, const double range[3][3], bool triclinic, double L)
{
  const int nall = static_cast<int>(s.type.size());
  std::vector<double> rsq(9, 0.0);
  for (int a = 1; a <= 2; a++)
    for (int b = 1; b <= 2; b++) rsq[a * 3 + b] = range[a][b] * range[a][b];
  TypeCells cells;
  cells.setup(2, rsq.data(), TypeCells::Geometry{triclinic, {0.0, 0.0, 0.0}, {L, L, L}});
  cells.bin(s.x.data(), s.type.data(), nall);
  std::vector<int> seen(static_cast<size_t>(nall) * nall, 0);
  std::vector<int> out(8192);
  for (int i = 0; i < nall; i++) {
    const int n = cells.neighbors<true>(i, s.x.data(), s.type.data(), s.tag.data(), s.nlocal,
                                        out.data(), static_cast<int>(out.size()));
    ASSERT_GE(n, 0);
    for (int k = 0; k < n; k++) {
      const int j = out[k];
      ASSERT_NE(j, i);
      seen[static_cast<size_t>(std::min(i, j)) * nall + std::max(i, j)]++;
    }
  }
  int wrong = 0, pairs = 0;
  for (int i = 0; i < nall; i++)
    for (int j = i + 1; j < nall; j++) {
      double r2 = 0.0;
      for (int d = 0; d < 3; d++) r2 += (s.x[3 * i + d] - s.x[3 * j + d]) * (s.x[3 * i + d] - s.x[3 * j + d]);
      const int want = r2 <= rsq[s.type[i] * 3 + s.type[j]] ? 1 : 0;
      pairs += want;
      wrong += seen[static_cast<size_t>(i) * nall + j] != want;
    }
  EXPECT_GT(pairs, 0);
  EXPECT_EQ(wrong, 0);
}

TEST(Cells, AllCopiesEachPairOnce)
{
  check_all_copies(make_system(600, 6.0, 0.0, 2.7, 0.1, 21), SUSPENSION, false, 6.0);
  check_all_copies(make_system(600, 6.0, 1.7, 2.7, 0.1, 22), SUSPENSION, true, 6.0);
}
