// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: menus, docks, and the traffic with the simulation thread.
#include "MainWindow.h"

#include "construction/Markers.h"
#include "construction/MeshImport.h"
#include "construction/Mirror.h"
#include "construction/Posing.h"
#include "editing/ElementTree.h"
#include "editing/ModelEditing.h"
#include "editing/ModelTextEdits.h"

#include "config/Corrections.h"

#include "EditorPanel.h"
#include "ModelEditor.h"
#include "MovieWriter.h"
#include "OffscreenRenderer.h"
#include "OptimisationDock.h"
#include "PlotDock.h"
#include "ViewControl.h"

#include <assimp/version.h>

#include <QAction>
#include <algorithm>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QToolBar>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace gaitsym::gui {

namespace {
constexpr int kMaxRecent = 10;

// The platform's key for a standard action, or ours where the platform has none.
QList<QKeySequence> standardKeys(QKeySequence::StandardKey key, const char *fallback = nullptr)
{
    const QList<QKeySequence> keys = QKeySequence::keyBindings(key);
    return keys.isEmpty() && fallback ? QList<QKeySequence>{QKeySequence(fallback)} : keys;
}

QAction *addWithKeys(QMenu *menu, const QString &text, const QList<QKeySequence> &keys)
{
    QAction *a = menu->addAction(text);
    a->setShortcuts(keys);
    return a;
}
} // namespace

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent)
{
    setAcceptDrops(true);
    m_viewport = new Viewport(this);

    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_banner = new QWidget(central);
    auto *bannerLayout = new QHBoxLayout(m_banner);
    m_bannerText = new QLabel(m_banner);
    auto *bannerReload = new QPushButton("Reload", m_banner);
    auto *bannerIgnore = new QPushButton("Ignore", m_banner);
    bannerLayout->addWidget(m_bannerText, 1);
    bannerLayout->addWidget(bannerReload);
    bannerLayout->addWidget(bannerIgnore);
    m_banner->setStyleSheet("background: #fff3c4;");
    m_banner->hide();
    connect(bannerReload, &QPushButton::clicked, this, &MainWindow::reload);
    connect(bannerIgnore, &QPushButton::clicked, m_banner, &QWidget::hide);
    layout->addWidget(m_banner);
    layout->addWidget(m_viewport, 1);
    // The run's readout has a line of its own under the view, so that the status bar's
    // messages (the 3D cursor's coordinates) have the whole width.
    m_readout = new QLabel("No model", central);
    m_readout->setObjectName("Readout");
    m_readout->setContentsMargins(6, 2, 6, 2);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_readout);
    setCentralWidget(central);

    m_fps = new QLabel(this);
    m_fps->setObjectName("FramesPerSecond");
    statusBar()->addPermanentWidget(m_fps);
    m_fpsTimer.setInterval(1000);
    connect(&m_fpsTimer, &QTimer::timeout, this, &MainWindow::updateFps);

    buildDocks();
    buildElementDock();
    m_document = new ModelDocument(m_editor, this);
    connect(m_document, &ModelDocument::pathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &ModelDocument::fileChanged, this, &MainWindow::fileChangedOnDisk);
    connect(m_document, &ModelDocument::saved, this, [this](const QString &path) {
        statusBar()->showMessage("Saved " + path, 3000);
        addRecent(path);
        m_banner->hide();
    });
    connect(m_editor->document(), &QTextDocument::modificationChanged, this,
            &QWidget::setWindowModified);
    updateTitle();
    buildMenus();

    m_worker = new SimulationWorker();
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(m_worker, &SimulationWorker::loaded, this, &MainWindow::onLoaded);
    connect(m_worker, &SimulationWorker::loadFailed, this, &MainWindow::onLoadFailed);
    connect(m_worker, &SimulationWorker::frame, this, &MainWindow::onFrame);
    m_thread.setObjectName("simulation");
    m_thread.start();
    QMetaObject::invokeMethod(m_worker, "setStride", Qt::QueuedConnection, Q_ARG(int, m_stride));
    buildPlotDock();
    buildViewDock();
    // Any dock can be closed, and the window's layout is kept across runs: the View menu's
    // Panels bring a closed one back.
    QMenu *panels = m_viewMenu->addMenu("&Panels");
    for (QDockWidget *dock : findChildren<QDockWidget *>())
        panels->addAction(dock->toggleViewAction());
    connectCursor();

    applyPreferences(Preferences::load());
    connect(m_viewport, &Viewport::cameraChanged, this, [this] {
        m_viewControl->setCurrentDirection(render::viewDirection(m_viewport->camera()));
        if (m_recordedFrames >= 0 && m_recordAction && m_recordAction->isChecked())
            QMetaObject::invokeMethod(m_worker, "updateRecordingCamera", Qt::QueuedConnection,
                                      Q_ARG(gaitsym::render::Camera, m_viewport->drawnCamera()),
                                      Q_ARG(gaitsym::render::RenderStyle, m_viewport->style()));
    });
    connect(m_worker, &SimulationWorker::recorded, this, [this](int frames, const QString &last) {
        m_recordedFrames = frames;
        statusBar()->showMessage(QString("Recording: %1 frames (last %2)").arg(frames).arg(last));
    });
    connect(m_worker, &SimulationWorker::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 10000); });

    // The window's size, place and layout as the user left them (1200 × 800 the first time).
    QSettings settings;
    if (!restoreGeometry(settings.value("MainWindowGeometry").toByteArray()))
        resize(1200, 800);
    restoreState(settings.value("MainWindowState").toByteArray());
    updateRecentMenu();
}

MainWindow::~MainWindow()
{
    m_thread.quit();
    m_thread.wait();
}

void MainWindow::buildDocks()
{
    auto *statusDock = new QDockWidget("Status", this);
    statusDock->setObjectName("StatusDock");
    m_status = new QListWidget(statusDock);
    m_status->setWordWrap(true);
    statusDock->setWidget(m_status);
    addDockWidget(Qt::BottomDockWidgetArea, statusDock);
    connect(m_status, &QListWidget::itemActivated, this, &MainWindow::diagnosticActivated);
    connect(m_status, &QListWidget::itemClicked, this, &MainWindow::diagnosticActivated);

    auto *editorDock = new QDockWidget("Model file", this);
    editorDock->setObjectName("EditorDock");
    m_editorPanel = new EditorPanel(editorDock);
    m_editor = m_editorPanel->editor();
    editorDock->setWidget(m_editorPanel);
    addDockWidget(Qt::RightDockWidgetArea, editorDock);
    resizeDocks({statusDock}, {150}, Qt::Vertical);
    resizeDocks({editorDock}, {380}, Qt::Horizontal);
    connect(m_editorPanel, &EditorPanel::applyClicked, this, &MainWindow::applyEditor);
    connect(m_editorPanel, &EditorPanel::saveClicked, this, &MainWindow::saveEditor);
    connect(m_editorPanel, &EditorPanel::saveAsClicked, this, &MainWindow::saveEditorAs);
    connect(m_editorPanel, &EditorPanel::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 3000); });
}

