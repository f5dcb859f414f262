#pragma once
// Undo/redo as snapshots of the whole Scenario (after MuJoCo Studio): an edit is committed
// once (on mouse release, on Enter, on a finished text field), never per mouse move.
// Committing after an undo drops the redo branch.
#include <cstddef>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm::editor {

class UndoStack {
 public:
  explicit UndoStack(std::size_t limit = 256);
  void reset(const Scenario& scenario);  // forgets the history; `scenario` is the only state
  // Records `scenario` as the newest state; false (and nothing recorded) when it equals
  // the current one.
  bool commit(const Scenario& scenario);
  bool can_undo() const { return index_ > 0; }
  bool can_redo() const { return index_ + 1 < states_.size(); }
  const Scenario& undo();  // the state before; unchanged at the oldest
  const Scenario& redo();
  const Scenario& current() const { return states_[index_]; }
  std::size_t size() const { return states_.size(); }
  std::size_t position() const { return index_; }

 private:
  std::vector<Scenario> states_;
  std::size_t index_ = 0;
  std::size_t limit_;
};

bool same_scenario(const Scenario& a, const Scenario& b);  // equal as saved JSON

}  // namespace sfgm::editor
