// render_sequence: every frame is the image render() makes of it, though
// the context and the compiled meshes carry over from frame to frame (and
// a frame that needs another buffer size gets a new context).
#include "render/renderer.h"

#include <gtest/gtest.h>

#include "render/render_meshes.h"

#include <stdexcept>
#include <vector>

namespace {

using namespace rrrt::render;

TEST(RenderSequence, EachFrameIsWhatRenderDraws) {
  const auto block = rrrt::render::test::shared_box({-1, -1, -1}, {1, 1, 1});
  const auto floor = rrrt::render::test::shared_box({-3, -3, -1.5}, {3, 3, -1.2});
  auto frame = [&](std::size_t i, RenderScene& scene, Camera& camera) {
    MeshInstance fixed;
    fixed.mesh = floor;
    fixed.outline = true;
    MeshInstance moving;
    moving.mesh = block;
    moving.color = palette::ghost;
    moving.transform(0, 3) = 0.5 * static_cast<double>(i);
    scene.meshes = {fixed, moving};
    Polyline line;
    line.points = {{-2, -2, 0}, {2, 2, static_cast<double>(i)}};
    scene.polylines.push_back(line);
    camera.width = i == 2 ? 90 : 80;  // frame 2 needs another buffer
    camera.height = 60;
    camera.supersample = 2;
    camera.azimuth_deg = 30.0 + 10.0 * static_cast<double>(i);
  };
  std::vector<Image> sequence;
  render_sequence(4, frame, [&](std::size_t i, const Image& image) {
    EXPECT_EQ(i, sequence.size());
    sequence.push_back(image);
  });
  ASSERT_EQ(sequence.size(), 4u);
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    RenderScene scene;
    Camera camera;
    frame(i, scene, camera);
    const Image alone = render(scene, camera);
    EXPECT_EQ(sequence[i].width, alone.width) << i;
    EXPECT_TRUE(sequence[i].rgba == alone.rgba) << "frame " << i << " differs from render()";
  }
  EXPECT_FALSE(sequence[0].rgba == sequence[1].rgba) << "the frames differ";
}

TEST(RenderSequence, StopsAtTheFirstError) {
  int drawn = 0;
  EXPECT_THROW(render_sequence(
                   3,
                   [](std::size_t i, RenderScene& scene, Camera& camera) {
                     scene.points.push_back({});
                     camera.width = i == 1 ? 0 : 40;  // invalid: InputError
                     camera.height = 30;
                   },
                   [&](std::size_t, const Image&) { ++drawn; }),
               std::exception);
  EXPECT_EQ(drawn, 1);
}

}  // namespace
