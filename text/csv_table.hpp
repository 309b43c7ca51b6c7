// A small CSV table parsed from a string: one header row, then data rows; each column holds
// either numbers or labels. Columns may be declared with a type; undeclared ones are typed from
// their cells (all numeric -> number, none numeric -> label, a mix is an error). Numeric cells
// must be finite (NaN and inf are rejected) and non-empty. Every error names the 1-based source
// line and column. Supports "quoted" cells with "" escapes (no line breaks inside quotes), CRLF,
// a UTF-8 BOM and blank lines. Immutable after parse; safe to read from several threads.
#pragma once

#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace repose::text {

enum class ColumnType { kNumber, kLabel };

// A parse or access error: where (line and column are 1-based; 0 when not applicable) and why.
class CsvError : public std::runtime_error {
 public:
  CsvError(std::size_t line, std::size_t column, std::string column_name, const std::string& why);
  std::size_t line() const { return line_; }
  std::size_t column() const { return column_; }
  const std::string& column_name() const { return column_name_; }

 private:
  std::size_t line_, column_;
  std::string column_name_;
};

class CsvTable {
 public:
  // Throws CsvError for: text that is not UTF-8, no header, empty or duplicate column names, a row
  // with the wrong number of cells, a bad cell in a numeric column (text, empty, NaN, inf), an
  // undeclared column mixing numbers and text, an unterminated quote.
  static CsvTable parse(std::string_view text,
                        const std::map<std::string, ColumnType, std::less<>>& declared = {});

  std::size_t rows() const { return lines_.size(); }
  std::size_t columns() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  // Column index by name, or -1.
  int index(std::string_view name) const;
  ColumnType type(std::size_t column) const { return types_[column]; }
  // The source line of a data row (for error messages).
  std::size_t line(std::size_t row) const { return lines_[row]; }
  // Cell access; the column must have the matching type (else CsvError).
  double number(std::size_t row, std::size_t column) const;
  const std::string& label(std::size_t row, std::size_t column) const;

 private:
  std::vector<std::string> names_;
  std::vector<ColumnType> types_;
  std::vector<std::size_t> lines_;
  std::vector<std::vector<double>> numbers_;      // per column (empty for label columns)
  std::vector<std::vector<std::string>> labels_;  // per column (empty for number columns)
};

}  // namespace repose::text
