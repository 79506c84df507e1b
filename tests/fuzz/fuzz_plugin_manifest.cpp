// libFuzzer target: NAME.zmplugin.json plugin manifests (pluginhost/PluginManifest.cpp),
// read before any plugin code runs.
#include "FuzzSupport.h"
#include "pluginhost/PluginManifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = zm::fuzz::bytesOf(data, size);
    zm::fuzz::expectParsedOrInputError([&] {
        const zm::PluginManifest m = zm::parsePluginManifest(text, "/plugins/fuzz.zmplugin.json");
        if (m.id.empty() && m.name.empty()) return;
        if (m.library.find('/') != std::string::npos) zm::fuzz::fail("library path with a folder accepted");
        if (m.provides.empty()) zm::fuzz::fail("manifest providing nothing accepted");
        if (m.sdkMax < m.sdkMin) zm::fuzz::fail("inverted SDK range accepted");
        (void)m.libraryPath();
        (void)m.incompatibility(zm::SdkVersion{1, 0});
    });
    return 0;
}
