// The CLI's evaluate and train in the module: the very commands of `sfgm` (app/cli), parsed
// from the same arguments, so sfgm.evaluate / sfgm.train / sfgm.sweep write the same files.
#include <pybind11/stl.h>

#include <algorithm>

#include "app/cli/commands.hpp"
#include "app/cli/evaluation_runner.hpp"
#include "app/python/bindings.hpp"
#include "app/python/planned_evaluation.hpp"
#include "app/python/trial_codec.hpp"

namespace sfgm::py {
namespace {

namespace pyb = pybind11;

// Parses and runs `sfgm ARGS...` on `app`, without the GIL; a usage error is a ValueError.
void run_app(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  pyb::gil_scoped_release release;
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    pyb::gil_scoped_acquire acquire;
    pyb::print(app.help());
  } catch (const CLI::ParseError& e) {
    pyb::gil_scoped_acquire acquire;
    throw pyb::value_error("sfgm " + (args.empty() ? std::string() : args.back()) + ": " + e.what());
  }
}

CLI::App& new_app(CLI::App& app) {
  app.require_subcommand(1);
  return app;
}

void run_cli(const std::vector<std::string>& args) {
  CLI::App app{"sfgm"};
  new_app(app);
  cli::add_train_command(app);
  cli::add_evaluate_command(app);
  run_app(app, args);
}

// `sfgm evaluate ARGS` with its trials from `runner(n)`: a list of encoded batches that hold,
// in order, all n trials of the evaluation.
void evaluate_with(const std::vector<std::string>& args, const pyb::function& runner) {
  CLI::App app{"sfgm"};
  new_app(app);
  cli::add_evaluate_command(
      app, [&](const std::vector<Scenario>& s, const std::vector<Method>& m, const EvaluationConfig& c) {
        const std::size_t n = evaluation_size(s, m, c);
        std::vector<std::string> batches;
        {
          pyb::gil_scoped_acquire acquire;
          batches = runner(n).cast<std::vector<std::string>>();
        }
        std::vector<TrialResult> trials;
        for (const std::string& b : batches) {
          std::vector<TrialResult> part = decode_trials(b);
          std::move(part.begin(), part.end(), std::back_inserter(trials));
        }
        if (trials.size() != n)
          throw std::runtime_error("the sweep returned " + std::to_string(trials.size()) + " trials of " +
                                   std::to_string(n));
        return trials;
      });
  run_app(app, args);
}

}  // namespace

void bind_cli(pyb::module_& m) {
  m.def("_run_cli", &run_cli, pyb::arg("args"), "Runs `sfgm ARGS...` (train or evaluate) in this process");
  pyb::class_<PlannedEvaluation>(m, "_PlannedEvaluation")
      .def(pyb::init<std::vector<std::string>>(), pyb::arg("args"), pyb::call_guard<pyb::gil_scoped_release>())
      .def_property_readonly("size", &PlannedEvaluation::size)
      .def(
          "run",
          [](PlannedEvaluation& s, std::size_t begin, std::size_t end) {
            std::string encoded;
            {
              pyb::gil_scoped_release release;
              encoded = s.run(begin, end);
            }
            return pyb::bytes(encoded);
          },
          pyb::arg("begin"), pyb::arg("end"));
  m.def("_evaluate_with", &evaluate_with, pyb::arg("args"), pyb::arg("runner"));
}

}  // namespace sfgm::py
