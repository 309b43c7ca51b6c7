# The `repose` executable: main plus one file per subcommand in cli/.
add_executable(repose
  main.cpp
)
target_include_directories(repose PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(repose PRIVATE repose_api repose_engine repose_version CLI11::CLI11)
