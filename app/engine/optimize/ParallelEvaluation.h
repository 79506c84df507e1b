#pragma once
// Evaluates many configurations on a fixed set of EnergyEvaluators, one thread each.
// Candidate i always goes to evaluator i mod N, so results do not depend on timing.
#include "energy/EnergyEvaluator.h"

#include <functional>
#include <memory>
#include <vector>

namespace zm {

class EvaluatorPool {
public:
    /// `threads` evaluators (≥ 1) over the same problem and plugin host; terms and
    /// parameters as for EnergyEvaluator (empty terms: the plugins' defaults).
    EvaluatorPool(const DesignProblem& problem, PluginHost& host, int threads, std::vector<std::string> terms = {},
                  const TermParameters& parameters = {});
    int size() const { return static_cast<int>(evaluators_.size()); }
    EnergyEvaluator& operator[](int i) { return *evaluators_[i]; }
    void setDeformationNormalizer(double dm);
    /// Total energies (weighted) of every configuration, in order.
    std::vector<double> evaluate(const std::vector<Configuration>& configs, const EnergyWeights& weights);
    std::vector<EnergyBreakdown> evaluateBreakdowns(const std::vector<Configuration>& configs, const EnergyWeights& weights);
    /// Runs task(evaluator, i) for i in [0, count), item i on evaluator i mod size(), one
    /// thread per evaluator; rethrows the first exception after all threads finished.
    void parallelFor(std::size_t count, const std::function<void(EnergyEvaluator&, std::size_t)>& task);

private:
    std::vector<std::unique_ptr<EnergyEvaluator>> evaluators_;
};

}  // namespace zm
