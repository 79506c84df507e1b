#include "BaseDeformationTerm.h"

#include <zoomorph/sdk/math/BaseScaleEnergy.h>

#include <limits>

namespace zm::plugins {

sdk::ParameterSchema BaseDeformationTerm::parameters() const {
    using Type = sdk::ParameterSpec::Type;
    return {
        {"adjacency-tolerance", "Adjacency tolerance",
         "How far adjacent base parts may come apart (a fraction of the base's diagonal) before the "
         "configuration is infeasible (Section 6.2: scales that keep the parts attached). 1: no constraint.",
         Type::Real, 0.02, 0.0, 1.0, {}},
    };
}

double BaseDeformationTerm::evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) {
    const double tolerance = params.get("adjacency-tolerance", 0.02);
    if (tolerance < 1 && context.baseAdjacencyGap() > tolerance) return std::numeric_limits<double>::infinity();
    return sdk::math::baseScaleEnergy(context.baseSegmentScales());
}

}  // namespace zm::plugins
