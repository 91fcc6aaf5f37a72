#include "graintwin/sim/mesh/sphere_mesh_contact.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "graintwin/sim/mesh/closest_point.h"

namespace graintwin::sim {

namespace {

// Cosine beyond which the direction to the centre points into an adjacent triangle or edge.
constexpr double kLocalMinCos = 1e-10;
// Contacts this close (fraction of the radius) with normals this parallel are one.
constexpr double kSamePoint = 1e-8;
constexpr double kSameNormal = 1e-12;

// The contact of the sphere with triangle t alone, if closer than `radius`.
bool triangleContact(const TriangleMesh& mesh, std::int32_t t, const Vec3& x, double radius,
                     MeshContact& c) {
  // Quick rejections: the triangle's bounding sphere, then its plane, out of reach.
  const double reach = radius + mesh.triangleReach(t);
  if (norm2(x - mesh.triangleCentre(t)) >= reach * reach) return false;
  const auto& tri = mesh.triangle(t);
  const Vec3& a = mesh.vertex(tri[0]);
  const Vec3& n = mesh.normal(t);
  const double h = dot(x - a, n);
  if (std::abs(h) >= radius) return false;  // the plane is out of reach already
  const TriangleClosest q = closestPointOnTriangle(x, a, mesh.vertex(tri[1]), mesh.vertex(tri[2]));
  c.triangle = t;
  c.kind = static_cast<int>(q.kind);
  if (q.kind == FeatureKind::face) {
    // Along the face normal: exact for a plane, whatever the corners' rounding.
    c.distance = std::abs(h);
    c.normal = h >= 0 ? n : -n;
    c.point = x - c.normal * c.distance;
    c.feature = t;
    return true;
  }
  const Vec3 d = x - q.point;
  c.distance = norm(d);
  if (c.distance >= radius) return false;
  c.point = q.point;
  c.normal = c.distance > 0 ? d / c.distance : mesh.normal(t);
  c.feature = q.kind == FeatureKind::edge ? mesh.triangleEdges(t)[q.local] : tri[q.local];
  return true;
}

// How far d points along `direction`: the cosine of their angle (<= 0: not at all).
double along(const Vec3& d, const Vec3& direction) {
  const double scale = norm(d) * norm(direction);
  return scale > 0 ? dot(d, direction) / scale : 0.0;
}

bool hasFace(const std::vector<std::int32_t>& faces, std::int32_t t) {
  return std::binary_search(faces.begin(), faces.end(), t);
}

constexpr double kDropped = 2.0;  // beyond any cosine

// For an edge contact: how far the direction to the centre points into an adjacent triangle
// (the largest cosine; <= 0 at a local minimum of the distance), or kDropped when an adjacent
// triangle has a face contact.
double edgeViolation(const TriangleMesh& mesh, const MeshContact& c, const Vec3& x,
                     const std::vector<std::int32_t>& faces) {
  const MeshEdge& e = mesh.edges()[std::size_t(c.feature)];
  const Vec3& a = mesh.vertex(e.vertices[0]);
  const Vec3 ab = mesh.vertex(e.vertices[1]) - a;
  const Vec3 d = x - c.point;
  double worst = -1;
  for (std::int32_t t : e.triangles) {
    if (t < 0) continue;
    if (hasFace(faces, t)) return kDropped;
    const auto& tri = mesh.triangle(t);
    std::int32_t third = tri[0];
    for (std::int32_t v : tri)
      if (v != e.vertices[0] && v != e.vertices[1]) third = v;
    const Vec3 ac = mesh.vertex(third) - a;
    const Vec3 into = ac - ab * (dot(ac, ab) / norm2(ab));  // in t's plane, across the edge
    worst = std::max(worst, along(d, into));
  }
  return worst;
}

// For a vertex contact: how far the direction to the centre points along an edge from the
// vertex (the largest cosine), or kDropped when a triangle around it has a face contact.
double vertexViolation(const TriangleMesh& mesh, const MeshContact& c, const Vec3& x,
                       const std::vector<std::int32_t>& faces) {
  const auto v = static_cast<std::int32_t>(c.feature);
  int n = 0;
  const std::int32_t* tris = mesh.vertexTriangles(v, n);
  for (int k = 0; k < n; ++k)
    if (hasFace(faces, tris[k])) return kDropped;
  const Vec3& p = mesh.vertex(v);
  const Vec3 d = x - p;
  const std::int32_t* nbrs = mesh.vertexNeighbors(v, n);
  double worst = -1;
  for (int k = 0; k < n; ++k) worst = std::max(worst, along(d, mesh.vertex(nbrs[k]) - p));
  return worst;
}

bool sameContact(const MeshContact& a, const MeshContact& b, double radius) {
  return norm2(a.point - b.point) <= (kSamePoint * radius) * (kSamePoint * radius) &&
         dot(a.normal, b.normal) >= 1 - kSameNormal;
}

bool byFeature(const MeshContact& a, const MeshContact& b) {
  if (a.kind != b.kind) return a.kind < b.kind;
  if (a.feature != b.feature) return a.feature < b.feature;
  return a.triangle < b.triangle;
}

// Stable insertion sort: the lists are a handful of contacts, and it allocates nothing.
template <class T, class Less>
void smallSort(std::vector<T>& v, Less less) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    T item = v[i];
    std::size_t j = i;
    for (; j > 0 && less(item, v[j - 1]); --j) v[j] = v[j - 1];
    v[j] = item;
  }
}

