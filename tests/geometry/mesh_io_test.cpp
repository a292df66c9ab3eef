#include "geometry/mesh_io.h"

#include "geometry/input_error.h"
#include "support/shared_data.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>

namespace fs = std::filesystem;
using rrrt::geometry::MeshFormat;
using rrrt::geometry::MeshReadInfo;
using rrrt::geometry::read_mesh;
using rrrt::geometry::TriangleMesh;
using rrrt::geometry::write_mesh;

namespace {

class MeshIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rrrt_mesh_io_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& body) {
    const auto path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << body;
    return path;
  }

  // Expects read_mesh(path) to throw an InputError naming the file and
  // matching `pattern`.
  void expect_error(const std::string& path, const std::string& pattern) {
    try {
      read_mesh(path);
      ADD_FAILURE() << "expected an InputError matching '" << pattern << "' for " << path;
    } catch (const rrrt::InputError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << "message: " << e.what();
      EXPECT_NE(std::string(e.what()).find(fs::path(path).filename().string()), std::string::npos) << e.what();
    }
  }

  void expect_error(const std::string& name, const std::string& body, const std::string& pattern) {
    expect_error(write(name, body), pattern);
  }

  fs::path dir_;
};

// Little-endian binary writers for STL and PLY.
template <typename T>
void put(std::string& out, T value, bool big_endian = false) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian)
    for (std::size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(bytes[k], bytes[sizeof(T) - 1 - k]);
  out.append(bytes, sizeof(T));
}

std::string binary_stl(const std::vector<std::array<float, 9>>& triangles) {
  std::string out(80, ' ');
  put<std::uint32_t>(out, static_cast<std::uint32_t>(triangles.size()));
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) put<float>(out, 0.0f);  // normal
    for (float v : t) put<float>(out, v);
    put<std::uint16_t>(out, 0);
  }
  return out;
}

TriangleMesh awkward_mesh() {
  TriangleMesh m;
  // Values that do not survive a short decimal print: exactness of the round trip.
  m.vertices = {{0.1, 0.2, 0.3},
                {1.0 / 3.0, -2.0 / 7.0, 1e-300},
                {1e6 + 0.1, std::nextafter(1.0, 2.0), -5e-324},
                {-123456.789012345678, 3.0, 4.0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {3, 2, 1}};
  return m;
}

}  // namespace

// ---------------------------------------------------------------- round trips

TEST_F(MeshIoTest, ObjAndOffRoundTripBitExactly) {
  const TriangleMesh m = awkward_mesh();
  for (const char* name : {"m.obj", "m.off", "M.OFF"}) {
    const std::string path = (dir_ / name).string();
    write_mesh(m, path);
    MeshReadInfo info;
    const TriangleMesh r = read_mesh(path, &info);
    ASSERT_EQ(r.vertices.size(), m.vertices.size()) << name;
    for (std::size_t v = 0; v < m.vertices.size(); ++v)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(r.vertices[v][k], m.vertices[v][k]) << name << " vertex " << v;
    EXPECT_EQ(r.triangles, m.triangles) << name;
    EXPECT_EQ(r.name, path);
    EXPECT_FALSE(info.float_coordinates);
    EXPECT_EQ(info.polygons, 3u);
    EXPECT_EQ(info.polygons_triangulated, 0u);
  }
  EXPECT_FALSE(fs::exists(dir_ / "m.obj.tmp"));
}

TEST_F(MeshIoTest, WriteMeshReplacesAtomicallyAndRejectsOtherFormats) {
  const std::string path = (dir_ / "w.off").string();
  write_mesh(awkward_mesh(), path);
  TriangleMesh small;
  small.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  small.triangles = {{0, 1, 2}};
  write_mesh(small, path);
  EXPECT_EQ(read_mesh(path).triangles.size(), 1u);
  EXPECT_THROW(write_mesh(small, (dir_ / "w.stl").string()), rrrt::InputError);
  small.triangles = {{0, 1, 3}};
  EXPECT_THROW(write_mesh(small, path), rrrt::InputError);
  EXPECT_EQ(read_mesh(path).triangles.size(), 1u);  // the old file is untouched
  EXPECT_THROW(write_mesh(small, (dir_ / "no_such_dir" / "x.obj").string()), rrrt::InputError);
}

