#pragma once
// The seam between rrrt_render and its OSMesa module. OSMesa brings in
// libLLVM, whose dynamic linking costs tens of milliseconds at every process start:
// so the GL code is built as a module of its own (rrrt_osmesa), which
// render() opens with dlopen on the first drawing. A run that draws nothing
// (planning, benchmarks, most tests) never loads OSMesa.
//
// Internal to render/ (not installed: the module is, its header is not).
#include "render/camera.h"
#include "render/image.h"
#include "render/render_scene.h"
#include "render/renderer.h"

#include <cstddef>

namespace rrrt::render {

/// The module's one entry point, found by this name: render() with the
/// resolved view, throwing what render() documents.
inline constexpr const char* kOsmesaEntryPoint = "rrrt_osmesa_render";
using OsmesaEntryPoint = void (*)(const RenderScene* scene, const Camera* camera, CameraView* view_out,
                                  Image* image_out);
/// render_sequence(): `count` frames in one context.
inline constexpr const char* kOsmesaSequenceEntryPoint = "rrrt_osmesa_render_sequence";
using OsmesaSequenceEntryPoint = void (*)(std::size_t count, const FrameSource* source, const FrameSink* sink);

}  // namespace rrrt::render
