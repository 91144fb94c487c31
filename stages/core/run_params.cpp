#include "core/run_params.h"

namespace core {

const char* scene_name(Scene scene) {
  switch (scene) {
    case Scene::leidenfrost:
      return "leidenfrost";
    case Scene::box:
      return "box";
    case Scene::ball:
      return "ball";
  }
  return "unknown";
}

}  // namespace core
