#include "optimize/ParallelEvaluation.h"

#include "core/Error.h"

#include <exception>
#include <thread>

namespace zm {

EvaluatorPool::EvaluatorPool(const DesignProblem& problem, PluginHost& host, int threads, std::vector<std::string> terms,
                             const TermParameters& parameters) {
    for (int i = 0; i < std::max(1, threads); ++i)
        evaluators_.push_back(std::make_unique<EnergyEvaluator>(problem, host, terms, parameters));
}

void EvaluatorPool::setDeformationNormalizer(double dm) {
    for (auto& e : evaluators_) e->setDeformationNormalizer(dm);
}

std::vector<double> EvaluatorPool::evaluate(const std::vector<Configuration>& configs, const EnergyWeights& weights) {
    std::vector<double> totals;
    for (const EnergyBreakdown& e : evaluateBreakdowns(configs, weights)) totals.push_back(e.total);
    return totals;
}

std::vector<EnergyBreakdown> EvaluatorPool::evaluateBreakdowns(const std::vector<Configuration>& configs,
                                                               const EnergyWeights& weights) {
    std::vector<EnergyBreakdown> out(configs.size());
    parallelFor(configs.size(), [&](EnergyEvaluator& e, std::size_t i) { out[i] = e.evaluate(configs[i], weights); });
    return out;
}

void EvaluatorPool::parallelFor(std::size_t count, const std::function<void(EnergyEvaluator&, std::size_t)>& task) {
    const int n = size();
    std::vector<std::exception_ptr> errors(n);
    auto work = [&](int t) {
        try {
            for (std::size_t i = t; i < count; i += n) task(*evaluators_[t], i);
        } catch (...) {
            errors[t] = std::current_exception();
        }
    };
    if (n == 1 || count <= 1) {
        work(0);
    } else {
        std::vector<std::thread> threads;
        for (int t = 1; t < n; ++t) threads.emplace_back(work, t);
        work(0);
        for (auto& th : threads) th.join();
    }
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
}

}  // namespace zm
