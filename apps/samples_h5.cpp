#include "apps/samples_h5.h"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace dyadsim::apps {

static_assert(std::is_same_v<hid_t, std::int64_t>, "samples_h5.h keeps HDF5's ids as int64_t");

std::string unit_of(std::string_view column) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 5> kSuffixes{
      {{"_N_m", "N m"}, {"_m_s", "m/s"}, {"_N", "N"}, {"_m", "m"}, {"_s", "s"}}};
  for (const auto& [suffix, unit] : kSuffixes)
    if (column.ends_with(suffix)) return std::string(unit);
  return "";
}

namespace {

using scenarios::Column;

// Rows per HDF5 chunk (ours, measured on a 120 s HFOP trial, docs/data.md). Stored as they
// are: the samples writer's chunk (TrialOptions::sink_rows), so each append fills whole
// chunks that go straight to the file. Compressed: 16384 (128 KiB of float64), a quarter
// of the deflate calls, 2.9 against 3.9 times a trial's CPU, and 1.7 % smaller.
constexpr hsize_t kStoredChunkRows = 4096, kCompressedChunkRows = 16384;

// The system's reason for the failed call, when HDF5's error stack holds one (its file
// driver's "error message = 'No space left on device'"), else "".
std::string system_reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        const std::string_view desc = e->desc ? e->desc : "", key = "error message = '";
        if (const auto at = desc.find(key); at != std::string_view::npos) {
          const std::string_view rest = desc.substr(at + key.size());
          *static_cast<std::string*>(out) = std::string(rest.substr(0, rest.find('\'')));
        }
        return 0;
      },
      &reason);
  return reason;
}

[[noreturn]] void fail(const std::string& what) {
  const std::string reason = system_reason();
  throw std::runtime_error(reason.empty() ? what : what + ": " + reason);
}

// An HDF5 handle closed on scope exit; a negative id is the library's error.
struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  Id(hid_t i, herr_t (*c)(hid_t), const std::string& what) : id(i), close(c) {
    if (id < 0) fail(what);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { close(id); }
  operator hid_t() const { return id; }
};

void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

// HDF5 prints its error stack unless told not to, and in a thread-safe build (Debian's)
// that setting is per thread: the samples are written on the samples writer's.
void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void set_text_attribute(hid_t on, const char* name, const std::string& value, const std::string& what) {
  const Id type(H5Tcopy(H5T_C_S1), H5Tclose, what);
  check(H5Tset_size(type, std::max<std::size_t>(1, value.size())), what);
  const Id space(H5Screate(H5S_SCALAR), H5Sclose, what);
  const Id attr(H5Acreate2(on, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, what);
  check(H5Awrite(attr, type, value.c_str()), what);
}

// A text cell as the file holds it: the CSV's NA for a missing one.
std::string_view cell(const Column& c, std::size_t r) {
  const std::string_view v = c.text(r);
  return v.empty() ? scenarios::kMissing : v;
}

std::size_t text_width(const Column& c) { return std::max(c.width, scenarios::kMissing.size()); }

}  // namespace

SamplesH5File::SamplesH5File(const std::filesystem::path& file, int gzip_level)
    : what_("cannot write " + file.string() + " (HDF5)"), gzip_level_(gzip_level) {
  if (gzip_level < 0 || gzip_level > 9) throw std::invalid_argument("samples.h5: gzip level " + std::to_string(gzip_level) + " is not 0-9");
  // HDF5 1.10 crashes at exit when a file's close has failed (a full disk), in the exit
  // handler that closes what is still open (HDFGroup/hdf5 #2257, h5py #914). Without it,
  // what is open at exit is left to the system; close() closes every id it opened.
  H5dont_atexit();
  quiet();
  file_ = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) fail(what_);
}

SamplesH5File::~SamplesH5File() {
  quiet();
  for (hid_t t : types_)
    if (t >= 0) H5Tclose(t);
  for (hid_t d : datasets_) H5Dclose(d);
  if (file_ >= 0) H5Fclose(file_);
}

