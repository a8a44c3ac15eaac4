#include "core/io/relative_path.h"

namespace camstick::io {

std::string relative_if_below(const std::filesystem::path& file, const std::filesystem::path& base) {
  const std::filesystem::path normal = std::filesystem::absolute(file).lexically_normal();
  const std::filesystem::path relative = normal.lexically_relative(std::filesystem::absolute(base).lexically_normal());
  const bool below = !relative.empty() && *relative.begin() != "..";
  return below ? relative.string() : normal.string();
}

}  // namespace camstick::io
