#pragma once
// Finding and opening rrrt's modules (the OSMesa and FFmpeg drawing and
// video modules, the FCL and Bullet backends): libraries whose dynamic
// linking would cost every process start, opened on first use.
//
// Internal to rrrt (not installed).
#include <string>
#include <vector>

namespace rrrt::geometry {

/// Where module `file_name` may be, in order: the environment variable
/// `env_var` alone if set; else PREFIX/`install_dir`/ found from the program
/// (PREFIX/bin/rrrt) or from the object holding this code, the Python
/// package's compiled module (PREFIX/lib/python3.X/dist-packages/rrrt/
/// _rrrt.*.so), or beside that module (a package pip installed). A build
/// tree has the same layout (build/apps/rrrt, build/apps/python/rrrt/ and
/// the modules in build/LIBDIR/rrrt/), so no path of it is compiled in.
std::vector<std::string> module_candidates(const char* env_var, const std::string& file_name,
                                           const std::string& install_dir);

/// The first candidate dlopen opens that has every symbol of `symbols`
/// (their addresses in `found`, in order), or null with each failure added
/// to `error`. Never closed: such libraries need not support unloading.
void* open_module(const std::vector<std::string>& candidates, const std::vector<const char*>& symbols,
                  std::vector<void*>& found, std::string& error);

/// A module's entry points, in the order asked for (all null when it could
/// not be opened), and why it could not be.
struct LoadedModule {
  std::vector<void*> symbols;
  std::string error;
  bool loaded() const { return !symbols.empty() && symbols.front() != nullptr; }
};

/// Opens module `file_name` (module_candidates' places) for `symbols`;
/// `error` starts the message kept when it cannot.
LoadedModule load_module(const char* env_var, const std::string& file_name, const std::string& install_dir,
                         const std::vector<const char*>& symbols, std::string error);

}  // namespace rrrt::geometry
