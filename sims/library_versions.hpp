#pragma once
// Versions of the physics and maths libraries the simulators were built with, for the
// provenance of run summaries.
#include "core/json_file.hpp"

namespace testbed {

// {"box2d": "2.4.1", "ode": "0.16.2", "eigen": "3.4.0", "nlohmann_json": "3.11.2"}
Json library_versions();

}  // namespace testbed
