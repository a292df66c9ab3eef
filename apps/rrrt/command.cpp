#include "rrrt/command.h"

#include "common/build_info.h"
#include "geometry/input_error.h"
#include "geometry/scene_cache.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace rrrt::app {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace

void register_command(Command command) {
  for (auto& option : cache_options()) command.options.push_back(std::move(option));
  registry().push_back(std::move(command));
}

const std::vector<Command>& registered_commands() {
  auto& commands = registry();
  std::sort(commands.begin(), commands.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  return commands;
}

OptionSpec quiet_option() { return {"--quiet", 0, "", "no progress line"}; }

std::vector<OptionSpec> cache_options() {
  return {{"--cache-dir", 1, "DIR",
           "scene cache folder: built scenes are kept there and mapped by later runs (default $RRRT_CACHE_DIR, "
           "else $XDG_CACHE_HOME/rrrt or ~/.cache/rrrt)"},
          {"--no-cache", 0, "", "build every scene anew and keep nothing (also $RRRT_CACHE=off)"}};
}

void apply_cache_options(const Args& args) {
  if (args.has("--no-cache") && args.has("--cache-dir"))
    throw InputError("--no-cache and --cache-dir: give one (--no-cache turns the scene cache off)");
  const char* env = std::getenv("RRRT_CACHE");
  geometry::SceneCacheSettings settings;
  settings.program = "rrrt " + build_info().version + " (revision " + build_info().revision + ")";
  settings.dir = args.text("--cache-dir", geometry::default_scene_cache_dir());
  settings.enabled = !args.has("--no-cache") && !(env && std::string(env) == "off") && !settings.dir.empty();
  if (args.has("--cache-dir") && settings.dir.empty()) throw InputError("--cache-dir: expected a folder, got ''");
  if (!settings.enabled) {
    ::setenv("RRRT_CACHE", "off", 1);
  } else {
    ::setenv("RRRT_CACHE_DIR", settings.dir.c_str(), 1);
    ::unsetenv("RRRT_CACHE");
  }
  geometry::set_scene_cache_settings(settings);
}

}  // namespace rrrt::app
