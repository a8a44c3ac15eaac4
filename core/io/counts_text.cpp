#include "core/io/counts_text.h"

#include <fmt/format.h>

namespace camstick::io {

std::string counts_text(const std::map<std::string, long>& counts, const std::string& none) {
  std::string text;
  for (const auto& [reason, n] : counts) text += fmt::format("{}{} {}", text.empty() ? "" : "; ", reason, n);
  return text.empty() ? none : text;
}

}  // namespace camstick::io
