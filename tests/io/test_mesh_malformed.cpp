// Malformed input: every file of tests/data/malformed must fail with the right
// exception type and a specific, one-line message naming the file. Then a mutation
// smoke test (a poor man's fuzzer, deterministic): thousands of corrupted variants of
// valid files must either load into a valid mesh or throw InputError — nothing else.
#include "IoTestMeshes.h"
#include "TestData.h"

#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/MeshIO.h"

#include <QTemporaryDir>
#include <QtTest>

#include <random>

using namespace zm;

namespace {

QString errorKind(const Error& e) {
    if (dynamic_cast<const InputError*>(&e)) return "InputError";
    if (dynamic_cast<const IoError*>(&e)) return "IoError";
    if (dynamic_cast<const UsageError*>(&e)) return "UsageError";
    return "Error";
}

std::string malformedPath(const QString& name) { return zmtest::testDataPath("malformed/" + name); }

}  // namespace

class TestMeshMalformed : public QObject {
    Q_OBJECT

private slots:
    void corpus_data();
    void corpus();
    void corpusIsComplete();
    void mutationsNeverCrash_data();
    void mutationsNeverCrash();
};

void TestMeshMalformed::corpus_data() {
    QTest::addColumn<QString>("file");  // relative to tests/data/malformed ("." is the folder)
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("message");

    auto row = [](const char* file, const char* kind, const char* message) {
        QTest::newRow(file) << QString(file) << QString(kind) << QString(message);
    };
    row("off_truncated.off", "InputError", "unexpected end of file after 4 of 6 faces");
    row("off_index_out_of_range.off", "InputError", "line 12: vertex index 40 out of range (mesh has 8 vertices)");
    row("off_nan_coordinate.off", "InputError", "line 5: vertex 2 has a non-finite coordinate");
    row("off_bad_header.off", "InputError", "line 1: bad header: expected 'OFF', found 'OFX'");
    row("off_negative_count.off", "InputError", "line 2: negative vertex count -8");
    row("off_huge_count.off", "InputError", "header declares 2000000000 vertices and 2000000000 faces, which cannot fit");
    row("off_4d_variant.off", "InputError", "unsupported OFF variant '4OFF'");
    row("off_face_with_two_corners.off", "InputError", "line 6: face 0 has 2 corners (need at least 3)");
    row("empty.off", "InputError", "file is empty");
    row("obj_index_zero.obj", "InputError", "line 5: vertex index 0 is invalid (OBJ indices start at 1)");
    row("obj_inf_coordinate.obj", "InputError", "line 2: vertex 2 has a non-finite coordinate");
    row("obj_no_faces.obj", "InputError", "file contains no faces");
    row("obj_relative_index_out_of_range.obj", "InputError", "line 4: vertex index -4 out of range (3 vertices defined so far)");
    row("ply_binary_truncated.ply", "InputError", "face 0 of 1: unexpected end of data");
    row("ply_no_face_element.ply", "InputError", "header has no 'face' element");
    row("ply_unknown_type.ply", "InputError", "line 6: unknown property type 'quad'");
    row("ply_index_out_of_range.ply", "InputError", "line 13: face 0 of 1: vertex index 9 out of range (mesh has 3 vertices)");
    row("ply_huge_count.ply", "InputError", "line 3: header declares 4000000000 'vertex' elements, which cannot fit in the 40 bytes of data");
    row("ply_missing_end_header.ply", "InputError", "header has no 'end_header' line");
    row("stl_binary_wrong_size.stl", "InputError", "binary STL declares 12 triangles, which need 684 bytes, but the file has 184 bytes");
    row("stl_ascii_truncated.stl", "InputError", "line 5: unexpected end of file, expected 'vertex' or 'endloop'");
    row("stl_tiny.stl", "InputError", "file is too small for a binary STL (10 bytes)");
    row("garbage.glb", "InputError", "cannot import GLB");
    row("garbage.gltf", "InputError", "cannot import glTF");
    // Other formats with a glTF extension: assimp must not fall back to its other
    // importers (an OFF or STL file named .gltf/.glb used to load; found by fuzz_gltf).
    row("gltf_is_off.gltf", "InputError", "cannot import glTF: not a valid glTF 2.0 file");
    row("glb_is_stl.glb", "InputError", "cannot import GLB: not a valid glTF 2.0 file");
    // A 4 GB first chunk in a 49-byte file: assimp would allocate it (found by fuzz_gltf).
    row("glb_huge_chunk.glb", "InputError", "the header declares 49 bytes with a first chunk of 4294967280, but the file has 49 bytes");
    row("unknown_extension.xyz", "UsageError", "unsupported mesh file extension");
    row(".", "IoError", "is a directory, not a file");
    row("does_not_exist.off", "IoError", "file does not exist");
}

