#include "app/studio/action_table.hpp"

#include <imgui.h>

#include <algorithm>

namespace sfgm::studio {

const char* menu_name(Menu m) {
  switch (m) {
    case Menu::file:
      return "File";
    case Menu::view:
      return "View";
    case Menu::simulation:
      return "Simulation";
    case Menu::training:
      return "Training";
    case Menu::help:
      return "Help";
    case Menu::none:
      break;
  }
  return "";
}

bool key_works_in(Modes modes, bool edit_mode) { return modes == Modes::both || (modes == Modes::edit) == edit_mode; }

ActionTable& ActionTable::add(StudioAction action) {
  actions_.push_back(std::move(action));
  return *this;
}

const StudioAction* ActionTable::find(const std::string& name) const {
  const auto it = std::find_if(actions_.begin(), actions_.end(), [&](const StudioAction& a) { return a.name == name; });
  return it == actions_.end() ? nullptr : &*it;
}

const StudioAction* ActionTable::find_menu_item(const std::string& path) const {
  const auto it = std::find_if(actions_.begin(), actions_.end(), [&](const StudioAction& a) {
    return a.menu != Menu::none && path == std::string(menu_name(a.menu)) + "/" + a.name;
  });
  return it == actions_.end() ? nullptr : &*it;
}

void ActionTable::dispatch(const std::vector<KeyPress>& presses, bool edit_mode) const {
  for (const KeyPress& p : presses) {
    if (p.alt) continue;
    // A chord that asks for Shift wins over the same key without it.
    const StudioAction* best = nullptr;
    bool best_shift = false;
    for (const StudioAction& a : actions_) {
      if (!key_works_in(a.modes, edit_mode) || !a.run) continue;
      if (p.repeat && !a.repeat) continue;
      for (const KeyChord& k : a.keys) {
        if (k.key != p.key || k.ctrl != p.ctrl || (k.shift && !p.shift)) continue;
        if (best == nullptr || (k.shift && !best_shift)) {
          best = &a;
          best_shift = k.shift;
        }
      }
    }
    if (best != nullptr && best->available()) best->run();
  }
}

std::string ActionTable::draw_menu_bar(bool edit_mode, bool close_open_menu) const {
  (void)edit_mode;
  std::string open;
  if (!ImGui::BeginMainMenuBar()) return open;
  for (Menu m : {Menu::file, Menu::view, Menu::simulation, Menu::training, Menu::help}) {
    if (!ImGui::BeginMenu(menu_name(m))) continue;
    open = menu_name(m);
    if (close_open_menu) {
      ImGui::CloseCurrentPopup();
      open.clear();
    }
    bool first = true;
    for (const StudioAction& a : actions_) {
      if (a.menu != m) continue;
      if (a.separator_before && !first) ImGui::Separator();
      first = false;
      const bool enabled = a.available();
      if (a.submenu) {
        if (ImGui::BeginMenu(a.name.c_str(), enabled)) {
          a.submenu();
          ImGui::EndMenu();
        }
        continue;
      }
      const char* shortcut = a.shortcut.empty() ? nullptr : a.shortcut.c_str();
      const bool checked = a.checked && a.checked();
      if (ImGui::MenuItem(a.name.c_str(), shortcut, checked, enabled) && a.run) a.run();
    }
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
  return open;
}

std::vector<HelpRow> ActionTable::help_rows(bool edit_mode, const std::vector<HelpRow>& extra) const {
  std::vector<HelpRow> rows;
  for (const StudioAction& a : actions_) {
    if (a.keys.empty() || a.shortcut.empty() || !key_works_in(a.modes, edit_mode)) continue;
    rows.push_back({a.shortcut, a.name});
  }
  rows.insert(rows.end(), extra.begin(), extra.end());
  return rows;
}

}  // namespace sfgm::studio
