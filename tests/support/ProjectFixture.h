#pragma once
// Deterministic project contents for the saving and parsing tests (tests/document
// test_kill_while_saving, test_save_faults, the fuzz target tests/fuzz/fuzz_project and
// the seed generator): default-library shapes replaced by a small segmented cube (no
// library generation, so helpers start in milliseconds), optionally with a design result
// whose mesh makes the file a few MB.
#include "core/Error.h"
#include "document/ProjectFile.h"

#include <cmath>

namespace zm::testfixture {

/// Grid side of the design result zm_save_helper saves: about 2.6 MB of project file.
inline constexpr int kSaveGridSide = 200;

/// A closed unit cube, 12 faces in two named segments.
inline zm::Shape cube() {
    zm::Shape s;
    s.name = "cube";
    s.mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    s.mesh.faces = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                    {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
    s.faceSegments = {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1};
    s.annotations.segments[0].name = "bottom";
    s.annotations.segments[1].name = "top";
    return s;
}

/// Resolves every default-library name to the cube; refuses files.
inline zm::doc::ShapeResolver cubeResolver() {
    return [](const zm::doc::ShapeSource& source) -> zm::Shape {
        if (!source.isLibrary()) throw zm::IoError(source.path.toStdString(), "the test resolver opens no files");
        if (source.name.isEmpty()) throw zm::InputError("test", "empty library name");
        zm::Shape s = cube();
        s.name = source.name.toStdString();
        return s;
    };
}

/// A project with a base and an animal cube; with `gridSide` > 1 a design result whose mesh
/// is a gridSide² wavy grid (gridSide 200: about 2.6 MB of project file). `variant`
/// changes the weights, the seed and the mesh, so two variants never serialise alike.
inline zm::doc::ProjectContents project(int variant, int gridSide = 0) {
    zm::doc::ProjectContents c;
    const char* names[2] = {"chair", "dog"};
    for (int i = 0; i < 2; ++i) {
        zm::doc::ProjectShape p;
        p.id = QStringLiteral("s%1").arg(i + 1);
        p.source = zm::doc::ShapeSource::library(QString::fromLatin1(names[i]));
        zm::Shape s = cube();
        s.name = names[i];
        s.annotations.role = i == 0 ? zm::ShapeRole::Base : zm::ShapeRole::Animal;
        p.shape = std::make_shared<zm::Shape>(std::move(s));
        c.shapes.push_back(std::move(p));
    }
    c.baseId = QStringLiteral("s1");
    c.animalId = QStringLiteral("s2");
    c.weights.insert(QStringLiteral("registration"), 1.0 + variant);
    if (gridSide > 1) {
        auto r = std::make_shared<zm::doc::DesignResult>();
        r->baseId = c.baseId;
        r->animalId = c.animalId;
        r->baseName = QStringLiteral("chair");
        r->animalName = QStringLiteral("dog");
        r->seed = static_cast<std::uint64_t>(variant + 1);
        r->searchedEnergy = 2.5 + variant;
        r->refinedEnergy = 1.5 + variant;
        r->history = {3.0, 2.0, 1.5 + variant};
        r->voxelSize = 0.01;
        r->configuration = QStringLiteral("{}");
        const int n = gridSide;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                r->mesh.vertices.emplace_back(x / double(n), y / double(n), 0.05 * std::sin(x * 0.1 + y * 0.07 + variant));
        for (int y = 0; y + 1 < n; ++y)
            for (int x = 0; x + 1 < n; ++x) {
                const int a = y * n + x;
                r->mesh.faces.push_back({a, a + 1, a + n + 1});
                r->mesh.faces.push_back({a, a + n + 1, a + n});
            }
        c.result = r;
    }
    return c;
}

}  // namespace zm::testfixture
