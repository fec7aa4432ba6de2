#include "scenarios/table.h"

#include <charconv>
#include <cmath>
#include <ostream>

namespace dyadsim::scenarios {

void Table::add_real(std::string name, std::function<double(std::size_t)> f) {
  columns.push_back({.name = std::move(name), .type = Column::Type::kReal, .real = std::move(f)});
}

void Table::add_integer(std::string name, std::function<std::int64_t(std::size_t)> f) {
  columns.push_back({.name = std::move(name), .type = Column::Type::kInteger, .integer = std::move(f)});
}

void Table::add_text(std::string name, std::function<std::string_view(std::size_t)> f) {
  columns.push_back({.name = std::move(name), .type = Column::Type::kText, .text = std::move(f)});
}

namespace {

// RFC 4180: a cell holding a comma, a quote or a line break is quoted, its quotes doubled
// (events.csv's detail reads "track->waiting (choice ahead, informed)").
void write_text(std::ostream& os, std::string_view v) {
  if (v.find_first_of(",\"\r\n") == std::string_view::npos) {
    os << v;
    return;
  }
  os << '"';
  for (char ch : v) {
    if (ch == '"') os << '"';
    os << ch;
  }
  os << '"';
}

}  // namespace

void write_csv(const Table& table, std::ostream& os, std::string_view nan_text) {
  for (std::size_t c = 0; c < table.columns.size(); ++c) os << (c ? "," : "") << table.columns[c].name;
  os << '\n';
  char buf[32];
  for (std::size_t r = 0; r < table.rows; ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      if (c) os << ',';
      const Column& col = table.columns[c];
      switch (col.type) {
        case Column::Type::kReal: {
          const double v = col.real(r);
          if (std::isnan(v) && !nan_text.empty()) {
            os << nan_text;
          } else {
            const auto res = std::to_chars(buf, buf + sizeof buf, v);
            os.write(buf, res.ptr - buf);
          }
          break;
        }
        case Column::Type::kInteger: os << col.integer(r); break;
        case Column::Type::kText: write_text(os, col.text(r)); break;
      }
    }
    os << '\n';
  }
}

}  // namespace dyadsim::scenarios
