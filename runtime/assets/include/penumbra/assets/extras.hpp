// Parsed access to the glTF "extras" the importer keeps on nodes. Node::extras holds JSON text so
// that model.hpp needs no JSON library; this header brings in nlohmann::json (a Debian package
// the engine already uses) for the code that reads game data from extras.
#pragma once

#include "penumbra/assets/model.hpp"
#include "penumbra/core/error.hpp"

#include <nlohmann/json.hpp>

namespace penumbra::assets {

// The extras of model.nodes[node], parsed: null when the node has none. An imported node always
// parses; text that is not JSON (only a Node written in code can hold it) is a ParseError naming
// the model's file and the node. `node` must index model.nodes (contract).
Result<nlohmann::json> node_extras(const Model& model, int node);

} // namespace penumbra::assets
