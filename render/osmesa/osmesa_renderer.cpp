// The only translation unit that includes OSMesa/GL: legacy fixed-function
// OpenGL into an offscreen OSMesa buffer (Mesa's llvmpipe), no display.
// Built as the module rrrt_osmesa, which render/renderer.cpp opens on the
// first drawing (see osmesa_module.h).
#include "render/osmesa/osmesa_module.h"
#include "render/renderer.h"

#include "render/distinct_triangles.h"
#include "render/downsample.h"
#include "render/feature_edges.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace rrrt::render {

namespace {

/// Supersampled pixels per tile side (interior, before the margin): keeps the
/// offscreen buffer small whatever the image size and supersampling factor.
constexpr int kTileSamples = 2048;

/// One OSMesa context bound to its own RGBA8 buffer; destroyed on scope exit.
class OsmesaContext {
 public:
  OsmesaContext(int width, int height)
      : width_(width),
        height_(height),
        buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context_) throw std::runtime_error("render: OSMesaCreateContextExt failed");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("render: OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                               std::to_string(height) + " buffer");
    }
    // Row 0 of the buffer is the top of the image (OSMesa's default is bottom-up).
    OSMesaPixelStore(OSMESA_Y_UP, 0);
  }
  ~OsmesaContext() {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
  }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  const std::uint8_t* pixels() const { return buffer_.data(); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  OSMesaContext context_ = nullptr;
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;
};

void check_gl(const char* where) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
    throw std::runtime_error(std::string("render: OpenGL error ") + std::to_string(error) + " in " + where);
}

void set_color(const Color& c) { glColor4f(c.r, c.g, c.b, c.a); }

GLuint compile_faces(const geometry::TriangleMesh& mesh) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  for (const std::size_t f : distinct_triangles(mesh, weld_vertices(mesh))) {
    const auto& t = mesh.triangles[f];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    if (!(len > 0) || !std::isfinite(len)) continue;  // zero area: covers no pixels
    // The normal follows the corner order; two-sided lighting flips it for
    // faces seen from behind, so any soup orientation shades correctly.
    glNormal3d(n.x() / len, n.y() / len, n.z() / len);
    glVertex3d(a.x(), a.y(), a.z());
    glVertex3d(b.x(), b.y(), b.z());
    glVertex3d(c.x(), c.y(), c.z());
  }
  glEnd();
  glEndList();
  return list;
}

GLuint compile_edges(const geometry::TriangleMesh& mesh, double crease_angle_deg) {
  const std::vector<Eigen::Vector3d> ends = feature_edges(mesh, crease_angle_deg);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_LINES);
  for (const auto& p : ends) glVertex3d(p.x(), p.y(), p.z());
  glEnd();
  glEndList();
  return list;
}

void setup_lights() {
  // Directions in eye space (x right, y up, z toward the viewer), set with an
  // identity modelview so the lights move with the camera: every view is lit
  // alike. A key light from the upper left, a fill from the right, a weak
  // headlight so faces seen edge-on from the key do not go flat.
  const GLfloat ambient[] = {0.30f, 0.30f, 0.31f, 1.f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  struct Light {
    GLenum id;
    GLfloat direction[4];
    GLfloat diffuse;
    GLfloat specular;
  };
  const Light lights[] = {
      {GL_LIGHT0, {-0.45f, 0.65f, 0.62f, 0.f}, 0.62f, 0.22f},
      {GL_LIGHT1, {0.75f, -0.15f, 0.55f, 0.f}, 0.26f, 0.0f},
      {GL_LIGHT2, {0.f, 0.f, 1.f, 0.f}, 0.16f, 0.0f},
  };
  const GLfloat zero[] = {0.f, 0.f, 0.f, 1.f};
  for (const auto& l : lights) {
    const GLfloat diffuse[] = {l.diffuse, l.diffuse, l.diffuse, 1.f};
    const GLfloat specular[] = {l.specular, l.specular, l.specular, 1.f};
    glLightfv(l.id, GL_POSITION, l.direction);
    glLightfv(l.id, GL_AMBIENT, zero);
    glLightfv(l.id, GL_DIFFUSE, diffuse);
    glLightfv(l.id, GL_SPECULAR, specular);
    glEnable(l.id);
  }
  const GLfloat mat_specular[] = {1.f, 1.f, 1.f, 1.f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.f);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);
}

float clamp_width(double px) { return static_cast<float>(std::clamp(px, 1.0, 255.0)); }

