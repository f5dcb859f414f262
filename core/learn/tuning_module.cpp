#include "core/learn/tuning_module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

namespace sfgm {

std::filesystem::path tuning_module_path() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SFGM_TUNING_MODULE"); env && *env) return env;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  const fs::path dir = error ? fs::current_path() : exe.parent_path();
  return dir.parent_path() / "lib" / "sfgm" / "libsfgm_pagmo_tuning.so";
}

PagmoSearchFunction load_pagmo_search() {
  const std::filesystem::path path = tuning_module_path();
  // Never dlclose'd: see the header.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw std::runtime_error(
        "the CMA-ES/GA tuning needs the pagmo2 module " + path.string() + ", which could not be loaded (" +
        (why ? why : "unknown error") +
        "); set SFGM_TUNING_MODULE to its path, or use the random-local method, which needs no pagmo");
  }
  void* symbol = dlsym(handle, kPagmoSearchSymbol);
  if (!symbol)
    throw std::runtime_error(path.string() + " is not the SFGM tuning module: it has no " + kPagmoSearchSymbol);
  return reinterpret_cast<PagmoSearchFunction>(symbol);
}

}  // namespace sfgm
