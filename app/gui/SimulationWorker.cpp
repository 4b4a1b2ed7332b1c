// SPDX-License-Identifier: GPL-3.0-or-later
// SimulationWorker: loading, stepping and snapshots off the GUI thread.
#include "SimulationWorker.h"

#include "config/Plausibility.h"

#include "model/joints/FloatingHingeJoint.h"
#include "model/joints/HingeJoint.h"
#include "model/muscles/Muscle.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSurfaceFormat>

#include <cmath>

namespace gaitsym::gui {

QList<DiagnosticItem> toItems(const DiagnosticList &list)
{
    QList<DiagnosticItem> items;
    for (const Diagnostic &d : list.items()) {
        DiagnosticItem item;
        item.text = QString::fromStdString(d.format());
        item.file = QString::fromStdString(d.location.file);
        item.line = d.location.line;
        item.error = d.severity == Severity::Error;
        item.note = d.severity == Severity::Note;
        item.check = QString::fromStdString(d.check);
        items.push_back(item);
    }
    return items;
}

void setDefaultSurfaceFormat()
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);
}

void registerMetaTypes()
{
    qRegisterMetaType<DiagnosticItem>();
    qRegisterMetaType<RunStatus>();
    qRegisterMetaType<ModelInfo>();
    qRegisterMetaType<std::shared_ptr<const scene::Scene>>();
    qRegisterMetaType<render::Camera>();
    qRegisterMetaType<render::RenderStyle>();
}

SimulationWorker::SimulationWorker(QObject *parent) : QObject(parent)
{
    m_timer = new QTimer(this);
    m_timer->setInterval(0);
    connect(m_timer, &QTimer::timeout, this, &SimulationWorker::tick);
}

SimulationWorker::~SimulationWorker() = default;

void SimulationWorker::load(const QString &path, const QString &graphicsRoot)
{
    m_timer->stop();
    const QFileInfo info(path);
    QList<DiagnosticItem> items;
    if (info.isDir()) {
        items.push_back({path + ": error: this is a folder, not a model file", path, 0, true});
        emit loadFailed(path, items);
        return;
    }
    ModelDescription d = parseModelFile(path.toStdString(), ParseOptions());
    if (!build(std::move(d), graphicsRoot, items))
        emit loadFailed(path, items);
}

void SimulationWorker::loadText(const QString &text, const QString &fileName,
                                const QString &graphicsRoot)
{
    m_timer->stop();
    QList<DiagnosticItem> items;
    ModelDescription d = parseModelText(text.toStdString(), fileName.toStdString(), ParseOptions());
    if (!build(std::move(d), graphicsRoot, items))
        emit loadFailed(fileName, items);
}

bool SimulationWorker::build(ModelDescription description, const QString &graphicsRoot,
                             QList<DiagnosticItem> &items)
{
    items = toItems(description.diagnostics);
    if (description.diagnostics.hasErrors())
        return false;
    std::unique_ptr<Simulation> sim;
    SimulationOptions options;
    if (m_timeLimitOverride > 0)
        options.simulationTimeLimit = m_timeLimitOverride;
    // Dumps and the files the model names go to the Output Selection folder, by default the
    // model file's own folder; the files a model names may not leave it (io/OutputPaths.h).
    QString folder = m_dumpFolder;
    if (folder.isEmpty() && !description.fileName.empty())
        folder = QFileInfo(QString::fromStdString(description.fileName)).absolutePath();
    options.outputDirectory = folder.toStdString();
    try {
        sim = std::make_unique<Simulation>(description, options);
    } catch (const ModelError &e) {
        items += toItems(e.diagnostics());
        return false;
    } catch (const std::exception &e) {
        items.push_back({QString("error: the model could not be built: ") + e.what(),
                         QString::fromStdString(description.fileName), 0, true});
        return false;
    }
    for (const QString &id : m_dumpIds) {
        std::string error;
        sim->enableDump(id.toStdString(), &error);
        if (!error.empty())
            items.push_back({QString::fromStdString("warning: " + error), QString(), 0, false});
    }
    // What the model itself asks to write, and where (notes).
    items += toItems(modelOutputDiagnostics(description, options));
    SceneBuilderOptions sceneOptions;
    sceneOptions.graphicsRoot = graphicsRoot.toStdString();
    auto builder = std::make_unique<SceneBuilder>(*sim, sceneOptions, &m_meshes);
    items += toItems(builder->diagnostics());
    // The plausibility checks, on the meshes the viewport has just read.
    PlausibilityInputs checks;
    checks.graphicsRoot = sceneOptions.graphicsRoot;
    checks.readMesh = [this, &sceneOptions](const std::string &path) {
        return m_meshes.load(path, sceneOptions.meshLimits).mesh;
    };
    DiagnosticList plausibility;
    checkPlausibility(description, PlausibilityLimits(), checks, plausibility);
    items += toItems(plausibility);

    m_builder.reset();
    m_sim = std::move(sim);
    m_builder = std::move(builder);
    m_description = std::move(description);
    m_graphicsRoot = graphicsRoot;
    m_ended = false;
    m_endReason.clear();
    m_stepsToGo = 0;
    listQuantities();
    resolvePlotQuantity();

    ModelInfo info;
    info.fileName = QString::fromStdString(m_description.fileName);
    info.corrections = QString::fromStdString(m_description.corrections.displayText());
    for (const auto &b : m_sim->bodies())
        info.bodies.push_back(QString::fromStdString(b->id()));
    auto addIds = [&](const auto &list) {
        for (const auto &e : list)
            if (!info.dumpable.contains(QString::fromStdString(e->id())))
                info.dumpable.push_back(QString::fromStdString(e->id()));
    };
    addIds(m_sim->bodies());
    addIds(m_sim->joints());
    addIds(m_sim->geoms());
    addIds(m_sim->muscles());
    addIds(m_sim->drivers());
    addIds(m_sim->dataTargets());
    addIds(m_sim->reporters());
    info.trackBody = QString::fromStdString(m_description.trackBodyID);
    info.stepSize = m_sim->stepSize();
    info.timeLimit = m_sim->timeLimit();
    for (const Quantity &q : m_quantities)
        info.quantities.push_back(q.name);
    emit loaded(info, items);
    publish();
    return true;
}

