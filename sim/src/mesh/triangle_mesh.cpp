#include "graintwin/sim/mesh/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

#include "graintwin/core/error.h"

namespace graintwin::sim {

namespace {

// A location naming only the file.
InputLocation inFile(const std::string& file) {
  return {file, 0, 0, ""};
}

std::string describePoint(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", p.x, p.y, p.z);
  return buf;
}

std::uint64_t edgeKey(std::int32_t a, std::int32_t b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

// Twice the area is below 1e-12 of the longest edge squared: no usable normal.
bool nearlyDegenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double longest2 = std::max({norm2(b - a), norm2(c - b), norm2(a - c)});
  const double twice_area = norm(cross(b - a, c - a));
  return !(twice_area > 1e-12 * longest2);
}

// Compressed rows from (row, value) pairs: sorted, unique values per row.
void buildCsr(std::size_t rows, std::vector<std::pair<std::int32_t, std::int32_t>>& pairs,
              std::vector<std::int32_t>& start, std::vector<std::int32_t>& index) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  start.assign(rows + 1, 0);
  for (const auto& p : pairs) ++start[p.first + 1];
  for (std::size_t r = 0; r < rows; ++r) start[r + 1] += start[r];
  index.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) index[k] = pairs[k].second;
}

}  // namespace

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<Triangle> triangles,
                           const std::string& source)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  buildGeometry(source);
  buildEdges(source);
  buildVertexAdjacency();
}

void TriangleMesh::buildGeometry(const std::string& source) {
  const auto nv = static_cast<std::int64_t>(vertices_.size());
  normals_.resize(triangles_.size());
  areas_.resize(triangles_.size());
  centres_.resize(triangles_.size());
  reaches_.resize(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const Triangle& tri = triangles_[t];
    for (int k = 0; k < 3; ++k)
      GT_REQUIRE_INPUT(tri[k] >= 0 && tri[k] < nv, inFile(source),
                       "triangle " + std::to_string(t) + " refers to vertex " +
                           std::to_string(tri[k]) + " of " + std::to_string(nv));
    const Vec3 &a = vertices_[tri[0]], &b = vertices_[tri[1]], &c = vertices_[tri[2]];
    GT_REQUIRE_INPUT(
        tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0] && !nearlyDegenerate(a, b, c),
        inFile(source),
        "triangle " + std::to_string(t) + " is degenerate (zero area): corners " +
            describePoint(a) + " " + describePoint(b) + " " + describePoint(c));
    const Vec3 n = cross(b - a, c - a);
    const double len = norm(n);
    normals_[t] = n / len;
    areas_[t] = 0.5 * len;
    centres_[t] = (a + b + c) / 3.0;
    // Slightly enlarged so that rounding never rejects a triangle within reach.
    reaches_[t] = std::sqrt(std::max(
                      {norm2(a - centres_[t]), norm2(b - centres_[t]), norm2(c - centres_[t])})) *
                  (1 + 1e-12);
  }
  const double inf = std::numeric_limits<double>::infinity();
  bounds_ = {{inf, inf, inf}, {-inf, -inf, -inf}};
  for (const Vec3& p : vertices_) {
    bounds_.lo = {std::min(bounds_.lo.x, p.x), std::min(bounds_.lo.y, p.y),
                  std::min(bounds_.lo.z, p.z)};
    bounds_.hi = {std::max(bounds_.hi.x, p.x), std::max(bounds_.hi.y, p.y),
                  std::max(bounds_.hi.z, p.z)};
  }
  if (vertices_.empty()) bounds_ = {};
}

