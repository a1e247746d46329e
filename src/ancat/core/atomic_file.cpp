#include "ancat/core/atomic_file.hpp"

#include <fstream>
#include <system_error>

#include <unistd.h>

#include "ancat/core/error.hpp"

namespace ancat::core {

void create_folder(const std::filesystem::path& folder) {
  if (folder.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder, ec))
    throw IoError("cannot create folder " + folder.string() + ": " +
                  (ec ? ec.message() : std::string("a file of that name is in the way")));
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  std::error_code ec;
  if (path.has_parent_path()) create_folder(path.parent_path());
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot open " + temporary.string() + " for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    out.close();  // a full disk shows here at the latest
    if (!out) {
      std::filesystem::remove(temporary, ec);  // no half-written file is left
      throw IoError("cannot write " + path.string() + " (disk full?)");
    }
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw IoError("cannot rename into " + path.string());
  }
}

}  // namespace ancat::core
