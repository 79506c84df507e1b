#pragma once
// "Run design" off the GUI thread: the engine's DesignRun (run/DesignRun.h), the very
// pipeline and defaults of `zoomorph design` (search, refinement, full-resolution
// deformation, further animals, removals and merge, loose fragments, printability,
// quality). document/DesignRunAdapter.h translates the request and the outcome; the
// result is a DesignResult for the document, carrying the engine's report.
//
// Progress: per stage and per refinement generation (percent + text); the best energy of
// every generation so far is in `history()` for a live plot. Cancel sets the engine's
// cancel flag (checked between search nodes, generations and merge stages): the GUI gets
// `finished(Cancelled)` at once and the worker's late result is dropped. Every engine or
// plugin failure becomes `finished(Failed)` with its message.
//
// Pause (the engine's RunControl): the worker stops at its next safe point — after a batch
// of search nodes or a CMA-ES generation, between merge stages — and waits there without evaluating anything
// until resume() (it continues from the same state: the same seed gives the same design
// as a run never paused, as long as the search's 60 s time budget is not the limit) or
// cancel(). Several animals (Fig. 19a, DesignJobRequest::moreAnimals): each later animal is
// searched and refined against the base the earlier ones left (base scales frozen, base
// segments already paired excluded), as `zoomorph design --animal A --animal B` does.
#include "document/DesignResult.h"
#include "document/DesignSession.h"
#include "document/EnergyJob.h"

#include "run/DesignRequest.h"
#include "run/RunControl.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace zm::doc {

/// A further animal of a design with several animals.
struct DesignJobAnimal {
    zm::Shape shape;
    QString id;      ///< project id, copied into the report
    QString source;  ///< the file it was opened from (messages name it); empty: a library shape
};

struct DesignJobRequest {
    zm::Shape base, animal;
    QString baseId, animalId;     ///< project ids, copied into the result
    QString animalSource;         ///< the animal's file (messages name it); empty: a library shape
    EnergyWeights weights;
    std::vector<std::string> terms;  ///< the run's energy terms; empty: the plugins' defaults
    TermParameters termParameters;   ///< values of the terms' declared parameters
    int proxyFaces = zm::DesignDefaults::kProxyFaces;  ///< proxies of both shapes (ProblemOptions)
    int generations = 150;        ///< refinement generations at most
    std::uint64_t seed = 1;
    /// Let the rest poses and rigid placements win the search on energy alone
    /// (CorrespondenceSearchOptions::placementsCompete); off: they are only the fallback.
    bool placementsCompete = false;
    /// Whether the search fits limbs to the base's parts (OptimizerOptions::limbAlignment).
    OptimizerOptions::LimbAlignment limbAlignment = OptimizerOptions::LimbAlignment::Best;
    int threads = 2;
    double voxelSize = 0;         ///< merge voxel size; 0 = bounding-box diagonal / 256
    /// Continue from an earlier run's problem and cached search (no new search; base and
    /// animal are then ignored): refine from search node `startNode`, or — with
    /// `mergeOnly` — merge that configuration as it is (base-shape control).
    std::shared_ptr<DesignSession> session;
    int startNode = -1;
    std::optional<Configuration> mergeOnly;
    std::vector<int> removeBaseSegments;  ///< base segments the user removes (MergeInputs)
    bool automaticRemovals = zm::DesignDefaults::kAutomaticRemovals;  ///< the three conditions of Sec. 7.3
    /// Pose constraints (Section 9): animal handles held at these positions (base frame)
    /// in the search and the refinement of the first animal.
    std::map<int, zm::Vec3> pinnedHandles;
    /// With `session`: refine the session's configuration with the pinned handles moved
    /// to their positions ("Refine from this pose") instead of a search node.
    bool fromPose = false;
    std::vector<DesignJobAnimal> moreAnimals;  ///< designed after the first, in this order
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
    bool start(DesignJobRequest request);
    void cancel();
    bool isRunning() const { return running_; }
    /// Asks the worker to stop at its next safe point; false when nothing runs or it is
    /// paused already.
    bool pause();
    /// Continues a paused run from where it stopped; false when it is not paused.
    bool resume();
    bool isPaused() const { return running_ && paused_; }
    /// True while the worker actually waits at a safe point (a moment after pause()).
    bool isWaiting() const;
    /// Safe points (search batches, generations, stages) the worker has passed in this run:
    /// it does not change while the worker waits.
    long long steps() const;
    /// Best energy per refinement generation of the running (or last) job.
    std::vector<double> history() const;

signals:
    void started();
    void pausedChanged(bool paused);
    void progress(int percent, const QString& stage);
    void finished(const zm::doc::DesignJobResult& result);

private:
    struct Shared {
        zm::RunControl control;    // cancel, pause, safe points
        mutable std::mutex mutex;  // history
        std::vector<double> history;
    };
    std::shared_ptr<PluginService> plugins_;
    std::unique_ptr<QFutureWatcher<DesignJobResult>> watcher_;
    std::shared_ptr<Shared> shared_;
    bool running_ = false;
    bool paused_ = false;
};

}  // namespace zm::doc

Q_DECLARE_METATYPE(zm::doc::DesignJobResult)
