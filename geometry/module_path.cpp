#include "geometry/module_path.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <utility>

namespace rrrt::geometry {

namespace {

std::string folder_of(const std::string& file) {
  const auto slash = file.rfind('/');
  return slash == std::string::npos ? "." : file.substr(0, slash);
}

}  // namespace

std::vector<std::string> module_candidates(const char* env_var, const std::string& file_name,
                                           const std::string& install_dir) {
  if (const char* path = std::getenv(env_var); path && *path) return {path};
  std::vector<std::string> out;
  const std::string installed = "/../" + install_dir + "/" + file_name;
  std::vector<char> exe(4096);
  const ssize_t n = readlink("/proc/self/exe", exe.data(), exe.size() - 1);
  if (n > 0) out.push_back(folder_of(std::string(exe.data(), static_cast<std::size_t>(n))) + installed);
  Dl_info self{};
  const bool found = dladdr(reinterpret_cast<void*>(&folder_of), &self) && self.dli_fname;
  if (found && std::string(self.dli_fname).find('/') != std::string::npos) {
    const std::string package = folder_of(self.dli_fname);
    out.push_back(package + "/" + file_name);          // pip's install
    out.push_back(package + "/../../.." + installed);  // PREFIX/lib/python3.X/dist-packages/rrrt
    out.push_back(package + "/../.." + installed);     // build/apps/python/rrrt
  }
  return out;
}

void* open_module(const std::vector<std::string>& candidates, const std::vector<const char*>& symbols,
                  std::vector<void*>& found, std::string& error) {
  for (const auto& path : candidates) {
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      error += " " + (why ? std::string(why) : path + ": dlopen failed") + ";";
      continue;
    }
    found.clear();
    std::string missing;
    for (const char* symbol : symbols) {
      found.push_back(dlsym(handle, symbol));
      if (!found.back()) missing = symbol;
    }
    if (missing.empty()) return handle;
    error += " " + path + ": no symbol " + missing + ";";
  }
  found.assign(symbols.size(), nullptr);
  return nullptr;
}

LoadedModule load_module(const char* env_var, const std::string& file_name, const std::string& install_dir,
                         const std::vector<const char*>& symbols, std::string error) {
  LoadedModule m;
  m.error = std::move(error);
  open_module(module_candidates(env_var, file_name, install_dir), symbols, m.symbols, m.error);
  return m;
}

}  // namespace rrrt::geometry
