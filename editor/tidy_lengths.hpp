#pragma once
// Rounds every length of a scenario to the nanometre before it is committed, so that sums of
// snapped values save as 7.45, not 7.449999999999999, and no -0 is shown or saved.
#include "core/base/scenario.hpp"

namespace sfgm::editor {

void tidy_lengths(Scenario& scenario);

}  // namespace sfgm::editor
