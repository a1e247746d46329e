// Replays fuzz inputs through a harness without libFuzzer (issue #15 item 1): every file named,
// and every file in every folder named, is one input. Used by `make test` to run the seed corpus
// and the regressions found by `make fuzz` under the normal and the sanitizer builds.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

int replay(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::fprintf(stderr, "replay %s (%zu bytes)\n", path.c_str(), bytes.size());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  int count = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path path(argv[i]);
    if (std::filesystem::is_directory(path)) {
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::directory_iterator(path))
        if (entry.is_regular_file() && entry.path().filename().string()[0] != '.') files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      for (const auto& file : files) count += replay(file);
    } else if (std::filesystem::exists(path)) {
      count += replay(path);
    } else {
      std::fprintf(stderr, "replay: %s not found\n", path.c_str());
      return 2;
    }
  }
  std::fprintf(stderr, "replayed %d input(s) without a finding\n", count);
  return count > 0 ? 0 : 1;
}
