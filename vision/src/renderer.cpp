#include "graintwin/vision/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"
#include "graintwin/vision/render_effects.h"

namespace graintwin::vision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Basis {
  Vec3 forward, right, up;  // unit, camera frame
  double cx, cy;            // px, principal point
};

Basis basisOf(const RenderCamera& c) {
  Basis b;
  b.forward = normalizedOrZero(c.look_at - c.position);
  GT_ASSERT(norm(b.forward) > 0);
  b.right = normalizedOrZero(cross(b.forward, c.up));
  GT_ASSERT(norm(b.right) > 0);  // up must not be parallel to the viewing direction
  b.up = cross(b.right, b.forward);
  b.cx = c.cx >= 0 ? c.cx : 0.5 * (c.width - 1);
  b.cy = c.cy >= 0 ? c.cy : 0.5 * (c.height - 1);
  return b;
}

struct Ray {
  Vec3 origin, dir;  // m, unit
};

// The ray through image coordinate (x, y) of the output image (pixel centres at integers).
Ray rayAt(const RenderCamera& c, const Basis& b, double x, double y) {
  if (c.orthographic) {
    const double s = 1.0 / c.ortho_px_per_m;
    return {c.position + b.right * ((x - b.cx) * s) - b.up * ((y - b.cy) * s), b.forward};
  }
  return {c.position,
          normalizedOrZero(b.forward * c.focal_px + b.right * (x - b.cx) - b.up * (y - b.cy))};
}

// A surface hit: distance along the ray, unit normal, colour.
struct Hit {
  double t = kInf;
  Vec3 normal;
  Rgb colour;
  double opacity = 1;
};

bool hitRect(const WallRect& w, const Ray& r, Hit& h) {
  const Vec3 n = cross(w.half_u, w.half_v);
  const double dn = dot(r.dir, n);
  if (std::abs(dn) < 1e-15) return false;
  const double t = dot(w.centre - r.origin, n) / dn;
  if (t <= 0) return false;
  const Vec3 q = r.origin + r.dir * t - w.centre;
  const double a = dot(q, w.half_u) / norm2(w.half_u), b = dot(q, w.half_v) / norm2(w.half_v);
  if (std::abs(a) > 1 || std::abs(b) > 1) return false;
  h.t = t;
  h.normal = normalizedOrZero(n);
  h.colour = w.colour;
  if (w.checker_size > 0) {
    const int i = static_cast<int>(std::floor((a + 1) * norm(w.half_u) / w.checker_size));
    const int j = static_cast<int>(std::floor((b + 1) * norm(w.half_v) / w.checker_size));
    if ((i + j) & 1) h.colour = w.colour2;
  }
  h.opacity = w.opacity;
  return true;
}

bool hitDisk(const WallDisk& w, const Ray& r, Hit& h) {
  const Vec3 n = normalizedOrZero(w.normal);
  const double dn = dot(r.dir, n);
  if (std::abs(dn) < 1e-15) return false;
  const double t = dot(w.centre - r.origin, n) / dn;
  if (t <= 0) return false;
  const double d2 = norm2(r.origin + r.dir * t - w.centre);
  if (d2 > w.radius * w.radius || d2 < w.inner_radius * w.inner_radius) return false;
  h = {t, n, w.colour, w.opacity};
  return true;
}

