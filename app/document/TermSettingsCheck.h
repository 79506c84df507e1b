#pragma once
// What the loaded plugins make of a project's energy-term settings (TermSettings.h), checked
// when a project is opened (the project file itself does not know the plugins):
//  * a term id no loaded plugin provides: its settings are kept (the document holds them and
//    saves them again, so a project opened without the plugin and saved keeps them) and not
//    used; reported so the designer knows;
//  * a parameter a loaded term does not declare: kept and not used (a newer or older plugin
//    may know it), reported;
//  * a parameter value its declaration refuses (out of range, not an integer, no such
//    choice): dropped, so the declared default applies, reported.
// Each report is one line, "FILE: design.terms.ID...: problem".
#include "document/DesignTerms.h"
#include "document/ProjectDocument.h"

#include <QStringList>

namespace zm::doc {

/// Checks (and corrects, as above) `contents`' term settings against `terms`; returns the
/// reports. `file` names the project in them.
QStringList checkTermSettings(ProjectContents& contents, const QList<DesignTerm>& terms, const QString& file);

}  // namespace zm::doc
