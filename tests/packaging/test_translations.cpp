// The workstation's translation catalogues (translations/*.ts -> .qm): they load with
// QTranslator, translate real UI strings, every message in them is finished, and they
// cover the strings the GUI sources pass through tr() today (lupdate on the sources).
#include <QtTest>

#include <QProcess>
#include <QTemporaryDir>
#include <QTranslator>
#include <QXmlStreamReader>

namespace {

struct Catalogue {
    int messages = 0, finished = 0;
    QStringList unfinished;
};

Catalogue readTs(const QString& path) {
    Catalogue c;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return c;
    QXmlStreamReader xml(&f);
    QString source;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement()) continue;
        if (xml.name() == QLatin1String("source")) source = xml.readElementText();
        if (xml.name() == QLatin1String("translation")) {
            const QString type = xml.attributes().value(QLatin1String("type")).toString();
            if (type == QLatin1String("vanished") || type == QLatin1String("obsolete")) continue;
            ++c.messages;
            if (type.isEmpty()) ++c.finished;
            else c.unfinished << source;
        }
    }
    return c;
}

}  // namespace

class TestTranslations : public QObject {
    Q_OBJECT
private slots:
    void catalogues_data() {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QString>("file");      // MainWindow "&File"
        QTest::addColumn<QString>("cancelled"); // DesignDock "Design cancelled."
        QTest::newRow("de") << "de" << "&Datei" << "Entwurf abgebrochen.";
        QTest::newRow("zh_CN") << "zh_CN" << QStringLiteral("文件(&F)") << QStringLiteral("设计已取消。");
    }

    void catalogues() {
        QFETCH(QString, language);
        QFETCH(QString, file);
        QFETCH(QString, cancelled);
        QTranslator t;
        QVERIFY2(t.load(QStringLiteral("zoomorph_") + language, QStringLiteral(ZM_TRANSLATIONS_DIR)),
                 qPrintable(QStringLiteral("no zoomorph_%1.qm in %2").arg(language, ZM_TRANSLATIONS_DIR)));
        QCOMPARE(t.language(), language);
        QCOMPARE(t.translate("MainWindow", "&File"), file);
        QCOMPARE(t.translate("DesignDock", "Design cancelled."), cancelled);
        // Plural forms: German has two, Chinese one.
        const QString shapes = t.translate("LibraryDock", "%n shape(s)", nullptr, 3);
        QVERIFY2(!shapes.isEmpty() && shapes.contains(QLatin1String("%n")), qPrintable(shapes));

        const Catalogue c = readTs(QStringLiteral(ZM_TS_DIR "/zoomorph_%1.ts").arg(language));
        QVERIFY(c.messages > 300);
        QVERIFY2(c.unfinished.isEmpty(), qPrintable(c.unfinished.join(QLatin1String(" | "))));
    }

    void coverTheSources_data() { catalogues_data(); }

    void coverTheSources() {
        // lupdate merges the strings of today's sources into a copy of the catalogue; new
        // strings come out "unfinished". Up to 10 % may lag behind the GUI (printed), more fails.
        if (QStringLiteral(ZM_LUPDATE).isEmpty()) QSKIP("lupdate not found (qt6-l10n-tools)");
        QFETCH(QString, language);
        QTemporaryDir dir;
        const QString ts = dir.filePath(QStringLiteral("zoomorph_%1.ts").arg(language));
        QVERIFY(QFile::copy(QStringLiteral(ZM_TS_DIR "/zoomorph_%1.ts").arg(language), ts));
        QFile::setPermissions(ts, QFile::ReadOwner | QFile::WriteOwner);
        QProcess lupdate;
        const QString root = QStringLiteral(ZM_SOURCE_ROOT);
        lupdate.start(QStringLiteral(ZM_LUPDATE),
                      {QStringLiteral("-silent"), QStringLiteral("-locations"), QStringLiteral("none"),
                       root + QStringLiteral("/app/gui"), root + QStringLiteral("/app/document"),
                       root + QStringLiteral("/app/render"), QStringLiteral("-ts"), ts});
        QVERIFY(lupdate.waitForFinished(120000));
        QCOMPARE(lupdate.exitCode(), 0);
        const Catalogue c = readTs(ts);
        QVERIFY(c.messages > 0);
        const double coverage = double(c.finished) / c.messages;
        qInfo("%s: %d of %d UI strings translated (%.1f %%)", qPrintable(language), c.finished, c.messages,
              100 * coverage);
        for (const QString& s : c.unfinished) qInfo("  not translated yet: %s", qPrintable(s));
        QVERIFY2(coverage >= 0.9, "run lupdate (translations/README.md) and translate the new strings");
    }
};

QTEST_APPLESS_MAIN(TestTranslations)
#include "test_translations.moc"
