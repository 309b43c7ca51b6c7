# repose_api: request->response handlers, spec and CSV parsing (no sockets).
add_library(repose_api INTERFACE)
target_link_libraries(repose_api INTERFACE repose_engine nlohmann_json::nlohmann_json)
