#include "energy/AnimalDeformerBinding.h"

#include "core/Error.h"
#include "core/Quoted.h"

#include <algorithm>

namespace zm {

void requireDeformer(const PluginHost& host, const ShapeAnnotations& annotations, const std::string& where) {
    const std::vector<std::string> loaded = host.deformerIds();
    std::string list;
    for (const std::string& id : loaded) list += (list.empty() ? "" : ", ") + id;
    if (list.empty()) list = "none";
    const std::string id = annotations.deformerId();
    if (id.empty())
        throw InputError(where, "the animal has no deformer (add a \"deformer\" block; loaded deformers: " + list + ")");
    if (std::find(loaded.begin(), loaded.end(), id) == loaded.end())
        throw InputError(where, "the deformer type " + quote(id) + " is not provided by any loaded plugin (loaded deformers: " +
                                    list + "; add the plugin's folder with --plugin-path or $ZOOMORPH_PLUGIN_PATH)");
}

std::unique_ptr<GuardedDeformer> bindAnimalDeformer(const DesignProblem& problem, PluginHost& host, bool fullResolution) {
    requireDeformer(host, problem.animal().annotations, problem.animal().name);
    auto deformer = host.createDeformer(problem.deformerId());
    sdk::ParameterValues params = sdk::defaultsOf(deformer->parameters());
    for (const auto& [name, value] : problem.options().deformerParameters) params.set(name, value);
    deformer->bind(fullResolution ? problem.fullRig() : problem.proxyRig(), params);
    return deformer;
}

HandleDisplay handleDisplay(const DesignProblem& problem, PluginHost& host) {
    const auto deformer = bindAnimalDeformer(problem, host);
    return {deformer->restHandles(), deformer->handleEdges()};
}

}  // namespace zm
