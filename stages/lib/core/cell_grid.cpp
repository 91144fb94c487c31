#include "core/cell_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry.h"

namespace core {

namespace {
// Number of cells of width >= min_width that fit in length.
int cells_along(double length, double min_width) {
  int n = std::max(1, static_cast<int>(std::floor(length / min_width)));
  while (n > 1 && length / n < min_width) --n;
  return n;
}
}  // namespace

CellGrid::CellGrid(const GridConfig& c) : z0_(c.z0), periodic_z_(c.periodic_z) {
  for (int axis = 0; axis < 2; ++axis) {
    len_[axis] = component(c.box, axis);
    n_[axis] = cells_along(len_[axis], c.d);
    w_[axis] = len_[axis] / n_[axis];
  }
  if (periodic_z_) {
    len_[2] = c.box.z;
    n_[2] = cells_along(len_[2], c.d);
    w_[2] = len_[2] / n_[2];
  } else {
    len_[2] = c.z_top - z0_;
    const double h = std::max(c.d, c.min_height);
    if (c.max_cells > 0) {
      // The dilute gas high above the bed needs no fine layers: cap their number so that the
      // grid holds about max_cells cells (memory), keeping at least 3 layers.
      const long layers = std::max(3L, c.max_cells / (static_cast<long>(n_[0]) * n_[1]));
      len_[2] = std::min(len_[2], static_cast<double>(layers) * h);
    }
    n_[2] = cells_along(len_[2], h);
    w_[2] = len_[2] / n_[2];
  }
  if (n_[0] < 3 || n_[1] < 3 || (periodic_z_ && n_[2] < 3))
    throw std::invalid_argument("the periodic box must be at least 3 diameters wide");
  // Pigeonhole: split the cell into m_x m_y m_z boxes whose diagonal is below d; each holds at
  // most one centre of non-overlapping spheres.
  const auto parts = [&](double w) {
    return std::max(1, static_cast<int>(std::ceil(w / (0.55 * c.d))));
  };
  const int mx = parts(w_[0]), my = parts(w_[1]);
  const double hx = w_[0] / mx, hy = w_[1] / my;
  const double hz_max = std::sqrt(std::max(0.0, 0.95 * c.d * c.d - hx * hx - hy * hy));
  const int mz = hz_max > 0 ? static_cast<int>(std::floor(w_[2] / hz_max)) + 1 : 1 << 20;
  cap_ = std::clamp(mx * my * mz, 1, 64);
  count_.assign(static_cast<std::size_t>(cells()), 0);
  if (n_[0] > 32000 || n_[1] > 32000 || n_[2] > 32000)
    throw std::invalid_argument("the cell grid is too large (more than 32000 cells along an axis)");
  coord_.resize(static_cast<std::size_t>(cells()));
  for (int z = 0; z < n_[2]; ++z)
    for (int y = 0; y < n_[1]; ++y)
      for (int x = 0; x < n_[0]; ++x) {
        const auto inside = [](int k, int n) { return k >= 1 && k <= n - 2; };
        const bool in = inside(x, n_[0]) && inside(y, n_[1]) && inside(z, n_[2]);
        coord_[index(x, y, z)] = {static_cast<std::int16_t>(x), static_cast<std::int16_t>(y),
                                  static_cast<std::int16_t>(z), static_cast<std::int16_t>(in)};
      }
  int q = 0;
  int f[3][2] = {};
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int off = (dz * n_[1] + dy) * n_[0] + dx;
        stencil_[q++] = off;
        const int d[3] = {dx, dy, dz};
        for (int axis = 0; axis < 3; ++axis)
          if (d[axis] != 0) face_[axis][d[axis] > 0][f[axis][d[axis] > 0]++] = off;
      }
  members_.assign(static_cast<std::size_t>(cells()) * cap_, 0);
  build_search_tables();
  for (int code = 0; code < 27; ++code) {
    shift_[code] = {(code % 3 - 1) * len_[0], (code / 3 % 3 - 1) * len_[1],
                    (code / 9 - 1) * len_[2]};
    shift4_[code][0] = shift_[code].x;
    shift4_[code][1] = shift_[code].y;
    shift4_[code][2] = shift_[code].z;
  }
}

