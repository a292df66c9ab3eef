#include "render/camera.h"

#include "geometry/input_error.h"
#include "render/render_scene.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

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

/// The orbit's unit directions: `d` from the look-at point to the camera,
/// `right` and `up` the image's axes (see Camera).
struct OrbitAxes {
  Eigen::Vector3d d, right, up;
};

OrbitAxes orbit_axes(const Camera& camera) {
  const Eigen::Vector3d up = camera.up.normalized();
  Eigen::Vector3d e1, e2;
  ground_axes(up, e1, e2);
  const double az = radians(camera.azimuth_deg), el = radians(camera.elevation_deg);
  const Eigen::Vector3d d = std::cos(el) * (std::cos(az) * e1 + std::sin(az) * e2) + std::sin(el) * up;
  const Eigen::Vector3d right = -std::sin(az) * e1 + std::cos(az) * e2;
  const Eigen::Vector3d cam_up = d.cross(right);
  return {d, right, cam_up};
}

/// The finite points the scene draws (`all`, bounding the depth range) and
/// the points the image is fitted to (`fit`): the fit box's corners when
/// set, else all of them; neither is empty.
struct ContentPoints {
  std::vector<Eigen::Vector3d> all, fit;
};

ContentPoints content_points(const Camera& camera, const RenderScene& scene) {
  std::vector<Eigen::Vector3d> all = scene_points(scene);
  all.erase(std::remove_if(all.begin(), all.end(), [](const Eigen::Vector3d& p) { return !p.allFinite(); }), all.end());
  std::vector<Eigen::Vector3d> fit;
  if (camera.fit) {
    for (int i = 0; i < 8; ++i)
      fit.emplace_back((i & 1) ? camera.fit->max.x() : camera.fit->min.x(),
                       (i & 2) ? camera.fit->max.y() : camera.fit->min.y(),
                       (i & 4) ? camera.fit->max.z() : camera.fit->min.z());
  } else {
    fit = all;
  }
  if (fit.empty()) fit.push_back(camera.look_at.value_or(Eigen::Vector3d::Zero()));
  if (all.empty()) all = fit;
  return {std::move(all), std::move(fit)};
}

/// The look-at point: the given one, else the centre of the fitted points'
/// projected extent. `scale` is set to a length for padding the depth range
/// and for degenerate (single point) fits.
Eigen::Vector3d fit_target(const Camera& camera, const ContentPoints& points, const OrbitAxes& axes, double& scale) {
  Eigen::Vector3d lo = points.fit.front(), hi = points.fit.front();
  for (const auto& p : points.fit) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Eigen::Vector3d target = camera.look_at.value_or(0.5 * (lo + hi));
  scale = (hi - lo).norm();
  for (const auto& p : points.all) scale = std::max(scale, (p - target).norm());
  if (!(scale > 0)) scale = 1.0;

  if (!camera.look_at) {
    // Centre the projected extent of the content, not its 3-D box centre.
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    for (const auto& p : points.fit) {
      const Eigen::Vector3d q = p - target;
      xmin = std::min(xmin, q.dot(axes.right));
      xmax = std::max(xmax, q.dot(axes.right));
      ymin = std::min(ymin, q.dot(axes.up));
      ymax = std::max(ymax, q.dot(axes.up));
    }
    target += 0.5 * (xmin + xmax) * axes.right + 0.5 * (ymin + ymax) * axes.up;
  }
  return target;
}

/// What both projections are fitted from: the look-at point, the image's
/// aspect, the content's share of the image, and the depth range of
/// everything drawn (about the target, along d) with its padding.
struct FitFrame {
  Eigen::Vector3d target;
  double scale = 0, aspect = 0, keep = 0, zmin_all = 0, zmax_all = 0, pad = 0;
};

