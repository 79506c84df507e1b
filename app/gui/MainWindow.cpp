#include "gui/MainWindow.h"

#include "gui/BatchDock.h"
#include "gui/DesignDock.h"
#include "gui/DockTable.h"
#include "gui/GashOverlay.h"
#include "gui/LabelsDock.h"
#include "gui/LibraryDock.h"
#include "gui/LogDock.h"
#include "gui/MonitorDock.h"
#include "gui/PreferencesDialog.h"
#include "gui/SceneController.h"
#include "gui/SuggestionPanel.h"
#include "gui/WindowCapture.h"

#include "document/AnnotationJob.h"
#include "document/Autosave.h"
#include "document/EnergyJob.h"
#include "document/Log.h"
#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"
#include "document/RecentFiles.h"
#include "document/ShapeCatalog.h"
#include "document/ShapeImport.h"
#include "document/TermSettingsCheck.h"
#include "io/MeshIO.h"
#include "library/DefaultLibrary.h"
#include "render/OpenGL.h"
#include "render/ShapeScene.h"
#include "render/Viewport.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <QtConcurrent>

static void initStudioResources() { Q_INIT_RESOURCE(zoomorph); }

namespace zm::gui {

namespace {
QString projectFilter() {
    return MainWindow::tr("Zoomorph projects (*.%1)").arg(QLatin1String(doc::kProjectExtension));
}
bool isProjectPath(const QString& path) {
    return QFileInfo(path).suffix().compare(QLatin1String(doc::kProjectExtension), Qt::CaseInsensitive) == 0;
}
}  // namespace

MainWindow::MainWindow(const Options& options, QWidget* parent) : QMainWindow(parent), options_(options) {
    initStudioResources();
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/zoomorph.svg")));
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);

    doc_ = new doc::ProjectDocument(this);
    catalog_ = new doc::ShapeCatalog(this);
    recent_ = new doc::RecentFiles(this);
    autosave_ = new doc::Autosave(doc_, options.recoveryDir.isEmpty() ? doc::Autosave::defaultDirectory() : options.recoveryDir, this);
    autosave_->setIntervalMs(QSettings().value(QStringLiteral("autosave/minutes"), 5).toInt() * 60 * 1000);
    connect(autosave_, &doc::Autosave::failed, this,
            [](const QString& m) { doc::Log::warning(tr("Autosave failed: %1").arg(m)); });
    plugins_ = std::make_shared<doc::PluginService>(options.pluginPaths);

    scene_ = std::make_unique<render::ShapeScene>();
    viewport_ = new render::Viewport(this);
    viewport_->setObjectName(QStringLiteral("viewport"));
    viewport_->setScene(scene_.get());
    setCentralWidget(viewport_);
    connect(viewport_, &render::Viewport::openGLUnavailable, this, [this](const QString& reason) {
        doc::Log::warning(tr("3D view unavailable: %1").arg(reason));
        statusBar()->showMessage(tr("3D view unavailable: %1").arg(reason));
    });

    createDocks();
    createActions();
    createMenus();
    createStatusBar();
    controller_ = new SceneController(doc_, scene_.get(), viewport_, labels_, this);
    connect(design_, &DesignDock::evaluationFinished, controller_, &SceneController::showEvaluation);
    gash_ = new GashOverlay(doc_, scene_.get(), plugins_, action(QStringLiteral("actionShowGash")), this);
    connect(gash_, &GashOverlay::curvesChanged, this, [this](int segments, const QString& message) {
        if (segments < 0) statusBar()->showMessage(message, 8000);
    });
    connect(labels_, &LabelsDock::salienceBrushChanged, this, [this](bool on) {
        if (on) setColorMode(render::SceneColorMode::Salience);  // show what the salience brush paints
    });
    QAction* placement = action(QStringLiteral("actionShowPlacement"));
    connect(controller_, &SceneController::placementChanged, this, [placement](bool available) {
        placement->setEnabled(available);
        placement->setChecked(available);
    });
    connect(placement, &QAction::toggled, this, [this](bool on) { scene_->setPlacementVisible(on); });
    QAction* showResult = action(QStringLiteral("actionShowResult"));
    connect(controller_, &SceneController::resultChanged, this, [showResult](bool available) {
        showResult->setEnabled(available);
        if (available) showResult->setChecked(true);
    });
    controller_->showResult();
    connect(design_, &DesignDock::controlPreviewChanged, controller_, &SceneController::showControlPreview);
    connect(design_, &DesignDock::poseModeChanged, controller_, &SceneController::setPoseMode);
    design_->setCatalog(catalog_);
    // The monitor shows the document's result (after a run, an undo/redo, or opening a project).
    auto showHistory = [this] {
        if (design_->designJob()->isRunning()) return;
        if (const doc::DesignResult* r = doc_->result())
            monitor_->setHistory(r->history, tr("Refinement of %1 + %2: best energy per generation (%n generation(s))", nullptr,
                                                r->generations)
                                                 .arg(r->baseName, r->animalName));
        else
            monitor_->clear();
    };
    connect(doc_, &doc::ProjectDocument::resultChanged, this, showHistory);
    showHistory();
    connect(design_, &DesignDock::designStarted, this, [this] {
        monitor_->clear(tr("Designing…"));
        raiseDock(QStringLiteral("monitor"));
    });
    connect(design_, &DesignDock::designProgress, this,
            [this](int, const QString& stage, const std::vector<double>& history) { monitor_->setHistory(history, stage); });
    connect(design_, &DesignDock::designFinished, this, [this](const doc::DesignJobResult& r) {
        if (r.status == doc::DesignJobResult::Status::Ok) return;  // shown through resultChanged
        if (r.status == doc::DesignJobResult::Status::Cancelled)
            monitor_->setHistory(monitor_->history(), tr("Cancelled."));
        else
            monitor_->setHistory(monitor_->history(), tr("Failed: %1").arg(r.error));
    });

