// Bounded resources (issue 8): meshes above the face limit (io/MeshLimits.h) are refused
// while reading, with a message naming the file and the limit — from the declared count
// (OFF, PLY, binary STL) or from the faces read (OBJ, ASCII STL) — and so are files too
// large for any mesh within the limit. ZOOMORPH_MAX_FACES sets the limit (small here so
// the test is fast; the 2-million-face measurements are in docs/reliability.md).
#include "core/Error.h"
#include "io/MeshIO.h"
#include "io/MeshLimits.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace zm;

namespace {

/// An n × n grid: 2 (n-1)² faces.
TriangleMesh grid(int n) {
    TriangleMesh m;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) m.vertices.emplace_back(x, y, 0.0);
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const int a = y * n + x;
            m.faces.push_back({a, a + 1, a + n + 1});
            m.faces.push_back({a, a + n + 1, a + n});
        }
    return m;
}

struct LimitScope {
    explicit LimitScope(const char* v) { qputenv("ZOOMORPH_MAX_FACES", v); }
    ~LimitScope() { qunsetenv("ZOOMORPH_MAX_FACES"); }
};

}  // namespace

class TestMeshLimits : public QObject {
    Q_OBJECT

private slots:
    void defaultAndEnvironment();
    void refusedAboveTheLimit_data();
    void refusedAboveTheLimit();
    void fileTooLargeIsRefusedBeforeReading();
};

void TestMeshLimits::defaultAndEnvironment() {
    qunsetenv("ZOOMORPH_MAX_FACES");
    QCOMPARE(maxMeshFaces(), kDefaultMaxMeshFaces);
    {
        LimitScope s("5000");
        QCOMPARE(maxMeshFaces(), 5000LL);
    }
    for (const char* bad : {"0", "-3", "many", "12x", ""}) {
        LimitScope s(bad);
        QCOMPARE(maxMeshFaces(), kDefaultMaxMeshFaces);  // a bad value does not disable the limit
    }
}

void TestMeshLimits::refusedAboveTheLimit_data() {
    QTest::addColumn<QString>("extension");
    QTest::addColumn<bool>("binary");
    QTest::newRow("off") << "off" << false;
    QTest::newRow("ply binary") << "ply" << true;
    QTest::newRow("ply ascii") << "ply" << false;
    QTest::newRow("stl binary") << "stl" << true;
    QTest::newRow("stl ascii") << "stl" << false;
    QTest::newRow("obj") << "obj" << false;
}

void TestMeshLimits::refusedAboveTheLimit() {
    QFETCH(QString, extension);
    QFETCH(bool, binary);
    QTemporaryDir dir;
    const std::string path = dir.filePath("grid." + extension).toStdString();
    MeshWriteOptions options;
    options.binary = binary;
    writeMesh(path, grid(21), options);  // 800 faces
    {
        LimitScope s("800");
        QCOMPARE(readMesh(path).faceCount(), 800);  // at the limit: accepted
    }
    LimitScope s("799");
    try {
        readMesh(path);
        QFAIL("no exception");
    } catch (const InputError& e) {
        QCOMPARE(QString::fromUtf8(e.what()),
                 QString::fromStdString(path + ": the mesh has 800 faces, more than Zoomorph opens (799 faces; set "
                                               "ZOOMORPH_MAX_FACES to raise the limit on a machine with more memory, "
                                               "or simplify the mesh first)"));
    }
}

void TestMeshLimits::fileTooLargeIsRefusedBeforeReading() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("grid.obj").toStdString();
    writeMesh(path, grid(21), {});
    const qint64 bytes = QFileInfo(QString::fromStdString(path)).size();
    LimitScope s("10");  // 10 faces take at most 2000 bytes
    try {
        readMesh(path);
        QFAIL("no exception");
    } catch (const InputError& e) {
        QVERIFY2(QString::fromUtf8(e.what()).startsWith(QString::fromStdString(path) +
                                                         QStringLiteral(": the file has %1 bytes, more than a mesh of at most 10 faces").arg(bytes)),
                 e.what());
    }
}

QTEST_GUILESS_MAIN(TestMeshLimits)
#include "test_mesh_limits.moc"
