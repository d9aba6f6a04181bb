#include "cf/common/planning/path_planner.hpp"

#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace cf {
namespace {

using Poly = std::vector<Vec2>;

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double signed_area(const Poly& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

bool inside(const Poly& poly, const Vec2& q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double segment_segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segments_cross(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d), point_segment_distance(c, a, b),
                   point_segment_distance(d, a, b)});
}

// Ear clipping of a simple polygon (counter-clockwise): the triangles' corner indices.
std::vector<std::array<std::size_t, 3>> triangulate(const Poly& p) {
  std::vector<std::size_t> idx(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) idx[i] = i;
  std::vector<std::array<std::size_t, 3>> out;
  std::size_t guard = 0;
  while (idx.size() > 3 && guard++ < 10 * p.size() * p.size()) {
    bool clipped = false;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t i0 = idx[(k + idx.size() - 1) % idx.size()], i1 = idx[k], i2 = idx[(k + 1) % idx.size()];
      if (cross(p[i1] - p[i0], p[i2] - p[i1]) <= 1e-12) continue;  // reflex corner
      bool empty = true;
      for (const std::size_t j : idx) {
        if (j == i0 || j == i1 || j == i2) continue;
        const Vec2& q = p[j];
        if (cross(p[i1] - p[i0], q - p[i0]) >= 0 && cross(p[i2] - p[i1], q - p[i1]) >= 0 &&
            cross(p[i0] - p[i2], q - p[i2]) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({i0, i1, i2});
      idx.erase(idx.begin() + static_cast<long>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;  // not simple: what is left stays one piece (its convex hull is still safe)
  }
  if (idx.size() >= 3) {
    for (std::size_t k = 1; k + 1 < idx.size(); ++k) out.push_back({idx[0], idx[k], idx[k + 1]});
  }
  return out;
}

std::shared_ptr<fcl::Convexd> prism(const Vec2& a, const Vec2& b, const Vec2& c, double floor, double ceiling) {
  auto v = std::make_shared<std::vector<fcl::Vector3d>>(std::vector<fcl::Vector3d>{{a.x(), a.y(), floor},
                                                                                   {b.x(), b.y(), floor},
                                                                                   {c.x(), c.y(), floor},
                                                                                   {a.x(), a.y(), ceiling},
                                                                                   {b.x(), b.y(), ceiling},
                                                                                   {c.x(), c.y(), ceiling}});
  auto f = std::make_shared<std::vector<int>>(
      std::vector<int>{3, 0, 2, 1, 3, 3, 4, 5, 4, 0, 1, 4, 3, 4, 1, 2, 5, 4, 4, 2, 0, 3, 5});
  return std::make_shared<fcl::Convexd>(v, 5, f);
}

// A polygon's corners pushed `d` out of it (in, for d < 0), along each corner's bisector.
Poly offset_corners(const Poly& ccw, double d) {
  Poly out;
  const std::size_t n = ccw.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = ccw[(i + n - 1) % n];
    const Vec2& p = ccw[i];
    const Vec2& next = ccw[(i + 1) % n];
    const Vec2 e1 = (p - prev).normalized(), e2 = (next - p).normalized();
    const Vec2 n1(e1.y(), -e1.x()), n2(e2.y(), -e2.x());  // outward normals of a counter-clockwise ring
    Vec2 bis = n1 + n2;
    if (bis.norm() < 1e-9) bis = n1;
    bis.normalize();
    const double c = std::max(0.3, bis.dot(n1));
    out.push_back(p + bis * (d / c));
  }
  return out;
}

}  // namespace

struct AirspaceMap::Impl {
  double margin = 3.0;
  struct Zone {
    Poly ring;  // counter-clockwise
    double floor = 0, ceiling = 1e9;
    std::vector<std::shared_ptr<fcl::Convexd>> pieces;
  };
  std::vector<Zone> zones;
  Poly fence;  // counter-clockwise; empty: none
  std::vector<Vec2> corners;

  bool fence_ok(const Vec2& a, const Vec2& b) const {
    if (fence.empty()) return true;
    if (!inside(fence, a) || !inside(fence, b)) return false;
    for (std::size_t i = 0; i < fence.size(); ++i) {
      if (segment_segment_distance(a, b, fence[i], fence[(i + 1) % fence.size()]) < margin) return false;
    }
    return true;
  }

  bool zones_ok(const Vec3& a, const Vec3& b) const {
    const Vec3 d = b - a;
    const double len = d.norm();
    const fcl::Capsuled capsule(margin, std::max(len, 1e-6));
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = 0.5 * (a + b);
    if (len > 1e-9) tf.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d / len).toRotationMatrix();
    fcl::CollisionRequestd request;
    for (const auto& z : zones) {
      for (const auto& piece : z.pieces) {
        fcl::CollisionResultd result;
        if (fcl::collide(&capsule, tf, piece.get(), fcl::Transform3d::Identity(), request, result) > 0) return false;
      }
    }
    return true;
  }
};