// A contact with how well its point is a local minimum of the distance (-1 for faces).
struct Candidate {
  MeshContact contact;
  double violation = -1;
};

// Per thread, reused: no allocation once warm.
struct Scratch {
  std::vector<MeshContact> found;
  std::vector<std::int32_t> faces;
  std::vector<Candidate> kept;
};

}  // namespace

int sphereMeshContacts(const TriangleMesh& mesh, const std::int32_t* candidates, int count,
                       const Vec3& x, double radius, MeshContact* out, int max_out) {
  thread_local Scratch s;
  s.found.clear();
  s.faces.clear();
  MeshContact c;
  for (int i = 0; i < count; ++i)
    if (triangleContact(mesh, candidates[i], x, radius, c)) s.found.push_back(c);
  if (s.found.empty() || max_out <= 0) return 0;
  if (s.found.size() == 1) {
    // The only feature in reach is the closest point of the surface: a local minimum.
    out[0] = s.found[0];
    return 1;
  }
  // One contact per feature (the one found from the lowest triangle), faces first.
  smallSort(s.found, byFeature);
  s.found.erase(std::unique(s.found.begin(), s.found.end(),
                            [](const MeshContact& a, const MeshContact& b) {
                              return a.kind == b.kind && a.feature == b.feature;
                            }),
                s.found.end());
  for (const MeshContact& f : s.found)
    if (f.kind == 0) s.faces.push_back(std::int32_t(f.feature));  // sorted: found is sorted
  s.kept.clear();
  for (const MeshContact& f : s.found) {
    const double violation = f.kind == 1   ? edgeViolation(mesh, f, x, s.faces)
                             : f.kind == 2 ? vertexViolation(mesh, f, x, s.faces)
                                           : -1.0;
    if (violation <= kLocalMinCos) s.kept.push_back({f, violation});
  }
  // Of contacts at the same point with the same normal, the truest local minimum stays.
  smallSort(s.kept, [](const Candidate& a, const Candidate& b) {
    return a.violation < b.violation;
  });
  s.found.clear();
  for (const Candidate& k : s.kept) {
    bool duplicate = false;
    for (std::size_t j = 0; j < s.found.size() && !duplicate; ++j)
      duplicate = sameContact(s.found[j], k.contact, radius);
    if (!duplicate) s.found.push_back(k.contact);
  }
  const std::size_t kept = s.found.size();
  smallSort(s.found, byFeature);
  if (kept > std::size_t(max_out)) {
    std::nth_element(s.found.begin(), s.found.begin() + max_out, s.found.end(),
                     [](const MeshContact& a, const MeshContact& b) {
                       return a.distance < b.distance ||
                              (a.distance == b.distance && byFeature(a, b));
                     });
    s.found.resize(std::size_t(max_out));
    std::sort(s.found.begin(), s.found.end(), byFeature);
  }
  std::copy(s.found.begin(), s.found.end(), out);
  return int(s.found.size());
}

}  // namespace graintwin::sim
