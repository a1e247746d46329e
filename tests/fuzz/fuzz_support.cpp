#include "fuzz_support.hpp"

#include <cmath>
#include <fstream>

#include <unistd.h>

namespace ancat::fuzz {

const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path folder = [] {
    const char* base = std::getenv("TMPDIR");
    std::filesystem::path path = std::filesystem::path(base && *base ? base : "/tmp") /
                                 ("ancat-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path;
  }();
  return folder;
}

void write_file(const std::filesystem::path& path, std::string_view text) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!file) finding("cannot write the scratch file " + path.string());
}

void finding(const std::string& what) {
  std::fprintf(stderr, "ancat fuzz finding: %s\n", what.c_str());
  std::abort();
}

void require_finite(double value, const std::string& what) {
  if (!std::isfinite(value)) finding(what + " is not finite");
}

}  // namespace ancat::fuzz
