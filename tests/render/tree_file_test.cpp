// The tree file format: round trip and every documented error.
#include "render/tree_file.h"

#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace rrrt::render {
namespace {

TreeDrawing sample_tree() {
  TreeDrawing tree;
  TreeDrawing::Node root;
  root.pose.translation = Eigen::Vector3d(1.5, 2, 0.25);
  tree.nodes.push_back(root);
  TreeDrawing::Node a;
  a.parent = 0;
  a.tag = kTagRetracted;
  a.time = 0.0132;
  a.pose = geometry::Pose(Eigen::Vector3d(0.1, 1.0 / 3.0, -7e-9),
                          Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())));
  tree.nodes.push_back(a);
  TreeDrawing::Node b = a;
  b.parent = 0;
  b.tag = 17;
  b.time = 2.5;
  tree.nodes.push_back(b);
  TreeDrawing::Node second_root;
  second_root.time = 3;
  tree.nodes.push_back(second_root);
  return tree;
}

TEST(TreeFile, RoundTripIsExact) {
  const TreeDrawing tree = sample_tree();
  std::stringstream s;
  write_tree(tree, s);
  const TreeDrawing back = read_tree(s, "mem");
  ASSERT_EQ(back.nodes.size(), tree.nodes.size());
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    EXPECT_EQ(back.nodes[i].parent, tree.nodes[i].parent);
    EXPECT_EQ(back.nodes[i].tag, tree.nodes[i].tag);
    EXPECT_EQ(back.nodes[i].time, tree.nodes[i].time);
    EXPECT_EQ(back.nodes[i].pose.translation, tree.nodes[i].pose.translation);
    EXPECT_NEAR(back.nodes[i].pose.rotation.angularDistance(tree.nodes[i].pose.rotation), 0.0, 1e-15);
  }
}

TEST(TreeFile, WrittenTextIsTheDocumentedFormat) {
  std::stringstream s;
  write_tree(sample_tree(), s);
  std::string line;
  std::getline(s, line);
  EXPECT_EQ(line[0], '#');
  std::getline(s, line);
  EXPECT_EQ(line, "id,parent,tag,time,x,y,z,qx,qy,qz,qw");
  std::getline(s, line);
  EXPECT_EQ(line, "0,-1,0,0,1.5,2,0.25,0,0,0,1");
}

TEST(TreeFile, AcceptsWhitespaceCommentsAndBlankLines) {
  std::istringstream in(
      "# a comment\n\nid, parent, tag, time, x, y, z, qx, qy, qz, qw\r\n"
      "0 -1 0 0 1 2 3 0 0 0 1\n# between\n1,0,1,0.5,4,5,6,0,0,1,0\n");
  const TreeDrawing t = read_tree(in, "mem");
  ASSERT_EQ(t.nodes.size(), 2u);
  EXPECT_EQ(t.nodes[1].pose.translation, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(t.nodes[1].tag, kTagContact);
}

void expect_error(const std::string& text, const std::string& pattern) {
  std::istringstream in(text);
  try {
    read_tree(in, "t.tree");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what() << "\n  expected /" << pattern << "/";
  }
}

TEST(TreeFile, ErrorsNameFileLineAndProblem) {
  const std::string h = "id,parent,tag,time,x,y,z,qx,qy,qz,qw\n";
  expect_error("", "t.tree: empty tree file");
  expect_error("id,parent,tag\n", "t.tree:1: expected the tree header");
  expect_error(h + "0,-1,0,0,1,2,3,0,0,0\n", "t.tree:2: expected 11 fields.*found 10");
  expect_error(h + "0,-1,0,0,1,,3,0,0,0,1\n", "t.tree:2: column y: '' is not a number");
  expect_error(h + "0,-1,0,0,1,abc,3,0,0,0,1\n", "t.tree:2: column y: 'abc' is not a number");
  expect_error(h + "0,-1,0,0,1,nan,3,0,0,0,1\n", "t.tree:2: column y: 'nan' is not a finite number");
  expect_error(h + "0,-1,0,0,1,1e999,3,0,0,0,1\n", "t.tree:2: column y.*not a finite number");
  expect_error(h + "1,-1,0,0,1,2,3,0,0,0,1\n", "t.tree:2: node id 1 out of sequence \\(expected 0\\)");
  expect_error(h + "0,0,0,0,1,2,3,0,0,0,1\n", "t.tree:2: node 0: parent 0 is not -1 or an earlier node");
  expect_error(h + "0,-2,0,0,1,2,3,0,0,0,1\n", "parent -2");
  expect_error(h + "0,-1,0.5,0,1,2,3,0,0,0,1\n", "column tag: '0.5' is not an integer");
  expect_error(h + "0,-1,0,-1,1,2,3,0,0,0,1\n", "t.tree:2: column time: -1 is negative");
  expect_error(h + "0,-1,0,0,1,2,3,0,0,0,2\n", "t.tree:2: quaternion .* has norm 2.* unit quaternion");
  expect_error(h + "0,-1,0,0,1,2,3,0,0,0,0\n", "norm 0");
}

TEST(TreeFile, FileRoundTripAndUnwritableOutput) {
  const auto dir = std::filesystem::temp_directory_path() / "rrrt_tree_file_test";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "t.tree").string();
  write_tree_file(sample_tree(), file);
  EXPECT_EQ(read_tree_file(file).nodes.size(), 4u);
  EXPECT_FALSE(std::filesystem::exists(file + ".tmp"));
  EXPECT_THROW(write_tree_file(sample_tree(), (dir / "no" / "such" / "dir.tree").string()), InputError);
  EXPECT_THROW(read_tree_file((dir / "missing.tree").string()), InputError);
  std::filesystem::remove_all(dir);
}

TEST(TreeFile, WriteRejectsBrokenTrees) {
  TreeDrawing t = sample_tree();
  t.nodes[1].parent = 1;
  std::ostringstream out;
  EXPECT_THROW(write_tree(t, out), std::invalid_argument);
  EXPECT_TRUE(out.str().empty());
}

TEST(TreeFile, TagNames) {
  EXPECT_EQ(tag_name(kTagFreeSample), "free");
  EXPECT_EQ(tag_name(kTagContact), "contact");
  EXPECT_EQ(tag_name(kTagRetracted), "retracted");
  EXPECT_EQ(tag_name(kTagEnhancement), "enhancement");
  EXPECT_EQ(tag_name(9), "tag 9");
}

}  // namespace
}  // namespace rrrt::render
