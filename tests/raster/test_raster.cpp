// Tests of the software renderer: PNG encoder (checked by Qt's independent decoder),
// coverage and fill rule, near-plane clipping, depth, determinism, pictures.
#include "TestMeshes.h"

#include "raster/Camera.h"
#include "raster/Downsample.h"
#include "raster/Image.h"
#include "raster/Palette.h"
#include "raster/Rasterizer.h"
#include "raster/ShapeRenderer.h"
#include "raster/ViewPreset.h"

#include "core/Error.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <numbers>
#include <optional>
#include <set>

using zm::Vec3;

namespace {

// A deterministic image with every channel varying, including alpha.
zm::Image patternImage(int w, int h) {
    zm::Image img(w, h);
    std::uint32_t s = 12345;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            s = s * 1664525u + 1013904223u;
            img.setPixel(x, y, zm::Rgba{static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 11),
                                        static_cast<std::uint8_t>(s >> 24),
                                        static_cast<std::uint8_t>(x < w / 2 ? 255 : (s >> 16))});
        }
    return img;
}

zm::Camera orthoCamera(const Vec3& eye, const Vec3& target, double height) {
    zm::Camera c = zm::Camera::lookAt(eye, target, Vec3(0, 1, 0), zm::Projection::Orthographic);
    c.orthoHeight = height;
    return c;
}

std::set<std::int32_t> idSet(const zm::FrameBuffer& f) {
    const std::vector<std::int32_t> v = f.visibleIds();
    return {v.begin(), v.end()};
}

// Ray from the eye at the origin (looking along -z, up +y, fov 90) through screen
// point (sx, sy) of a size x size image; returns its depth on triangle abc when it
// hits it at depth >= zNear.
std::optional<double> rayDepth(double sx, double sy, int size, const Vec3& a, const Vec3& b,
                               const Vec3& c, double zNear) {
    const double half = 0.5 * size;
    const Vec3 dir((sx - half) / half, -(sy - half) / half, -1.0);  // depth 1 per unit
    const Vec3 n = (b - a).cross(c - a);
    const double denom = n.dot(dir);
    if (std::abs(denom) < 1e-15) return std::nullopt;
    const double z = n.dot(a) / denom;
    if (!(z >= zNear)) return std::nullopt;
    const Vec3 p = z * dir;
    // Inside test by the signs of the sub-triangle normals.
    const double s0 = n.dot((b - a).cross(p - a)), s1 = n.dot((c - b).cross(p - b)),
                 s2 = n.dot((a - c).cross(p - c));
    if (s0 >= 0 && s1 >= 0 && s2 >= 0) return z;
    return std::nullopt;
}

// Compare a rendered triangle with ray casting. A pixel whose centre is within
// 0.05 px of the border may go either way; any other disagreement is counted.
int regionMismatches(const zm::FrameBuffer& f, const Vec3& a, const Vec3& b, const Vec3& c,
                     double zNear, int* covered) {
    int bad = 0;
    *covered = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            int hits = 0;
            const double e = 0.05;
            for (double dx : {-e, e})
                for (double dy : {-e, e})
                    hits += rayDepth(x + 0.5 + dx, y + 0.5 + dy, f.width, a, b, c, zNear) ? 1 : 0;
            const bool drawn = f.idAt(x, y) != zm::kBackgroundId;
            *covered += drawn ? 1 : 0;
            if ((drawn && hits == 0) || (!drawn && hits == 4)) ++bad;
            if (drawn && hits == 4) {
                const double z = *rayDepth(x + 0.5, y + 0.5, f.width, a, b, c, zNear);
                if (std::abs(f.depthAt(x, y) - z) > 1e-3 * z) ++bad;
            }
        }
    return bad;
}

zm::Shape segmentedSphere() {
    zm::Shape s;
    s.name = "sphere";
    s.mesh = zmtest::makeUvSphere(Vec3(0.2, 0.1, -0.3), 1.0, 48, 24);
    s.faceSegments.resize(s.mesh.faces.size());
    for (int f = 0; f < s.mesh.faceCount(); ++f)
        s.faceSegments[f] = s.mesh.faceCentroid(f).x() > 0.2 ? 3 : 7;
    s.annotations.segments[3].salient = true;
    return s;
}

}  // namespace

