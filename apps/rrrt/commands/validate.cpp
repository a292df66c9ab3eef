// rrrt validate: the approximate backend (FCL) against the exact one, on a
// problem's random and near-contact poses or on the degenerate-mesh suite.
#include "rrrt/command.h"
#include "rrrt/progress.h"

#include "common/backend_validation.h"
#include "datasets/degenerate_suite.h"
#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/atomic_file.h"
#include "geometry/collision_backend.h"
#include "geometry/input_error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

namespace rrrt::app {
namespace {

using geometry::Pose;

using validation::BackendValidation;
using validation::ValidationCounts;

/// One progress line per stage of validate_backends / validate_suite.
validation::ValidationProgress progress_lines(std::unique_ptr<ProgressLine>& line, bool quiet) {
  return [&line, quiet, stage = std::string()](const std::string& what, std::size_t done, std::size_t total) mutable {
    if (what != stage || !line) {
      line = std::make_unique<ProgressLine>(what, quiet);
      stage = what;
    }
    line->update(done, total);
    if (done >= total) line->finish();
  };
}

std::string fmt(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

/// A distance for the tables; the smallest positive double is how the exact
/// backend reports "free, but the gap rounds to 0 in double".
std::string distance_text(double d) {
  if (d == std::numeric_limits<double>::denorm_min()) return "<1 ulp (free)";
  return fmt("%.3e", d);
}

std::string pad(std::string s, std::size_t width, bool right = false) {
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

std::string pose_text(const Pose& p) {
  std::ostringstream out;
  out.precision(17);
  out << p.translation.x() << ' ' << p.translation.y() << ' ' << p.translation.z() << ' ' << p.rotation.x() << ' '
      << p.rotation.y() << ' ' << p.rotation.z() << ' ' << p.rotation.w();
  return out.str();
}

/// The agreement table: one row per pose set.
void print_counts(std::ostream& out, const BackendValidation& v) {
  out << pad("poses", 14) << pad("count", 8, true) << pad("exact hits", 12, true) << pad("agree", 8, true)
      << pad("rate", 9, true) << pad("FCL false +", 13, true) << pad("FCL false -", 13, true) << "\n";
  auto row = [&](const std::string& name, const ValidationCounts& s) {
    out << pad(name, 14) << pad(std::to_string(s.poses), 8, true) << pad(std::to_string(s.exact_collisions), 12, true)
        << pad(std::to_string(s.agree), 8, true)
        << pad(s.poses ? fmt("%.2f%%", 100.0 * static_cast<double>(s.agree) / static_cast<double>(s.poses)) : "-", 9,
               true)
        << pad(std::to_string(s.false_positive), 13, true) << pad(std::to_string(s.false_negative), 13, true) << "\n";
  };
  row("uniform", v.uniform);
  row("near-contact", v.near_contact);
  row("all", v.all);
}

/// Time per query of both backends: collision, then distance and clearance per pose set.
void print_query_times(std::ostream& out, const BackendValidation& v, const std::string& exact_name,
                       const std::string& fcl_name) {
  out << "\n"
      << pad("per query", 14) << pad(exact_name, 12, true) << pad(fcl_name, 12, true) << pad("ratio", 9, true) << "\n";
  auto us = [](double total, std::size_t n) { return n ? fmt("%.1f us", 1e6 * total / static_cast<double>(n)) : "-"; };
  const double exact_time = v.exact_collision_time, fcl_time = v.approximate_collision_time;
  out << pad("collision", 14) << pad(us(exact_time, v.all.poses), 12, true) << pad(us(fcl_time, v.all.poses), 12, true)
      << pad(fcl_time > 0 ? fmt("%.2f", exact_time / fcl_time) : "-", 9, true) << "\n";
  auto ratio = [](double a, double b) { return b > 0 ? fmt("%.2f", a / b) : std::string("-"); };
  for (const auto& [set, t] : v.times) {
    out << pad("distance", 14) << pad(us(t.exact_distance, t.n), 12, true)
        << pad(us(t.approximate_distance, t.n), 12, true)
        << pad(ratio(t.exact_distance, t.approximate_distance), 9, true) << "  (" << t.n << " " << set << " poses)\n";
    out << pad("clearance", 14) << pad(us(t.exact_clearance, t.n), 12, true)
        << pad(us(t.approximate_collision, t.n), 12, true)
        << pad(ratio(t.exact_clearance, t.approximate_collision), 9, true) << "  (" << set
        << "; cgal's certification query at " << fmt("%.3g", v.tolerance) << " against fcl's collision query)\n";
  }
  out << "(ratio = " << exact_name << " time / " << fcl_name << " time; collision over all poses)\n";
}

/// How far from contact the disagreements are, and the first of them.
void print_disagreements(std::ostream& out, const std::vector<validation::Disagreement>& disagreements) {
  if (disagreements.empty()) return;
  // The exact gap FCL missed (false +) and the separation FCL claimed where
  // the exact answer is contact or overlap (false -).
  double fp_max = 0, fn_max = 0;
  for (const auto& d : disagreements) {
    if (d.approximate && std::isfinite(d.exact_distance)) fp_max = std::max(fp_max, d.exact_distance);
    if (!d.approximate && std::isfinite(d.approximate_distance)) fn_max = std::max(fn_max, d.approximate_distance);
  }
  out << "\nlargest exact gap behind an FCL false +: " << fmt("%.3e", fp_max)
      << "; largest FCL distance behind an FCL false -: " << fmt("%.3e", fn_max) << "\n";
  out << "disagreements (exact distance: the gap FCL missed for a false +, 0 for a false -):\n";
  out << pad("#", 7, true) << "  " << pad("set", 13) << pad("exact", 9) << pad("fcl", 9)
      << pad("exact distance", 16, true) << pad("fcl distance", 16, true) << "\n";
  const std::size_t shown = std::min<std::size_t>(disagreements.size(), 20);
  for (std::size_t k = 0; k < shown; ++k) {
    const auto& d = disagreements[k];
    out << pad(std::to_string(d.index), 7, true) << "  " << pad(d.set, 13) << pad(d.exact ? "collide" : "free", 9)
        << pad(d.approximate ? "collide" : "free", 9) << pad(distance_text(d.exact_distance), 16, true)
        << pad(fmt("%.3e", d.approximate_distance), 16, true) << "\n";
  }
  if (shown < disagreements.size()) out << "  ... " << disagreements.size() - shown << " more\n";
}

/// --csv: every disagreeing pose with both answers and distances.
void write_disagreements_csv(std::ostream& out, const std::vector<validation::Disagreement>& disagreements,
                             const std::string& csv) {
  std::ostringstream text;
  text.precision(17);
  text << "x,y,z,qx,qy,qz,qw,set,index,exact,fcl,exact_distance,fcl_distance\n";
  for (const auto& d : disagreements) {
    std::string pose = pose_text(d.pose);
    std::replace(pose.begin(), pose.end(), ' ', ',');
    text << pose << ',' << d.set << ',' << d.index << ',' << (d.exact ? "collide" : "free") << ','
         << (d.approximate ? "collide" : "free") << ',' << d.exact_distance << ',' << d.approximate_distance << "\n";
  }
  write_file_atomically(csv, text.str(), "CSV file");
  out << "\nwrote " << disagreements.size() << " disagreeing poses to " << csv << "\n";
}

/// --path-out: the disagreeing poses as a .path file that rrrt check replays.
void write_disagreements_path(std::ostream& out, const std::vector<validation::Disagreement>& disagreements,
                              const std::string& path_out, const std::string& cfg) {
  if (disagreements.empty()) {
    out << "no disagreeing poses: " << path_out << " not written (a .path file needs at least one pose)\n";
    return;
  }
  std::vector<Pose> replay;
  for (const auto& d : disagreements) replay.push_back(d.pose);
  datasets::write_path(replay, path_out);
  out << "wrote " << replay.size() << " disagreeing poses to " << path_out << " (replay: rrrt check " << cfg
      << " --path " << path_out << ")\n";
}

int run_problem(const Args& args) {
  const std::string cfg = args.single_positional("PROBLEM.cfg");
  const auto samples = static_cast<std::size_t>(args.integer("--samples", 1000, 1, 100000000));
  const auto seed = static_cast<std::uint64_t>(args.integer("--seed", 1, 0, INT64_MAX));
  const std::string csv = args.text("--csv", "");
  const std::string path_out = args.text("--path-out", "");
  const bool quiet = args.has("--quiet");

  const datasets::Problem problem = datasets::read_problem(cfg);
  const geometry::Scene scene = datasets::load_scene(problem);
  const auto exact = geometry::make_collision_backend("cgal", scene);
  const auto fcl = geometry::make_collision_backend("fcl", scene);
  std::size_t obstacle_triangles = 0;
  for (const auto& o : scene.obstacles) obstacle_triangles += o.num_triangles();

  std::unique_ptr<ProgressLine> line;
  const BackendValidation v = validation::validate_backends(*exact, *fcl, problem.bounds, problem.start, samples, seed,
                                                            progress_lines(line, quiet));

  std::ostream& out = std::cout;
  out << "validate " << problem.name << ": robot " << scene.robot.num_triangles() << " triangles, obstacles "
      << obstacle_triangles << " triangles; seed " << seed << "\n";
  out << "exact = " << exact->name() << " (reference), approximate = " << fcl->name() << "\n\n";
  print_counts(out, v);
  print_query_times(out, v, exact->name(), fcl->name());
  print_disagreements(out, v.disagreements);
  if (!csv.empty()) write_disagreements_csv(out, v.disagreements, csv);
  if (!path_out.empty()) write_disagreements_path(out, v.disagreements, path_out, cfg);
  return 0;
}

std::string answer(bool collide) { return collide ? "collide" : "free"; }

int run_suite(const Args& args) {
  const std::string suite = args.text("--suite", "");
  if (suite != "degenerate") throw InputError("--suite: unknown suite '" + suite + "' (expected: degenerate)");
  if (!args.positional().empty()) throw InputError("--suite takes no PROBLEM.cfg");
  const std::string csv = args.text("--csv", "");
  const bool quiet = args.has("--quiet");

  const auto cases = datasets::degenerate_suite();
  std::unique_ptr<ProgressLine> line;
  const std::vector<validation::SuiteRow> rows = validation::validate_suite(cases, progress_lines(line, quiet));

  std::ostream& out = std::cout;
  std::size_t w = 4;
  for (const auto& r : rows) w = std::max(w, r.c->name.size());
  out << pad("case", w + 2) << pad("truth", 9) << pad("distance", 11, true) << "  " << pad("cgal", 9)
      << pad("cgal dist", 11, true) << "  " << pad("fcl", 9) << pad("fcl dist", 11, true) << "  cgal ok  fcl ok\n";
  std::size_t exact_ok = 0, fcl_ok = 0;
  for (const auto& r : rows) {
    const bool truth = r.c->truth.in_collision;
    const double d = std::sqrt(r.c->truth.squared_distance);
    exact_ok += r.exact == truth;
    fcl_ok += r.fcl == truth;
    out << pad(r.c->name, w + 2) << pad(answer(truth), 9) << pad(fmt("%.3g", d), 11, true) << "  "
        << pad(answer(r.exact), 9) << pad(fmt("%.3g", r.exact_distance), 11, true) << "  " << pad(answer(r.fcl), 9)
        << pad(fmt("%.3g", r.fcl_distance), 11, true) << "  " << pad(r.exact == truth ? "yes" : "NO", 7) << "  "
        << (r.fcl == truth ? "yes" : "NO") << "\n";
  }
  out << "\n"
      << rows.size() << " cases: cgal agrees with the exact ground truth in " << exact_ok << ", fcl in " << fcl_ok
      << "\n(truth: brute-force exact arithmetic, CGAL Epeck; distance = sqrt of the exact squared distance)\n";

  if (!csv.empty()) {
    std::ostringstream text;
    text.precision(17);
    text << "case,category,truth,truth_squared_distance,cgal,cgal_distance,fcl,fcl_distance\n";
    for (const auto& r : rows)
      text << r.c->name << ',' << r.c->category << ',' << answer(r.c->truth.in_collision) << ','
           << r.c->truth.squared_distance << ',' << answer(r.exact) << ',' << r.exact_distance << ',' << answer(r.fcl)
           << ',' << r.fcl_distance << "\n";
    write_file_atomically(csv, text.str(), "CSV file");
    out << "wrote " << csv << "\n";
  }
  // The exact backend disagreeing with the ground truth is a defect: exit 1.
  return exact_ok == rows.size() ? 0 : 1;
}

int run(const Args& args) { return args.has("--suite") ? run_suite(args) : run_problem(args); }

const CommandRegistrar reg({
    "validate",
    "check the FCL backend against the exact one (random and near-contact poses, or the degenerate suite)",
    "PROBLEM.cfg [--samples N] [--seed S] [--csv FILE] [--path-out FILE] | --suite degenerate [--csv FILE]",
    {
        {"--samples", 1, "N", "uniform poses, and as many near-contact poses (default 1000)"},
        {"--seed", 1, "S", "random seed (default 1)"},
        {"--csv", 1, "FILE", "write the disagreeing poses with both answers and distances (or the suite table) as CSV"},
        {"--path-out", 1, "FILE",
         "write the disagreeing poses as an OMPL.app .path file (rrrt check --path replays it)"},
        {"--suite", 1, "NAME",
         "run a generated suite instead of a problem: degenerate (exit 1 if cgal disagrees with its exact ground "
         "truth)"},
        quiet_option(),
    },
    run,
});

}  // namespace
}  // namespace rrrt::app