/// The display lists compiled in one context, by mesh: kept while the
/// context lives, so a sequence of frames compiles each mesh once. The
/// cache holds every mesh it compiled, so no other mesh can take its address.
class MeshCache {
 public:
  MeshCache() = default;
  ~MeshCache() {
    for (const auto& [mesh, list] : faces_) glDeleteLists(list.second, 1);
    for (const auto& [key, list] : edges_) glDeleteLists(list.second, 1);
  }
  MeshCache(const MeshCache&) = delete;
  MeshCache& operator=(const MeshCache&) = delete;

  GLuint faces(const std::shared_ptr<const geometry::TriangleMesh>& mesh) {
    auto& entry = faces_[mesh.get()];
    if (!entry.first) entry = {mesh, compile_faces(*mesh)};
    return entry.second;
  }
  GLuint edges(const std::shared_ptr<const geometry::TriangleMesh>& mesh, double crease_angle_deg) {
    auto& entry = edges_[{mesh.get(), crease_angle_deg}];
    if (!entry.first) entry = {mesh, compile_edges(*mesh, crease_angle_deg)};
    return entry.second;
  }

 private:
  using Held = std::pair<std::shared_ptr<const geometry::TriangleMesh>, GLuint>;
  std::map<const geometry::TriangleMesh*, Held> faces_;
  std::map<std::pair<const geometry::TriangleMesh*, double>, Held> edges_;
};

class Drawer {
 public:
  Drawer(const RenderScene& scene, double pixel_scale, MeshCache& cache) : scene_(scene), scale_(pixel_scale) {
    // One display list per distinct mesh, shared by all its instances.
    for (const auto& instance : scene.meshes) {
      faces_.push_back(instance.mesh ? cache.faces(instance.mesh) : 0);
      edges_.push_back(instance.mesh && instance.outline ? cache.edges(instance.mesh, instance.crease_angle_deg) : 0);
    }
    check_gl("compiling meshes");
  }

  /// Draws the whole scene with the current projection and view.
  void draw(const Eigen::Matrix4d& view) {
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(view.data());

    // Opaque surfaces, pushed back a little so their outlines and lines
    // lying on them win the depth test.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_LIGHTING);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.f, 1.f);
    for (std::size_t i = 0; i < scene_.meshes.size(); ++i)
      if (scene_.meshes[i].mesh && scene_.meshes[i].color.a >= 1.f) draw_mesh(i);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_LIGHTING);

    // Blending from here on: antialiased round points, translucent colours.
    // Separate alpha factors keep the destination alpha a correct coverage
    // for transparent backgrounds (the buffer holds premultiplied colour).
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    for (std::size_t i = 0; i < scene_.meshes.size(); ++i)
      if (scene_.meshes[i].mesh && scene_.meshes[i].outline) draw_outline(i);

    // Translucent surfaces without depth writes, so they hide nothing.
    glDepthMask(GL_FALSE);
    glEnable(GL_LIGHTING);
    for (std::size_t i = 0; i < scene_.meshes.size(); ++i)
      if (scene_.meshes[i].mesh && scene_.meshes[i].color.a < 1.f) draw_mesh(i);
    glDisable(GL_LIGHTING);
    glDepthMask(GL_TRUE);

    // Lines and points after them: a path inside several translucent ghosts
    // (two surface layers each) would otherwise fade away. They are still
    // hidden by opaque surfaces in front.
    draw_overlays(false);

