// libFuzzer target: the project file (.zoomorph, app/document/ProjectFile.cpp, parseProject).
// Shapes are resolved without the default library or the file system
// (tests/support/ProjectFixture.h): every library name yields the same small segmented
// cube (so "faceSegments" and "faceOverrides" of the seeds apply), every mesh file is
// refused (an IoError the parser must turn into an InputError naming the JSON path). A parsed project must keep its invariants, serialise,
// parse back and serialise to the same bytes again.
#include "FuzzSupport.h"
#include "ProjectFixture.h"
#include "document/ProjectFile.h"

#include <QCoreApplication>
#include <QSet>

namespace {

void checkContents(const zm::doc::ProjectContents& c) {
    QSet<QString> ids;
    for (const zm::doc::ProjectShape& p : c.shapes) {
        if (p.id.isEmpty() || ids.contains(p.id)) zm::fuzz::fail("empty or repeated shape id returned");
        ids.insert(p.id);
        if (!p.shape) zm::fuzz::fail("shape without data returned");
        if (!p.shape->faceSegments.empty() && p.shape->faceSegments.size() != p.shape->mesh.faces.size())
            zm::fuzz::fail("faceSegments do not match the faces");
    }
    if ((!c.baseId.isEmpty() && !ids.contains(c.baseId)) || (!c.animalId.isEmpty() && !ids.contains(c.animalId)))
        zm::fuzz::fail("base or animal names no shape");
    if (c.result && !c.result->mesh.faces.empty()) zm::fuzz::checkMesh(c.result->mesh);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    static QCoreApplication app(*argc, *argv);  // translations and QDir need an instance
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const auto resolver = zm::testfixture::cubeResolver();
    zm::doc::ProjectContents c;
    if (!zm::fuzz::expectParsedOrInputError([&] { c = zm::doc::parseProject(bytes, QStringLiteral("fuzz.zoomorph"), resolver); }))
        return 0;
    checkContents(c);
    QByteArray once, twice;
    zm::doc::ProjectContents again;
    try {
        once = zm::doc::serializeProject(c, QString());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz: cannot serialise a parsed project: %s\n", e.what());
        std::abort();
    }
    if (!zm::fuzz::expectParsedOrInputError([&] { again = zm::doc::parseProject(once, QStringLiteral("again.zoomorph"), resolver); }))
        zm::fuzz::fail("serialised project does not parse back");
    twice = zm::doc::serializeProject(again, QString());
    if (once != twice) zm::fuzz::fail("project changes on a second round trip");
    return 0;
}
