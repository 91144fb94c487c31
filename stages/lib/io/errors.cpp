#include "io/errors.h"

#include <iostream>

#include "core/scaling.h"

namespace io {

int run_stage(const char* stage, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << stage << ": error: " << e.what() << "\n";
    return 2;
  } catch (const core::ParameterError& e) {
    std::cerr << stage << ": error: " << e.key() << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << stage << ": failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace io