void MainWindow::buildElementDock()
{
    auto *dock = new QDockWidget("Elements", this);
    dock->setObjectName("ElementsDock");
    m_elementTree = new ElementTree(m_editor, dock);
    dock->setWidget(m_elementTree);
    addDockWidget(Qt::LeftDockWidgetArea, dock);
    resizeDocks({dock}, {240}, Qt::Horizontal);
    // The tree's selection is the viewport's, and a click in the viewport selects in the tree.
    connect(m_elementTree, &ElementTree::selectionChanged, this, [this] {
        selectionToViewport();
        updateModelActions();
    });
    connect(m_viewport, &Viewport::elementClicked, this, [this](const render::ElementKey &key) {
        const QString kind = elementName(key.kind), id = QString::fromStdString(key.id);
        if (!m_elementTree->selectElement(kind, id))
            statusBar()->showMessage(
                QString("%1 %2 is not in the editor's text as it is now").arg(kind, id), 5000);
    });
    // Its context menu is the Model menu, the same actions.
    QTreeWidget *tree = m_elementTree->tree();
    tree->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(tree, &QWidget::customContextMenuRequested, this, [this, tree](const QPoint &at) {
        if (QTreeWidgetItem *item = tree->itemAt(at))
            tree->setCurrentItem(item);
        m_modelMenu->exec(tree->viewport()->mapToGlobal(at));
    });
    // A double-click edits the element.
    connect(m_elementTree, &ElementTree::editRequested, this, [this](const ElementRef &element) {
        m_modelEditing->editElement({element.kind, element.id, element.index});
    });
    // A load changes which elements can write dump files.
    connect(this, &MainWindow::modelLoaded, this, &MainWindow::updateModelActions);
}

void MainWindow::selectionToViewport()
{
    const std::optional<ElementRef> selected = m_elementTree->selectedElement();
    const auto kind = selected ? drawnKind(selected->kind) : std::nullopt;
    std::optional<render::ElementKey> key;
    if (kind)
        key = render::ElementKey{*kind, selected->id.toStdString()};
    if (key != m_viewport->style().selected) {
        m_viewport->style().selected = key;
        m_viewport->update();
    }
}

void MainWindow::buildModelMenu()
{
    m_modelMenu = menuBar()->addMenu("&Model");
    // New Element ▸ …, Edit, Rename, Duplicate and Delete.
    m_modelEditing->addActions(m_modelMenu);
    m_modelMenu->addSeparator();
    m_meshImport->addAction(m_modelMenu);
    m_mirror->addActions(m_modelMenu);
    // The Pose panel: its bodies drawn by the simulation thread, reread after each load.
    m_pose = new PosePanel(
        m_modelEditing, m_editor,
        {[this] { return m_document->path(); }, [this] { return m_preferences.graphicsPath; },
         [this](const std::map<std::string, BodyPose> &poses) {
             // A model that has run goes back to t = 0 first (the simulation thread's order).
             if (m_lastStatus.steps > 0 || m_lastStatus.running)
                 restartSimulation();
             QMetaObject::invokeMethod(m_worker, [w = m_worker, poses] { w->showPose(poses); });
         }},
        this);
    m_pose->addAction(m_modelMenu);
    connect(this, &MainWindow::modelLoaded, m_pose, &PosePanel::modelLoaded);
    connect(m_pose, &PosePanel::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 5000); });
    m_modelMenu->addSeparator();
    // New Marker at Cursor, Move Marker to Cursor, and marker files.
    m_markers->addActions(m_modelMenu);
    m_modelMenu->addSeparator();
    // Show or hide the selected element in the viewport: a view setting, not an edit.
    m_visibleAction = m_modelMenu->addAction("&Visible");
    m_visibleAction->setCheckable(true);
    m_visibleAction->setToolTip("Show the selected element in the view, or hide it");
    connect(m_visibleAction, &QAction::triggered, this, [this](bool on) {
        const std::optional<ElementRef> selected = m_elementTree->selectedElement();
        const auto kind = selected ? drawnKind(selected->kind) : std::nullopt;
        if (!kind)
            return;
        const render::ElementKey key{*kind, selected->id.toStdString()};
        if (on)
            m_viewport->style().hidden.erase(key);
        else
            m_viewport->style().hidden.insert(key);
        m_viewport->update();
    });
    // The selected element in or out of the dump files' selection (Output Selection…'s list).
    m_dumpAction = m_modelMenu->addAction("Write a &Dump File");
    m_dumpAction->setCheckable(true);
    connect(m_dumpAction, &QAction::triggered, this, [this](bool on) {
        const std::optional<ElementRef> selected = m_elementTree->selectedElement();
        if (!selected || !m_info.dumpable.contains(selected->id))
            return;
        QStringList ids = m_dumpIds;
        ids.removeAll(selected->id);
        if (on)
            ids.push_back(selected->id);
        setDumps(ids, m_dumpFolder);
        statusBar()->showMessage(
            (on ? "Writing a dump file for " : "No dump file for ") + selected->id, 5000);
    });
    m_modelMenu->addSeparator();
    updateModelActions();
}

void MainWindow::updateModelActions()
{
    if (!m_modelMenu || !m_elementTree)
        return;
    const std::optional<ElementRef> selected = m_elementTree->selectedElement();
    const auto kind = selected ? drawnKind(selected->kind) : std::nullopt;
    m_visibleAction->setEnabled(kind.has_value());
    m_visibleAction->setChecked(kind &&
                                !m_viewport->style().isHidden(*kind, selected->id.toStdString()));
    // The kinds whose elements write dump files (-on), once the loaded model has the element.
    static const QStringList dumpKinds = {"BODY",   "JOINT",    "GEOM",      "MUSCLE",
                                          "DRIVER", "REPORTER", "DATATARGET"};
    const bool dumpKind = selected && dumpKinds.contains(selected->kind);
    const bool loaded = selected && m_info.dumpable.contains(selected->id);
    m_dumpAction->setEnabled(dumpKind && loaded);
    m_dumpAction->setChecked(dumpKind && loaded && m_dumpIds.contains(selected->id));
    m_dumpAction->setToolTip(dumpKind && !loaded
                                 ? "Apply the text first: the loaded model has no " + selected->id
                                 : "Write the selected element's dump file while running");
}

void MainWindow::buildEditMenu()
{
    QMenu *edit = m_editMenu = menuBar()->addMenu("&Edit");
    QAction *undo = addWithKeys(edit, "&Undo", standardKeys(QKeySequence::Undo, "Ctrl+Z"));
    QAction *redo = addWithKeys(edit, "&Redo", standardKeys(QKeySequence::Redo, "Ctrl+Shift+Z"));
    connect(undo, &QAction::triggered, m_editor, &QPlainTextEdit::undo);
    connect(redo, &QAction::triggered, m_editor, &QPlainTextEdit::redo);
    undo->setEnabled(false);
    redo->setEnabled(false);
    connect(m_editor, &QPlainTextEdit::undoAvailable, undo, &QAction::setEnabled);
    connect(m_editor, &QPlainTextEdit::redoAvailable, redo, &QAction::setEnabled);
    buildElementCommands(undo, redo);
    edit->addSeparator();
    connect(addWithKeys(edit, "&Find…", standardKeys(QKeySequence::Find, "Ctrl+F")),
            &QAction::triggered, m_editorPanel, &EditorPanel::showFindBar);
    connect(addWithKeys(edit, "Find &Next", standardKeys(QKeySequence::FindNext, "F3")),
            &QAction::triggered, this, [this] { m_editorPanel->find(false); });
    connect(
        addWithKeys(edit, "Find &Previous", standardKeys(QKeySequence::FindPrevious, "Shift+F3")),
        &QAction::triggered, this, [this] { m_editorPanel->find(true); });
    QAction *wrap = edit->addAction("&Wrap Lines");
    wrap->setCheckable(true);
    wrap->setChecked(m_editorPanel->wrapsLines());
    connect(wrap, &QAction::toggled, m_editorPanel, &EditorPanel::setWrapLines);
    edit->addSeparator();
    edit->addAction("&Apply", QKeySequence("Ctrl+Return"), this, &MainWindow::applyEditor);
    // The plausibility warning selected in the status window, silenced by an edit of IOCONTROL
    // (also in the status window's context menu).
    m_ignoreWarningAction =
        edit->addAction("&Ignore Warning in This Model", this, &MainWindow::ignoreSelectedWarning);
    m_ignoreWarningAction->setEnabled(false);
    m_status->setContextMenuPolicy(Qt::ActionsContextMenu);
    m_status->addAction(m_ignoreWarningAction);
    connect(m_status, &QListWidget::currentItemChanged, this, [this](QListWidgetItem *current) {
        m_ignoreWarningAction->setEnabled(current &&
                                          !current->data(Qt::UserRole + 2).toString().isEmpty());
    });
}