    connect(doc_, &doc::ProjectDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(doc_, &doc::ProjectDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(doc_, &doc::ProjectDocument::baseChanged, this, &MainWindow::updateSelectionStatus);
    connect(doc_, &doc::ProjectDocument::animalChanged, this, &MainWindow::updateSelectionStatus);
    connect(library_, &LibraryDock::shapeActivated, this, [this](const doc::ShapeSource& s) { useSource(s); });
    auto designShapes = [this] {  // the references of the Library's similarity sorts
        const doc::ProjectShape* b = doc_->findShape(doc_->baseId());
        const doc::ProjectShape* a = doc_->findShape(doc_->animalId());
        library_->setDesignShapes(b ? b->source : doc::ShapeSource{}, a ? a->source : doc::ShapeSource{});
    };
    connect(doc_, &doc::ProjectDocument::baseChanged, this, designShapes);
    connect(doc_, &doc::ProjectDocument::animalChanged, this, designShapes);
    connect(library_, &LibraryDock::importRequested, this, [this] { importMesh(); });
    connect(design_, &DesignDock::problem, this, &MainWindow::showError);
    connect(recent_, &doc::RecentFiles::changed, this, &MainWindow::updateRecentMenu);

    resize(1440, 900);
    defaultState_ = saveState();
    if (options.restoreLayout) {
        QSettings s;
        restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
        restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    }
    updateTitle();
    updateRecentMenu();
    updateSelectionStatus();

    doc::Log::info(tr("Zoomorph Studio %1 (Qt %2, VTK %3)").arg(QStringLiteral(ZM_VERSION), QString::fromLatin1(qVersion()),
                                                                 render::vtkVersionText()));
    doc::Log::info(tr("3D view: %1").arg(viewport_->openGLDescription()));
    const QStringList loaded = plugins_->describe();
    doc::Log::info(tr("Plugins: %n found", nullptr, static_cast<int>(loaded.size())));
    for (const QString& p : plugins_->problems()) doc::Log::warning(tr("Plugin: %1").arg(p));
    if (options.loadLibrary) catalog_->loadDefaultLibrary();
}

MainWindow::~MainWindow() {
    // Views first: they refer to the scene and the document.
    viewport_->setScene(nullptr);
    delete controller_;  // its handle overlay lives in the scene (destroyed before the children)
    controller_ = nullptr;
}

QAction* MainWindow::action(const QString& objectName) const { return findChild<QAction*>(objectName); }

void MainWindow::createDocks() {
    library_ = new LibraryDock(catalog_, this);
    labels_ = new LabelsDock(doc_, this);
    design_ = new DesignDock(doc_, plugins_, this);
    log_ = new LogDock(this);
    undoDock_ = new QDockWidget(tr("Undo History"), this);
    undoDock_->setObjectName(QStringLiteral("undoDock"));
    auto* undoView = new QUndoView(doc_->undoStack(), undoDock_);
    undoView->setObjectName(QStringLiteral("undoView"));
    undoView->setEmptyLabel(tr("<opened>"));
    undoDock_->setWidget(undoView);
    monitor_ = new MonitorDock(this);
    batch_ = new BatchDock(this);
    connect(batch_, &BatchDock::pairActivated, this, &MainWindow::openBatchPair);
    connect(labels_->suggestionPanel(), &SuggestionPanel::failed, this, [this](const QString& message) {
        showError(tr("Automatic annotation"),
                  tr("%1\nThe shape stays as it was: segment and label it by hand, or choose other settings and "
                     "press Suggest.").arg(message));
    });
    connect(labels_->suggestionPanel()->acceptButton(), &QPushButton::clicked, labels_, &LabelsDock::showSegments);
    connect(labels_->suggestionPanel(), &SuggestionPanel::suggested, this, [this](const QString& id) {
        if (const Shape* s = doc_->shape(id))
            doc::Log::info(tr("Suggested an annotation of %1: accept or discard it in the Labels dock.")
                               .arg(QString::fromStdString(s->name)));
    });

    placeDocks({{QStringLiteral("library"), library_}, {QStringLiteral("batch"), batch_}, {QStringLiteral("design"), design_},
                {QStringLiteral("labels"), labels_}, {QStringLiteral("log"), log_}, {QStringLiteral("undo"), undoDock_},
                {QStringLiteral("monitor"), monitor_}});
    resizeDocks({library_, design_}, {330, 420}, Qt::Horizontal);
    resizeDocks({log_}, {150}, Qt::Vertical);
}

void MainWindow::placeDocks(const QHash<QString, QDockWidget*>& built) {
    // Every row of the dock table has its dock, and nothing else is placed (DockTable.h).
    Q_ASSERT(built.size() == static_cast<qsizetype>(studioDocks().size()));
    for (const DockSpec& spec : studioDocks()) {
        QDockWidget* d = built.value(spec.id);
        Q_ASSERT(d && d->objectName() == spec.id + QLatin1String("Dock"));  // saved layouts find docks by this name
        docks_.append(d);
        if (spec.tabbedWith.isEmpty()) addDockWidget(spec.area, d);
        else tabifyDockWidget(dock(spec.tabbedWith), d);
        if (spec.startsHidden) d->hide();
    }
    raiseFrontDocks();
}

void MainWindow::raiseFrontDocks() {
    for (const DockSpec& spec : studioDocks())
        if (spec.inFront) dock(spec.id)->raise();
}

QDockWidget* MainWindow::dock(const QString& id) const {
    const qsizetype i = studioDockIds().indexOf(id);
    return i >= 0 && i < docks_.size() ? docks_[i] : nullptr;
}

QAction* MainWindow::addAction(QMenu* menu, const QString& name, const QString& text, const QKeySequence& shortcut,
                               const QString& icon) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    if (!shortcut.isEmpty()) a->setShortcut(shortcut);
    if (!icon.isEmpty()) a->setIcon(QIcon(QStringLiteral(":/icons/%1.svg").arg(icon)));
    if (menu) menu->addAction(a);
    return a;
}

void MainWindow::createActions() {
    // Created in createMenus (they belong to their menus); nothing global here.
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    connect(addAction(file, QStringLiteral("actionNew"), tr("&New Project"), QKeySequence::New), &QAction::triggered, this,
            [this] { newProject(); });
    connect(addAction(file, QStringLiteral("actionOpen"), tr("&Open…"), QKeySequence::Open, QStringLiteral("open")),
            &QAction::triggered, this, [this] {
                const QString path = QFileDialog::getOpenFileName(
                    this, tr("Open a project or a mesh"), QString(),
                    projectFilter() + QStringLiteral(";;") + doc::meshFileFilter());
                if (!path.isEmpty()) openPath(path);
            });
    connect(addAction(file, QStringLiteral("actionOpenBatch"), tr("Open &Batch…"), QKeySequence(tr("Ctrl+Shift+B"))),
            &QAction::triggered, this, [this] { openBatch(); });
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    recentMenu_->setObjectName(QStringLiteral("recentMenu"));
    file->addSeparator();
    connect(addAction(file, QStringLiteral("actionSave"), tr("&Save"), QKeySequence::Save, QStringLiteral("save")),
            &QAction::triggered, this, [this] { saveProject(); });
    connect(addAction(file, QStringLiteral("actionSaveAs"), tr("Save &As…"), QKeySequence::SaveAs), &QAction::triggered,
            this, [this] { saveProjectAs(); });
    file->addSeparator();
    connect(addAction(file, QStringLiteral("actionImport"), tr("&Import Mesh…"), QKeySequence(tr("Ctrl+I")),
                      QStringLiteral("import")),
            &QAction::triggered, this, [this] { importMesh(); });
    QAction* exportResult = addAction(file, QStringLiteral("actionExportResult"), tr("&Export Design Result…"),
                                      QKeySequence(tr("Ctrl+Shift+X")));
    exportResult->setEnabled(false);
    exportResult->setStatusTip(tr("Write the merged object to a mesh file (PLY, OBJ, STL or OFF) for printing"));
    connect(exportResult, &QAction::triggered, this, [this] { this->exportResult(); });
    connect(doc_, &doc::ProjectDocument::resultChanged, exportResult, [this, exportResult] { exportResult->setEnabled(doc_->result()); });
    connect(addAction(file, QStringLiteral("actionScreenshot"), tr("Save Scree&nshot…"), QKeySequence(tr("Ctrl+Shift+P")),
                      QStringLiteral("screenshot")),
            &QAction::triggered, this, &MainWindow::saveScreenshotDialog);
    file->addSeparator();
    connect(addAction(file, QStringLiteral("actionQuit"), tr("&Quit"), QKeySequence::Quit), &QAction::triggered, this,
            &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("actionUndo"));
    undo->setShortcut(QKeySequence(tr("Ctrl+Z")));
    undo->setIcon(QIcon(QStringLiteral(":/icons/undo.svg")));
    QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("actionRedo"));
    redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
    redo->setIcon(QIcon(QStringLiteral(":/icons/redo.svg")));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    connect(addAction(edit, QStringLiteral("actionPreferences"), tr("&Preferences…"), QKeySequence(tr("Ctrl+,"))),
            &QAction::triggered, this, [this] { PreferencesDialog(this).exec(); });

