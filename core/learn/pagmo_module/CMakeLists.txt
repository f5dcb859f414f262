# The pagmo2 searches of the tuned baseline, as a module the core dlopens only when a CMA-ES or
# GA tuning runs (core/learn/tuning_module.hpp): loading pagmo costs ~35 MiB, which a bench or
# a training without tuning should not pay. Built to lib/sfgm/ beside bin/ and tests/, and
# installed to PREFIX/lib/sfgm/, where the core looks for it relative to the running binary.
add_library(sfgm_pagmo_tuning MODULE pagmo_search.cpp)
target_include_directories(sfgm_pagmo_tuning PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sfgm_pagmo_tuning PRIVATE Pagmo::pagmo)
set_target_properties(sfgm_pagmo_tuning PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/sfgm
                                                   CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(NOT SFGM_SANITIZE)
  # Self-contained: it needs nothing from the program that loads it but the callback it is given.
  target_link_options(sfgm_pagmo_tuning PRIVATE LINKER:--no-undefined)
endif()
install(TARGETS sfgm_pagmo_tuning LIBRARY DESTINATION lib/sfgm)