void MainWindow::ignoreSelectedWarning()
{
    QListWidgetItem *item = m_status->currentItem();
    const QString check = item ? item->data(Qt::UserRole + 2).toString() : QString();
    if (check.isEmpty()) {
        statusBar()->showMessage("Select a plausibility warning in the status window first", 5000);
        return;
    }
    QString why;
    const auto edit = ignoreWarningEdit(m_editor->toPlainText(), check, &why);
    if (!edit) {
        statusBar()->showMessage("Cannot ignore " + check + ": " + why, 5000);
        return;
    }
    // One undo step in the editor, then applied as Apply does; Save keeps it.
    applyTextEdit(*m_editor, *edit);
    statusBar()->showMessage("Ignoring " + check + " in this model (IOCONTROL IgnoreWarnings)",
                             5000);
    applyEditor();
}

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu("&File");
    connect(addWithKeys(file, "&New", standardKeys(QKeySequence::New, "Ctrl+N")),
            &QAction::triggered, this, &MainWindow::newModel);
    file->addAction("New from &Geometry…", QKeySequence("Ctrl+Shift+N"), this,
                    &MainWindow::newFromGeometryDialog);
    connect(addWithKeys(file, "&Open…", standardKeys(QKeySequence::Open)), &QAction::triggered,
            this, &MainWindow::openDialog);
    m_recentMenu = file->addMenu("Open &Recent");
    file->addSeparator();
    m_optimisation = new OptimisationDock(this);
    addDockWidget(Qt::RightDockWidgetArea, m_optimisation);
    m_optimisation->hide(); // until a folder is opened (or the saved layout shows it)
    m_optimisation->addActions(file, [this](const QString &start) {
        return fileNamePrompts().existingFolder(
            this, "Open an optimisation output folder (gaitsym optimise --output-dir)",
            start.isEmpty() ? QFileInfo(m_file).absolutePath() : start, QString());
    });
    connect(m_optimisation, &OptimisationDock::openModel, this, &MainWindow::openFile);
    connect(m_optimisation, &OptimisationDock::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 10000); });
    file->addSeparator();
    file->addAction("&Reload", QKeySequence("Ctrl+R"), this, &MainWindow::reload);
    connect(addWithKeys(file, "&Save", standardKeys(QKeySequence::Save, "Ctrl+S")),
            &QAction::triggered, this, &MainWindow::saveEditor);
    connect(addWithKeys(file, "Save &As…", standardKeys(QKeySequence::SaveAs, "Ctrl+Shift+S")),
            &QAction::triggered, this, &MainWindow::saveEditorAs);
    file->addSeparator();
    file->addAction("Save Model &State As…", this, [this] { saveModelStateDialog(false); });
    file->addAction("Save Model State (&World) As…", this, [this] { saveModelStateDialog(true); });
    file->addSeparator();
    file->addAction("Snapshot…", QKeySequence("Ctrl+P"), this, &MainWindow::snapshotAction);
    m_recordAction = file->addAction("Record Frames");
    m_recordAction->setCheckable(true);
    connect(m_recordAction, &QAction::toggled, this, &MainWindow::recordToggled);
    QAction *movie = file->addAction("Record &Movie…");
    movie->setCheckable(true);
    connect(movie, &QAction::toggled, this, [this, movie](bool on) {
        if (!on) {
            stopRecording();
            return;
        }
        const QString path = fileNamePrompts().saveFileName(
            this, "Record a movie", QFileInfo(m_file).absoluteDir().filePath("movie.mp4"),
            "MP4 movies (*.mp4)");
        if (path.isEmpty() || !startMovie(path)) {
            const QSignalBlocker block(movie);
            movie->setChecked(false);
        }
    });
    file->addSeparator();
    connect(addWithKeys(file, "&Preferences…", standardKeys(QKeySequence::Preferences)),
            &QAction::triggered, this, &MainWindow::preferencesDialog);
    file->addSeparator();
    connect(addWithKeys(file, "&Quit", standardKeys(QKeySequence::Quit, "Ctrl+Q")),
            &QAction::triggered, this, &QWidget::close);

    buildEditMenu();
    buildModelMenu();

    QMenu *sim = menuBar()->addMenu("&Simulation");
    m_runAction = sim->addAction("&Run", QKeySequence("Space"), this, &MainWindow::toggleRun);
    QAction *step =
        sim->addAction("&Step", QKeySequence("Ctrl+T"), this, [this] { stepSimulation(1); });
    // Ctrl+F (GaitSym 2014's) is the platform's Find.
    QAction *stepFrame =
        sim->addAction("Step &Frame", QKeySequence("Ctrl+Shift+T"), this, &MainWindow::stepFrame);
    QAction *restart = sim->addAction("Res&tart", QKeySequence("Ctrl+Shift+R"), this,
                                      &MainWindow::restartSimulation);
    sim->addSeparator();
    QAction *realTime = sim->addAction("Real T&ime");
    realTime->setCheckable(true);
    realTime->setToolTip("Simulated time keeps pace with the clock");
    connect(realTime, &QAction::toggled, this, &MainWindow::setRealTime);
    sim->addAction("Time &Limit…", this, &MainWindow::timeLimitDialog);
    sim->addAction("&Output Selection…", this, &MainWindow::outputDialog);

    QMenu *view = m_viewMenu = menuBar()->addMenu("&View");
    QAction *front =
        view->addAction("&Front", QKeySequence("Ctrl+1"), this, &MainWindow::showFrontView);
    QAction *right =
        view->addAction("&Right", QKeySequence("Ctrl+2"), this, &MainWindow::showRightView);
    QAction *top = view->addAction("&Top", QKeySequence("Ctrl+3"), this, &MainWindow::showTopView);
    view->addAction("Frame the &Model", QKeySequence("Ctrl+0"), m_viewport, &Viewport::frameScene);
    view->addAction("Save &Default View", this, &MainWindow::saveDefaultView);
    view->addAction("&Load Default View", this, &MainWindow::loadDefaultView);
    view->addSeparator();
    struct Toggle {
        const char *name;
        bool render::RenderStyle::*flag;
    };
    const Toggle toggles[] = {{"Bodies", &render::RenderStyle::showBodies},
                              {"Meshes", &render::RenderStyle::showMeshes},
                              {"Geoms", &render::RenderStyle::showGeoms},
                              {"Muscles", &render::RenderStyle::showMuscles},
                              {"Joints", &render::RenderStyle::showJoints},
                              {"Reporters", &render::RenderStyle::showReporters},
                              {"Contacts", &render::RenderStyle::showContacts},
                              {"Floor", &render::RenderStyle::showFloor},
                              {"Wireframe", &render::RenderStyle::wireframe},
                              {"Muscle Forces", &render::RenderStyle::showMuscleForces},
                              {"Contact Forces", &render::RenderStyle::showContactForces},
                              {"Activation Colours", &render::RenderStyle::activationColours},
                              {"Wrap Cylinders", &render::RenderStyle::showWrapCylinders},
                              {"Body Axes", &render::RenderStyle::showBodyAxes},
                              {"World Axes", &render::RenderStyle::showAxes}};
    for (const Toggle &t : toggles) {
        QAction *a = view->addAction(t.name);
        a->setCheckable(true);
        a->setChecked(m_viewport->style().*t.flag);
        auto flag = t.flag;
        connect(a, &QAction::toggled, this, [this, flag](bool on) {
            m_viewport->style().*flag = on;
            m_viewport->update();
        });
    }

    QMenu *help = menuBar()->addMenu("&Help");
    connect(addWithKeys(help, "&Keyboard Shortcuts", standardKeys(QKeySequence::HelpContents)),
            &QAction::triggered, this, [this] {
                QMessageBox box(QMessageBox::NoIcon, "Keyboard shortcuts", shortcutsText(),
                                QMessageBox::Close, this);
                box.setTextFormat(Qt::RichText);
                box.exec();
            });
    help->addAction("&About GaitSym", this,
                    [this] { QMessageBox::about(this, "About GaitSym", aboutText()); });

    // The toolbar shares the menus' actions (and so their state and shortcuts).
    QToolBar *bar = addToolBar("Simulation");
    bar->setObjectName("SimulationToolbar");
    for (QAction *a : {m_runAction, step, stepFrame, restart, realTime})
        bar->addAction(a);
    bar->addSeparator();
    for (QAction *a : {front, right, top})
        bar->addAction(a);
    bar->addWidget(new QLabel(" Follow: ", bar));
    m_follow = new QComboBox(bar);
    m_follow->setObjectName("Follow");
    // As wide as the longest body ID, whatever the model.
    m_follow->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_follow->setMinimumContentsLength(8);
    m_follow->addItem("(none)");
    bar->addWidget(m_follow);
    connect(m_follow, &QComboBox::textActivated, this,
            [this](const QString &text) { m_followChoice = text == "(none)" ? QString() : text; });
    connect(m_follow, &QComboBox::currentTextChanged, this, &MainWindow::setFollowBody);
}

