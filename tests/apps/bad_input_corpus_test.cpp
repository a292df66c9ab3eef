// The bad-input corpus (tests/bad_inputs): the real rrrt program on every
// malformed mesh, problem and path file and on bad command lines.
//
// tests/bad_inputs/manifest.txt lists each case as `KIND | INPUT | EXPECTED`
// (see its header). For every case and every command the test runs, it
// asserts what issue #9 asks of bad input: a non-zero exit below 128 (no
// signal; 2, rrrt's "bad input"), stderr naming the file and containing the
// expected description of the problem, nothing written into the output
// folder the command was given (no output file, no temporary), and a run
// that ends within kRunBound seconds (killed and failed otherwise).
#include "support/bounded_run.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace {

constexpr double kRunBound = 20.0;  // seconds per rrrt run

const fs::path kCorpus = fs::path(RRRT_SOURCE_DIR) / "tests" / "bad_inputs";

struct Case {
  std::string kind;      ///< mesh, problem, path or cli
  std::string input;     ///< file relative to kCorpus, or the cli arguments
  std::string expected;  ///< substring of stderr
  std::string names;     ///< the file stderr must name (default: input, for file kinds)
  int line = 0;          ///< in the manifest
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<Case> read_manifest() {
  std::vector<Case> cases;
  std::ifstream in(kCorpus / "manifest.txt");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, '|')) fields.push_back(trim(field));
    Case c;
    c.line = number;
    if (fields.size() >= 3) {
      c.kind = fields[0];
      c.input = fields[1];
      c.expected = fields[2];
    }
    if (fields.size() >= 4 && fields[3].rfind("names=", 0) == 0) c.names = fields[3].substr(6);
    cases.push_back(c);
  }
  return cases;
}

// Printed by gtest instead of the struct's bytes.
void PrintTo(const Case& c, std::ostream* os) {
  *os << "manifest line " << c.line << ": " << c.kind << " | " << c.input;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.kind + "_" + std::to_string(info.param.line) + "_";
  for (char ch : info.param.input.substr(0, 40)) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return name;
}

