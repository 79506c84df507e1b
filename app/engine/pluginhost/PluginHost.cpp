#include "pluginhost/PluginHost.h"

#include "core/Error.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>

namespace zm {
namespace fs = std::filesystem;

/// An open shared library; closed when the last object created from it is gone.
struct LoadedLibrary {
    void* handle = nullptr;
    ~LoadedLibrary() {
        if (handle) dlclose(handle);
    }
};

struct PluginHost::Factory {
    int record = -1;
    std::string id;
    EnergyTermInfo term;  ///< energy terms only
    std::function<std::unique_ptr<sdk::EnergyTerm>()> makeTerm;
    std::function<std::unique_ptr<sdk::AnimalDeformer>()> makeDeformer;
};

std::string toString(PluginRecord::Status status) {
    switch (status) {
        case PluginRecord::Status::Loaded: return "loaded";
        case PluginRecord::Status::Refused: return "refused";
        case PluginRecord::Status::Failed: return "failed";
        case PluginRecord::Status::Disabled: return "disabled";
    }
    return "?";
}

namespace {

std::string currentExceptionMessage() {
    try {
        throw;
    } catch (const std::exception& e) {
        return e.what();
    } catch (...) {
        return "unknown exception";
    }
}

/// Collects what a plugin registers, tagging it with the record index.
class Registrar final : public sdk::PluginRegistrar {
public:
    std::vector<std::function<std::unique_ptr<sdk::EnergyTerm>()>> terms;
    std::vector<std::function<std::unique_ptr<sdk::AnimalDeformer>()>> deformers;
    void addEnergyTerm(std::function<std::unique_ptr<sdk::EnergyTerm>()> f) override { terms.push_back(std::move(f)); }
    void addAnimalDeformer(std::function<std::unique_ptr<sdk::AnimalDeformer>()> f) override {
        deformers.push_back(std::move(f));
    }
};

/// The host's record of a probed term: the manifest's description of it and what the term
/// declares (the 1.1 traits only when the library was built against 1.1 or later).
EnergyTermInfo describeTerm(const sdk::EnergyTerm& term, const PluginManifest& manifest, int sdkMinor) {
    EnergyTermInfo info;
    info.id = term.id();
    info.pluginId = manifest.id;
    for (const PluginProvides& p : manifest.provides)
        if (p.kind == "energy-term" && p.id == info.id) info.description = p.term;
    info.label = info.description.label.empty() ? term.label() : info.description.label;
    info.parameters = term.parameters();
    if (sdkMinor >= 1) {
        info.normalisedBySearchDm = term.normalisedBySearchDm();
        info.baseRegulariser = term.isBaseRegulariser();
    }
    return info;
}

}  // namespace

PluginHost::PluginHost() = default;

PluginHost::~PluginHost() {
    // Factories are std::functions whose code lives in the libraries: destroy them first.
    termFactories_.clear();
    deformerFactories_.clear();
    libraries_.clear();
}

std::string PluginHost::executableDir() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(".") : exe.parent_path().string();
}

std::vector<std::string> PluginHost::defaultSearchPaths(const std::string& exeDir) {
    // <exe>/plugins (build tree), <prefix>/lib/zoomorph/plugins (the product's own),
    // <prefix>/share/zoomorph/plugins (where zoomorph_add_plugin installs third-party
    // plugins under the same prefix, ZoomorphPluginHelpers.cmake).
    std::vector<std::string> paths{(fs::path(exeDir) / "plugins").string(),
                                   (fs::path(exeDir) / ".." / "lib" / "zoomorph" / "plugins").lexically_normal().string(),
                                   (fs::path(exeDir) / ".." / "share" / "zoomorph" / "plugins").lexically_normal().string()};
    if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg)
        paths.push_back((fs::path(xdg) / "zoomorph" / "plugins").string());
    else if (const char* home = std::getenv("HOME"); home && *home)
        paths.push_back((fs::path(home) / ".local" / "share" / "zoomorph" / "plugins").string());
    if (const char* env = std::getenv("ZOOMORPH_PLUGIN_PATH"); env && *env) {
        std::string all = env;
        std::size_t start = 0;
        while (start <= all.size()) {
            std::size_t end = all.find(':', start);
            if (end == std::string::npos) end = all.size();
            if (end > start) paths.push_back(all.substr(start, end - start));
            start = end + 1;
        }
    }
    return paths;
}

