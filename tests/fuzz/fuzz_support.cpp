#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

#include <fstream>

namespace camstick::fuzz {

std::string as_file(const std::string& text, const char* suffix) {
  const std::string path = "/tmp/camstick_fuzz_" + std::to_string(::getpid()) + suffix;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  return path;
}

}  // namespace camstick::fuzz
