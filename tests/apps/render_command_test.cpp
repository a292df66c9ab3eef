// `rrrt render` end to end: a hand-written problem, path and tree to PNG,
// with DISPLAY unset, and every bad input of the issue.
#include "render/image.h"

#include <gtest/gtest.h>

#include "support/scratch_dir.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

using rrrt::test::read_file;

namespace fs = std::filesystem;

struct CommandRun {
  int status = -1;
  std::string out, err;
};

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("DISPLAY");  // the child inherits: no display anywhere
    dir_ = fs::temp_directory_path() / ("rrrt_render_cmd_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("robot.off", box_off(-0.3, -0.3, -0.3, 0.3, 0.3, 0.3));
    write("world.off", box_off(-0.5, -3, -3, 0.5, 3, -1.5));
    write("problem.cfg",
          "[problem]\nrobot = robot.off\nworld = world.off\n"
          "start.x = -2\nstart.y = 0\nstart.z = 0\nstart.theta = 0\nstart.axis.x = 1\nstart.axis.y = 0\nstart.axis.z = "
          "0\n"
          "goal.x = 2\ngoal.y = 1\ngoal.z = 0\ngoal.theta = 1.2\ngoal.axis.x = 0\ngoal.axis.y = 0\ngoal.axis.z = 1\n"
          "volume.min.x = -4\nvolume.min.y = -4\nvolume.min.z = -4\nvolume.max.x = 4\nvolume.max.y = 4\nvolume.max.z = "
          "4\n"
          "[rrrt]\nrobot_origin = mesh\n");
    write("good.path", "-2 0 0 0 0 0 1\n0 0 1.5 0 0 0 1\n2 1 0 0 0 0.5646424733950354 0.8253356149096783\n");
    write("tree.csv",
          "id,parent,tag,time,x,y,z,qx,qy,qz,qw\n0,-1,0,0,-2,0,0,0,0,0,1\n1,0,1,0.1,-1,0.5,1,0,0,0,1\n"
          "2,1,2,0.2,0,0,1.5,0,0,0.3826834323650898,0.9238795325112867\n3,0,3,0.3,-1.5,-1,0.5,1,0,0,0\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string box_off(double x0, double y0, double z0, double x1, double y1, double z1) {
    std::ostringstream s;
    s << "OFF\n8 12 0\n";
    for (int i = 0; i < 8; ++i)
      s << ((i & 1) ? x1 : x0) << " " << ((i & 2) ? y1 : y0) << " " << ((i & 4) ? z1 : z0) << "\n";
    s << "3 0 2 3\n3 0 3 1\n3 4 5 7\n3 4 7 6\n3 0 1 5\n3 0 5 4\n3 2 6 7\n3 2 7 3\n3 0 4 6\n3 0 6 2\n3 1 3 7\n3 1 7 5\n";
    return s.str();
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  CommandRun rrrt(const std::string& args, const std::string& environment = "") const {
    const std::string cmd =
        environment + " '" + RRRT_EXE + "' render " + args + " >'" + path("stdout") + "' 2>'" + path("stderr") + "'";
    CommandRun r;
    const int raw = std::system(cmd.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = read_file(dir_ / "stdout");
    r.err = read_file(dir_ / "stderr");
    return r;
  }

  void expect_bad_input(const std::string& args, const std::string& pattern) {
    const CommandRun r = rrrt(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex(pattern))) << r.err << "\n  expected /" << pattern << "/";
    EXPECT_FALSE(fs::exists(path("out.png"))) << "no PNG after an error: " << args;
    EXPECT_FALSE(fs::exists(path("out.png.tmp"))) << "no partial PNG: " << args;
  }

  fs::path dir_;
};

TEST_F(RenderCommand, DrawsProblemPathAndTree) {
  const CommandRun r = rrrt(path("problem.cfg") + " --path " + path("good.path") + " --tree " + path("tree.csv") +
                            " --out " + path("out.png") + " --size 320x240 --ghosts 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("wrote .*out.png \\(320x240, robot 12 triangles, obstacles 12 "
                                                  "triangles, path 3 poses, tree 4 nodes\\)")))
      << r.out;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const rrrt::render::Image img = rrrt::render::read_png(path("out.png"));
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  const std::uint8_t* corner = img.pixel(0, 0);
  EXPECT_EQ(corner[0] + corner[1] + corner[2], 3 * 255);
  int green = 0, orange = 0, blue = 0, grey = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      const int R = p[0], G = p[1], B = p[2];
      if (G > R + 40 && G > B + 20) ++green;
      if (R > G + 40 && R > B + 80) ++orange;
      if (B > R + 60 && B > G + 20) ++blue;
      if (std::abs(R - G) < 20 && std::abs(G - B) < 25 && R < 235 && R > 60) ++grey;
    }
  EXPECT_GT(green, 200) << "start robot";
  EXPECT_GT(orange, 200) << "goal robot";
  EXPECT_GT(blue, 100) << "path and ghosts";
  EXPECT_GT(grey, 1000) << "obstacle";
}