void SimulationWorker::unload()
{
    m_timer->stop();
    m_stepsToGo = 0;
    m_sim.reset();
    m_builder.reset();
    m_description = ModelDescription();
    m_ended = false;
    m_endReason.clear();
    emit frame(std::make_shared<scene::Scene>(), RunStatus());
}

void SimulationWorker::run()
{
    if (!m_sim || m_ended)
        return;
    m_stepsToGo = 0;
    m_realTimeClock.start();
    m_realTimeStart = m_sim->time();
    m_timer->start();
    publish();
}

void SimulationWorker::pause()
{
    m_timer->stop();
    m_stepsToGo = 0;
    publish();
}

void SimulationWorker::step(long long n)
{
    if (!m_sim || m_ended || n <= 0)
        return;
    m_stepsToGo = n;
    m_timer->start();
}

void SimulationWorker::restart()
{
    if (!m_sim)
        return;
    const bool running = m_timer->isActive() && m_stepsToGo == 0;
    m_timer->stop();
    QList<DiagnosticItem> items;
    ModelDescription copy = m_description;
    if (!build(std::move(copy), m_graphicsRoot, items))
        emit loadFailed(QString::fromStdString(m_description.fileName), items);
    else if (running)
        run();
}

void SimulationWorker::showPose(const std::map<std::string, BodyPose> &poses)
{
    // Only the model at t = 0 is posed: the window restarts one that has run first.
    if (!m_sim || m_sim->stepCount() > 0)
        return;
    m_timer->stop();
    m_stepsToGo = 0;
    setBodyPoses(*m_sim, poses);
    publish();
}

void SimulationWorker::setStride(int stride)
{
    m_stride = std::max(1, stride);
}
void SimulationWorker::setRealTime(bool realTime)
{
    m_realTime = realTime;
    m_realTimeClock.start();
    m_realTimeStart = m_sim ? m_sim->time() : 0;
}

void SimulationWorker::setPlotQuantity(const QString &name, int generation)
{
    m_plotName = name;
    m_plotGeneration = generation;
    resolvePlotQuantity();
}

void SimulationWorker::setPlotInterval(double seconds)
{
    m_plotInterval = seconds;
}

void SimulationWorker::resolvePlotQuantity()
{
    m_plotIndex = -1;
    for (size_t i = 0; i < m_quantities.size(); ++i)
        if (m_quantities[i].name == m_plotName)
            m_plotIndex = int(i);
    m_plotPending.clear();
    if (!m_sim)
        return;
    m_plotNextTime = m_sim->time();
    samplePlot();
}

void SimulationWorker::samplePlot()
{
    // A sample when simulated time reaches the next multiple of the interval (half a step
    // early, so that rounding does not skip one), or every step for intervals under a step.
    if (m_plotIndex < 0)
        return;
    const double t = m_sim->time(), h = m_sim->stepSize();
    const bool everyStep = !(m_plotInterval > h);
    if (!everyStep && t + 0.5 * h < m_plotNextTime)
        return;
    m_plotPending.push_back(QPointF(t, m_quantities[size_t(m_plotIndex)].value()));
    if (!everyStep)
        m_plotNextTime = (std::floor((t + 0.5 * h) / m_plotInterval) + 1) * m_plotInterval;
}
void SimulationWorker::setTimeLimitOverride(double seconds)
{
    m_timeLimitOverride = seconds;
}