QString MainWindow::shortcutsText() const
{
    // Every menu action with a shortcut, in menu order, then the viewport's own keys.
    QString rows;
    for (QAction *top : menuBar()->actions()) {
        QList<QAction *> actions = top->menu()->actions();
        for (int i = 0; i < actions.size(); ++i) {
            QAction *a = actions[i];
            if (a->menu())
                actions += a->menu()->actions();
            if (a->shortcut().isEmpty())
                continue;
            QStringList keys;
            for (const QKeySequence &k : a->shortcuts())
                keys.push_back(k.toString(QKeySequence::NativeText).toHtmlEscaped());
            rows += QString("<tr><td>%1 ▸ %2</td><td>%3</td></tr>")
                        .arg(QString(top->text()).remove('&'), QString(a->text()).remove('&'),
                             keys.join(", "));
        }
    }
    const char *viewKeys[][2] = {
        {"Left drag / right drag / wheel", "orbit / pan / zoom"},
        {"Click", "select the body, geom, muscle or marker (in the Elements dock)"},
        {"Shift+click", "put the 3D cursor on a body (its coordinates go to the clipboard)"},
        {"X, Y, Z", "move the 3D cursor by +Nudge (with a modifier: −Nudge)"},
        {"S", "snap the 3D cursor to the Nudge grid"}};
    for (const auto &k : viewKeys)
        rows += QString("<tr><td>View: %1</td><td>%2</td></tr>").arg(k[0], k[1]);
    return "<table cellspacing=4>" + rows + "</table>";
}

void MainWindow::buildViewDock()
{
    auto *dock = new QDockWidget("View", this);
    dock->setObjectName("ViewDock");
    m_viewControl = new ViewControl(dock);
    dock->setWidget(m_viewControl);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    connect(m_viewControl, &ViewControl::directionChosen, this, &MainWindow::showViewFrom);
}

void MainWindow::buildPlotDock()
{
    m_plot = new PlotDock(this);
    addDockWidget(Qt::BottomDockWidgetArea, m_plot);
    connect(this, &MainWindow::modelLoaded, m_plot,
            [this] { m_plot->setQuantities(m_info.quantities); });
    connect(m_plot, &PlotDock::quantityChosen, m_worker, &SimulationWorker::setPlotQuantity);
    connect(this, &MainWindow::frameShown, m_plot, [this] { m_plot->addSamples(m_lastStatus); });
}

void MainWindow::connectCursor()
{
    connect(m_viewport, &Viewport::cursorMoved, this, &MainWindow::showCursor);
    connect(m_viewport, &Viewport::pickMissed, this,
            [this] { statusBar()->showMessage("3D cursor: nothing there to pick", 3000); });
}

void MainWindow::showCursor()
{
    // World coordinates, and the picked body's (as it is now): the clipboard gets the string
    // an attachment point or anchor needs, e.g. "Pelvis 0.1 0 -0.05".
    const std::optional<Eigen::Vector3d> world = m_viewport->cursorPosition();
    if (!world)
        return;
    auto format = [](const Eigen::Vector3d &p, const QString &separator) {
        return QString::number(p.x(), 'g', 9) + separator + QString::number(p.y(), 'g', 9) +
               separator + QString::number(p.z(), 'g', 9);
    };
    QString bodyId = "World";
    Eigen::Vector3d local = *world;
    const auto scene = m_viewport->currentScene();
    if (scene)
        for (const scene::Body &b : scene->bodies)
            if (QString::fromStdString(b.id) == m_viewport->cursorBody()) {
                bodyId = m_viewport->cursorBody();
                local = b.pose.orientation.conjugate() * (*world - b.pose.position);
            }
    QString text = "3D cursor: world (" + format(*world, ", ") + ")";
    if (bodyId != "World")
        text += "   " + bodyId + " (" + format(local, ", ") + ")";
    statusBar()->showMessage(text);
    QGuiApplication::clipboard()->setText(bodyId + " " + format(local, " "));
}

void MainWindow::openDialog()
{
    const QString path = fileNamePrompts().openFileName(
        this, "Open a model", QFileInfo(m_file).absolutePath(), "GaitSym models (*.xml);;All (*)");
    if (!path.isEmpty())
        openFile(path);
}

bool MainWindow::openFile(const QString &path)
{
    if (!m_document->maybeReplace("Opening " + QFileInfo(path).fileName()))
        return false;
    // Another model writes into its own folder until Output Selection… names another.
    if (QFileInfo(path).absoluteFilePath() != m_file && !m_dumpFolder.isEmpty()) {
        m_dumpFolder.clear();
        QMetaObject::invokeMethod(m_worker, "setDumps", Qt::QueuedConnection,
                                  Q_ARG(QStringList, m_dumpIds), Q_ARG(QString, QString()));
    }
    startLoad(path, LoadKind::Open);
    return true;
}