    glDisable(GL_DEPTH_TEST);
    draw_overlays(true);
    check_gl("drawing");
  }

 private:
  void draw_mesh(std::size_t i) {
    const MeshInstance& instance = scene_.meshes[i];
    glPushMatrix();
    glMultMatrixd(instance.transform.data());
    set_color(instance.color);
    glCallList(faces_[i]);
    glPopMatrix();
  }

  void draw_outline(std::size_t i) {
    const MeshInstance& instance = scene_.meshes[i];
    glPushMatrix();
    glMultMatrixd(instance.transform.data());
    set_color(instance.outline_color);
    glLineWidth(clamp_width(instance.outline_width_px * scale_));
    glCallList(edges_[i]);
    glPopMatrix();
  }

  void draw_overlays(bool on_top) {
    for (const auto& s : scene_.segments)
      if (s.on_top == on_top) draw_segments(s);
    for (const auto& f : scene_.frames)
      if (f.on_top == on_top) draw_frames(f);
    for (const auto& l : scene_.polylines)
      if (l.on_top == on_top) draw_polyline(l);
    for (const auto& p : scene_.points)
      if (p.on_top == on_top) draw_points(p);
  }

  static void vertex(const Eigen::Vector3d& p) { glVertex3d(p.x(), p.y(), p.z()); }

  void round_dots(const std::vector<Eigen::Vector3d>& at, const std::vector<Color>& colors, const Color& color,
                  double diameter_px) {
    glEnable(GL_POINT_SMOOTH);
    glPointSize(clamp_width(diameter_px));
    glBegin(GL_POINTS);
    set_color(color);
    for (std::size_t i = 0; i < at.size(); ++i) {
      if (colors.size() == at.size()) set_color(colors[i]);
      vertex(at[i]);
    }
    glEnd();
    glDisable(GL_POINT_SMOOTH);
  }

  void draw_polyline(const Polyline& l) {
    if (l.points.empty()) return;
    const double w = l.width_px * scale_;
    glLineWidth(clamp_width(w));
    set_color(l.color);
    glBegin(GL_LINE_STRIP);
    for (const auto& p : l.points) vertex(p);
    glEnd();
    // Round joins and caps: wide GL lines leave notches at corners.
    if (w >= 2.5) round_dots(l.points, {}, l.color, w);
  }

  void draw_segments(const Segments& s) {
    glLineWidth(clamp_width(s.width_px * scale_));
    glBegin(GL_LINES);
    set_color(s.color);
    const std::size_t n = s.endpoints.size() / 2;
    for (std::size_t i = 0; i < n; ++i) {
      if (s.colors.size() == n) set_color(s.colors[i]);
      vertex(s.endpoints[2 * i]);
      vertex(s.endpoints[2 * i + 1]);
    }
    glEnd();
  }

  void draw_points(const Points& p) { round_dots(p.positions, p.colors, p.color, p.size_px * scale_); }

  void draw_frames(const Frames& f) {
    glLineWidth(clamp_width(f.width_px * scale_));
    glBegin(GL_LINES);
    const Color* axis_colors[3] = {&f.x_color, &f.y_color, &f.z_color};
    for (int k = 0; k < 3; ++k) {
      set_color(*axis_colors[k]);
      for (const auto& frame : f.frames) {
        vertex(frame.origin);
        vertex(frame.origin + frame.size * frame.rotation.col(k));
      }
    }
    glEnd();
  }

  const RenderScene& scene_;
  double scale_;
  std::vector<GLuint> faces_;  ///< per instance: its mesh's faces (0: no mesh)
  std::vector<GLuint> edges_;  ///< per instance: its mesh's feature edges (0: no outline)
};

}  // namespace

namespace {

/// One OSMesa context and the meshes compiled in it, for one frame or a
/// sequence of frames on one thread: the context is made again only when a
/// frame needs another buffer size (its display lists then go with it).
class Session {
 public:
  Image render(const RenderScene& scene, const Camera& camera, CameraView& view_out);

 private:
  /// The context for a buf_w x buf_h buffer, current, its fixed state set.
  void make_current(int buf_w, int buf_h);

