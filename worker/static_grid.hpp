// The collision of moving geoms (the snake's spheres) against the static scene through a uniform
// x-y grid of the static geoms' bounding boxes, so that a sphere is tested only against the boxes
// near it, not against every box. It calls the near callback for exactly the pairs, in exactly
// the order and with exactly the argument order, that ODE 0.16's dSpaceCollide2(moving space,
// static simple space) would: results stay bit-identical (tests/worker/static_grid_test.cpp).
#pragma once

#include <ode/ode.h>

#include <array>
#include <cstdint>
#include <vector>

namespace snakebot {

class StaticGrid {
 public:
  // Snapshots the geoms of the simple space `statics` (their order, bounding boxes, category and
  // collide bits, bodies, enabled flags) into a grid of `cell_m`-metre square cells. The geoms
  // must be boxes, planes, spheres, capsules or cylinders and must not move or change after this
  // (rebuild the grid if they do); throws RuntimeFailure for another class or a nested space.
  StaticGrid(dSpaceID statics, double cell_m);

  // What dSpaceCollide2(moving, statics, data, callback) does, with `moving` a simple space of
  // plain geoms of the same sublevel as `statics` (stale bounding boxes are recomputed, as ODE
  // does).
  void collide(dSpaceID moving, void* data, dNearCallback* callback);

  // The number of static geoms snapshot.
  int size() const { return static_cast<int>(geoms_.size()); }
  // The number of cells along x and y (0 when no static geom is finite in x and y).
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }

 private:
  // What ODE's collideAABBs reads of a geom.
  struct Entry {
    dGeomID geom = nullptr;
    dBodyID body = nullptr;
    std::array<dReal, 6> aabb{};  // min x, max x, min y, max y, min z, max z, m
    unsigned long category = 0, collide = 0;
    bool enabled = false;  // ODE's GEOM_ENABLED test: enabled and not zero-sized
  };
  static Entry entry_of(dGeomID g);
  // ODE's collideAABBs(a, b) without the callback (AABBTest is 1 for every built-in class).
  static bool pair_passes(const Entry& a, const Entry& b);
  // The first and last cells covered by [lo, hi] along one axis, clamped to the grid.
  static void cell_range(double lo, double hi, double origin, double cell, int n, int& first,
                         int& last);

  dSpaceID statics_ = nullptr;
  double cell_m_ = 0;
  double origin_x_ = 0, origin_y_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<Entry> geoms_;         // in the static space's iteration order
  std::vector<int> everywhere_;      // positions of geoms not finite in x and y (planes)
  std::vector<int> cell_start_;      // cell c holds cell_items_[cell_start_[c] .. [c + 1])
  std::vector<int> cell_items_;      // positions, ascending within each cell
  std::vector<std::uint32_t> seen_;  // per static geom, the query that last collected it
  std::uint32_t query_ = 0;
  std::vector<Entry> moving_;  // scratch: the moving space's geoms, in its iteration order
  std::vector<int> found_;     // scratch: the candidates of one moving geom
};

}  // namespace snakebot
