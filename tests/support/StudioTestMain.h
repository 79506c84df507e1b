#pragma once
// The main() of a studio test: the default OpenGL surface format and shared contexts (the
// VTK viewports need both before the QApplication exists), and an organisation and
// application name of the test's own, so that each test's QSettings (window layout, recent
// files, run settings) is its own and never the user's.
#include "render/OpenGL.h"

#include <QApplication>
#include <QtTest>

#define ZM_STUDIO_TEST_MAIN(TestClass, applicationName)                          \
    int main(int argc, char** argv) {                                            \
        zm::render::installDefaultSurfaceFormat();                               \
        QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);                  \
        QApplication app(argc, argv);                                            \
        QApplication::setOrganizationName(QStringLiteral("ZoomorphTest"));       \
        QApplication::setApplicationName(QStringLiteral(applicationName));       \
        TestClass test;                                                          \
        return QTest::qExec(&test, argc, argv);                                  \
    }
