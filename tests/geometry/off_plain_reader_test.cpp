// The one-pass OFF reader against CGAL's: the same file read through the
// plain layout and, with a comment line added (which the plain reader
// leaves to the check and CGAL), through CGAL must give the same soup,
// bit for bit, and the same polygon counts.
#include "geometry/off_plain_reader.h"
#include "geometry/mesh_io.h"
#include "support/scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

namespace {

using rrrt::geometry::MeshReadInfo;
using rrrt::geometry::read_mesh;
using rrrt::geometry::TriangleMesh;

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Reads `body` (an OFF file's text after its "OFF" line) both ways and
// compares.
void expect_same_as_cgal(const rrrt::test::ScratchDir& dir, const std::string& body, bool plain_layout = true) {
  const auto plain = dir.path() / "plain.off", commented = dir.path() / "commented.off";
  write_text(plain, "OFF\n" + body);
  write_text(commented, "# a comment sends the file to CGAL's reader\nOFF\n" + body);
  TriangleMesh unused;
  MeshReadInfo fast_info, cgal_info;
  EXPECT_EQ(rrrt::geometry::detail::read_plain_off("OFF\n" + body, plain.string(), unused, fast_info), plain_layout);
  const TriangleMesh fast = read_mesh(plain.string(), &fast_info);
  const TriangleMesh cgal = read_mesh(commented.string(), &cgal_info);
  ASSERT_EQ(fast.vertices.size(), cgal.vertices.size());
  for (std::size_t v = 0; v < fast.vertices.size(); ++v)
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(same_bits(fast.vertices[v][k], cgal.vertices[v][k]))
          << "vertex " << v << " coordinate " << k << ": " << fast.vertices[v][k] << " vs " << cgal.vertices[v][k];
  EXPECT_EQ(fast.triangles, cgal.triangles);
  EXPECT_EQ(fast_info.polygons, cgal_info.polygons);
  EXPECT_EQ(fast_info.polygons_triangulated, cgal_info.polygons_triangulated);
  EXPECT_TRUE(fast_info.vertex_mean == cgal_info.vertex_mean);
}

TEST(OffPlainReader, NumberSpellingsReadAsCgalReadsThem) {
  rrrt::test::ScratchDir dir("rrrt_off_plain");
  expect_same_as_cgal(dir,
                      "5 3 0\n"
                      "0 -0 1e-5\n"
                      ".5 5. -1E+3\n"
                      "0.1 0.2 0.3\n"
                      "123456789012345678901234567890 2.2250738585072014e-308 -7\n"
                      "\t1.7976931348623157e308   3\t-0.0000000000000000001\r\n"
                      "3 0 1 2\n"
                      "4 0 1 2 3\r\n"
                      "5  4 3 2 1 0\n");
}

TEST(OffPlainReader, RandomCoordinatesReadAsCgalReadsThem) {
  rrrt::test::ScratchDir dir("rrrt_off_plain");
  std::mt19937_64 rng(7);  // seeded: the same file every run
  std::string body = "300 200 0\n";
  char buffer[96];
  for (int v = 0; v < 300; ++v) {
    // Digits from 1 to 25 and exponents far apart: round-to-nearest cases of every kind.
    const int digits = 1 + v % 25;
    for (int k = 0; k < 3; ++k) {
      const double x = (static_cast<double>(rng() >> 11) * 0x1p-53 - 0.5) * std::pow(10.0, (v % 41) - 20);
      std::snprintf(buffer, sizeof buffer, k == 2 ? "%.*e\n" : "%.*g ", digits, x);
      body += buffer;
    }
  }
  for (int f = 0; f < 200; ++f)
    body +=
        "3 " + std::to_string(f) + " " + std::to_string((f * 7) % 300) + " " + std::to_string((f * 13) % 300) + "\n";
  expect_same_as_cgal(dir, body);
}

TEST(OffPlainReader, LayoutsItDoesNotTakeStillRead) {
  rrrt::test::ScratchDir dir("rrrt_off_plain");
  // Extra values on a vertex line, a colour after a face, a blank line, a
  // plus sign: the check and CGAL read these, as before.
  expect_same_as_cgal(dir, "3 1 0\n0 0 0 1\n1 0 0\n\n+0 1 0\n3 0 1 2 255 0 0\n", false);
}

}  // namespace
