#pragma once
// Generic controls for the parameters the energy terms declare (sdk/Parameters.h, MeshLab's
// rich parameters as the model): one group per term that has parameters, one widget per
// parameter generated from its type — Real: a spin box with the declared range, Integer: an
// integer spin box, Boolean: a check box, Choice: a combo box of the choices — with the
// parameter's label, and its help as the tooltip. The same schema gives the CLI's --param.
//
// The values live in the project document (ProjectDocument::termParameter): a change made
// here is an undoable document command, and every editor shows the document's value (the
// designer's, else the declared default), also after undo, redo and opening a project.
// Only values the designer changed are handed to a run; the others stay the term's
// declared defaults exactly (a spin box rounds to its decimals, a default must not be).
// One edit of a spin box (arrows, wheel) is one undo step (EditMerge.h).
#include "document/DesignTerms.h"
#include "gui/EditMerge.h"

#include <QMap>
#include <QWidget>

namespace zm::doc {
class ProjectDocument;
}

namespace zm::gui {

class TermParameterPanel : public QWidget {
    Q_OBJECT
public:
    TermParameterPanel(doc::ProjectDocument* document, const QList<doc::DesignTerm>& terms, QWidget* parent = nullptr);

    /// The control of TERM.NAME (object name "termParameter_TERM.NAME"), or null.
    QWidget* editor(const QString& term, const QString& name) const { return editors_.value(term + QLatin1Char('.') + name); }
    /// True when no term has parameters (the panel is then empty).
    bool isEmpty() const { return editors_.isEmpty(); }

private:
    QWidget* makeEditor(const QString& term, const sdk::ParameterSpec& spec, QWidget* parent);
    /// Shows the document's value of TERM.NAME in its editor (without echoing it back).
    void showValue(const QString& term, const QString& name);
    void showValues();

    doc::ProjectDocument* doc_;
    QMap<QString, QWidget*> editors_;  ///< by "TERM.NAME"
    EditMerge edits_;
};

}  // namespace zm::gui