    QMenu* view = menuBar()->addMenu(tr("&View"));
    struct ViewEntry {
        const char* name;
        QString text;
        const char* key;
        const char* icon;
        render::StandardView v;
    };
    const ViewEntry views[] = {
        {"actionViewFront", tr("&Front View"), "Alt+1", "view-front", render::StandardView::Front},
        {"actionViewSide", tr("&Side View"), "Alt+2", "view-side", render::StandardView::Side},
        {"actionViewTop", tr("&Top View"), "Alt+3", "view-top", render::StandardView::Top},
        {"actionViewIso", tr("&Three-Quarter View"), "Alt+4", "view-iso", render::StandardView::Iso},
    };
    for (const ViewEntry& e : views) {
        const render::StandardView v = e.v;
        connect(addAction(view, QString::fromLatin1(e.name), e.text, QKeySequence(QString::fromLatin1(e.key)),
                          QString::fromLatin1(e.icon)),
                &QAction::triggered, this, [this, v] { setStandardView(v); });
    }
    connect(addAction(view, QStringLiteral("actionResetCamera"), tr("&Reset Camera"), QKeySequence(tr("Alt+0")),
                      QStringLiteral("view-reset")),
            &QAction::triggered, this, [this] { viewport_->resetCamera(); });
    view->addSeparator();
    colorModes_ = new QActionGroup(this);
    struct ModeEntry {
        const char* name;
        QString text;
        const char* key;
        render::SceneColorMode m;
    };
    const ModeEntry modes[] = {
        {"actionColorSegments", tr("Colour by &Segment"), "Ctrl+1", render::SceneColorMode::Segments},
        {"actionColorVdr", tr("Colour by &VDR Label"), "Ctrl+2", render::SceneColorMode::VdrLabels},
        {"actionColorSalience", tr("Colour by Sa&lience"), "Ctrl+3", render::SceneColorMode::Salience},
        {"actionColorPlain", tr("&Plain Colour"), "Ctrl+4", render::SceneColorMode::Plain},
    };
    for (const ModeEntry& e : modes) {
        QAction* a = addAction(view, QString::fromLatin1(e.name), e.text, QKeySequence(QString::fromLatin1(e.key)));
        a->setCheckable(true);
        a->setData(static_cast<int>(e.m));
        colorModes_->addAction(a);
        const render::SceneColorMode m = e.m;
        connect(a, &QAction::triggered, this, [this, m] { setColorMode(m); });
    }
    colorModes_->actions().first()->setChecked(true);
    QAction* skeleton = addAction(view, QStringLiteral("actionSkeleton"), tr("Show S&keleton"), QKeySequence(tr("Ctrl+K")),
                                  QStringLiteral("skeleton"));
    skeleton->setCheckable(true);
    skeleton->setChecked(true);
    connect(skeleton, &QAction::toggled, this, [this](bool on) { scene_->setSkeletonVisible(on); });
    QAction* placement = addAction(view, QStringLiteral("actionShowPlacement"), tr("Show &Evaluated Placement"),
                                   QKeySequence(tr("Ctrl+Shift+E")));
    placement->setCheckable(true);
    placement->setEnabled(false);
    placement->setStatusTip(tr("After \"Evaluate energy\": the animal where the design places it on the base, with "
                               "the parts that intrude into restricted zones in magenta"));
    QAction* gash = addAction(view, QStringLiteral("actionShowGash"), tr("Show &Gash Curves"), QKeySequence(tr("Ctrl+Shift+G")));
    gash->setCheckable(true);
    gash->setChecked(true);
    gash->setStatusTip(tr("Over the design result: the curves where the base surface cuts the animal, in red"));
    view->addSeparator();
    QMenu* docks = view->addMenu(tr("&Docks"));
    for (QDockWidget* d : docks_) docks->addAction(d->toggleViewAction());
    connect(addAction(view, QStringLiteral("actionResetLayout"), tr("Reset &Layout"), {}), &QAction::triggered, this,
            &MainWindow::resetLayout);

