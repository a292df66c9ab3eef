#include "rrrt/commands/validate_report.h"

#include "common/install_layout.h"
#include "datasets/path_file.h"
#include "geometry/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

namespace rrrt::app::validate_report {
namespace {

using geometry::Pose;
using validation::ApproximateReport;
using validation::BackendValidation;
using validation::Disagreement;
using validation::ValidationCounts;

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

/// How a backend is named in prose ("FCL false +").
std::string display_name(const std::string& name) {
  if (name == "fcl") return "FCL";
  if (name == "bullet") return "Bullet";
  return name;
}

std::string rate(const ValidationCounts& s) {
  return s.poses ? fmt("%.2f%%", 100.0 * static_cast<double>(s.agree) / static_cast<double>(s.poses)) : "-";
}

std::string us(double total, std::size_t n) { return n ? fmt("%.1f us", 1e6 * total / static_cast<double>(n)) : "-"; }

std::string ratio(double a, double b) { return b > 0 ? fmt("%.2f", a / b) : std::string("-"); }

/// The agreement table of one backend: one row per pose set.
void print_counts(std::ostream& out, const ApproximateReport& r) {
  const std::string who = display_name(r.name);
  const std::size_t w = std::max<std::size_t>(13, who.size() + 10);
  out << pad("poses", 14) << pad("count", 8, true) << pad("exact hits", 12, true) << pad("agree", 8, true)
      << pad("rate", 9, true) << pad(who + " false +", w, true) << pad(who + " false -", w, true) << "\n";
  auto row = [&](const std::string& name, const ValidationCounts& s) {
    out << pad(name, 14) << pad(std::to_string(s.poses), 8, true) << pad(std::to_string(s.exact_collisions), 12, true)
        << pad(std::to_string(s.agree), 8, true) << pad(rate(s), 9, true)
        << pad(std::to_string(s.false_positive), w, true) << pad(std::to_string(s.false_negative), w, true) << "\n";
  };
  row("uniform", r.uniform);
  row("near-contact", r.near_contact);
  row("all", r.all);
}

/// Time per query of the exact and one approximate backend: collision, then
/// distance and clearance per pose set.
void print_query_times(std::ostream& out, const BackendValidation& v, const ApproximateReport& r,
                       const std::string& exact_name) {
  out << "\n"
      << pad("per query", 14) << pad(exact_name, 12, true) << pad(r.name, 12, true) << pad("ratio", 9, true) << "\n";
  const double exact_time = v.exact_collision_time, approximate_time = r.collision_time;
  out << pad("collision", 14) << pad(us(exact_time, r.all.poses), 12, true)
      << pad(us(approximate_time, r.all.poses), 12, true) << pad(ratio(exact_time, approximate_time), 9, true) << "\n";
  for (const auto& [set, t] : r.times) {
    out << pad("distance", 14) << pad(us(t.exact_distance, t.n), 12, true)
        << pad(us(t.approximate_distance, t.n), 12, true)
        << pad(ratio(t.exact_distance, t.approximate_distance), 9, true) << "  (" << t.n << " " << set << " poses)\n";
    out << pad("clearance", 14) << pad(us(t.exact_clearance, t.n), 12, true)
        << pad(us(t.approximate_collision, t.n), 12, true)
        << pad(ratio(t.exact_clearance, t.approximate_collision), 9, true) << "  (" << set << "; " << exact_name
        << "'s certification query at " << fmt("%.3g", v.tolerance) << " against " << r.name << "'s collision query)\n";
  }
  out << "(ratio = " << exact_name << " time / " << r.name << " time; collision over all poses)\n";
}

/// How far from contact one backend's disagreements are, and the first of them.
void print_disagreements(std::ostream& out, const ApproximateReport& r) {
  if (r.disagreements.empty()) return;
  const std::string who = display_name(r.name);
  // The exact gap the backend missed (false +) and the separation it
  // claimed where the exact answer is contact or overlap (false -).
  double fp_max = 0, fn_max = 0;
  for (const auto& d : r.disagreements) {
    if (d.approximate && std::isfinite(d.exact_distance)) fp_max = std::max(fp_max, d.exact_distance);
    if (!d.approximate && std::isfinite(d.approximate_distance)) fn_max = std::max(fn_max, d.approximate_distance);
  }
  const std::string a = who == "FCL" ? "an " : "a ";  // as the name is read out
  out << "\nlargest exact gap behind " << a << who << " false +: " << fmt("%.3e", fp_max) << "; largest " << who
      << " distance behind " << a << who << " false -: " << (r.has_distance ? fmt("%.3e", fn_max) : "-") << "\n";
  out << "disagreements (exact distance: the gap " << who << " missed for a false +, 0 for a false -):\n";
  out << pad("#", 7, true) << "  " << pad("set", 13) << pad("exact", 9) << pad(r.name, 9)
      << pad("exact distance", 16, true) << pad(r.name + " distance", 16, true) << "\n";
  const std::size_t shown = std::min<std::size_t>(r.disagreements.size(), 20);
  for (std::size_t k = 0; k < shown; ++k) {
    const auto& d = r.disagreements[k];
    out << pad(std::to_string(d.index), 7, true) << "  " << pad(d.set, 13) << pad(d.exact ? "collide" : "free", 9)
        << pad(d.approximate ? "collide" : "free", 9) << pad(distance_text(d.exact_distance), 16, true)
        << pad(r.has_distance ? fmt("%.3e", d.approximate_distance) : "-", 16, true) << "\n";
  }
  if (shown < r.disagreements.size()) out << "  ... " << r.disagreements.size() - shown << " more\n";
}

/// The largest |distance error| of one backend over a set ("all": every set).
std::string distance_error(const ApproximateReport& r, const std::string& set) {
  if (!r.has_distance) return "no query";
  double worst = 0;
  for (const auto& [name, t] : r.times)
    if (set == "all" || name == set) worst = std::max(worst, t.max_distance_error);
  return fmt("%.2e", worst);
}

}  // namespace

void print_single(std::ostream& out, const BackendValidation& v, const std::string& exact_name) {
  print_counts(out, v.first());
  print_query_times(out, v, v.first(), exact_name);
  print_disagreements(out, v.first());
}

void print_several(std::ostream& out, const BackendValidation& v, const std::string& exact_name) {
  out << pad("backend", 9) << pad("poses", 14) << pad("count", 7, true) << pad("exact hits", 12, true)
      << pad("agree", 7, true) << pad("rate", 9, true) << pad("false +", 9, true) << pad("false -", 9, true)
      << pad("max dist err", 14, true) << pad("collision", 12, true) << pad("x " + exact_name, 8, true) << "\n";
  const std::size_t n = v.poses.size();
  for (const auto& r : v.backends) {
    const std::vector<std::pair<std::string, const ValidationCounts*>> rows = {
        {"uniform", &r.uniform}, {"near-contact", &r.near_contact}, {"all", &r.all}};
    for (const auto& [set, s] : rows) {
      const bool all = set == "all";
      out << pad(r.name, 9) << pad(set, 14) << pad(std::to_string(s->poses), 7, true)
          << pad(std::to_string(s->exact_collisions), 12, true) << pad(std::to_string(s->agree), 7, true)
          << pad(rate(*s), 9, true) << pad(std::to_string(s->false_positive), 9, true)
          << pad(std::to_string(s->false_negative), 9, true) << pad(distance_error(r, set), 14, true)
          << pad(all ? us(r.collision_time, n) : "", 12, true)
          << pad(all ? ratio(r.collision_time, v.exact_collision_time) : "", 8, true) << "\n";
    }
  }
  out << pad(exact_name, 9) << pad("all", 14) << pad(std::to_string(n), 7, true) << pad("", 12, true)
      << pad("", 7, true) << pad("reference", 9, true) << pad("", 9, true) << pad("", 9, true) << pad("", 14, true)
      << pad(us(v.exact_collision_time, n), 12, true) << pad("1.00", 8, true) << "\n";
  out << "(max dist err: the largest |distance - exact distance| over up to 1000 poses of each set; collision: "
         "time per collision query over all "
      << n << " poses, in the same run; x " << exact_name << " = that time / " << exact_name << "'s)\n";
  for (const auto& r : v.backends) print_disagreements(out, r);
}

void write_disagreements_csv(std::ostream& out, const BackendValidation& v, const std::string& csv) {
  const bool single = v.backends.size() == 1;
  std::ostringstream text;
  text.precision(17);
  const std::string first = v.first().name;
  text << "x,y,z,qx,qy,qz,qw,set,index,"
       << (single ? "exact," + first + ",exact_distance," + first + "_distance"
                  : std::string("backend,exact,approximate,exact_distance,approximate_distance"))
       << "\n";
  std::size_t rows = 0;
  for (const auto& r : v.backends)
    for (const auto& d : r.disagreements) {
      std::string pose = pose_text(d.pose);
      std::replace(pose.begin(), pose.end(), ' ', ',');
      text << pose << ',' << d.set << ',' << d.index << ',' << (single ? "" : d.backend + ",")
           << (d.exact ? "collide" : "free") << ',' << (d.approximate ? "collide" : "free") << ',' << d.exact_distance
           << ',' << d.approximate_distance << "\n";
      ++rows;
    }
  write_file_atomically(csv, text.str(), "CSV file");
  out << "\nwrote " << rows << " disagreeing poses to " << csv << "\n";
}

void write_disagreements_path(std::ostream& out, const BackendValidation& v, const std::string& path_out,
                              const std::string& cfg) {
  std::set<std::size_t> indices;
  for (const auto& r : v.backends)
    for (const auto& d : r.disagreements) indices.insert(d.index);
  if (indices.empty()) {
    out << "no disagreeing poses: " << path_out << " not written (a .path file needs at least one pose)\n";
    return;
  }
  std::vector<Pose> replay;
  for (std::size_t i : indices) replay.push_back(v.poses[i].second);
  datasets::write_path(replay, path_out);
  out << "wrote " << replay.size() << " disagreeing poses to " << path_out << " (replay: rrrt check " << cfg
      << " --path " << path_out << (v.backends.size() == 1 ? " --backend " + v.first().name : std::string()) << ")\n";
}

void write_plot(std::ostream& out, const BackendValidation& v, const std::string& plot) {
  namespace fs = std::filesystem;
  const fs::path png(plot);
  const fs::path csv = png.parent_path() / (png.stem().string() + ".poses.csv");
  std::ostringstream text;
  text.precision(17);
  text << "index,set,exact,exact_clearance";
  for (const auto& r : v.backends) text << ',' << r.name;
  text << "\n";
  std::vector<std::vector<char>> answers(v.backends.size(), std::vector<char>(v.poses.size(), 0));
  for (std::size_t b = 0; b < v.backends.size(); ++b)
    for (const auto& d : v.backends[b].disagreements) answers[b][d.index] = 1;
  for (std::size_t i = 0; i < v.poses.size(); ++i) {
    text << i << ',' << v.poses[i].first << ',' << (v.exact_answers[i] ? "collide" : "free") << ','
         << v.exact_clearances.at(i);
    for (std::size_t b = 0; b < v.backends.size(); ++b)
      text << ',' << ((v.exact_answers[i] != static_cast<bool>(answers[b][i])) ? "collide" : "free");
    text << "\n";
  }
  write_file_atomically(csv.string(), text.str(), "CSV file");
  out << "wrote every pose with its exact clearance and each backend's answer to " << csv.string() << "\n";
  const std::string script = installed_data_file("plot_validation.py");
  if (!fs::exists(script)) {
    std::cerr << "rrrt validate: warning: no plot: " << script << " is missing (an incomplete install?)\n";
    return;
  }
  const std::string command = "/usr/bin/python3 '" + script + "' '" + csv.string() + "' '" + plot + "'";
  if (std::system(command.c_str()) != 0) {
    std::cerr << "rrrt validate: warning: plotting failed (" << command << ")\n";
    return;
  }
  out << "wrote " << plot << "\n";
}

std::size_t print_suite(std::ostream& out, const std::vector<validation::SuiteRow>& rows,
                        const std::vector<std::string>& names) {
  const auto answer = [](bool collide) { return std::string(collide ? "collide" : "free"); };
  const auto dist = [](double d) { return std::isnan(d) ? std::string("-") : fmt("%.3g", d); };
  std::size_t w = 4;
  for (const auto& r : rows) w = std::max(w, r.c->name.size());
  out << pad("case", w + 2) << pad("truth", 9) << pad("distance", 11, true) << "  " << pad("cgal", 9)
      << pad("cgal dist", 11, true);
  for (const auto& n : names) out << "  " << pad(n, 9) << pad(n + " dist", 11, true);
  out << "  cgal ok";
  for (const auto& n : names) out << "  " << pad(n + " ok", 6);
  out << "\n";
  std::size_t exact_ok = 0;
  std::vector<std::size_t> ok(names.size(), 0);
  for (const auto& r : rows) {
    const bool truth = r.c->truth.in_collision;
    exact_ok += r.exact.collide == truth;
    out << pad(r.c->name, w + 2) << pad(answer(truth), 9)
        << pad(fmt("%.3g", std::sqrt(r.c->truth.squared_distance)), 11, true) << "  " << pad(answer(r.exact.collide), 9)
        << pad(fmt("%.3g", r.exact.distance), 11, true);
    for (const auto& a : r.approximate) out << "  " << pad(answer(a.collide), 9) << pad(dist(a.distance), 11, true);
    out << "  " << pad(r.exact.collide == truth ? "yes" : "NO", 7);
    for (std::size_t k = 0; k < names.size(); ++k) {
      ok[k] += r.approximate[k].collide == truth;
      out << "  " << pad(r.approximate[k].collide == truth ? "yes" : "NO", names[k].size() + 3);
    }
    out << "\n";
  }
  out << "\n" << rows.size() << " cases: cgal agrees with the exact ground truth in " << exact_ok;
  for (std::size_t k = 0; k < names.size(); ++k) out << ", " << names[k] << " in " << ok[k];
  out << "\n(truth: brute-force exact arithmetic, CGAL Epeck; distance = sqrt of the exact squared distance)\n";
  return exact_ok;
}

void write_suite_csv(std::ostream& out, const std::vector<validation::SuiteRow>& rows,
                     const std::vector<std::string>& names, const std::string& csv) {
  const auto answer = [](bool collide) { return std::string(collide ? "collide" : "free"); };
  std::ostringstream text;
  text.precision(17);
  text << "case,category,truth,truth_squared_distance,cgal,cgal_distance";
  for (const auto& n : names) text << ',' << n << ',' << n << "_distance";
  text << "\n";
  for (const auto& r : rows) {
    text << r.c->name << ',' << r.c->category << ',' << answer(r.c->truth.in_collision) << ','
         << r.c->truth.squared_distance << ',' << answer(r.exact.collide) << ',' << r.exact.distance;
    for (const auto& a : r.approximate) text << ',' << answer(a.collide) << ',' << a.distance;
    text << "\n";
  }
  write_file_atomically(csv, text.str(), "CSV file");
  out << "wrote " << csv << "\n";
}

}  // namespace rrrt::app::validate_report
