#pragma once
// The manifest NAME.zmplugin.json that sits beside a plugin library. It is read before
// the library is loaded, so an incompatible plugin is refused without running its code.
// Format: see sdk/include/zoomorph/sdk/Plugin.h and docs/sdk.md.
#include <string>
#include <vector>

namespace zm {

struct SdkVersion {
    int major = 0, minor = 0;
    static SdkVersion parse(const std::string& text);  ///< "1.0"; throws InputError
    std::string toString() const { return std::to_string(major) + "." + std::to_string(minor); }
    auto operator<=>(const SdkVersion&) const = default;
};

/// How an energy term presents itself (SDK 1.1: the optional keys of a "provides" entry of
/// kind "energy-term"; docs/sdk.md). The default term list of a design, the studio's term
/// controls and `zoomorph plugins` are built from these.
struct TermDescription {
    std::string label;        ///< short, for sliders and tables ("Gash"); empty: the term's label()
    std::string equation;     ///< the quantity it is, e.g. "E_g, Eq. 7"
    std::string description;  ///< one sentence for tooltips and listings
    bool defaultOn = false;   ///< part of a design's default terms (else only when asked for)
    int order = kDefaultOrder; ///< position in term lists: ascending, ties by id
    static constexpr int kDefaultOrder = 1000;
    static constexpr int kOrderLimit = 1000000;  ///< |order| at most this
};

struct PluginProvides {
    std::string kind;  ///< "energy-term" or "animal-deformer"
    std::string id;
    TermDescription term;  ///< kind "energy-term" only
};

struct PluginManifest {
    std::string path;  ///< of the manifest file
    std::string id, name, version, description, library;
    SdkVersion sdkMin, sdkMax;
    std::vector<PluginProvides> provides;

    /// Absolute path of the library (resolved beside the manifest).
    std::string libraryPath() const;
    /// Empty when the host's SDK version is inside [sdkMin, sdkMax]; else the reason.
    std::string incompatibility(const SdkVersion& host) const;
};

/// Throws InputError naming the manifest file.
PluginManifest readPluginManifest(const std::string& path);
PluginManifest parsePluginManifest(const std::string& text, const std::string& path);

}  // namespace zm
