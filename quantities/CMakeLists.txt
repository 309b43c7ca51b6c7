# repose_quantities: the one table of the allowed range of every quantity a caller gives
# (input_ranges.hpp), read by the engine's spec table, the model's dataset parser, the API and
# the CLI.
add_library(repose_quantities STATIC input_ranges.cpp)
target_include_directories(repose_quantities PUBLIC ${PROJECT_SOURCE_DIR})
