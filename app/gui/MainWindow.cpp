// MainWindow: menus, docks, and the traffic with the simulation thread.
#include "MainWindow.h"

#include "ModelEditor.h"
#include "MovieWriter.h"
#include "OffscreenRenderer.h"
#include "PlotDock.h"
#include "ViewControl.h"
#include "XmlHighlighter.h"

#include <assimp/version.h>

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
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
#include <QVBoxLayout>

namespace gaitsym::gui {

namespace {
constexpr int kMaxRecent = 10;
} // namespace

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent)
{
    setWindowTitle("GaitSym");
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
    connect(bannerReload, &QPushButton::clicked, this, [this] {
        m_banner->hide();
        reload();
    });
    connect(bannerIgnore, &QPushButton::clicked, m_banner, &QWidget::hide);
    layout->addWidget(m_banner);
    layout->addWidget(m_viewport, 1);
    setCentralWidget(central);

    m_readout = new QLabel("No model", this);
    statusBar()->addPermanentWidget(m_readout);

    buildDocks();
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
    connect(&m_watcher, &QFileSystemWatcher::fileChanged, this, &MainWindow::fileChangedOnDisk);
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

    QSettings settings;
    restoreGeometry(settings.value("MainWindowGeometry").toByteArray());
    restoreState(settings.value("MainWindowState").toByteArray());
    updateRecentMenu();
    resize(1200, 800);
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
    auto *panel = new QWidget(editorDock);
    auto *v = new QVBoxLayout(panel);
    v->setContentsMargins(2, 2, 2, 2);
    m_editor = new ModelEditor(panel);
    m_editor->setLineWrapMode(QPlainTextEdit::NoWrap);
    m_editor->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    new XmlHighlighter(m_editor->document());
    auto *buttons = new QHBoxLayout();
    auto *apply = new QPushButton("Apply", panel);
    apply->setToolTip("Load the edited text into the simulation, keeping the camera");
    auto *save = new QPushButton("Save", panel);
    buttons->addWidget(apply);
    buttons->addWidget(save);
    buttons->addStretch(1);
    v->addWidget(m_editor, 1);
    v->addLayout(buttons);
    editorDock->setWidget(panel);
    addDockWidget(Qt::RightDockWidgetArea, editorDock);
    resizeDocks({statusDock}, {150}, Qt::Vertical);
    resizeDocks({editorDock}, {380}, Qt::Horizontal);
    connect(apply, &QPushButton::clicked, this, &MainWindow::applyEditor);
    connect(save, &QPushButton::clicked, this, &MainWindow::saveEditor);
}

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu("&File");
    file->addAction("&New from Geometry…", QKeySequence::New, this,
                    &MainWindow::newFromGeometryDialog);
    file->addAction("&Open…", QKeySequence::Open, this, &MainWindow::openDialog);
    m_recentMenu = file->addMenu("Open &Recent");
    file->addAction("&Reload", QKeySequence("Ctrl+R"), this, &MainWindow::reload);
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
        const QString path = QFileDialog::getSaveFileName(
            this, "Record a movie", QFileInfo(m_file).absoluteDir().filePath("movie.mp4"),
            "MP4 movies (*.mp4)");
        if (path.isEmpty() || !startMovie(path)) {
            const QSignalBlocker block(movie);
            movie->setChecked(false);
        }
    });
    file->addSeparator();
    file->addAction("&Preferences…", QKeySequence::Preferences, this,
                    &MainWindow::preferencesDialog);
    file->addSeparator();
    file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);

    QMenu *sim = menuBar()->addMenu("&Simulation");
    m_runAction = sim->addAction("&Run", QKeySequence("Space"), this, &MainWindow::toggleRun);
    sim->addAction("&Step", QKeySequence("Ctrl+T"), this, [this] { stepSimulation(1); });
    sim->addAction("Step &Frame", QKeySequence("Ctrl+F"), this, &MainWindow::stepFrame);
    sim->addAction("Res&tart", QKeySequence("Ctrl+Shift+R"), this, &MainWindow::restartSimulation);

    QMenu *view = m_viewMenu = menuBar()->addMenu("&View");
    view->addAction("&Front", QKeySequence("Ctrl+1"), this, &MainWindow::showFrontView);
    view->addAction("&Right", QKeySequence("Ctrl+2"), this, &MainWindow::showRightView);
    view->addAction("&Top", QKeySequence("Ctrl+3"), this, &MainWindow::showTopView);
    view->addAction("Frame the &Model", QKeySequence("Ctrl+0"), m_viewport, &Viewport::frameScene);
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
    help->addAction("&Keyboard Shortcuts", this, [this] {
        QMessageBox::information(this, "Keyboard shortcuts",
                                 "Space: run / pause\nCtrl+T: one step\nCtrl+F: one display "
                                 "frame\nCtrl+Shift+R: restart\nCtrl+R: reload the file\n"
                                 "Ctrl+1/2/3: front, right, top view\nCtrl+0: frame the model\n"
                                 "Left drag: orbit; right drag: pan; wheel: zoom\n"
                                 "Shift+click: put the 3D cursor on a body (its coordinates go "
                                 "to the clipboard)\nX, Y, Z: move the 3D cursor by +Nudge "
                                 "(with Shift: -Nudge); S: snap it to the Nudge grid");
    });
    help->addAction("&About GaitSym", this, [this] {
        QMessageBox::about(
            this, "About GaitSym",
            QString("GaitSym %1\nQt %2\n%3")
                .arg(QApplication::applicationVersion(), qVersion(), m_viewport->glDescription()));
    });

    QToolBar *bar = addToolBar("Simulation");
    bar->setObjectName("SimulationToolbar");
    bar->addAction(m_runAction);
    bar->addAction("Step", this, [this] { stepSimulation(1); });
    bar->addAction("Step Frame", this, &MainWindow::stepFrame);
    bar->addAction("Restart", this, &MainWindow::restartSimulation);
    bar->addSeparator();
    bar->addAction("Front", this, &MainWindow::showFrontView);
    bar->addAction("Right", this, &MainWindow::showRightView);
    bar->addAction("Top", this, &MainWindow::showTopView);
    bar->addWidget(new QLabel(" Follow: ", bar));
    m_follow = new QComboBox(bar);
    m_follow->addItem("(none)");
    bar->addWidget(m_follow);
    connect(m_follow, &QComboBox::currentTextChanged, this, &MainWindow::setFollowBody);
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
    connect(this, &MainWindow::frameShown, m_plot, [this] { m_plot->addSample(m_lastStatus); });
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
    const QString path = QFileDialog::getOpenFileName(
        this, "Open a model", QFileInfo(m_file).absolutePath(), "GaitSym models (*.xml);;All (*)");
    if (!path.isEmpty())
        openFile(path);
}