AirspaceMap::AirspaceMap(const MapSpec& map, const PathPlannerSettings& settings) : impl_(std::make_unique<Impl>()) {
  impl_->margin = settings.margin;
  for (const auto& z : map.no_fly_zones) {
    Impl::Zone zone;
    for (const auto& p : z.polygon) zone.ring.push_back(p.head<2>());
    if (zone.ring.size() < 3) continue;
    if (signed_area(zone.ring) < 0) std::reverse(zone.ring.begin(), zone.ring.end());
    zone.floor = z.floor;
    zone.ceiling = std::min(z.ceiling, 1e5);
    for (const auto& t : triangulate(zone.ring)) {
      zone.pieces.push_back(prism(zone.ring[t[0]], zone.ring[t[1]], zone.ring[t[2]], zone.floor, zone.ceiling));
    }
    // Graph corners a little beyond the margin, so that an edge between two of them passes the check.
    for (const auto& c : offset_corners(zone.ring, settings.margin * 1.25 + 0.1)) impl_->corners.push_back(c);
    impl_->zones.push_back(std::move(zone));
  }
  for (const auto& p : map.geofence) impl_->fence.push_back(p.head<2>());
  if (impl_->fence.size() >= 3) {
    if (signed_area(impl_->fence) < 0) std::reverse(impl_->fence.begin(), impl_->fence.end());
    for (const auto& c : offset_corners(impl_->fence, -(settings.margin * 1.25 + 0.1))) impl_->corners.push_back(c);
  } else {
    impl_->fence.clear();
  }
}

AirspaceMap::~AirspaceMap() = default;
AirspaceMap::AirspaceMap(AirspaceMap&&) noexcept = default;
AirspaceMap& AirspaceMap::operator=(AirspaceMap&&) noexcept = default;

bool AirspaceMap::segment_is_free(const Vec3& a, const Vec3& b) const {
  return impl_->fence_ok(a.head<2>(), b.head<2>()) && impl_->zones_ok(a, b);
}

bool AirspaceMap::point_is_free(const Vec3& p) const {
  return segment_is_free(p, p);
}

Result<std::vector<Vec3>> AirspaceMap::plan(const Vec3& from, const Vec3& to) const {
  if (!point_is_free(from)) return make_error("the start is inside a no-fly zone's margin or outside the geofence");
  if (!point_is_free(to)) return make_error("the goal is inside a no-fly zone's margin or outside the geofence");
  if (segment_is_free(from, to)) return std::vector<Vec3>{from, to};
  // Nodes: start, goal, the corners. Heights: interpolated later by arc length; the graph is checked at
  // the lower of the two ends' heights and at the higher (a zone between them in height blocks).
  std::vector<Vec2> nodes{from.head<2>(), to.head<2>()};
  for (const auto& c : impl_->corners) nodes.push_back(c);
  // A zone that lies between the ends' heights blocks too: one whose floor or ceiling is between them is
  // checked there (one that spans both heights is met at either).
  const double z_lo = std::min(from.z(), to.z()), z_hi = std::max(from.z(), to.z());
  std::vector<double> heights{z_lo};
  if (z_hi > z_lo) heights.push_back(z_hi);
  for (const auto& z : impl_->zones) {
    for (const double h : {z.floor, z.ceiling}) {
      if (h > z_lo && h < z_hi) heights.push_back(h);
    }
  }
  auto free = [&](std::size_t i, std::size_t j) {
    const Vec2& a = nodes[i];
    const Vec2& b = nodes[j];
    if (!impl_->fence_ok(a, b)) return false;
    return std::all_of(heights.begin(), heights.end(), [&](double h) {
      return impl_->zones_ok({a.x(), a.y(), h}, {b.x(), b.y(), h});
    });
  };
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> prev(n, n);
  std::vector<bool> done(n, false);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[0] = 0;
  open.push({0.0, 0});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (done[i]) continue;
    done[i] = true;
    if (i == 1) break;
    for (std::size_t j = 0; j < n; ++j) {
      if (done[j] || j == i) continue;
      const double nd = d + (nodes[j] - nodes[i]).norm();
      if (nd >= dist[j] || !free(i, j)) continue;
      dist[j] = nd;
      prev[j] = i;
      open.push({nd, j});
    }
  }
  if (!std::isfinite(dist[1])) return make_error("no free path: the goal is walled in by no-fly zones or the fence");
  std::vector<std::size_t> order;
  for (std::size_t k = 1; k != n; k = prev[k]) {
    order.push_back(k);
    if (k == 0) break;
  }
  std::reverse(order.begin(), order.end());
  if (order.front() != 0) order.insert(order.begin(), 0);
  std::vector<Vec3> path;
  double along = 0.0;
  const double total = dist[1];
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0) along += (nodes[order[k]] - nodes[order[k - 1]]).norm();
    const double f = total > 0 ? along / total : 1.0;
    path.push_back({nodes[order[k]].x(), nodes[order[k]].y(), from.z() + f * (to.z() - from.z())});
  }
  path.front() = from;
  path.back() = to;
  return path;
}

double path_length(const std::vector<Vec3>& path) {
  double l = 0;
  for (std::size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}

}  // namespace cf