void SamplesH5File::lay_out(const scenarios::Table& rows) {
  std::string names;
  for (const Column& c : rows.columns) names += (names.empty() ? "" : ",") + c.name;
  set_text_attribute(file_, "columns", names, what_);
  const hsize_t none = 0, unlimited = H5S_UNLIMITED;
  const Id space(H5Screate_simple(1, &none, &unlimited), H5Sclose, what_);
  const Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, what_);
  const hsize_t chunk_rows = gzip_level_ > 0 ? kCompressedChunkRows : kStoredChunkRows;
  check(H5Pset_chunk(dcpl, 1, &chunk_rows), what_);
  check(H5Pset_fill_time(dcpl, H5D_FILL_TIME_NEVER), what_);  // every row is written
  if (gzip_level_ > 0) {
    check(H5Pset_shuffle(dcpl), what_);
    check(H5Pset_deflate(dcpl, static_cast<unsigned>(gzip_level_)), what_);
  }
  // A chunk cache of one chunk per column: a chunk goes to the file once it is full, and the
  // memory stays that of one chunk per column (HDF5's default, 1 MiB a column, kept 20 MB).
  const Id dapl(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose, what_);
  check(H5Pset_chunk_cache(dapl, 521, chunk_rows * sizeof(double), 1.0), what_);
  for (const Column& c : rows.columns) {
    const std::string where = what_ + ": column " + c.name;
    hid_t type = c.type == Column::Type::kReal ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
    types_.push_back(-1);
    if (c.type == Column::Type::kText) {
      if (c.width == 0) throw std::logic_error(where + ": a text column without a width cannot be laid out");
      types_.back() = H5Tcopy(H5T_C_S1);
      check(types_.back() < 0 ? -1 : H5Tset_size(types_.back(), text_width(c)), where);
      check(H5Tset_strpad(types_.back(), H5T_STR_NULLPAD), where);
      type = types_.back();
    }
    const hid_t d = H5Dcreate2(file_, c.name.c_str(), type, space, H5P_DEFAULT, dcpl, dapl);
    check(d < 0 ? -1 : 0, where);
    datasets_.push_back(d);
    set_text_attribute(d, "unit", unit_of(c.name), where);
    if (c.missing) {
      const Id scalar(H5Screate(H5S_SCALAR), H5Sclose, where);
      const Id attr(H5Acreate2(d, "missing", H5T_NATIVE_INT64, scalar, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, where);
      check(H5Awrite(attr, H5T_NATIVE_INT64, &*c.missing), where);
    }
  }
}

void SamplesH5File::append(const scenarios::Table& rows) {
  quiet();
  if (datasets_.empty()) lay_out(rows);
  if (rows.columns.size() != datasets_.size()) throw std::logic_error(what_ + ": the columns changed between chunks");
  if (rows.rows == 0) return;
  const hsize_t start = rows_, n = rows.rows, total = start + n;
  const Id memory(H5Screate_simple(1, &n, nullptr), H5Sclose, what_);
  std::vector<double> reals;
  std::vector<std::int64_t> integers;
  std::string texts;
  for (std::size_t i = 0; i < rows.columns.size(); ++i) {
    const Column& c = rows.columns[i];
    const std::string where = what_ + ": column " + c.name;
    const void* data = nullptr;
    hid_t type = H5T_NATIVE_DOUBLE;
    if (c.type == Column::Type::kReal) {
      reals.resize(n);
      for (std::size_t r = 0; r < n; ++r) reals[r] = c.real(r);
      data = reals.data();
    } else if (c.type == Column::Type::kInteger) {
      integers.resize(n);
      for (std::size_t r = 0; r < n; ++r) integers[r] = c.integer(r);
      type = H5T_NATIVE_INT64;
      data = integers.data();
    } else {
      const std::size_t width = text_width(c);
      texts.assign(n * width, '\0');
      for (std::size_t r = 0; r < n; ++r) {
        const std::string_view v = cell(c, r);
        if (v.size() > width) throw std::logic_error(where + ": \"" + std::string(v) + "\" is wider than the column");
        std::ranges::copy(v, texts.begin() + static_cast<std::ptrdiff_t>(r * width));
      }
      type = types_[i];
      data = texts.data();
    }
    check(H5Dset_extent(datasets_[i], &total), where);
    const Id file_space(H5Dget_space(datasets_[i]), H5Sclose, where);
    check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &start, nullptr, &n, nullptr), where);
    check(H5Dwrite(datasets_[i], type, memory, file_space, H5P_DEFAULT, data), where);
  }
  rows_ = total;
}

void SamplesH5File::close() {
  quiet();
  bool ok = true;
  for (hid_t& t : types_)
    if (t >= 0) ok &= H5Tclose(std::exchange(t, -1)) >= 0;
  for (hid_t d : datasets_) ok &= H5Dclose(d) >= 0;
  datasets_.clear();
  if (file_ >= 0) ok &= H5Fclose(std::exchange(file_, -1)) >= 0;
  if (!ok) fail(what_);
}

}  // namespace dyadsim::apps
