#include "rrrt/command.h"

#include <algorithm>

namespace rrrt::app {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace

void register_command(Command command) { registry().push_back(std::move(command)); }

const std::vector<Command>& registered_commands() {
  auto& commands = registry();
  std::sort(commands.begin(), commands.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  return commands;
}

OptionSpec quiet_option() { return {"--quiet", 0, "", "no progress line"}; }

}  // namespace rrrt::app
