// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: gaitsym-gui's window: the viewport, the status window of diagnostics, the model
// editor, the run controls and the menus. The simulation runs on a worker thread
// (SimulationWorker); this window only sends it requests and draws what it sends back.
#pragma once

#include "ModelDocument.h"
#include "ModelEditor.h"
#include "Preferences.h"
#include "SimulationWorker.h"
#include "Viewport.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <QThread>
#include <QTimer>

#include <deque>
#include <optional>

class QLabel;
class QListWidget;
class QListWidgetItem;
class QMenu;
class QPlainTextEdit;
class QAction;
class QComboBox;

namespace gaitsym::gui {

class EditorPanel;
class ElementTree;
class Markers;
class MeshImport;
class MirrorCommand;
class PosePanel;
class ModelEditing;
class OptimisationDock;
class PlotDock;
class ViewControl;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    // Opens a model file (read and built off the GUI thread), asking first when the editor has
    // unsaved changes (false: the user cancelled). A failed open lists every diagnostic and
    // keeps the previous model.
    bool openFile(const QString &path);
    // The file of the model loaded now, and the file the editor shows (they differ after a
    // diagnostic of another file is clicked).
    QString currentFile() const { return m_file; }
    ModelDocument *document() const { return m_document; }
    QStringList recentFiles() const;

    // For tests and scripted use.
    Viewport *viewport() const { return m_viewport; }
    QListWidget *statusList() const { return m_status; }
    ModelEditor *editor() const { return m_editor; }
    QWidget *reloadBanner() const { return m_banner; }
    const RunStatus &lastStatus() const { return m_lastStatus; }
    const ModelInfo &modelInfo() const { return m_info; }
    long long framesReceived() const { return m_framesReceived; }
    int loadsCompleted() const { return m_loadsCompleted; }
    int loadsFailed() const { return m_loadsFailed; }
    // Loads (opens, reloads, applies, restarts) asked for and not yet answered.
    int loadsPending() const { return int(m_pendingLoads.size()); }
    QThread *workerThread() { return &m_thread; }
    int recordedFrames() const { return m_recordedFrames; }
    const Preferences &preferences() const { return m_preferences; }

    // New from Geometry: after asking, when the editor has unsaved changes, File ▸ New's model
    // (named after the first mesh) with the meshes imported as bodies (Model ▸ Import Meshes as
    // Bodies…, its dialog's choices and all), as one undo step after the new text.
    void newFromGeometry(const QStringList &meshFiles);
    // File ▸ New: an untitled model of GLOBAL, ENVIRONMENT (a floor) and IOCONTROL, built up
    // through the Model menu; Save asks where it goes (after asking about unsaved text).
    void newModel();
    ModelEditing *modelEditing() const { return m_modelEditing; }
    MeshImport *meshImport() const { return m_meshImport; }
    Markers *markers() const { return m_markers; }
    // Writes the model state; returns the error, or an empty string.
    QString saveModelState(const QString &path, bool world);
    // The viewport's picture as PNG (temporary file, then renamed).
    bool snapshot(const QString &path);
    // Frames of the running simulation at fixed simulated-time intervals, drawn offscreen at
    // the preferences' image size, into the folder.
    void startRecording(const QString &folder);
    void stopRecording();
    // The same frames as a movie through ffmpeg; returns false (and says how to get ffmpeg)
    // when it is not installed.
    bool startMovie(const QString &path);
    // Dump files (as the command line's -on) for these IDs, written into the folder; the
    // model restarts so that the files start at t = 0.
    void setDumps(const QStringList &ids, const QString &folder);
    void applyPreferences(const Preferences &preferences);
    // Version, and the libraries' versions (Help ▸ About).
    QString aboutText() const;
    // Every action with a shortcut, by menu, and the viewport's mouse and keys (Help ▸
    // Keyboard Shortcuts).
    QString shortcutsText() const;
    PlotDock *plotDock() const { return m_plot; }
    ViewControl *viewControl() const { return m_viewControl; }
    // The Elements dock's tree of the editor's text, and the Model menu of actions on the
    // element selected there or in the viewport.
    ElementTree *elementTree() const { return m_elementTree; }
    QMenu *modelMenu() const { return m_modelMenu; }

public slots:
    void runSimulation();
    void pauseSimulation();
    void toggleRun();
    void stepSimulation(long long steps = 1);
    void stepFrame();
    void restartSimulation();
    // Simulated time keeps pace with the clock (on), or runs as fast as it can (off).
    void setRealTime(bool on);
    // Re-reads the editor's file into the editor and the simulation, keeping the camera (after
    // asking, when the editor has unsaved changes).
    void reload();
    // Re-reads the edited text into the simulation, keeping the camera; the file is unchanged.
    void applyEditor();
    void ignoreSelectedWarning();
    // Writes the edited text to the model file (temporary file, then renamed).
    bool saveEditor();
    bool saveEditorAs();
    void setFollowBody(const QString &bodyId);
    void showFrontView();
    void showRightView();
    void showTopView();
    // The eye in a direction from the target (Z-up terms), as the View dock's discs ask.
    void showViewFrom(const Eigen::Vector3d &direction);
    // GaitSym 2014's Save/Load Default View: the camera kept in the settings.
    void saveDefaultView();
    void loadDefaultView();

signals:
    void modelLoaded();
    void modelFailed();
    void frameShown();

protected:
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;
    void closeEvent(QCloseEvent *event) override;

private:
    // What the load that the window waits for was asked for: its result is handled so.
    enum class LoadKind { Open, Reload, Apply, Restart };
    void startLoad(const QString &path, LoadKind kind);
    LoadKind takePendingLoad();
    void updateTitle();
    void buildEditMenu();
    void chooseFollow(const QStringList &bodies, const QString &trackBody);
    void updateFps();
    void buildMenus();
    void buildDocks();
    void onLoaded(const ModelInfo &info, const QList<DiagnosticItem> &items);
    void onLoadFailed(const QString &file, const QList<DiagnosticItem> &items);
    void onFrame(std::shared_ptr<const scene::Scene> scene, const RunStatus &status);
    void showDiagnostics(const QList<DiagnosticItem> &items, const QString &headline);
    void diagnosticActivated(QListWidgetItem *item);
    void addRecent(const QString &path);
    void updateRecentMenu();
    void fileChangedOnDisk(const QString &path);
    void openDialog();
    void newFromGeometryDialog();
    // New from Geometry once the user was asked about unsaved text.
    void newFromGeometryAsked(const QStringList &meshFiles);
    // File ▸ New's model in the new models' folder as <name>.xml (replacing a file of that name,
    // or numbered on: Untitled2.xml), in the editor and not yet applied; `madeBy` names the
    // command in its comment. False (the user told) when it cannot be written.
    bool startNewModel(const QString &name, bool replaceFile, const QString &madeBy);
    void saveModelStateDialog(bool world);
    void snapshotAction();
    void recordToggled(bool on);
    void outputDialog();
    void preferencesDialog();
    void timeLimitDialog();
    // The Plot dock, fed by every snapshot.
    void buildPlotDock();
    void buildViewDock();
    // After the camera is set in code: the View dock marks it and the viewport redraws.
    void cameraMoved();
    // The 3D cursor's readout: the status bar and the clipboard.
    void connectCursor();
    void showCursor();

