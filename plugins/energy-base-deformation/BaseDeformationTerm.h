#pragma once
// E_df^b (Eq. 4): penalises non-uniform scaling of the base shape's segments.
//
// With the adjacency constraint of Section 6.2 ("the translations are constrained to
// preserve segment adjacencies"; plugin 1.1.0, SDK 1.5): E_df^b = ∞ when the base's parts
// come apart by more than `adjacency-tolerance` of the base's diagonal
// (EvaluationContext::baseAdjacencyGap), as E_df^a is for an animal pose outside C(φ_a).
// The host's translations are least squares over the contacts, exact only when adjacent
// scales agree: the search's base fit narrowed an armchair's seat to a horse's width
// while its armrests followed the back, and the result kept them by slivers of stretched
// faces (gap 0.10–0.12 of the diagonal on all five default armchair pairs; the armchair +
// horse result came out in two pieces). The default 0.02 is about 5 voxels of the merge
// (1/256 of the scene's diagonal). Chosen by eye on the quality suite (session 11): at
// 0.02 the armchairs' parts stay visibly attached; 0.01 kept them so too but cost the
// bases' fit to the animals (median coincidence 0.23 against 0.20 on the 14 pairs the
// constraint changed most).
#include <zoomorph/sdk/EnergyTerm.h>

namespace zm::plugins {

class BaseDeformationTerm final : public sdk::EnergyTerm {
public:
    std::string id() const override { return "base-deformation"; }
    std::string label() const override { return "Base deformation (E_df^b)"; }
    bool deformationOnly() const override { return true; }
    sdk::ParameterSchema parameters() const override;
    double evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) override;
    /// SDK 1.1: the base regulariser whose weight base-shape control sets (Section 8).
    bool isBaseRegulariser() const override { return true; }
};

}  // namespace zm::plugins
