#pragma once
// Where the files installed with rrrt are, found from the running program
// alone (no path of the checkout or build folder is compiled in), so that an
// installed tree can move: PREFIX/bin/rrrt finds PREFIX/share/rrrt/, and in
// a build tree build/apps/rrrt finds build/share/rrrt/, which the build
// fills the same way.
#include <string>

namespace rrrt::app {

/// The running program's absolute path (/proc/self/exe). Throws
/// std::runtime_error when the system cannot tell it.
std::string self_executable();

/// The folder of the running program.
std::string program_folder();

/// PREFIX/share/rrrt/NAME beside the running program (it may not exist).
std::string installed_data_file(const std::string& name);

}  // namespace rrrt::app
