#pragma once
// Generic controls for the parameters the energy terms declare (sdk/Parameters.h, MeshLab's
// rich parameters as the model): one group per term that has parameters, one widget per
// parameter generated from its type — Real: a spin box with the declared range, Integer: an
// integer spin box, Boolean: a check box, Choice: a combo box of the choices — with the
// parameter's label, and its help as the tooltip. The same schema gives the CLI's --param.
//
// Only values the designer changed are handed to a run; the others stay the term's
// declared defaults exactly (a spin box rounds to its decimals, a default must not be).
#include "document/DesignTerms.h"

#include "pluginhost/TermParameters.h"

#include <QMap>
#include <QWidget>

#include <functional>
#include <map>
#include <string>

namespace zm::gui {

class TermParameterPanel : public QWidget {
    Q_OBJECT
public:
    TermParameterPanel(const QList<doc::DesignTerm>& terms, QWidget* parent = nullptr);

    /// The changed values of the terms in `terms` (term ids); the rest are not listed.
    TermParameters values(const QStringList& terms) const;
    /// The control of TERM.NAME (object name "termParameter_TERM.NAME"), or null.
    QWidget* editor(const QString& term, const QString& name) const { return editors_.value(term + QLatin1Char('.') + name); }
    /// True when no term has parameters (the panel is then empty).
    bool isEmpty() const { return editors_.isEmpty(); }

signals:
    void changed();

private:
    QWidget* makeEditor(const QString& key, const sdk::ParameterSpec& spec, QWidget* parent);

    QMap<QString, QWidget*> editors_;                  ///< by "TERM.NAME"
    std::map<std::string, std::map<std::string, double>> edited_;  ///< term → name → value set by the designer
};

}  // namespace zm::gui
