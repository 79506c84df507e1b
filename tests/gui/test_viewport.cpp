// The VTK bridge and scene (app/render) under Xvfb: a shape renders non-background
// pixels, colour modes and the skeleton overlay change the picture, picking returns a
// face of the right shape, standard views move the camera.
#include "render/OpenGL.h"
#include "render/SceneColors.h"
#include "render/ShapeScene.h"
#include "render/Viewport.h"
#include "render/VtkOpenGLWidget.h"

#include "library/DefaultLibrary.h"

#include <QApplication>
#include <QtTest>

using namespace zm::render;

namespace {

/// Pixels that differ from `bg` by more than a small tolerance.
int countNonBackground(const QImage& image, QColor bg) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - bg.red()) + std::abs(c.green() - bg.green()) + std::abs(c.blue() - bg.blue()) > 24) ++n;
        }
    return n;
}

/// Saves a picture for inspection when ZM_TEST_IMAGES names a folder.
void keep(const QImage& image, const char* name) {
    if (qEnvironmentVariableIsSet("ZM_TEST_IMAGES"))
        image.save(qEnvironmentVariable("ZM_TEST_IMAGES") + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png"));
}

/// Pixels matching a predicate on (r, g, b).
template <typename F>
int countWhere(const QImage& image, F f) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (f(c.red(), c.green(), c.blue())) ++n;
        }
    return n;
}

}  // namespace

class TestViewport : public QObject {
    Q_OBJECT
    zm::Shape chair_, horse_;

    // Shows a viewport with the scene, waits for a frame and returns the picture.
    QImage render(Viewport& view) {
        view.resize(640, 480);
        view.show();
        if (!QTest::qWaitForWindowExposed(&view)) return {};
        QImage img = view.grabImage();
        return img;
    }

private slots:
    void initTestCase() {
        chair_ = zm::makeDefaultShape("chair");
        horse_ = zm::makeDefaultShape("horse");
        const OpenGLProbe& p = probeOpenGL();
        qInfo("OpenGL: ok=%d %s / %s %s", p.ok, qPrintable(p.version), qPrintable(p.renderer), qPrintable(p.error));
        QVERIFY2(p.ok, qPrintable(p.error));
    }

    void vdrColoursAreRedAndGreen() {
        const auto colors = faceColors(chair_, SceneColorMode::VdrLabels);
        QCOMPARE(static_cast<int>(colors.size()), chair_.mesh.faceCount());
        bool red = false, green = false;
        for (const auto& c : colors) {
            red = red || (c.r > 150 && c.g < 130);
            green = green || (c.g > 150 && c.r < 150);
        }
        QVERIFY(red);
        QVERIFY(green);
    }

    void rendersNonBackgroundPixels() {
        ShapeScene scene;
        scene.setBackground(Qt::white);
        Viewport view;
        view.setScene(&scene);
        const QImage empty = render(view);
        QVERIFY(!empty.isNull());
        keep(empty, "viewport-empty");
        QCOMPARE(countNonBackground(empty, Qt::white), 0);  // nothing in the scene yet

        scene.setShape(BaseSlot, &chair_);
        const QImage img = view.grabImage();
        keep(img, "viewport-chair");
        const int n = countNonBackground(img, Qt::white);
        qInfo("chair covers %d of %d pixels", n, img.width() * img.height());
        QVERIFY(n > img.width() * img.height() / 20);
        QVERIFY(view.glWidget()->framesRendered() > 0);
    }

    void colourModesChangeThePicture() {
        ShapeScene scene;
        scene.setBackground(Qt::white);
        scene.setShape(BaseSlot, &chair_);
        Viewport view;
        view.setScene(&scene);
        render(view);
        scene.setColorMode(SceneColorMode::VdrLabels);
        const QImage vdr = view.grabImage();
        keep(vdr, "viewport-vdr");
        const int reddish = countWhere(vdr, [](int r, int g, int b) { return r > 120 && r > g + 50 && r > b + 50; });
        const int greenish = countWhere(vdr, [](int r, int g, int b) { return g > 100 && g > r + 30 && g > b + 30; });
        qInfo("VDR mode: %d red, %d green pixels", reddish, greenish);
        QVERIFY(reddish > 500);
        QVERIFY(greenish > 100);
        scene.setColorMode(SceneColorMode::Plain);
        const QImage plain = view.grabImage();
        QVERIFY(countWhere(plain, [](int r, int g, int b) { return r > 120 && r > g + 50 && r > b + 50; }) < reddish / 10);
    }

