// Flowing drum states (engine::FlowState) as binary files, for warm starts: `repose run
// --flow-out FILE` writes the state a run ended in, `--warm-start FILE` rotates on from it.
// The format is this machine's byte order with a magic and version; writes are atomic
// (binary_file.hpp). Stateless; thread-safe.
#pragma once

#include <optional>
#include <string>

#include "engine/drum/flow_state.hpp"

namespace repose::storage {

// False (and no partial file) on I/O errors.
bool write_flow_state(const std::string& path, const engine::FlowState& flow);

// A flow file's header: the FlowState without its DemState (dem left empty), read without the
// particle arrays; nullopt with *error set when path cannot be read or is not a flow file.
std::optional<engine::FlowState> read_flow_header(const std::string& path, std::string* error);

// The state in path; nullopt with *error set when it cannot be read, is not a flow file or is
// inconsistent (engine::state_error).
std::optional<engine::FlowState> read_flow_state(const std::string& path, std::string* error);

}  // namespace repose::storage
