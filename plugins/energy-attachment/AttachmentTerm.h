#pragma once
// E_at: the merged shape must stay one piece and keep the animal (an extension of the
// paper, whose Section 7.3 expects a contiguous result but whose energy does not ask
// for one; without it the optimiser may park the animal beside the base, or let the
// restricted zones carve it into loose fragments, because that removes every gash).
//
// The animal vertices in free zones (r = +1, Eq. 1) are split into components along the
// mesh edges. A component is attached when one of its vertices is inside the base or
// within `contact-distance` (a fraction of the scene diagonal) of its surface. Then
//   E_at = penalty · (free vertices in detached components) / (all animal vertices)
// and, when less than `min-kept` of the animal is in free zones (the animal has all but
// vanished), E_at = penalty. To that is added
//   hidden-weight · (1 − shown / all animal vertices),
// shown: free, and outside the base or within `buried-depth` of its surface (a leg lying on
// a chair leg is shown),
// the part of the animal the result will not show (issue 14: with a scale taken from the
// correspondence, the rest of the energy favoured an animal shrunk into the seat, where it
// has no gash and full registration, but is no zoomorphic design). Values lie in
// [0, penalty + hidden-weight].
#include <zoomorph/sdk/EnergyTerm.h>

namespace zm::plugins {

class AttachmentTerm final : public sdk::EnergyTerm {
public:
    std::string id() const override { return "attachment"; }
    std::string label() const override { return "Attachment (one piece, animal shown)"; }
    sdk::ParameterSchema parameters() const override;
    double evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) override;
};

}  // namespace zm::plugins
