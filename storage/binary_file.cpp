#include "storage/binary_file.hpp"

#include <filesystem>
#include <random>
#include <thread>

namespace repose::storage::binary {

void put_string(std::ostream& out, const std::string& s) {
  put(out, static_cast<std::uint32_t>(s.size()));
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

bool get_string(std::istream& in, std::string& s, std::uint32_t max_length) {
  std::uint32_t n = 0;
  if (!get(in, n) || n > max_length) return false;
  s.resize(n);
  return static_cast<bool>(in.read(s.data(), n));
}

bool write_atomically(const std::string& path, const std::function<void(std::ostream&)>& body) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) return false;
  std::random_device entropy;
  const std::string tmp = path + ".tmp" + std::to_string(entropy()) +
                          std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    body(out);
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace repose::storage::binary
