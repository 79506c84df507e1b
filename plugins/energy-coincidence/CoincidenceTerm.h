#pragma once
// E_co: the coincidence of the two shapes (an extension of the paper). Section 7.1 justifies
// the correspondence search by the "implicit correspondence" of zoomorphic shapes — parts of
// the animal coincide spatially with parts of the base — but no term of Eq. (2) rewards it:
// the registration term E_r (Eq. 5) is measured from the animal's side only, so an animal
// shrunk onto one corner of the base registers perfectly while the base is untouched. E_co
// measures from the base's side:
//
//   E_co = 2 (1 − Σ_i A_i exp(−d_i² / τ²) / Σ_i A_i)
//
// over the deformed base proxy's vertices i, with A_i a third of the area of the *free* faces
// around i (EvaluationContext::baseFaceZones, SDK 1.4), d_i the distance from vertex i to the nearest animal vertex in a free zone
// (r = +1 of Eq. 1: animal geometry in a restricted zone will be carved away and covers
// nothing), and τ = `reach` × the scene diagonal. 0: every part of the base has animal on it;
// 2: the animal is nowhere near the base. The factor 2 puts E_co on the range of the
// registration term E_r (Eq. 5: two parts, [0, 2]), the animal-side measure it mirrors, so
// that at the paper's default weights of 1 coverage counts as much as registration. With
// range [0, 1] the design-quality suite's searches preferred animals standing beside the
// base (chair + horse: the horse behind the chair, E 2.10, over torso → seat and four legs
// → four legs, E 2.17; issue 14, session 5). Restricted parts (a seat's sitting side, a mug's
// inside) are left out of both sums: the animal may never cover them, so counting them only
// diluted the term by the base's restricted share of its area — a mug (half its surface
// is its inside) got half a chair's reward for the same covering (session 10). 0 with no
// free face at all.
//
// Parameter `parts` (plugin 1.2.0, SDK 1.6 baseFaceSegments): how the base's parts share
// the sum. Each free part (segment) s weighs A_s^(1 − parts) and contributes its covered
// fraction: 0 (the default) is the plain area fraction above; 1 counts every part alike, so
// that four covered chair legs outweigh a covered back panel. Tried as the default on the
// design-quality suite (session 12) it lowered the median coincidence from 0.18 to 0.15
// (chair + horse 0.45 → 0.29: the seat and back became worth as much as a leg each, and the
// horse shrank under the seat), so it stays a designer's choice.
#include <zoomorph/sdk/EnergyTerm.h>

namespace zm::plugins {

class CoincidenceTerm final : public sdk::EnergyTerm {
public:
    std::string id() const override { return "coincidence"; }
    std::string label() const override { return "Coincidence (parts on parts)"; }
    sdk::ParameterSchema parameters() const override;
    double evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) override;
};

}  // namespace zm::plugins
