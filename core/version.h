#pragma once
/// The version of camstick and the git commit it was built from ("-dirty" when the work
/// tree had uncommitted changes), for every file and report a run writes.
#include <string>

namespace camstick {

/// Semantic version of the project, e.g. "0.1.0".
std::string version();
/// Short git commit of the build, e.g. "8b92837a1c2d" or "8b92837a1c2d-dirty".
std::string git_commit();

}  // namespace camstick
