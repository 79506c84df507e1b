// Very large meshes (issue 8): a mesh above the face limit (ZOOMORPH_MAX_FACES, default
// io/MeshLimits.h) is refused by `zoomorph info`, `energy` and `design` — as base and as
// animal — with exit status 1 and a message naming the file and the limit; below the limit
// it goes through the proxies. The limit is lowered here so that a 20 000-face sphere
// stands for the 2–3 million-face meshes measured in docs/reliability.md.
#include "geometry/TriangleMesh.h"
#include "io/MeshIO.h"

#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

namespace {

struct Result {
    int exitCode = -1;
    QString output;
};

Result runCli(const QStringList& args, const QString& maxFaces) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("ZOOMORPH_MAX_FACES"), maxFaces);
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(QStringLiteral(ZM_CLI), args);
    Result r;
    if (!p.waitForFinished(240000)) return r;
    r.output = QString::fromUtf8(p.readAll());
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    return r;
}

/// A UV sphere with `rings` × `segments` quads split in two (caps as fans): 2·segments·(rings−1) faces.
zm::TriangleMesh sphere(int rings, int segments) {
    zm::TriangleMesh m;
    m.vertices.emplace_back(0, 1, 0);
    for (int i = 1; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
            m.vertices.emplace_back(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
        }
    m.vertices.emplace_back(0, -1, 0);
    const int last = m.vertexCount() - 1;
    for (int j = 0; j < segments; ++j) m.faces.push_back({0, 1 + (j + 1) % segments, 1 + j});
    for (int i = 0; i + 2 < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const int a = 1 + i * segments, b = a + segments, j2 = (j + 1) % segments;
            m.faces.push_back({a + j, a + j2, b + j2});
            m.faces.push_back({a + j, b + j2, b + j});
        }
    const int a = 1 + (rings - 2) * segments;
    for (int j = 0; j < segments; ++j) m.faces.push_back({last, a + j, a + (j + 1) % segments});
    return m;
}

}  // namespace

class TestLargeMeshCli : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void refusedWithFileAndLimit_data();
    void refusedWithFileAndLimit();
    void acceptedThroughProxiesBelowTheLimit();

private:
    QTemporaryDir dir_;
    QString mesh_;
};

void TestLargeMeshCli::initTestCase() {
    QVERIFY(dir_.isValid());
    mesh_ = dir_.filePath(QStringLiteral("bigsphere.ply"));
    const zm::TriangleMesh m = sphere(101, 100);
    QCOMPARE(m.faceCount(), 20000);
    zm::writeMesh(mesh_.toStdString(), m);
    // Four bands of faces as segments (the base needs a segmentation).
    QFile seg(dir_.filePath(QStringLiteral("bigsphere.seg")));
    QVERIFY(seg.open(QIODevice::WriteOnly));
    for (int f = 0; f < m.faceCount(); ++f) seg.write(QByteArray::number(f * 4 / m.faceCount()) + '\n');
}

void TestLargeMeshCli::refusedWithFileAndLimit_data() {
    QTest::addColumn<QStringList>("args");
    QTest::newRow("info") << QStringList{"info", "MESH"};
    QTest::newRow("energy, as base") << QStringList{"energy", "--base", "MESH", "--animal", "dog"};
    QTest::newRow("energy, as animal") << QStringList{"energy", "--base", "chair", "--animal", "MESH"};
    QTest::newRow("design, as base") << QStringList{"design", "--base", "MESH", "--animal", "dog", "-o", "OUT"};
    QTest::newRow("design, as animal") << QStringList{"design", "--base", "chair", "--animal", "MESH", "-o", "OUT"};
}

void TestLargeMeshCli::refusedWithFileAndLimit() {
    QFETCH(QStringList, args);
    const QString out = dir_.filePath(QStringLiteral("out.ply"));
    args.replaceInStrings(QStringLiteral("MESH"), mesh_);
    args.replaceInStrings(QStringLiteral("OUT"), out);
    const Result r = runCli(args, QStringLiteral("10000"));
    QVERIFY2(r.exitCode == 1, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.output)));
    QVERIFY2(r.output.contains(mesh_ + QStringLiteral(": the mesh has 20000 faces, more than Zoomorph opens (10000 faces; "
                                                      "set ZOOMORPH_MAX_FACES")),
             qPrintable(r.output));
    QVERIFY(!QFile::exists(out));
}

void TestLargeMeshCli::acceptedThroughProxiesBelowTheLimit() {
    const Result info = runCli({"info", mesh_}, QStringLiteral("20000"));
    QVERIFY2(info.exitCode == 0, qPrintable(info.output));
    QVERIFY2(info.output.contains(QStringLiteral("20000 faces")), qPrintable(info.output));
    const Result energy = runCli({"energy", "--base", mesh_, "--animal", "dog"}, QStringLiteral("20000"));
    QVERIFY2(energy.exitCode == 0, qPrintable(energy.output));
    QVERIFY2(energy.output.contains(QStringLiteral("total E(phi, w)")), qPrintable(energy.output));
}

QTEST_GUILESS_MAIN(TestLargeMeshCli)
#include "test_large_mesh_cli.moc"