TEST_F(MeshIoTest, ReadsAsciiStlAndGivesEqualPointsOneIndex) {
  const std::string body =
      "solid two\n"
      "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n"
      "    endloop\n  endfacet\n"
      "  facet normal 0 0 1\n    outer loop\n      vertex 1 0 0\n      vertex 1 1 0\n      vertex 0 1 0.1\n"
      "    endloop\n  endfacet\n"
      "endsolid two\n";
  MeshReadInfo info;
  const TriangleMesh m = read_mesh(write("a.stl", body), &info);
  EXPECT_EQ(info.format, MeshFormat::Stl);
  EXPECT_FALSE(info.float_coordinates);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.vertices.size(), 5u);  // (1,0,0) shared; (0,1,0) and (0,1,0.1) differ
  EXPECT_EQ(m.triangles[0][1], m.triangles[1][0]);
  EXPECT_EQ(m.corner(1, 2), Eigen::Vector3d(0, 1, 0.1));  // ASCII STL is read in double
}

TEST_F(MeshIoTest, ReadsBinaryStlIncludingOneStartingWithSolid) {
  std::string body = binary_stl({{{0, 0, 0, 1, 0, 0, 0, 1, 0}}, {{1, 0, 0, 1, 1, 0, 0.1f, 1, 0}}});
  MeshReadInfo info;
  TriangleMesh m = read_mesh(write("b.stl", body), &info);
  EXPECT_TRUE(info.float_coordinates);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.corner(1, 2).x(), static_cast<double>(0.1f));
  // Some exporters begin the 80-byte header with "solid ".
  body.replace(0, 6, "solid ");
  m = read_mesh(write("c.stl", body));
  EXPECT_EQ(m.triangles.size(), 2u);
}

TEST_F(MeshIoTest, ReadsAsciiAndBinaryPly) {
  const std::string header =
      "element vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string ascii =
      "ply\nformat ascii 1.0\ncomment hand-written\n" + header + "0 0 0\n1 0 0\n0 1 0\n0.1 0.2 0.3\n3 0 1 2\n3 0 2 3\n";
  MeshReadInfo info;
  TriangleMesh m = read_mesh(write("a.ply", ascii), &info);
  EXPECT_FALSE(info.float_coordinates);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.vertices[3], Eigen::Vector3d(0.1, 0.2, 0.3));

  for (bool big : {false, true}) {
    std::string body = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list uchar uint vertex_indices\nend_header\n";
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.1f}) put<float>(body, v, big);
    put<std::uint8_t>(body, 3);
    for (std::uint32_t i : {0u, 1u, 2u}) put<std::uint32_t>(body, i, big);
    m = read_mesh(write(big ? "be.ply" : "le.ply", body), &info);
    EXPECT_TRUE(info.float_coordinates);
    ASSERT_EQ(m.triangles.size(), 1u);
    EXPECT_EQ(m.corner(0, 2), Eigen::Vector3d(0, 1, static_cast<double>(0.1f))) << (big ? "big" : "little");
  }
}

