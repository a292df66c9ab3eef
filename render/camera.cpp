#include "render/camera.h"

#include "geometry/input_error.h"
#include "render/render_scene.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace rrrt::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
double radians(double deg) { return deg * kPi / 180.0; }

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

/// (e1, e2) with (e1, e2, up) right-handed and orthonormal (see Camera).
void ground_axes(const Eigen::Vector3d& up, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  int k = 0;
  up.cwiseAbs().maxCoeff(&k);
  Eigen::Vector3d a = Eigen::Vector3d::Unit((k + 1) % 3);
  e1 = (a - a.dot(up) * up).normalized();
  e2 = up.cross(e1);
}

}  // namespace

void validate_camera(const Camera& c) {
  auto fail = [](const std::string& what) { throw InputError("camera: " + what); };
  if (c.width < 1 || c.width > max_image_size || c.height < 1 || c.height > max_image_size)
    fail("image size " + std::to_string(c.width) + "x" + std::to_string(c.height) + " is out of range (expected 1 to " +
         std::to_string(max_image_size) + " pixels each way)");
  if (c.supersample < 1 || c.supersample > max_supersample)
    fail("supersampling factor " + std::to_string(c.supersample) + " is out of range (expected 1 to " +
         std::to_string(max_supersample) + ")");
  if (!std::isfinite(c.zoom) || c.zoom <= 0) fail("zoom must be a positive finite number");
  if (!std::isfinite(c.azimuth_deg) || !std::isfinite(c.elevation_deg)) fail("azimuth and elevation must be finite");
  if (!(c.fov_deg > 0 && c.fov_deg < 170)) fail("field of view must be in (0, 170) degrees");
  if (!(c.margin >= 0 && c.margin <= 0.9)) fail("margin must be in [0, 0.9]");
  if (!(c.line_scale > 0 && std::isfinite(c.line_scale))) fail("line scale must be a positive finite number");
  if (!finite3(c.up) || c.up.norm() == 0) fail("up vector must be finite and non-zero");
  if (c.look_at && !finite3(*c.look_at)) fail("look-at point must be finite");
  if (c.fit && (!finite3(c.fit->min) || !finite3(c.fit->max) || (c.fit->min.array() > c.fit->max.array()).any()))
    fail("fit box must be finite with min <= max");
}