void PluginHost::loadFrom(const std::vector<std::string>& folders) {
    for (const std::string& folder : folders) {
        std::error_code ec;
        if (!fs::is_directory(folder, ec)) continue;
        std::vector<std::string> manifests;
        for (const auto& entry : fs::directory_iterator(folder, ec)) {
            const std::string name = entry.path().filename().string();
            if (name.ends_with(".zmplugin.json")) manifests.push_back(entry.path().string());
        }
        std::sort(manifests.begin(), manifests.end());  // deterministic order
        for (const std::string& m : manifests) loadManifest(m);
    }
}

void PluginHost::loadManifest(const std::string& manifestPath) {
    PluginRecord record;
    record.manifest.path = manifestPath;
    const int index = static_cast<int>(records_.size());
    auto finish = [&](PluginRecord::Status status, const std::string& message,
                      std::shared_ptr<LoadedLibrary> lib = nullptr) {
        record.status = status;
        record.message = message;
        records_.push_back(std::move(record));
        libraries_.push_back(std::move(lib));
    };
    try {
        record.manifest = readPluginManifest(manifestPath);
    } catch (const Error& e) {
        return finish(PluginRecord::Status::Refused, e.what());
    }
    const PluginManifest& m = record.manifest;
    for (const PluginRecord& other : records_)
        if (other.status == PluginRecord::Status::Loaded && other.manifest.id == m.id)
            return finish(PluginRecord::Status::Refused,
                          "plugin id '" + m.id + "' is already loaded from " + other.manifest.path);
    const std::string incompatible = m.incompatibility({sdk::kSdkVersionMajor, sdk::kSdkVersionMinor});
    if (!incompatible.empty()) return finish(PluginRecord::Status::Refused, incompatible);

    auto lib = std::make_shared<LoadedLibrary>();
    lib->handle = dlopen(m.libraryPath().c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib->handle) {
        const char* err = dlerror();
        return finish(PluginRecord::Status::Failed, std::string("cannot load library: ") + (err ? err : "unknown error"));
    }
    using InterfaceFn = const char* (*)();
    using RegisterFn = int (*)(sdk::PluginRegistrar*, int, int);
    using SdkMinorFn = int (*)();
    auto interfaceFn = reinterpret_cast<InterfaceFn>(dlsym(lib->handle, "zoomorph_plugin_interface"));
    auto registerFn = reinterpret_cast<RegisterFn>(dlsym(lib->handle, "zoomorph_plugin_register"));
    // SDK 1.1: the minor version the library was built with. Absent: a 1.0 library, whose
    // EnergyTerm vtable ends at evaluate(); the 1.1 functions are then never called.
    auto sdkMinorFn = reinterpret_cast<SdkMinorFn>(dlsym(lib->handle, "zoomorph_plugin_sdk_minor"));
    if (!interfaceFn || !registerFn)
        return finish(PluginRecord::Status::Failed,
                      m.library + " does not export zoomorph_plugin_interface/zoomorph_plugin_register (use ZOOMORPH_PLUGIN)");
    Registrar registrar;
    try {
        const char* iid = interfaceFn();
        if (!iid || std::strcmp(iid, ZOOMORPH_PLUGIN_INTERFACE_ID) != 0)
            return finish(PluginRecord::Status::Refused, std::string("implements interface '") + (iid ? iid : "(null)") +
                                                             "', this Zoomorph expects '" ZOOMORPH_PLUGIN_INTERFACE_ID "'");
        const int rc = registerFn(&registrar, sdk::kSdkVersionMajor, sdk::kSdkVersionMinor);
        if (rc != 0)
            return finish(PluginRecord::Status::Refused,
                          "the library refused SDK " + std::to_string(sdk::kSdkVersionMajor) + "." +
                              std::to_string(sdk::kSdkVersionMinor) + " (it was built for another SDK version)");
        // Instantiate once to learn the ids, and check them against the manifest.
        record.sdkMinor = sdkMinorFn ? std::clamp(sdkMinorFn(), 0, sdk::kSdkVersionMinor) : 0;
        std::vector<std::unique_ptr<Factory>> terms, deformers;
        for (auto& f : registrar.terms) {
            auto probe = f();
            if (!probe) throw std::runtime_error("an energy-term factory returned null");
            auto factory = std::make_unique<Factory>();
            factory->record = index;
            factory->id = probe->id();
            factory->term = describeTerm(*probe, m, record.sdkMinor);
            factory->makeTerm = std::move(f);
            record.energyTerms.push_back(factory->id);
            terms.push_back(std::move(factory));
        }
        for (auto& f : registrar.deformers) {
            auto probe = f();
            if (!probe) throw std::runtime_error("a deformer factory returned null");
            auto factory = std::make_unique<Factory>();
            factory->record = index;
            factory->id = probe->id();
            factory->makeDeformer = std::move(f);
            record.deformers.push_back(factory->id);
            deformers.push_back(std::move(factory));
        }
        for (const PluginProvides& p : m.provides) {
            const auto& ids = p.kind == "energy-term" ? record.energyTerms : record.deformers;
            if (std::find(ids.begin(), ids.end(), p.id) == ids.end())
                return finish(PluginRecord::Status::Failed,
                              "manifest promises " + p.kind + " '" + p.id + "' but the library does not register it");
        }
        for (const auto& existing : termFactories_)
            for (const std::string& id : record.energyTerms)
                if (existing->id == id)
                    return finish(PluginRecord::Status::Refused, "energy term '" + id + "' is already provided by " +
                                                                     records_[existing->record].manifest.id);
        for (const auto& existing : deformerFactories_)
            for (const std::string& id : record.deformers)
                if (existing->id == id)
                    return finish(PluginRecord::Status::Refused, "deformer '" + id + "' is already provided by " +
                                                                     records_[existing->record].manifest.id);
        for (auto& f : terms) termFactories_.push_back(std::move(f));
        for (auto& f : deformers) deformerFactories_.push_back(std::move(f));
    } catch (...) {
        return finish(PluginRecord::Status::Failed, "failed while registering: " + currentExceptionMessage());
    }
    finish(PluginRecord::Status::Loaded, "", lib);
}

