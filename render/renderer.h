#pragma once
// Offscreen rendering of a RenderScene to an image (OSMesa, no display).
#include "render/camera.h"
#include "render/image.h"
#include "render/render_scene.h"

#include <cstddef>
#include <functional>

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

/// Fills frame `index`'s scene and camera (both start empty/default).
using FrameSource = std::function<void(std::size_t index, RenderScene& scene, Camera& camera)>;
/// Receives frame `index`'s image.
using FrameSink = std::function<void(std::size_t index, const Image& image)>;

/// Renders `count` frames in order on the calling thread, each exactly as
/// render() draws it, handing each image to `sink` before the next frame
/// is asked of `source`. For videos: one OSMesa context serves every frame
/// (made again only when a frame needs another buffer size), and a mesh
/// that comes back in a later frame as the same object (the same
/// shared_ptr target, e.g. planning_figure over shared FigureMeshes) is
/// compiled once. Throws what render() throws, and what source and sink
/// throw (the sequence stops there).
void render_sequence(std::size_t count, const FrameSource& source, const FrameSink& sink);

}  // namespace rrrt::render
