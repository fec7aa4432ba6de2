#include "scenarios/table.h"

#include <charconv>
#include <cmath>
#include <ostream>

namespace dyadsim::scenarios {

double tick_time(std::int64_t tick, double dt) {
  const double per_second = std::round(1.0 / dt);
  if (per_second >= 1.0 && std::abs(per_second * dt - 1.0) < 1e-12) return static_cast<double>(tick) / per_second;
  return static_cast<double>(tick) * dt;
}

std::string column_id(std::string_view id) {
  std::string out;
  bool gap = false;
  for (char ch : id) {
    const bool word = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_';
    if (!word) {
      gap = true;
      continue;
    }
    if (gap && !out.empty() && out.back() != '_') out += '_';
    gap = false;
    out += ch;
  }
  return out;
}

void Table::add_real(std::string name, std::function<double(std::size_t)> f) {
  columns.push_back({.name = std::move(name), .type = Column::Type::kReal, .real = std::move(f)});
}

void Table::add_integer(std::string name, std::function<std::int64_t(std::size_t)> f,
                        std::optional<std::int64_t> missing) {
  columns.push_back(
      {.name = std::move(name), .type = Column::Type::kInteger, .missing = missing, .integer = std::move(f)});
}

void Table::add_text(std::string name, std::function<std::string_view(std::size_t)> f, std::size_t width) {
  columns.push_back({.name = std::move(name), .type = Column::Type::kText, .width = width, .text = std::move(f)});
}

namespace {

// RFC 4180: a cell holding a comma, a quote or a line break is quoted, its quotes doubled
// (events.csv's cause reads "choice ahead, informed").
void put_text(std::string& out, std::string_view v) {
  if (v.find_first_of(",\"\r\n") == std::string_view::npos) {
    out += v;
    return;
  }
  out += '"';
  for (char ch : v) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
}

template <class T>
void put_number(std::string& out, T v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form for doubles
  out.append(buf, res.ptr);
}

}  // namespace

void write_csv(const Table& table, std::ostream& os, std::string_view nan_text) {
  write_csv_header(table, os);
  write_csv_rows(table, os, nan_text);
}

void write_csv_header(const Table& table, std::ostream& os) {
  for (std::size_t c = 0; c < table.columns.size(); ++c) os << (c ? "," : "") << table.columns[c].name;
  os << '\n';
}

void write_csv_rows(const Table& table, std::ostream& os, std::string_view nan_text) {
  constexpr std::size_t kFlush = 64 * 1024;
  std::string out;
  out.reserve(kFlush + 4096);
  for (std::size_t r = 0; r < table.rows; ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      if (c) out += ',';
      const Column& col = table.columns[c];
      switch (col.type) {
        case Column::Type::kReal: {
          const double v = col.real(r);
          if (std::isnan(v)) out += nan_text;
          else put_number(out, v);
          break;
        }
        case Column::Type::kInteger: {
          const std::int64_t v = col.integer(r);
          if (col.missing == v) out += nan_text;
          else put_number(out, v);
          break;
        }
        case Column::Type::kText: {
          const std::string_view v = col.text(r);
          if (v.empty()) out += nan_text;
          else put_text(out, v);
          break;
        }
      }
    }
    out += '\n';
    if (out.size() >= kFlush) {
      os.write(out.data(), static_cast<std::streamsize>(out.size()));
      out.clear();
    }
  }
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

}  // namespace dyadsim::scenarios
