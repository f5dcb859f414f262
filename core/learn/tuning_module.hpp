#pragma once
// Finds and loads the pagmo2 tuning module (core/learn/pagmo_search.hpp) the first time a
// CMA-ES or GA tuning asks for it:
//   1. $SFGM_TUNING_MODULE when set (a path to the .so);
//   2. DIR/../lib/sfgm/libsfgm_pagmo_tuning.so where DIR holds the running binary: the build
//      tree's bin/, tests/ and fuzz/ and an installed PREFIX/bin all sit beside lib/.
#include <filesystem>

#include "core/learn/pagmo_search.hpp"

namespace sfgm {

std::filesystem::path tuning_module_path();
// Throws std::runtime_error naming the path and dlerror() when the module cannot be loaded.
// The module stays loaded for the life of the process (pagmo's static state is not made
// to be unloaded); loading it again only returns the same handle.
PagmoSearchFunction load_pagmo_search();

}  // namespace sfgm
