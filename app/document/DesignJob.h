#pragma once
// "Run design" off the GUI thread, the same pipeline as `zoomorph design`: the engine's
// DesignProblem and DesignOptimizer (correspondence/placement search, CMA-ES refinement),
// the full-resolution deformation of both shapes with the refined configuration, the
// removals and volumetric merge (mergeVolumetric), loose-fragment removal and the
// printability report. The outcome is a DesignResult for the document.
//
// Progress: per stage and per refinement generation (percent + text); the best energy of
// every generation so far is in `history()` for a live plot. Cancel sets the engine's
// cancel flag (checked between search nodes, generations and merge stages): the GUI gets
// `finished(Cancelled)` at once and the worker's late result is dropped. Every engine or
// plugin failure becomes `finished(Failed)` with its message.
#include "document/DesignResult.h"
#include "document/DesignSession.h"
#include "document/EnergyJob.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace zm::doc {

struct DesignRequest {
    zm::Shape base, animal;
    QString baseId, animalId;     ///< project ids, copied into the result
    EnergyWeights weights;
    int proxyFaces = 3000;        ///< proxies of both shapes (ProblemOptions)
    int generations = 150;        ///< refinement generations at most
    std::uint64_t seed = 1;
    int threads = 2;
    double voxelSize = 0;         ///< merge voxel size; 0 = bounding-box diagonal / 256
    /// Continue from an earlier run's problem and cached search (no new search; base and
    /// animal are then ignored): refine from search node `startNode`, or — with
    /// `mergeOnly` — merge that configuration as it is (base-shape control).
    std::shared_ptr<DesignSession> session;
    int startNode = -1;
    std::optional<Configuration> mergeOnly;
    std::vector<int> removeBaseSegments;  ///< base segments the user removes (MergeInputs)
    bool automaticRemovals = false;       ///< the three conditions of Sec. 7.3
};

struct DesignJobResult {
    enum class Status { Ok, Failed, Cancelled };
    Status status = Status::Failed;
    QString error;
    std::shared_ptr<const DesignResult> result;
    QStringList pluginProblems;
};

class DesignJob : public QObject {
    Q_OBJECT
public:
    explicit DesignJob(std::shared_ptr<PluginService> plugins, QObject* parent = nullptr);
    ~DesignJob() override;

    /// Starts the design; false when one is already running.
    bool start(DesignRequest request);
    void cancel();
    bool isRunning() const { return running_; }
    /// Best energy per refinement generation of the running (or last) job.
    std::vector<double> history() const;

signals:
    void started();
    void progress(int percent, const QString& stage);
    void finished(const zm::doc::DesignJobResult& result);

private:
    struct Shared {
        std::atomic<bool> cancel{false};
        mutable std::mutex mutex;
        std::vector<double> history;
    };
    std::shared_ptr<PluginService> plugins_;
    std::unique_ptr<QFutureWatcher<DesignJobResult>> watcher_;
    std::shared_ptr<Shared> shared_;
    bool running_ = false;
};

}  // namespace zm::doc

Q_DECLARE_METATYPE(zm::doc::DesignJobResult)