    QMenu* design = menuBar()->addMenu(tr("&Design"));
    QAction* evaluate = addAction(design, QStringLiteral("actionEvaluate"), tr("&Evaluate Energy"), QKeySequence(tr("Ctrl+E")),
                                  QStringLiteral("evaluate"));
    connect(evaluate, &QAction::triggered, this, [this] {
        raiseDock(QStringLiteral("design"));
        design_->evaluate();
    });
    QAction* cancel = addAction(design, QStringLiteral("actionCancel"), tr("&Cancel"), QKeySequence(tr("Ctrl+.")),
                                QStringLiteral("cancel"));
    connect(cancel, &QAction::triggered, design_, &DesignDock::cancel);
    design->addSeparator();
    QAction* runDesign = addAction(design, QStringLiteral("actionRunDesign"), tr("&Run Design"), QKeySequence(tr("Ctrl+R")),
                                   QStringLiteral("design"));
    runDesign->setStatusTip(tr("Search a placement, refine it with CMA-ES and merge the animal into the base"));
    connect(runDesign, &QAction::triggered, this, [this] {
        raiseDock(QStringLiteral("design"));
        design_->runDesign();
    });
    for (QAction* a : {design_->pauseAction(), design_->poseModeAction(), design_->refinePoseAction()}) design->addAction(a);
    QAction* refineFrom = addAction(design, QStringLiteral("actionRefineFromSelection"), tr("Re&fine from Selected Node"),
                                    QKeySequence(tr("Ctrl+Shift+F")));
    refineFrom->setStatusTip(tr("Refine the correspondence the current weights select in the cached search, and merge it"));
    connect(refineFrom, &QAction::triggered, this, [this] {
        raiseDock(QStringLiteral("design"));
        design_->refineFromSelection();
    });
    QAction* mergeControl = addAction(design, QStringLiteral("actionMergeControlled"), tr("&Merge Controlled Base Shape"),
                                      QKeySequence(tr("Ctrl+Shift+M")));
    mergeControl->setStatusTip(tr("Merge the animal into the base shape set with the base-stiffness slider"));
    connect(mergeControl, &QAction::triggered, this, [this] {
        raiseDock(QStringLiteral("design"));
        design_->mergeControlled();
    });
    QAction* showResult = addAction(design, QStringLiteral("actionShowResult"), tr("Show Design &Result"),
                                    QKeySequence(tr("Ctrl+Shift+R")));
    showResult->setCheckable(true);
    showResult->setChecked(true);
    showResult->setEnabled(false);
    showResult->setStatusTip(tr("Show the merged object instead of the base and the animal"));
    connect(showResult, &QAction::toggled, this, [this](bool on) { scene_->setResultVisible(on); });
    design->setToolTipsVisible(true);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    connect(addAction(help, QStringLiteral("actionPlugins"), tr("&Plugins…"), {}), &QAction::triggered, this,
            &MainWindow::showPlugins);
    connect(addAction(help, QStringLiteral("actionAbout"), tr("&About Zoomorph Studio"), {}), &QAction::triggered, this,
            &MainWindow::showAbout);
    connect(addAction(help, QStringLiteral("actionAboutQt"), tr("About &Qt"), {}), &QAction::triggered, qApp,
            &QApplication::aboutQt);

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    tools->setIconSize(QSize(22, 22));
    tools->addAction(action(QStringLiteral("actionOpen")));
    tools->addAction(action(QStringLiteral("actionSave")));
    tools->addAction(action(QStringLiteral("actionImport")));
    tools->addSeparator();
    tools->addAction(undo);
    tools->addAction(redo);
    tools->addSeparator();
    for (const char* n : {"actionViewFront", "actionViewSide", "actionViewTop", "actionViewIso", "actionResetCamera"})
        tools->addAction(action(QString::fromLatin1(n)));
    tools->addAction(skeleton);
    tools->addSeparator();
    tools->addAction(evaluate);
    tools->addAction(action(QStringLiteral("actionRunDesign")));
    tools->addAction(design_->pauseAction());
    tools->addAction(action(QStringLiteral("actionCancel")));
    tools->addAction(design_->poseModeAction());
}

