#pragma once
// Finds, checks, loads and guards plugins.
//
// Search paths (in order): the folder `plugins` next to the executable, the installed
// `../lib/zoomorph/plugins`, the user folder ($XDG_DATA_HOME or ~/.local/share)/zoomorph/plugins,
// and every folder of $ZOOMORPH_PLUGIN_PATH (colon-separated).
//
// For each NAME.zmplugin.json: the manifest is parsed and its SDK range checked *before*
// the library is opened; then the library's interface ID and the SDK version are checked
// through its C entry points; then it registers its factories. Every call into plugin
// code is guarded: an exception (or a NaN result) disables the plugin with a message, the
// host and the other plugins go on. A plugin that crashes the process (segfault) cannot be
// survived in-process: see docs/sdk.md for how the user recovers.
#include "pluginhost/PluginManifest.h"

#include <zoomorph/sdk/Plugin.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace zm {

struct PluginRecord {
    enum class Status { Loaded, Refused, Failed, Disabled };
    PluginManifest manifest;
    Status status = Status::Refused;
    std::string message;  ///< why it was refused / failed / disabled
    std::vector<std::string> energyTerms, deformers;
    int sdkMinor = 0;     ///< the SDK 1.x the library was built with (0: it does not say, 1.0)
};

/// What the host knows of a loaded energy term without making one: the manifest's
/// description (label, equation, description, default-on, order), the parameter schema and
/// the SDK 1.1 traits the term declares (sdk/EnergyTerm.h; false for 1.0 plugins).
struct EnergyTermInfo {
    std::string id, pluginId;
    std::string label;  ///< the manifest's label, else the term's own label()
    TermDescription description;
    sdk::ParameterSchema parameters;
    bool normalisedBySearchDm = false;
    bool baseRegulariser = false;
};
std::string toString(PluginRecord::Status status);

class PluginHost;
struct LoadedLibrary;

/// An energy term from a plugin, with every call guarded.
class GuardedEnergyTerm {
public:
    const std::string& id() const { return id_; }
    std::string label() const;
    sdk::ParameterSchema parameters() const;
    bool deformationOnly() const;
    /// The SDK 1.1 traits (EnergyTermInfo); false for a plugin built against 1.0.
    bool normalisedBySearchDm() const { return normalisedBySearchDm_; }
    bool isBaseRegulariser() const { return baseRegulariser_; }
    /// The SDK 1.1 per-problem hook (not called for 1.0 plugins); false when the term threw
    /// (its plugin is then disabled). Parameters as for evaluate().
    bool prepare(sdk::EvaluationContext& context, const sdk::ParameterValues& params);
    /// nullopt when the term (now) is disabled; the reason is in the plugin record.
    /// Parameters the caller did not set get their declared defaults.
    std::optional<double> evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params);
    bool disabled() const;
    const std::string& pluginId() const;

private:
    friend class PluginHost;
    std::shared_ptr<LoadedLibrary> library_;  // keeps the code loaded while the object lives
    std::unique_ptr<sdk::EnergyTerm> term_;
    PluginHost* host_ = nullptr;
    int record_ = -1;
    std::string id_;
    std::string label_;
    bool deformationOnly_ = false;
    bool normalisedBySearchDm_ = false, baseRegulariser_ = false, hasPrepare_ = false;
    sdk::ParameterSchema schema_;
};

/// An animal deformer from a plugin; guarded calls throw zm::PluginError after disabling.
class GuardedDeformer {
public:
    const std::string& id() const { return id_; }
    sdk::ParameterSchema parameters() const;
    void bind(const sdk::AnimalRig& rig, const sdk::ParameterValues& params);
    std::vector<Eigen::Vector3d> restHandles() const;
    void deform(sdk::ArrayView<Eigen::Vector3d> handles, std::vector<Eigen::Vector3d>& vertices);
    bool valid(sdk::ArrayView<Eigen::Vector3d> handles) const;
    bool fitHandles(const std::vector<int>& vertexIds, const std::vector<Eigen::Vector3d>& targets,
                    const std::vector<Eigen::Vector3d>& initial, const std::vector<bool>& pinned,
                    std::vector<Eigen::Vector3d>& handles);
    /// The SDK 1.3 display edges between handles; empty for a plugin built against 1.0–1.2
    /// (never called on it: its vtable has no such entry).
    std::vector<std::array<int, 2>> handleEdges() const;

private:
    friend class PluginHost;
    template <typename F>
    auto guard(const char* what, F&& f) const -> decltype(f());
    std::shared_ptr<LoadedLibrary> library_;
    std::unique_ptr<sdk::AnimalDeformer> deformer_;
    PluginHost* host_ = nullptr;
    int record_ = -1;
    int sdkMinor_ = 0;
    std::string id_;
};

class PluginHost {
public:
    PluginHost();
    ~PluginHost();
    PluginHost(const PluginHost&) = delete;
    PluginHost& operator=(const PluginHost&) = delete;

    /// The default search paths for an executable in `executableDir`.
    static std::vector<std::string> defaultSearchPaths(const std::string& executableDir);
    /// Folder of the running executable (Linux: /proc/self/exe).
    static std::string executableDir();

    /// Scans folders for manifests and loads what is compatible. Never throws for a bad
    /// plugin: the record says what happened.
    void loadFrom(const std::vector<std::string>& folders);
    /// Loads a single manifest.
    void loadManifest(const std::string& manifestPath);

    const std::vector<PluginRecord>& plugins() const { return records_; }
    std::vector<std::string> energyTermIds() const;
    std::vector<std::string> deformerIds() const;
    /// Every usable energy term, in term-list order (description.order, then id).
    std::vector<EnergyTermInfo> energyTerms() const;
    /// The usable term of that id, or null.
    const EnergyTermInfo* energyTerm(const std::string& id) const;
    /// A design's default terms: the usable terms whose manifest says "default-on", in
    /// term-list order. What a run uses when it names no terms (OptimizerOptions::terms).
    std::vector<std::string> defaultEnergyTermIds() const;

    /// Throws UsageError naming the id (and the known ones) when there is no such term,
    /// PluginError when the factory fails (the plugin is then disabled).
    std::unique_ptr<GuardedEnergyTerm> createEnergyTerm(const std::string& id);
    std::unique_ptr<GuardedDeformer> createDeformer(const std::string& id);

    /// Marks a plugin disabled (after a fault) with the reason.
    void disable(int record, const std::string& reason);
    bool isDisabled(int record) const;

private:
    struct Factory;
    std::vector<PluginRecord> records_;
    std::vector<std::shared_ptr<LoadedLibrary>> libraries_;  // parallel to records_ (null if not loaded)
    std::vector<std::unique_ptr<Factory>> termFactories_, deformerFactories_;
};

}  // namespace zm
