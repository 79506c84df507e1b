// zm_save_helper: a process that saves a project so that test_kill_while_saving can kill it.
//
//   zm_save_helper PATH VARIANT [--exit-at-step K]   one save of fixture VARIANT (0/1) to PATH;
//                                                    prints "steps N" (the atomic writer's
//                                                    steps) or _exits at step K (status 86)
//   zm_save_helper PATH --loop                       saves variants 1, 0, 1, ... until killed
//   zm_save_helper DIR --seeds                       writes the seed corpus of tests/fuzz/fuzz_project
//                                                    (projects as the app saves them, and truncations)
// The project is tests/support/ProjectFixture.h's, with a design result of a few MB.
#include "ProjectFixture.h"

#include "io/AtomicFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>

#include <cstdio>
#include <cstring>
#include <limits>

namespace {

void writeSeed(const QString& dir, const QString& name, const QByteArray& bytes) {
    QFile f(QDir(dir).filePath(name));
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size()) throw zm::IoError(f.fileName().toStdString(), "cannot write");
}

/// Seeds for fuzz_project: every section of the format at least once, small enough for
/// libFuzzer's -max_len (16 KiB), plus truncations of the richest one.
void writeSeeds(const QString& dir) {
    QDir().mkpath(dir);
    using zm::testfixture::project;
    zm::doc::ProjectContents plain = project(0);
    writeSeed(dir, QStringLiteral("two_shapes.zoomorph"), zm::doc::serializeProject(plain, QString()));

    zm::doc::ProjectContents edited = project(1, 3);
    zm::Shape& s = *edited.shapes[0].shape;
    s.annotations.segments[0].vdr = zm::VdrLabel{zm::VdrLabel::Zone::Restricted, 0.25};
    s.annotations.segments[1].salient = true;
    s.annotations.faceOverrides[3].salient = false;
    s.annotations.faceOverrides[5].vdr = zm::VdrLabel{zm::VdrLabel::Zone::Free, std::numeric_limits<double>::infinity()};
    s.faceSegments[4] = 1;
    edited.shapes[0].segmentationEdited = true;
    edited.weights.insert(QStringLiteral("gash"), 0.0);
    auto result = std::make_shared<zm::doc::DesignResult>(*edited.result);
    result->origin = QStringLiteral("refine");
    result->pins = {{2, zm::Vec3(0.1, 0.2, 0.3)}};
    result->removals = {QStringLiteral("segment 1: removed")};
    zm::doc::AnimalReport second;
    second.id = QStringLiteral("s2");
    second.name = QStringLiteral("dog");
    second.searchedEnergy = 2.0;
    second.refinedEnergy = std::numeric_limits<double>::infinity();
    second.generations = 3;
    second.correspondence = QStringLiteral("torso→seat");
    second.configuration = QStringLiteral("{\"animalHandles\": []}");
    result->animals = {second, second};
    edited.result = result;
    const QByteArray rich = zm::doc::serializeProject(edited, QString());
    writeSeed(dir, QStringLiteral("edited_with_result.zoomorph"), rich);

    zm::doc::RecoveryInfo recovery{QStringLiteral("/home/designer/chair-dog.zoomorph"), QDateTime::fromSecsSinceEpoch(1765000000, Qt::UTC)};
    zm::doc::ProjectContents none;
    writeSeed(dir, QStringLiteral("empty_recovery.zoomorph"), zm::doc::serializeProject(none, QString(), &recovery));
    zm::doc::ProjectContents file = project(0);
    file.shapes[1].source = zm::doc::ShapeSource::file(QStringLiteral("/data/meshes/dog.off"));
    writeSeed(dir, QStringLiteral("file_source.zoomorph"), zm::doc::serializeProject(file, QStringLiteral("/data/p.zoomorph")));
    for (int k = 1; k <= 7; ++k)
        writeSeed(dir, QStringLiteral("truncated_%1of8.zoomorph").arg(k), rich.left(rich.size() * k / 8));
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    if (argc < 3) {
        std::fprintf(stderr, "usage: zm_save_helper PATH VARIANT [--exit-at-step K] | PATH --loop | DIR --seeds\n");
        return 2;
    }
    const QString path = QString::fromLocal8Bit(argv[1]);
    try {
        if (std::strcmp(argv[2], "--seeds") == 0) {
            writeSeeds(path);
            return 0;
        }
        if (std::strcmp(argv[2], "--loop") == 0) {
            const zm::doc::ProjectContents variants[2] = {zm::testfixture::project(0, zm::testfixture::kSaveGridSide),
                                                          zm::testfixture::project(1, zm::testfixture::kSaveGridSide)};
            std::printf("ready\n");
            std::fflush(stdout);
            for (unsigned i = 1;; ++i) zm::doc::saveProject(variants[i % 2], path);
        }
        const int variant = std::atoi(argv[2]);
        zm::AtomicWriteFault fault;
        if (argc >= 5 && std::strcmp(argv[3], "--exit-at-step") == 0) fault.exitAtStep = std::atol(argv[4]);
        const zm::doc::ProjectContents contents = zm::testfixture::project(variant, zm::testfixture::kSaveGridSide);
        zm::setAtomicWriteFaultForTesting(fault);
        zm::doc::saveProject(contents, path);
        std::printf("steps %ld\n", zm::atomicWriteStepsCounted());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "zm_save_helper: %s\n", e.what());
        return 1;
    }
}