void MainWindow::createStatusBar() {
    selectionLabel_ = new QLabel(this);
    selectionLabel_->setObjectName(QStringLiteral("selectionLabel"));
    statusBar()->addPermanentWidget(selectionLabel_);
    statusBar()->showMessage(tr("Ready"), 3000);
}

void MainWindow::updateTitle() {
    setWindowTitle(tr("%1[*] — Zoomorph Studio").arg(doc_->displayName()));
    setWindowModified(doc_->isModified());
}

void MainWindow::updateSelectionStatus() {
    auto name = [](const zm::Shape* s) { return s ? QString::fromStdString(s->name) : tr("none"); };
    selectionLabel_->setText(tr("Base: %1 · Animal: %2").arg(name(doc_->base()), name(doc_->animal())));
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = recent_->files();
    for (const QString& f : files) {
        QAction* a = recentMenu_->addAction(QFileInfo(f).fileName());
        a->setToolTip(f);
        a->setStatusTip(f);
        connect(a, &QAction::triggered, this, [this, f] { openPath(f); });
    }
    if (files.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
    recentMenu_->addSeparator();
    connect(recentMenu_->addAction(tr("Clear Menu")), &QAction::triggered, recent_, &doc::RecentFiles::clear);
}

void MainWindow::showError(const QString& title, const QString& text) {
    lastError_ = text;
    doc::Log::error(text);
    statusBar()->showMessage(text, 8000);
    emit errorShown(title, text);
    // Window-modal and non-blocking: a script or test driving the window goes on.
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("errorMessage"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::WindowModal);
    box->open();
}

void MainWindow::reportTermSettings(const QStringList& problems) {
    if (problems.isEmpty()) return;
    // One box (and Log entry) for all of them: the rest of the project opened as saved.
    showError(tr("Open project"), tr("The project was opened; some of its design settings could not be used:\n%1")
                                      .arg(problems.join(QLatin1Char('\n'))));
}

bool MainWindow::maybeSave() {
    if (!doc_->isModified()) return true;
    if (!options_.interactive) return true;
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"),
                                              tr("The project \"%1\" has unsaved changes. Save them?").arg(doc_->displayName()),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save) return saveProject();
    return true;
}