class TestRaster : public QObject {
    Q_OBJECT

private slots:
    // --- Image / PNG -------------------------------------------------------------
    void pngLoadsInQtWithSamePixels() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        for (auto [w, h] : {std::pair{37, 23}, std::pair{1, 1}, std::pair{300, 2}}) {
            const zm::Image img = patternImage(w, h);
            const std::string path = dir.filePath(QStringLiteral("p.png")).toStdString();
            img.writePng(path);
            QImage q(QString::fromStdString(path));
            QVERIFY2(!q.isNull(), "Qt could not decode the PNG");
            QCOMPARE(q.width(), w);
            QCOMPARE(q.height(), h);
            q = q.convertToFormat(QImage::Format_RGBA8888);
            for (int y = 0; y < h; ++y)
                QVERIFY(std::memcmp(q.constScanLine(y), img.data() + 4 * std::size_t(w) * y,
                                    4 * std::size_t(w)) == 0);
            // The file is exactly the in-memory encoding, and nothing else is left.
            QFile file(QString::fromStdString(path));
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QByteArray bytes = file.readAll();
            const std::vector<std::uint8_t> enc = img.encodePng();
            QCOMPARE(bytes.size(), qsizetype(enc.size()));
            QVERIFY(std::memcmp(bytes.constData(), enc.data(), enc.size()) == 0);
            QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), qsizetype(1));
        }
    }

    void pngWriteFailureThrowsIoError() {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("no/such/dir/x.png")).toStdString();
        try {
            zm::Image(4, 4).writePng(path);
            QFAIL("expected IoError");
        } catch (const zm::IoError& e) {
            QCOMPARE(QString::fromStdString(e.file()), QString::fromStdString(path));
            QVERIFY(!e.problem().empty());
        }
        // Writing over a directory fails at rename; the temporary file is removed.
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("taken")));
        QVERIFY_THROWS_EXCEPTION(zm::IoError,
                                 zm::Image(4, 4).writePng(dir.filePath(QStringLiteral("taken")).toStdString()));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), qsizetype(0));
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::Image().encodePng());
    }

    void compareImagesMeasuresDifferences() {
        zm::Image a = patternImage(20, 10), b = a;
        zm::ImageDifference d = zm::compareImages(a, b);
        QCOMPARE(d.meanAbsolute, 0.0);
        QCOMPARE(d.pixelsDiffering, 0LL);
        zm::Rgba p = b.pixel(3, 4);
        p.g = static_cast<std::uint8_t>(p.g > 200 ? p.g - 10 : p.g + 10);
        b.setPixel(3, 4, p);
        d = zm::compareImages(a, b, 5);
        QCOMPARE(d.maxAbsolute, 10);
        QCOMPARE(d.pixelsDiffering, 1LL);
        QCOMPARE(d.fractionDiffering, 1.0 / 200);
        QCOMPARE(d.meanAbsolute, 10.0 / 800);
        QCOMPARE(zm::compareImages(a, b, 10).pixelsDiffering, 0LL);
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::compareImages(a, zm::Image(10, 20)));
    }

    void downsampleAveragesPremultiplied() {
        zm::Image img(4, 2, zm::Rgba{0, 0, 0, 0});
        img.setPixel(0, 0, {200, 100, 0, 255});
        img.setPixel(1, 0, {100, 100, 100, 255});
        img.setPixel(0, 1, {100, 100, 100, 255});
        img.setPixel(1, 1, {0, 100, 200, 255});
        img.setPixel(2, 0, {255, 255, 255, 255});  // one opaque white, three transparent
        const zm::Image d = zm::downsample(img, 2);
        QCOMPARE(d.width(), 2);
        QCOMPARE(d.height(), 1);
        QCOMPARE(d.pixel(0, 0), (zm::Rgba{100, 100, 100, 255}));
        QCOMPARE(d.pixel(1, 0), (zm::Rgba{255, 255, 255, 64}));  // no dark fringe
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::downsample(img, 3));
    }

    // --- Coverage ----------------------------------------------------------------
    void orthographicCubeCoversKnownSquare() {
        // Unit cube [0,1]^3 seen along -z; 2 world units over 256 px = 128 px per
        // unit, so the cube is the pixel square [64, 192)^2.
        const zm::TriangleMesh cube = zmtest::makeBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
        QVERIFY(cube.signedVolume() > 0);
        for (bool cull : {false, true}) {
            zm::Rasterizer r(256, 256);
            r.setCamera(orthoCamera(Vec3(0.5, 0.5, 5), Vec3(0.5, 0.5, 0.5), 2.0));
            r.clear();
            zm::DrawSettings s;
            s.cullBackFaces = cull;
            r.draw(cube, s);
            const long long expected = 128 * 128;
            QVERIFY(std::abs(r.frame().coveredPixels() - expected) <= expected / 100);
            QCOMPARE(r.frame().coveredPixels(), expected);  // exact: edges on pixel borders
            QCOMPARE(idSet(r.frame()), (std::set<std::int32_t>{10, 11}));
            QCOMPARE(r.frame().idAt(63, 128), zm::kBackgroundId);
            QCOMPARE(r.frame().idAt(64, 64) >= 10, true);
            QCOMPARE(r.frame().depthAt(128, 128), 4.0f);  // eye z 5, front face z 1
            if (cull) QCOMPARE(r.stats().culled, 10LL);  // -z side and the 4 edge-on sides
        }
    }

    void fittingFramesTheBox() {
        // Orthographic, margin 1: the unit cube fills the square image exactly.
        const Eigen::AlignedBox3d box(Vec3(0, 0, 0), Vec3(1, 1, 1));
        const zm::Camera c = zm::Camera::fitting(box, Vec3(0, 0, -1), Vec3(0, 1, 0), 1.0,
                                                 zm::Projection::Orthographic, 30, 1.0);
        QCOMPARE(c.orthoHeight, 1.0);
        zm::Rasterizer r(64, 64, false);
        r.setCamera(c);
        r.draw(zmtest::makeBox(Vec3(0, 0, 0), Vec3(1, 1, 1)));
        QCOMPARE(r.frame().coveredPixels(), 64LL * 64);

        // Perspective presets: every corner of an odd box projects inside the image,
        // and the tightest side nearly touches the border.
        const Eigen::AlignedBox3d odd(Vec3(-3, 0, 1), Vec3(2, 0.5, 4));
        for (auto preset : {zm::ViewPreset::Front, zm::ViewPreset::Side, zm::ViewPreset::Top,
                            zm::ViewPreset::ThreeQuarter})
            for (int axis = 0; axis < 3; ++axis) {
                const int w = 400, h = 300;
                const zm::Camera p = zm::presetCamera(preset, zm::UpAxis{axis, axis == 2 ? -1 : 1},
                                                      odd, double(w) / h,
                                                      zm::Projection::Perspective, 30, 1.05);
                double slack = 1e9;
                for (int i = 0; i < 8; ++i) {
                    const Vec3 s = p.worldToScreen(
                        odd.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)), w, h);
                    QVERIFY(s.z() > p.zNear);
                    QVERIFY(s.x() >= 0 && s.x() <= w && s.y() >= 0 && s.y() <= h);
                    slack = std::min({slack, s.x(), w - s.x(), s.y(), h - s.y()});
                }
                QVERIFY2(slack < 0.05 * h, "box not framed tightly");
            }
    }

    void sharedEdgesCoverEachPixelOnce() {
        // A jittered grid triangulation of the square [32, 96)^2 with vertices on the
        // half-pixel grid, so many edges pass exactly through pixel centres. Drawn one
        // triangle per frame, the counts must add up to the square exactly: no gaps,
        // no double coverage (top-left rule).
        const int n = 6;
        zm::TriangleMesh grid;
        std::uint32_t s = 7;
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                double x = 32 + 64.0 * i / n, y = 32 + 64.0 * j / n;
                if (i > 0 && i < n && j > 0 && j < n) {
                    s = s * 1664525u + 1013904223u;
                    x = std::round(x * 2 + int(s >> 29) - 4) / 2;
                    y = std::round(y * 2 + int((s >> 26) & 7) - 4) / 2;
                }
                grid.vertices.emplace_back(x, 128 - y, 0);  // world y up = screen y down
            }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
                grid.faces.emplace_back(a, b, c);
                grid.faces.emplace_back(a, c, d);
            }
        const zm::Camera cam = orthoCamera(Vec3(64, 64, 10), Vec3(64, 64, 0), 128.0);
        zm::Rasterizer all(128, 128, false);
        all.setCamera(cam);
        all.draw(grid);
        QCOMPARE(all.frame().coveredPixels(), 64LL * 64);
        long long sum = 0;
        for (int f = 0; f < grid.faceCount(); ++f) {
            zm::TriangleMesh one;
            one.vertices = grid.vertices;
            one.faces = {grid.faces[f]};
            zm::Rasterizer r(128, 128, false);
            r.setCamera(cam);
            r.draw(one);
            sum += r.frame().coveredPixels();
        }
        QCOMPARE(sum, 64LL * 64);
    }

    // --- Clipping and depth ------------------------------------------------------
    void trianglesCrossingTheNearPlane() {
        const int size = 128;
        zm::Camera cam = zm::Camera::lookAt(Vec3(0, 0, 0), Vec3(0, 0, -1), Vec3(0, 1, 0));
        cam.fovYDegrees = 90;
        cam.zNear = 0.01;
        struct Case {
            const char* name;
            Vec3 a, b, c;
            bool expectPixels;
        };
        const Case cases[] = {
            {"crosses", Vec3(-1, -1, -2), Vec3(1, -1, -2), Vec3(0, 1, 1), true},
            // A vertex at the eye makes the plane pass through it: edge-on, nothing drawn.
            {"vertex at eye", Vec3(-1, -1, -2), Vec3(1, -1, -2), Vec3(0, 0, 0), false},
            {"vertex beside eye", Vec3(-1, -1, -2), Vec3(1, -1, -2), Vec3(0.3, 0.2, 0), true},
            {"two behind", Vec3(-1, -0.5, -3), Vec3(2, -1, 1), Vec3(-1, 1, 5), true},
            {"huge", Vec3(-1e6, -1, -2), Vec3(1e6, -1, -2), Vec3(0, 1e6, 1e6), true},
            {"edge-on through eye", Vec3(0, -1, -2), Vec3(0, 1, -2), Vec3(0, 0, 2), false},
            {"all behind", Vec3(-1, -1, 2), Vec3(1, -1, 2), Vec3(0, 1, 3), false},
        };
        for (const Case& k : cases) {
            for (bool flip : {false, true}) {
                const Vec3 b = flip ? k.c : k.b, c = flip ? k.b : k.c;
                zm::Rasterizer r(size, size, false);
                r.setCamera(cam);
                r.draw(zmtest::makeTriangle(k.a, b, c));
                int covered = 0;
                const int bad = regionMismatches(r.frame(), k.a, b, c, cam.zNear, &covered);
                QVERIFY2(bad == 0, k.name);
                QVERIFY2((covered > 0) == k.expectPixels, k.name);
                for (float d : r.frame().depth) QVERIFY(d >= cam.zNear * 0.999f);
            }
        }
    }

    void nearerTriangleWinsInAnyOrder() {
        // Two overlapping quads; the one at depth 3 must hide the one at depth 5.
        zm::TriangleMesh nearQuad = zmtest::makeBox(Vec3(-1, -1, -3), Vec3(0.5, 0.5, -3));
        zm::TriangleMesh farQuad = zmtest::makeBox(Vec3(-0.5, -0.5, -5), Vec3(1.5, 1.5, -5));
        zm::Camera cam = zm::Camera::lookAt(Vec3(0, 0, 0), Vec3(0, 0, -1), Vec3(0, 1, 0));
        cam.fovYDegrees = 60;
        std::vector<zm::FrameBuffer> frames;
        for (bool nearFirst : {true, false}) {
            zm::Rasterizer r(96, 96, false);
            r.setCamera(cam);
            zm::DrawSettings sn, sf;
            sn.idOffset = 0;
            sf.idOffset = 100;
            if (nearFirst) r.draw(nearQuad, sn), r.draw(farQuad, sf);
            else r.draw(farQuad, sf), r.draw(nearQuad, sn);
            frames.push_back(r.frame());
        }
        QVERIFY(frames[0].ids == frames[1].ids);
        QVERIFY(frames[0].depth == frames[1].depth);
        const zm::FrameBuffer& f = frames[0];
        int nearSeen = 0, farSeen = 0;
        for (std::size_t i = 0; i < f.ids.size(); ++i) {
            if (f.ids[i] == zm::kBackgroundId) continue;
            const bool isNear = f.ids[i] < 100;
            QCOMPARE(f.depth[i], isNear ? 3.0f : 5.0f);
            (isNear ? nearSeen : farSeen)++;
        }
        QVERIFY(nearSeen > 100 && farSeen > 100);
        // The pixel at the centre is inside both quads: the near one shows.
        QVERIFY(f.idAt(48, 48) < 100);
    }

    void depthIsPerspectiveCorrect() {
        // A plane tilted away from the camera: depth grows from the bottom of the
        // screen to the top, and equals the ray-cast depth.
        const int size = 128;
        zm::Camera cam = zm::Camera::lookAt(Vec3(0, 0, 0), Vec3(0, 0, -1), Vec3(0, 1, 0));
        cam.fovYDegrees = 90;
        const Vec3 a(-3, -3, -2), b(3, -3, -2), c(3, 3, -8), d(-3, 3, -8);
        zm::TriangleMesh quad;
        quad.vertices = {a, b, c, d};
        quad.faces = {zm::Tri(0, 1, 2), zm::Tri(0, 2, 3)};
        zm::Rasterizer r(size, size, false);
        r.setCamera(cam);
        r.draw(quad);
        int checked = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                if (r.frame().idAt(x, y) == zm::kBackgroundId) continue;
                auto z1 = rayDepth(x + 0.5, y + 0.5, size, a, b, c, cam.zNear);
                auto z2 = rayDepth(x + 0.5, y + 0.5, size, a, c, d, cam.zNear);
                const double z = z1 ? *z1 : (z2 ? *z2 : -1.0);
                if (z < 0) continue;  // centre on the border
                QVERIFY(std::abs(r.frame().depthAt(x, y) - z) < 1e-3 * z);  // affine z: ~10% off
                ++checked;
                if (y + 1 < size && r.frame().idAt(x, y + 1) != zm::kBackgroundId)
                    QVERIFY(r.frame().depthAt(x, y + 1) < r.frame().depthAt(x, y));
            }
        QVERIFY(checked > size * size / 4);
    }

    void badInputIsReported() {
        zm::TriangleMesh m = zmtest::makeTriangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
        zm::Rasterizer r(8, 8);
        m.faces[0][2] = 3;
        QVERIFY_THROWS_EXCEPTION(zm::InputError, r.draw(m));
        m.faces[0][2] = 2;
        const std::vector<std::int32_t> ids = {1, 2};
        zm::DrawSettings s;
        s.faceIds = ids;
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, r.draw(m, s));
        m.vertices[1] = Vec3(std::nan(""), 0, 0);
        r.draw(m);  // skipped, no crash
        QCOMPARE(r.stats().degenerate, 1LL);
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::Rasterizer(-1, 4));
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::parseViewPreset("diagonal"));
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::parseColorMode("rainbow"));
        QVERIFY(zm::parseViewPreset("three-quarter") == zm::ViewPreset::ThreeQuarter);
        QCOMPARE(zm::toString(zm::parseColorMode("salience")), std::string("salience"));
    }

    void customIdsAndSeveralMeshes() {
        const zm::TriangleMesh left = zmtest::makeBox(Vec3(-2, -0.5, -0.5), Vec3(-1, 0.5, 0.5));
        const zm::TriangleMesh right = zmtest::makeBox(Vec3(1, -0.5, -0.5), Vec3(2, 0.5, 0.5));
        zm::Rasterizer r(128, 64, false);
        r.setCamera(orthoCamera(Vec3(0, 0, 10), Vec3(0, 0, 0), 2.0));
        r.draw(left);
        std::vector<std::int32_t> ids(12, 500);
        ids[10] = 900;
        zm::DrawSettings s;
        s.faceIds = ids;
        r.draw(right, s);
        QCOMPARE(idSet(r.frame()), (std::set<std::int32_t>{10, 11, 500, 900}));
    }

    void aScissorKeepsEveryPixelInsideIt() {
        // Issue 18: the salience views draw with a scissor round the salient faces. Inside it
        // every depth and id must be what a full draw gives; triangles outside are skipped.
        const zm::TriangleMesh sphere = zmtest::makeUvSphere(Vec3(0.1, -0.2, 0.3), 1.0, 64, 40);
        const zm::TriangleMesh box = zmtest::makeBox(Vec3(-1.5, -1.5, -0.2), Vec3(-0.2, 0.4, 1.6));
        const zm::Camera cam = zm::Camera::fitting(sphere.bounds().extend(box.bounds()), Vec3(-1, -0.4, -1),
                                                   Vec3(0, 1, 0), 1.0);
        auto render = [&](std::optional<zm::PixelRect> scissor, zm::RasterStats& stats) {
            zm::Rasterizer r(96, 96, false);
            r.setCamera(cam);
            zm::DrawSettings s;
            s.scissor = scissor;
            r.draw(box, s);
            s.idOffset = box.faceCount();
            r.draw(sphere, s);
            stats = r.stats();
            return r.frame();
        };
        zm::RasterStats full, cut;
        const zm::FrameBuffer whole = render(std::nullopt, full);
        const zm::PixelRect rect{30, 20, 61, 47};
        const zm::FrameBuffer part = render(rect, cut);
        QCOMPARE(full.scissored, 0LL);
        QVERIFY(cut.scissored > sphere.faceCount() / 4);  // most of the sphere lies outside
        int inside = 0;
        for (int y = rect.y0; y <= rect.y1; ++y)
            for (int x = rect.x0; x <= rect.x1; ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * 96 + x;
                QCOMPARE(part.ids[i], whole.ids[i]);
                QCOMPARE(part.depth[i], whole.depth[i]);
                inside += whole.ids[i] >= 0;
            }
        QVERIFY(inside > 100);  // the rectangle shows both shapes, not background
    }

    // --- Pictures ----------------------------------------------------------------
    void sphereSilhouetteArea() {
        const zm::TriangleMesh sphere = zmtest::makeUvSphere(Vec3(0, 0, 0), 1.0, 128, 80);
        QCOMPARE(sphere.faceCount(), 2 * 128 * 79);
        QVERIFY(sphere.signedVolume() > 0);
        const double pi = std::numbers::pi;
        // Orthographic: radius = 256 / 2.5 px.
        {
            zm::Rasterizer r(256, 256, false);
            r.setCamera(orthoCamera(Vec3(0, 0, 5), Vec3(0, 0, 0), 2.5));
            zm::DrawSettings s;
            s.cullBackFaces = true;
            r.draw(sphere, s);
            const double rpx = 256 / 2.5;
            QVERIFY(std::abs(r.frame().coveredPixels() / (pi * rpx * rpx) - 1) < 0.02);
        }
        // Perspective from distance 4 (fov 40): the silhouette is a circle of
        // angular radius asin(1/4).
        {
            zm::Camera cam = zm::Camera::lookAt(Vec3(0, 0, 4), Vec3(0, 0, 0), Vec3(0, 1, 0));
            cam.fovYDegrees = 40;
            zm::Rasterizer r(256, 256, false);
            r.setCamera(cam);
            r.draw(sphere);
            const double rpx = cam.pixelScale(256) * std::tan(std::asin(0.25));
            QVERIFY(std::abs(r.frame().coveredPixels() / (pi * rpx * rpx) - 1) < 0.02);
        }
        // The picture renderer agrees: non-background pixels of an orthographic front
        // view, without outlines (they do not change coverage anyway).
        {
            zm::RenderItem item;
            item.mesh = &sphere;
            zm::RenderOptions o;
            o.width = o.height = 200;
            o.projection = zm::Projection::Orthographic;
            o.camera = orthoCamera(Vec3(0, 0, 5), Vec3(0, 0, 0), 2.5);
            o.supersample = 1;
            const zm::Image img = zm::renderMeshes({item}, o);
            long long fg = 0;
            for (int y = 0; y < img.height(); ++y)
                for (int x = 0; x < img.width(); ++x) fg += img.pixel(x, y) != o.background;
            const double rpx = 200 / 2.5;
            QVERIFY(std::abs(fg / (pi * rpx * rpx) - 1) < 0.02);
        }
    }

    void renderIsDeterministic() {
        const zm::Shape shape = segmentedSphere();
        zm::RenderOptions o;
        o.width = 160;
        o.height = 120;
        const zm::Image a = zm::renderShape(shape, o);
        const zm::Image b = zm::renderShape(shape, o);
        QVERIFY(a == b);
        QVERIFY(a.encodePng() == b.encodePng());
        QCOMPARE(zm::compareImages(a, b).maxAbsolute, 0);
    }

    void renderShapeColoursAndViews() {
        const zm::Shape shape = segmentedSphere();
        zm::RenderOptions o;
        o.width = 160;
        o.height = 120;
        o.view = zm::ViewPreset::Front;  // both halves of the sphere in sight
        const zm::Image img = zm::renderShape(shape, o);
        QCOMPARE(img.width(), 160);
        QCOMPARE(img.height(), 120);
        QCOMPARE(img.pixel(0, 0), o.background);
        QCOMPARE(img.pixel(159, 119), o.background);
        QVERIFY(img.pixel(80, 60) != o.background);
        // Both segment colours appear (shaded: compare hue by dominant channel).
        auto dominated = [&](const zm::Image& im, zm::Rgba c) {
            int n = 0;
            for (int y = 0; y < im.height(); ++y)
                for (int x = 0; x < im.width(); ++x) {
                    const zm::Rgba p = im.pixel(x, y);
                    const double k = (p.r + p.g + p.b + 1.0) / (c.r + c.g + c.b + 1.0);
                    n += std::abs(p.r - c.r * k) + std::abs(p.g - c.g * k) +
                             std::abs(p.b - c.b * k) < 12;
                }
            return n;
        };
        QVERIFY(dominated(img, zm::paletteColor(3)) > 500);
        QVERIFY(dominated(img, zm::paletteColor(7)) > 500);

        o.colorMode = zm::ColorMode::Salience;
        const zm::Image sal = zm::renderShape(shape, o);
        QVERIFY(dominated(sal, o.salientColor) > 500);
        QVERIFY(dominated(sal, zm::paletteColor(3)) < 50);

        // Every view and up axis gives a framed picture: background on the border
        // rows, the shape in the middle.
        for (auto v : {zm::ViewPreset::Front, zm::ViewPreset::Side, zm::ViewPreset::Top})
            for (const char* up : {"+y", "-z", "+x"}) {
                zm::Shape s2 = shape;
                s2.annotations.up = zm::UpAxis::parse(up);
                o.view = v;
                const zm::Image im = zm::renderShape(s2, o);
                QVERIFY(im.pixel(80, 60) != o.background);
                for (int x = 0; x < im.width(); ++x) QCOMPARE(im.pixel(x, 0), o.background);
            }

        // Transparent background keeps alpha 0 outside the shape.
        o.background = zm::Rgba{0, 0, 0, 0};
        const zm::Image t = zm::renderShape(shape, o);
        QCOMPARE(t.pixel(0, 0).a, std::uint8_t(0));
        QCOMPARE(t.pixel(80, 60).a, std::uint8_t(255));

        // Nothing to draw: all background.
        zm::RenderOptions e;
        e.width = 8;
        e.height = 8;
        QVERIFY(zm::renderMeshes({}, e) == zm::Image(8, 8, e.background));
        QVERIFY_THROWS_EXCEPTION(zm::InputError, [&] {
            zm::Shape bad = shape;
            bad.faceSegments.pop_back();
            (void)zm::renderShape(bad, o);
        }());
    }

    void largePicturesLowerSupersampling() {
        zm::RenderOptions o;
        QCOMPARE(zm::effectiveSupersample(o), 2);
        o.width = o.height = 2048;
        QCOMPARE(zm::effectiveSupersample(o), 2);
        o.width = o.height = 4096;
        QCOMPARE(zm::effectiveSupersample(o), 1);
        o.width = o.height = 64;
        o.supersample = 3;
        QCOMPARE(zm::effectiveSupersample(o), 3);
        o.supersample = 9;
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::renderMeshes({}, o));
    }

    void paletteIsDistinctAndStable() {
        std::set<std::tuple<int, int, int>> seen;
        for (int i = -20; i < 40; ++i) {
            const zm::Rgba c = zm::paletteColor(i);
            QCOMPARE(c.a, std::uint8_t(255));
            QVERIFY(c == zm::paletteColor(i));
            if (i >= 0 && i < zm::kPaletteBaseSize) seen.insert({c.r, c.g, c.b});
        }
        QCOMPARE(int(seen.size()), zm::kPaletteBaseSize);
        QCOMPARE(zm::paletteColor(0), (zm::Rgba{66, 135, 245, 255}));
    }
};

QTEST_GUILESS_MAIN(TestRaster)
#include "test_raster.moc"