    void skeletonOverlayIsDrawnOnTop() {
        ShapeScene scene;
        scene.setBackground(Qt::white);
        scene.setColorMode(SceneColorMode::Plain);
        scene.setShape(AnimalSlot, &horse_);
        Viewport view;
        view.setScene(&scene);
        auto yellow = [](int r, int g, int b) { return r > 200 && g > 140 && b < 90; };
        const QImage withImage = render(view);
        keep(withImage, "viewport-skeleton");
        const int with = countWhere(withImage, yellow);
        scene.setSkeletonVisible(false);
        const int without = countWhere(view.grabImage(), yellow);
        qInfo("skeleton pixels: %d shown, %d hidden", with, without);
        QVERIFY(with > 200);
        QVERIFY(without < with / 10);
    }

    void placementShowsIntrusionsAndHidesTheAnimal() {
        ShapeScene scene;
        scene.setBackground(Qt::white);
        // Plain colours: the segment palette has its own magenta and purple, so in Segments
        // mode the base may legitimately show magenta without any placement.
        scene.setColorMode(SceneColorMode::Plain);
        scene.setShape(BaseSlot, &chair_);
        scene.setShape(AnimalSlot, &horse_);
        Viewport view;
        view.setScene(&scene);
        auto magenta = [](int r, int g, int b) { return r > 140 && b > 120 && g < 90; };
        QCOMPARE(countWhere(render(view), magenta), 0);
        // Every other vertex of the horse "intrudes".
        std::vector<std::int8_t> zones(horse_.mesh.vertices.size());
        for (std::size_t i = 0; i < zones.size(); ++i) zones[i] = i % 2 ? -1 : 1;
        scene.setPlacement(&horse_.mesh, zones);
        QVERIFY(scene.hasPlacement());
        scene.resetCamera();
        const QImage placed = view.grabImage();
        keep(placed, "viewport-placement");
        QVERIFY(countWhere(placed, magenta) > 200);
        // The animal beside the base is hidden: nothing is drawn left of the chair any more.
        const PickResult p = view.glWidget()->pickAt(QPoint(view.glWidget()->width() / 2, view.glWidget()->height() / 2));
        QVERIFY(!p.hit() || p.slot == BaseSlot);
        scene.setPlacementVisible(false);
        QCOMPARE(countWhere(view.grabImage(), magenta), 0);
        scene.setPlacement(nullptr);
        QVERIFY(!scene.hasPlacement());
    }

    void resultReplacesTheShapesUntilHidden() {
        ShapeScene scene;
        scene.setBackground(Qt::white);
        scene.setColorMode(SceneColorMode::Plain);  // grey shapes, told apart from the result's clay
        scene.setSkeletonVisible(false);            // its joints are yellow
        scene.setShape(BaseSlot, &chair_);
        scene.setShape(AnimalSlot, &horse_);
        Viewport view;
        view.setScene(&scene);
        // Clay: red well above blue (the grey shapes have r ≈ b).
        auto clay = [](int r, int g, int b) { return r > 90 && r > b + 40 && g > b + 15; };
        const QImage shapes = render(view);
        QCOMPARE(countWhere(shapes, clay), 0);
        // Any mesh stands for the merged object: the stool, in the base's frame.
        const zm::Shape stool = zm::makeDefaultShape("stool");
        scene.setResult(&stool.mesh);
        QVERIFY(scene.hasResult());
        scene.resetCamera();
        const QImage merged = view.grabImage();
        keep(merged, "viewport-result");
        const int clayPixels = countWhere(merged, clay);
        qInfo("result: %d clay pixels", clayPixels);
        QVERIFY(clayPixels > merged.width() * merged.height() / 30);
        // Base and animal are hidden: nothing grey is left (above the legend's line).
        auto grey = [](int r, int g, int b) { return r > 90 && r < 235 && std::abs(r - b) < 12 && std::abs(r - g) < 12; };
        const int greyBefore = countWhere(shapes.copy(0, 0, shapes.width(), shapes.height() - 40), grey);
        const int greyAfter = countWhere(merged.copy(0, 0, merged.width(), merged.height() - 40), grey);
        qInfo("grey pixels: %d with the shapes, %d with the result", greyBefore, greyAfter);
        QVERIFY(greyBefore > clayPixels / 4);
        QVERIFY(greyAfter < greyBefore / 50);
        const PickResult p = view.glWidget()->pickAt(QPoint(view.glWidget()->width() / 2, view.glWidget()->height() / 2));
        QVERIFY(!p.hit());  // the result is not pickable, the shapes are hidden
        scene.setResultVisible(false);
        QCOMPARE(countWhere(view.grabImage(), clay), 0);
        scene.setResultVisible(true);
        scene.setResult(nullptr);
        QVERIFY(!scene.hasResult());
        QCOMPARE(countWhere(view.grabImage(), clay), 0);
    }