std::vector<std::string> PluginHost::energyTermIds() const {
    std::vector<std::string> ids;
    for (const auto& f : termFactories_)
        if (!isDisabled(f->record)) ids.push_back(f->id);
    return ids;
}

std::vector<EnergyTermInfo> PluginHost::energyTerms() const {
    std::vector<EnergyTermInfo> terms;
    for (const auto& f : termFactories_)
        if (!isDisabled(f->record)) terms.push_back(f->term);
    std::stable_sort(terms.begin(), terms.end(), [](const EnergyTermInfo& a, const EnergyTermInfo& b) {
        return a.description.order != b.description.order ? a.description.order < b.description.order : a.id < b.id;
    });
    return terms;
}

const EnergyTermInfo* PluginHost::energyTerm(const std::string& id) const {
    for (const auto& f : termFactories_)
        if (f->id == id && !isDisabled(f->record)) return &f->term;
    return nullptr;
}

std::vector<std::string> PluginHost::defaultEnergyTermIds() const {
    std::vector<std::string> ids;
    for (const EnergyTermInfo& t : energyTerms())
        if (t.description.defaultOn) ids.push_back(t.id);
    return ids;
}

std::vector<std::string> PluginHost::deformerIds() const {
    std::vector<std::string> ids;
    for (const auto& f : deformerFactories_)
        if (!isDisabled(f->record)) ids.push_back(f->id);
    return ids;
}