// ---- files

bool MainWindow::newProject() {
    if (!maybeSave()) return false;
    doc_->clear();
    autosave_->discard();
    doc::Log::info(tr("New project."));
    return true;
}

bool MainWindow::openPath(const QString& path, bool wait) {
    if (isProjectPath(path)) return openProject(path);
    return importMesh(path, wait);
}

bool MainWindow::openProject(const QString& path) {
    if (!maybeSave()) return false;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
        QStringList warnings;
        const QString absolute = QFileInfo(path).absoluteFilePath();
        doc::ProjectContents c = doc::loadProject(path, catalog_->resolver(), nullptr, &warnings);
        warnings += doc::checkTermSettings(c, doc::designTermsOf(plugins_->host()), absolute);
        QApplication::restoreOverrideCursor();
        doc_->setContents(std::move(c), absolute);
        recent_->add(path);
        autosave_->discard();
        doc::Log::info(tr("Opened project %1.").arg(path));
        statusBar()->showMessage(tr("Opened %1").arg(path), 4000);
        reportTermSettings(warnings);
        return true;
    } catch (const std::exception& e) {
        QApplication::restoreOverrideCursor();
        showError(tr("Open project"), tr("The project could not be opened; nothing was changed.\n%1").arg(QString::fromUtf8(e.what())));
        return false;
    }
}

bool MainWindow::saveProject() {
    if (doc_->filePath().isEmpty()) return saveProjectAs();
    return saveProjectAs(doc_->filePath());
}

