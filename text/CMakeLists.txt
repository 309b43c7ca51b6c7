# repose_text: text as callers send it, below every reader of it: UTF-8 well-formedness
# (utf8.hpp), blank trimming (blank_trim.hpp) and the CSV table (csv_table.hpp) that the one
# reader of AoR tables (model/measurements_csv.hpp) and the CLI parse. Standard library only.
add_library(repose_text STATIC csv_table.cpp utf8.cpp)
target_include_directories(repose_text PUBLIC ${PROJECT_SOURCE_DIR})