TEST_F(MeshIoTest, FanTriangulatesPolygons) {
  // A quad and a pentagon (OFF), a quad with texture/normal indices (OBJ),
  // a quad (PLY): fans from the first corner.
  MeshReadInfo info;
  TriangleMesh m = read_mesh(write("p.off",
                                   "OFF\n# comment line\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 2 0\n"
                                   "4 0 1 2 3\n5 0 1 4 5 2  255 0 0\n"),
                             &info);
  EXPECT_EQ(info.polygons, 2u);
  EXPECT_EQ(info.polygons_triangulated, 2u);
  const std::vector<TriangleMesh::Triangle> off_expected{{0, 1, 2}, {0, 2, 3}, {0, 1, 4}, {0, 4, 5}, {0, 5, 2}};
  EXPECT_EQ(m.triangles, off_expected);

  m = read_mesh(write("p.obj",
                      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\ng quad\n"
                      "f 1/1/1 2/1/1 3/1/1 4/1/1\n"),
                &info);
  const std::vector<TriangleMesh::Triangle> quad{{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(m.triangles, quad);
  EXPECT_EQ(info.polygons_triangulated, 1u);

  m = read_mesh(write("p.ply",
                      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list uchar int vertex_index\nend_header\n"
                      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"));
  EXPECT_EQ(m.triangles, quad);
}

TEST_F(MeshIoTest, KeepsDegenerateAndDuplicateTrianglesAndUnusedVertices) {
  const TriangleMesh m = read_mesh(write("d.off",
                                         "OFF\n4 4 0\n0 0 0\n1 0 0\n2 0 0\n0 0 0\n"
                                         "3 0 1 2\n3 0 0 1\n3 0 1 3\n3 2 1 0\n"));
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 4u);
  EXPECT_EQ(m.triangles[1], (TriangleMesh::Triangle{0, 0, 1}));
}

TEST_F(MeshIoTest, ReadsObjRelativeIndices) {
  const TriangleMesh m = read_mesh(write("r.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf 1 2 -1\n"));
  const std::vector<TriangleMesh::Triangle> expected{{0, 1, 2}, {0, 1, 3}};
  EXPECT_EQ(m.triangles, expected);
}

// Regression (bad-input corpus): CGAL's OBJ reader stops a face at a token
// it cannot parse and keeps the corners before it, so "f 1 2 3x 4" used to
// load as the triangle (1 2 3) without a word; an overflowing index loaded
// as a face of fewer corners. Both are errors now; a trailing comment and
// the v/vt/vn forms still read.
TEST_F(MeshIoTest, ObjFaceTokensAreIndicesOrErrors) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  expect_error("x.obj", v + "f 1 2 3x 4\n", ":5: face corner '3x' is not a vertex index");
  expect_error("h.obj", v + "f 1 2 99999999999999999999\n", ":5: face index '99999999999999999999' is out of range");
  const TriangleMesh m = read_mesh(write("ok.obj", v + "f 1/1 2//1 3/1/1 # a comment\n"));
  const std::vector<TriangleMesh::Triangle> expected{{0, 1, 2}};
  EXPECT_EQ(m.triangles, expected);
}

#if RRRT_WITH_ASSIMP
// ---------------------------------------------------------------- COLLADA

namespace {

// A triangle and a line at one node, a quad (polylist) at a child node.
std::string small_collada(const std::string& up_axis) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><up_axis>)" +
         up_axis + R"(</up_axis></asset>
  <library_geometries>
    <geometry id="g1">
      <mesh>
        <source id="g1-pos">
          <float_array id="g1-arr" count="9">0 0 0 1 0 0 0 1 0</float_array>
          <technique_common><accessor source="#g1-arr" count="3" stride="3">
            <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
          </accessor></technique_common>
        </source>
        <vertices id="g1-vtx"><input semantic="POSITION" source="#g1-pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#g1-vtx" offset="0"/><p>0 1 2</p></triangles>
        <lines count="1"><input semantic="VERTEX" source="#g1-vtx" offset="0"/><p>0 2</p></lines>
      </mesh>
    </geometry>
    <geometry id="g2">
      <mesh>
        <source id="g2-pos">
          <float_array id="g2-arr" count="12">0 0 0 2 0 0 2 2 0 0 2 0</float_array>
          <technique_common><accessor source="#g2-arr" count="4" stride="3">
            <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
          </accessor></technique_common>
        </source>
        <vertices id="g2-vtx"><input semantic="POSITION" source="#g2-pos"/></vertices>
        <polylist count="1"><input semantic="VERTEX" source="#g2-vtx" offset="0"/><vcount>4</vcount><p>0 1 2 3</p></polylist>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="outer" name="outer">
        <matrix>1 0 0 10  0 1 0 20  0 0 1 30  0 0 0 1</matrix>
        <instance_geometry url="#g1"/>
        <node id="inner" name="inner">
          <matrix>0 -1 0 0  1 0 0 0  0 0 1 5  0 0 0 1</matrix>
          <instance_geometry url="#g2"/>
        </node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

bool contains_point(const TriangleMesh& m, const Eigen::Vector3d& p) {
  for (const auto& t : m.triangles)
    for (int k : t)
      if ((m.vertices[static_cast<std::size_t>(k)] - p).norm() == 0) return true;
  return false;
}

}  // namespace

TEST_F(MeshIoTest, ColladaAppliesNodeTransformsAndZUpRotation) {
  MeshReadInfo info;
  const TriangleMesh m = read_mesh(write("s.dae", small_collada("Z_UP")), &info);
  EXPECT_EQ(info.format, MeshFormat::Collada);
  EXPECT_TRUE(info.float_coordinates);
  EXPECT_EQ(m.triangles.size(), 3u);       // the triangle and the quad in two
  EXPECT_EQ(info.skipped_primitives, 1u);  // the line
  // outer maps (1,0,0) to (11,20,30); Z_UP's root rotation (x,y,z) -> (x,z,-y).
  EXPECT_TRUE(contains_point(m, {11, 30, -20}));
  EXPECT_TRUE(contains_point(m, {10, 30, -21}));  // (0,1,0) -> (10,21,30)
  // inner: (2,0,0) -> rotate 90 deg about z -> (0,2,0) -> +(0,0,5) -> outer -> (10,22,35) -> (10,35,-22).
  EXPECT_TRUE(contains_point(m, {10, 35, -22}));
  EXPECT_TRUE(contains_point(m, {8, 35, -22}));  // (2,2,0) -> (-2,2,5) -> (8,22,35)
  // OMPL.app's mean: every vertex of every mesh, the line's two vertices too.
  EXPECT_EQ(info.vertex_mean_count, 3u + 2u + 4u);
}

TEST_F(MeshIoTest, ColladaYUpHasNoRootRotation) {
  const TriangleMesh m = read_mesh(write("y.dae", small_collada("Y_UP")));
  EXPECT_TRUE(contains_point(m, {11, 20, 30}));
}

TEST(MeshIoShared, ReadsOmplAppMeshes) {
  const std::string dir = rrrt::test::omplapp_dir();
  RRRT_REQUIRE_SHARED_FILE(dir + "/alpha_robot.dae");
  MeshReadInfo info;
  const TriangleMesh robot = read_mesh(dir + "/alpha_robot.dae", &info);
  EXPECT_EQ(robot.triangles.size(), 2016u);
  EXPECT_EQ(info.skipped_primitives, 3560u);
  EXPECT_EQ(info.vertex_mean_count, 10248u);
  const TriangleMesh cubicles = read_mesh(dir + "/cubicles_robot.dae", &info);
  EXPECT_EQ(cubicles.triangles.size(), 40u);
  // The cfg's start position is the robot's mean (its start rotation is the identity).
  EXPECT_LT((info.vertex_mean - Eigen::Vector3d(-4.96, -40.62, 70.57)).norm(), 0.01);
}

#else
TEST_F(MeshIoTest, ColladaWithoutAssimpIsAClearError) {
  expect_error("s.dae", "<?xml version=\"1.0\"?><COLLADA/>",
               "COLLADA \\(.dae\\) files need assimp.*RRRT_WITH_ASSIMP=OFF");
}
#endif

// ---------------------------------------------------------------- bad input

TEST_F(MeshIoTest, RejectsMissingEmptyAndUnknownFiles) {
  expect_error((dir_ / "missing.obj").string(), "does not exist");
  expect_error("empty.off", "", "empty mesh file");
  expect_error("blank.off", "  \n\n# only a comment\n", "empty OFF file");
  expect_error("mesh.xyz", "v 0 0 0\n", "unknown mesh file extension '.xyz'");
  expect_error("noext", "v 0 0 0\n", "unknown mesh file extension");
  fs::create_directories(dir_ / "dir.obj");
  expect_error((dir_ / "dir.obj").string(), "not a regular file");
}

TEST_F(MeshIoTest, RejectsMalformedOff) {
  expect_error("h.off", "OFX\n3 1 0\n", "not an OFF file");
  expect_error("c.off", "COFF\n3 1 0\n0 0 0 255 0 0\n", "unsupported OFF variant 'COFF'");
  expect_error("b.off", "OFF BINARY\n", "unsupported OFF variant 'OFF BINARY'");
  expect_error("n.off", "OFF\n3 1\n0 0 0\n", ":2: malformed OFF counts");
  expect_error("neg.off", "OFF\n-1 1 0\n", "malformed OFF counts");
  expect_error("huge.off", "OFF\n99999999999 1 0\n", "more than rrrt can index");
  expect_error("t.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n", "ends after 2 of 4 vertices");
  expect_error("tf.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "ends after 1 of 2 faces");
  expect_error("v.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", ":4: vertex 1 has 2 values");
  expect_error("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", ":4: vertex 1: 'nan' is not a finite");
  expect_error("inf.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", "'inf' is not a finite");
  expect_error("big.off", "OFF\n3 1 0\n0 0 0\n1 1e999 0\n0 1 0\n3 0 1 2\n", "'1e999' is not a finite");
  expect_error("k.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", ":6: face 0 has 2 corners");
  expect_error("km.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n", "corner count '-1'");
  expect_error("kk.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n",
               "declares 1000000000 corners but lists 3");
  expect_error("r.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ":6: face 0: vertex index 3 is out of range");
  expect_error("rn.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "vertex index -1 is out of range");
  expect_error("rf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n", "'1.5' is not a whole number");
  expect_error("none.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces");
}

TEST_F(MeshIoTest, RejectsMalformedObj) {
  expect_error("r.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
               ":4: face index 4 is out of range \\(the file has 3 vertices, numbered from 1\\)");
  expect_error("r2.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 5\n", ":4: face index 5 is out of range");
  expect_error("z.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", ":4: face index 0");
  expect_error("rel.obj", "v 0 0 0\nf -2 1 1\n", ":2: relative face index -2");
  expect_error("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "face 0 has 2 corners");
  expect_error("v.obj", "v 0 0 0\nv 1 0\nf 1 2 3\n", ":2: vertex line needs x y z");
  expect_error("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", ":2: vertex coordinate 'nan'");
  expect_error("kw.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nf 1 2 3\n", ":4: unrecognized OBJ statement 'l'");
  expect_error("nof.obj", "v 0 0 0\nv 1 0 0\n", "no faces");
  expect_error("bin.obj", std::string("\x7f\x45\x4c\x46\x02\x01\x01\x00\x00\x00", 10), "unrecognized OBJ statement");
}

TEST_F(MeshIoTest, RejectsMalformedStl) {
  expect_error("short.stl", "not an stl", "too short");
  expect_error("garbage.stl", std::string(100, 'x'), "binary STL header says \\d+ triangles.*file has 100 bytes");
  std::string body = binary_stl({{{0, 0, 0, 1, 0, 0, 0, 1, 0}}, {{1, 0, 0, 1, 1, 0, 0, 1, 0}}});
  expect_error("trunc.stl", body.substr(0, body.size() - 10),
               "says 2 triangles, which take 184 bytes, but the file has 174");
  expect_error("trail.stl", body + "xx", "the file has 186 bytes");
  expect_error("nan.stl", binary_stl({{{0, 0, 0, 1, std::numeric_limits<float>::quiet_NaN(), 0, 0, 1, 0}}}),
               "triangle 0 has a non-finite vertex coordinate");
  expect_error("inf.stl", binary_stl({{{0, 0, 0, 1, 0, 0, 0, std::numeric_limits<float>::infinity(), 0}}}),
               "non-finite");
  expect_error("empty.stl", binary_stl({}), "no faces");
  const std::string facet =
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  expect_error("at.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n",
               ":2: ASCII STL ends inside a facet");
  expect_error("noend.stl", "solid x\n" + facet, "no 'endsolid'");
  expect_error("anan.stl", "solid x\n" + facet + "facet normal 0 0 1\nouter loop\nvertex 0 0 nan\n",
               ":11: vertex coordinate 'nan'");
  expect_error("quad.stl",
               "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\n"
               "endloop\nendfacet\nendsolid x\n",
               ":2: facet has 4 vertices");
  expect_error("nofacet.stl", "solid x\nendsolid x\n", "no faces");
}

TEST_F(MeshIoTest, RejectsMalformedPly) {
  const std::string vertex3 = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string face1 = "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string ok_data = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  expect_error("sig.ply", "plx\n", ":1: not a PLY file");
  expect_error("fmt.ply", "ply\nformat text 1.0\n", ":2: unknown PLY format 'text'");
  expect_error("hdr.ply", "ply\nformat ascii 1.0\n" + vertex3, "no 'end_header'");
  expect_error("prop.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 3\nend_header\n",
               ":3: PLY property declared before any element");
  expect_error("type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty int64 x\nend_header\n",
               ":4: unknown PLY property type");
  expect_error("int.ply",
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty int x\nproperty int y\nproperty int z\n" + face1 +
                   "end_header\n" + ok_data,
               ":3: PLY element 'vertex' needs a float or double property 'x'");
  expect_error("noidx.ply",
               "ply\nformat ascii 1.0\n" + vertex3 +
                   "element face 1\nproperty list uchar uchar vertex_indices\nend_header\n" + ok_data,
               "needs a list property vertex_indices");
  expect_error("trunc.ply", "ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n",
               "element 'vertex' item 2: file ends before property 'x'");
  expect_error("nan.ply", "ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
               ":11: PLY element 'vertex' item 1: property 'y': 'nan' is not a finite float");
  expect_error("huge.ply",
               "ply\nformat ascii 1.0\n" + vertex3 +
                   "element face 1\nproperty list int int vertex_indices\nend_header\n" +
                   "0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n",
               "list 'vertex_indices' has length 2000000000, more than the file holds");
  expect_error("range.ply", "ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n",
               "face 0 corner 2 refers to vertex 5, but the file has 3 vertices");
  expect_error("two.ply", "ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
               "face 0 has 2 corners");
  expect_error("noface.ply", "ply\nformat ascii 1.0\n" + vertex3 + "end_header\n0 0 0\n1 0 0\n0 1 0\n", "no faces");

  std::string binary = "ply\nformat binary_little_endian 1.0\n" + vertex3 +
                       "element face 1\nproperty list int uint vertex_indices\nend_header\n";
  for (float v : {0.f, 0.f, 0.f, 1.f, std::numeric_limits<float>::infinity(), 0.f, 0.f, 1.f, 0.f})
    put<float>(binary, v);
  std::string with_face = binary;
  put<std::int32_t>(with_face, 3);
  for (std::uint32_t i : {0u, 1u, 2u}) put<std::uint32_t>(with_face, i);
  expect_error("binf.ply", with_face, "vertex 1 has a non-finite coordinate");
  std::string negative = binary;
  put<std::int32_t>(negative, -1);
  expect_error("bneg.ply", negative, "list 'vertex_indices' has negative length -1 \\(at byte");
  expect_error("btrunc.ply", binary.substr(0, binary.size() - 2), "file ends inside property 'z'");
}

#if RRRT_WITH_ASSIMP
TEST_F(MeshIoTest, RejectsBadCollada) {
  expect_error("x.dae", "<?xml version=\"1.0\"?><COLLADA>", "cannot import COLLADA file");
  expect_error("t.dae", small_collada("Z_UP").substr(0, 900), "cannot import COLLADA file");
  std::string lines_only = small_collada("Z_UP");
  const auto tri = lines_only.find("<triangles");
  lines_only.erase(tri, lines_only.find("</triangles>") + 12 - tri);
  const auto poly = lines_only.find("<polylist");
  lines_only.erase(poly, lines_only.find("</polylist>") + 11 - poly);
  expect_error("lines.dae", lines_only, "no triangles");
  std::string nan = small_collada("Z_UP");
  nan.replace(nan.find("0 0 0 1 0 0 0 1 0"), 17, "0 0 0 1 0 0 0 1 nan");
  expect_error("nan.dae", nan, "non-finite");
  // assimp 5.2 loops forever on these; they are rejected before it runs.
  std::string letter = small_collada("Z_UP");
  letter.replace(letter.find("<p>0 1 2</p>"), 12, "<p>0 x 2</p>");
  expect_error("letter.dae", letter, ":\\d+: COLLADA <p> holds 'x'");
  std::string vcount = small_collada("Z_UP");
  vcount.replace(vcount.find("<vcount>4</vcount>"), 18, "<vcount>4.</vcount>");
  expect_error("vcount.dae", vcount, "COLLADA <vcount> holds '.'");
  std::string control = small_collada("Z_UP");
  control.replace(control.find("<p>0 1 2</p>"), 12, "<p>0 1\x1f 2</p>");
  expect_error("control.dae", control, "control character 0x1f");
}
#endif
