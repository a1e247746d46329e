#include "ancat/campaign/sample_store.hpp"

#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include "ancat/campaign/campaign_identity.hpp"
#include "ancat/core/atomic_file.hpp"
#include "ancat/core/error.hpp"

namespace ancat::campaign {

std::vector<nlohmann::json> read_runs(const std::filesystem::path& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream file(path);
  std::string line;
  while (std::getline(file, line)) {
    nlohmann::json entry = nlohmann::json::parse(line, nullptr, false);
    if (!entry.is_discarded() && entry.is_object() && entry.contains("kind")) lines.push_back(std::move(entry));
  }
  return lines;
}

nlohmann::json check_campaign_record(const std::filesystem::path& path, const nlohmann::json& identity) {
  std::string first;
  {
    std::ifstream file(path);
    std::getline(file, first);
  }
  const nlohmann::json header = nlohmann::json::parse(first, nullptr, false);
  if (header.is_discarded() || !header.is_object() || !header.contains("campaign"))
    throw core::ConfigError("--resume", 0, "resume",
                            path.string() +
                                " has no campaign record on its first line (begun by an older ancat), so its "
                                "settings cannot be checked: start the campaign in another --out");
  if (const auto difference = campaign_difference(header["campaign"], identity))
    throw core::ConfigError("--resume", 0, "resume",
                            "refused: " + *difference + " (" + path.string() +
                                "); a different campaign goes to a different --out");
  return header["campaign"];
}

void write_store(const std::filesystem::path& path, const nlohmann::json& identity,
                 const std::vector<nlohmann::json>& runs) {
  std::string text = nlohmann::json{{"campaign", identity}}.dump() + "\n";
  for (const nlohmann::json& run : runs) text += run.dump() + "\n";
  core::write_file_atomically(path, text);
}

bool append_line(const std::filesystem::path& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) return false;
  const std::string text = line + "\n";
  const ssize_t written = ::write(fd, text.data(), text.size());
  const bool ok = written == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

}  // namespace ancat::campaign
