/* -*- c++ -*- ----------------------------------------------------------
   DPD-ROT: half neighbor lists from one cell grid per atom type.

   LAMMPS's standard bins are half the largest pair range wide, and every atom
   searches the whole stencil of that range: in a suspension the solvent pairs
   (range 1.3) are searched over the colloid pairs' range (2.35), six times the
   volume. Here each type has its own grid, cells as wide as its own pair range
   (narrower cells cost more in rows than they save in candidates: doc/benchmarks.md),
   and an atom searches each type's grid over the range of that type pair only, the
   cells within range of the atom itself, without branches on the kept pairs.
   The result is LAMMPS's half list with newton on: each pair once among all ranks.
   - Pairs of one type, orthogonal box: the grid is commensurate with the periodic
     box (as LAMMPS's bins), the cells searched are the upper half of the stencil,
     and within the own cell the later owned atoms and the ghosts "above" (z, then
     y, then x) count, as in LAMMPS's half/bin/newton list.
   - Pairs of one type, triclinic box: the whole stencil, the owned atoms of higher
     index, and LAMMPS's tag-parity rule for ghosts (half/bin/newton/tri).
   - Pairs of two types: searched only from the type of the wider cells (the larger
     particles, fewer), over the whole stencil: every owned atom of that type finds
     each partner once, and the partner's own search never looks for it.
   No LAMMPS dependency: positions are flat rows (x, y, z per atom), owned atoms first.
------------------------------------------------------------------------- */

#ifndef DPDROT_CELLS_H
#define DPDROT_CELLS_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace DPDRot {

class TypeCells {
 public:
  struct Geometry {
    bool triclinic;            // no commensurate grid: whole stencils, tag parity
    double boxlo[3], prd[3];   // the periodic box (orthogonal grids start at boxlo)
  };

  // range_sq: (ntypes + 1)^2 squared list ranges (cutoff + skin) per type pair, 0 for
  // type pairs without interaction
  void setup(int ntypes_, const double *range_sq, const Geometry &geometry)
  {
    ntypes = ntypes_;
    stride = ntypes + 1;
    geo = geometry;
    rsq.assign(range_sq, range_sq + stride * stride);
    target_width.assign(stride, 0.0);
    for (int t = 1; t <= ntypes; t++) {
      double r = std::sqrt(rsq[t * stride + t]);
      // a type without pairs of its own: cells by its widest partner
      if (!(r > 0.0))
        for (int u = 1; u <= ntypes; u++) r = std::max(r, std::sqrt(rsq[t * stride + u]));
      target_width[t] = r;
    }
  }

  // whether atoms of type a search the pairs with type b (each type pair from one side)
  bool searches(int a, int b) const
  {
    if (!(rsq[a * stride + b] > 0.0)) return false;
    if (a == b) return true;
    const double wa = target_width[a], wb = target_width[b];
    return wa > wb || (wa == wb && a < b);
  }

  // Bins nall atoms (owned first): x flat rows, type 1..ntypes.
  void bin(const double *x, const int *type, int nall)
  {
    std::vector<double> lo(3 * stride, HUGE_VAL), hi(3 * stride, -HUGE_VAL);
    counts.assign(stride, 0);
    for (int i = 0; i < nall; i++) {
      const int t = type[i];
      counts[t]++;
      for (int d = 0; d < 3; d++) {
        lo[3 * t + d] = std::min(lo[3 * t + d], x[3 * i + d]);
        hi[3 * t + d] = std::max(hi[3 * t + d], x[3 * i + d]);
      }
    }
    grids.assign(stride, Grid());
    cell_base.assign(stride + 1, 0);
    for (int t = 1; t <= ntypes; t++) {
      Grid &g = grids[t];
      if (counts[t] > 0 && target_width[t] > 0.0) setup_grid(g, t, &lo[3 * t], &hi[3 * t]);
      cell_base[t + 1] = cell_base[t] + g.ncells();
    }
    // a counting sort by (type, cell): stable, so each cell lists its owned atoms first,
    // in index order, then its ghosts
    const int ncells_all = cell_base[stride];
    cell_start.assign(ncells_all + 1, 0);
    cell_of.resize(nall);
    for (int i = 0; i < nall; i++) {
      const int t = type[i];
      const int c = grids[t].ncells() ? cell_base[t] + grids[t].cell(x + 3 * i) : -1;
      cell_of[i] = c;
      if (c >= 0) cell_start[c + 1]++;
    }
    for (int c = 0; c < ncells_all; c++) cell_start[c + 1] += cell_start[c];
    sorted_atom.resize(cell_start[ncells_all]);
    sorted_x.resize(3 * sorted_atom.size());
    slot.resize(nall);
    std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
    for (int i = 0; i < nall; i++) {
      if (cell_of[i] < 0) continue;
      const int s = fill[cell_of[i]]++;
      sorted_atom[s] = i;
      slot[i] = s;
      for (int d = 0; d < 3; d++) sorted_x[3 * s + d] = x[3 * i + d];
    }
  }