void MainWindow::openFile(const QString &path)
{
    m_pendingFile = QFileInfo(path).absoluteFilePath();
    m_keepCamera = false;
    statusBar()->showMessage("Loading " + path + "…");
    QMetaObject::invokeMethod(m_worker, "load", Qt::QueuedConnection, Q_ARG(QString, m_pendingFile),
                              Q_ARG(QString, m_preferences.graphicsPath));
}

void MainWindow::reload()
{
    if (m_file.isEmpty())
        return;
    m_pendingFile = m_file;
    m_keepCamera = true;
    QMetaObject::invokeMethod(m_worker, "load", Qt::QueuedConnection, Q_ARG(QString, m_file),
                              Q_ARG(QString, m_preferences.graphicsPath));
}

void MainWindow::applyEditor()
{
    if (m_file.isEmpty())
        return;
    m_pendingFile = m_file;
    m_keepCamera = true;
    QMetaObject::invokeMethod(m_worker, "loadText", Qt::QueuedConnection,
                              Q_ARG(QString, m_editor->toPlainText()), Q_ARG(QString, m_file),
                              Q_ARG(QString, m_preferences.graphicsPath));
}

bool MainWindow::saveEditor()
{
    if (m_file.isEmpty())
        return false;
    QSaveFile out(m_file);
    m_watcher.removePath(m_file);
    const bool ok = out.open(QIODevice::WriteOnly) &&
                    out.write(m_editor->toPlainText().toUtf8()) >= 0 && out.commit();
    m_watcher.addPath(m_file);
    if (!ok)
        QMessageBox::warning(this, "Save", "Cannot write " + m_file + ": " + out.errorString());
    else
        statusBar()->showMessage("Saved " + m_file, 3000);
    return ok;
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
    m_keepCamera = true;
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
    const bool sameFile = info.fileName == m_file;
    if (!m_file.isEmpty())
        m_watcher.removePath(m_file);
    m_file = QFileInfo(info.fileName).absoluteFilePath();
    m_watcher.addPath(m_file);
    m_info = info;
    ++m_loadsCompleted;
    addRecent(m_file);
    setWindowTitle("GaitSym — " + QFileInfo(m_file).fileName());
    showDiagnostics(items, QString("Loaded %1: %2 bodies, %3 warning(s)")
                               .arg(m_file)
                               .arg(info.bodies.size())
                               .arg(items.size()));
    if (!m_keepCamera || !sameFile)
        loadEditorFromDisk();
    {
        const QSignalBlocker block(m_follow);
        m_follow->clear();
        m_follow->addItem("(none)");
        m_follow->addItems(info.bodies);
        m_follow->setCurrentText(info.trackBody.isEmpty() ? "(none)" : info.trackBody);
    }
    m_viewport->camera().tracking =
        info.trackBody.isEmpty() ? render::Tracking::None : render::Tracking::FollowX;
    statusBar()->showMessage("Loaded " + m_file, 3000);
    m_banner->hide();
    if (!m_keepCamera) {
        m_lastStatus = RunStatus();
        m_pendingFile.clear();
        m_needsFraming = true;
    }
    m_keepCamera = false;
    emit modelLoaded();
}