CameraView resolve_camera(const Camera& camera, const RenderScene& scene) {
  validate_camera(camera);
  CameraView v;
  v.width = camera.width;
  v.height = camera.height;
  v.orthographic = camera.orthographic;

  const Eigen::Vector3d up = camera.up.normalized();
  Eigen::Vector3d e1, e2;
  ground_axes(up, e1, e2);
  const double az = radians(camera.azimuth_deg), el = radians(camera.elevation_deg);
  const Eigen::Vector3d d = std::cos(el) * (std::cos(az) * e1 + std::sin(az) * e2) + std::sin(el) * up;
  const Eigen::Vector3d right = -std::sin(az) * e1 + std::cos(az) * e2;
  const Eigen::Vector3d cam_up = d.cross(right);

  std::vector<Eigen::Vector3d> all = scene_points(scene);
  all.erase(std::remove_if(all.begin(), all.end(), [](const Eigen::Vector3d& p) { return !p.allFinite(); }), all.end());
  std::vector<Eigen::Vector3d> fit;
  if (camera.fit) {
    for (int i = 0; i < 8; ++i)
      fit.emplace_back((i & 1) ? camera.fit->max.x() : camera.fit->min.x(), (i & 2) ? camera.fit->max.y() : camera.fit->min.y(),
                       (i & 4) ? camera.fit->max.z() : camera.fit->min.z());
  } else {
    fit = all;
  }
  if (fit.empty()) fit.push_back(camera.look_at.value_or(Eigen::Vector3d::Zero()));
  if (all.empty()) all = fit;

  Eigen::Vector3d lo = fit.front(), hi = fit.front();
  for (const auto& p : fit) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Eigen::Vector3d target = camera.look_at.value_or(0.5 * (lo + hi));
  // A length for padding the depth range and for degenerate (single point) fits.
  double scale = (hi - lo).norm();
  for (const auto& p : all) scale = std::max(scale, (p - target).norm());
  if (!(scale > 0)) scale = 1.0;

  if (!camera.look_at) {
    // Centre the projected extent of the content, not its 3-D box centre.
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    for (const auto& p : fit) {
      const Eigen::Vector3d q = p - target;
      xmin = std::min(xmin, q.dot(right));
      xmax = std::max(xmax, q.dot(right));
      ymin = std::min(ymin, q.dot(cam_up));
      ymax = std::max(ymax, q.dot(cam_up));
    }
    target += 0.5 * (xmin + xmax) * right + 0.5 * (ymin + ymax) * cam_up;
  }

  const double aspect = static_cast<double>(camera.width) / camera.height;
  const double keep = 1.0 - camera.margin;  // content half-size / image half-size
  double zmin_all = std::numeric_limits<double>::infinity(), zmax_all = -zmin_all;
  for (const auto& p : all) {
    const double z = (p - target).dot(d);
    zmin_all = std::min(zmin_all, z);
    zmax_all = std::max(zmax_all, z);
  }
  const double pad = 0.02 * scale + 1e-9;

  double distance = 0;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  if (camera.orthographic) {
    double half_h = 0;
    for (const auto& p : fit) {
      const Eigen::Vector3d q = p - target;
      half_h = std::max({half_h, std::abs(q.dot(cam_up)), std::abs(q.dot(right)) / aspect});
    }
    if (!(half_h > 0)) half_h = 0.5 * scale;
    half_h = half_h / keep / camera.zoom;
    const double half_w = half_h * aspect;
    distance = zmax_all + pad + scale;
    const double n = distance - zmax_all - pad, f = distance - zmin_all + pad;
    P(0, 0) = 1.0 / half_w;
    P(1, 1) = 1.0 / half_h;
    P(2, 2) = -2.0 / (f - n);
    P(2, 3) = -(f + n) / (f - n);
    P(3, 3) = 1.0;
  } else {
    const double t = std::tan(0.5 * radians(camera.fov_deg));
    const double tv = t * keep, th = t * keep * aspect;
    for (const auto& p : fit) {
      const Eigen::Vector3d q = p - target;
      distance = std::max(distance, q.dot(d) + std::max(std::abs(q.dot(cam_up)) / tv, std::abs(q.dot(right)) / th));
    }
    if (!(distance > 0)) distance = 0.5 * scale / tv;
    double n = distance - zmax_all - pad;
    n = std::max(n, distance * 1e-3);
    double f = std::max(distance - zmin_all + pad, 2 * n);
    const double top = n * t / camera.zoom, rt = top * aspect;
    P(0, 0) = n / rt;
    P(1, 1) = n / top;
    P(2, 2) = -(f + n) / (f - n);
    P(2, 3) = -2.0 * f * n / (f - n);
    P(3, 2) = -1.0;
  }
  v.target = target;
  v.eye = target + distance * d;
  v.forward = -d;
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = right.transpose();
  V.block<1, 3>(1, 0) = cam_up.transpose();
  V.block<1, 3>(2, 0) = d.transpose();
  V.block<3, 1>(0, 3) = -V.block<3, 3>(0, 0) * v.eye;
  v.view = V;
  v.projection = P;
  return v;
}

Eigen::Vector2d CameraView::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector4d clip = projection * view * world.homogeneous();
  if (!(clip.w() > 0)) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {(x + 1.0) * 0.5 * width, (1.0 - y) * 0.5 * height};
}

double CameraView::depth(const Eigen::Vector3d& world) const { return forward.dot(world - eye); }

}  // namespace rrrt::render
