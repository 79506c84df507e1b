#pragma once
// The design's run settings as the project document and file hold them, beside the energy-
// term settings of TermSettings.h: the proxies' face count, the refinement's generations at
// most and its seed, whether the rest poses and rigid placements compete with the
// correspondences, how the search fits limbs to the base's parts, the automatic removals of
// Sec. 7.3 and the base segments the designer removes. Plain data (QtCore only), so that the project-file library (zm_projectfile) reads
// and writes them without the engine.
//
// The defaults are the engine's, the same as `zoomorph design`: DesignDefaults
// (run/DesignRequest.h) for the proxy faces and the automatic removals, OptimizerOptions
// (optimize/DesignOptimizer.h) for generations, seed, placementsCompete and limbAlignment.
// tests/document/test_document checks that they agree; change them there, not here.
#include <QList>
#include <QString>

namespace zm::doc {

/// Which run setting a change concerns (one undo command changes one).
enum class RunSetting { ProxyFaces, Generations, Seed, PlacementsCompete, LimbAlignment, AutomaticRemovals, RemoveBaseSegments };

struct RunSettings {
    static constexpr int kMinProxyFaces = 200, kMaxProxyFaces = 50000;
    static constexpr int kMaxGenerations = 100000;  ///< as the studio's --generations
    static constexpr int kMaxSeed = 2147483647;     ///< a spin box's int range

    int proxyFaces = 3000;          ///< DesignDefaults::kProxyFaces
    int generations = 150;          ///< OptimizerOptions::maxGenerations
    int seed = 1;                   ///< OptimizerOptions::seed
    bool placementsCompete = false; ///< OptimizerOptions::placementsCompete
    /// OptimizerOptions::limbAlignment as `zoomorph design --limb-alignment` spells it: "best"
    /// (search with and without limbs fitted to the base's parts, keep the better), "on", "off".
    QString limbAlignment = QStringLiteral("best");
    static bool isLimbAlignment(const QString& v) {
        return v == QLatin1String("best") || v == QLatin1String("on") || v == QLatin1String("off");
    }
    bool automaticRemovals = true;  ///< DesignDefaults::kAutomaticRemovals
    /// Base segment ids the next merge cuts away, sorted, without repeats. Ids the current
    /// base does not have are kept but not used (ProjectDocument::baseSegmentRemovals).
    QList<int> removeBaseSegments;

    bool operator==(const RunSettings&) const = default;
};

/// The setting's key in the project file's "design" object ("proxyFaces", "seed", ...).
inline QString runSettingKey(RunSetting s) {
    switch (s) {
        case RunSetting::ProxyFaces: return QStringLiteral("proxyFaces");
        case RunSetting::Generations: return QStringLiteral("generations");
        case RunSetting::Seed: return QStringLiteral("seed");
        case RunSetting::PlacementsCompete: return QStringLiteral("placementsCompete");
        case RunSetting::LimbAlignment: return QStringLiteral("limbAlignment");
        case RunSetting::AutomaticRemovals: return QStringLiteral("automaticRemovals");
        case RunSetting::RemoveBaseSegments: return QStringLiteral("removeBaseSegments");
    }
    return {};
}

}  // namespace zm::doc