void MainWindow::onLoadFailed(const QString &file, const QList<DiagnosticItem> &items)
{
    ++m_loadsFailed;
    showDiagnostics(items, QString("%1 could not be opened: %2 problem(s); the previous model "
                                   "is still loaded")
                               .arg(file)
                               .arg(items.size()));
    statusBar()->showMessage("Could not open " + file, 5000);
    m_keepCamera = false;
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
        item->setForeground(d.error ? QColor(170, 0, 0) : QColor(140, 90, 0));
    }
}

void MainWindow::diagnosticActivated(QListWidgetItem *item)
{
    const int line = item->data(Qt::UserRole + 1).toInt();
    const QString file = item->data(Qt::UserRole).toString();
    if (line <= 0)
        return;
    if (QFileInfo(file).absoluteFilePath() != m_file && QFileInfo::exists(file)) {
        // A diagnostic about another file (a failed open): show that file.
        QFile f(file);
        if (f.open(QIODevice::ReadOnly))
            m_editor->setPlainText(QString::fromUtf8(f.read(64 << 20)));
    }
    m_editor->goToLine(line);
    m_editor->setFocus();
}

void MainWindow::onFrame(std::shared_ptr<const scene::Scene> scene, const RunStatus &status)
{
    m_lastStatus = status;
    ++m_framesReceived;
    m_viewport->setScene(std::move(scene));
    if (m_needsFraming) {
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

void MainWindow::loadEditorFromDisk()
{
    QFile f(m_file);
    if (f.open(QIODevice::ReadOnly))
        m_editor->setPlainText(QString::fromUtf8(f.read(64 << 20)));
}

void MainWindow::fileChangedOnDisk(const QString &path)
{
    if (path != m_file)
        return;
    m_bannerText->setText(QFileInfo(path).fileName() +
                          " has changed on disk. Reload it (your camera stays where it is)?");
    m_banner->show();
    // Editors that replace the file remove it from the watch list.
    if (!m_watcher.files().contains(path) && QFileInfo::exists(path))
        m_watcher.addPath(path);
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
        openFile(urls.first().toLocalFile());
        event->acceptProposedAction();
    }
}

void MainWindow::closeEvent(QCloseEvent *event)
{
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
    const QStringList files = QFileDialog::getOpenFileNames(
        this, "New model from meshes", QString(), "Meshes (*.obj *.stl *.ply);;All (*)");
    if (!files.isEmpty())
        newFromGeometry(files);
}

void MainWindow::newFromGeometry(const QStringList &meshFiles)
{
    if (meshFiles.isEmpty())
        return;
    QString bodies;
    for (int i = 0; i < meshFiles.size(); ++i)
        bodies +=
            QString(R"xml(  <BODY ID="Body%1" Mass="1" MOI="1 1 1 0 0 0" Position="World 0 0 0"
        Quaternion="World 1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"
        GraphicFile="%2" Scale="1.0" Offset="0 0 0" Density="-1" Clockwise="false"/>
)xml")
                .arg(i)
                .arg(QFileInfo(meshFiles[i]).absoluteFilePath().toHtmlEscaped());
    const QString text = QString(R"xml(<?xml version="1.0"?>
<!-- A new model made from meshes by GaitSym's New from Geometry. -->
<GAITSYMODE>
  <STATE SimulationTime="0"/>
  <IOCONTROL OldStyleInputs="false" SanityCheckAxis="Y" SanityCheckLeft="" SanityCheckRight=""/>
  <GLOBAL AllowInternalCollisions="false" BMR="0" CFM="1e-10" ContactMaxCorrectingVel="100"
          ContactSurfaceLayer="0.001" DistanceTravelledBodyID="Body0" ERP="0.2"
          FitnessType="DistanceTravelled" GravityVector="0.0 0.0 -9.81"
          IntegrationStepSize="1e-4" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
          TimeLimit="3"/>
  <INTERFACE TrackBodyID="Body0"/>
  <ENVIRONMENT Plane="0 0 1 0"/>
%1</GAITSYMODE>
)xml")
                             .arg(bodies);
    // Like GaitSym 2014, the model is not saved for the user: it lives in a temporary folder
    // until Save in the editor writes it, or it is saved elsewhere from the editor's text.
    if (m_newModelFolder.isEmpty() || !QFileInfo(m_newModelFolder).isDir()) {
        QTemporaryDir dir(QDir::tempPath() + "/gaitsym-new-XXXXXX");
        dir.setAutoRemove(false);
        m_newModelFolder = dir.path();
    }
    const QString path =
        m_newModelFolder + "/" + QFileInfo(meshFiles[0]).completeBaseName() + ".xml";
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(text.toUtf8()) < 0 || !out.commit()) {
        QMessageBox::warning(this, "New from Geometry", "Cannot write " + path);
        return;
    }
    openFile(path);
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
    const QString path = QFileDialog::getSaveFileName(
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
    auto *folder = new QLineEdit(QFileInfo(m_file).absolutePath(), &dialog);
    v->addWidget(new QLabel("Folder:"));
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
    m_viewport->camera().fieldOfViewDegrees = m_preferences.cameraFieldOfView;
    m_viewport->setPreferYUp(m_preferences.yUp);
    m_viewport->style().cursorRadius = m_preferences.cursorRadius;
    m_viewport->setNudge(m_preferences.nudge);
    m_stride = m_preferences.stride;
    if (m_worker)
        QMetaObject::invokeMethod(m_worker, "setStride", Qt::QueuedConnection,
                                  Q_ARG(int, m_stride));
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
