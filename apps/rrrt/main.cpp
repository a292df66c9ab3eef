// rrrt: the command-line front end. Sub-commands register themselves.
#include "common/build_info.h"
#include "rrrt/command.h"

#include "geometry/input_error.h"

#include <exception>
#include <iostream>

namespace {

void print_help(std::ostream& out) {
  out << "rrrt: retraction-based RRT planning on exact geometry\n\nusage: rrrt COMMAND [options]\n\ncommands:\n";
  for (const auto& c : rrrt::app::registered_commands()) {
    out << "  " << c.name;
    for (std::size_t pad = c.name.size(); pad < 14; ++pad) out << ' ';
    out << c.summary << "\n";
  }
  out << "\n'rrrt COMMAND --help' lists a command's options; 'rrrt --version' the version and libraries.\n";
}

void print_command_help(const rrrt::app::Command& c, std::ostream& out) {
  out << "usage: rrrt " << c.name << " " << c.usage << "\n\n" << c.summary << "\n\noptions:\n";
  for (const auto& o : c.options) {
    std::string left = "  " + o.name + (o.value_hint.empty() ? "" : " " + o.value_hint);
    out << left;
    for (std::size_t pad = left.size(); pad < 34; ++pad) out << ' ';
    out << " " << o.help << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> tokens(argv + 1, argv + argc);
  if (tokens.empty() || tokens[0] == "help" || tokens[0] == "--help" || tokens[0] == "-h") {
    print_help(tokens.empty() ? std::cerr : std::cout);
    return tokens.empty() ? 2 : 0;
  }
  if (tokens[0] == "--version" || tokens[0] == "version") {
    std::cout << rrrt::app::version_text();
    return 0;
  }
  const std::string name = tokens[0];
  tokens.erase(tokens.begin());
  for (const auto& command : rrrt::app::registered_commands()) {
    if (command.name != name) continue;
    for (const auto& t : tokens)
      if (t == "--help" || t == "-h") {
        print_command_help(command, std::cout);
        return 0;
      }
    try {
      rrrt::app::Args args(name, command.options, tokens);
      rrrt::app::apply_cache_options(args);
      return command.run(args);
    } catch (const rrrt::InputError& e) {
      std::cerr << "rrrt " << name << ": error: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "rrrt " << name << ": internal error: " << e.what() << "\n";
      return 3;
    }
  }
  std::cerr << "rrrt: unknown command '" << name << "'\n\n";
  print_help(std::cerr);
  return 2;
}
