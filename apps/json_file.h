// JSON input files (a replication's summary.json, a shard's batch.json, a regression
// baseline, a trial.json...): every parse error names the file it came from.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dyadsim::apps {

// Parses text read from `source`; malformed or truncated text throws
// std::invalid_argument "<source>: not valid JSON: parse error at line 1, column 7: ...".
inline nlohmann::ordered_json parse_json(std::string_view text, const std::filesystem::path& source) {
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();  // "[json.exception.parse_error.101] parse error at ..."
    if (const std::size_t tag = what.find("] "); what.starts_with("[json.exception") && tag != std::string::npos)
      what.erase(0, tag + 2);
    throw std::invalid_argument(source.string() + ": not valid JSON: " + what);
  }
}

// Reads and parses a whole file; a missing or unreadable file throws naming it too.
inline nlohmann::ordered_json read_json(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot read it");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::invalid_argument(path.string() + ": error while reading it");
  return parse_json(text.str(), path);
}

}  // namespace dyadsim::apps
