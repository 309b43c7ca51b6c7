#include "text/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "text/blank_trim.hpp"
#include "text/utf8.hpp"

namespace repose::text {
namespace {

std::string where(std::size_t line, std::size_t column, const std::string& name) {
  std::string s;
  if (line > 0) s += "line " + std::to_string(line);
  if (column > 0) {
    if (!s.empty()) s += ", ";
    s += "column " + std::to_string(column);
    if (!name.empty()) s += " (" + name + ")";
  }
  return s.empty() ? std::string("csv") : s;
}

// Splits one line into cells; throws on an unterminated quote.
std::vector<std::string> split(std::string_view line, std::size_t line_no) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false, was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        cell += ch;
      }
    } else if (ch == '"' && trim_blanks(cell).empty()) {
      quoted = was_quoted = true;
      cell.clear();
    } else if (ch == ',') {
      cells.push_back(was_quoted ? cell : std::string(trim_blanks(cell)));
      cell.clear();
      was_quoted = false;
    } else {
      cell += ch;
    }
  }
  if (quoted) throw CsvError(line_no, cells.size() + 1, "", "unterminated quote");
  cells.push_back(was_quoted ? cell : std::string(trim_blanks(cell)));
  return cells;
}

enum class Cell { kNumber, kNonFinite, kText, kEmpty };

Cell classify(std::string_view s, double* value) {
  if (s.empty()) return Cell::kEmpty;
  if (s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ptr != s.data() + s.size() || s.empty()) return Cell::kText;
  if (ec == std::errc::result_out_of_range) return Cell::kNonFinite;
  if (ec != std::errc()) return Cell::kText;
  if (!std::isfinite(v)) return Cell::kNonFinite;
  *value = v;
  return Cell::kNumber;
}

}  // namespace

CsvError::CsvError(std::size_t line, std::size_t column, std::string column_name,
                   const std::string& why)
    : std::runtime_error(where(line, column, column_name) + ": " + why),
      line_(line),
      column_(column),
      column_name_(std::move(column_name)) {}

CsvTable CsvTable::parse(std::string_view text,
                         const std::map<std::string, ColumnType, std::less<>>& declared) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  if (const std::size_t bad = invalid_utf8_offset(text); bad != std::string_view::npos) {
    const std::size_t line =
        1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + bad, '\n'));
    throw CsvError(line, 0, "", "the text is not valid UTF-8 (byte " + std::to_string(bad) + ")");
  }
  std::vector<std::pair<std::size_t, std::vector<std::string>>> raw;
  std::size_t line_no = 0;
  bool have_header = false;
  CsvTable t;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim_blanks(line).empty()) continue;
    std::vector<std::string> cells = split(line, line_no);
    if (!have_header) {
      have_header = true;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c].empty()) throw CsvError(line_no, c + 1, "", "empty column name in header");
        for (std::size_t k = 0; k < c; ++k)
          if (cells[k] == cells[c])
            throw CsvError(line_no, c + 1, cells[c], "duplicate column name");
      }
      t.names_ = std::move(cells);
      continue;
    }
    if (cells.size() != t.names_.size())
      throw CsvError(line_no, 0, "",
                     "row has " + std::to_string(cells.size()) + " cells, the header has " +
                         std::to_string(t.names_.size()));
    raw.emplace_back(line_no, std::move(cells));
  }
  if (!have_header) throw CsvError(0, 0, "", "empty input: no header row");

  const std::size_t nc = t.names_.size();
  t.types_.resize(nc);
  t.numbers_.resize(nc);
  t.labels_.resize(nc);
  for (const auto& r : raw) t.lines_.push_back(r.first);
  for (std::size_t c = 0; c < nc; ++c) {
    const std::string& name = t.names_[c];
    const auto decl = declared.find(name);
    ColumnType type = ColumnType::kLabel;
    if (decl != declared.end()) {
      type = decl->second;
    } else {
      // Undeclared: numeric when every non-empty cell looks numeric, label when none does.
      std::size_t first_num = 0, first_text = 0;
      for (const auto& [ln, cells] : raw) {
        double v;
        const Cell k = classify(cells[c], &v);
        if ((k == Cell::kNumber || k == Cell::kNonFinite) && first_num == 0) first_num = ln;
        if (k == Cell::kText && first_text == 0) first_text = ln;
      }
      if (first_num != 0 && first_text != 0)
        throw CsvError(first_text, c + 1, name,
                       "unknown column type: the column holds numbers (line " +
                           std::to_string(first_num) + ") and text (this line)");
      type = first_num != 0 ? ColumnType::kNumber : ColumnType::kLabel;
    }
    t.types_[c] = type;
    for (const auto& [ln, cells] : raw) {
      if (type == ColumnType::kLabel) {
        t.labels_[c].push_back(cells[c]);
        continue;
      }
      double v = 0.0;
      switch (classify(cells[c], &v)) {
        case Cell::kNumber:
          t.numbers_[c].push_back(v);
          break;
        case Cell::kEmpty:
          throw CsvError(ln, c + 1, name, "empty cell; a number is required");
        case Cell::kNonFinite:
          throw CsvError(ln, c + 1, name, "'" + cells[c] + "' is not a finite number");
        case Cell::kText:
          throw CsvError(ln, c + 1, name, "'" + cells[c] + "' is not a number");
      }
    }
  }
  return t;
}

int CsvTable::index(std::string_view name) const {
  for (std::size_t c = 0; c < names_.size(); ++c)
    if (names_[c] == name) return static_cast<int>(c);
  return -1;
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  if (types_.at(column) != ColumnType::kNumber)
    throw CsvError(lines_.at(row), column + 1, names_[column], "column holds labels, not numbers");
  return numbers_[column].at(row);
}

const std::string& CsvTable::label(std::size_t row, std::size_t column) const {
  if (types_.at(column) != ColumnType::kLabel)
    throw CsvError(lines_.at(row), column + 1, names_[column], "column holds numbers, not labels");
  return labels_[column].at(row);
}

}  // namespace repose::text