void PluginHost::disable(int record, const std::string& reason) {
    if (record < 0 || record >= static_cast<int>(records_.size())) return;
    PluginRecord& r = records_[record];
    if (r.status == PluginRecord::Status::Disabled) return;
    r.status = PluginRecord::Status::Disabled;
    r.message = reason;
}

bool PluginHost::isDisabled(int record) const {
    return record >= 0 && record < static_cast<int>(records_.size()) &&
           records_[record].status != PluginRecord::Status::Loaded;
}

namespace {
std::string joinIds(const std::vector<std::string>& ids) {
    std::string s;
    for (const auto& id : ids) s += (s.empty() ? "" : ", ") + id;
    return s.empty() ? "none loaded" : s;
}
}  // namespace

std::unique_ptr<GuardedEnergyTerm> PluginHost::createEnergyTerm(const std::string& id) {
    for (const auto& f : termFactories_) {
        if (f->id != id || isDisabled(f->record)) continue;
        auto g = std::make_unique<GuardedEnergyTerm>();
        g->host_ = this;
        g->record_ = f->record;
        g->library_ = libraries_[f->record];
        g->id_ = id;
        try {
            g->term_ = f->makeTerm();
            g->label_ = g->term_->label();
            g->deformationOnly_ = g->term_->deformationOnly();
            g->schema_ = g->term_->parameters();
            g->normalisedBySearchDm_ = f->term.normalisedBySearchDm;
            g->baseRegulariser_ = f->term.baseRegulariser;
            g->hasPrepare_ = records_[f->record].sdkMinor >= 1;
        } catch (...) {
            const std::string why = "energy term '" + id + "' failed to start: " + currentExceptionMessage();
            disable(f->record, why);
            throw PluginError(records_[f->record].manifest.path, why);
        }
        return g;
    }
    throw UsageError("", "no energy term '" + id + "' (available: " + joinIds(energyTermIds()) + ")");
}

std::unique_ptr<GuardedDeformer> PluginHost::createDeformer(const std::string& id) {
    for (const auto& f : deformerFactories_) {
        if (f->id != id || isDisabled(f->record)) continue;
        auto g = std::make_unique<GuardedDeformer>();
        g->host_ = this;
        g->record_ = f->record;
        g->library_ = libraries_[f->record];
        g->id_ = id;
        g->sdkMinor_ = records_[f->record].sdkMinor;
        try {
            g->deformer_ = f->makeDeformer();
        } catch (...) {
            const std::string why = "deformer '" + id + "' failed to start: " + currentExceptionMessage();
            disable(f->record, why);
            throw PluginError(records_[f->record].manifest.path, why);
        }
        return g;
    }
    throw UsageError("", "no animal deformer '" + id + "' (available: " + joinIds(deformerIds()) + ")");
}

// ---------------------------------------------------------------- guarded calls
std::string GuardedEnergyTerm::label() const { return label_; }
bool GuardedEnergyTerm::deformationOnly() const { return deformationOnly_; }
bool GuardedEnergyTerm::disabled() const { return host_->isDisabled(record_); }
const std::string& GuardedEnergyTerm::pluginId() const { return host_->plugins()[record_].manifest.id; }

sdk::ParameterSchema GuardedEnergyTerm::parameters() const {
    if (disabled()) return {};
    try {
        return term_->parameters();
    } catch (...) {
        host_->disable(record_, "energy term '" + id_ + "' threw in parameters(): " + currentExceptionMessage());
        return {};
    }
}

bool GuardedEnergyTerm::prepare(sdk::EvaluationContext& context, const sdk::ParameterValues& params) {
    if (disabled()) return false;
    if (!hasPrepare_) return true;  // a 1.0 term has no prepare() in its vtable
    sdk::ParameterValues complete = sdk::defaultsOf(schema_);
    for (const auto& [name, v] : params.all()) complete.set(name, v);
    try {
        term_->prepare(context, complete);
    } catch (...) {
        host_->disable(record_, "energy term '" + id_ + "' threw in prepare(): " + currentExceptionMessage());
        return false;
    }
    return true;
}

