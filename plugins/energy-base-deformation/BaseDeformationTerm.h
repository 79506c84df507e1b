#pragma once
// E_df^b (Eq. 4): penalises non-uniform scaling of the base shape's segments.
#include <zoomorph/sdk/EnergyTerm.h>

namespace zm::plugins {

class BaseDeformationTerm final : public sdk::EnergyTerm {
public:
    std::string id() const override { return "base-deformation"; }
    std::string label() const override { return "Base deformation (E_df^b)"; }
    bool deformationOnly() const override { return true; }
    double evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) override;
    /// SDK 1.1: the base regulariser whose weight base-shape control sets (Section 8).
    bool isBaseRegulariser() const override { return true; }
};

}  // namespace zm::plugins