void MainWindow::startLoad(const QString &path, LoadKind kind)
{
    m_pendingLoads.push_back(kind);
    statusBar()->showMessage("Loading " + path + "…");
    QMetaObject::invokeMethod(m_worker, "load", Qt::QueuedConnection,
                              Q_ARG(QString, QFileInfo(path).absoluteFilePath()),
                              Q_ARG(QString, m_preferences.graphicsPath));
}

MainWindow::LoadKind MainWindow::takePendingLoad()
{
    // The simulation thread answers the requests in the order they were sent.
    if (m_pendingLoads.empty())
        return LoadKind::Restart;
    const LoadKind kind = m_pendingLoads.front();
    m_pendingLoads.pop_front();
    return kind;
}

void MainWindow::updateTitle()
{
    const QString path = m_document->path();
    setWindowTitle(path.isEmpty() ? QString("GaitSym[*]")
                                  : QFileInfo(path).fileName() + "[*] — GaitSym");
    setWindowFilePath(path);
}

void MainWindow::reload()
{
    // The editor's file, into the editor and the simulation: the editor never keeps text
    // older than the file.
    const QString path = m_document->path();
    if (path.isEmpty() || !m_document->maybeReplace("Reloading " + QFileInfo(path).fileName()))
        return;
    m_banner->hide();
    if (!m_document->load(path)) {
        statusBar()->showMessage("Cannot read " + path, 5000);
        return;
    }
    startLoad(path, LoadKind::Reload);
}

void MainWindow::applyEditor()
{
    const QString path = m_document->path();
    if (path.isEmpty())
        return;
    m_pendingLoads.push_back(LoadKind::Apply);
    QMetaObject::invokeMethod(m_worker, "loadText", Qt::QueuedConnection,
                              Q_ARG(QString, m_editor->toPlainText()), Q_ARG(QString, path),
                              Q_ARG(QString, m_preferences.graphicsPath));
}

bool MainWindow::saveEditor()
{
    return m_document->save();
}

bool MainWindow::saveEditorAs()
{
    return m_document->saveAs();
}

void MainWindow::runSimulation()
{
    QMetaObject::invokeMethod(m_worker, "run", Qt::QueuedConnection);
}

void MainWindow::pauseSimulation()
{
    QMetaObject::invokeMethod(m_worker, "pause", Qt::QueuedConnection);
}

void MainWindow::toggleRun()
{
    if (m_lastStatus.running)
        pauseSimulation();
    else
        runSimulation();
}

void MainWindow::stepSimulation(long long steps)
{
    QMetaObject::invokeMethod(m_worker, "step", Qt::QueuedConnection, Q_ARG(long long, steps));
}

void MainWindow::setRealTime(bool on)
{
    QMetaObject::invokeMethod(m_worker, "setRealTime", Qt::QueuedConnection, Q_ARG(bool, on));
}

void MainWindow::stepFrame()
{
    stepSimulation(m_stride);
}

void MainWindow::restartSimulation()
{
    // The simulation thread rebuilds only a model it has (one load has succeeded).
    if (m_loadsCompleted == 0 || m_modelUnloaded)
        return;
    m_pendingLoads.push_back(LoadKind::Restart);
    QMetaObject::invokeMethod(m_worker, "restart", Qt::QueuedConnection);
}

void MainWindow::setFollowBody(const QString &bodyId)
{
    // The chosen body's X is followed, as GaitSym 2014 followed TrackBodyID; the target keeps
    // its height and depth, and the body comes to the middle of the view.
    render::Camera &c = m_viewport->camera();
    const bool none = bodyId.isEmpty() || bodyId == "(none)";
    c.tracking = none ? render::Tracking::None : render::Tracking::FollowX;
    c.trackingOffset = 0;
    QMetaObject::invokeMethod(m_worker, "setTrackBody", Qt::QueuedConnection,
                              Q_ARG(QString, none ? QString() : bodyId));
    m_viewport->update();
}

void MainWindow::cameraMoved()
{
    m_viewControl->setCurrentDirection(render::viewDirection(m_viewport->camera()));
    m_viewport->update();
}

void MainWindow::showFrontView()
{
    render::setFrontView(m_viewport->camera());
    cameraMoved();
}

void MainWindow::showRightView()
{
    render::setRightView(m_viewport->camera());
    cameraMoved();
}

void MainWindow::showTopView()
{
    render::setTopView(m_viewport->camera());
    cameraMoved();
}

void MainWindow::showViewFrom(const Eigen::Vector3d &direction)
{
    render::setViewFrom(m_viewport->camera(), direction);
    cameraMoved();
}

void MainWindow::onLoaded(const ModelInfo &info, const QList<DiagnosticItem> &items)
{
    const LoadKind kind = takePendingLoad();
    const QString file = QFileInfo(info.fileName).absoluteFilePath();
    const bool sameFile = file == m_file;
    m_file = file;
    m_info = info;
    ++m_loadsCompleted;
    m_modelUnloaded = false;
    if (kind == LoadKind::Open) {
        // The editor shows the file just opened (the user was asked about unsaved text).
        if (!m_document->load(m_file))
            statusBar()->showMessage("Cannot read " + m_file + " into the editor", 5000);
        // New from Geometry's model is in a temporary folder: Save asks where it goes.
        m_document->setTemporary(!m_newModelFolder.isEmpty() &&
                                 QFileInfo(m_file).absolutePath() ==
                                     QFileInfo(m_newModelFolder).absoluteFilePath());
        m_banner->hide();
    }
    if (kind != LoadKind::Restart)
        addRecent(m_file);
    const qsizetype notes =
        std::count_if(items.begin(), items.end(), [](const DiagnosticItem &d) { return d.note; });
    // The counts and the corrections in force (none: GaitSym 2014's numbers).
    const QString counts = QString("%1 bodies, %2 warning(s), %3 note(s); corrections: %4")
                               .arg(info.bodies.size())
                               .arg(items.size() - notes)
                               .arg(notes)
                               .arg(info.corrections);
    QString headline = QString("Loaded %1: %2").arg(m_file, counts);
    if (kind == LoadKind::Apply && m_document->isModified())
        headline = QString("Applied the editor's unsaved text of %1 (the file is unchanged): %2")
                       .arg(QFileInfo(m_file).fileName(), counts);
    showDiagnostics(items, headline);
    // Another model starts with its own TrackBodyID; the same one keeps the user's choice.
    if (!sameFile || kind == LoadKind::Open)
        m_followChoice.reset();
    chooseFollow(info.bodies, info.trackBody);
    statusBar()->showMessage(
        kind == LoadKind::Apply ? "Applied the editor's text" : "Loaded " + m_file, 3000);
    if (kind == LoadKind::Open) {
        m_lastStatus = RunStatus();
        m_needsFraming = true;
    }
    emit modelLoaded();
}

void MainWindow::chooseFollow(const QStringList &bodies, const QString &trackBody)
{
    // The user's choice while its body exists, else TrackBodyID, else none.
    const QString before = m_follow->currentText();
    QString follow;
    if (m_followChoice && (m_followChoice->isEmpty() || bodies.contains(*m_followChoice)))
        follow = *m_followChoice;
    else if (bodies.contains(trackBody))
        follow = trackBody;
    {
        const QSignalBlocker block(m_follow);
        m_follow->clear();
        m_follow->addItem("(none)");
        m_follow->addItems(bodies);
        m_follow->setCurrentText(follow.isEmpty() ? "(none)" : follow);
    }
    const double offset = m_viewport->camera().trackingOffset;
    setFollowBody(follow);
    // The same body followed as before keeps the camera's offset from it.
    if (!follow.isEmpty() && follow == before)
        m_viewport->camera().trackingOffset = offset;
}