FitFrame fit_frame(const Camera& camera, const ContentPoints& points, const OrbitAxes& axes) {
  FitFrame frame;
  frame.target = fit_target(camera, points, axes, frame.scale);
  frame.aspect = static_cast<double>(camera.width) / camera.height;
  frame.keep = 1.0 - camera.margin;  // content half-size / image half-size
  frame.zmin_all = std::numeric_limits<double>::infinity();
  frame.zmax_all = -frame.zmin_all;
  for (const auto& p : points.all) {
    const double z = (p - frame.target).dot(axes.d);
    frame.zmin_all = std::min(frame.zmin_all, z);
    frame.zmax_all = std::max(frame.zmax_all, z);
  }
  frame.pad = 0.02 * frame.scale + 1e-9;
  return frame;
}

/// A projection matrix and the camera's distance from the target it needs.
struct Projection {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Zero();
  double distance = 0;
};

Projection orthographic_projection(const Camera& camera, const std::vector<Eigen::Vector3d>& fit, const OrbitAxes& axes,
                                   const FitFrame& frame) {
  Projection out;
  Eigen::Matrix4d& P = out.matrix;
  double half_h = 0;
  for (const auto& p : fit) {
    const Eigen::Vector3d q = p - frame.target;
    half_h = std::max({half_h, std::abs(q.dot(axes.up)), std::abs(q.dot(axes.right)) / frame.aspect});
  }
  if (!(half_h > 0)) half_h = 0.5 * frame.scale;
  half_h = half_h / frame.keep / camera.zoom;
  const double half_w = half_h * frame.aspect;
  out.distance = frame.zmax_all + frame.pad + frame.scale;
  const double n = out.distance - frame.zmax_all - frame.pad, f = out.distance - frame.zmin_all + frame.pad;
  P(0, 0) = 1.0 / half_w;
  P(1, 1) = 1.0 / half_h;
  P(2, 2) = -2.0 / (f - n);
  P(2, 3) = -(f + n) / (f - n);
  P(3, 3) = 1.0;
  return out;
}

Projection perspective_projection(const Camera& camera, const std::vector<Eigen::Vector3d>& fit, const OrbitAxes& axes,
                                  const FitFrame& frame) {
  Projection out;
  Eigen::Matrix4d& P = out.matrix;
  double& distance = out.distance;
  const double t = std::tan(0.5 * radians(camera.fov_deg));
  const double tv = t * frame.keep, th = t * frame.keep * frame.aspect;
  for (const auto& p : fit) {
    const Eigen::Vector3d q = p - frame.target;
    distance =
        std::max(distance, q.dot(axes.d) + std::max(std::abs(q.dot(axes.up)) / tv, std::abs(q.dot(axes.right)) / th));
  }
  if (!(distance > 0)) distance = 0.5 * frame.scale / tv;
  double n = distance - frame.zmax_all - frame.pad;
  n = std::max(n, distance * 1e-3);
  double f = std::max(distance - frame.zmin_all + frame.pad, 2 * n);
  const double top = n * t / camera.zoom, rt = top * frame.aspect;
  P(0, 0) = n / rt;
  P(1, 1) = n / top;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = -1.0;
  return out;
}

/// World -> eye: rows right, up and d, the eye at the origin.
Eigen::Matrix4d view_matrix(const OrbitAxes& axes, const Eigen::Vector3d& eye) {
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = axes.right.transpose();
  V.block<1, 3>(1, 0) = axes.up.transpose();
  V.block<1, 3>(2, 0) = axes.d.transpose();
  V.block<3, 1>(0, 3) = -V.block<3, 3>(0, 0) * eye;
  return V;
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
  const OrbitAxes axes = orbit_axes(camera);
  const ContentPoints points = content_points(camera, scene);
  const FitFrame frame = fit_frame(camera, points, axes);
  const Projection projection = camera.orthographic ? orthographic_projection(camera, points.fit, axes, frame)
                                                    : perspective_projection(camera, points.fit, axes, frame);
  CameraView v;
  v.width = camera.width;
  v.height = camera.height;
  v.orthographic = camera.orthographic;
  v.target = frame.target;
  v.eye = frame.target + projection.distance * axes.d;
  v.forward = -axes.d;
  v.view = view_matrix(axes, v.eye);
  v.projection = projection.matrix;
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
