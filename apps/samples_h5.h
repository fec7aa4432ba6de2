// samples.h5 (`dyadsim trial --samples --samples-format h5`): samples.csv's columns as
// HDF5 datasets, for h5py, MATLAB's h5read and pandas through h5py.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scenarios/table.h"

namespace dyadsim::apps {

// One gzip-compressed 1-D dataset per column, named as the CSV column and in its order
// (the file's attribute "columns"), with the attribute "unit" ("m", "m/s", "N", "N m", "s",
// or "" for counts and codes). Reals are float64 (NaN where the CSV has NA), integers
// int64 (the column's missing value, the attribute "missing", where the CSV has NA),
// texts fixed-length ASCII ("NA" where the CSV has NA). Throws std::runtime_error naming
// the file.
void write_samples_h5(const scenarios::Table& table, const std::filesystem::path& file);

// The unit that a column name's suffix carries (docs/data.md): "h0_velocity_m_s" -> "m/s".
std::string unit_of(std::string_view column);

}  // namespace dyadsim::apps
