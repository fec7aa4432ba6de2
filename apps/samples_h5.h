// samples.h5 (`dyadsim trial --samples --samples-format h5`): samples.csv's columns as
// HDF5 datasets, for h5py, MATLAB's h5read and pandas through h5py.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/table.h"

namespace dyadsim::apps {

// One 1-D dataset per column, named as the CSV column and in its order (the file's
// attribute "columns"), with the attribute "unit" ("m", "m/s", "N", "N m", "s", or "" for
// counts and codes). Reals are float64 (NaN where the CSV has NA), integers int64 (the
// column's missing value, the attribute "missing", where the CSV has NA), texts
// fixed-length ASCII of the column's width ("NA" where the CSV has NA). The rows come a
// chunk at a time, as a trial runs (scenarios/samples_writer.h): the first append lays
// the datasets out, each one extends them. Errors throw std::runtime_error naming the file.
class SamplesH5File {
 public:
  // gzip_level 0: stored as they are; 1-9: HDF5's shuffle then gzip at that level.
  SamplesH5File(const std::filesystem::path& file, int gzip_level);
  ~SamplesH5File();  // closes without the checks of close()
  SamplesH5File(const SamplesH5File&) = delete;
  SamplesH5File& operator=(const SamplesH5File&) = delete;

  void append(const scenarios::Table& rows);  // a text column needs its width (Column::width)
  void close();                                // everything on disk

 private:
  void lay_out(const scenarios::Table& rows);

  std::string what_;
  int gzip_level_;
  std::int64_t file_ = -1;              // hid_t (hdf5.h stays out of the header)
  std::vector<std::int64_t> datasets_;  // one per column
  std::vector<std::int64_t> types_;     // the texts' string types (-1 for numbers)
  std::uint64_t rows_ = 0;  // written so far
};

// The unit that a column name's suffix carries (docs/data.md): "h0_velocity_m_s" -> "m/s".
std::string unit_of(std::string_view column);

}  // namespace dyadsim::apps