void SimulationWorker::setDumps(const QStringList &ids, const QString &folder)
{
    m_dumpIds = ids;
    m_dumpFolder = folder;
}

void SimulationWorker::setTrackBody(const QString &bodyId)
{
    m_trackBody = bodyId;
    publish();
}

void SimulationWorker::refresh()
{
    publish();
}

QString SimulationWorker::saveModelState(const QString &path, bool world)
{
    if (!m_sim)
        return "no model is loaded";
    std::string message;
    if (!m_sim->writeModelState(path.toStdString(),
                                world ? ModelStateForm::World : ModelStateForm::Relative, false,
                                message))
        return QString::fromStdString(message);
    return QString();
}

bool SimulationWorker::beginRecording(double fps, int width, int height,
                                      const render::Camera &camera,
                                      const render::RenderStyle &style)
{
    if (!m_sim || !(fps > 0))
        return false;
    if (!m_offscreen) {
        std::string error;
        m_offscreen = render::OffscreenRenderer::create(error);
        if (!m_offscreen) {
            emit message(QString::fromStdString("Cannot record: " + error));
            return false;
        }
    }
    m_recording = std::make_unique<Recording>();
    m_recording->clock.fps = fps;
    m_recording->width = width;
    m_recording->height = height;
    m_recording->camera = camera;
    m_recording->style = style;
    m_recording->startTime = m_sim->time();
    return true;
}

void SimulationWorker::startRecording(const QString &folder, double fps, int width, int height,
                                      const render::Camera &camera,
                                      const render::RenderStyle &style)
{
    stopRecording();
    if (!QDir().mkpath(folder)) {
        emit message("Cannot create the frames folder " + folder);
        return;
    }
    if (!beginRecording(fps, width, height, camera, style))
        return;
    m_recording->folder = folder;
    recordIfDue(); // the first frame is the state now
}

void SimulationWorker::startMovie(const QString &path, double fps, int width, int height,
                                  const render::Camera &camera, const render::RenderStyle &style)
{
    stopRecording();
    if (!beginRecording(fps, width, height, camera, style))
        return;
    auto movie = std::make_unique<render::MovieWriter>();
    std::string error;
    if (!movie->start(path.toStdString(), width, height, fps, error)) {
        m_recording.reset();
        emit message(QString::fromStdString("Cannot make the movie: " + error));
        return;
    }
    m_recording->movie = std::move(movie);
    m_recording->folder = path;
    recordIfDue();
}

void SimulationWorker::updateRecordingCamera(const render::Camera &camera,
                                             const render::RenderStyle &style)
{
    if (m_recording) {
        m_recording->camera = camera;
        m_recording->style = style;
    }
}

void SimulationWorker::stopRecording()
{
    if (m_recording && m_recording->movie) {
        std::string error;
        if (m_recording->movie->finish(error))
            emit message("Wrote the movie " + m_recording->folder);
        else
            emit message(QString::fromStdString("The movie failed: " + error));
    }
    m_recording.reset();
}

void SimulationWorker::recordIfDue()
{
    Recording &r = *m_recording;
    const double t = m_sim->time() - r.startTime;
    if (!r.clock.due(t, m_sim->stepSize()))
        return;
    const scene::Scene s = m_builder->build();
    std::string error;
    const QImage image =
        m_offscreen->render(s, r.camera.tracked(s), r.style, r.width, r.height, &error);
    if (image.isNull()) {
        emit message(QString::fromStdString("Recording stopped: " + error));
        m_recording.reset();
        return;
    }
    // Every frame time this step reached gets its file (a step longer than a frame repeats
    // the picture), so the count matches the simulated time, as with --frames.
    QString path;
    while (r.clock.due(t, m_sim->stepSize())) {
        if (r.movie) {
            if (!r.movie->addFrame(image, error)) {
                emit message(QString::fromStdString("Recording stopped: " + error));
                m_recording.reset();
                return;
            }
            path = r.folder;
            ++r.clock.next;
            ++r.written;
            continue;
        }
        char name[64];
        std::snprintf(name, sizeof name, "/frame%06lld.png", r.clock.next);
        path = r.folder + name;
        if (!render::writePng(image, path.toStdString(), error)) {
            emit message(QString::fromStdString("Recording stopped: " + error));
            m_recording.reset();
            return;
        }
        ++r.clock.next;
        ++r.written;
    }
    emit recorded(r.written, path);
}

bool SimulationWorker::stepOnce()
{
    if (m_sim->shouldQuit()) {
        m_ended = true;
        m_endReason = QString::fromStdString(m_sim->endReason());
        return false;
    }
    m_sim->step();
    samplePlot();
    if (m_recording)
        recordIfDue();
    if (m_sim->testForCatastrophe()) {
        m_ended = true;
        m_endReason = QString::fromStdString(m_sim->endReason());
        return false;
    }
    return true;
}

