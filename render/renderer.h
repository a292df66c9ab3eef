#pragma once
// Offscreen rendering of a RenderScene to an image (OSMesa, no display).
#include "render/camera.h"
#include "render/image.h"
#include "render/render_scene.h"

namespace rrrt::render {

/// Renders `scene` as seen by `camera` into a camera.width x camera.height
/// RGBA image (row 0 at the top).
///
/// Offscreen and headless: an OSMesa software context (Mesa's llvmpipe), no
/// window system, no DISPLAY. Each call creates and destroys its own
/// context, so it is safe to call repeatedly in one process, and from
/// several threads (each call uses its own context on its own thread).
///
/// Looks: per-face normals and two-sided lighting (a key, a fill and a rim
/// light fixed to the camera, so every view is lit alike), depth test;
/// translucent meshes drawn after opaque ones without depth writes
/// (unsorted, so overlapping translucent surfaces blend in draw order), then
/// lines and points (RenderScene gives the full order); supersampled
/// antialiasing (camera.supersample^2 samples per pixel, averaged in linear
/// light). Large images are rendered in tiles, so memory stays bounded and
/// any size up to max_image_size works at any supersampling factor.
///
/// Throws InputError for an invalid camera (see validate_camera);
/// std::runtime_error when OSMesa cannot create a context or reports a GL
/// error. Instances with a null mesh and triangles with out-of-range
/// indices are skipped.
Image render(const RenderScene& scene, const Camera& camera);

/// The same, also returning the resolved view (for projecting points).
Image render(const RenderScene& scene, const Camera& camera, CameraView& view_out);

}  // namespace rrrt::render
