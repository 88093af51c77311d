/* ----------------------------------------------------------------------
   DPD-ROT: the sweep list of fix shardlow/rot (dpdrot_sweep_list.h).
------------------------------------------------------------------------- */

#include "dpdrot_sweep_list.h"
#include "dpdrot_threads.h"

#include <algorithm>
#include <utility>

using namespace DPDRot;

void SweepList::resize(int n)
{
  for (auto *v : {&i, &j, &mode, &ci, &cj}) v->resize(n);
  for (auto *v : {&cutsq, &mu_par, &inv_mu_par, &mu_rot, &lam_ij, &inv_mi, &inv_mj, &inv_Ii,
                  &inv_Ij})
    v->resize(n);
  tag_i.resize(n);
  tag_j.resize(n);
  shear.resize(n);
  img.resize(6 * static_cast<size_t>(n));
}

/* Sort the candidates by bucket, then each bucket's by their tags, then deal them out
   with a stride: consecutive pairs of the tag order mostly share their first particle,
   and a pair update that waits for the previous one's velocities leaves the core idle.
   Only the compact candidates move; each pair's fields are written once, in sweep
   order. */
int SweepList::build(std::vector<SweepCandidate> &candidates, int64_t tag_range, int nphases,
                     int ncells, const SweepCopy *copies, const SweepTypeTables &types,
                     int nthreads)
{
  const size_t npairs = candidates.size();
  const size_t nbuckets = static_cast<size_t>(nphases) * ncells;
  sorted.resize(npairs);
  // stable, on nthreads threads: each counts its stretch of the input, the places follow
  // key by key and within a key thread by thread (the input's order), each scatters its
  // stretch; leaves begin[r] the first place of key r (range + 1 entries)
  const int n = static_cast<int>(npairs);
  auto counting_sort = [&](const std::vector<SweepCandidate> &in, std::vector<SweepCandidate> &out,
                           size_t range, std::vector<int> &begin, auto key) {
    begin.resize(range + 1);
    in_stretches(nthreads, n, [&](int t, int nt, int first, int last) {
#if defined(_OPENMP)
#pragma omp single
#endif
      slots.assign(static_cast<size_t>(nt) * range, 0);
      int *const place = slots.data() + static_cast<size_t>(t) * range;
      for (int k = first; k < last; k++) place[key(in[k])]++;
#if defined(_OPENMP)
#pragma omp barrier
#pragma omp single
#endif
      {
        int next = 0;
        for (size_t r = 0; r < range; r++) {
          begin[r] = next;
          for (int u = 0; u < nt; u++) next += std::exchange(slots[u * range + r], next);
        }
        begin[range] = next;
      }
      for (int k = first; k < last; k++) out[place[key(in[k])]++] = in[k];
    });
  };
  // Dense tags (a range of at most two per pair): two counting sorts (by the second tag,
  // then the first); else a comparison sort. Then by bucket, keeping the tag order.
  if (tag_range <= 2 * static_cast<int64_t>(npairs)) {
    counting_sort(candidates, sorted, tag_range, tag_begin,
                  [](const SweepCandidate &c) { return c.tag_j; });
    counting_sort(sorted, candidates, tag_range, tag_begin,
                  [](const SweepCandidate &c) { return c.tag_i; });
  } else {
    std::sort(candidates.begin(), candidates.end(),
              [](const SweepCandidate &a, const SweepCandidate &b) {
                return a.tag_i < b.tag_i || (a.tag_i == b.tag_i && a.tag_j < b.tag_j);
              });
  }
  counting_sort(candidates, sorted, nbuckets, bucket_begin,
                [](const SweepCandidate &c) { return c.bucket; });

  resize(static_cast<int>(npairs));
  // the items (non-empty buckets) of each phase; an item's pairs keep their bucket's places
  phase_begin.assign(nphases + 1, 0);
  item_begin.clear();
  for (size_t b = 0; b < nbuckets; b++) {
    if (b % ncells == 0) phase_begin[b / ncells] = static_cast<int>(item_begin.size());
    if (bucket_begin[b + 1] == bucket_begin[b]) continue;
    item_begin.push_back(bucket_begin[b]);
  }
  const int nitems = static_cast<int>(item_begin.size());
  phase_begin[nphases] = nitems;
  item_begin.push_back(static_cast<int>(npairs));
  if (npairs == 0) {
    uniform_env = ENV_GENERAL;
    return -1;
  }

  // the lanes evaluate one fixed envelope shared by every pair (that of the first), else
  // ENV_GENERAL (the scalar passes; also on builds without wide vectors)
  const Envelope env_first =
      types.kinds[copies[sorted[0].i].type * types.stride + copies[sorted[0].j].type].env;
  bool uniform = true;
  int bad = static_cast<int>(npairs);
  // each item's pairs written at their own places: any number of threads, one list
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static) if (nthreads > 1) \
    reduction(&& : uniform) reduction(min : bad)
#endif
  for (int w = 0; w < nitems; w++) {
    const int begin = item_begin[w], n = item_begin[w + 1] - begin;
    const SweepCandidate *const first = sorted.data() + begin;
    int k = begin;
    // dealt out with a stride (n <= STRIDE keeps the tag order)
    for (int start = 0; start < STRIDE; start++)
      for (int m = start; m < n; m += STRIDE, k++) {
        const SweepCandidate &c = first[m];
        const SweepCopy &ri = copies[c.i], &rj = copies[c.j];
        const int md = ri.type * types.stride + rj.type;
        const Kind kind = types.kinds[md];
        i[k] = c.i;
        j[k] = c.j;
        cutsq[k] = types.cutsq[md];
        tag_i[k] = c.tag_i;
        tag_j[k] = c.tag_j;
        mode[k] = md;
        shear[k] = kind.shear;
        if (kind.shear && !(ri.inv_inertia >= 0.0 && rj.inv_inertia >= 0.0)) bad = std::min(bad, k);
        const double lam = lambda_weight(ri.radius, rj.radius);
        const PairInertia m_ij = {ri.inv_mass, rj.inv_mass, kind.shear ? ri.inv_inertia : 0.0,
                                  kind.shear ? rj.inv_inertia : 0.0};
        const InertiaConstants mc = inertia_constants(m_ij, kind.shear, lam);
        mu_par[k] = mc.mu_par;
        inv_mu_par[k] = mc.inv_mu_par;
        mu_rot[k] = mc.mu_rot;
        ci[k] = ri.canonical;
        cj[k] = rj.canonical;
        lam_ij[k] = lam;
        inv_mi[k] = m_ij.inv_mi;
        inv_mj[k] = m_ij.inv_mj;
        inv_Ii[k] = m_ij.inv_Ii;
        inv_Ij[k] = m_ij.inv_Ij;
        for (int d = 0; d < 3; d++) {
          img[6 * static_cast<size_t>(k) + d] = ri.img[d];
          img[6 * static_cast<size_t>(k) + 3 + d] = rj.img[d];
        }
        uniform = uniform && kind.env == env_first;
      }
  }
  if (bad < static_cast<int>(npairs)) return bad;
  uniform_env = uniform && LANES_PAY ? env_first : ENV_GENERAL;
  return -1;
}
