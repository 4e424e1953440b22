#include "sims/library_versions.hpp"

#include <box2d/b2_common.h>

#include <Eigen/Core>
#include <string>

namespace testbed {

Json library_versions() {
  const auto dotted = [](int a, int b, int c) {
    return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
  };
  return Json{
      {"box2d", dotted(b2_version.major, b2_version.minor, b2_version.revision)},
      {"ode", TESTBED_ODE_VERSION},  // from pkg-config at configure time (ODE has no version call)
      {"eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"nlohmann_json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                               NLOHMANN_JSON_VERSION_PATCH)}};
}

}  // namespace testbed
