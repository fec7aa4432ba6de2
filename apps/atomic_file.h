// Files are written to a temporary name beside the target and renamed into place, so an
// interrupted run never leaves a half-written file under the final name.
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace dyadsim::apps {

inline void write_file_atomic(const std::filesystem::path& path,
                              const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path tmp = path.string() + ".partial";
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw std::runtime_error("cannot open " + tmp.string() + " for writing: " + std::strerror(errno));
    write(os);
    os.flush();
    if (!os) throw std::runtime_error("error while writing " + tmp.string() + ": " + std::strerror(errno));
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace dyadsim::apps
