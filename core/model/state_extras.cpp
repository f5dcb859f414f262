#include "core/model/state_extras.hpp"

#include <cmath>

#include "core/model/constants.hpp"

namespace sfgm {

int passage_bin(double width_m) {
  if (width_m < kNarrowPassage_m) return 2;
  return width_m < kMediumPassage_m ? 1 : 0;
}

int turn_bin(double turn_rad) {
  const double deg = std::abs(turn_rad) * 180.0 / kPi;
  if (deg < kStraightTurn_deg) return 0;
  return deg < kBendTurn_deg ? 1 : 2;
}

std::uint32_t extras_multiplier(const StateExtras& extras) {
  return (extras.passage_width ? kExtraBins : 1u) * (extras.turn_ahead ? kExtraBins : 1u);
}

std::uint32_t state_count(const StateExtras& extras) { return kStateCount * extras_multiplier(extras); }

std::uint32_t extended_state(std::uint32_t table_index, const SituationAhead& ahead, const StateExtras& extras) {
  std::uint32_t code = 0, radix = 1;
  if (extras.passage_width) {
    code += static_cast<std::uint32_t>(ahead.passage) * radix;
    radix *= kExtraBins;
  }
  if (extras.turn_ahead) code += static_cast<std::uint32_t>(ahead.turn) * radix;
  return table_index + kStateCount * code;
}

std::optional<StateExtras> parse_state_extras(std::string_view text, std::string* bad) {
  StateExtras extras;
  while (!text.empty()) {
    const std::size_t comma = text.find(',');
    const std::string_view name = text.substr(0, comma);
    if (name == "passage-width")
      extras.passage_width = true;
    else if (name == "turn-ahead")
      extras.turn_ahead = true;
    else {
      if (bad) *bad = std::string(name);
      return std::nullopt;
    }
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
  }
  return extras;
}

std::string state_extras_text(const StateExtras& extras) {
  std::string out;
  if (extras.passage_width) out = "passage-width";
  if (extras.turn_ahead) out += out.empty() ? "turn-ahead" : ",turn-ahead";
  return out;
}

}  // namespace sfgm