void SimulationWorker::tick()
{
    if (!m_sim) {
        m_timer->stop();
        return;
    }
    QElapsedTimer wall;
    wall.start();
    bool more = true;
    if (m_stepsToGo > 0) {
        // Fixed counts: as many as fit in a display frame, then show the state.
        while (m_stepsToGo > 0 && more && wall.elapsed() < 16) {
            more = stepOnce();
            --m_stepsToGo;
        }
        if (m_stepsToGo == 0 || !more)
            m_timer->stop();
    } else if (m_realTime) {
        // Simulated time keeps pace with the wall clock since the run started: the steps that
        // catch up with it (as many as fit in a display frame), then wait for the next frame.
        const double due = m_realTimeStart + m_realTimeClock.elapsed() / 1000.0;
        while (more && m_sim->time() + 0.5 * m_sim->stepSize() < due && wall.elapsed() < 16)
            more = stepOnce();
        // Caught up: wait for the rest of a display frame; behind: go on at once.
        const bool behind = m_sim->time() + 0.5 * m_sim->stepSize() < due;
        if (more)
            m_timer->setInterval(behind ? 0 : int(std::max<qint64>(1, 16 - wall.elapsed())));
    } else {
        m_timer->setInterval(0);
        while (more && wall.elapsed() < 16)
            for (int i = 0; i < m_stride && more; ++i)
                more = stepOnce();
    }
    if (!more)
        m_timer->stop();
    publish();
}

RunStatus SimulationWorker::status() const
{
    RunStatus s;
    if (!m_sim)
        return s;
    s.time = m_sim->time();
    s.steps = m_sim->stepCount();
    s.fitness = m_sim->fitness();
    s.mechanicalEnergy = m_sim->mechanicalEnergy();
    s.metabolicEnergy = m_sim->metabolicEnergy();
    s.running = m_timer->isActive();
    s.ended = m_ended;
    s.endReason = m_endReason;
    s.quantities.reserve(qsizetype(m_quantities.size()));
    for (const Quantity &q : m_quantities)
        s.quantities.push_back(q.value());
    return s;
}

void SimulationWorker::listQuantities()
{
    // Each reads the current simulation; rebuilt with every new simulation.
    const Simulation *sim = m_sim.get();
    m_quantities.clear();
    m_quantities.push_back({"Fitness", [sim] { return sim->fitness(); }});
    m_quantities.push_back({"Time (s)", [sim] { return sim->time(); }});
    m_quantities.push_back({"Mechanical energy (J)", [sim] { return sim->mechanicalEnergy(); }});
    m_quantities.push_back({"Metabolic energy (J)", [sim] { return sim->metabolicEnergy(); }});
    for (const auto &b : sim->bodies()) {
        const Body *body = b.get();
        const QString id = QString::fromStdString(body->id());
        for (int axis = 0; axis < 3; ++axis)
            m_quantities.push_back({id + " " + QString("XYZ")[axis] + " (m)",
                                    [body, axis] { return body->position()[axis]; }});
    }
    // The angle of the joints whose dump has one (radians, with StartAngleReference).
    for (const auto &j : sim->joints()) {
        const QString name = QString::fromStdString(j->id()) + " angle (rad)";
        if (const auto *hinge = dynamic_cast<const HingeJoint *>(j.get()))
            m_quantities.push_back({name, [hinge] { return hinge->angle(); }});
        else if (const auto *floating = dynamic_cast<const FloatingHingeJoint *>(j.get()))
            m_quantities.push_back({name, [floating] { return floating->angle(); }});
    }
    for (const auto &m : sim->muscles()) {
        const Muscle *muscle = m.get();
        const QString id = QString::fromStdString(muscle->id());
        m_quantities.push_back({id + " tension (N)", [muscle] { return muscle->tension(); }});
        m_quantities.push_back({id + " activation", [muscle] { return muscle->activation(); }});
    }
}

void SimulationWorker::publish()
{
    if (!m_sim || !m_builder)
        return;
    auto scene = std::make_shared<scene::Scene>(m_builder->build());
    if (!m_trackBody.isEmpty()) {
        const Body *body = m_sim->findBody(m_trackBody.toStdString());
        scene->trackBodyId = m_trackBody.toStdString();
        scene->trackBodyPosition.reset();
        if (body)
            scene->trackBodyPosition = body->position();
    }
    RunStatus s = status();
    s.plotPoints.swap(m_plotPending);
    s.plotGeneration = m_plotGeneration;
    emit frame(std::shared_ptr<const scene::Scene>(std::move(scene)), s);
}

} // namespace gaitsym::gui
