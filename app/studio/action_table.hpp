#pragma once
// The studio's commands as one table: each action's name, shortcut, menu, when it is enabled
// and what it does. The key dispatch, the menu bar and the F1 help are all generated from it,
// so a key, its menu entry and its help line cannot disagree.
#include <functional>
#include <string>
#include <vector>

#include "app/studio/core/frame_report.hpp"
#include "app/studio/core/key_queue.hpp"

namespace sfgm::studio {

enum class Menu { none, file, view, simulation, training, help };
const char* menu_name(Menu m);

struct KeyChord {
  int key = 0;
  bool ctrl = false;
  bool shift = false;  // required when true; otherwise Shift is ignored
};

// Where an action's key works: the studio's simulate mode, edit mode, or both.
enum class Modes { simulate, edit, both };

struct StudioAction {
  std::string name;               // the menu label and the help line
  std::string shortcut;           // as shown: "Ctrl+O", "Space", "1"
  std::vector<KeyChord> keys;     // none: menu only
  Menu menu = Menu::none;         // none: key only (listed in the help)
  Modes modes = Modes::simulate;  // where the key works
  bool repeat = false;            // held keys repeat
  bool separator_before = false;  // in its menu
  std::function<bool()> enabled;  // null: always
  std::function<bool()> checked;  // null: not a toggle
  std::function<void()> run;
  std::function<void()> submenu;  // set: drawn as a submenu instead of an item
  bool available() const { return !enabled || enabled(); }
};

class ActionTable {
 public:
  ActionTable& add(StudioAction action);
  const std::vector<StudioAction>& actions() const { return actions_; }

  // Runs the action of every key press, in order (a press repeated five times runs five times).
  void dispatch(const std::vector<KeyPress>& presses, bool edit_mode) const;
  // Returns the name of the menu open this frame ("" when none).
  // `close_open_menu`: Esc was pressed, the open menu closes (ImGui 1.86 leaves that to its
  // keyboard navigation, which the studio does not turn on).
  std::string draw_menu_bar(bool edit_mode, bool close_open_menu) const;
  // The help rows of the mode: the actions whose key works there, then `extra`.
  std::vector<HelpRow> help_rows(bool edit_mode, const std::vector<HelpRow>& extra) const;
  const StudioAction* find(const std::string& name) const;
  // The item `path` ("Menu/Item", as menu_name and the item's name) of the menu bar.
  const StudioAction* find_menu_item(const std::string& path) const;

 private:
  std::vector<StudioAction> actions_;
};

bool key_works_in(Modes modes, bool edit_mode);

}  // namespace sfgm::studio
