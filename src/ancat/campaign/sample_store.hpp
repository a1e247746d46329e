#pragma once
/// \file
/// samples.jsonl, the store of a campaign: the first line records the campaign (its identity,
/// campaign_identity.hpp), each further line is one finished run, appended at once (one write(2)
/// on an O_APPEND descriptor, then fsync), so an interruption loses at most the runs in flight and
/// a cut last line is recognised and redone.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ancat::campaign {

/// The run lines of `path` that parse (a line cut by an interruption is skipped: its run is
/// redone); the campaign record on the first line is not among them.
std::vector<nlohmann::json> read_runs(const std::filesystem::path& path);

/// The campaign record on the first line of `path` (the identity it was begun with), checked
/// against `identity`: throws core::ConfigError when the file has none (begun by an older ancat)
/// or when the two differ, naming what differs.
nlohmann::json check_campaign_record(const std::filesystem::path& path, const nlohmann::json& identity);

/// Writes `path` anew (atomically): the campaign record of `identity`, then `runs`.
void write_store(const std::filesystem::path& path, const nlohmann::json& identity,
                 const std::vector<nlohmann::json>& runs);

/// Appends one line with a single write(2) on an O_APPEND descriptor and fsyncs it: lines from
/// several threads (under a mutex) or MPI ranks never interleave on a local file system. False
/// when the line could not be written.
bool append_line(const std::filesystem::path& path, const std::string& line);

}  // namespace ancat::campaign