bool MainWindow::saveProjectAs(const QString& requested) {
    QString path = requested;
    if (path.isEmpty()) {
        path = QFileDialog::getSaveFileName(this, tr("Save project"), doc_->filePath(), projectFilter());
        if (path.isEmpty()) return false;
        if (QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + QLatin1String(doc::kProjectExtension);
    }
    try {
        doc::saveProject(doc_->contents(), path);
    } catch (const std::exception& e) {
        showError(tr("Save project"), tr("The project could not be saved.\n%1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    doc_->markSaved(QFileInfo(path).absoluteFilePath());
    recent_->add(path);
    autosave_->discard();
    doc::Log::info(tr("Saved project %1.").arg(path));
    statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
    return true;
}

bool MainWindow::exportResult(const QString& requested) {
    const doc::DesignResult* r = doc_->result();
    if (!r) {
        showError(tr("Export design result"), tr("There is no design result yet: run the design first (Ctrl+R)."));
        return false;
    }
    QString path = requested;
    if (path.isEmpty()) {
        path = QFileDialog::getSaveFileName(this, tr("Export the design result"),
                                            tr("%1-%2.ply").arg(r->animalName, r->baseName),
                                            tr("Meshes (*.ply *.obj *.stl *.off)"));
        if (path.isEmpty()) return false;
    }
    const std::optional<MeshFormat> format = formatFromPath(path.toStdString());
    if (!format || *format == MeshFormat::Gltf || *format == MeshFormat::Glb) {
        showError(tr("Export design result"), tr("%1: cannot write this format (use .ply, .obj, .stl or .off)").arg(path));
        return false;
    }
    try {
        writeMesh(QFile::encodeName(path).toStdString(), r->mesh);
    } catch (const std::exception& e) {
        showError(tr("Export design result"), tr("The result could not be written.\n%1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    doc::Log::info(tr("Exported the design result (%1 faces) to %2.").arg(r->mesh.faceCount()).arg(path));
    statusBar()->showMessage(tr("Exported %1").arg(path), 4000);
    return true;
}

bool MainWindow::importMesh(const QString& requested, bool wait) {
    QString path = requested;
    if (path.isEmpty()) {
        path = QFileDialog::getOpenFileName(this, tr("Import a mesh"), QString(), doc::meshFileFilter());
        if (path.isEmpty()) return false;
    }
    doc::Log::info(tr("Importing %1…").arg(path));
    if (wait) {
        const doc::ImportResult r = doc::importShapeFile(path);
        finishImport(r);
        return r.ok;
    }
    ++importsRunning_;
    auto* watcher = new QFutureWatcher<doc::ImportResult>(this);
    connect(watcher, &QFutureWatcher<doc::ImportResult>::finished, this, [this, watcher] {
        --importsRunning_;
        finishImport(watcher->result());
        watcher->deleteLater();
    });
    watcher->setFuture(QtConcurrent::run(doc::importShapeFile, path));
    return true;
}

void MainWindow::finishImport(const doc::ImportResult& r) {
    if (!r.ok) {
        showError(tr("Import mesh"), tr("The mesh could not be imported; nothing was changed.\n%1").arg(r.error));
        emit importFinished(false);
        return;
    }
    for (const QString& w : r.warnings) doc::Log::warning(tr("%1: %2").arg(QFileInfo(r.path).fileName(), w));
    const doc::ShapeSource source = doc::ShapeSource::file(r.path);
    catalog_->addShape(source, r.shape);
    library_->select(source);
    const QString id = doc_->openShape(source, r.shape);
    recent_->add(r.path);
    doc::Log::info(tr("Imported %1 (%2 faces) as the %3.")
                       .arg(r.path)
                       .arg(r.shape.mesh.faceCount())
                       .arg(r.shape.annotations.role == ShapeRole::Animal ? tr("animal") : tr("base")));
    if (r.needsAnnotation) suggestAnnotation(id, r);
    emit importFinished(true);
}

void MainWindow::suggestAnnotation(const QString& id, const doc::ImportResult& r) {
    // The label editor opens on the new shape with its automatic annotation running; the
    // result arrives as a suggestion in the Labels dock (SuggestionPanel.h).
    labels_->setTargetSlot(r.shape.annotations.role == ShapeRole::Animal ? render::AnimalSlot : render::BaseSlot);
    raiseDock(QStringLiteral("labels"));
    labels_->showSuggestion();
    doc::AnnotationRequest request;
    request.shapeId = id;
    request.file = r.path;
    request.shape = r.shape;
    request.role = r.shape.annotations.role;
    request.category = r.shape.annotations.category;
    request.up = r.knownUp;
    request.keepSegmentation = r.hadSegmentation;
    if (labels_->suggestionPanel()->start(std::move(request)))
        doc::Log::info(tr("Annotating %1 automatically (upright, segments, names, labels, salience)…").arg(r.path));
}

bool MainWindow::useShape(const QString& nameOrPath, bool asAnimal) {
    const auto as = asAnimal ? doc::ProjectDocument::OpenAs::Animal : doc::ProjectDocument::OpenAs::Base;
    if (isDefaultLibraryName(nameOrPath.toStdString())) {
        const doc::ShapeSource source = doc::ShapeSource::library(nameOrPath);
        try {
            doc_->openShape(source, *catalog_->shapeFor(source), as);
            doc::Log::info(tr("Using %1 as the %2.").arg(nameOrPath, asAnimal ? tr("animal") : tr("base")));
            return true;
        } catch (const std::exception& e) {
            showError(tr("Open shape"), QString::fromUtf8(e.what()));
            return false;
        }
    }
    if (!QFileInfo::exists(nameOrPath)) {
        QStringList names;
        for (const std::string& n : defaultLibraryNames()) names << QString::fromStdString(n);
        showError(tr("Open shape"), tr("\"%1\" is neither a default-library shape (%2) nor a file.")
                                        .arg(nameOrPath, names.join(QStringLiteral(", "))));
        return false;
    }
    const doc::ImportResult r = doc::importShapeFile(nameOrPath);
    if (!r.ok) {
        showError(tr("Import mesh"), tr("The mesh could not be imported; nothing was changed.\n%1").arg(r.error));
        return false;
    }
    for (const QString& w : r.warnings) doc::Log::warning(tr("%1: %2").arg(QFileInfo(r.path).fileName(), w));
    const doc::ShapeSource source = doc::ShapeSource::file(r.path);
    catalog_->addShape(source, r.shape);
    doc_->openShape(source, r.shape, as);
    return true;
}

bool MainWindow::useSource(const doc::ShapeSource& source) {
    try {
        const auto shape = catalog_->shapeFor(source);
        doc_->openShape(source, *shape);
        doc::Log::info(tr("Using %1 as the %2.")
                           .arg(QString::fromStdString(shape->name),
                                shape->annotations.role == ShapeRole::Animal ? tr("animal") : tr("base")));
        return true;
    } catch (const std::exception& e) {
        showError(tr("Open shape"), QString::fromUtf8(e.what()));
        return false;
    }
}

// ---- view

void MainWindow::setColorMode(render::SceneColorMode mode) {
    scene_->setColorMode(mode);
    for (QAction* a : colorModes_->actions())
        if (a->data().toInt() == static_cast<int>(mode)) a->setChecked(true);
}

void MainWindow::setStandardView(render::StandardView view) { viewport_->setStandardView(view); }

void MainWindow::raiseDock(const QString& name) {
    QDockWidget* d = dock(name);
    if (!d) return;
    d->show();
    d->raise();
}

void MainWindow::resetLayout() {
    restoreState(defaultState_);
    for (QDockWidget* d : docks_) {
        d->setFloating(false);
        if (!findStudioDock(d->objectName().chopped(4))->startsHidden) d->show();
    }
    raiseFrontDocks();
}

// ---- recovery

bool MainWindow::offerRecovery() {
    const QString dir = options_.recoveryDir.isEmpty() ? doc::Autosave::defaultDirectory() : options_.recoveryDir;
    QStringList files = doc::Autosave::orphanedRecoveryFiles(dir);
    files.removeAll(autosave_->recoveryFile());
    if (files.isEmpty()) return false;
    const QString newest = files.first();  // sorted by time, newest first
    doc::RecoveryInfo info;
    doc::ProjectContents contents;
    QStringList termWarnings;
    try {
        contents = doc::loadProject(newest, catalog_->resolver(), &info, &termWarnings);
        termWarnings += doc::checkTermSettings(contents, doc::designTermsOf(plugins_->host()), newest);
    } catch (const std::exception& e) {
        doc::Log::warning(tr("An autosaved project could not be read and was removed: %1").arg(QString::fromUtf8(e.what())));
        for (const QString& f : files) doc::Autosave::removeRecoveryFile(f);
        return false;
    }
    if (options_.interactive) {
        const QString what = info.originalPath.isEmpty() ? tr("an untitled project") : info.originalPath;
        const auto answer = QMessageBox::question(
            this, tr("Recover unsaved work"),
            tr("Zoomorph Studio did not exit normally. Recover the autosaved state of %1 from %2?")
                .arg(what, QLocale().toString(info.savedAt, QLocale::ShortFormat)),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
        if (answer != QMessageBox::Yes) {
            for (const QString& f : files) doc::Autosave::removeRecoveryFile(f);
            doc::Log::info(tr("Autosaved work discarded."));
            return false;
        }
    }
    doc_->setContents(std::move(contents), info.originalPath);
    doc_->markRecovered();
    for (const QString& f : files) doc::Autosave::removeRecoveryFile(f);
    autosave_->saveNow(true);
    doc::Log::info(tr("Recovered autosaved work (%1).").arg(QLocale().toString(info.savedAt, QLocale::ShortFormat)));
    reportTermSettings(termWarnings);
    return true;
}

// ---- capture, idle

QImage MainWindow::capture() { return captureWindow(this); }

bool MainWindow::isBusy() const {
    return catalog_->isLoading() || importsRunning_ > 0 || design_->isBusy() || (gash_ && gash_->isRunning()) ||
           labels_->suggestionPanel()->isRunning();  // an imported mesh being annotated
}

void MainWindow::whenIdle(std::function<void(bool)> fn, int timeoutMs) {
    auto* timer = new QTimer(this);
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    auto quiet = std::make_shared<int>(0);
    connect(timer, &QTimer::timeout, this, [this, timer, clock, quiet, fn, timeoutMs] {
        // Idle for a few consecutive ticks, so queued results and repaints have landed.
        *quiet = isBusy() ? 0 : *quiet + 1;
        const bool timedOut = clock->elapsed() > timeoutMs;
        if (*quiet < 3 && !timedOut) return;
        timer->stop();
        timer->deleteLater();
        fn(!timedOut || !isBusy());
    });
    timer->start(100);
}

void MainWindow::saveScreenshotDialog() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), QStringLiteral("zoomorph.png"),
                                                tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    if (!capture().save(path, "PNG")) showError(tr("Save screenshot"), tr("%1: could not be written").arg(path));
    else doc::Log::info(tr("Screenshot saved to %1.").arg(path));
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About Zoomorph Studio"),
                       tr("<h3>Zoomorph Studio %1</h3>"
                          "<p>Computational zoomorphic design: merging a man-made base shape with an animal into one "
                          "object that keeps the base's function, after Duncan et al., \"Zoomorphic Design\" "
                          "(SIGGRAPH 2015).</p>"
                          "<p>Qt %2 · VTK %3<br>3D view: %4</p>")
                           .arg(QStringLiteral(ZM_VERSION), QString::fromLatin1(qVersion()), render::vtkVersionText(),
                                viewport_->openGLDescription().toHtmlEscaped()));
}

void MainWindow::showPlugins() {
    const QStringList lines = plugins_->describe();
    QMessageBox::information(this, tr("Plugins"),
                             lines.isEmpty() ? tr("No plugins were found.") : lines.join(QLatin1Char('\n')));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    if (design_->job()->isRunning()) design_->cancel();
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    autosave_->discard();  // a clean exit: nothing to recover
    event->accept();
}

}  // namespace zm::gui
