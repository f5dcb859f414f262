#pragma once
// One decision's choice of the 12 parameters (Sec. III-D): the Table II levels it was made in
// and the parameter values they stand for. Every caller of Episode::step passes one.
#include "core/model/parameters.hpp"

namespace sfgm {

struct Decision {
  ParameterLevels levels{};  // each in [1, 25]; all 0 when raw values were chosen, not levels
  SfgmParameters parameters;

  // The decision for `levels`: their values by Table II.
  static Decision of_levels(const ParameterLevels& levels) { return {levels, parameters_from_levels(levels)}; }
  // Raw parameter values chosen without levels (e.g. `sfgm run --params`).
  static Decision of_parameters(const SfgmParameters& parameters) { return {ParameterLevels{}, parameters}; }
  bool has_levels() const { return levels[0] >= 1; }
};

}  // namespace sfgm
