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
// vanished), E_at = penalty. Values lie in [0, penalty].
#include <zoomorph/sdk/EnergyTerm.h>

namespace zm::plugins {

class AttachmentTerm final : public sdk::EnergyTerm {
public:
    std::string id() const override { return "attachment"; }
    std::string label() const override { return "Attachment (one piece)"; }
    sdk::ParameterSchema parameters() const override;
    double evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) override;
};

}  // namespace zm::plugins
