#pragma once
// The workstation's main window: the 3D viewport in the centre; docks for the Library,
// Labels, Design, Undo history, Log and Optimisation monitor (movable, floatable, layout remembered); menus
// with shortcuts; the project document with undo, files, autosave and recent files.
//
// Errors never end the program: every file, engine or plugin failure is shown in a
// window-modal message box (non-blocking, so scripted runs go on) and written to the log.
#include "render/SceneTypes.h"

#include <QFutureWatcher>
#include <QHash>
#include <QList>
#include <QMainWindow>
#include <QPointer>

#include <functional>
#include <memory>

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QUndoView;

namespace zm::doc {
class Autosave;
class PluginService;
class ProjectDocument;
class RecentFiles;
class ShapeCatalog;
struct ImportResult;
struct ShapeSource;
}  // namespace zm::doc
namespace zm::render {
class ShapeScene;
class Viewport;
}  // namespace zm::render

namespace zm::gui {

class BatchDock;
class DesignDock;
class GashOverlay;
class LabelsDock;
class LibraryDock;
class LogDock;
class MonitorDock;
class SceneController;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    struct Options {
        QStringList pluginPaths;   ///< searched after the default plugin folders
        bool restoreLayout = true; ///< restore geometry and dock layout from QSettings
        QString recoveryDir;       ///< autosave folder; empty = doc::Autosave::defaultDirectory()
        bool interactive = true;   ///< false: never ask (unsaved changes are discarded)
        bool loadLibrary = true;   ///< start generating the default library at once
    };

    explicit MainWindow(const Options& options, QWidget* parent = nullptr);
    MainWindow() : MainWindow(Options{}) {}
    ~MainWindow() override;

    doc::ProjectDocument* document() const { return doc_; }
    doc::ShapeCatalog* catalog() const { return catalog_; }
    doc::Autosave* autosave() const { return autosave_; }
    doc::RecentFiles* recentFiles() const { return recent_; }
    render::Viewport* viewport() const { return viewport_; }
    render::ShapeScene* scene() const { return scene_.get(); }
    SceneController* sceneController() const { return controller_; }
    GashOverlay* gashOverlay() const { return gash_; }
    LibraryDock* libraryDock() const { return library_; }
    LabelsDock* labelsDock() const { return labels_; }
    DesignDock* designDock() const { return design_; }
    LogDock* logDock() const { return log_; }
    QDockWidget* undoDock() const { return undoDock_; }
    MonitorDock* monitorDock() const { return monitor_; }
    BatchDock* batchDock() const { return batch_; }
    QAction* action(const QString& objectName) const;

    // ---- files (false = failed or cancelled; failures are shown and logged)
    bool newProject();
    /// A project (.zoomorph) opens; anything else is imported as a mesh (asynchronously
    /// unless `wait`).
    bool openPath(const QString& path, bool wait = false);
    bool openProject(const QString& path);
    bool saveProject();
    /// Empty path: ask with a file dialog.
    bool saveProjectAs(const QString& path = {});
    /// Writes the design result's mesh (.ply .obj .stl .off). Empty path: ask.
    bool exportResult(const QString& path = {});
    /// Imports a mesh into the library and the design. Empty path: ask.
    bool importMesh(const QString& path = {}, bool wait = false);
    /// File ▸ Open Batch: a `zoomorph batch` folder (or its batch.json) in the Batch dock.
    /// Empty path: ask. (gui/BatchOpening.cpp)
    bool openBatch(const QString& path = {});
    /// A pair of the batch as a new project: its base and animal, and its result read from
    /// the pair's mesh and report (no design is run).
    bool openBatchPair(const QString& base, const QString& animal, const QString& meshPath, const QString& reportPath);
    /// A default-library name or a mesh file, as the base or the animal.
    bool useShape(const QString& nameOrPath, bool asAnimal);
    /// A library entry by its source (role decides base or animal).
    bool useSource(const doc::ShapeSource& source);

    void setColorMode(render::SceneColorMode mode);
    void setStandardView(render::StandardView view);
    /// Shows and raises the dock with this dock-table id (DockTable.h); unknown ids are ignored.
    void raiseDock(const QString& name);
    void resetLayout();

    /// Offers to recover autosaved work of a crashed session (asks when interactive;
    /// otherwise recovers the newest). Returns true when something was recovered.
    bool offerRecovery();

    /// The whole window as a picture, 3D view included.
    QImage capture();
    /// True while the library generates, an import or an evaluation runs.
    bool isBusy() const;
    /// Calls `fn` once the window is idle (not busy) and painted, or after timeoutMs.
    void whenIdle(std::function<void(bool idle)> fn, int timeoutMs = 120000);

    QString lastError() const { return lastError_; }

signals:
    void errorShown(const QString& title, const QString& text);
    void importFinished(bool ok);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createDocks();
    /// Places the docks as the dock table says (DockTable.h); `built` maps each id to its dock.
    void placeDocks(const QHash<QString, QDockWidget*>& built);
    void raiseFrontDocks();
    QDockWidget* dock(const QString& id) const;  ///< by dock-table id; nullptr when unknown
    void createActions();
    void createMenus();
    void createStatusBar();
    void updateTitle();
    void updateRecentMenu();
    void updateSelectionStatus();
    void showError(const QString& title, const QString& text);
    /// The term-setting problems of an opened project (ProjectFile.h, TermSettingsCheck.h):
    /// one message (box and Log).
    void reportTermSettings(const QStringList& problems);
    bool maybeSave();
    void finishImport(const doc::ImportResult& result);
    /// Runs the automatic annotation of a just-imported shape and shows it in the Labels dock.
    void suggestAnnotation(const QString& id, const doc::ImportResult& result);
    void showAbout();
    void showPlugins();
    void saveScreenshotDialog();
    QAction* addAction(QMenu* menu, const QString& name, const QString& text, const QKeySequence& shortcut,
                       const QString& icon = {});

    Options options_;
    doc::ProjectDocument* doc_ = nullptr;
    doc::ShapeCatalog* catalog_ = nullptr;
    doc::Autosave* autosave_ = nullptr;
    doc::RecentFiles* recent_ = nullptr;
    std::shared_ptr<doc::PluginService> plugins_;
    std::unique_ptr<render::ShapeScene> scene_;
    render::Viewport* viewport_ = nullptr;
    LibraryDock* library_ = nullptr;
    LabelsDock* labels_ = nullptr;
    DesignDock* design_ = nullptr;
    LogDock* log_ = nullptr;
    QDockWidget* undoDock_ = nullptr;
    MonitorDock* monitor_ = nullptr;
    BatchDock* batch_ = nullptr;
    SceneController* controller_ = nullptr;
    GashOverlay* gash_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QActionGroup* colorModes_ = nullptr;
    QLabel* selectionLabel_ = nullptr;
    QByteArray defaultState_;
    QList<QDockWidget*> docks_;  ///< in dock-table order
    QString lastError_;
    int importsRunning_ = 0;
};

}  // namespace zm::gui
