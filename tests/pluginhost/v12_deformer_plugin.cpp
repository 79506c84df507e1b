// A deformer plugin as SDK 1.2 built it: zoomorph_plugin_sdk_minor() says 2. Its deformer
// overrides the 1.3 handleEdges() (this file is compiled against the 1.3 header), but the
// host must take it for a 1.2 plugin — whose real vtable ends at fitHandles() — and never
// call it (it throws here, which would disable the plugin). It reads only the 1.0 members
// of AnimalRig, as a 1.2 plugin does, and must bind, deform and draw its handles as points.
#include <zoomorph/sdk/Plugin.h>

#include <stdexcept>

namespace {
class OldSpine final : public zm::sdk::AnimalDeformer {
public:
    std::string id() const override { return "old-spine"; }
    void bind(const zm::sdk::AnimalRig& rig, const zm::sdk::ParameterValues&) override {
        if (rig.restMesh.vertices.empty()) throw std::runtime_error("old-spine: no vertices");
        rest_.assign(rig.restMesh.vertices.begin(), rig.restMesh.vertices.end());
    }
    std::vector<Eigen::Vector3d> restHandles() const override { return {rest_.front(), rest_.back()}; }
    void deform(zm::sdk::ArrayView<Eigen::Vector3d> handles, std::vector<Eigen::Vector3d>& vertices) override {
        // Translates the mesh with the first handle.
        vertices = rest_;
        for (auto& v : vertices) v += handles[0] - rest_.front();
    }
    std::vector<std::array<int, 2>> handleEdges() const override {
        throw std::logic_error("a 1.2 plugin's handleEdges() was called");
    }

private:
    std::vector<Eigen::Vector3d> rest_;
};
}  // namespace

ZOOMORPH_PLUGIN_EXPORT const char* zoomorph_plugin_interface() { return ZOOMORPH_PLUGIN_INTERFACE_ID; }
ZOOMORPH_PLUGIN_EXPORT int zoomorph_plugin_sdk_minor() { return 2; }
ZOOMORPH_PLUGIN_EXPORT int zoomorph_plugin_register(zm::sdk::PluginRegistrar* registrar, int sdkMajor, int sdkMinor) {
    if (sdkMajor != 1 || sdkMinor < 2) return 1;
    registrar->addAnimalDeformer([] { return std::make_unique<OldSpine>(); });
    return 0;
}