namespace {
// The neighbouring coordinates of coordinate k along an axis of n cells, for a search that may
// wrap or leave the grid: all of k-1, k, k+1 (side = 0) or only k+side, the new face after a
// move by side. Each as its term of the cell index relative to k's (coordinate change x
// stride) and the sign of its image shift (-1, 0, +1: the position is shifted by sign x
// length); coordinates off a non-periodic axis are left out.
struct AxisRun {
  int n = 0;
  int term[3] = {};
  int sign[3] = {};
};
AxisRun axis_run(int k, int n, int stride, bool periodic, int side) {
  AxisRun run;
  for (int d = side == 0 ? -1 : side; d <= (side == 0 ? 1 : side); ++d) {
    int x = k + d, sign = 0;
    if (x < 0 || x >= n) {
      if (!periodic) continue;
      sign = x < 0 ? -1 : 1;
      x -= sign * n;
    }
    run.term[run.n] = (x - k) * stride;
    run.sign[run.n++] = sign;
  }
  return run;
}
}  // namespace

// Each edge class's walks, from a coordinate of that class along each axis (the first, one
// between, the last): z outermost, then y, then x, as for_each_searched_cell promises.
void CellGrid::build_search_tables() {
  const int stride[3] = {1, n_[0], n_[0] * n_[1]};
  tables_.assign(27, {});
  for (int cls = 0; cls < 27; ++cls) {
    const int c[3] = {cls % 3, cls / 3 % 3, cls / 9};
    int k[3];
    bool exists = true;
    for (int axis = 0; axis < 3; ++axis) {
      k[axis] = c[axis] == 0 ? 0 : c[axis] == 2 ? n_[axis] - 1 : 1;
      exists = exists && edge_class(axis, k[axis]) == c[axis];
    }
    if (!exists) continue;  // e.g. no coordinate between the first and the last of 2 cells
    for (int kind = 0; kind < 7; ++kind) {
      const int face_axis = kind == 0 ? -1 : (kind - 1) / 2;
      const int face_side = kind == 0 ? 0 : (kind - 1) % 2 == 0 ? -1 : 1;
      AxisRun run[3];
      for (int axis = 0; axis < 3; ++axis)
        run[axis] = axis_run(k[axis], n_[axis], stride[axis], periodic(axis),
                             axis == face_axis ? face_side : 0);
      SearchTable& t = tables_[cls][kind];
      for (int iz = 0; iz < run[2].n; ++iz)
        for (int iy = 0; iy < run[1].n; ++iy)
          for (int ix = 0; ix < run[0].n; ++ix) {
            t.offset[t.n] = run[2].term[iz] + run[1].term[iy] + run[0].term[ix];
            t.code[t.n++] = static_cast<std::uint8_t>(kNoShift + run[0].sign[ix] +
                                                      3 * run[1].sign[iy] + 9 * run[2].sign[iz]);
          }
    }
  }
}

void CellGrid::reset_slots(int slots) {
  where_.assign(slots, 0);
  clear();
}

void CellGrid::clear() {
  std::fill(count_.begin(), count_.end(), 0);
  spill_.clear();
}

void CellGrid::insert(int slot, int cell) {
  const int m = count_[cell]++;
  where_[slot] = m;
  if (m < cap_)
    members_[cell * cap_ + m] = slot;
  else
    spill_[cell].push_back(slot);
}

void CellGrid::remove(int slot, int cell) {
  const int last_index = --count_[cell];
  const int m = where_[slot];
  int last;
  if (last_index >= cap_) {
    auto& extra = spill_[cell];
    last = extra.back();
    extra.pop_back();
    if (extra.empty()) spill_.erase(cell);
  } else {
    last = members_[cell * cap_ + last_index];
  }
  if (last == slot) return;
  where_[last] = m;
  if (m < cap_)
    members_[cell * cap_ + m] = last;
  else
    spill_[cell][m - cap_] = last;
}

std::size_t CellGrid::bytes() const {
  return (members_.capacity() + count_.capacity() + where_.capacity()) * sizeof(int) +
         tables_.capacity() * sizeof(tables_[0]);
}

int CellGrid::cell_of(const Vec3& r) const {
  const auto index1 = [](double x, double lo, double w, int n) {
    const int c = static_cast<int>(std::floor((x - lo) / w));
    return std::clamp(c, 0, n - 1);
  };
  return index(index1(r.x, 0, w_[0], n_[0]), index1(r.y, 0, w_[1], n_[1]),
               index1(r.z, periodic_z_ ? 0 : z0_, w_[2], n_[2]));
}

int CellGrid::neighbour(int cell, int axis, int side, double& shift) const {
  auto k = coords(cell);
  k[axis] += side;
  shift = 0;
  if (periodic(axis)) shift = -wrap_shift(k[axis], axis);
  return index(k[0], k[1], k[2]);
}

}  // namespace core