void MainWindow::onLoadFailed(const QString &file, const QList<DiagnosticItem> &items)
{
    const LoadKind kind = takePendingLoad();
    ++m_loadsFailed;
    const QString name = QFileInfo(file).fileName();
    if (kind == LoadKind::Apply && m_modelUnloaded) {
        // File ▸ New's model while it is being built.
        showDiagnostics(items, QString("%1 cannot run yet (%2 problem(s)); add what it lacks "
                                       "with Model ▸ New Element")
                                   .arg(name)
                                   .arg(items.size()));
        statusBar()->showMessage("The new model cannot run yet", 5000);
    } else if (kind == LoadKind::Apply) {
        showDiagnostics(items, QString("The editor's text of %1 has %2 problem(s) and was not "
                                       "applied; the previous model is still loaded")
                                   .arg(name)
                                   .arg(items.size()));
        statusBar()->showMessage("The editor's text has problems", 5000);
    } else {
        showDiagnostics(items, QString("%1 could not be opened: %2 problem(s); the previous "
                                       "model is still loaded")
                                   .arg(file)
                                   .arg(items.size()));
        statusBar()->showMessage("Could not open " + file, 5000);
    }
    emit modelFailed();
}

void MainWindow::showDiagnostics(const QList<DiagnosticItem> &items, const QString &headline)
{
    m_status->clear();
    auto *head = new QListWidgetItem(headline, m_status);
    QFont bold = head->font();
    bold.setBold(true);
    head->setFont(bold);
    for (const DiagnosticItem &d : items) {
        auto *item = new QListWidgetItem(d.text, m_status);
        item->setData(Qt::UserRole, d.file);
        item->setData(Qt::UserRole + 1, d.line);
        item->setData(Qt::UserRole + 2, d.check);
        item->setForeground(d.error  ? QColor(170, 0, 0)
                            : d.note ? QColor(40, 80, 140)
                                     : QColor(140, 90, 0));
    }
}

void MainWindow::diagnosticActivated(QListWidgetItem *item)
{
    const int line = item->data(Qt::UserRole + 1).toInt();
    const QString file = item->data(Qt::UserRole).toString();
    if (line <= 0)
        return;
    const QString absolute = QFileInfo(file).absoluteFilePath();
    if (!file.isEmpty() && absolute != m_document->path() && QFileInfo::exists(file)) {
        // A diagnostic about another file (a failed open): the editor shows that file, and
        // Save and Apply work on it.
        if (!m_document->maybeReplace("Showing " + QFileInfo(file).fileName()))
            return;
        if (!m_document->load(absolute))
            return;
        m_banner->hide();
    }
    m_editor->goToLine(line);
    m_editor->setFocus();
}

void MainWindow::onFrame(std::shared_ptr<const scene::Scene> scene, const RunStatus &status)
{
    m_lastStatus = status;
    ++m_framesReceived;
    m_viewport->setScene(std::move(scene));
    if (status.running && !m_fpsTimer.isActive()) {
        m_fpsClock.start();
        m_fpsFrames = m_viewport->framesDrawn();
        m_fpsTimer.start();
        m_fps->setText("– fps");
    } else if (!status.running && m_fpsTimer.isActive()) {
        m_fpsTimer.stop();
        m_fps->clear();
    }
    // Framed once there is something to frame (File ▸ New's model starts empty).
    if (const auto drawn = m_viewport->currentScene();
        m_needsFraming && drawn && !drawn->bodies.empty()) {
        m_viewport->frameScene();
        m_needsFraming = false;
    }
    m_runAction->setText(status.running ? "&Pause" : "&Run");
    QString text = QString("t = %1 s   steps %2   fitness %3   mechanical %4 J   metabolic %5 J")
                       .arg(status.time, 0, 'f', 4)
                       .arg(status.steps)
                       .arg(status.fitness, 0, 'g', 6)
                       .arg(status.mechanicalEnergy, 0, 'g', 5)
                       .arg(status.metabolicEnergy, 0, 'g', 5);
    if (status.ended)
        text += "   ended: " + status.endReason;
    m_readout->setText(text);
    emit frameShown();
}

QStringList MainWindow::recentFiles() const
{
    return QSettings().value("RecentFiles").toStringList();
}

void MainWindow::addRecent(const QString &path)
{
    QStringList list = recentFiles();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent)
        list.removeLast();
    QSettings().setValue("RecentFiles", list);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    QStringList list = recentFiles();
    // Files that have gone are pruned.
    QStringList kept;
    for (const QString &f : list)
        if (QFileInfo::exists(f))
            kept.push_back(f);
    if (kept != list)
        QSettings().setValue("RecentFiles", kept);
    m_recentMenu->clear();
    for (const QString &f : kept)
        m_recentMenu->addAction(f, this, [this, f] { openFile(f); });
    m_recentMenu->setEnabled(!kept.isEmpty());
}

void MainWindow::updateFps()
{
    // Frames the viewport drew in the last second (or so) of running.
    const double seconds = m_fpsClock.restart() / 1000.0;
    const int drawn = m_viewport->framesDrawn();
    if (seconds > 0)
        m_fps->setText(QString("%1 fps").arg((drawn - m_fpsFrames) / seconds, 0, 'f', 1));
    m_fpsFrames = drawn;
}

void MainWindow::fileChangedOnDisk(const QString &path)
{
    m_bannerText->setText(QFileInfo(path).fileName() +
                          " has changed on disk. Reload it (your camera stays where it is)?");
    m_banner->show();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile()) {
        event->acceptProposedAction();
        // The question about unsaved text comes after the drop has finished. A folder is an
        // optimisation's output folder, shown in the Optimisation dock.
        const QString path = urls.first().toLocalFile();
        if (QFileInfo(path).isDir())
            QTimer::singleShot(0, this, [this, path] { m_optimisation->openFolder(path); });
        else
            QTimer::singleShot(0, this, [this, path] { openFile(path); });
    }
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!m_document->maybeReplace("Quitting")) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue("MainWindowGeometry", saveGeometry());
    settings.setValue("MainWindowState", saveState());
    QMainWindow::closeEvent(event);
}

void MainWindow::saveDefaultView()
{
    const render::Camera &c = m_viewport->camera();
    QSettings s;
    s.setValue("DefaultCameraDistance", c.distance);
    s.setValue("DefaultCameraFoV", c.fieldOfViewDegrees);
    s.setValue("DefaultCameraAzimuth", c.azimuthDegrees);
    s.setValue("DefaultCameraElevation", c.elevationDegrees);
    s.setValue("DefaultCameraCOIX", c.target.x());
    s.setValue("DefaultCameraCOIY", c.target.y());
    s.setValue("DefaultCameraCOIZ", c.target.z());
    s.setValue("DefaultTrackingOffset", c.trackingOffset);
    statusBar()->showMessage("Saved the default view", 3000);
}