std::vector<std::string> split_args(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string token;
  while (in >> token) out.push_back(token);
  return out;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string listing(const fs::path& dir) {
  std::string out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out += " " + e.path().lexically_relative(dir).string();
  return out;
}

class BadInput : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("rrrt_bad_input_" + std::to_string(::getpid()) + "_" + std::to_string(GetParam().line));
    fs::remove_all(root_);
    fs::create_directories(root_ / "out");
    fs::create_directories(root_ / "work");
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path out_dir() const { return root_ / "out"; }

  // Runs `rrrt ARGS` and checks every promise about bad input.
  void expect_rejected(const std::vector<std::string>& args, const std::string& names, const std::string& expected) {
    std::vector<std::string> argv = {RRRT_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    std::string command = "rrrt";
    for (const auto& a : args) command += " " + a;
    SCOPED_TRACE(command);
    const rrrt::test::BoundedRun r = rrrt::test::run_bounded(argv, kRunBound);
    ASSERT_TRUE(r.started);
    EXPECT_FALSE(r.timed_out) << "still running after " << kRunBound << " s";
    EXPECT_GT(r.status, 0) << "stdout:\n" << r.out;
    EXPECT_LT(r.status, 128) << "killed by signal " << r.status - 128 << "\nstderr:\n" << r.err;
    EXPECT_EQ(r.status, 2) << "expected rrrt's bad-input status\nstderr:\n" << r.err;
    if (!names.empty()) {
      EXPECT_NE(r.err.find(names), std::string::npos) << "stderr does not name " << names << ":\n" << r.err;
    }
    EXPECT_NE(r.err.find(expected), std::string::npos) << "stderr lacks '" << expected << "':\n" << r.err;
    EXPECT_TRUE(fs::is_empty(out_dir())) << "left behind:" << listing(out_dir());
    fs::remove_all(out_dir());
    fs::create_directories(out_dir());
  }

  // Every output option of `rrrt plan`, into the output folder.
  std::vector<std::string> plan_outputs() const {
    const std::string o = out_dir().string();
    return {"--path-out",   o + "/p.path", "--tree-out", o + "/p.tree", "--stats-json",
            o + "/p.json",  "--render",    o + "/p.png", "--size",      "64x48",
            "--time-limit", "5",           "--quiet"};
  }

  // A problem with `robot` as its robot mesh and the corpus's good world.
  std::string problem_with_robot(const std::string& robot) const {
    const fs::path cfg = root_ / "work" / "robot_case.cfg";
    std::ifstream good(kCorpus / "good" / "good.cfg");
    std::ofstream out(cfg);
    std::string line;
    while (std::getline(good, line)) {
      if (line.rfind("robot =", 0) == 0) line = "robot = " + robot;
      if (line.rfind("world =", 0) == 0) line = "world = " + (kCorpus / "good" / "world.obj").string();
      out << line << "\n";
    }
    return cfg.string();
  }

  fs::path root_;
};

TEST_P(BadInput, IsRejectedCleanly) {
  const Case& c = GetParam();
  ASSERT_FALSE(c.kind.empty()) << "manifest line " << c.line << " is not KIND | INPUT | EXPECTED";
  ASSERT_FALSE(c.expected.empty()) << "manifest line " << c.line << " has no expected message";
  const std::string good = (kCorpus / "good" / "good.cfg").string();
  const std::string input = (kCorpus / c.input).lexically_normal().string();
  const std::string names = c.names.empty() ? input : (kCorpus / c.names).lexically_normal().string();
  const std::string o = out_dir().string();
  if (c.kind == "mesh") {
    expect_rejected({"mesh-info", input}, names, c.expected);
    std::vector<std::string> plan = {"plan", problem_with_robot(input)};
    for (const auto& a : plan_outputs()) plan.push_back(a);
    expect_rejected(plan, names, c.expected);
  } else if (c.kind == "problem" || c.kind == "query") {
    std::vector<std::string> plan = {"plan", input, "--max-iterations", "50"};
    for (const auto& a : plan_outputs()) plan.push_back(a);
    expect_rejected(plan, names, c.expected);
    // A bad start, goal or bounds is the planner's concern: render draws it.
    if (c.kind == "problem")
      expect_rejected({"render", input, "--out", o + "/r.png", "--size", "64x48"}, names, c.expected);
  } else if (c.kind == "path") {
    expect_rejected({"check", good, "--path", input, "--quiet"}, names, c.expected);
    expect_rejected({"render", good, "--path", input, "--out", o + "/r.png", "--size", "64x48"}, names, c.expected);
  } else if (c.kind == "cli") {
    const auto expand = [&](std::string text) {
      text = replace_all(text, "{GOOD}", good);
      text = replace_all(text, "{DIR}", kCorpus.string());
      return replace_all(text, "{OUT}", o);
    };
    expect_rejected(split_args(expand(c.input)), c.names.empty() ? "" : names, expand(c.expected));
  } else {
    FAIL() << "manifest line " << c.line << ": unknown kind '" << c.kind << "'";
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(read_manifest()), case_name);

// Every file of the corpus is a case (none sits there unexercised), every
// file case exists unless it is a missing-file case, and the good problem
// the cases start from is accepted.
TEST(BadInputCorpus, ManifestCoversEveryFile) {
  std::set<std::string> listed;
  for (const auto& c : read_manifest())
    if (c.kind != "cli") listed.insert(c.input);
  ASSERT_GT(listed.size(), 50u);
  for (const char* folder : {"meshes", "problems", "paths"}) {
    for (const auto& e : fs::directory_iterator(kCorpus / folder)) {
      EXPECT_TRUE(listed.count(std::string(folder) + "/" + e.path().filename().string()))
          << e.path() << " is not in manifest.txt";
    }
  }
  for (const auto& c : read_manifest()) {
    if (c.kind != "cli" && c.input.find("does_not_exist") == std::string::npos) {
      EXPECT_TRUE(fs::exists(kCorpus / c.input)) << "manifest line " << c.line << ": " << c.input;
    }
  }
}

TEST(BadInputCorpus, GoodProblemIsAccepted) {
  const std::string good = (kCorpus / "good" / "good.cfg").string();
  const auto check = rrrt::test::run_bounded(
      {RRRT_EXE, "check", good, "--start", "--goal", "--path", (kCorpus / "good" / "good.path").string()}, kRunBound);
  EXPECT_EQ(check.status, 0) << check.out << check.err;
  const auto info =
      rrrt::test::run_bounded({RRRT_EXE, "mesh-info", (kCorpus / "good" / "triangle.dae").string()}, kRunBound);
  EXPECT_EQ(info.status, 0) << info.out << info.err;
}

}  // namespace