TEST_F(RenderCommand, CameraOptionsChangeTheImage) {
  ASSERT_EQ(rrrt(path("problem.cfg") + " --out " + path("a.png") + " --size 200x150").status, 0);
  ASSERT_EQ(rrrt(path("problem.cfg") + " --out " + path("b.png") +
                 " --size 200x150 --azimuth 120 --elevation 60 --ortho --zoom 1.5 --transparent --supersample 2 "
                 "--translucent --quiet")
                .status,
            0);
  const auto a = rrrt::render::read_png(path("a.png")), b = rrrt::render::read_png(path("b.png"));
  EXPECT_NE(a.rgba, b.rgba);
  EXPECT_EQ(b.pixel(0, 0)[3], 0) << "transparent background";
}

TEST_F(RenderCommand, PosesOutsideTheBoundsAreDrawnWithAWarning) {
  write("far.path", "-2 0 0 0 0 0 1\n9 0 0 0 0 0 1\n2 1 0 0 0 0 1\n");
  const CommandRun r =
      rrrt(path("problem.cfg") + " --path " + path("far.path") + " --out " + path("out.png") + " --size 120x90");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(
      std::regex_search(r.err, std::regex("warning: .*far.path: 1 of 3 path poses lie outside the problem's bounds "
                                          "\\(first: path poses 1 at 9 0 0\\)")))
      << r.err;
  EXPECT_TRUE(fs::exists(path("out.png")));
}

TEST_F(RenderCommand, BadInput) {
  const std::string cfg = path("problem.cfg"), out = " --out " + path("out.png");
  expect_bad_input(cfg + out + " --size 0x100", "--size: 0x100 is out of range");
  expect_bad_input(cfg + out + " --size 20000x100", "--size: 20000x100 is out of range \\(expected 1 to 16384");
  expect_bad_input(cfg + out + " --size big", "--size: 'big' is not WxH");
  expect_bad_input(cfg + out + " --supersample 0", "--supersample: 0 is out of range");
  expect_bad_input(cfg + out + " --zoom -1", "--zoom");
  expect_bad_input(cfg + out + " --color-by colour", "--color-by: 'colour'");
  expect_bad_input(cfg + out + " --path " + path("missing.path"), "missing.path");
  write("bad.path", "1 2 3 0 0 0\n");
  expect_bad_input(cfg + out + " --path " + path("bad.path"), "bad.path:1");
  expect_bad_input(cfg + out + " --tree " + path("missing.tree"), "missing.tree: cannot open tree file");
  write("bad.tree", "id,parent,tag,time,x,y,z,qx,qy,qz,qw\n0,3,0,0,0,0,0,0,0,0,1\n");
  expect_bad_input(cfg + out + " --tree " + path("bad.tree"), "bad.tree:2: node 0: parent 3");
  write("nomesh.cfg",
        read_file(dir_ / "problem.cfg").replace(read_file(dir_ / "problem.cfg").find("world.off"), 9, "nothere.off"));
  expect_bad_input(path("nomesh.cfg") + out, "nothere.off");
  expect_bad_input(cfg + " --out " + path("no/such/dir/out.png"), "no/such/dir.*does not exist");
  expect_bad_input(cfg + " --out " + path("out.jpg"), "must name a .png file");
  expect_bad_input(cfg, "missing --out");
  expect_bad_input(path("missing.cfg") + out, "missing.cfg");
}

TEST_F(RenderCommand, AMissingRendererModuleIsAClearError) {
  const CommandRun r =
      rrrt(path("problem.cfg") + " --out " + path("out.png"), "RRRT_OSMESA_MODULE='" + path("nothere.so") + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("cannot load the OSMesa renderer module.*nothere\\.so"))) << r.err;
  EXPECT_FALSE(fs::exists(path("out.png")));
  EXPECT_FALSE(fs::exists(path("out.png.tmp")));
}

}  // namespace
