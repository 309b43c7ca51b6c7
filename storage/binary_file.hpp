// Little helpers for the storage layer's binary files (settled beds, flowing states): plain
// values and arrays of trivially copyable values in this machine's byte order, and writes that
// go to a temporary file renamed into place, so that a reader never sees half a file. Stateless;
// thread-safe (concurrent writers of one path: the last rename wins).
#pragma once

#include <cstdint>
#include <fstream>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace repose::storage::binary {

template <typename T>
void put(std::ostream& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}

template <typename T>
bool get(std::istream& in, T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&v), sizeof v));
}

// A count, then the elements.
template <typename T>
void put_array(std::ostream& out, const std::vector<T>& a) {
  static_assert(std::is_trivially_copyable_v<T>);
  put(out, static_cast<std::uint64_t>(a.size()));
  out.write(reinterpret_cast<const char*>(a.data()),
            static_cast<std::streamsize>(a.size() * sizeof(T)));
}

// Reads what put_array wrote; false on a short read or more than max_count elements.
template <typename T>
bool get_array(std::istream& in, std::vector<T>& a, std::uint64_t max_count) {
  static_assert(std::is_trivially_copyable_v<T>);
  std::uint64_t n = 0;
  if (!get(in, n) || n > max_count) return false;
  a.resize(n);
  return static_cast<bool>(
      in.read(reinterpret_cast<char*>(a.data()), static_cast<std::streamsize>(n * sizeof(T))));
}

void put_string(std::ostream& out, const std::string& s);
bool get_string(std::istream& in, std::string& s, std::uint32_t max_length);

// Creates path's directory, writes the file through `body` to a temporary file beside it and
// renames it into place; false (and no file left behind) when any step fails.
bool write_atomically(const std::string& path, const std::function<void(std::ostream&)>& body);

}  // namespace repose::storage::binary