    QThread m_thread;
    SimulationWorker *m_worker = nullptr;
    Viewport *m_viewport = nullptr;
    QListWidget *m_status = nullptr;
    ModelEditor *m_editor = nullptr;
    QWidget *m_banner = nullptr;
    QLabel *m_bannerText = nullptr;
    QLabel *m_readout = nullptr;
    QLabel *m_fps = nullptr;
    QComboBox *m_follow = nullptr;
    // The body the user chose to follow (empty: none), kept across Restart, Apply and Reload.
    std::optional<QString> m_followChoice;
    QMenu *m_recentMenu = nullptr;
    QMenu *m_editMenu = nullptr;
    QAction *m_runAction = nullptr;
    QAction *m_ignoreWarningAction = nullptr;
    ModelDocument *m_document = nullptr;
    EditorPanel *m_editorPanel = nullptr;
    QString m_file;
    // The loads asked of the simulation thread and not answered yet, oldest first.
    std::deque<LoadKind> m_pendingLoads;
    bool m_needsFraming = false;
    // Frames per second: viewport frames counted over the last second while running.
    QTimer m_fpsTimer;
    QElapsedTimer m_fpsClock;
    int m_fpsFrames = 0;
    ModelInfo m_info;
    RunStatus m_lastStatus;
    long long m_framesReceived = 0;
    int m_loadsCompleted = 0, m_loadsFailed = 0;
    int m_stride = 100;
    int m_recordedFrames = 0;
    Preferences m_preferences;
    QAction *m_recordAction = nullptr;
    QStringList m_dumpIds;
    QString m_dumpFolder; // Output Selection's folder (empty: the model file's folder)
    QString m_newModelFolder;
    ModelEditing *m_modelEditing = nullptr;
    MeshImport *m_meshImport = nullptr;
    MirrorCommand *m_mirror = nullptr;
    Markers *m_markers = nullptr;
    PosePanel *m_pose = nullptr;
    // File ▸ New dropped the simulation's model; the next successful load ends that.
    bool m_modelUnloaded = false;
    // ModelEditing's commands, and the Undo and Redo named after their steps.
    void buildElementCommands(QAction *undo, QAction *redo);
    PlotDock *m_plot = nullptr;
    // An optimisation output folder (File ▸ Open Optimisation Folder…).
    OptimisationDock *m_optimisation = nullptr;
    ViewControl *m_viewControl = nullptr;
    QMenu *m_viewMenu = nullptr;

    // The element tree (issue 16): the Elements dock, linked both ways with the viewport's
    // selection, and the Model menu (after Edit) whose actions act on the selected element.
    void buildElementDock();
    void buildModelMenu();
    // The Model menu's check marks and enabled states for the element selected now.
    void updateModelActions();
    void selectionToViewport();
    ElementTree *m_elementTree = nullptr;
    QMenu *m_modelMenu = nullptr;
    QAction *m_visibleAction = nullptr;
    QAction *m_dumpAction = nullptr;
};

} // namespace gaitsym::gui
