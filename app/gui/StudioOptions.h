#pragma once
// Command line of zoomorph-studio:
//
//   zoomorph-studio [PROJECT_OR_SHAPE] [--open PROJECT_OR_SHAPE]... [--base NAME] [--animal NAME]
//                   [--screenshot FILE.png] [--size WxH] [--color-mode MODE] [--view VIEW]
//                   [--dock NAME] [--evaluate] [--design [--generations N]] [--save-project FILE]
//                   [--no-restore] [--plugin-path DIR]... [--language system|en|de|zh_CN]
//
// --open takes a project (.zoomorph) or a mesh file (with sidecars), and may repeat.
// --base/--animal preselect a default-library name or a mesh file. --screenshot opens
// everything, waits until the library, the view and any --evaluate or --design run are
// ready, saves a picture of the whole window and exits (status 0 on success). --design
// runs the whole design (its result is one undo step); --save-project then saves.
#include <QMap>
#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

class QCoreApplication;

namespace zm::gui {

struct StudioOptions {
    QStringList open;
    QString base, animal;
    QString screenshot;
    QSize size;            ///< window size (screenshots default to 1440x900)
    QString colorMode;     ///< segments | vdr | salience | plain
    QString view;          ///< front | side | top | iso
    QString dock;          ///< a dock-table id (DockTable.h): raise this dock's tab
    bool evaluate = false; ///< evaluate the energy after opening
    bool design = false;   ///< run the design after opening
    int generations = -1;  ///< refinement generations for the design (-1: the dock's default)
    double baseStiffness = -1;  ///< after --design: base-shape control at this w_df^b (-1: none)
    QMap<QString, double> weights;  ///< after --design: these weights (re-selection from the cached search)
    QString saveProject;   ///< save the project here once idle (before the screenshot)
    bool restoreLayout = true;
    QStringList pluginPaths;
};

/// Parses the arguments of `app`; on error prints the message and returns nullopt
/// (`exitCode` = 2); for --help/--version prints and returns nullopt (`exitCode` = 0).
std::optional<StudioOptions> parseStudioOptions(const QStringList& arguments, int* exitCode);

}  // namespace zm::gui
