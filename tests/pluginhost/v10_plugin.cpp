// A plugin as SDK 1.0 built it: the two 1.0 entry points only, no zoomorph_plugin_sdk_minor().
// Its term overrides the 1.1 functions (this file is compiled against the 1.1 header), but
// the host must take it for a 1.0 plugin — whose real vtable ends at evaluate() — and never
// call them: the traits stay false and prepare() (which throws here) is not called.
#include <zoomorph/sdk/Plugin.h>

#include <stdexcept>

namespace {
class OldTerm final : public zm::sdk::EnergyTerm {
public:
    std::string id() const override { return "old-style"; }
    std::string label() const override { return "Old-style term"; }
    double evaluate(zm::sdk::EvaluationContext&, const zm::sdk::ParameterValues&) override { return 1.0; }
    bool normalisedBySearchDm() const override { return true; }
    bool isBaseRegulariser() const override { return true; }
    void prepare(zm::sdk::EvaluationContext&, const zm::sdk::ParameterValues&) override {
        throw std::logic_error("a 1.0 plugin's prepare() was called");
    }
};
}  // namespace

ZOOMORPH_PLUGIN_EXPORT const char* zoomorph_plugin_interface() { return ZOOMORPH_PLUGIN_INTERFACE_ID; }
ZOOMORPH_PLUGIN_EXPORT int zoomorph_plugin_register(zm::sdk::PluginRegistrar* registrar, int sdkMajor, int) {
    if (sdkMajor != 1) return 1;
    registrar->addEnergyTerm([] { return std::make_unique<OldTerm>(); });
    return 0;
}