    void pickReturnsAFaceOfTheRightShape() {
        ShapeScene scene;
        scene.setShape(BaseSlot, &chair_);
        scene.setShape(AnimalSlot, &horse_);
        scene.setStandardView(StandardView::Front);
        Viewport view;
        view.setScene(&scene);
        render(view);
        // Scan a row of pixels across the picture: both shapes must be hit somewhere.
        VtkOpenGLWidget* gl = view.glWidget();
        QSet<int> hitSlots;
        for (int x = 0; x < gl->width(); x += 4) {
            for (int y = gl->height() / 3; y < gl->height(); y += 24) {
                const PickResult r = gl->pickAt(QPoint(x, y));
                if (!r.hit()) continue;
                hitSlots.insert(r.slot);
                const int faces = r.slot == BaseSlot ? chair_.mesh.faceCount() : horse_.mesh.faceCount();
                QVERIFY(r.face >= 0 && r.face < faces);
            }
        }
        QVERIFY(hitSlots.contains(BaseSlot));
        QVERIFY(hitSlots.contains(AnimalSlot));
        // A corner of the view is background.
        QVERIFY(!gl->pickAt(QPoint(2, 2)).hit());

        // A click (press + release without moving) emits facePicked.
        QSignalSpy picked(&view, &Viewport::facePicked);
        QPoint target;
        for (int x = 0; x < gl->width() && target.isNull(); x += 4)
            if (gl->pickAt(QPoint(x, gl->height() * 2 / 3)).hit()) target = QPoint(x, gl->height() * 2 / 3);
        QVERIFY(!target.isNull());
        QTest::mouseClick(gl, Qt::LeftButton, {}, target);
        QCOMPARE(picked.count(), 1);
        QVERIFY(picked.at(0).at(0).value<PickResult>().hit());
    }

    void standardViewsAndOrbitMoveTheCamera() {
        ShapeScene scene;
        scene.setBackground(Qt::white);
        scene.setShape(BaseSlot, &chair_);
        Viewport view;
        view.setScene(&scene);
        const QImage iso = render(view);
        view.setStandardView(StandardView::Top);
        const QImage top = view.grabImage();
        QVERIFY(iso != top);
        // Orbit with the mouse: drag with the left button.
        VtkOpenGLWidget* gl = view.glWidget();
        const QPoint c(gl->width() / 2, gl->height() / 2);
        QTest::mousePress(gl, Qt::LeftButton, {}, c);
        for (int i = 1; i <= 10; ++i) QTest::mouseMove(gl, c + QPoint(10 * i, 0));
        QTest::mouseRelease(gl, Qt::LeftButton, {}, c + QPoint(100, 0));
        const QImage orbited = view.grabImage();
        QVERIFY(orbited != top);
        // 'r' resets to the three-quarter view.
        QTest::keyClick(gl, Qt::Key_R);
        const QImage reset = view.grabImage();
        QVERIFY(countNonBackground(reset, Qt::white) > 0);
        QCOMPARE(reset, iso);
    }
};

int main(int argc, char** argv) {
    installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    qRegisterMetaType<zm::render::PickResult>();
    TestViewport test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_viewport.moc"
