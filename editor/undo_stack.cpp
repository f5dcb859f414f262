#include "editor/undo_stack.hpp"

#include <algorithm>

#include "core/io/scenario_io.hpp"

namespace sfgm::editor {

bool same_scenario(const Scenario& a, const Scenario& b) { return scenario_to_json(a) == scenario_to_json(b); }

UndoStack::UndoStack(std::size_t limit) : states_(1), limit_(std::max<std::size_t>(limit, 2)) {}

void UndoStack::reset(const Scenario& scenario) {
  states_.assign(1, scenario);
  index_ = 0;
}

bool UndoStack::commit(const Scenario& scenario) {
  if (same_scenario(scenario, states_[index_])) return false;
  states_.resize(index_ + 1);  // a new branch replaces what could be redone
  states_.push_back(scenario);
  if (states_.size() > limit_) states_.erase(states_.begin());
  index_ = states_.size() - 1;
  return true;
}

const Scenario& UndoStack::undo() {
  if (can_undo()) --index_;
  return states_[index_];
}

const Scenario& UndoStack::redo() {
  if (can_redo()) ++index_;
  return states_[index_];
}

}  // namespace sfgm::editor
