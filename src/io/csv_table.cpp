#include "agri_machine_stack/io/csv_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace agri_machine_stack {
namespace io {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitLine(const std::string& line, const std::string& where) {
  std::vector<std::string> cells;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (quoted) throw CsvError(where + ": unterminated quote");
  cells.push_back(trim(cur));
  return cells;
}

}  // namespace

bool parseNumber(const std::string& cell, double& out) {
  const std::string s = trim(cell);
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

bool CsvTable::hasColumn(const std::string& name) const {
  for (const auto& h : header) {
    if (h == name) return true;
  }
  return false;
}

size_t CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  std::string all;
  for (const auto& h : header) all += (all.empty() ? "" : ", ") + h;
  throw CsvError(source + ": no column \"" + name + "\" (columns: " + all + ")");
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const size_t c = column(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    double v = 0.0;
    const std::string& cell = rows[r][c];
    if (cell.empty()) {
      throw CsvError(source + ":" + std::to_string(lines[r]) + ": column \"" + name +
                     "\" is empty");
    }
    if (!parseNumber(cell, v)) {
      throw CsvError(source + ":" + std::to_string(lines[r]) + ": column \"" + name +
                     "\" holds \"" + cell + "\", not a finite number");
    }
    out.push_back(v);
  }
  return out;
}

CsvTable parseCsv(const std::string& text, const std::string& source) {
  CsvTable t;
  t.source = source;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const std::string where = source + ":" + std::to_string(n);
    auto cells = splitLine(line, where);
    if (t.header.empty()) {
      for (const auto& c : cells) {
        if (c.empty()) throw CsvError(where + ": empty column name in the header");
      }
      t.header = cells;
      continue;
    }
    if (cells.size() != t.header.size()) {
      throw CsvError(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                     std::to_string(t.header.size()));
    }
    t.rows.push_back(cells);
    t.lines.push_back(n);
  }
  if (t.header.empty()) throw CsvError(source + ": no header line");
  return t;
}

CsvTable readCsv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw CsvError(path + ": cannot open file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parseCsv(ss.str(), path);
}

}  // namespace io
}  // namespace agri_machine_stack
