#pragma once
// Base-shape control (Section 8): after the user changes the base deformation weight
// w_df^b (a slider), gradient descent on the base's part scales φ_b only; the animal
// follows, each handle carried by the affine part transform of the base segment its
// animal segment corresponds to (ĉ), and only the two deformation terms (Eq. 3, 4) are
// recomputed — registration, salience and gash barely change under this motion.
//
// A handle's segment: the segment of the animal vertex nearest to it in φ̂. A handle
// whose segment has no partner follows the nearest handle that has one; with an empty
// correspondence the animal does not move.
//
// Descent: forward-difference gradient in log-scale space, Armijo backtracking, at most
// `maxIterations` steps per update; each update starts from the previous one's scales.
#include "energy/EnergyEvaluator.h"

#include <vector>

namespace zm {

struct BaseControlUpdate {
    Configuration phi;
    EnergyBreakdown energy;  ///< deformation terms only
    int iterations = 0, evaluations = 0;
    double seconds = 0;
};

class BaseShapeControl {
public:
    /// `start` is φ̂ (with its correspondence). The evaluator must stay alive.
    BaseShapeControl(const DesignProblem& problem, EnergyEvaluator& evaluator, const Configuration& start);

    /// Minimises w_a E_df^a + baseWeight · E_df^b over the base scales.
    BaseControlUpdate update(double baseWeight, const EnergyWeights& weights = {}, int maxIterations = 8);

    /// The configuration for base scales `scales`, the animal following (see above).
    Configuration follow(const std::vector<double>& scales) const;
    /// Which base segment carries each handle (-1: none).
    const std::vector<int>& handleCarriers() const { return carrier_; }

private:
    const DesignProblem& problem_;
    EnergyEvaluator& evaluator_;
    Configuration start_;
    std::vector<PartTransform> startParts_;
    std::vector<int> carrier_;  ///< dense base segment carrying each handle, -1 none
    std::vector<double> current_;
};

}  // namespace zm