  // The neighbors j of atom i: written to out, at most cap of them. Returns their
  // number, or -1 if more than cap. x flat rows, tag the atom IDs (triclinic boxes only),
  // nlocal the owned atoms.
  // ALL_COPIES false: i owned, the half list of LAMMPS with newton on (each pair once
  // among all ranks). ALL_COPIES true: i any copy, owned or ghost, and each pair of two
  // copies once (as LAMMPS's half list of ghosts with newton off): the upper half of the
  // stencil and, within a cell, the later copies, in any box.
  // The cells searched are those within range of i itself (not of i's cell): row by
  // row of the target grid, each row's x span cut to the sphere.
  template <bool ALL_COPIES = false, class Tag>
  int neighbors(int i, const double *x, const int *type, const Tag *tag, int nlocal, int *out,
                int cap) const
  {
    const int a = type[i];
    const double *const xi = x + 3 * i;
    const double *const xs = sorted_x.data();
    const int *const js = sorted_atom.data();
    int n = 0;
    for (int b = 1; b <= ntypes; b++) {
      if (!searches(a, b) || grids[b].ncells() == 0) continue;
      const Grid &g = grids[b];
      const double rmax = rsq[a * stride + b];
      const double r = std::sqrt(rmax);
      const bool half = a == b && (ALL_COPIES || !geo.triclinic);
      const bool tri = a == b && geo.triclinic && !ALL_COPIES;
      // i in b's grid, in cells (unclamped: i may lie outside the b atoms' extent)
      double u[3];
      int q[3];
      for (int d = 0; d < 3; d++) {
        const double cells = (xi[d] - g.origin[d]) * g.inv[d];
        u[d] = cells - g.base[d];
        q[d] = static_cast<int>(std::floor(cells)) - g.base[d];    // as bin() has it
      }
      // the distance from i to cell k along d, squared
      auto gap2 = [&](int k, int d) {
        const double s = std::max(0.0, std::max(k - u[d], u[d] - (k + 1))) * g.width[d];
        return s * s;
      };
      const int zlo = std::max(half ? q[2] : static_cast<int>(std::floor(u[2] - r * g.inv[2])), 0);
      const int zhi = std::min(static_cast<int>(std::floor(u[2] + r * g.inv[2])), g.n[2] - 1);
      const int ylo_all = std::max(static_cast<int>(std::floor(u[1] - r * g.inv[1])), 0);
      const int yhi = std::min(static_cast<int>(std::floor(u[1] + r * g.inv[1])), g.n[1] - 1);
      for (int z = zlo; z <= zhi; z++) {
        const double gz = gap2(z, 2);
        if (gz > rmax) continue;
        // the upper half: rows above i's, then the rest of i's own row
        const int ylo = (half && z == q[2]) ? std::max(q[1], 0) : ylo_all;
        for (int y = ylo; y <= yhi; y++) {
          const double yz = gz + gap2(y, 1);
          if (yz > rmax) continue;
          const double span = std::sqrt(rmax - yz) * g.inv[0];
          int xlo = std::max(static_cast<int>(std::floor(u[0] - span)), 0);
          const int xhi = std::min(static_cast<int>(std::floor(u[0] + span)), g.n[0] - 1);
          if (half && z == q[2] && y == q[1]) xlo = std::max(xlo, q[0] + 1);
          if (xlo > xhi) continue;
          const int line = cell_base[b] + (z * g.n[1] + y) * g.n[0];
          const int first = cell_start[line + xlo];
          const int last = cell_start[line + xhi + 1];
          if (n + (last - first) > cap) return -1;
          // without branches: about half the candidates are kept, at random
          for (int s = first; s < last; s++) {
            const double d0 = xi[0] - xs[3 * s], d1 = xi[1] - xs[3 * s + 1], d2 = xi[2] - xs[3 * s + 2];
            const int j = js[s];
            out[n] = j;
            n += (d0 * d0 + d1 * d1 + d2 * d2 <= rmax) & (!tri || tri_keep(i, j, x, tag, nlocal));
          }
        }
      }
      if (!half) continue;
      // the own cell: the atoms after i (owned ones of higher index, then ghosts), a
      // ghost only if it lies above i (every later copy for ALL_COPIES)
      const int last = cell_start[cell_of[i] + 1];
      if (n + (last - slot[i] - 1) > cap) return -1;
      for (int s = slot[i] + 1; s < last; s++) {
        const double *xj = xs + 3 * s;
        const int j = js[s];
        const bool below = !ALL_COPIES && j >= nlocal &&
            (xj[2] < xi[2] || (xj[2] == xi[2] && (xj[1] < xi[1] || (xj[1] == xi[1] && xj[0] < xi[0]))));
        const double d0 = xi[0] - xj[0], d1 = xi[1] - xj[1], d2 = xi[2] - xj[2];
        out[n] = j;
        n += (d0 * d0 + d1 * d1 + d2 * d2 <= rmax) & !below;
      }
    }
    return n;
  }

