#pragma once
// Running the rrrt program from a test: exit status and combined output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace rrrt::test {

struct CliRun {
  int status = -1;     ///< exit status; 128 + signal when killed by one
  std::string output;  ///< stdout and stderr
};

/// Runs `rrrt ARGS` (ARGS as a shell would split them) and waits for it;
/// `env` ("NAME=VALUE ...") is put before the command.
inline CliRun run_rrrt(const std::string& args, const std::string& env = "") {
  CliRun r;
  const std::string command = env + (env.empty() ? "" : " ") + "'" + RRRT_EXE + "' " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return r;
}

/// What the dynamic loader reports opening for `rrrt ARGS` (LD_DEBUG=files),
/// mixed with the program's own output.
inline std::string loaded_libraries(const std::string& args) { return run_rrrt(args, "LD_DEBUG=files").output; }

}  // namespace rrrt::test
