#pragma once
// Evaluates the configuration energy E(φ, w) of Eq. (2) for a DesignProblem, through the
// energy-term plugins. One evaluator per thread: it owns the mutable workspace (its own
// deformer instance, zone field, rasteriser and per-evaluation caches); the problem and
// the plugin host are shared.
//
// Every shared quantity (deformed proxies, zones, inside flags, distances, normals,
// visibility) is computed at most once per evaluation, on first request by a term
// (EvaluationContext). A term that throws or returns NaN is disabled by the host; the
// breakdown marks it and the total leaves it out.
#include "energy/Configuration.h"
#include "energy/DesignProblem.h"
#include "pluginhost/PluginHost.h"
#include "pluginhost/TermParameters.h"

#include <memory>
#include <string>
#include <vector>

namespace zm {

struct TermValue {
    std::string id, label;
    double weight = 1;
    double value = 0;     ///< unweighted E_t
    bool disabled = false;
    std::string message;  ///< why it is disabled
    /// The term divides by D_m (EnergyTerm::normalisedBySearchDm, Eq. 3): the search rescales it.
    bool normalisedBySearchDm = false;
};

struct EnergyBreakdown {
    double total = 0;  ///< Σ w_t E_t over enabled terms; +inf for invalid configurations
    std::vector<TermValue> terms;
    bool valid() const { return total < std::numeric_limits<double>::infinity(); }
    /// Value of a term by id (NaN when absent or disabled).
    double term(const std::string& id) const;
};

class EnergyEvaluator {
public:
    /// termIds: which energy terms to use; empty: the loaded plugins' default terms
    /// (PluginHost::defaultEnergyTermIds: the paper's five, attachment, coincidence and
    /// standing with the built-in plugins). parameters: values for the terms' declared
    /// parameters (the rest take their defaults). Throws UsageError for an unknown term or
    /// deformer, no term at all, or a parameter the terms do not declare or a value out of
    /// its range; InputError when the deformer cannot bind.
    EnergyEvaluator(const DesignProblem& problem, PluginHost& host, std::vector<std::string> termIds = {},
                    const TermParameters& parameters = {});
    ~EnergyEvaluator();

    /// φ with the animal and base at rest (handles at the placed rest handles, scales 1).
    Configuration restConfiguration() const;
    int handleCount() const;

    EnergyBreakdown evaluate(const Configuration& phi, const EnergyWeights& weights = {});
    /// Only the terms with deformationOnly() (base-shape control, Section 8).
    EnergyBreakdown evaluateDeformationOnly(const Configuration& phi, const EnergyWeights& weights = {});

    /// D_m of Eq. (3) (set by the correspondence search; default: see the .cpp).
    void setDeformationNormalizer(double dm) { deformationNormalizer_ = dm; }
    double deformationNormalizer() const { return deformationNormalizer_; }
    /// Per-term parameter values (defaults apply for unset ones); the term is prepared again.
    void setTermParameters(const std::string& termId, const sdk::ParameterValues& values);
    /// The ids of the terms evaluated, in order.
    std::vector<std::string> termIds() const;
    /// The terms that declare themselves the base regulariser (EnergyTerm::isBaseRegulariser,
    /// E_df^b of Eq. 4): the weights base-shape control sets (Section 8).
    std::vector<std::string> baseRegulariserIds() const;
    /// Whether φ's base is inside the base regularisers' domain (finite E_df^b: e.g. the
    /// base-deformation term's adjacency constraint, Section 6.2). Evaluates only those terms.
    bool baseFeasible(const Configuration& phi);

    /// The deformed animal proxy of the last evaluation (for drawing and tests).
    const std::vector<Vec3>& deformedAnimal() const;
    const std::vector<Vec3>& deformedBase() const;
    /// Zones of the deformed animal proxy vertices of the last evaluation.
    const std::vector<std::int8_t>& animalZones() const;

    GuardedDeformer& deformer();

private:
    class State;
    EnergyBreakdown run(const Configuration& phi, const EnergyWeights& weights, bool deformationOnly);

    const DesignProblem& problem_;
    std::unique_ptr<GuardedDeformer> deformer_;
    std::vector<std::unique_ptr<GuardedEnergyTerm>> terms_;
    std::vector<sdk::ParameterValues> termParameters_;
    std::vector<bool> prepared_;  ///< EnergyTerm::prepare() called with the current parameters
    std::unique_ptr<State> state_;
    double deformationNormalizer_ = 1;
};

}  // namespace zm
