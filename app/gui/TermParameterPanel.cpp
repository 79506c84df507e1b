#include "gui/TermParameterPanel.h"

#include "document/ProjectDocument.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <climits>
#include <cmath>

namespace zm::gui {

namespace {
int clampInt(double x) { return static_cast<int>(std::max<double>(INT_MIN, std::min<double>(INT_MAX, std::round(x)))); }
}  // namespace

TermParameterPanel::TermParameterPanel(doc::ProjectDocument* document, const QList<doc::DesignTerm>& terms, QWidget* parent)
    : QWidget(parent), doc_(document), edits_(document->undoStack()) {
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    for (const doc::DesignTerm& t : terms) {
        if (t.parameters.empty()) continue;
        auto* group = new QGroupBox(t.equation.isEmpty() ? t.label : tr("%1 (%2)").arg(t.label, t.equation), this);
        group->setObjectName(QStringLiteral("termParameters_") + t.id);
        group->setToolTip(t.description);
        auto* form = new QFormLayout(group);
        for (const sdk::ParameterSpec& spec : t.parameters) {
            const QString key = t.id + QLatin1Char('.') + QString::fromStdString(spec.name);
            QWidget* editor = makeEditor(t.id, spec, group);
            editor->setObjectName(QStringLiteral("termParameter_") + key);
            editor->setToolTip(QString::fromStdString(spec.help));
            form->addRow(QString::fromStdString(spec.label.empty() ? spec.name : spec.label) + QLatin1Char(':'), editor);
            editors_.insert(key, editor);
        }
        v->addWidget(group);
    }
    connect(doc_, &doc::ProjectDocument::termParameterChanged, this, &TermParameterPanel::showValue);
    connect(doc_, &doc::ProjectDocument::contentsReset, this, &TermParameterPanel::showValues);
    showValues();
}

QWidget* TermParameterPanel::makeEditor(const QString& term, const sdk::ParameterSpec& spec, QWidget* parent) {
    using Type = sdk::ParameterSpec::Type;
    const QString name = QString::fromStdString(spec.name);
    // A designer's change goes to the document (one undoable step; a spin box's edit folds
    // into one); the editor then shows what the document holds (a refused value snaps back).
    auto set = [this, term, name](double value, const QObject* control = nullptr) {
        const bool merge = edits_.continues(control);
        if (!doc_->setTermParameter(term, name, value, merge)) showValue(term, name);
        edits_.changed(control);
    };
    switch (spec.type) {
        case Type::Boolean: {
            auto* box = new QCheckBox(parent);
            connect(box, &QCheckBox::toggled, this, [set](bool on) { set(on ? 1 : 0); });
            return box;
        }
        case Type::Choice: {
            auto* combo = new QComboBox(parent);
            for (const std::string& c : spec.choices) combo->addItem(QString::fromStdString(c));
            connect(combo, &QComboBox::currentIndexChanged, this, [set](int i) {
                if (i >= 0) set(i);
            });
            return combo;
        }
        case Type::Integer: {
            auto* spin = new QSpinBox(parent);
            spin->setRange(clampInt(spec.minimum), clampInt(spec.maximum));
            spin->setKeyboardTracking(false);
            edits_.track(spin);
            connect(spin, &QSpinBox::valueChanged, this, [set, spin](int x) { set(x, spin); });
            return spin;
        }
        case Type::Real: break;
    }
    auto* spin = new QDoubleSpinBox(parent);
    spin->setDecimals(6);
    spin->setRange(spec.minimum, spec.maximum);
    // A step of about a hundredth of the range (a power of ten), so that arrows move usefully.
    const double span = spec.maximum - spec.minimum;
    spin->setSingleStep(span > 0 ? std::pow(10.0, std::floor(std::log10(span)) - 2) : 0.01);
    spin->setKeyboardTracking(false);
    edits_.track(spin);
    connect(spin, &QDoubleSpinBox::valueChanged, this, [set, spin](double x) { set(x, spin); });
    return spin;
}

void TermParameterPanel::showValue(const QString& term, const QString& name) {
    QWidget* editor = this->editor(term, name);
    if (!editor) return;  // a parameter the loaded term does not declare: kept, not shown
    const double value = doc_->termParameter(term, name);
    if (std::isnan(value)) return;
    const QSignalBlocker block(editor);
    if (auto* box = qobject_cast<QCheckBox*>(editor)) box->setChecked(value != 0);
    else if (auto* combo = qobject_cast<QComboBox*>(editor)) combo->setCurrentIndex(clampInt(value));
    else if (auto* spin = qobject_cast<QSpinBox*>(editor)) spin->setValue(clampInt(value));
    else if (auto* dspin = qobject_cast<QDoubleSpinBox*>(editor)) dspin->setValue(value);
}

void TermParameterPanel::showValues() {
    for (auto it = editors_.cbegin(); it != editors_.cend(); ++it)
        showValue(it.key().section(QLatin1Char('.'), 0, 0), it.key().section(QLatin1Char('.'), 1, -1));
}

}  // namespace zm::gui
