#include "gui/StudioOptions.h"

#include "gui/DockTable.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QRegularExpression>

#include <cstdio>

namespace zm::gui {

std::optional<StudioOptions> parseStudioOptions(const QStringList& arguments, int* exitCode) {
    QCommandLineParser p;
    p.setApplicationDescription(QCoreApplication::translate(
        "zm::gui::StudioOptions", "Zoomorph Studio: computational zoomorphic design (after Duncan et al. 2015)."));
    p.addHelpOption();
    p.addVersionOption();
    auto tr = [](const char* s) { return QCoreApplication::translate("zm::gui::StudioOptions", s); };
    const QCommandLineOption open(QStringLiteral("open"), tr("Open a project (.zoomorph) or a mesh file."), tr("file"));
    const QCommandLineOption base(QStringLiteral("base"), tr("Use this default-library shape or mesh file as the base."), tr("name"));
    const QCommandLineOption animal(QStringLiteral("animal"), tr("Use this default-library shape or mesh file as the animal."), tr("name"));
    const QCommandLineOption shot(QStringLiteral("screenshot"), tr("Save a picture of the window to this PNG and exit."), tr("file"));
    const QCommandLineOption size(QStringLiteral("size"), tr("Window size, e.g. 1440x900."), tr("WxH"));
    const QCommandLineOption color(QStringLiteral("color-mode"), tr("Colour mode: segments, vdr, salience or plain."), tr("mode"));
    const QCommandLineOption view(QStringLiteral("view"), tr("Camera: front, side, top or iso."), tr("view"));
    const QCommandLineOption dock(QStringLiteral("dock"), tr("Bring this dock to the front: %1.").arg(studioDockIds().join(QStringLiteral(", "))), tr("name"));
    const QCommandLineOption evaluate(QStringLiteral("evaluate"), tr("Evaluate the energy of the base and animal after opening."));
    const QCommandLineOption design(QStringLiteral("design"),
                                    tr("Run the design (search, refinement, merge) of the base and animal after opening."));
    const QCommandLineOption generations(QStringLiteral("generations"), tr("Refinement generations at most for --design."),
                                         tr("n"));
    const QCommandLineOption stiffness(QStringLiteral("base-stiffness"),
                                       tr("After --design: base-shape control with this base stiffness w_df^b (0 to 10)."),
                                       tr("w"));
    const QCommandLineOption weight(QStringLiteral("weight"),
                                    tr("After --design: set an energy weight, TERM=VALUE (repeatable); the dock re-selects from the cached search."),
                                    tr("term=w"));
    const QCommandLineOption saveAs(QStringLiteral("save-project"),
                                    tr("After everything else (and before --screenshot), save the project to this file."),
                                    tr("file"));
    const QCommandLineOption noRestore(QStringLiteral("no-restore"), tr("Do not restore the saved window layout."));
    // Read (and installed) before parsing, in main.cpp; declared here for --help.
    const QCommandLineOption language(QStringLiteral("language"), tr("User-interface language: system, en, de or zh_CN."),
                                      tr("code"));
    const QCommandLineOption pluginPath(QStringLiteral("plugin-path"), tr("Also load plugins from this folder."), tr("dir"));
    p.addOptions({open, base, animal, shot, size, color, view, dock, evaluate, design, generations, stiffness, weight, saveAs, noRestore, pluginPath, language});
    p.addPositionalArgument(QStringLiteral("file"), tr("A project or mesh file to open."), QStringLiteral("[file...]"));

    *exitCode = 0;
    auto failWith = [&](const QString& msg) -> std::optional<StudioOptions> {
        std::fprintf(stderr, "zoomorph-studio: %s\n", qPrintable(msg));
        *exitCode = 2;
        return std::nullopt;
    };
    if (!p.parse(arguments)) return failWith(p.errorText());
    if (p.isSet(QStringLiteral("help"))) {
        std::fputs(qPrintable(p.helpText()), stdout);
        return std::nullopt;
    }
    if (p.isSet(QStringLiteral("version"))) {
        std::printf("zoomorph-studio %s\n", qPrintable(QCoreApplication::applicationVersion()));
        return std::nullopt;
    }
    StudioOptions o;
    o.open = p.values(open) + p.positionalArguments();
    o.base = p.value(base);
    o.animal = p.value(animal);
    o.screenshot = p.value(shot);
    o.colorMode = p.value(color).toLower();
    o.view = p.value(view).toLower();
    o.dock = p.value(dock).toLower();
    o.evaluate = p.isSet(evaluate);
    o.design = p.isSet(design);
    o.saveProject = p.value(saveAs);
    if (p.isSet(generations)) {
        bool ok = false;
        o.generations = p.value(generations).toInt(&ok);
        if (!ok || o.generations < 0 || o.generations > 100000) return failWith(tr("--generations expects a number from 0 to 100000"));
    }
    if (p.isSet(stiffness)) {
        bool ok = false;
        o.baseStiffness = p.value(stiffness).toDouble(&ok);
        if (!ok || !(o.baseStiffness >= 0 && o.baseStiffness <= 10)) return failWith(tr("--base-stiffness expects a number from 0 to 10"));
    }
    for (const QString& w : p.values(weight)) {
        const int eq = w.indexOf(QLatin1Char('='));
        bool ok = false;
        const double v = eq > 0 ? w.mid(eq + 1).toDouble(&ok) : 0;
        if (!ok || !(v >= 0 && v <= 10)) return failWith(tr("--weight expects TERM=VALUE with a value from 0 to 10, e.g. registration=2.5"));
        o.weights.insert(w.left(eq), v);
    }
    if ((o.baseStiffness >= 0 || !o.weights.isEmpty()) && !o.design)
        return failWith(tr("--base-stiffness and --weight need --design"));
    o.restoreLayout = !p.isSet(noRestore) && o.screenshot.isEmpty();
    o.pluginPaths = p.values(pluginPath);
    if (p.isSet(size)) {
        static const QRegularExpression re(QStringLiteral("^(\\d+)x(\\d+)$"));
        const auto m = re.match(p.value(size));
        if (!m.hasMatch()) return failWith(tr("--size expects WIDTHxHEIGHT, e.g. 1440x900"));
        o.size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
        if (o.size.width() < 320 || o.size.height() < 240 || o.size.width() > 8000 || o.size.height() > 8000)
            return failWith(tr("--size must be between 320x240 and 8000x8000"));
    }
    if (!o.colorMode.isEmpty() && !QStringList{"segments", "vdr", "salience", "plain"}.contains(o.colorMode))
        return failWith(tr("--color-mode must be segments, vdr, salience or plain"));
    if (!o.view.isEmpty() && !QStringList{"front", "side", "top", "iso"}.contains(o.view))
        return failWith(tr("--view must be front, side, top or iso"));
    if (!o.dock.isEmpty() && !findStudioDock(o.dock))
        return failWith(tr("--dock must be one of %1").arg(studioDockIds().join(QStringLiteral(", "))));
    return o;
}

}  // namespace zm::gui
