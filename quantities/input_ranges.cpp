#include "quantities/input_ranges.hpp"

#include <sstream>

namespace repose::quantities {

std::string number_text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string range_text(double lo, double hi, bool lo_open, bool hi_open) {
  std::ostringstream o;
  o << (lo_open ? '(' : '[') << lo << ", " << hi << (hi_open ? ')' : ']');
  return o.str();
}

std::string range_text(std::int64_t lo, std::int64_t hi) {
  std::ostringstream o;
  o << '[' << lo << ", " << hi << ']';
  return o.str();
}

std::string InputRange::text() const {
  return range_text(lo, hi, lo_open, hi_open);
}

std::string out_of_range_message(std::string_view field, std::string_view value,
                                 std::string_view range) {
  std::ostringstream o;
  o << field << " = " << value << " is outside the allowed range " << range;
  return o.str();
}

std::string out_of_range_message(std::string_view field, double value, const InputRange& r) {
  return out_of_range_message(field, number_text(value), r.text());
}

}  // namespace repose::quantities
