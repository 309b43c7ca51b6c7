// What a prediction at a drum other than the model's rests on (issue 34 item 7). Eq. 3 reads the
// drum only through the Froude number Fr = sqrt(w^2 D / 2 g), so a prediction at a plant's
// diameter D assumes Froude similarity: the same AoR at the same Fr and frictions in any drum.
// The model's runs test that only inside their own drums (model::Domain::drum_diameter_m) and at
// their own drum-to-particle ratio D/d50 (the preset's particles, e.g. paper: 0.14 m / 4.52 mm =
// 31). ScaleUp says how far a query lies from both. Diameters in m. Pure functions on plain
// values; thread-safe.
#pragma once

#include <optional>
#include <string>

#include "model/fitted_model.hpp"
#include "model/observation.hpp"

namespace repose::service {

// The drums and particles the model's runs had.
struct ScaleUpBasis {
  model::Range drum_diameter_m;    // the fitted domain's drums; hi 0 when the model recorded none
  double particle_d50_m = 0.0;     // the volume median diameter of the runs' particles
};

// The basis of a model fitted to runs of `preset` (a preset name of engine::preset_names(); the
// paper's particles for any other name). No allocation after the first call per preset.
ScaleUpBasis scale_up_basis(const model::Model& m, const std::string& preset);

// How a query departs from the model's drums and particles.
struct ScaleUp {
  bool drum_outside = false;       // drum_diameter_m outside the model's drums
  double model_drum_diameter_m = 0.0;  // the model's drum nearest the query's
  double diameter_ratio = 1.0;     // query D / model_drum_diameter_m
  double model_drum_rpm = 0.0;     // the speed at the query's Fr in model_drum_diameter_m
  double model_d_over_d50 = 0.0;   // model_drum_diameter_m / the runs' d50
  std::optional<double> d_over_d50;  // the query's D / particle_d50_m, when that is known
  bool d_over_d50_outside = false;   // d_over_d50 more than 2 % outside the model's runs' D/d50
};

// Empty when the query's drum is the model's (or the model recorded none) and no particle size
// is given: nothing is scaled. Otherwise what the prediction scales and by how much.
std::optional<ScaleUp> scale_up(const ScaleUpBasis& basis, const model::Observation& q,
                                std::optional<double> particle_d50_m);

// The one sentence an answer gives as the warning of a scale-up: which quantities are
// extrapolated and what the prediction assumes for them.
const char* scale_up_warning(const ScaleUp& s);

}  // namespace repose::service
