// node_extras: Node::extras text → nlohmann::json.
#include "penumbra/assets/extras.hpp"

#include "penumbra/core/check.hpp"

namespace penumbra::assets {

Result<nlohmann::json> node_extras(const Model& model, int node) {
    PENUMBRA_CHECK(node >= 0 && size_t(node) < model.nodes.size(),
                   "node_extras: node index out of range");
    const Node& n = model.nodes[size_t(node)];
    if (n.extras.empty()) return nlohmann::json();
    nlohmann::json value = nlohmann::json::parse(n.extras, nullptr, /*allow_exceptions=*/false);
    if (value.is_discarded())
        return Error::make(Errc::ParseError, "{}: node {}{} has extras that are not JSON",
                           model.source.string(), node, n.name.empty() ? "" : " '" + n.name + "'");
    return value;
}

} // namespace penumbra::assets
