// A CSV file's columns, defined once. The CSV writers and the Python module (python/) both
// read a Table, so a column's name and its values cannot differ between a file and the
// numpy array that stands for it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dyadsim::scenarios {

// The one missing-value token of every file dyadsim writes (docs/data.md).
inline constexpr std::string_view kMissing = "NA";

// Row `tick`'s time in s at period dt, rounded as the tick is: tick / rows-per-second when
// dt divides a second (2725 ticks of 1 ms are 2.725 s, not 2.7249999999999996), else tick * dt.
double tick_time(std::int64_t tick, double dt);

// A column name made of a figure's, a finding's or a key's id: every run of characters
// other than [A-Za-z0-9_] becomes one `_`, none leads or trails
// ("sim:/predictors/1C/accuracy" -> "sim_predictors_1C_accuracy").
std::string column_id(std::string_view id);

struct Column {
  enum class Type { kReal, kInteger, kText };
  std::string name;
  Type type = Type::kReal;
  // An integer column's value that means "none" (a choice index of -1 outside a choice),
  // written as kMissing. Reals write NaN, texts the empty string, as kMissing.
  std::optional<std::int64_t> missing{};
  // A text column's longest text when its texts come from a fixed set (the names of an
  // enum's values), so a file of fixed-width texts can be laid out before its rows come
  // (samples.h5 streamed); 0: any.
  std::size_t width = 0;
  // The cell of a row; only the one of `type` is set.
  std::function<double(std::size_t)> real{};
  std::function<std::int64_t(std::size_t)> integer{};
  std::function<std::string_view(std::size_t)> text{};
};

struct Table {
  std::size_t rows = 0;
  std::vector<Column> columns;

  void add_real(std::string name, std::function<double(std::size_t)> f);
  void add_integer(std::string name, std::function<std::int64_t(std::size_t)> f,
                   std::optional<std::int64_t> missing = std::nullopt);
  void add_text(std::string name, std::function<std::string_view(std::size_t)> f, std::size_t width = 0);
};

// The header, then one line per row. Reals in the shortest form that reads back to the
// same double; a missing value (above) as `nan_text`. Text quoted as RFC 4180 has it when
// it holds a comma, a quote or a line break, so any CSV reader (Python's csv, pandas, R)
// reads the file as it is. Written through a buffer: one stream write per 64 KiB.
void write_csv(const Table& table, std::ostream& os, std::string_view nan_text = kMissing);
// The same in parts, for a file written a chunk of rows at a time.
void write_csv_header(const Table& table, std::ostream& os);
void write_csv_rows(const Table& table, std::ostream& os, std::string_view nan_text = kMissing);

}  // namespace dyadsim::scenarios
