// zoomorph-studio: the desktop workstation. See StudioOptions.h for the command line.
#include "gui/DesignDock.h"
#include "gui/LanguageSettings.h"
#include "gui/MainWindow.h"
#include "gui/StudioOptions.h"

#include "document/Log.h"
#include "document/ProjectDocument.h"
#include "render/OpenGL.h"
#include "render/SceneTypes.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QImageWriter>
#include <QSpinBox>
#include <QTimer>

#include <cstdio>

namespace {

void logQtMessage(QtMsgType type, const QMessageLogContext&, const QString& text) {
    std::fprintf(stderr, "%s\n", qPrintable(text));
    if (type == QtDebugMsg) return;
    if (type == QtInfoMsg) zm::doc::Log::info(text);
    else if (type == QtWarningMsg) zm::doc::Log::warning(QStringLiteral("Qt: ") + text);
    else zm::doc::Log::error(QStringLiteral("Qt: ") + text);
}

zm::render::SceneColorMode colorMode(const QString& name) {
    if (name == QLatin1String("vdr")) return zm::render::SceneColorMode::VdrLabels;
    if (name == QLatin1String("salience")) return zm::render::SceneColorMode::Salience;
    if (name == QLatin1String("plain")) return zm::render::SceneColorMode::Plain;
    return zm::render::SceneColorMode::Segments;
}

zm::render::StandardView standardView(const QString& name) {
    if (name == QLatin1String("front")) return zm::render::StandardView::Front;
    if (name == QLatin1String("side")) return zm::render::StandardView::Side;
    if (name == QLatin1String("top")) return zm::render::StandardView::Top;
    return zm::render::StandardView::Iso;
}

}  // namespace

int main(int argc, char** argv) {
    // VTK needs a 3.2+ core profile: the default format must be set before QApplication.
    zm::render::installDefaultSurfaceFormat();
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Zoomorph"));
    QApplication::setApplicationName(QStringLiteral("zoomorph-studio"));
    // The language first (--language, else the saved choice): everything after is translated.
    QString language = zm::gui::savedLanguage();
    if (const QString arg = zm::gui::languageArgument(QApplication::arguments()); !arg.isNull()) {
        language = zm::gui::normalizeLanguage(arg);
        if (language.isNull()) {
            std::fprintf(stderr, "zoomorph-studio: --language: unknown language %s (system, en, de, zh_CN)\n", qPrintable(arg));
            return 2;
        }
    }
    QString languageError;
    const bool languageOk = zm::gui::installLanguage(language, &languageError);
    QApplication::setApplicationDisplayName(QObject::tr("Zoomorph Studio"));
    QApplication::setApplicationVersion(QStringLiteral(ZM_VERSION));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/zoomorph.svg")));

    int exitCode = 0;
    const auto options = zm::gui::parseStudioOptions(QApplication::arguments(), &exitCode);
    if (!options) return exitCode;
    qInstallMessageHandler(logQtMessage);
    if (!languageOk) qWarning("%s", qPrintable(languageError));

    const bool screenshot = !options->screenshot.isEmpty();
    zm::gui::MainWindow::Options wo;
    wo.pluginPaths = options->pluginPaths;
    wo.restoreLayout = options->restoreLayout;
    wo.interactive = !screenshot;
    zm::gui::MainWindow window(wo);
    if (options->size.isValid()) window.resize(options->size);
    else if (screenshot) window.resize(1440, 900);
    window.show();

    // Recovery first (it replaces the document), then what the command line asks for.
    if (!screenshot) window.offerRecovery();
    bool ok = true;
    for (const QString& path : options->open) ok = window.openPath(path, /*wait=*/true) && ok;
    if (!options->base.isEmpty()) ok = window.useShape(options->base, false) && ok;
    if (!options->animal.isEmpty()) ok = window.useShape(options->animal, true) && ok;
    if (!options->colorMode.isEmpty()) window.setColorMode(colorMode(options->colorMode));
    if (!options->view.isEmpty()) window.setStandardView(standardView(options->view));
    if (!options->dock.isEmpty()) window.raiseDock(options->dock);
    if (options->evaluate) {
        window.raiseDock(options->dock.isEmpty() ? QStringLiteral("design") : options->dock);
        QTimer::singleShot(0, &window, [&window] { window.designDock()->evaluate(); });
    }
    if (options->design) {
        if (options->generations >= 0) window.document()->setGenerations(options->generations);
        if (options->baseStiffness >= 0 || !options->weights.isEmpty()) {
            // Section 8 after the design: new weights re-select, the stiffness slider controls the base.
            auto* once = new QObject(&window);
            QObject::connect(window.designDock(), &zm::gui::DesignDock::designFinished, once, [&window, &options, once] {
                once->deleteLater();
                for (auto it = options->weights.cbegin(); it != options->weights.cend(); ++it)
                    window.document()->setWeight(it.key(), it.value());
                if (options->baseStiffness >= 0) window.designDock()->setBaseStiffness(options->baseStiffness);
            });
        }
        // After any evaluation (one job at a time per kind; both may run together).
        QTimer::singleShot(0, &window, [&window, &options] {
            window.designDock()->runDesign();
            if (!options->dock.isEmpty()) window.raiseDock(options->dock);
        });
    }
    if (!options->saveProject.isEmpty()) {
        const QString file = options->saveProject;
        const bool quit = !screenshot;
        window.whenIdle([&window, file, quit](bool) {
            const bool saved = window.saveProjectAs(file);
            if (quit) QApplication::exit(saved ? 0 : 3);
        }, 600000);
    }

    if (screenshot) {
        const QString file = options->screenshot;
        window.whenIdle([&window, file, ok](bool idle) {
            if (!idle) std::fprintf(stderr, "zoomorph-studio: still busy after the timeout; taking the picture anyway\n");
            const QImage image = window.capture();
            QImageWriter writer(file, "png");
            if (!writer.write(image)) {
                std::fprintf(stderr, "zoomorph-studio: %s: %s\n", qPrintable(file), qPrintable(writer.errorString()));
                QApplication::exit(1);
                return;
            }
            std::printf("%s: %dx%d\n", qPrintable(QFileInfo(file).absoluteFilePath()), image.width(), image.height());
            QApplication::exit(ok && window.lastError().isEmpty() ? 0 : 3);
        });
    }
    return QApplication::exec();
}
