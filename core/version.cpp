#include "core/version.h"

#include "camstick_commit.h"

namespace camstick {

std::string version() { return CAMSTICK_VERSION; }
std::string git_commit() { return CAMSTICK_GIT_COMMIT; }

}  // namespace camstick
