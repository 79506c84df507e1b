#include "document/DesignTerms.h"

#include "energy/EnergyEvaluator.h"

#include <QCoreApplication>

namespace zm::doc {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("zm::doc::DesignTerms", text); }
}  // namespace

QList<DesignTerm> designTerms() {
    QList<DesignTerm> terms;
    for (const std::string& id : designEnergyTerms()) {
        const QString q = QString::fromStdString(id);
        DesignTerm t{q, q, {}};
        if (q == QLatin1String("animal-deformation")) {
            t.label = tr("Animal deformation");
            t.description = tr("How far the animal is bent away from its rest shape (E_df^a, Eq. 3)");
        } else if (q == QLatin1String("base-deformation")) {
            t.label = tr("Base deformation");
            t.description = tr("How much the base is scaled away from its design (E_df^b, Eq. 4)");
        } else if (q == QLatin1String("registration")) {
            t.label = tr("Registration");
            t.description = tr("How well the animal's surface follows the base's functional zones (E_reg, Eq. 5)");
        } else if (q == QLatin1String("visual-salience")) {
            t.label = tr("Visual salience");
            t.description = tr("How much of the animal's salient parts stays visible (E_vs, Eq. 6)");
        } else if (q == QLatin1String("gash")) {
            t.label = tr("Gash");
            t.description = tr("Penalty for cuts through the animal where base parts leave it (E_gash, Eq. 7)");
        } else if (q == QLatin1String("attachment")) {
            t.label = tr("Attachment");
            t.description = tr("Keeps the animal attached to the base so the merged object is one piece, and shown rather than buried in the base");
        } else if (q == QLatin1String("coincidence")) {
            t.label = tr("Coincidence");
            t.description = tr("Rewards the animal's parts lying on the base's parts (the implicit correspondence of Section 7.1)");
        } else if (q == QLatin1String("standing")) {
            t.label = tr("Standing");
            t.description = tr("Keeps the merged object's centre of mass well inside what it rests on, so that it does not tip over");
        }
        terms.append(t);
    }
    return terms;
}

QString termLabel(const QString& id) {
    for (const DesignTerm& t : designTerms())
        if (t.id == id) return t.label;
    return id;
}

}  // namespace zm::doc
