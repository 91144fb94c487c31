#include "core/run_params.h"

#include <iterator>

namespace core {

const char* scene_name(Scene scene) {
  // In the order of the enumerators.
  static constexpr const char* kNames[] = {"leidenfrost", "box", "ball"};
  static_assert(std::size(kNames) == static_cast<std::size_t>(Scene::ball) + 1);
  return kNames[static_cast<std::size_t>(scene)];
}

}  // namespace core