void TriangleMesh::buildEdges(const std::string& source) {
  std::unordered_map<std::uint64_t, std::int32_t> ids;
  ids.reserve(triangles_.size() * 2);
  tri_edges_.resize(triangles_.size());
  std::vector<std::int32_t> first_from;  // per edge: start vertex in its first triangle
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = triangles_[t][k], b = triangles_[t][(k + 1) % 3];
      const auto [it, added] = ids.try_emplace(edgeKey(a, b), std::int32_t(edges_.size()));
      const std::int32_t e = it->second;
      tri_edges_[t][k] = e;
      if (added) {
        edges_.push_back({{std::min(a, b), std::max(a, b)}, {std::int32_t(t), -1}});
        first_from.push_back(a);
        continue;
      }
      MeshEdge& edge = edges_[e];
      GT_REQUIRE_INPUT(edge.triangles[1] < 0, inFile(source),
                       "edge " + describePoint(vertices_[a]) + " - " + describePoint(vertices_[b]) +
                           " is shared by more than two triangles (" +
                           std::to_string(edge.triangles[0]) + ", " +
                           std::to_string(edge.triangles[1]) + ", " + std::to_string(t) +
                           "): the mesh is not a manifold surface");
      edge.triangles[1] = std::int32_t(t);
      if (first_from[e] == a) ++inconsistent_edges_;
    }
  }
}

void TriangleMesh::buildVertexAdjacency() {
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  pairs.reserve(triangles_.size() * 3);
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (int k = 0; k < 3; ++k) pairs.emplace_back(triangles_[t][k], std::int32_t(t));
  buildCsr(vertices_.size(), pairs, vt_start_, vt_index_);
  pairs.clear();
  for (const MeshEdge& e : edges_) {
    pairs.emplace_back(e.vertices[0], e.vertices[1]);
    pairs.emplace_back(e.vertices[1], e.vertices[0]);
  }
  buildCsr(vertices_.size(), pairs, vv_start_, vv_index_);
}

TriangleMesh TriangleMesh::fromSoup(const std::vector<Vec3>& corners, const WeldOptions& options,
                                    const std::string& source, std::vector<std::int64_t>* dropped) {
  GT_ASSERT(corners.size() % 3 == 0);
  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (const Vec3& p : corners) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double diagonal = corners.empty() ? 0.0 : norm(hi - lo);
  std::vector<Vec3> welded;
  const std::vector<std::int32_t> id =
      weldPoints(corners, options.relative_tolerance * diagonal, welded);
  std::vector<Triangle> triangles;
  triangles.reserve(corners.size() / 3);
  for (std::size_t t = 0; t < corners.size() / 3; ++t) {
    const Triangle tri{id[3 * t], id[3 * t + 1], id[3 * t + 2]};
    const bool degenerate = tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0] ||
                            nearlyDegenerate(welded[tri[0]], welded[tri[1]], welded[tri[2]]);
    if (degenerate && options.drop_degenerate) {
      if (dropped) dropped->push_back(std::int64_t(t));
      continue;
    }
    triangles.push_back(tri);
  }
  // Vertices used only by dropped triangles are removed; the others keep their order.
  std::vector<std::int32_t> remap(welded.size(), -1);
  for (const Triangle& tri : triangles)
    for (std::int32_t v : tri) remap[v] = 0;
  std::vector<Vec3> used;
  for (std::size_t v = 0; v < welded.size(); ++v)
    if (remap[v] == 0) {
      remap[v] = std::int32_t(used.size());
      used.push_back(welded[v]);
    }
  for (Triangle& tri : triangles)
    for (std::int32_t& v : tri) v = remap[v];
  return TriangleMesh(std::move(used), std::move(triangles), source);
}

double TriangleMesh::totalArea() const {
  double sum = 0;
  for (double a : areas_) sum += a;
  return sum;
}

Aabb TriangleMesh::triangleBounds(std::int32_t t) const {
  const Vec3 &a = vertices_[triangles_[t][0]], &b = vertices_[triangles_[t][1]],
             &c = vertices_[triangles_[t][2]];
  return {{std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})},
          {std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})}};
}

const std::int32_t* TriangleMesh::vertexTriangles(std::int32_t v, int& count) const {
  count = vt_start_[v + 1] - vt_start_[v];
  return vt_index_.data() + vt_start_[v];
}

const std::int32_t* TriangleMesh::vertexNeighbors(std::int32_t v, int& count) const {
  count = vv_start_[v + 1] - vv_start_[v];
  return vv_index_.data() + vv_start_[v];
}

std::int64_t TriangleMesh::boundaryEdgeCount() const {
  return std::count_if(edges_.begin(), edges_.end(),
                       [](const MeshEdge& e) { return e.triangles[1] < 0; });
}

}  // namespace graintwin::sim
