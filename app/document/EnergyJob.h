#pragma once
// Evaluating the configuration energy E(φ, w) (Eq. 2) of the current base and animal
// off the GUI thread: builds the engine's DesignProblem (placement, proxies, deformation
// model), an EnergyEvaluator over the energy-term plugins, and evaluates the rest
// configuration with the document's weights.
//
// Progress is reported per stage (the engine calls themselves offer no progress
// callback). Cancel takes effect between stages: the GUI gets `finished(Cancelled)` at
// once and the worker's late result is dropped. Every engine or plugin failure becomes
// `finished(Failed)` with the message: nothing escapes the worker thread.
#include "energy/Configuration.h"
#include "energy/EnergyEvaluator.h"
#include "shape/Shape.h"

#include <QFutureWatcher>
#include <QObject>
#include <QStringList>

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace zm {
class PluginHost;
}

namespace zm::doc {

/// The plugin host of the application, loaded once from the standard search paths (the
/// `plugins` folder beside the executable, ...). Shared by jobs; one job at a time uses it.
class PluginService {
public:
    /// extraFolders are searched after the defaults.
    explicit PluginService(const QStringList& extraFolders = {});
    ~PluginService();
    PluginHost& host() { return *host_; }
    std::mutex& mutex() { return mutex_; }
    /// One line per plugin: "energy-gash 1.0: loaded" / "...: failed: reason".
    QStringList describe();
    /// Lines for plugins that were refused, failed or were disabled.
    QStringList problems();

    /// Hands over an object that uses the plugins (an EnergyEvaluator and what refers to
    /// it) for destruction under mutex(): destroyed at once when the mutex is free, else
    /// kept until the holder calls releaseRetired() (every job does before it unlocks).
    /// retire(nullptr) only collects what is waiting, when the mutex is free.
    /// Never call it on a thread that holds mutex() (std::mutex is not recursive).
    void retire(std::shared_ptr<void> object);
    /// Destroys the retired objects; the caller holds mutex().
    void releaseRetired();
    /// Retired objects still waiting for the mutex (for tests and diagnostics).
    int retiredCount() const;

private:
    std::unique_ptr<PluginHost> host_;
    std::mutex mutex_;
    mutable std::mutex retiredMutex_;  // guards retired_ only (never held with mutex_ waiting)
    std::vector<std::shared_ptr<void>> retired_;
};

struct EnergyRequest {
    zm::Shape base, animal;
    EnergyWeights weights;
    int proxyFaces = 4000;  ///< proxy size for both shapes (ProblemOptions)
    std::vector<std::string> terms;  ///< the terms to evaluate; empty: the plugins' defaults
    TermParameters termParameters;   ///< values of the terms' declared parameters
};

struct EnergyResult {
    enum class Status { Ok, Failed, Cancelled };
    Status status = Status::Failed;
    QString error;
    EnergyBreakdown breakdown;
    double seconds = 0;
    QStringList pluginProblems;  ///< plugins refused / failed / disabled (after the run)
    /// The animal proxy as evaluated (placed on the base, in the base's frame) and the VDR
    /// zone of each of its vertices (+1 free, -1 restricted; empty if no term asked).
    std::shared_ptr<const TriangleMesh> placedAnimal;
    std::vector<std::int8_t> animalZones;
};

class EnergyJob : public QObject {
    Q_OBJECT
public:
    EnergyJob(std::shared_ptr<PluginService> plugins, QObject* parent = nullptr);
    ~EnergyJob() override;

    /// Starts the evaluation; false when a job is already running.
    bool start(EnergyRequest request);
    void cancel();
    bool isRunning() const { return running_; }

signals:
    void started();
    void progress(int percent, const QString& stage);
    void finished(const zm::doc::EnergyResult& result);

private:
    std::shared_ptr<PluginService> plugins_;
    std::unique_ptr<QFutureWatcher<EnergyResult>> watcher_;
    bool running_ = false;
};

}  // namespace zm::doc

Q_DECLARE_METATYPE(zm::doc::EnergyResult)
