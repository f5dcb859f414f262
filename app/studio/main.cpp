// sfgm-studio: see docs/STUDIO.md.
#include <exception>
#include <iostream>

#include "app/studio/studio_app.hpp"

int main(int argc, char** argv) {
  sfgm::studio::StudioOptions options;
  if (auto exit_code = sfgm::studio::parse_options(argc, argv, options)) return *exit_code;
  try {
    sfgm::studio::Studio studio(std::move(options));
    return studio.run();
  } catch (const std::exception& e) {
    std::cerr << "sfgm-studio: " << e.what() << "\n";
    return 1;
  }
}
