// SPDX-License-Identifier: GPL-3.0-or-later
// SimulationWorker: the simulation of the desktop application, living on its own thread.
// Files are read and built there too, so the window stays responsive; the window asks for
// work with queued calls and receives Scene snapshots and status to draw.
#pragma once

#include "Camera.h"
#include "FrameClock.h"
#include "MovieWriter.h"
#include "OffscreenRenderer.h"
#include "RenderStyle.h"
#include "scene/SceneBuilder.h"
#include "sim/Posing.h"
#include "sim/Simulation.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointF>
#include <QStringList>
#include <QTimer>

#include <functional>
#include <memory>
#include <vector>

namespace gaitsym::gui {

// One diagnostic as the status window lists it.
struct DiagnosticItem {
    QString text; // file:line:column: severity: message
    QString file;
    int line = 0;
    bool error = false;
    bool note = false; // something to know, not a problem (a GaitSym 2014 computation in force)
    QString check{};   // the plausibility check's name, which IgnoreWarnings takes
};

struct RunStatus {
    double time = 0;
    long long steps = 0;
    double fitness = 0;
    double mechanicalEnergy = 0, metabolicEnergy = 0;
    bool running = false;
    bool ended = false;
    QString endReason;
    // The plottable quantities at this snapshot, in ModelInfo::quantities' order.
    QList<double> quantities;
    // The plotted quantity's samples (simulated time, value) taken since the last snapshot,
    // at the plot's simulated-time interval, and the plot request they answer.
    QList<QPointF> plotPoints;
    int plotGeneration = 0;
};

// What a successful load tells the window.
struct ModelInfo {
    QString fileName;
    QStringList bodies;   // IDs, alphabetical
    QStringList dumpable; // element IDs that -on accepts
    QString trackBody;    // INTERFACE TrackBodyID
    QString corrections;  // the corrections in force, by name ("none" for GaitSym 2014's numbers)
    double stepSize = 0, timeLimit = 0;
    // Names of what RunStatus::quantities holds (fitness, time, energies, body positions,
    // hinge angles, muscle tensions and activations).
    QStringList quantities;
};

class SimulationWorker : public QObject {
    Q_OBJECT
public:
    explicit SimulationWorker(QObject *parent = nullptr);
    ~SimulationWorker() override;

public slots:
    // Reads and builds a model file, or text with the name it has on disk. On success the
    // new model replaces the old one and `loaded` is emitted; otherwise `loadFailed`, and the
    // previous model stays.
    void load(const QString &path, const QString &graphicsRoot);
    void loadText(const QString &text, const QString &fileName, const QString &graphicsRoot);
    // Drops the model (File ▸ New's model cannot run yet): an empty scene is sent, and run,
    // step and restart do nothing until the next load.
    void unload();
    void run();
    void pause();
    // Exactly n integration steps (then paused).
    void step(long long n);
    // Rebuilds the model as it was loaded: t = 0.
    void restart();
    // A snapshot is sent every `stride` steps while running (at most about 60 a second).
    void setStride(int stride);
    void setRealTime(bool realTime);
    // > 0 replaces GLOBAL TimeLimit for the next runs.
    void setTimeLimitOverride(double seconds);
    // Dump files for these element IDs, written into the folder, from the next restart.
    void setDumps(const QStringList &ids, const QString &folder);
    // The body the camera follows (empty: INTERFACE TrackBodyID).
    void setTrackBody(const QString &bodyId);
    // The quantity the plot samples (by name; empty: none) every `interval` of simulated time
    // (every step when the interval is shorter than a step). Samples travel with the snapshots,
    // tagged with the generation, from the current state on.
    void setPlotQuantity(const QString &name, int generation);
    void setPlotInterval(double seconds);
    // Sends the current snapshot again.
    void refresh();
    // Shows the model at t = 0 with the bodies at these poses, muscles following, nothing
    // simulated (the Pose panel); a model that has taken a step is left as it is.
    void showPose(const std::map<std::string, gaitsym::BodyPose> &poses);
    // Writes the current state as a model file (relative or world form); returns the error,
    // or an empty string.
    QString saveModelState(const QString &path, bool world);
    // Frames at fixed simulation-time intervals (fps per simulated second), drawn offscreen
    // as the command line's --frames draws them, into folder/frame000000.png ...
    void startRecording(const QString &folder, double fps, int width, int height,
                        const gaitsym::render::Camera &camera,
                        const gaitsym::render::RenderStyle &style);
    // The same frames streamed to ffmpeg as a movie (FILE.mp4), when ffmpeg is installed.
    void startMovie(const QString &path, double fps, int width, int height,
                    const gaitsym::render::Camera &camera,
                    const gaitsym::render::RenderStyle &style);
    void updateRecordingCamera(const gaitsym::render::Camera &camera,
                               const gaitsym::render::RenderStyle &style);
    void stopRecording();

signals:
    void loaded(const gaitsym::gui::ModelInfo &info,
                const QList<gaitsym::gui::DiagnosticItem> &diagnostics);
    void loadFailed(const QString &fileName,
                    const QList<gaitsym::gui::DiagnosticItem> &diagnostics);
    void frame(std::shared_ptr<const gaitsym::scene::Scene> scene,
               const gaitsym::gui::RunStatus &status);
    void message(const QString &text);
    void recorded(int frames, const QString &lastFile);

private:
    bool build(ModelDescription description, const QString &graphicsRoot,
               QList<DiagnosticItem> &diagnostics);
    void tick();
    void publish();
    RunStatus status() const;
    bool stepOnce();
    void listQuantities();

