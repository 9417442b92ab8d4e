#include "worker/static_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/base/errors.hpp"

namespace snakebot {

namespace {

// A grid of at most this many cells along an axis: a scene far larger than its cells gets
// coarser cells rather than a huge table.
constexpr int kMaxCellsPerAxis = 1024;

bool finite_in_xy(const std::array<dReal, 6>& b) {
  return std::isfinite(b[0]) && std::isfinite(b[1]) && std::isfinite(b[2]) && std::isfinite(b[3]);
}

// ODE sets GEOM_ZERO_SIZED on these classes when a size is 0, and GEOM_ENABLED then fails.
bool zero_sized(dGeomID g) {
  switch (dGeomGetClass(g)) {
    case dSphereClass:
      return dGeomSphereGetRadius(g) == 0;
    case dBoxClass: {
      dVector3 l;
      dGeomBoxGetLengths(g, l);
      return l[0] == 0 || l[1] == 0 || l[2] == 0;
    }
    case dCapsuleClass: {
      dReal r = 0, len = 0;
      dGeomCapsuleGetParams(g, &r, &len);
      return r == 0;
    }
    case dCylinderClass: {
      dReal r = 0, len = 0;
      dGeomCylinderGetParams(g, &r, &len);
      return r == 0 || len == 0;
    }
    default:
      return false;
  }
}

void require_plain_geom(dGeomID g, const char* where) {
  const int c = dGeomGetClass(g);
  if (c != dSphereClass && c != dBoxClass && c != dCapsuleClass && c != dCylinderClass &&
      c != dPlaneClass && c != dRayClass)
    throw RuntimeFailure(std::string("StaticGrid: ") + where + " holds a geom of ODE class " +
                         std::to_string(c) +
                         "; only spheres, boxes, capsules, cylinders, planes and rays");
}

}  // namespace

StaticGrid::Entry StaticGrid::entry_of(dGeomID g) {
  Entry e;
  e.geom = g;
  e.body = dGeomGetBody(g);
  dGeomGetAABB(g, e.aabb.data());
  e.category = dGeomGetCategoryBits(g);
  e.collide = dGeomGetCollideBits(g);
  e.enabled = dGeomIsEnabled(g) != 0 && !zero_sized(g);
  return e;
}

// The tests of ODE 0.16's collideAABBs (collision_space_internal.h), in its order.
bool StaticGrid::pair_passes(const Entry& a, const Entry& b) {
  if (a.body == b.body && a.body != nullptr) return false;
  if (((a.category & b.collide) || (b.category & a.collide)) == 0) return false;
  const dReal* p = a.aabb.data();
  const dReal* q = b.aabb.data();
  // Written as ODE writes it, so that a NaN bound counts as overlapping there as here.
  return !(p[0] > q[1] || p[1] < q[0] || p[2] > q[3] || p[3] < q[2] || p[4] > q[5] || p[5] < q[4]);
}

void StaticGrid::cell_range(double lo, double hi, double origin, double cell, int n, int& first,
                            int& last) {
  // floor and clamp are monotone, so two overlapping intervals get overlapping cell ranges.
  const auto cell_of = [&](double v) {
    const double c = std::floor((v - origin) / cell);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(n - 1)));
  };
  first = cell_of(lo);
  last = cell_of(hi);
}

