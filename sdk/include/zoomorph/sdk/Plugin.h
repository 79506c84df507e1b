#pragma once
// How a plugin library presents itself.
//
// Each plugin is a shared library plus a manifest `NAME.zmplugin.json` beside it, which
// the host reads *before* loading the library:
//   { "id": "org.zoomorph.energy.gash", "name": "Gash term", "version": "1.0.0",
//     "library": "libzm_energy_gash.so", "sdk": { "min": "1.0", "max": "1.99" },
//     "provides": [ { "kind": "energy-term", "id": "gash", "label": "Gash",
//                     "equation": "E_g, Eq. 7", "description": "...", "default-on": true,
//                     "order": 50 } ] }
// SDK 1.1: an energy-term entry may describe the term for the studio, --terms and the default
// term list (label, equation, description, default-on, order; docs/sdk.md). A term without
// "default-on": true is used only when asked for (--terms +id, the studio's term list).
// The library exports C functions (use ZOOMORPH_PLUGIN below):
//   const char* zoomorph_plugin_interface();   -> ZOOMORPH_PLUGIN_INTERFACE_ID
//   int zoomorph_plugin_register(zm::sdk::PluginRegistrar*, int sdkMajor, int sdkMinor);
//   int zoomorph_plugin_sdk_minor();           -> the SDK minor version it was built with
//                                                 (SDK 1.1; absent in 1.0 plugins)
// C++ objects cross the boundary, so plugins must be built with the same C++ ABI as the
// host (GCC/libstdc++ on Linux; the same MSVC toolset on Windows).
#include "zoomorph/sdk/AnimalDeformer.h"
#include "zoomorph/sdk/EnergyTerm.h"
#include "zoomorph/sdk/Version.h"

#include <functional>
#include <memory>

namespace zm::sdk {

class PluginRegistrar {
public:
    virtual ~PluginRegistrar() = default;
    virtual void addEnergyTerm(std::function<std::unique_ptr<EnergyTerm>()> factory) = 0;
    virtual void addAnimalDeformer(std::function<std::unique_ptr<AnimalDeformer>()> factory) = 0;
};

}  // namespace zm::sdk

#if defined(_WIN32)
#define ZOOMORPH_PLUGIN_EXPORT extern "C" __declspec(dllexport)
#else
#define ZOOMORPH_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))
#endif

/// Defines the two entry points. REGISTER_BODY uses `registrar`, e.g.
///   ZOOMORPH_PLUGIN(registrar->addEnergyTerm([] { return std::make_unique<GashTerm>(); });)
#define ZOOMORPH_PLUGIN(REGISTER_BODY)                                                  \
    ZOOMORPH_PLUGIN_EXPORT const char* zoomorph_plugin_interface() {                    \
        return ZOOMORPH_PLUGIN_INTERFACE_ID;                                            \
    }                                                                                   \
    ZOOMORPH_PLUGIN_EXPORT int zoomorph_plugin_sdk_minor() {                            \
        return ZOOMORPH_SDK_VERSION_MINOR;                                              \
    }                                                                                   \
    ZOOMORPH_PLUGIN_EXPORT int zoomorph_plugin_register(zm::sdk::PluginRegistrar* registrar, \
                                                        int sdkMajor, int sdkMinor) {   \
        if (sdkMajor != ZOOMORPH_SDK_VERSION_MAJOR || sdkMinor < ZOOMORPH_SDK_VERSION_MINOR) \
            return 1;                                                                   \
        REGISTER_BODY                                                                   \
        return 0;                                                                       \
    }
