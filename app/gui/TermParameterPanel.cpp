#include "gui/TermParameterPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QSpinBox>
#include <QVBoxLayout>

#include <climits>
#include <cmath>

namespace zm::gui {

TermParameterPanel::TermParameterPanel(const QList<doc::DesignTerm>& terms, QWidget* parent) : QWidget(parent) {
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
            QWidget* editor = makeEditor(key, spec, group);
            editor->setObjectName(QStringLiteral("termParameter_") + key);
            editor->setToolTip(QString::fromStdString(spec.help));
            form->addRow(QString::fromStdString(spec.label.empty() ? spec.name : spec.label) + QLatin1Char(':'), editor);
            editors_.insert(key, editor);
        }
        v->addWidget(group);
    }
}

QWidget* TermParameterPanel::makeEditor(const QString& key, const sdk::ParameterSpec& spec, QWidget* parent) {
    using Type = sdk::ParameterSpec::Type;
    const std::string term = key.section(QLatin1Char('.'), 0, 0).toStdString();
    const std::string name = spec.name;
    auto set = [this, term, name](double value) {
        edited_[term][name] = value;
        emit changed();
    };
    switch (spec.type) {
        case Type::Boolean: {
            auto* box = new QCheckBox(parent);
            box->setChecked(spec.defaultValue != 0);
            connect(box, &QCheckBox::toggled, this, [set](bool on) { set(on ? 1 : 0); });
            return box;
        }
        case Type::Choice: {
            auto* combo = new QComboBox(parent);
            for (const std::string& c : spec.choices) combo->addItem(QString::fromStdString(c));
            combo->setCurrentIndex(static_cast<int>(std::lround(spec.defaultValue)));
            connect(combo, &QComboBox::currentIndexChanged, this, [set](int i) { set(i); });
            return combo;
        }
        case Type::Integer: {
            auto* spin = new QSpinBox(parent);
            auto clampInt = [](double x) { return static_cast<int>(std::max<double>(INT_MIN, std::min<double>(INT_MAX, x))); };
            spin->setRange(clampInt(spec.minimum), clampInt(spec.maximum));
            spin->setValue(clampInt(spec.defaultValue));
            spin->setKeyboardTracking(false);
            connect(spin, &QSpinBox::valueChanged, this, [set](int x) { set(x); });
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
    spin->setValue(spec.defaultValue);
    spin->setKeyboardTracking(false);
    connect(spin, &QDoubleSpinBox::valueChanged, this, [set](double x) { set(x); });
    return spin;
}

TermParameters TermParameterPanel::values(const QStringList& terms) const {
    TermParameters out;
    for (const QString& t : terms)
        if (auto it = edited_.find(t.toStdString()); it != edited_.end()) out[it->first] = it->second;
    return out;
}

}  // namespace zm::gui
