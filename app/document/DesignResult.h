#pragma once
// The outcome of one "Run design" (search → refinement → full-resolution deformation →
// removals and volumetric merge): the merged mesh and what the report needs. It is part
// of the project document (an undoable "Design ..." step) and of the project file, so a
// reopened project shows the same result without running the design again.
#include "geometry/TriangleMesh.h"

#include <QString>
#include <QStringList>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace zm::doc {

struct DesignSession;

/// One animal of a design (several animals: Fig. 19a), for the per-animal report.
struct AnimalReport {
    QString id, name;                ///< the project shape and its name at the time
    double searchedEnergy = 0, refinedEnergy = 0;
    int generations = 0;
    QString correspondence;          ///< "torso→seat, ..." with segment names
    QString configuration;           ///< its refined configuration, JSON text
};

struct DesignResult {
    QString baseId, animalId;        ///< the project shapes it was designed from
    QString baseName, animalName;    ///< their names at the time (for display)
    zm::TriangleMesh mesh;           ///< the merged object, closed and outward
    double searchedEnergy = 0;       ///< E(φ̂) after the correspondence search (may be inf)
    double refinedEnergy = 0;        ///< E after the CMA-ES refinement (may be inf)
    int generations = 0, evaluations = 0;
    std::vector<double> history;     ///< best energy per refinement generation
    QString configuration;           ///< the refined configuration φ, JSON text
    std::uint64_t seed = 1;
    double voxelSize = 0;
    double seconds = 0;              ///< wall time of the whole run
    QStringList problems;            ///< printability problems of the mesh (empty: printable)
    QString origin;                  ///< how it was made: empty (Run design), "refine", "control"
    QStringList removals;            ///< one line per base removal decision of the merge
    /// The design-quality figures (quality/DesignQuality.h), one line; empty in results
    /// saved before they existed.
    QString quality;
    /// Every animal merged, the first one (animalId) first; the later ones were designed
    /// against the base as the earlier ones left it. Empty in results saved before
    /// several animals existed (then the one animal is animalId).
    std::vector<AnimalReport> animals;
    /// Pose constraints the refinement held (handle index → position, base frame).
    std::vector<std::pair<int, zm::Vec3>> pins;
    /// Lines between the first animal's handles for the pose view, as its deformer draws
    /// them (DesignOutcome::handleEdges); empty in results saved before SDK 1.3.
    std::vector<std::array<int, 2>> handleEdges;
    /// The engine's structured report of the run (run/DesignReport.h) as the JSON that
    /// `zoomorph design --report` writes (run/DesignReportJson.h), stored under "report" in
    /// the project file (as a JSON object: the values kept, the keys sorted); empty in results
    /// saved before it existed. designReport() (document/DesignRunAdapter.h) reads it back.
    std::string reportJson;
    /// The problem, cached search and configuration behind it (not in the project file:
    /// null after reopening). Used by re-selection, "Refine from this" and base control.
    std::shared_ptr<DesignSession> session;
};

}  // namespace zm::doc
