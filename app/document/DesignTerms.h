#pragma once
// The energy terms of the design (Eq. 2 of the paper) as the workstation shows them: built
// from what the loaded plugins say of themselves (their manifests' label, equation,
// description, default-on and order, and the parameter schema each term declares), so that
// a third-party term (the example "stability") has its controls like the built-in ones.
#include "document/TermSettings.h"

#include <zoomorph/sdk/Parameters.h>

#include <QList>
#include <QString>
#include <QStringList>

namespace zm {
class PluginHost;
}

namespace zm::doc {

struct DesignTerm {
    QString id;           ///< engine / plugin id, e.g. "registration"
    QString label;        ///< translated when the catalogue has it, e.g. "Registration"
    QString equation;     ///< e.g. "E_r, Eq. 5"
    QString description;  ///< one-liner for tooltips
    bool defaultOn = false;  ///< part of a design's default terms
    bool baseRegulariser = false;  ///< the term base-shape control weighs (E_df^b, Eq. 4)
    sdk::ParameterSchema parameters;
};

/// The usable energy terms of `host` in term-list order (PluginHost::energyTerms): with the
/// built-in plugins, the paper's five, attachment, coincidence and standing (on by default),
/// then any others (the example "stability", off by default).
QList<DesignTerm> designTermsOf(const PluginHost& host);
/// The application's terms: those of the plugins the last PluginService loaded; before any,
/// those of the plugins on the default search paths (loaded once, for documents without a
/// window). Main thread.
QList<DesignTerm> designTerms();
/// Replaces the application's terms (PluginService does, when it has loaded the plugins).
void setDesignTerms(const QList<DesignTerm>& terms);
/// The ids of designTerms() that are on by default, in order: what a design uses unless
/// the designer chooses otherwise (the engine's PluginHost::defaultEnergyTermIds).
QStringList defaultTermIds();
/// Label for a term id; the id itself for unknown terms.
QString termLabel(const QString& id);
/// The term with this id in `terms`, or nullptr.
const DesignTerm* findTerm(const QList<DesignTerm>& terms, const QString& id);
/// The declared parameter `name` of `term`, or nullptr.
const sdk::ParameterSpec* findParameter(const DesignTerm& term, const QString& name);

}  // namespace zm::doc
