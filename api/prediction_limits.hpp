// The ranges a prediction query may ask for, shared by the HTTP routes (api/model_routes.cpp)
// and `repose predict`, so both accept exactly the same queries. Frictions are dimensionless,
// speeds in rpm, diameters in m, angles in degrees (the API edge's units).
#pragma once

namespace repose::api {

inline constexpr double kPredictMuMax = 2.0;  // mu_s and mu_r in [0, 2]
inline constexpr double kPredictRpmMin = 0.1, kPredictRpmMax = 200.0;
inline constexpr double kPredictDiameterMinM = 0.01, kPredictDiameterMaxM = 10.0;
inline constexpr double kPredictAorMaxDeg = 90.0;

}  // namespace repose::api
