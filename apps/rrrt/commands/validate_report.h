#pragma once
// The tables and files of `rrrt validate`: one approximate backend in the
// layout the command has always printed, several in one table.
#include "common/backend_validation.h"

#include <ostream>
#include <string>
#include <vector>

namespace rrrt::app::validate_report {

/// The agreement table, the query times and the disagreements of a
/// validation with one approximate backend.
void print_single(std::ostream& out, const validation::BackendValidation& v, const std::string& exact_name);

/// Every backend in one table (agreement, false answers, distance error,
/// time per query), then each backend's disagreements.
void print_several(std::ostream& out, const validation::BackendValidation& v, const std::string& exact_name);

/// --csv: every disagreeing pose with both answers and distances (one
/// backend: its name heads the answer columns; several: a backend column).
void write_disagreements_csv(std::ostream& out, const validation::BackendValidation& v, const std::string& csv);

/// --path-out: the poses some backend disagrees on, once each, in pose order,
/// as a .path file that rrrt check replays.
void write_disagreements_path(std::ostream& out, const validation::BackendValidation& v, const std::string& path_out,
                              const std::string& cfg);

/// --plot: every pose with its exact clearance and each backend's answer as
/// CSV (PLOT's stem + ".poses.csv"), and the plot drawn from it.
void write_plot(std::ostream& out, const validation::BackendValidation& v, const std::string& plot);

/// The degenerate suite's table and summary line; returns how many cases
/// the exact backend got right.
std::size_t print_suite(std::ostream& out, const std::vector<validation::SuiteRow>& rows,
                        const std::vector<std::string>& names);

/// The suite table as CSV.
void write_suite_csv(std::ostream& out, const std::vector<validation::SuiteRow>& rows,
                     const std::vector<std::string>& names, const std::string& csv);

}  // namespace rrrt::app::validate_report
