#pragma once
// What the batch tests that run the real `zoomorph` share: the small design budgets, a
// process runner, and the checks of a finished pair (manifest record, watertight mesh).
#include "batch/BatchManifest.h"
#include "geometry/MeshTopology.h"
#include "io/MeshIO.h"

#include <QProcess>
#include <QtTest>

#include <filesystem>
#include <fstream>

namespace zm::batchtest {

/// Small budgets: a pair designs in seconds, and still searches, refines and merges.
inline QStringList smallBudget() {
    return {"--", "--search-nodes", "24", "--generations", "3", "--proxy-faces", "600"};
}

struct Run {
    int code = -1;
    QString err;
};

inline Run run(const QString& program, const QStringList& args, int timeoutMs = 900000) {
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return {-3, "timed out: " + QString::fromUtf8(p.readAllStandardError())};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, QString::fromUtf8(p.readAllStandardError())};
}

inline void writeText(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p);
    out << text;
}

/// A done record whose mesh is closed and manifold (every piece watertight) and whose
/// report and picture are there.
inline void checkDonePair(const std::string& outDir, const PairRecord& r) {
    namespace fs = std::filesystem;
    QVERIFY2(r.status == PairRecord::Status::Done, (r.pair.name() + ": " + toString(r.status) + " " + r.error).c_str());
    const TriangleMesh mesh = readMesh((fs::path(outDir) / r.mesh).string());
    const TopologyReport t = analyzeTopology(mesh);
    QVERIFY2(t.closed(), (r.mesh + " has boundary edges").c_str());
    QVERIFY2(t.manifold(), (r.mesh + " is not manifold").c_str());
    QVERIFY(mesh.signedVolume() > 0);
    QCOMPARE(r.faces, mesh.faceCount());
    QVERIFY(r.quality.closed && r.quality.manifold);
    QVERIFY(std::isfinite(r.energy));
    QVERIFY(!r.terms.empty());
    QVERIFY(fs::file_size(fs::path(outDir) / r.picture) > 1000);
    QVERIFY(fs::file_size(fs::path(outDir) / r.report) > 1000);
}

}  // namespace zm::batchtest
