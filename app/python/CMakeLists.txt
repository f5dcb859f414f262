# The Python package `sfgm`: the _sfgm extension (pybind11) linking sfgm_core and the CLI's
# commands, and the pure-Python files beside it. Built into build/python/sfgm (importable with
# PYTHONPATH=build/python); installed into PREFIX/${SFGM_PYTHON_INSTALL_DIR}/sfgm.
set(SFGM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
# The extension is a shared object: what it links must be position-independent.
set_target_properties(sfgm_core sfgm_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(_sfgm module.cpp bind_env.cpp bind_vector.cpp bind_cli.cpp arrays.cpp guide_env.cpp
                    observation.cpp vector_env.cpp batch_pool.cpp trial_codec.cpp planned_evaluation.cpp)
target_link_libraries(_sfgm PRIVATE sfgm_cli sfgm_core)
set_target_properties(_sfgm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SFGM_PYTHON_DIR}/sfgm)
# pybind11's own headers warn under our -Wold-style-cast/-Wshadow: theirs, not ours.
target_compile_options(_sfgm PRIVATE -Wno-old-style-cast -Wno-shadow)

file(GLOB SFGM_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sfgm/*.py)
set(sfgm_python_copies "")
foreach(file ${SFGM_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${SFGM_PYTHON_DIR}/sfgm/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${SFGM_PYTHON_DIR}/sfgm/${name}
                     DEPENDS ${file})
  list(APPEND sfgm_python_copies ${SFGM_PYTHON_DIR}/sfgm/${name})
endforeach()
add_custom_target(sfgm_python ALL DEPENDS ${sfgm_python_copies} _sfgm sfgm sfgm_pagmo_tuning)

install(TARGETS _sfgm LIBRARY DESTINATION ${SFGM_PYTHON_INSTALL_DIR}/sfgm)
install(FILES ${SFGM_PYTHON_FILES} DESTINATION ${SFGM_PYTHON_INSTALL_DIR}/sfgm)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/sfgm/examples/python)