StaticGrid::StaticGrid(dSpaceID statics, double cell_m) {
  if (dSpaceGetClass(statics) != dSimpleSpaceClass)
    throw RuntimeFailure("StaticGrid: the static space must be a simple space");
  statics_ = statics;
  if (!(cell_m > 0)) throw RuntimeFailure("StaticGrid: the cell size must be positive");
  const int n = dSpaceGetNumGeoms(statics);
  geoms_.reserve(static_cast<std::size_t>(n));
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  // dSpaceGetGeom walks the space's list in the order dxSimpleSpace::collide2 iterates it.
  for (int i = 0; i < n; ++i) {
    const dGeomID g = dSpaceGetGeom(statics, i);
    if (dGeomIsSpace(g)) throw RuntimeFailure("StaticGrid: the static space holds a space");
    require_plain_geom(g, "the static space");
    geoms_.push_back(entry_of(g));
    const auto& b = geoms_.back().aabb;
    if (!finite_in_xy(b)) {
      everywhere_.push_back(i);
      continue;
    }
    x0 = std::min(x0, static_cast<double>(b[0]));
    x1 = std::max(x1, static_cast<double>(b[1]));
    y0 = std::min(y0, static_cast<double>(b[2]));
    y1 = std::max(y1, static_cast<double>(b[3]));
  }
  seen_.assign(geoms_.size(), 0);
  if (everywhere_.size() == geoms_.size()) return;

  const double extent = std::max(x1 - x0, y1 - y0);
  cell_m_ = std::max(cell_m, extent / kMaxCellsPerAxis);
  origin_x_ = x0;
  origin_y_ = y0;
  nx_ = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell_m_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell_m_)));
  nx_ = std::min(nx_, kMaxCellsPerAxis);
  ny_ = std::min(ny_, kMaxCellsPerAxis);
  // Two passes over the finite geoms: count per cell, then fill (in ascending position).
  std::vector<int> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  const auto for_cells = [&](const Entry& e, auto&& visit) {
    int ax, bx, ay, by;
    cell_range(e.aabb[0], e.aabb[1], origin_x_, cell_m_, nx_, ax, bx);
    cell_range(e.aabb[2], e.aabb[3], origin_y_, cell_m_, ny_, ay, by);
    for (int y = ay; y <= by; ++y)
      for (int x = ax; x <= bx; ++x)
        visit(static_cast<std::size_t>(y) * nx_ + x);
  };
  for (const Entry& e : geoms_)
    if (finite_in_xy(e.aabb)) for_cells(e, [&](std::size_t c) { ++count[c + 1]; });
  cell_start_.assign(count.size(), 0);
  for (std::size_t c = 1; c < count.size(); ++c)
    cell_start_[c] = cell_start_[c - 1] + count[c];
  cell_items_.resize(static_cast<std::size_t>(cell_start_.back()));
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) {
    const Entry& e = geoms_[static_cast<std::size_t>(i)];
    if (finite_in_xy(e.aabb))
      for_cells(e, [&](std::size_t c) { cell_items_[static_cast<std::size_t>(fill[c]++)] = i; });
  }
}

void StaticGrid::collide(dSpaceID moving, void* data, dNearCallback* callback) {
  if (dSpaceGetClass(moving) != dSimpleSpaceClass || moving == statics_ ||
      dSpaceGetSublevel(moving) != dSpaceGetSublevel(statics_))
    throw RuntimeFailure(
        "StaticGrid: the moving space must be another simple space of the static space's sublevel");
  const int n = dSpaceGetNumGeoms(moving);
  moving_.clear();
  for (int i = 0; i < n; ++i) {
    const dGeomID g = dSpaceGetGeom(moving, i);
    if (dGeomIsSpace(g)) throw RuntimeFailure("StaticGrid: the moving space holds a space");
    moving_.push_back(entry_of(g));
  }
  // dSpaceCollide2 of two spaces of one sublevel loops over the one with fewer geoms and calls
  // the other's collide2, which tests only its own geoms' enabled flags.
  if (n >= size()) {
    // Static geoms outside, moving geoms inside: few static geoms, no grid needed.
    for (const Entry& s : geoms_)
      for (const Entry& m : moving_)
        if (m.enabled && pair_passes(m, s)) callback(data, m.geom, s.geom);
    return;
  }
  for (const Entry& m : moving_) {
    found_.clear();
    ++query_;
    if (query_ == 0) {
      // The stamp wrapped around: forget every old mark.
      std::fill(seen_.begin(), seen_.end(), 0);
      query_ = 1;
    }
    const auto take = [&](int i) {
      auto& mark = seen_[static_cast<std::size_t>(i)];
      if (mark == query_) return;
      mark = query_;
      found_.push_back(i);
    };
    if (!finite_in_xy(m.aabb)) {
      // A blown-up sphere (NaN or infinite bounds) is tested against everything, as ODE does.
      for (int i = 0; i < size(); ++i)
        found_.push_back(i);
    } else {
      for (int i : everywhere_)
        take(i);
      if (nx_ > 0) {
        int ax, bx, ay, by;
        cell_range(m.aabb[0], m.aabb[1], origin_x_, cell_m_, nx_, ax, bx);
        cell_range(m.aabb[2], m.aabb[3], origin_y_, cell_m_, ny_, ay, by);
        for (int y = ay; y <= by; ++y)
          for (int x = ax; x <= bx; ++x) {
            const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
            for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
              take(cell_items_[static_cast<std::size_t>(k)]);
          }
      }
      // The static space's own order.
      std::sort(found_.begin(), found_.end());
    }
    for (int i : found_) {
      const Entry& s = geoms_[static_cast<std::size_t>(i)];
      if (s.enabled && pair_passes(s, m)) callback(data, m.geom, s.geom);
    }
  }
}

}  // namespace snakebot
