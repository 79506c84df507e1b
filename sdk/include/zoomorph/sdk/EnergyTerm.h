#pragma once
// An energy term of the configuration energy E(φ, w) = Σ w_t E_t(φ)  (Eq. 2).
#include "zoomorph/sdk/EvaluationContext.h"
#include "zoomorph/sdk/Parameters.h"

#include <string>

namespace zm::sdk {

class EnergyTerm {
public:
    virtual ~EnergyTerm() = default;

    /// Stable identifier ("animal-deformation", "base-deformation", "registration",
    /// "visual-salience", "gash", ...), used for weights on the CLI and in reports.
    virtual std::string id() const = 0;
    /// Human label, e.g. "Animal deformation (E_df^a)".
    virtual std::string label() const = 0;
    virtual ParameterSchema parameters() const { return {}; }

    /// True when the term depends on the deformation parameters only: during base-shape
    /// control (Section 8) only such terms are recomputed.
    virtual bool deformationOnly() const { return false; }

    /// The term's value for the context's configuration. May return +infinity for an
    /// invalid configuration; NaN is a bug (the host disables the term and says so).
    virtual double evaluate(EvaluationContext& context, const ParameterValues& params) = 0;

    // --- SDK 1.1 (appended after the 1.0 functions, so a 1.0 plugin keeps its vtable layout).
    // The host calls these only on plugins built against 1.1 or later, which it learns from
    // the library's zoomorph_plugin_sdk_minor() (Plugin.h); for a 1.0 plugin it assumes the
    // defaults below. The engine never matches term ids: what it must know, a term declares.

    /// True when evaluate() divides by context.deformationNormalizer(), D_m of Eq. (3). The
    /// correspondence search then takes D_m as the median of the term's raw values over its
    /// first level and rescales the values it already has (Section 7.1).
    virtual bool normalisedBySearchDm() const { return false; }
    /// True for the base's regulariser E_df^b (Eq. 4): the term whose weight base-shape
    /// control (Section 8) sets to the designer's base stiffness.
    virtual bool isBaseRegulariser() const { return false; }
    /// Called once per problem, before the first evaluate() of this instance (the host makes
    /// one instance per evaluator, and an evaluator serves one problem), with the context of
    /// that first configuration and the parameters the run uses; called again when the
    /// parameters change. A term precomputes here what depends on the problem only, instead
    /// of keying a cache by the data it sees. The default does nothing.
    virtual void prepare(EvaluationContext& context, const ParameterValues& params) {
        (void)context;
        (void)params;
    }
};

}  // namespace zm::sdk