bool hitCylinder(const WallCylinder& w, const Ray& r, Hit& h) {
  const Vec3 a = normalizedOrZero(w.axis);
  const Vec3 ref = normalizedOrZero(w.ref - a * dot(w.ref, a));
  const Vec3 side = cross(a, ref);
  const Vec3 o = r.origin - w.base;
  const Vec3 dp = r.dir - a * dot(r.dir, a), op = o - a * dot(o, a);
  const double qa = norm2(dp), qb = 2 * dot(dp, op), qc = norm2(op) - w.radius * w.radius;
  const double disc = qb * qb - 4 * qa * qc;
  if (qa < 1e-18 || disc < 0) return false;
  const double sq = std::sqrt(disc);
  for (double t : {(-qb - sq) / (2 * qa), (-qb + sq) / (2 * qa)}) {
    if (t <= 0) continue;
    const Vec3 p = o + r.dir * t;
    const double along = dot(p, a);
    if (along < 0 || along > w.length) continue;
    const Vec3 radial = p - a * along;
    double ang = std::atan2(dot(radial, side), dot(radial, ref));
    if (w.arc_to - w.arc_from < 2 * std::numbers::pi) {
      while (ang < w.arc_from) ang += 2 * std::numbers::pi;
      while (ang >= w.arc_from + 2 * std::numbers::pi) ang -= 2 * std::numbers::pi;
      if (ang > w.arc_to) continue;
    }
    h = {t, radial / w.radius, w.colour, w.opacity};
    return true;
  }
  return false;
}

Vec3 shade(const Rgb& c, const Vec3& normal, const Lighting& l, const Vec3& light, bool two_sided) {
  double nl = dot(normal, light);
  if (two_sided) nl = std::abs(nl);
  const double k = l.ambient + l.diffuse * std::max(0.0, nl);
  return {c.b * k, c.g * k, c.r * k};  // BGR
}

// The wall hits along one ray: the nearest opaque one and all translucent ones.
void wallHits(const Walls& walls, const Ray& r, Hit& opaque, std::vector<Hit>& translucent) {
  Hit h;
  auto consider = [&](bool hit) {
    if (!hit) return;
    if (h.opacity >= 1) {
      if (h.t < opaque.t) opaque = h;
    } else {
      translucent.push_back(h);
    }
  };
  for (const auto& w : walls.rects) consider(hitRect(w, r, h));
  for (const auto& w : walls.disks) consider(hitDisk(w, r, h));
  for (const auto& w : walls.cylinders) consider(hitCylinder(w, r, h));
}

// Image-coordinate bounding box of a sphere: the projection of its bounding cube's corners.
bool sphereBox(const RenderCamera& cam, const Basis& b, const Vec3& c, double r, cv::Rect2d& box) {
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner = c + b.right * ((k & 1) ? r : -r) + b.up * ((k & 2) ? r : -r) +
                        b.forward * ((k & 4) ? r : -r);
    if (!cam.orthographic && dot(corner - cam.position, b.forward) <= 1e-9) return false;
    const cv::Point2d p = cam.project(corner);
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  box = {x0, y0, x1 - x0, y1 - y0};
  return true;
}

}  // namespace

double RenderCamera::pxPerMetreAtTarget() const {
  return orthographic ? ortho_px_per_m : focal_px / norm(look_at - position);
}

cv::Point2d RenderCamera::project(const Vec3& world) const {
  const Basis b = basisOf(*this);
  const Vec3 p = world - position;
  const double z = dot(p, b.forward);
  if (orthographic)
    return {b.cx + ortho_px_per_m * dot(p, b.right), b.cy - ortho_px_per_m * dot(p, b.up)};
  if (z <= 0) return {-1e9, -1e9};
  return {b.cx + focal_px * dot(p, b.right) / z, b.cy - focal_px * dot(p, b.up) / z};
}

