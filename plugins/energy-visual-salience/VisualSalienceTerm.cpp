#include "VisualSalienceTerm.h"

#include <algorithm>

namespace zm::plugins {

namespace {

/// Eq. (6) without its sign: the mean over the views of the visible fraction of the salient area.
double visibleFraction(const sdk::SalientVisibility& vis) {
    if (vis.salientArea <= 0 || vis.visibleAreaPerView.empty()) return 0;
    double visible = 0;
    for (double a : vis.visibleAreaPerView) visible += a;
    return visible / (vis.salientArea * static_cast<double>(vis.visibleAreaPerView.size()));
}

}  // namespace

sdk::ParameterSchema VisualSalienceTerm::parameters() const {
    using Type = sdk::ParameterSpec::Type;
    return {
        {"relative-to-alone", "Relative to the animal alone",
         "Divide Eq. 6 by its value for the animal by itself (rest pose, nothing hiding it), so that -1 means "
         "\"as visible as the animal alone\". Off: the paper's Eq. 6, whose best value is about -0.3 because an "
         "animal's own body hides the far side of its salient parts.",
         Type::Boolean, 1.0, 0.0, 1.0, {}},
        {"range", "Range",
         "With relative-to-alone: the term runs from -range (the salient parts as visible as the animal alone) "
         "to 0 (hidden). 2 is the range of the registration and coincidence terms, so that a head on show "
         "weighs as much as a base fully covered or a perfect registration; 1 is the range before session 11.",
         Type::Real, 2.0, 0.0, 10.0, {}},
    };
}

double VisualSalienceTerm::evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) {
    const double shown = visibleFraction(context.salientVisibility());  // Eq. (6): E_vs = -shown
    if (params.get("relative-to-alone", 1.0) == 0) return -shown;
    const double alone = visibleFraction(context.salientVisibilityAlone());
    if (!(alone > 0)) return -shown;  // no salient part the views can see, or a host before SDK 1.2
    // On E_r's range [-2, 0] by default (header): at 1, the coincidence term (on [0, 2]) outbid
    // a head on show and the search buried it (5 of the 12 suite pairs with salient kept < 0.5
    // had E_vs between −0.012 and 0 in their chosen configuration; issue 14, session 11).
    return -params.get("range", 2.0) * std::min(1.0, shown / alone);
}

}  // namespace zm::plugins
