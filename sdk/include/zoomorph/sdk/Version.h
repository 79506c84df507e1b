#pragma once
// SDK version and interface identifiers.
//
// Compatibility rule: a plugin built against SDK MAJOR.MINOR loads into a host whose SDK
// has the same MAJOR and a MINOR >= the plugin's (minor versions only add). The plugin's
// manifest states the range it supports; the host checks the manifest before loading the
// library and checks the compiled-in version again through the C entry point.
#define ZOOMORPH_SDK_VERSION_MAJOR 1
#define ZOOMORPH_SDK_VERSION_MINOR 6
#define ZOOMORPH_SDK_VERSION_STRING "1.6"

/// The versioned interface a plugin library implements (CloudCompare-style interface ID).
#define ZOOMORPH_PLUGIN_INTERFACE_ID "org.zoomorph.Plugin/1"

namespace zm::sdk {
inline constexpr int kSdkVersionMajor = ZOOMORPH_SDK_VERSION_MAJOR;
inline constexpr int kSdkVersionMinor = ZOOMORPH_SDK_VERSION_MINOR;
}  // namespace zm::sdk