void TestMeshMalformed::corpus() {
    QFETCH(QString, file);
    QFETCH(QString, kind);
    QFETCH(QString, message);
    const std::string path = malformedPath(file);
    try {
        readMesh(path);
        QFAIL("no exception");
    } catch (const Error& e) {
        const QString what = QString::fromUtf8(e.what());
        QCOMPARE(errorKind(e), kind);
        QVERIFY2(what.contains(message), qPrintable(what));
        QVERIFY2(what.startsWith(QString::fromStdString(path) + ": "), qPrintable(what));
        QCOMPARE(QString::fromStdString(e.file()), QString::fromStdString(path));
        QVERIFY2(!what.contains('\n'), qPrintable(what));
        QVERIFY2(e.problem().size() > 0 && !(e.problem()[0] >= 'A' && e.problem()[0] <= 'Z'), qPrintable(what));
    }
    // Reading from memory gives the same message (except for file-system problems).
    if (kind == "InputError") {
        try {
            const auto format = formatFromPath(path);
            QVERIFY(format.has_value());
            readMeshFromMemory(readFileToString(path), *format, "memory-name");
            QFAIL("no exception from memory");
        } catch (const InputError& e) {
            QCOMPARE(QString::fromStdString(e.file()), QString("memory-name"));
            if (!file.endsWith(".glb") && !file.endsWith(".gltf"))
                QVERIFY2(QString::fromUtf8(e.what()).contains(message), e.what());
        }
    }
}

void TestMeshMalformed::corpusIsComplete() {
    // Every file in the corpus has a row above (a new file without a row is a mistake).
    const QStringList files = QDir(QString::fromStdString(malformedPath("."))).entryList(QDir::Files);
    QVERIFY(files.size() >= 15);
    const QStringList known = {"off_truncated.off", "off_index_out_of_range.off", "off_nan_coordinate.off",
                               "off_bad_header.off", "off_negative_count.off", "off_huge_count.off",
                               "off_4d_variant.off", "off_face_with_two_corners.off", "empty.off",
                               "obj_index_zero.obj", "obj_inf_coordinate.obj", "obj_no_faces.obj",
                               "obj_relative_index_out_of_range.obj", "ply_binary_truncated.ply",
                               "ply_no_face_element.ply", "ply_unknown_type.ply", "ply_index_out_of_range.ply",
                               "ply_huge_count.ply", "ply_missing_end_header.ply", "stl_binary_wrong_size.stl",
                               "stl_ascii_truncated.stl", "stl_tiny.stl", "garbage.glb", "garbage.gltf",
                               "gltf_is_off.gltf", "glb_is_stl.glb", "glb_huge_chunk.glb",
                               "unknown_extension.xyz"};
    for (const QString& f : files) QVERIFY2(known.contains(f), qPrintable(f));
}

void TestMeshMalformed::mutationsNeverCrash_data() {
    QTest::addColumn<QString>("extension");
    QTest::addColumn<bool>("binary");
    QTest::newRow("off") << "off" << false;
    QTest::newRow("obj") << "obj" << false;
    QTest::newRow("ply ascii") << "ply" << false;
    QTest::newRow("ply binary") << "ply" << true;
    QTest::newRow("stl ascii") << "stl" << false;
    QTest::newRow("stl binary") << "stl" << true;
}

void TestMeshMalformed::mutationsNeverCrash() {
    QFETCH(QString, extension);
    QFETCH(bool, binary);
    QTemporaryDir dir;
    const std::string path = dir.filePath("seed." + extension).toStdString();
    writeMesh(path, zmtest::unitCube(), MeshWriteOptions{binary});
    const std::string seed = readFileToString(path);
    const MeshFormat format = *formatFromPath(path);

    std::mt19937 rng(12345);  // fixed: failures must be reproducible
    const char interesting[] = {'0', '9', '-', '.', 'e', ' ', '\n', '/', '#', '\0', '\xff', 'n'};
    int parsed = 0, rejected = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::string bytes = seed;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits && !bytes.empty(); ++e) {
            const std::size_t at = rng() % bytes.size();
            switch (rng() % 6) {
                case 0: bytes[at] = static_cast<char>(bytes[at] ^ (1 << (rng() % 8))); break;
                case 1: bytes[at] = interesting[rng() % sizeof interesting]; break;
                case 2: bytes.erase(at, 1 + rng() % 8); break;
                case 3: bytes.insert(at, 1 + rng() % 4, interesting[rng() % sizeof interesting]); break;
                case 4: bytes.resize(at); break;
                case 5: bytes.insert(at, bytes.substr(rng() % bytes.size(), 1 + rng() % 16)); break;
            }
        }
        try {
            const TriangleMesh m = readMeshFromMemory(bytes, format, "mutant");
            QVERIFY(!m.faces.empty());
            for (const Vec3& v : m.vertices) QVERIFY(v.allFinite());
            for (const Tri& t : m.faces)
                for (int k = 0; k < 3; ++k) QVERIFY(t[k] >= 0 && t[k] < m.vertexCount());
            ++parsed;
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find('\n') == std::string::npos, e.what());
            ++rejected;
        }
    }
    qInfo("%s: %d mutants parsed, %d rejected", qPrintable(extension), parsed, rejected);
    QVERIFY(rejected > 0);
}

QTEST_GUILESS_MAIN(TestMeshMalformed)
#include "test_mesh_malformed.moc"
