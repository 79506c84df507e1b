#pragma once
// E_vs (Eq. 6): rewards visible salient regions of the animal:
//   E_vs = −(1 / (A(V_vs) |Ω|)) Σ_ω A(V_vs^ω)
// The host renders the deformed shapes from eight cameras on a horizontal ring (animal
// geometry in restricted zones is not drawn) and reports, per view, the area of the
// salient faces that are visible. Nominal range [−1, 0]; 0 when the animal has no salient
// faces.
//
// Relative to the animal alone (parameter relative-to-alone, on by default; issue 14,
// session 8): from a horizontal ring of cameras no more than about a third of a salient
// region is ever visible, since the animal's own body hides its far side — Eq. (6) is
// −0.25 to −0.3 for a horse's or a dog's head with nothing in front of it, so at the
// paper's weight of 1 a head on show was worth a quarter of a unit of gash or
// deformation. The term is divided by the same measure for the animal by itself (rest
// proxy, all faces drawn, no base: EvaluationContext::salientVisibilityAlone), and
// clamped to [−1, 0]: −1 is "as visible as the animal alone".
//
// On E_r's range (parameter range, 2 by default; issue 14, session 11): that ratio is then
// multiplied by 2, so that E_vs runs over [−2, 0] like E_r and the coincidence term E_c
// (both on [0, 2]). On [−1, 0] a head on show was worth half of a base fully covered, and
// the suite's search chose configurations that buried the head (E_vs ≈ 0) for a little more
// coincidence: 5 of the 12 pairs whose result kept less than half of the salient area.
#include <zoomorph/sdk/EnergyTerm.h>

namespace zm::plugins {

class VisualSalienceTerm final : public sdk::EnergyTerm {
public:
    std::string id() const override { return "visual-salience"; }
    std::string label() const override { return "Visual salience (E_vs)"; }
    sdk::ParameterSchema parameters() const override;
    double evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) override;
};

}  // namespace zm::plugins
