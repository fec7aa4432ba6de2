// A CSV file's columns, defined once. The CSV writers and the Python module (python/) both
// read a Table, so a column's name and its values cannot differ between a file and the
// numpy array that stands for it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace dyadsim::scenarios {

struct Column {
  enum class Type { kReal, kInteger, kText };
  std::string name;
  Type type = Type::kReal;
  // The cell of a row; only the one of `type` is set.
  std::function<double(std::size_t)> real;
  std::function<std::int64_t(std::size_t)> integer;
  std::function<std::string_view(std::size_t)> text;
};

struct Table {
  std::size_t rows = 0;
  std::vector<Column> columns;

  void add_real(std::string name, std::function<double(std::size_t)> f);
  void add_integer(std::string name, std::function<std::int64_t(std::size_t)> f);
  void add_text(std::string name, std::function<std::string_view(std::size_t)> f);
};

// The header, then one line per row. Reals in the shortest form that reads back to the
// same double; a NaN as `nan_text` when given, else as that form writes it ("nan"). Text
// quoted as RFC 4180 has it when it holds a comma, a quote or a line break, so any CSV
// reader (Python's csv, pandas, R) reads the file as it is.
void write_csv(const Table& table, std::ostream& os, std::string_view nan_text = {});

}  // namespace dyadsim::scenarios