void MainWindow::loadDefaultView()
{
    render::Camera &c = m_viewport->camera();
    QSettings s;
    c.distance = s.value("DefaultCameraDistance", c.distance).toDouble();
    c.fieldOfViewDegrees = s.value("DefaultCameraFoV", c.fieldOfViewDegrees).toDouble();
    c.azimuthDegrees = s.value("DefaultCameraAzimuth", c.azimuthDegrees).toDouble();
    c.elevationDegrees = s.value("DefaultCameraElevation", c.elevationDegrees).toDouble();
    c.target = {s.value("DefaultCameraCOIX", c.target.x()).toDouble(),
                s.value("DefaultCameraCOIY", c.target.y()).toDouble(),
                s.value("DefaultCameraCOIZ", c.target.z()).toDouble()};
    c.trackingOffset = s.value("DefaultTrackingOffset", c.trackingOffset).toDouble();
    c.nearClip = c.distance / 100;
    c.farClip = c.distance * 100;
    cameraMoved();
}

QString MainWindow::aboutText() const
{
    return QString("GaitSym %1: gait simulation with multibody dynamics.\n\n"
                   "Qt %2\nODE %3\nEigen %4.%5.%6\nassimp %7.%8.%9\n%10")
        .arg(QApplication::applicationVersion(), qVersion(), GAITSYM_ODE_VERSION)
        .arg(EIGEN_WORLD_VERSION)
        .arg(EIGEN_MAJOR_VERSION)
        .arg(EIGEN_MINOR_VERSION)
        .arg(aiGetVersionMajor())
        .arg(aiGetVersionMinor())
        .arg(aiGetVersionPatch())
        .arg(m_viewport->glDescription());
}

void MainWindow::newFromGeometryDialog()
{
    // The question about unsaved text comes first, as File ▸ New asks it.
    if (!m_document->maybeReplace("A new model from geometry"))
        return;
    const QStringList files = fileNamePrompts().openFileNames(
        this, "New model from meshes", QString(), "Meshes (*.obj *.stl *.ply);;All (*)");
    if (!files.isEmpty())
        newFromGeometryAsked(files);
}

void MainWindow::newFromGeometry(const QStringList &meshFiles)
{
    if (!meshFiles.isEmpty() && m_document->maybeReplace("A new model from geometry"))
        newFromGeometryAsked(meshFiles);
}

void MainWindow::newFromGeometryAsked(const QStringList &meshFiles)
{
    // The meshes are read and the import's choices made before the text is replaced, so that
    // cancelling leaves everything as it was.
    const auto plan = m_meshImport->prepare(meshFiles, "a new model");
    if (!plan)
        return;
    // Named after the first mesh, as GaitSym 2014 named it; its earlier model of that name in
    // the new models' folder is replaced.
    if (!startNewModel(QFileInfo(meshFiles[0]).completeBaseName(), true, "New from Geometry"))
        return;
    if (!m_meshImport->importPlan(*plan))
        applyEditor();
}

void MainWindow::newModel()
{
    if (!m_document->maybeReplace("A new model"))
        return;
    if (startNewModel("Untitled", false, "File > New"))
        applyEditor();
}

bool MainWindow::startNewModel(const QString &name, bool replaceFile, const QString &madeBy)
{
    // The settings of GaitSym 2014's New from Geometry template, new-style inputs (bare numbers
    // are world coordinates) and today's corrections by name, so that one added later does not
    // change the model. The first BODY made becomes the DistanceTravelledBodyID and the
    // TrackBodyID.
    const QString text =
        QString(R"xml(<?xml version="1.0"?>
<!-- A new model made with GaitSym's %2. -->
<GAITSYMODE>
  <IOCONTROL OldStyleInputs="false"/>
  <GLOBAL AllowInternalCollisions="false" BMR="0" CFM="1e-10" ContactMaxCorrectingVel="100"
          ContactSurfaceLayer="0.001" ERP="0.2" FitnessType="DistanceTravelled"
          GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" MechanicalEnergyLimit="0"
          MetabolicEnergyLimit="0" TimeLimit="3" Corrections="%1"/>
  <ENVIRONMENT Plane="0 0 1 0"/>
</GAITSYMODE>
)xml")
            .arg(QString::fromStdString(CorrectionSet::all().text()), madeBy);
    // Like GaitSym 2014, the model is not saved for the user: it lives in a temporary folder
    // until File ▸ Save As writes it where the user wants it.
    if (m_newModelFolder.isEmpty() || !QFileInfo(m_newModelFolder).isDir()) {
        QTemporaryDir dir(QDir::tempPath() + "/gaitsym-new-XXXXXX");
        dir.setAutoRemove(false);
        m_newModelFolder = dir.path();
    }
    QString path = m_newModelFolder + "/" + name + ".xml";
    for (int n = 2; !replaceFile && QFileInfo::exists(path); ++n)
        path = m_newModelFolder + QString("/%1%2.xml").arg(name).arg(n);
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(text.toUtf8()) < 0 || !out.commit()) {
        QMessageBox::warning(this, madeBy, "Cannot write " + path);
        return false;
    }
    if (!m_document->load(path))
        return false;
    m_document->setTemporary(true);
    m_file = QFileInfo(path).absoluteFilePath();
    m_banner->hide();
    // The simulation drops the previous model: this one cannot run until it has bodies.
    m_modelUnloaded = true;
    QMetaObject::invokeMethod(m_worker, "unload", Qt::QueuedConnection);
    m_info = ModelInfo();
    m_lastStatus = RunStatus();
    m_followChoice.reset();
    chooseFollow({}, QString());
    m_needsFraming = true;
    updateTitle();
    return true;
}

void MainWindow::buildElementCommands(QAction *undo, QAction *redo)
{
    ModelEditing::Hooks hooks;
    hooks.apply = [this] { applyEditor(); };
    hooks.dialogSetup = [this] {
        ElementDialogSetup setup;
        setup.fileName = m_document->path();
        setup.graphicsRoot = m_preferences.graphicsPath;
        setup.cursor = m_viewport->cursorPosition();
        setup.cursorBody = m_viewport->cursorBody();
        if (auto scene = m_viewport->currentScene())
            for (const auto &b : scene->bodies)
                if (QString::fromStdString(b.id) == setup.cursorBody)
                    setup.cursorBodyPose = b.pose;
        return setup;
    };
    // The tree's selection; without one, the element at the editor's cursor.
    hooks.selected = [this]() -> std::optional<SelectedElement> {
        if (m_elementTree) {
            if (const auto selected = m_elementTree->selectedElement())
                return SelectedElement{selected->kind, selected->id, selected->index};
            // Several selected: the commands on one element act on none of them (not on the
            // element at the editor's cursor either).
            if (m_elementTree->selectedElements().size() > 1)
                return std::nullopt;
        }
        return elementAt(m_editor->toPlainText(), m_editor->textCursor().position());
    };
    hooks.selectedAll = [this, selected = hooks.selected]() {
        std::vector<SelectedElement> all;
        if (m_elementTree)
            for (const ElementRef &e : m_elementTree->selectedElements())
                all.push_back({e.kind, e.id, e.index});
        if (all.empty())
            if (const auto one = selected())
                all.push_back(*one);
        return all;
    };
    hooks.select = [this](const SelectedElement &element) {
        if (!m_elementTree)
            return;
        m_elementTree->refresh();
        m_elementTree->selectElement(element.kind, element.id);
    };
    m_modelEditing = new ModelEditing(m_editor, this, hooks);
    m_modelEditing->setUndoActions(undo, redo);
    connect(m_modelEditing, &ModelEditing::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 5000); });
    MeshImport::Hooks importHooks;
    importHooks.modelFile = [this] { return m_document->path(); };
    importHooks.graphicsRoot = [this] { return m_preferences.graphicsPath; };
    m_meshImport = new MeshImport(m_modelEditing, m_editor, this, importHooks);
    connect(m_meshImport, &MeshImport::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 5000); });
    m_mirror = new MirrorCommand(m_modelEditing, m_editor, this, hooks,
                                 {importHooks.modelFile, importHooks.graphicsRoot});
    connect(m_mirror, &MirrorCommand::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 5000); });
    Markers::Hooks markerHooks;
    markerHooks.modelFile = importHooks.modelFile;
    markerHooks.graphicsRoot = importHooks.graphicsRoot;
    markerHooks.cursor = hooks.dialogSetup;
    markerHooks.selected = hooks.selected;
    markerHooks.select = hooks.select;
    m_markers = new Markers(m_modelEditing, m_editor, this, markerHooks);
    connect(m_markers, &Markers::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 5000); });
}

