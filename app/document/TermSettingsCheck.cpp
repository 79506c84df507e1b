#include "document/TermSettingsCheck.h"

#include "pluginhost/TermParameters.h"

#include <QCoreApplication>
#include <QSet>

namespace zm::doc {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("zm::doc::TermSettingsCheck", text); }

QString formatDefault(const sdk::ParameterSpec& spec) {
    if (spec.type == sdk::ParameterSpec::Type::Choice) {
        const auto i = static_cast<std::size_t>(spec.defaultValue);
        if (spec.defaultValue >= 0 && i < spec.choices.size()) return QString::fromStdString(spec.choices[i]);
    }
    return QString::number(spec.defaultValue, 'g', 6);
}
}  // namespace

QStringList checkTermSettings(ProjectContents& c, const QList<DesignTerm>& terms, const QString& file) {
    QStringList out;
    const auto report = [&](const QString& path, const QString& problem) {
        out << QStringLiteral("%1: %2: %3").arg(file, path, problem);
    };
    QSet<QString> ids;
    for (auto it = c.weights.cbegin(); it != c.weights.cend(); ++it) ids.insert(it.key());
    for (auto it = c.termsEnabled.cbegin(); it != c.termsEnabled.cend(); ++it) ids.insert(it.key());
    for (auto it = c.termParameters.cbegin(); it != c.termParameters.cend(); ++it) ids.insert(it.key());
    QStringList sorted(ids.begin(), ids.end());
    sorted.sort();
    for (const QString& id : sorted)
        if (!findTerm(terms, id))
            report((c.termsEnabled.contains(id) || c.termParameters.contains(id) ? QStringLiteral("design.terms.")
                                                                                  : QStringLiteral("design.weights.")) +
                       id,
                   tr("no loaded plugin provides the energy term \"%1\": its settings are kept in the project but not used")
                       .arg(id));

    for (auto it = c.termParameters.begin(); it != c.termParameters.end();) {
        const DesignTerm* term = findTerm(terms, it.key());
        if (!term) {
            ++it;
            continue;
        }
        auto& values = it.value();
        for (auto p = values.begin(); p != values.end();) {
            const QString path = QStringLiteral("design.terms.%1.parameters.%2").arg(it.key(), p.key());
            const sdk::ParameterSpec* spec = findParameter(*term, p.key());
            if (!spec) {
                QStringList known;
                for (const sdk::ParameterSpec& s : term->parameters) known << QString::fromStdString(s.name);
                report(path, tr("the energy term \"%1\" has no parameter \"%2\" (%3): the value is kept but not used")
                                 .arg(it.key(), p.key(),
                                      known.isEmpty() ? tr("it has none") : tr("it has %1").arg(known.join(QStringLiteral(", ")))));
                ++p;
                continue;
            }
            try {
                checkParameterValue(*spec, p.value(), path.toStdString());
                ++p;
            } catch (const std::exception& e) {
                // e.what() starts with the path already.
                out << QStringLiteral("%1: %2").arg(file, QString::fromUtf8(e.what())) +
                           tr(" (ignored: the default %1 is used)").arg(formatDefault(*spec));
                p = values.erase(p);
            }
        }
        if (values.isEmpty()) it = c.termParameters.erase(it);
        else ++it;
    }
    return out;
}

}  // namespace zm::doc