cv::Mat renderSceneLinear(const SphereArrays& spheres, const Walls& walls,
                          const RenderCamera& camera, const Lighting& lighting, int supersample) {
  GT_ASSERT(camera.width > 0 && camera.height > 0 && supersample >= 1);
  GT_ASSERT(spheres.centres.size() == spheres.radii.size());
  GT_ASSERT(spheres.colours.size() == spheres.centres.size() || spheres.colours.size() == 1 ||
            spheres.centres.empty());
  const Basis b = basisOf(camera);
  const int ss = supersample, W = camera.width * ss, H = camera.height * ss;
  const Vec3 light = normalizedOrZero(lighting.direction);
  auto lowRes = [ss](int i) { return (i + 0.5) / ss - 0.5; };

  // Pass 1: nearest sphere per supersample (z-buffer of ray distances).
  cv::Mat depth(H, W, CV_64F, cv::Scalar(kInf));
  cv::Mat owner(H, W, CV_32S, cv::Scalar(-1));
  for (size_t i = 0; i < spheres.centres.size(); ++i) {
    const Vec3 c = spheres.centres[i];
    const double rad = spheres.radii[i];
    cv::Rect2d box;
    if (rad <= 0 || !sphereBox(camera, b, c, rad, box)) continue;
    const int i0 = std::max(0, static_cast<int>(std::floor((box.x + 0.5) * ss - 0.5)));
    const int i1 =
        std::min(W - 1, static_cast<int>(std::ceil((box.x + box.width + 0.5) * ss - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::floor((box.y + 0.5) * ss - 0.5)));
    const int j1 =
        std::min(H - 1, static_cast<int>(std::ceil((box.y + box.height + 0.5) * ss - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      double* drow = depth.ptr<double>(j);
      int* orow = owner.ptr<int>(j);
      for (int k = i0; k <= i1; ++k) {
        const Ray r = rayAt(camera, b, lowRes(k), lowRes(j));
        const Vec3 oc = c - r.origin;
        const double proj = dot(oc, r.dir);
        const double disc = proj * proj - (norm2(oc) - rad * rad);
        if (disc < 0) continue;
        const double t = proj - std::sqrt(disc);
        if (t <= 0 || t >= drow[k]) continue;
        drow[k] = t;
        orow[k] = static_cast<int>(i);
      }
    }
  }

  // Pass 2: walls, shading and translucent blending per supersample.
  cv::Mat hr(H, W, CV_32FC3);
  std::vector<Hit> translucent;
  for (int j = 0; j < H; ++j) {
    const double* drow = depth.ptr<double>(j);
    const int* orow = owner.ptr<int>(j);
    cv::Vec3f* out = hr.ptr<cv::Vec3f>(j);
    for (int k = 0; k < W; ++k) {
      const Ray r = rayAt(camera, b, lowRes(k), lowRes(j));
      Hit opaque;
      translucent.clear();
      wallHits(walls, r, opaque, translucent);
      Vec3 colour{lighting.background.b, lighting.background.g, lighting.background.r};
      double t_front = kInf;
      if (orow[k] >= 0 && drow[k] < opaque.t) {
        const int i = orow[k];
        const Vec3 p = r.origin + r.dir * drow[k];
        const Vec3 n = (p - spheres.centres[i]) / spheres.radii[i];
        const Rgb& c = spheres.colours.size() == 1 ? spheres.colours[0] : spheres.colours[i];
        colour = shade(c, n, lighting, light, false);
        t_front = drow[k];
      } else if (opaque.t < kInf) {
        colour = shade(opaque.colour, opaque.normal, lighting, light, true);
        t_front = opaque.t;
      }
      std::sort(translucent.begin(), translucent.end(),
                [](const Hit& x, const Hit& y) { return x.t > y.t; });
      for (const Hit& h : translucent) {
        if (h.t >= t_front) continue;
        const Vec3 c = shade(h.colour, h.normal, lighting, light, true);
        colour = colour * (1 - h.opacity) + c * h.opacity;
      }
      out[k] = cv::Vec3f(float(colour.x), float(colour.y), float(colour.z));
    }
  }
  if (ss == 1) return hr;
  cv::Mat lr;
  cv::resize(hr, lr, cv::Size(camera.width, camera.height), 0, 0, cv::INTER_AREA);
  return lr;
}

cv::Mat renderScene(const SphereArrays& spheres, const Walls& walls, const RenderCamera& camera,
                    const Lighting& lighting, int supersample) {
  return applyCameraEffects(renderSceneLinear(spheres, walls, camera, lighting, supersample), {});
}

}  // namespace graintwin::vision