QString MainWindow::saveModelState(const QString &path, bool world)
{
    QString error;
    QMetaObject::invokeMethod(m_worker, "saveModelState", Qt::BlockingQueuedConnection,
                              Q_RETURN_ARG(QString, error), Q_ARG(QString, path),
                              Q_ARG(bool, world));
    return error;
}

void MainWindow::saveModelStateDialog(bool world)
{
    const QString path = fileNamePrompts().saveFileName(
        this, world ? "Save the model state (world)" : "Save the model state",
        QFileInfo(m_file).absolutePath() + "/ModelState.xml", "GaitSym models (*.xml)");
    if (path.isEmpty())
        return;
    const QString error = saveModelState(path, world);
    if (!error.isEmpty())
        QMessageBox::warning(this, "Save Model State", error);
    else
        statusBar()->showMessage("Saved the model state to " + path, 5000);
}

bool MainWindow::snapshot(const QString &path)
{
    const QImage image = m_viewport->grabFramebuffer();
    std::string error;
    if (image.isNull() || !render::writePng(image, path.toStdString(), error)) {
        statusBar()->showMessage("Cannot write " + path + ": " + QString::fromStdString(error));
        return false;
    }
    statusBar()->showMessage("Snapshot " + path, 5000);
    return true;
}

void MainWindow::snapshotAction()
{
    // GaitSym 2014's naming: SnapshotNNNNN.png beside the model, one more than the highest.
    const QDir folder = QFileInfo(m_file).absoluteDir();
    int highest = -1;
    for (const QString &name : folder.entryList({"Snapshot?????.*"}, QDir::Files))
        highest = std::max(highest, name.mid(8, 5).toInt());
    snapshot(folder.filePath(QString("Snapshot%1.png").arg(highest + 1, 5, 10, QChar('0'))));
}

void MainWindow::startRecording(const QString &folder)
{
    m_recordedFrames = 0;
    QMetaObject::invokeMethod(m_worker, "startRecording", Qt::QueuedConnection,
                              Q_ARG(QString, folder), Q_ARG(double, m_preferences.recordFps),
                              Q_ARG(int, m_preferences.imageWidth),
                              Q_ARG(int, m_preferences.imageHeight),
                              Q_ARG(gaitsym::render::Camera, m_viewport->drawnCamera()),
                              Q_ARG(gaitsym::render::RenderStyle, m_viewport->style()));
}

bool MainWindow::startMovie(const QString &path)
{
    if (render::MovieWriter::findFfmpeg().empty()) {
        QMessageBox::information(
            this, "Record Movie",
            QString::fromStdString(render::MovieWriter::ffmpegMissingMessage()));
        statusBar()->showMessage("ffmpeg is not installed", 10000);
        return false;
    }
    m_recordedFrames = 0;
    QMetaObject::invokeMethod(m_worker, "startMovie", Qt::QueuedConnection, Q_ARG(QString, path),
                              Q_ARG(double, m_preferences.recordFps),
                              Q_ARG(int, m_preferences.imageWidth),
                              Q_ARG(int, m_preferences.imageHeight),
                              Q_ARG(gaitsym::render::Camera, m_viewport->drawnCamera()),
                              Q_ARG(gaitsym::render::RenderStyle, m_viewport->style()));
    return true;
}

void MainWindow::stopRecording()
{
    QMetaObject::invokeMethod(m_worker, "stopRecording", Qt::QueuedConnection);
}

void MainWindow::recordToggled(bool on)
{
    if (!on) {
        stopRecording();
        return;
    }
    QString folder = m_preferences.moviePath;
    if (QFileInfo(folder).isRelative())
        folder = QFileInfo(m_file).absoluteDir().filePath(folder);
    startRecording(folder);
}

void MainWindow::setDumps(const QStringList &ids, const QString &folder)
{
    m_dumpIds = ids;
    m_dumpFolder = folder;
    updateModelActions();
    QMetaObject::invokeMethod(m_worker, "setDumps", Qt::QueuedConnection, Q_ARG(QStringList, ids),
                              Q_ARG(QString, folder));
    restartSimulation();
}

void MainWindow::outputDialog()
{
    QDialog dialog(this);
    dialog.setWindowTitle("Output Selection");
    auto *v = new QVBoxLayout(&dialog);
    v->addWidget(new QLabel("Write these elements' dump files while running (as -on ID):"));
    auto *list = new QListWidget(&dialog);
    for (const QString &id : m_info.dumpable) {
        auto *item = new QListWidgetItem(id, list);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(m_dumpIds.contains(id) ? Qt::Checked : Qt::Unchecked);
    }
    v->addWidget(list);
    auto *folder = new QLineEdit(m_dumpFolder.isEmpty() ? QFileInfo(m_file).absolutePath()
                                                         : m_dumpFolder,
                                 &dialog);
    v->addWidget(new QLabel("Folder for the dump files and the files the model itself names "
                            "(model state, kinematics):"));
    v->addWidget(folder);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    v->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted)
        return;
    QStringList ids;
    for (int i = 0; i < list->count(); ++i)
        if (list->item(i)->checkState() == Qt::Checked)
            ids.push_back(list->item(i)->text());
    setDumps(ids, folder->text());
}

void MainWindow::applyPreferences(const Preferences &preferences)
{
    m_preferences = preferences;
    m_preferences.applyTo(m_viewport->style());
    m_viewport->setSamples(m_preferences.samples);
    m_viewport->camera().fieldOfViewDegrees = m_preferences.cameraFieldOfView;
    m_viewport->setPreferYUp(m_preferences.yUp);
    m_viewport->style().cursorRadius = m_preferences.cursorRadius;
    m_viewport->setNudge(m_preferences.nudge);
    m_stride = m_preferences.stride;
    if (m_worker) {
        QMetaObject::invokeMethod(m_worker, "setStride", Qt::QueuedConnection,
                                  Q_ARG(int, m_stride));
        QMetaObject::invokeMethod(m_worker, "setPlotInterval", Qt::QueuedConnection,
                                  Q_ARG(double, m_preferences.plotInterval));
    }
    m_viewport->update();
}

void MainWindow::preferencesDialog()
{
    PreferencesDialog dialog(m_preferences, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    dialog.preferences().save();
    applyPreferences(dialog.preferences());
}

void MainWindow::timeLimitDialog()
{
    bool ok = false;
    const double limit = QInputDialog::getDouble(
        this, "Time limit", "Simulated seconds (0: the model's TimeLimit); applies on restart:", 0,
        0, 1e9, 3, &ok);
    if (ok)
        QMetaObject::invokeMethod(m_worker, "setTimeLimitOverride", Qt::QueuedConnection,
                                  Q_ARG(double, limit));
}

} // namespace gaitsym::gui