std::optional<double> GuardedEnergyTerm::evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) {
    if (disabled()) return std::nullopt;
    sdk::ParameterValues complete = sdk::defaultsOf(schema_);
    for (const auto& [name, v] : params.all()) complete.set(name, v);
    double value = 0;
    try {
        value = term_->evaluate(context, complete);
    } catch (...) {
        host_->disable(record_, "energy term '" + id_ + "' threw: " + currentExceptionMessage());
        return std::nullopt;
    }
    if (std::isnan(value)) {
        host_->disable(record_, "energy term '" + id_ + "' returned NaN");
        return std::nullopt;
    }
    return value;
}

template <typename F>
auto GuardedDeformer::guard(const char* what, F&& f) const -> decltype(f()) {
    if (host_->isDisabled(record_))
        throw PluginError(host_->plugins()[record_].manifest.path,
                          "deformer '" + id_ + "' is disabled: " + host_->plugins()[record_].message);
    try {
        return f();
    } catch (...) {
        const std::string why = "deformer '" + id_ + "' threw in " + what + "(): " + currentExceptionMessage();
        host_->disable(record_, why);
        throw PluginError(host_->plugins()[record_].manifest.path, why);
    }
}

sdk::ParameterSchema GuardedDeformer::parameters() const {
    return guard("parameters", [&] { return deformer_->parameters(); });
}
void GuardedDeformer::bind(const sdk::AnimalRig& rig, const sdk::ParameterValues& params) {
    guard("bind", [] { return 0; });  // refuses when disabled
    // A std::exception from bind() means the deformer cannot use this animal's data: the
    // user's input, not a plugin fault, so the plugin stays enabled. Anything else is a fault.
    try {
        deformer_->bind(rig, params);
    } catch (const std::exception& e) {
        throw InputError("", "the " + id_ + " deformer cannot use this animal: " + e.what());
    } catch (...) {
        const std::string why = "deformer '" + id_ + "' threw a non-standard exception in bind()";
        host_->disable(record_, why);
        throw PluginError(host_->plugins()[record_].manifest.path, why);
    }
}
std::vector<Eigen::Vector3d> GuardedDeformer::restHandles() const {
    return guard("restHandles", [&] { return deformer_->restHandles(); });
}
void GuardedDeformer::deform(sdk::ArrayView<Eigen::Vector3d> handles, std::vector<Eigen::Vector3d>& vertices) {
    guard("deform", [&] {
        deformer_->deform(handles, vertices);
        return 0;
    });
}
bool GuardedDeformer::valid(sdk::ArrayView<Eigen::Vector3d> handles) const {
    return guard("valid", [&] { return deformer_->valid(handles); });
}
bool GuardedDeformer::fitHandles(const std::vector<int>& vertexIds, const std::vector<Eigen::Vector3d>& targets,
                                 const std::vector<Eigen::Vector3d>& initial, const std::vector<bool>& pinned,
                                 std::vector<Eigen::Vector3d>& handles) {
    return guard("fitHandles", [&] { return deformer_->fitHandles(vertexIds, targets, initial, pinned, handles); });
}
std::vector<std::array<int, 2>> GuardedDeformer::handleEdges() const {
    if (sdkMinor_ < 3) return {};
    std::vector<std::array<int, 2>> edges = guard("handleEdges", [&] { return deformer_->handleEdges(); });
    // What is drawn must index real handles: edges that do not are dropped, not drawn wrong.
    const int n = static_cast<int>(restHandles().size());
    std::erase_if(edges, [n](const std::array<int, 2>& e) {
        return e[0] < 0 || e[1] < 0 || e[0] >= n || e[1] >= n || e[0] == e[1];
    });
    return edges;
}

}  // namespace zm
