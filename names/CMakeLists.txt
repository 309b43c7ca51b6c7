# repose_names: the one enum <-> name mechanism (enum_names.hpp): header only, standard library
# only, read by the engine, the model, the store and the API.
add_library(repose_names INTERFACE)
target_include_directories(repose_names INTERFACE ${PROJECT_SOURCE_DIR})
