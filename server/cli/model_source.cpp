#include "server/cli/model_source.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "model/model_json.hpp"
#include "model/reference_models.hpp"
#include "server/cli/model_fetch.hpp"

namespace repose::cli {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

model::Model load_model(const std::string& name_or_file) {
  if (auto m = model::reference_model(name_or_file)) return *m;
  if (is_http_url(name_or_file)) {
    try {
      return model::model_from_json(nlohmann::json::parse(http_get(name_or_file)));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error("--model " + name_or_file + ": not a model: " + e.what());
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("--model " + name_or_file + ": " + e.what());
    }
  }
  std::ifstream probe(name_or_file);
  if (!probe) {
    std::string names;
    for (const auto& n : model::reference_model_names()) names += (names.empty() ? "" : ", ") + n;
    throw std::runtime_error("--model: '" + name_or_file + "' is neither a model name (" + names +
                             ") nor a readable model file");
  }
  try {
    model::Model m = model::model_from_json(nlohmann::json::parse(read_text_file(name_or_file)));
    if (m.name.empty() || m.name == "fit") m.name = name_or_file;
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("--model " + name_or_file + ": not a model JSON file: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("--model " + name_or_file + ": " + e.what());
  }
}

}  // namespace repose::cli
