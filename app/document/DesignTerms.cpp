#include "document/DesignTerms.h"

#include "pluginhost/PluginHost.h"

#include <QCoreApplication>

#include <memory>
#include <optional>

namespace zm::doc {

namespace {
/// Manifest text through the catalogue (context zm::doc::DesignTerms): a translator may add
/// the built-in plugins' labels and descriptions; other text stays as the plugin wrote it.
QString tr(const std::string& text) {
    return QCoreApplication::translate("zm::doc::DesignTerms", text.c_str());
}

std::optional<QList<DesignTerm>>& catalogue() {
    static std::optional<QList<DesignTerm>> terms;
    return terms;
}
}  // namespace

QList<DesignTerm> designTermsOf(const PluginHost& host) {
    QList<DesignTerm> terms;
    for (const EnergyTermInfo& info : host.energyTerms()) {
        DesignTerm t;
        t.id = QString::fromStdString(info.id);
        t.label = tr(info.label);
        t.equation = QString::fromStdString(info.description.equation);
        t.description = tr(info.description.description);
        t.defaultOn = info.description.defaultOn;
        t.baseRegulariser = info.baseRegulariser;
        t.parameters = info.parameters;
        terms.append(t);
    }
    return terms;
}

void setDesignTerms(const QList<DesignTerm>& terms) { catalogue() = terms; }

QList<DesignTerm> designTerms() {
    if (!catalogue()) {
        PluginHost host;
        host.loadFrom(PluginHost::defaultSearchPaths(PluginHost::executableDir()));
        catalogue() = designTermsOf(host);
    }
    return *catalogue();
}

QStringList defaultTermIds() {
    QStringList ids;
    for (const DesignTerm& t : designTerms())
        if (t.defaultOn) ids << t.id;
    return ids;
}

const DesignTerm* findTerm(const QList<DesignTerm>& terms, const QString& id) {
    for (const DesignTerm& t : terms)
        if (t.id == id) return &t;
    return nullptr;
}

const sdk::ParameterSpec* findParameter(const DesignTerm& term, const QString& name) {
    for (const sdk::ParameterSpec& p : term.parameters)
        if (QString::fromStdString(p.name) == name) return &p;
    return nullptr;
}

QString termLabel(const QString& id) {
    for (const DesignTerm& t : designTerms())
        if (t.id == id) return t.label;
    return id;
}

}  // namespace zm::doc
