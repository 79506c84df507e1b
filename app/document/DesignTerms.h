#pragma once
// The energy terms of the design (Eq. 2 of the paper) as the workstation shows them:
// engine term id, a short label and a one-line description, in the paper's order.
#include <QList>
#include <QString>

namespace zm::doc {

struct DesignTerm {
    QString id;           ///< engine / plugin id, e.g. "registration"
    QString label;        ///< translated, e.g. "Registration"
    QString description;  ///< translated one-liner for tooltips
};

/// The terms a design uses (engine designEnergyTerms(), same order): the paper's five,
/// "attachment" and "coincidence".
QList<DesignTerm> designTerms();
/// Label for a term id; the id itself for unknown terms.
QString termLabel(const QString& id);

inline constexpr double kDefaultWeight = 1.0;
inline constexpr double kMaxWeight = 10.0;

}  // namespace zm::doc