  size_t memory_bytes() const
  {
    return sizeof(int) * (cell_start.capacity() + cell_of.capacity() + sorted_atom.capacity() +
                          slot.capacity()) +
        sizeof(double) * sorted_x.capacity();
  }

 private:
  struct Grid {
    double origin[3] = {0.0, 0.0, 0.0}, inv[3] = {0.0, 0.0, 0.0}, width[3] = {0.0, 0.0, 0.0};
    int base[3] = {0, 0, 0};    // global index of the first cell along each dimension
    int n[3] = {0, 0, 0};
    int ncells() const { return n[0] * n[1] * n[2]; }
    int cell(const double *r) const
    {
      int q[3];
      for (int d = 0; d < 3; d++) {
        const int k = static_cast<int>(std::floor((r[d] - origin[d]) * inv[d])) - base[d];
        q[d] = std::min(n[d] - 1, std::max(0, k));
      }
      return (q[2] * n[1] + q[1]) * n[0] + q[0];
    }
  };
  int ntypes = 0, stride = 1;
  Geometry geo{};
  std::vector<double> rsq, target_width;
  std::vector<int> counts;
  std::vector<Grid> grids;
  std::vector<int> cell_base;    // first cell of each type in the joint cell numbering
  std::vector<int> cell_start;   // cell c holds sorted slots [cell_start[c], cell_start[c+1])
  std::vector<int> cell_of, sorted_atom, slot;
  std::vector<double> sorted_x;

  // cells of about the target width; on an orthogonal box exactly prd / k wide from
  // boxlo, so that periodic images sit at a whole number of cells (the half stencil's
  // premise); at most about 8 cells per atom of the type
  void setup_grid(Grid &g, int t, const double *lo, const double *hi) const
  {
    double width = target_width[t];
    for (;;) {
      for (int d = 0; d < 3; d++) {
        if (geo.triclinic) {
          g.width[d] = width;
          g.origin[d] = lo[d];
        } else {
          const int per_box = std::max(1, static_cast<int>(geo.prd[d] / width));
          g.width[d] = geo.prd[d] / per_box;
          g.origin[d] = geo.boxlo[d];
        }
        g.inv[d] = 1.0 / g.width[d];
        g.base[d] = static_cast<int>(std::floor((lo[d] - g.origin[d]) * g.inv[d]));
        const int top = static_cast<int>(std::floor((hi[d] - g.origin[d]) * g.inv[d]));
        g.n[d] = top - g.base[d] + 1;
      }
      const double cells = static_cast<double>(g.n[0]) * g.n[1] * g.n[2];
      if (cells <= 8.0 * counts[t] + 4096.0) return;
      width *= 1.25;
    }
  }

  // LAMMPS's half/bin/newton/tri rule: owned pairs once by index; an owned-ghost pair
  // on the side the tag parity picks (an atom and its own image by coordinates)
  template <class Tag>
  static bool tri_keep(int i, int j, const double *x, const Tag *tag, int nlocal)
  {
    if (j <= i) return false;
    if (j < nlocal) return true;
    const int64_t ti = tag[i], tj = tag[j];
    if (ti > tj) return (ti + tj) % 2 != 0;
    if (ti < tj) return (ti + tj) % 2 != 1;
    constexpr double delta = 0.01;
    const double *xi = x + 3 * i, *xj = x + 3 * j;
    if (std::fabs(xj[2] - xi[2]) > delta) return xj[2] >= xi[2];
    if (std::fabs(xj[1] - xi[1]) > delta) return xj[1] >= xi[1];
    return xj[0] >= xi[0];
  }
};

}    // namespace DPDRot

#endif
