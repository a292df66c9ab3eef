#pragma once
// The rrrt program's sub-commands and their option parsing.
//
// Each sub-command lives in apps/rrrt/commands/NAME.cpp and registers itself
// with a static CommandRegistrar, so adding one touches no shared file.
#include "common/args.h"

#include <functional>
#include <string>
#include <vector>

namespace rrrt::app {

struct Command {
  std::string name;
  std::string summary;  ///< one line for `rrrt help`
  std::string usage;    ///< e.g. "PROBLEM.cfg [options]"
  std::vector<OptionSpec> options;
  /// Returns the exit status: 0 success, 1 a negative outcome the command
  /// defines (e.g. not solved in time), 2 bad input (InputError).
  std::function<int(const Args&)> run;
};

void register_command(Command command);
const std::vector<Command>& registered_commands();

struct CommandRegistrar {
  explicit CommandRegistrar(Command command) { register_command(std::move(command)); }
};

/// Options every command shares.
OptionSpec quiet_option();

/// The scene cache's options (--cache-dir DIR, --no-cache), which every
/// command takes.
std::vector<OptionSpec> cache_options();

/// Turns the scene cache on (--cache-dir, else $RRRT_CACHE_DIR, else the
/// user's cache folder) or off (--no-cache, or $RRRT_CACHE=off), and
/// passes the choice to child processes (rrrt bench's runs) through the
/// environment. Throws InputError for both options at once.
void apply_cache_options(const Args& args);

}  // namespace rrrt::app
