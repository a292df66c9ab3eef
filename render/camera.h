#pragma once
// The camera of a figure and the view it resolves to.
#include "geometry/mesh.h"
#include "render/color.h"

#include <Eigen/Core>

#include <optional>

namespace rrrt::render {

struct RenderScene;

/// Where the figure is seen from, and the image it makes.
///
/// Orbit convention: the camera sits on a sphere around the look-at point.
/// With the up axis u and the world axes (e1, e2, u) right-handed (u = z:
/// e1 = x, e2 = y; u = y: e1 = z, e2 = x; u = x: e1 = y, e2 = z; any other
/// up: the cyclic successor of its largest component, made orthogonal), the
/// direction from the look-at point to the camera is
///   cos(elevation) (cos(azimuth) e1 + sin(azimuth) e2) + sin(elevation) u,
/// so azimuth 0, elevation 0 looks along -e1, and elevation 90 looks straight
/// down -u. Image "up" is the projection of u (at elevation +-90: follows
/// the azimuth, never degenerate).
///
/// Fit: by default everything the scene draws (or `fit` when set) fills the
/// image with a `margin` fraction free on each side, the look-at point is
/// centred on it, and `zoom` then magnifies about the image centre (zoom 2:
/// everything twice as large). An explicit look_at is kept at the image
/// centre and the fit is symmetric about it.
struct Camera {
  int width = 800;   ///< output pixels, 1..max_image_size
  int height = 600;  ///< output pixels, 1..max_image_size
  double azimuth_deg = 35.0;
  double elevation_deg = 25.0;
  double zoom = 1.0;                              ///< > 0
  std::optional<Eigen::Vector3d> look_at;         ///< world; default: centre of the fitted content
  std::optional<geometry::Bounds3> fit;           ///< world box to fit; default: the scene's content
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< world up axis (any non-zero vector)
  bool orthographic = false;
  double fov_deg = 30.0;  ///< vertical field of view (perspective), degrees, in (0, 170)
  double margin = 0.04;   ///< fraction of the half-size kept free around the fit
  /// Antialiasing: render k x k samples per output pixel and average them
  /// in linear light (box filter). 1 = off; 1..max_supersample.
  int supersample = 3;
  /// Transparent background: alpha 0 where nothing is drawn (colours of
  /// partly covered pixels are un-premultiplied). Otherwise `background`.
  bool transparent_background = false;
  Color background = palette::white;
  /// Multiplies every line width, point size and outline width (so a
  /// figure keeps its look at another resolution).
  double line_scale = 1.0;
};

/// Largest accepted output width or height, pixels.
inline constexpr int max_image_size = 16384;
/// Largest accepted supersampling factor.
inline constexpr int max_supersample = 8;

/// The resolved camera: matrices for OpenGL's conventions (column vectors;
/// eye space looks down -z), and the projection of world points to pixels.
struct CameraView {
  int width = 0;  ///< output image, pixels
  int height = 0;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        ///< world -> eye
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  ///< eye -> clip
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();             ///< camera position (perspective), world
  Eigen::Vector3d target = Eigen::Vector3d::Zero();          ///< look-at point, world
  Eigen::Vector3d forward = -Eigen::Vector3d::UnitZ();       ///< viewing direction, world, unit
  bool orthographic = false;

  /// Pixel coordinates of a world point in the output image: x to the right,
  /// y down, (0, 0) the top-left corner of the top-left pixel (its centre is
  /// (0.5, 0.5)). Points behind a perspective camera give NaN.
  Eigen::Vector2d project(const Eigen::Vector3d& world) const;
  /// Depth along the viewing direction from the eye plane (world units).
  double depth(const Eigen::Vector3d& world) const;
};

/// Resolves `camera` for `scene` (fits the content, picks near and far
/// planes enclosing everything the scene draws). Throws InputError for an
/// image size outside 1..max_image_size, a supersampling factor outside
/// 1..max_supersample, a non-positive or non-finite zoom, a field of view
/// outside (0, 170), a zero up vector or an inverted fit box.
CameraView resolve_camera(const Camera& camera, const RenderScene& scene);

/// Checks the fields resolve_camera checks (same errors), without a scene.
void validate_camera(const Camera& camera);

}  // namespace rrrt::render