  std::unique_ptr<OsmesaContext> context_;
  // Destroyed before the context (reverse order), while it is still current.
  std::unique_ptr<MeshCache> cache_;
};

void Session::make_current(int buf_w, int buf_h) {
  if (context_ && context_->width() == buf_w && context_->height() == buf_h) return;
  cache_.reset();
  context_.reset();
  context_ = std::make_unique<OsmesaContext>(buf_w, buf_h);
  cache_ = std::make_unique<MeshCache>();
  glViewport(0, 0, buf_w, buf_h);
  glShadeModel(GL_FLAT);
  glDisable(GL_CULL_FACE);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  setup_lights();
}

Image Session::render(const RenderScene& scene, const Camera& camera, CameraView& view_out) {
  const CameraView view = resolve_camera(camera, scene);
  view_out = view;
  const int k = camera.supersample;
  const long long full_w = static_cast<long long>(camera.width) * k, full_h = static_cast<long long>(camera.height) * k;

  // Tiles of whole output pixels; each rendered with a margin so wide lines
  // and points centred just outside a tile still draw their part inside it
  // (GL drops a point whose centre is outside the viewport).
  const int tile_px = std::max(1, kTileSamples / k);  // output pixels per tile side
  const int tile_w = std::min(camera.width, tile_px) * k, tile_h = std::min(camera.height, tile_px) * k;

  Image image(camera.width, camera.height);
  const double pixel_scale = camera.line_scale * k;
  int margin = 0;  // supersampled pixels, from the widest line or point
  {
    double widest = 1.0;
    for (const auto& i : scene.meshes)
      if (i.outline) widest = std::max(widest, static_cast<double>(i.outline_width_px));
    for (const auto& l : scene.polylines) widest = std::max(widest, static_cast<double>(l.width_px));
    for (const auto& s : scene.segments) widest = std::max(widest, static_cast<double>(s.width_px));
    for (const auto& p : scene.points) widest = std::max(widest, static_cast<double>(p.size_px));
    for (const auto& f : scene.frames) widest = std::max(widest, static_cast<double>(f.width_px));
    margin = static_cast<int>(std::ceil(std::min(255.0, widest * pixel_scale) * 0.5)) + 2;
  }
  const int buf_w = tile_w + 2 * margin, buf_h = tile_h + 2 * margin;
  make_current(buf_w, buf_h);
  const float alpha = camera.transparent_background ? 0.f : camera.background.a;
  // The buffer holds premultiplied colour (see downsample_box).
  glClearColor(camera.background.r * alpha, camera.background.g * alpha, camera.background.b * alpha, alpha);
  Drawer drawer(scene, pixel_scale, *cache_);

  for (long long y0 = 0; y0 < full_h; y0 += tile_h) {
    for (long long x0 = 0; x0 < full_w; x0 += tile_w) {
      // The buffer spans supersampled pixels [x0 - margin, x0 - margin + buf_w)
      // (and likewise in y, downward) of the full image: map that range of the
      // full image's normalized device coordinates onto [-1, 1].
      const double xl = 2.0 * static_cast<double>(x0 - margin) / static_cast<double>(full_w) - 1.0;
      const double xr = 2.0 * static_cast<double>(x0 - margin + buf_w) / static_cast<double>(full_w) - 1.0;
      const double yt = 1.0 - 2.0 * static_cast<double>(y0 - margin) / static_cast<double>(full_h);
      const double yb = 1.0 - 2.0 * static_cast<double>(y0 - margin + buf_h) / static_cast<double>(full_h);
      Eigen::Matrix4d tile = Eigen::Matrix4d::Identity();
      tile(0, 0) = 2.0 / (xr - xl);
      tile(0, 3) = -(xr + xl) / (xr - xl);
      tile(1, 1) = 2.0 / (yt - yb);
      tile(1, 3) = -(yt + yb) / (yt - yb);
      const Eigen::Matrix4d projection = tile * view.projection;
      glMatrixMode(GL_PROJECTION);
      glLoadMatrixd(projection.data());
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      drawer.draw(view.view);
      glFinish();

      const int out_x = static_cast<int>(x0 / k), out_y = static_cast<int>(y0 / k);
      const int out_w = std::min(tile_w / k, camera.width - out_x), out_h = std::min(tile_h / k, camera.height - out_y);
      const std::uint8_t* src =
          context_->pixels() +
          (static_cast<std::size_t>(margin) * static_cast<std::size_t>(buf_w) + static_cast<std::size_t>(margin)) * 4;
      downsample_box(src, buf_w * 4, k, out_w, out_h, image.pixel(out_x, out_y), image.width * 4);
    }
  }
  return image;
}

}  // namespace

}  // namespace rrrt::render

extern "C" __attribute__((visibility("default"))) void rrrt_osmesa_render(const rrrt::render::RenderScene* scene,
                                                                          const rrrt::render::Camera* camera,
                                                                          rrrt::render::CameraView* view_out,
                                                                          rrrt::render::Image* image_out) {
  rrrt::render::Session session;
  *image_out = session.render(*scene, *camera, *view_out);
}

extern "C" __attribute__((visibility("default"))) void rrrt_osmesa_render_sequence(
    std::size_t count, const rrrt::render::FrameSource* source, const rrrt::render::FrameSink* sink) {
  rrrt::render::Session session;
  for (std::size_t i = 0; i < count; ++i) {
    rrrt::render::RenderScene scene;
    rrrt::render::Camera camera;
    (*source)(i, scene, camera);
    rrrt::render::CameraView view;
    const rrrt::render::Image image = session.render(scene, camera, view);
    (*sink)(i, image);
  }
}

// Checked against the loader's type, so that the two cannot drift apart.
static_assert(std::is_same_v<decltype(&rrrt_osmesa_render), rrrt::render::OsmesaEntryPoint>);
static_assert(std::is_same_v<decltype(&rrrt_osmesa_render_sequence), rrrt::render::OsmesaSequenceEntryPoint>);