    ModelDescription m_description;
    QString m_graphicsRoot;
    std::unique_ptr<Simulation> m_sim;
    MeshCache m_meshes;
    std::unique_ptr<SceneBuilder> m_builder;
    QTimer *m_timer = nullptr;
    long long m_stepsToGo = 0; // > 0: stepping a fixed number
    int m_stride = 10;
    bool m_realTime = false;
    double m_timeLimitOverride = 0;
    QStringList m_dumpIds;
    QString m_dumpFolder;
    bool m_ended = false;
    QString m_endReason;
    QString m_trackBody;
    void recordIfDue();
    struct Recording {
        QString folder;
        double startTime = 0;
        int width = 1280, height = 720;
        render::FrameClock clock;
        int written = 0;
        render::Camera camera;
        render::RenderStyle style;
        std::unique_ptr<render::MovieWriter> movie; // null: PNG files in folder
    };
    bool beginRecording(double fps, int width, int height, const render::Camera &camera,
                        const render::RenderStyle &style);
    std::unique_ptr<Recording> m_recording;
    std::unique_ptr<render::OffscreenRenderer> m_offscreen;
    // What the plot can show, read from m_sim at each snapshot.
    struct Quantity {
        QString name;
        std::function<double()> value;
    };
    std::vector<Quantity> m_quantities;
    void samplePlot();
    void resolvePlotQuantity();
    QString m_plotName;
    int m_plotIndex = -1; // in m_quantities
    int m_plotGeneration = 0;
    double m_plotInterval = 1e-3;
    double m_plotNextTime = 0;
    QList<QPointF> m_plotPending;
    // Real time: the wall clock and the simulated time when the run (re)started.
    QElapsedTimer m_realTimeClock;
    double m_realTimeStart = 0;
};

QList<DiagnosticItem> toItems(const DiagnosticList &list);

// Before the QApplication: OpenGL 3.3 core with a depth buffer and 4× multisampling for every
// window. After it: the types the simulation thread sends to the window.
void setDefaultSurfaceFormat();
void registerMetaTypes();

} // namespace gaitsym::gui

Q_DECLARE_METATYPE(gaitsym::gui::DiagnosticItem)
Q_DECLARE_METATYPE(gaitsym::gui::RunStatus)
Q_DECLARE_METATYPE(gaitsym::gui::ModelInfo)
Q_DECLARE_METATYPE(std::shared_ptr<const gaitsym::scene::Scene>)
Q_DECLARE_METATYPE(gaitsym::render::Camera)
Q_DECLARE_METATYPE(gaitsym::render::RenderStyle)
