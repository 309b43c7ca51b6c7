// The closed loop's adoption use case (POST /v1/model/extend): from a diagnosis, what becomes the
// preset's new model version: the effects the diagnosis accepted, else (when allowed) a refit of
// the serving model's free parameters that predicts better by cross-validation; neither is
// ErrorKind::kNoEffect with the reason in words. The adopted model is published with its
// extension record (a stored dataset's) in one transaction. Thread-safe as the App's store and
// registry are.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "model/fitted_model.hpp"
#include "service/app.hpp"
#include "service/diagnose.hpp"
#include "service/refit/publish.hpp"

namespace repose::service {

enum class Adopted { kEffects, kRefit };

struct Adoption {
  Adopted adopted = Adopted::kEffects;
  model::Model model;     // the model now serving the preset
  nlohmann::json before;  // the error figures of what served before, on the data
  nlohmann::json after;   // and of the adopted model
  Published published;    // its model version (and the extension record of a stored dataset)
};

// Adopts what diagnosis `d` (of `preset`) supports. `record` is the diagnosis answer
// (diagnosis_to_json and what the adapter adds): stored with a dataset's extension, and the
// effects' before and after figures are read from it. kNoEffect (field dataset) when there is
// nothing to adopt.
Adoption adopt(App& app, const Diagnosis& d, const std::string& preset, bool allow_refit,
               const nlohmann::json& record);

}  // namespace repose::service
