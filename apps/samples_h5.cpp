#include "apps/samples_h5.h"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dyadsim::apps {

std::string unit_of(std::string_view column) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 5> kSuffixes{
      {{"_N_m", "N m"}, {"_m_s", "m/s"}, {"_N", "N"}, {"_m", "m"}, {"_s", "s"}}};
  for (const auto& [suffix, unit] : kSuffixes)
    if (column.ends_with(suffix)) return std::string(unit);
  return "";
}

namespace {

// An HDF5 handle closed on scope exit; a negative id is the library's error.
struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  Id(hid_t i, herr_t (*c)(hid_t), const std::string& what) : id(i), close(c) {
    if (id < 0) throw std::runtime_error(what);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { close(id); }
  operator hid_t() const { return id; }
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error(what);
}

void set_text_attribute(hid_t on, const char* name, const std::string& value, const std::string& what) {
  const Id type(H5Tcopy(H5T_C_S1), H5Tclose, what);
  check(H5Tset_size(type, std::max<std::size_t>(1, value.size())), what);
  const Id space(H5Screate(H5S_SCALAR), H5Sclose, what);
  const Id attr(H5Acreate2(on, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, what);
  check(H5Awrite(attr, type, value.c_str()), what);
}

}  // namespace

void write_samples_h5(const scenarios::Table& table, const std::filesystem::path& file) {
  using scenarios::Column;
  const std::string what = "cannot write " + file.string() + " (HDF5)";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as exceptions, not prints
  const Id f(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, what);
  const auto rows = static_cast<hsize_t>(table.rows);
  std::string names;
  for (const Column& c : table.columns) names += (names.empty() ? "" : ",") + c.name;
  set_text_attribute(f, "columns", names, what);
  const Id space(H5Screate_simple(1, &rows, nullptr), H5Sclose, what);
  const Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, what);
  if (rows > 0) {
    const hsize_t chunk = std::min<hsize_t>(rows, 16384);
    check(H5Pset_chunk(dcpl, 1, &chunk), what);
    check(H5Pset_shuffle(dcpl), what);
    check(H5Pset_deflate(dcpl, 4), what);
  }
  for (const Column& c : table.columns) {
    const std::string where = what + ": column " + c.name;
    std::vector<double> reals;
    std::vector<std::int64_t> integers;
    std::string texts;
    std::size_t width = 1;
    hid_t type = H5T_NATIVE_DOUBLE;
    std::optional<Id> text_type;
    const void* data = nullptr;
    if (c.type == Column::Type::kReal) {
      for (std::size_t r = 0; r < table.rows; ++r) reals.push_back(c.real(r));
      data = reals.data();
    } else if (c.type == Column::Type::kInteger) {
      for (std::size_t r = 0; r < table.rows; ++r) integers.push_back(c.integer(r));
      type = H5T_NATIVE_INT64;
      data = integers.data();
    } else {
      auto cell = [&](std::size_t r) {
        const std::string_view v = c.text(r);
        return v.empty() ? scenarios::kMissing : v;
      };
      for (std::size_t r = 0; r < table.rows; ++r) width = std::max(width, cell(r).size());
      texts.assign(table.rows * width, '\0');
      for (std::size_t r = 0; r < table.rows; ++r) std::ranges::copy(cell(r), texts.begin() + r * width);
      text_type.emplace(H5Tcopy(H5T_C_S1), H5Tclose, where);
      check(H5Tset_size(*text_type, width), where);
      check(H5Tset_strpad(*text_type, H5T_STR_NULLPAD), where);
      type = *text_type;
      data = texts.data();
    }
    const Id d(H5Dcreate2(f, c.name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose, where);
    if (rows > 0) check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), where);
    set_text_attribute(d, "unit", unit_of(c.name), where);
    if (c.missing) {
      const Id scalar(H5Screate(H5S_SCALAR), H5Sclose, where);
      const Id attr(H5Acreate2(d, "missing", H5T_NATIVE_INT64, scalar, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, where);
      check(H5Awrite(attr, H5T_NATIVE_INT64, &*c.missing), where);
    }
  }
  check(H5Fflush(f, H5F_SCOPE_GLOBAL), what);
}

}  // namespace dyadsim::apps
