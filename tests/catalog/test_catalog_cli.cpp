// `zoomorph library index` and `zoomorph rank` as processes (the real `zoomorph`
// executable of the build): progress on stderr, text and JSON output, errors and exit codes,
// the stale-index warning, and Ctrl-C (SIGINT) leaving a consistent index that the next
// run completes.
#include "catalog/LibraryIndex.h"
#include "library/DefaultLibrary.h"
#include "shape/ShapeIO.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <filesystem>

namespace fs = std::filesystem;
using namespace zm;

namespace {

struct Run {
    int code = -1;
    QString out, err;
};

Run run(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(ZM_ZOOMORPH), args);
    if (!p.waitForFinished(300000)) return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

void exportDefaultLibrary(const QString& dir, int copies = 1) {
    for (const std::string& name : defaultLibraryNames()) {
        const Shape s = makeDefaultShape(name);
        for (int c = 0; c < copies; ++c) saveShape(s, dir.toStdString(), copies == 1 ? name : name + "-" + std::to_string(c));
    }
}

}  // namespace

class TestCatalogCli : public QObject {
    Q_OBJECT
    QTemporaryDir lib_;
    int n_ = 0;

private slots:
    void initTestCase() {
        QVERIFY(lib_.isValid());
        exportDefaultLibrary(lib_.path());
        n_ = static_cast<int>(defaultLibraryNames().size());
    }

    void indexShowsProgressAndSummary() {
        const Run r = run({"library", "index", lib_.path()});
        QCOMPARE(r.code, 0);
        for (int k = 1; k <= n_; ++k) QVERIFY2(r.err.contains(QString("[%1/%2] ").arg(k).arg(n_)), qPrintable(r.err));
        QVERIFY(r.err.contains("] chair\n"));
        QVERIFY2(r.out.startsWith("indexed "), qPrintable(r.out));
        QVERIFY(r.out.contains(QString("%1 shapes (%1 added").arg(n_)));
        QVERIFY(LibraryIndex::exists(lib_.path().toStdString()));
    }

    void indexJsonReportsNothingToDoTheSecondTime() {
        const Run r = run({"library", "index", lib_.path(), "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(j["indexed"].toInt(), n_);
        QCOMPARE(j["unchanged"].toInt(), n_);
        QCOMPARE(j["added"].toArray().size(), 0);
        QCOMPARE(j["pairsScored"].toInt(), 0);
        QCOMPARE(j["interrupted"].toBool(), false);
        QVERIFY(j["index"].toString().endsWith(".zoomorph-index.sqlite"));
    }

    void rankOneBase() {
        const Run r = run({"rank", "--library", lib_.path(), "--base", "chair", "--top", "3", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(j["query"].toObject()["name"].toString(), QString("chair"));
        const QJsonArray m = j["matches"].toArray();
        QCOMPARE(m.size(), 3);
        double last = 2;
        for (const auto& v : m) {
            const QString name = v.toObject()["name"].toString();
            QVERIFY(makeDefaultShape(name.toStdString()).annotations.role == ShapeRole::Animal);
            const double s = v.toObject()["score"].toDouble();
            QVERIFY(s <= last && s >= 0 && s <= 1);
            last = s;
        }
        QCOMPARE(j["kernel"].toObject()["walkLength"].toInt(), 3);
    }

    void rankOneAnimalAsText() {
        const Run r = run({"rank", "--library", lib_.path(), "--animal", "horse"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.startsWith("horse (animal)"));
        QVERIFY(r.out.contains("1. "));
        QVERIFY(r.out.contains("chair"));
        QVERIFY(!r.out.contains("  1. cow"));  // only bases
    }

    void rankEverything() {
        const Run r = run({"rank", "--library", lib_.path(), "--top", "2", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
        int bases = 0, animals = 0;
        for (const std::string& name : defaultLibraryNames())
            (makeDefaultShape(name).annotations.role == ShapeRole::Base ? bases : animals)++;
        QCOMPARE(j["bases"].toArray().size(), bases);
        QCOMPARE(j["animals"].toArray().size(), animals);
        for (const auto& b : j["bases"].toArray()) QCOMPARE(b.toObject()["matches"].toArray().size(), 2);
        const Run text = run({"rank", "--library", lib_.path()});
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.contains("bases → animals") && text.out.contains("animals → bases"));
    }

    void errorsHaveExitCodes() {
        Run r = run({"rank", "--library", lib_.path(), "--base", "horse"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("is an animal"), qPrintable(r.err));
        r = run({"rank", "--library", lib_.path(), "--base", "nothing"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("nothing"));
        r = run({"rank", "--library", lib_.path(), "--base", "chair", "--animal", "horse"});
        QCOMPARE(r.code, 2);
        QTemporaryDir empty;
        r = run({"rank", "--library", empty.path()});
        QCOMPARE(r.code, 3);
        QVERIFY(r.err.contains("zoomorph library index"));
        r = run({"library", "index", empty.path() + "/missing"});
        QCOMPARE(r.code, 3);
        r = run({"library", "index"});
        QCOMPARE(r.code, 2);
        r = run({"library", "index", lib_.path(), "--walk-length", "1.5"});
        QCOMPARE(r.code, 2);
    }

    void staleIndexIsReported() {
        const fs::path seg = fs::path(lib_.path().toStdString()) / "mug.seg";
        fs::last_write_time(seg, fs::last_write_time(seg) + std::chrono::seconds(5));
        Run r = run({"rank", "--library", lib_.path(), "--base", "mug"});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.err.contains("out of date for 1 shape"), qPrintable(r.err));
        r = run({"library", "index", lib_.path(), "--json"});
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["updated"].toArray().size(), 1);
        r = run({"rank", "--library", lib_.path(), "--base", "mug"});
        QVERIFY(!r.err.contains("out of date"));
    }

    void ctrlCLeavesAConsistentIndex() {
        QTemporaryDir big;
        exportDefaultLibrary(big.path(), 4);
        const int total = 4 * n_;
        QProcess p;
        p.start(QStringLiteral(ZM_ZOOMORPH), {"library", "index", big.path()});
        QVERIFY(p.waitForStarted());
        QByteArray err;
        while (!err.contains("[4/") && p.state() == QProcess::Running) {
            p.waitForReadyRead(100);
            err += p.readAllStandardError();
        }
        QVERIFY2(p.state() == QProcess::Running, "the index finished before it could be interrupted");
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 130);
        err += p.readAllStandardError();
        QVERIFY(err.contains("interrupted"));
        QVERIFY(QString::fromUtf8(p.readAllStandardOutput()).startsWith("interrupted"));
        {
            LibraryIndex index(big.path().toStdString(), LibraryIndex::Mode::ReadOnly);
            QVERIFY(index.verify().empty());
            const int done = static_cast<int>(index.shapes().size());
            QVERIFY2(done >= 4 && done < total, qPrintable(QString::number(done)));
        }
        const Run r = run({"library", "index", big.path(), "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(j["indexed"].toInt(), total);
        QVERIFY(j["unchanged"].toInt() >= 4);
        LibraryIndex index(big.path().toStdString(), LibraryIndex::Mode::ReadOnly);
        QVERIFY(index.verify().empty());
        const ScoreTable t = index.scoreTable();
        for (int i = 0; i < t.size(); ++i)
            for (int k = 0; k < t.size(); ++k) QVERIFY(!std::isnan(t.scores(i, k)));
    }
};

QTEST_APPLESS_MAIN(TestCatalogCli)
#include "test_catalog_cli.moc"
