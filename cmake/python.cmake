# Finds what the Python module needs: Debian's python3 (not another interpreter first on PATH,
# whose ABI and site-packages differ), its development headers, pybind11 and numpy.
# SFGM_PYTHON is ON when the module is built.
set(SFGM_PYTHON OFF)
if(SFGM_SANITIZE AND SFGM_BUILD_PYTHON STREQUAL "AUTO")
  # python3 cannot load a module built with AddressSanitizer unless the runtime is preloaded.
  message(STATUS "Python module sfgm: not built with the sanitizers (SFGM_BUILD_PYTHON=ON forces it)")
elseif(NOT SFGM_BUILD_PYTHON STREQUAL "OFF")
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the sfgm module is built for and tested with")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  set(sfgm_python_missing "")
  if(NOT Python3_FOUND)
    set(sfgm_python_missing "python3 with its headers (python3-dev)")
  else()
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.10 CONFIG QUIET)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE sfgm_numpy_status
                    OUTPUT_QUIET ERROR_QUIET)
    if(NOT pybind11_FOUND)
      set(sfgm_python_missing "pybind11 (pybind11-dev)")
    elseif(NOT sfgm_numpy_status EQUAL 0)
      set(sfgm_python_missing "numpy for ${Python3_EXECUTABLE} (python3-numpy)")
    endif()
  endif()
  if(sfgm_python_missing STREQUAL "")
    set(SFGM_PYTHON ON)
    message(STATUS "Python module sfgm: built for ${Python3_EXECUTABLE} (${Python3_VERSION})")
  elseif(SFGM_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "SFGM_BUILD_PYTHON=ON but ${sfgm_python_missing} was not found")
  else()
    message(STATUS "Python module sfgm: not built, ${sfgm_python_missing} not found")
  endif()
endif()
# Where `cmake --install` puts the package: Debian's python3 reads PREFIX/lib/python3/dist-packages
# for the prefixes /usr and /usr/local.
set(SFGM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Install directory of the sfgm Python package, relative to the prefix")
