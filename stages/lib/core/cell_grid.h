// The cell grid of the engine: geometry (cells of width >= d, periodic in x and y, and in z in
// the box; in the Leidenfrost column z starts at the floor's lowest point and the top layer is
// open-ended) and cell membership.
//
// Cells are at least one diameter wide, so two spheres can only touch while they sit in the
// same or in neighbouring cells: a particle's candidates are those of its 27-cell stencil, and
// after a crossing only the 9 cells of the new leading face are new to it.
//
// Membership is kept as a fixed block of slots per cell (see below), so that gathering the
// candidates of 27 cells is 27 short copies with no branch per candidate.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "core/geometry.h"
#include "core/vec3.h"

namespace core {

struct GridConfig {
  Vec3 box{1, 1, 1};  // periodic lengths in x, y (and z when periodic_z)
  bool periodic_z = false;
  double d = 1;
  double z0 = 0;          // bottom of the grid (column)
  double z_top = 0;       // top of the grid (column); the layer below it is open-ended
  double min_height = 1;  // minimum layer height (column)
  long max_cells = 0;     // column: about this many cells at most (0: no limit); the layers above
                          // then belong to the open-ended top layer
};

class CellGrid {
 public:
  CellGrid() = default;
  // Throws std::invalid_argument when a periodic axis holds fewer than 3 cells.
  explicit CellGrid(const GridConfig& c);

  int cells() const { return n_[0] * n_[1] * n_[2]; }
  int n(int axis) const { return n_[axis]; }
  double width(int axis) const { return w_[axis]; }
  double length(int axis) const { return len_[axis]; }
  bool periodic(int axis) const { return axis < 2 || periodic_z_; }
  bool bottom_layer(int cell) const { return cell < n_[0] * n_[1]; }

  int cell_of(const Vec3& r) const;
  std::array<int, 3> coords(int cell) const {
    const auto& c = coord_[cell];
    return {c[0], c[1], c[2]};
  }
  // A cell whose whole stencil lies inside the grid with no periodic wrap: its neighbours are
  // cell + stencil_offset(q) (q = 0..26, the order of for_each_searched_cell), all unshifted, and
  // after a move along axis by side the new face is cell + face_offset(axis, side, q), q < 9.
  bool interior(int cell) const { return coord_[cell][3] != 0; }
  int stencil_offset(int q) const { return stencil_[q]; }
  int face_offset(int axis, int side, int q) const { return face_[axis][side > 0][q]; }
  int index(int x, int y, int z) const { return (z * n_[1] + y) * n_[0] + x; }
  // Faces [lo, hi) of cell coordinate k along axis; the column's outer layers are open.
  double lower_face(int axis, int k) const {
    if (axis < 2 || periodic_z_) return k * w_[axis];
    return k == 0 ? -kNever : z0_ + k * w_[2];
  }
  double upper_face(int axis, int k) const {
    if (axis < 2 || periodic_z_) return (k + 1) * w_[axis];
    return k == n_[2] - 1 ? kNever : z0_ + (k + 1) * w_[2];
  }

  // The cell next to `cell` along axis by side (+-1), with the shift that its coordinates
  // take when the move wraps a periodic face (the particle's position changes by shift).
  int neighbour(int cell, int axis, int side, double& shift) const;

  // f(cell, code): the cells a search visits, z outermost, then y, then x, each from -1 to
  // +1: the 27-cell stencil of `cell` (side = 0), or the 9 cells of the new face after a move
  // along `axis` by `side` (+-1); the column's missing layers are skipped. `code` names the
  // cell's image shift (image_shift(code): the vector to add to a position in that cell to
  // get its image next to `cell`). With 3 cells along an axis the same cell appears twice
  // with different images, as it must: both images are within reach.
  template <class F>
  void for_each_searched_cell(int cell, int axis, int side, F&& f) const {
    const SearchTable& t = search_table(cell, axis, side);
    for (int q = 0; q < t.n; ++q) f(cell + t.offset[q], t.code[q]);
  }
  // The same walk as a table: which cells a search visits, relative to `cell`, depends only on
  // whether each coordinate is the first, the last or one between (its edge class), so the 27
  // classes' walks are built once and a search of an edge cell is a loop over a short table.
  struct SearchTable {
    int n = 0;
    int offset[27] = {};         // searched cell - cell
    std::uint8_t code[27] = {};  // its image shift
  };
  const SearchTable& search_table(int cell, int axis, int side) const {
    const auto& c = coord_[cell];
    const int kind = axis < 0 ? 0 : 1 + 2 * axis + (side > 0);
    return tables_[edge_class(0, c[0]) + 3 * edge_class(1, c[1]) + 9 * edge_class(2, c[2])][kind];
  }
  // The image shift of code kNoShift + sx + 3 sy + 9 sz: (sx Lx, sy Ly, sz Lz).
  static constexpr int kNoShift = 13;
  const Vec3& image_shift(int code) const { return shift_[code]; }
  // The shifts, 4 doubles per code (x, y, z, 0), for loads of whole vectors.
  const double* image_shifts4() const { return shift4_[0]; }
  // Membership: each cell holds its slots in a fixed-size block (the most centres a cell of its
  // size can hold without overlap, so the block never overflows in a valid state); a cell
  // that holds more (overlapping test states, the open top layer) keeps the rest in a spill
  // list. Removal moves the cell's last slot into the gap.
  void reset_slots(int slots);
  void clear();
  void insert(int slot, int cell);
  void remove(int slot, int cell);
  int count(int cell) const { return count_[cell]; }
  int capacity() const { return cap_; }
  template <class F>
  void for_each_member(int cell, F&& f) const {
    const int n = count_[cell], inline_n = std::min(n, cap_);
    for (int m = 0; m < inline_n; ++m) f(members_[cell * cap_ + m]);
    if (n > cap_)
      for (const int s : spill_.at(cell)) f(s);
  }
  const int* member_blocks() const { return members_.data(); }
  const int* counts() const { return count_.data(); }
  std::size_t bytes() const;

 private:
  void build_search_tables();
  int edge_class(int axis, int k) const { return k == 0 ? 0 : k == n_[axis] - 1 ? 2 : 1; }
  // Wraps a periodic cell coordinate into [0, n) and returns the image shift of that cell.
  double wrap_shift(int& k, int axis) const {
    if (k < 0) {
      k += n_[axis];
      return -len_[axis];
    }
    if (k >= n_[axis]) {
      k -= n_[axis];
      return len_[axis];
    }
    return 0;
  }

  int n_[3] = {1, 1, 1};
  double w_[3] = {1, 1, 1};
  double len_[3] = {1, 1, 1};
  double z0_ = 0;
  bool periodic_z_ = false;
  int cap_ = 8;
  std::vector<std::array<std::int16_t, 4>> coord_;  // x, y, z of each cell, interior flag
  int stencil_[27] = {};
  std::vector<std::array<SearchTable, 7>> tables_;  // by edge class, then search kind
  Vec3 shift_[27];
  alignas(32) double shift4_[27][4] = {};
  int face_[3][2][9] = {};
  std::vector<int> members_;               // cap_ per cell
  std::vector<int> count_;                 // slots in each cell
  std::vector<int> where_;                 // where_[slot]: its index in its cell
  std::map<int, std::vector<int>> spill_;  // members beyond cap_, by cell
};

}  // namespace core
