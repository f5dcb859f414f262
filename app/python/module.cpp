// The _sfgm extension module behind the sfgm package (app/python/sfgm): episodes, batched
// episodes and the CLI's evaluate and train, linked against sfgm_core.
#include <pybind11/pybind11.h>

#include "app/cli/scenario_arg.hpp"
#include "app/python/bindings.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/scenario_io.hpp"

namespace py = pybind11;

namespace sfgm::py {

Scenario scenario_from(const pybind11::handle& scenario) {
  if (pybind11::isinstance<pybind11::dict>(scenario)) {
    const std::string text = pybind11::module_::import("json").attr("dumps")(scenario).cast<std::string>();
    return parse_scenario(text, "<dict>");
  }
  const std::string path = pybind11::module_::import("os").attr("fspath")(scenario).cast<std::string>();
  return load_scenario(path);
}

LrfMethod lrf_from(const std::string& name) {
  if (name == "analytic") return LrfMethod::analytic;
  if (name == "box2d") return LrfMethod::box2d;
  throw pybind11::value_error("lrf must be \"analytic\" or \"box2d\", not \"" + name + "\"");
}

}  // namespace sfgm::py

PYBIND11_MODULE(_sfgm, m) {
  m.doc() = "SFGM Studio's simulator (sfgm_core) for Python: see the sfgm package";
  // A refused file (scenario, policy, parameters): the message names the file, the place in it
  // and what is wrong, one problem a line. A ValueError, as Python's own parsers raise.
  static py::exception<sfgm::FileError> file_error(m, "FileError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sfgm::FileError& e) {
      file_error(e.what());
    } catch (const sfgm::cli::ScenarioRejected& e) {
      file_error(e.what());
    }
  });
  sfgm::py::bind_env(m);
  sfgm::py::bind_vector(m);
  sfgm::py::bind_cli(m);
}
