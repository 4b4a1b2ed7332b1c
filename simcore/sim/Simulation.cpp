// SPDX-License-Identifier: GPL-3.0-or-later
// Simulation: building the ODE world from a description and stepping it in GaitSym 2014's order
// (behaviour notes 3.1): collisions, joints, outputs before the step, the world step, time,
// energies, dumps; then the end and abort checks.
#include "Simulation.h"

#include "io/OutputPaths.h"

#include "config/StringGrammar.h"
#include "model/joints/HingeJoint.h"
#include "model/reporters/SwingClearanceAbortReporter.h"
#include "model/reporters/TorqueReporter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <stdexcept>

namespace gaitsym {

namespace {

// ODE reports problems through global handlers. Messages are recorded for the running
// simulation; errors and debug failures (after which ODE would abort the process) throw.
thread_local std::string *tCurrentOdeMessage = nullptr;

std::string formatOde(int num, const char *msg, va_list ap)
{
    char buffer[1024];
    std::vsnprintf(buffer, sizeof buffer, msg, ap);
    return std::to_string(num) + " " + buffer;
}

void odeMessageHandler(int num, const char *msg, va_list ap)
{
    if (tCurrentOdeMessage && tCurrentOdeMessage->empty())
        *tCurrentOdeMessage = formatOde(num, msg, ap);
}

[[noreturn]] void odeErrorHandler(int num, const char *msg, va_list ap)
{
    throw std::runtime_error("ODE error " + formatOde(num, msg, ap));
}

void initialiseOde()
{
    static std::once_flag once;
    std::call_once(once, [] {
        dInitODE2(0);
        dSetMessageHandler(odeMessageHandler);
        dSetErrorHandler(odeErrorHandler);
        dSetDebugHandler(odeErrorHandler);
    });
}

template <typename T> void sortById(std::vector<std::unique_ptr<T>> &items)
{
    std::sort(items.begin(), items.end(),
              [](const auto &a, const auto &b) { return a->id() < b->id(); });
}

} // namespace

Simulation::Simulation(const ModelDescription &description, const SimulationOptions &options)
    : m_description(description), m_global(description.global), m_options(options)
{
    if (description.diagnostics.hasErrors())
        throw ModelError(description.diagnostics);
    // Before anything is created: a refused model writes no file at all.
    if (DiagnosticList refused = modelOutputDiagnostics(description, options); refused.hasErrors())
        throw ModelError(std::move(refused));
    initialiseOde();

    m_world = dWorldCreate();
    m_space = dSimpleSpaceCreate(nullptr);
    m_contactGroup = dJointGroupCreate(0);
    dWorldSetGravity(m_world, m_global.gravity.x(), m_global.gravity.y(), m_global.gravity.z());
    dWorldSetERP(m_world, m_global.erp);
    dWorldSetCFM(m_world, m_global.cfm);
    dWorldSetContactMaxCorrectingVel(m_world, m_global.contactMaxCorrectingVel);
    dWorldSetContactSurfaceLayer(m_world, m_global.contactSurfaceLayer);

    for (const auto &p : description.planes)
        m_planes.push_back(dCreatePlane(m_space, p.plane[0], p.plane[1], p.plane[2], p.plane[3]));
    for (const auto &b : description.bodies)
        m_bodies.push_back(std::make_unique<Body>(b, m_world));
    sortById(m_bodies);
    for (const auto &j : description.joints)
        m_joints.push_back(createJoint(j, findBody(j.body1ID), findBody(j.body2ID), m_world));
    sortById(m_joints);
    for (const auto &g : description.geoms)
        m_geoms.push_back(std::make_unique<Geom>(g, findBody(g.bodyID), m_space));
    sortById(m_geoms);
    auto bodyLookup = [this](const std::string &id) { return findBody(id); };
    for (const auto &m : description.muscles)
        m_muscles.push_back(createMuscle(
            m, createStrap(m.id + "Strap", m.strap, bodyLookup, description.corrections),
            description.corrections));
    sortById(m_muscles);
    for (const auto &r : description.reporters) {
        switch (r.type) {
        case ReporterType::Position:
            m_reporters.push_back(std::make_unique<PositionReporter>(r, findBody(r.bodyID)));
            break;
        case ReporterType::SwingClearanceAbort:
            m_reporters.push_back(
                std::make_unique<SwingClearanceAbortReporter>(r, findBody(r.bodyID)));
            break;
        case ReporterType::Torque:
            m_reporters.push_back(
                std::make_unique<TorqueReporter>(r, findBody(r.bodyID), findMuscle(r.muscleID)));
            break;
        }
    }
    sortById(m_reporters);
    for (const auto &d : description.dataTargets) {
        DataTargetSource source;
        switch (d.targetKind) {
        case TargetKind::Body:
            source.body = findBody(d.targetID);
            break;
        case TargetKind::Joint:
            for (const auto &j : m_joints)
                if (j->id() == d.targetID)
                    source.joint = j.get();
            break;
        case TargetKind::Geom:
            for (const auto &g : m_geoms)
                if (g->id() == d.targetID)
                    source.geom = g.get();
            break;
        case TargetKind::Reporter:
            for (const auto &r : m_reporters)
                if (r->id() == d.targetID)
                    source.reporter = dynamic_cast<const PositionReporter *>(r.get());
            break;
        case TargetKind::None:
            break;
        }
        source.mechanicalEnergy = [this] { return m_mechanicalEnergy; };
        source.metabolicEnergy = [this] { return m_metabolicEnergy; };
        m_dataTargets.push_back(createDataTarget(d, std::move(source)));
    }
    sortById(m_dataTargets);
    for (const auto &c : description.controllers) {
        if (c.type == ControllerType::PIDMuscleLength) {
            m_controllers.push_back(std::make_unique<PIDMuscleLengthController>(
                c, findMuscle(c.muscleID), description.corrections));
        } else {
            DataTarget *target = nullptr;
            for (const auto &t : m_dataTargets)
                if (t->id() == c.dataTargetID)
                    target = t.get();
            m_targetControllers.push_back(std::make_unique<PIDTargetMatchController>(
                c, findMuscle(c.muscleID), target, [this] { return m_time; },
                description.corrections,
                [this](const std::string &message) { m_runMessages.push_back(message); }));
        }
    }
    sortById(m_controllers);
    sortById(m_targetControllers);
    for (const auto &d : description.drivers) {
        Drivable *target = nullptr;
        if (d.targetIsController) {
            for (const auto &c : m_controllers)
                if (c->id() == d.targetID)
                    target = c.get();
            for (const auto &c : m_targetControllers)
                if (c->id() == d.targetID)
                    target = c.get();
        } else {
            target = findMuscle(d.targetID);
        }
        m_drivers.push_back(createDriver(d, target));
        // The last cyclic driver in the file sets the cycle time, as in GaitSym 2014.
        if (m_drivers.back()->cycleTime() > 0)
            m_cycleTime = m_drivers.back()->cycleTime();
    }
    sortById(m_drivers);
    // Late initialisation: straps at the starting pose.
    for (auto &m : m_muscles)
        m->lateInitialise();
    for (const auto &d : m_drivers) {
        Muscle *driven = nullptr;
        if (d->description().targetIsController) {
            for (const auto &c : m_controllers)
                if (c.get() == d->target())
                    driven = c->muscle();
            for (const auto &c : m_targetControllers)
                if (c.get() == d->target())
                    driven = c->muscle();
        } else {
            driven = static_cast<Muscle *>(d->target());
        }
        if (driven && std::find(m_activeMuscles.begin(), m_activeMuscles.end(), driven) ==
                          m_activeMuscles.end())
            m_activeMuscles.push_back(driven);
    }
    // Torque reporters read their muscle's geometry, so it is kept up to date too.
    for (const auto &r : m_reporters)
        if (r->type() == ReporterType::Torque) {
            Muscle *m = findMuscle(r->description().muscleID);
            if (m && std::find(m_activeMuscles.begin(), m_activeMuscles.end(), m) ==
                         m_activeMuscles.end())
                m_activeMuscles.push_back(m);
        }
    std::sort(m_activeMuscles.begin(), m_activeMuscles.end(),
              [](const Muscle *a, const Muscle *b) { return a->id() < b->id(); });
    m_fitnessBody = findBody(m_global.distanceTravelledBodyID);

    // Command-line output settings apply unless GLOBAL gives its own (as in GaitSym 2014), but
    // for the file names: the user's -M and -K win (docs/compatibility.md).
    m_modelState = options.modelState;
    if (m_global.hasOutputModelStateFilename && !options.modelStateNamedByUser)
        m_modelState.fileName = m_global.outputModelStateFilename;
    if (m_global.hasOutputModelStateAtTime)
        m_modelState.atTime = m_global.outputModelStateAtTime;
    if (m_global.hasOutputModelStateAtCycle)
        m_modelState.atCycle = m_global.outputModelStateAtCycle;
    if (m_global.hasMungeModelState) {
        if (m_global.mungeModelState)
            m_modelState.form = ModelStateForm::Munged;
        else if (m_modelState.form == ModelStateForm::Munged)
            m_modelState.form = ModelStateForm::Relative;
    }
    if (options.simulationTimeLimit)
        m_global.timeLimit = *options.simulationTimeLimit;
    if (options.continueTime && description.stateSimulationTime)
        m_time = *description.stateSimulationTime;

    // Kinematics output: -K, or else GLOBAL OutputKinematicsFile.
    std::string kinematicsPath = options.kinematicsOutput;
    if (kinematicsPath.empty() && !m_global.outputKinematicsFile.empty())
        kinematicsPath = m_global.outputKinematicsFile;
    if (!kinematicsPath.empty() && !options.writeNoFiles) {
        std::vector<const Body *> bodies;
        for (const auto &b : m_bodies)
            bodies.push_back(b.get());
        m_kinematicsWriter = std::make_unique<KinematicsWriter>(
            outputPath(kinematicsPath), std::move(bodies), std::max(1, options.kinematicsStride));
        if (!m_kinematicsWriter->error().empty())
            m_buildError = m_kinematicsWriter->error();
    }
}

Simulation::~Simulation()
{
    flushDumps();
    m_dumps.clear();
    m_kinematicsWriter.reset();
    m_drivers.clear();
    m_targetControllers.clear();
    m_dataTargets.clear();
    m_controllers.clear();
    m_muscles.clear();
    m_reporters.clear();
    m_geoms.clear();
    m_joints.clear();
    m_bodies.clear();
    for (dGeomID p : m_planes)
        dGeomDestroy(p);
    if (m_contactGroup)
        dJointGroupDestroy(m_contactGroup);
    if (m_space)
        dSpaceDestroy(m_space);
    if (m_world)
        dWorldDestroy(m_world);
}

Muscle *Simulation::findMuscle(const std::string &id) const
{
    for (const auto &m : m_muscles)
        if (m->id() == id)
            return m.get();
    return nullptr;
}

void Simulation::updateIdleStrapPaths()
{
    for (const auto &m : m_muscles)
        if (std::find(m_activeMuscles.begin(), m_activeMuscles.end(), m.get()) ==
            m_activeMuscles.end())
            m->strap().updatePath();
}

Body *Simulation::findBody(const std::string &id) const
{
    if (id.empty())
        return nullptr;
    for (const auto &b : m_bodies)
        if (b->id() == id)
            return b.get();
    return nullptr;
}

namespace {

std::string pathInFolder(const std::string &folder, const std::string &fileName)
{
    if (folder.empty() || (!fileName.empty() && fileName[0] == '/'))
        return fileName;
    return folder + "/" + fileName;
}

std::string secondsText(double seconds)
{
    char text[64];
    std::snprintf(text, sizeof text, "%.6g", seconds);
    return text;
}

} // namespace

std::string Simulation::outputPath(const std::string &fileName) const
{
    return pathInFolder(m_options.outputDirectory, fileName);
}

std::vector<ModelNamedOutput> modelNamedOutputs(const ModelDescription &description,
                                                const SimulationOptions &options)
{
    const GlobalDescription &g = description.global;
    std::vector<ModelNamedOutput> outputs;
    auto add = [&](const char *attribute, const std::string &fileName, std::string when,
                   const SourceLocation &location) {
        ModelNamedOutput o{attribute, fileName, pathInFolder(options.outputDirectory, fileName),
                           std::move(when), location, {}};
        if (!options.allowModelPaths)
            o.problem = pathLeavesFolder(fileName, options.outputDirectory);
        outputs.push_back(std::move(o));
    };
    if (g.hasOutputModelStateFilename && !g.outputModelStateFilename.empty() &&
        !options.modelStateNamedByUser) {
        // The times follow GaitSym 2014: GLOBAL's win over the command line's.
        const double atTime = g.hasOutputModelStateAtTime ? g.outputModelStateAtTime
                                                          : options.modelState.atTime;
        const double atCycle = g.hasOutputModelStateAtCycle ? g.outputModelStateAtCycle
                                                            : options.modelState.atCycle;
        std::string when = atTime > 0    ? "at t = " + secondsText(atTime) + " s"
                           : atCycle >= 0 ? "after " + secondsText(atCycle) + " cycle(s)"
                                          : "when a time or cycle for it is given";
        add("OutputModelStateFilename", g.outputModelStateFilename, std::move(when),
            g.outputModelStateFilenameLocation);
    }
    if (!g.outputKinematicsFile.empty() && options.kinematicsOutput.empty())
        add("OutputKinematicsFile", g.outputKinematicsFile, "before every step",
            g.outputKinematicsFileLocation);
    return outputs;
}

DiagnosticList modelOutputDiagnostics(const ModelDescription &description,
                                      const SimulationOptions &options)
{
    DiagnosticList list;
    for (const ModelNamedOutput &o : modelNamedOutputs(description, options)) {
        if (o.problem.empty()) {
            list.note(o.location, "GLOBAL", "", o.attribute,
                      "this model asks to write " + o.fileName + " " + o.when + ", in " +
                          resolvedFolder(options.outputDirectory));
            continue;
        }
        const char *own = o.attribute == std::string("OutputKinematicsFile") ? "-K" : "-M";
        list.error(o.location, "GLOBAL", "", o.attribute,
                   "\"" + o.fileName + "\" " + o.problem +
                       ": a model file may only name files inside the output folder " +
                       resolvedFolder(options.outputDirectory) +
                       " (--output-dir, or the working folder); give " + kAllowModelPathsOption +
                       " if you trust this file, or " + own + " FILE to choose the file yourself");
    }
    return list;
}

std::vector<std::string> Simulation::dumpErrors() const
{
    std::vector<std::string> errors;
    for (const auto &d : m_dumps)
        if (d.file->failed())
            errors.push_back(d.file->path() + ": " + d.file->error());
    if (m_kinematicsWriter && !m_kinematicsWriter->error().empty())
        errors.push_back(m_kinematicsWriter->error());
    return errors;
}

std::vector<std::string> Simulation::enableDump(const std::string &name, std::string *error)
{
    // The file names are made from the model's IDs, so they follow the rule for the names a
    // model gives: inside the output folder.
    if (const std::string problem = pathLeavesFolder(name + ".dump", m_options.outputDirectory);
        !problem.empty() && !m_options.allowModelPaths) {
        if (error)
            *error = "the dump file name \"" + name + ".dump\" " + problem +
                     "; give " + kAllowModelPathsOption + " if you trust this model";
        return {};
    }
    // GaitSym 2014's look-up order; the first match is NAME.dump, later ones NAME.TYPE.dump.
    std::vector<std::string> files;
    auto add = [&](Dump::Kind kind, const void *element, const char *type,
                   const std::string &header) {
        const std::string file =
            files.empty() ? name + ".dump" : name + "." + type + ".dump";
        files.push_back(file);
        for (const auto &d : m_dumps)
            if (d.element == element)
                return;
        auto dump = std::make_unique<DumpFile>(outputPath(file), header);
        if (dump->failed() && error)
            *error = "cannot create the dump file " + dump->path() + ": " + dump->error();
        m_dumps.push_back({kind, element, std::move(dump)});
    };
    for (const auto &b : m_bodies)
        if (b->id() == name)
            add(Dump::BodyDump, b.get(), "BODY", b->dumpHeader());
    for (const auto &j : m_joints)
        if (j->id() == name) {
            j->setDumped(true);
            add(Dump::JointDump, j.get(), "JOINT", j->dumpHeader());
        }
    for (const auto &g : m_geoms)
        if (g->id() == name)
            add(Dump::GeomDump, g.get(), "GEOM", g->dumpHeader());
    for (const auto &m : m_muscles)
        if (m->id() == name) {
            add(Dump::MuscleDump, m.get(), "MUSCLE", m->dumpHeader());
            // The strap's force points go to NAMEStrap.dump beside it.
            const std::string strapFile = name + "Strap.dump";
            bool present = false;
            for (const auto &d : m_dumps)
                present = present || (d.kind == Dump::StrapDump && d.element == m.get());
            if (!present) {
                auto dump = std::make_unique<DumpFile>(outputPath(strapFile), m->strap().dumpHeader());
                if (dump->failed() && error)
                    *error = "cannot create the dump file " + dump->path() + ": " + dump->error();
                m_dumps.push_back({Dump::StrapDump, m.get(), std::move(dump)});
            }
            if (std::find(m_activeMuscles.begin(), m_activeMuscles.end(), m.get()) ==
                m_activeMuscles.end()) {
                m_activeMuscles.push_back(m.get());
                std::sort(m_activeMuscles.begin(), m_activeMuscles.end(),
                          [](const Muscle *a, const Muscle *b) { return a->id() < b->id(); });
            }
        }
    for (const auto &d : m_drivers)
        if (d->id() == name)
            add(Dump::DriverDump, d.get(), "DRIVER", d->dumpHeader());
    for (const auto &t : m_dataTargets)
        if (t->id() == name)
            add(Dump::DataTargetDump, t.get(), "DATATARGET", t->dumpHeader());
    for (const auto &r : m_reporters)
        if (r->id() == name)
            add(Dump::ReporterDump, r.get(), "REPORTER", r->dumpHeader());
    // Dumps are written by kind, then alphabetically.
    auto idOf = [](const Dump &d) -> const std::string & {
        switch (d.kind) {
        case Dump::BodyDump:
            return static_cast<const Body *>(d.element)->id();
        case Dump::JointDump:
            return static_cast<const Joint *>(d.element)->id();
        case Dump::GeomDump:
            return static_cast<const Geom *>(d.element)->id();
        case Dump::MuscleDump:
        case Dump::StrapDump:
            return static_cast<const Muscle *>(d.element)->id();
        case Dump::DriverDump:
            return static_cast<const Driver *>(d.element)->id();
        case Dump::DataTargetDump:
            return static_cast<const DataTarget *>(d.element)->id();
        case Dump::ReporterDump:
            break;
        }
        return static_cast<const Reporter *>(d.element)->id();
    };
    // By kind (a muscle's strap right after the muscle), then alphabetically.
    auto rank = [](Dump::Kind k) { return k == Dump::StrapDump ? int(Dump::MuscleDump) : int(k); };
    std::stable_sort(m_dumps.begin(), m_dumps.end(), [&](const Dump &a, const Dump &b) {
        if (rank(a.kind) != rank(b.kind))
            return rank(a.kind) < rank(b.kind);
        if (idOf(a) != idOf(b))
            return idOf(a) < idOf(b);
        return a.kind < b.kind;
    });
    return files;
}

void Simulation::nearCallback(void *data, dGeomID o1, dGeomID o2)
{
    static_cast<Simulation *>(data)->collide(o1, o2);
}

void Simulation::collide(dGeomID o1, dGeomID o2)
{
    dBodyID b1 = dGeomGetBody(o1);
    dBodyID b2 = dGeomGetBody(o2);
    if (!m_global.allowInternalCollisions && (b1 != nullptr) == (b2 != nullptr))
        return;
    if (!m_global.allowConnectedCollisions && b1 && b2 &&
        dAreConnectedExcluding(b1, b2, dJointTypeContact))
        return;

    auto *g1 = static_cast<Geom *>(dGeomGetData(o1));
    auto *g2 = static_cast<Geom *>(dGeomGetData(o2));
    // Unset values (CFM -1, ERP 2, mu infinity, bounce -1, as planes have) give way to the other
    // geom's: max CFM, min ERP, min mu, max bounce.
    static const GeomDescription unset;
    const GeomDescription &p1 = g1 ? g1->description() : unset;
    const GeomDescription &p2 = g2 ? g2->description() : unset;
    const double cfm = std::max(p1.softCFM, p2.softCFM);
    const double erp = std::min(p1.softERP, p2.softERP);
    const double mu = std::min(p1.mu, p2.mu);
    const double bounce = std::max(p1.bounce, p2.bounce);

    constexpr int kMaxContacts = 16;
    dContact contacts[kMaxContacts];
    const int n = dCollide(o1, o2, kMaxContacts, &contacts[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
        dSurfaceParameters &s = contacts[i].surface;
        s = dSurfaceParameters{};
        s.mode = dContactApprox1;
        s.mu = std::isinf(mu) ? dInfinity : mu;
        if (bounce >= 0) {
            s.mode |= dContactBounce;
            s.bounce = bounce;
            s.bounce_vel = 0;
        }
        if (cfm >= 0) {
            s.mode |= dContactSoftCFM;
            s.soft_cfm = cfm;
        }
        if (erp <= 1) {
            s.mode |= dContactSoftERP;
            s.soft_erp = erp;
        }
        dJointID joint = dJointCreateContact(m_world, m_contactGroup, &contacts[i]);
        dJointAttach(joint, b1, b2);
        if ((g1 && g1->description().abort) || (g2 && g2->description().abort))
            m_contactAbort = true;
        if (m_contactCount == m_contactPool.size())
            m_contactPool.push_back(std::make_unique<Contact>());
        Contact &c = *m_contactPool[m_contactCount++];
        c.joint = joint;
        c.position = Eigen::Vector3d(contacts[i].geom.pos[0], contacts[i].geom.pos[1],
                                     contacts[i].geom.pos[2]);
        // The feedback's f1 acts on ODE's first body (the environment is never first).
        dBodyID first = dJointGetBody(joint, 0), second = dJointGetBody(joint, 1);
        c.body1 = first ? static_cast<const Body *>(dBodyGetData(first)) : nullptr;
        c.body2 = second ? static_cast<const Body *>(dBodyGetData(second)) : nullptr;
        dJointSetFeedback(joint, &c.feedback);
        if (g1)
            g1->addContact(&c);
        if (g2)
            g2->addContact(&c);
    }
}

void Simulation::step()
{
    using Clock = std::chrono::steady_clock;
    const Clock::time_point stepStart = m_profiling ? Clock::now() : Clock::time_point();
    tCurrentOdeMessage = &m_odeMessage;
    const double h = m_global.integrationStepSize;
    if (m_options.kinematicsInput) {
        replayStep();
        return;
    }

    // The model state is written before the step, as in GaitSym 2014; here before the step's
    // drivers, muscles and controllers run, so that the file holds exactly what a continued
    // run needs (the bodies have not moved yet either way).
    bool writeState = false;
    if (m_modelState.atTime > 0 && m_time >= m_modelState.atTime) {
        m_modelState.atTime = 0;
        writeState = true;
    } else if (m_modelState.atCycle >= 0 && m_cycleTime > 0 &&
               m_time >= m_cycleTime * m_modelState.atCycle) {
        m_modelState.atCycle = -1;
        writeState = true;
    }
    if (writeState && m_options.writeNoFiles) {
        m_modelStateWritten = true;
    } else if (writeState) {
        std::string message;
        const std::string path = outputPath(m_modelState.fileName);
        if (writeModelState(path, m_modelState.form, m_modelState.mungeRotation, message)) {
            m_modelStateFiles.push_back(path);
            m_modelStateWritten = true;
        } else {
            m_runMessages.push_back(message);
        }
    }


    // Data targets are matched on the state before the step.
    matchDataTargets();

    // Collisions.
    dJointGroupEmpty(m_contactGroup);
    m_contactCount = 0;
    for (auto &g : m_geoms)
        g->clearContacts();
    dSpaceCollide(m_space, this, &Simulation::nearCallback);

    // Drivers set activations (muscles compute their tension from the previous step's strap),
    // then the straps are recomputed and the tensions applied along them.
    for (auto &d : m_drivers)
        if (Drivable *target = d->target())
            target->setActivation(d->value(m_time), h);
    // A tension that is not finite is not handed to ODE, whose step would only fail on it
    // somewhere inside: the world step is skipped and the muscle is named as the failure.
    bool finiteTensions = true;
    for (Muscle *m : m_activeMuscles) {
        m->strap().calculate(h);
        if (std::isfinite(m->tension()))
            m->strap().applyTension(m->tension());
        else
            finiteTensions = false;
    }

    // Joints (stop torques from the previous step's feedback, motor angles).
    for (auto &j : m_joints)
        j->update(m_time);

    // The kinematics row belongs before the step, so the first is at t = 0.
    if (m_kinematicsWriter)
        m_kinematicsWriter->write(m_stepCount, m_time);

    const Clock::time_point worldStart = m_profiling ? Clock::now() : Clock::time_point();
    try {
        // Without finite tensions the abort check after the step names the muscle.
        if (finiteTensions) {
            if (m_global.stepType == StepType::QuickStep)
                dWorldQuickStep(m_world, h);
            else
                dWorldStep(m_world, h);
        }
    } catch (const std::runtime_error &e) {
        if (m_odeError.empty())
            m_odeError = e.what();
    }
    if (m_profiling)
        m_timings.worldStepSeconds +=
            std::chrono::duration<double>(Clock::now() - worldStart).count();
    m_time += h;
    ++m_stepCount;

    for (Muscle *m : m_activeMuscles) {
        // A muscle nobody drives has no activation and spends nothing (as in GaitSym 2014).
        if (!m->driven())
            continue;
        m_mechanicalEnergy += m->mechanicalPower() * h;
        m_metabolicEnergy += m->metabolicPower() * h;
    }
    m_metabolicEnergy += m_global.bmr * h;
    writeDumps();
    if (m_profiling)
        m_timings.stepSeconds += std::chrono::duration<double>(Clock::now() - stepStart).count();
}

void Simulation::writeDumps()
{
    for (auto &d : m_dumps) {
        m_row.clear();
        switch (d.kind) {
        case Dump::BodyDump:
            static_cast<const Body *>(d.element)->dumpRow(m_row, m_time, m_global.gravity);
            break;
        case Dump::JointDump:
            static_cast<const Joint *>(d.element)->dumpRow(m_row, m_time);
            break;
        case Dump::GeomDump:
            static_cast<const Geom *>(d.element)->dumpRow(m_row, m_time);
            break;
        case Dump::MuscleDump:
            static_cast<const Muscle *>(d.element)->dumpRow(m_row, m_time);
            break;
        case Dump::StrapDump: {
            const auto *m = static_cast<const Muscle *>(d.element);
            m->strap().dumpRows(m_row, m_time, m->tension());
            break;
        }
        case Dump::DriverDump:
            static_cast<const Driver *>(d.element)->dumpRow(m_row, m_time);
            break;
        case Dump::DataTargetDump:
            static_cast<const DataTarget *>(d.element)->dumpRow(m_row, m_time);
            break;
        case Dump::ReporterDump:
            static_cast<const Reporter *>(d.element)->dumpRow(m_row, m_time);
            break;
        }
        d.file->write(m_row);
    }
}

void Simulation::flushDumps()
{
    for (auto &d : m_dumps)
        d.file->flush();
    if (m_kinematicsWriter)
        m_kinematicsWriter->flush();
}

void Simulation::matchDataTargets()
{
    if (m_global.fitnessType == FitnessType::DistanceTravelled || m_dataTargets.empty())
        return;
    // Each match adds its score; MiniMax adds the worst score of the targets matched now.
    bool matched = false;
    double worst = kInfinity;
    for (auto &t : m_dataTargets) {
        const auto k = t->match(m_time, m_global.integrationStepSize);
        if (!k)
            continue;
        const double score = t->score(t->errorAt(*k));
        t->addScore(score);
        m_kinematicMatch += score;
        worst = std::min(worst, score);
        matched = true;
        if (score < t->description().abortThreshold)
            m_dataTargetAbort = true;
    }
    if (matched)
        m_kinematicMatchMiniMax += worst;
}

void Simulation::replayStep()
{
    // Recorded poses instead of physics: straps, data targets and dumps still run.
    const KinematicsRecord &record = *m_options.kinematicsInput;
    if (m_kinematicsFrame >= record.frames.size()) {
        m_endKind = EndKind::KinematicsEnd;
        m_endReason = "end of the kinematics file";
        return;
    }
    const KinematicsFrame &frame = record.frames[m_kinematicsFrame++];
    m_time = frame.time;
    for (size_t i = 0; i < m_bodies.size() && i < frame.poses.size(); ++i) {
        const auto &pose = frame.poses[i];
        dBodyID b = m_bodies[i]->odeBody();
        dBodySetPosition(b, pose[0], pose[1], pose[2]);
        const dQuaternion q = {pose[3], pose[4], pose[5], pose[6]};
        dBodySetQuaternion(b, q);
    }
    matchDataTargets();
    for (Muscle *m : m_activeMuscles)
        m->strap().calculate(m_global.integrationStepSize);
    ++m_stepCount;
    writeDumps();
}

bool Simulation::shouldQuit()
{
    if (m_endKind != EndKind::Running)
        return true;
    if (m_options.kinematicsInput && m_kinematicsFrame >= m_options.kinematicsInput->frames.size()) {
        m_endKind = EndKind::KinematicsEnd;
        m_endReason = "end of the kinematics file";
    } else if (m_global.timeLimit > 0 && m_time > m_global.timeLimit) {
        m_endKind = EndKind::TimeLimit;
        m_endReason = "time limit";
    } else if (m_global.mechanicalEnergyLimit > 0 &&
               m_mechanicalEnergy > m_global.mechanicalEnergyLimit) {
        m_endKind = EndKind::MechanicalEnergyLimit;
        m_endReason = "mechanical energy limit";
    } else if (m_global.metabolicEnergyLimit > 0 &&
               m_metabolicEnergy > m_global.metabolicEnergyLimit) {
        m_endKind = EndKind::MetabolicEnergyLimit;
        m_endReason = "metabolic energy limit";
    }
    return m_endKind != EndKind::Running;
}

std::string Simulation::firstNonFiniteElement() const
{
    for (const auto &b : m_bodies)
        if (!b->position().allFinite() || !b->orientation().coeffs().allFinite() ||
            !b->linearVelocity().allFinite() || !b->angularVelocity().allFinite())
            return "BODY " + b->id();
    for (const auto &j : m_joints) {
        const dJointFeedback &f = j->feedback();
        for (int i = 0; i < 3; ++i)
            if (!std::isfinite(f.f1[i]) || !std::isfinite(f.t1[i]) || !std::isfinite(f.f2[i]) ||
                !std::isfinite(f.t2[i]))
                return "JOINT " + j->id();
    }
    for (const auto &m : m_muscles)
        if (!std::isfinite(m->tension()))
            return "MUSCLE " + m->id();
    // Finite tensions can still give a power, or a sum of powers, that is not finite: the
    // muscle named is the first whose power is not finite, or else the one with the largest
    // power; without driven muscles only GLOBAL's BMR adds to the energy.
    if (!std::isfinite(m_mechanicalEnergy) || !std::isfinite(m_metabolicEnergy)) {
        const Muscle *named = nullptr;
        double largest = -1;
        for (const Muscle *m : m_activeMuscles) {
            if (!m->driven())
                continue;
            const double mechanical = m->mechanicalPower(), metabolic = m->metabolicPower();
            if (!std::isfinite(mechanical) || !std::isfinite(metabolic))
                return "MUSCLE " + m->id();
            if (std::max(std::abs(mechanical), std::abs(metabolic)) > largest) {
                largest = std::max(std::abs(mechanical), std::abs(metabolic));
                named = m;
            }
        }
        return named ? "MUSCLE " + named->id() : std::string("GLOBAL");
    }
    return std::string();
}

bool Simulation::testForCatastrophe()
{
    auto abort = [this](const std::string &reason) {
        m_endKind = EndKind::Abort;
        m_endReason = "Failed due to " + reason;
        return true;
    };
    // Numerical failure: ODE reported a problem, or some value is no longer finite. This takes
    // the place of GaitSym 2014's ODE-warning, simulation-error and numerical-error aborts; the
    // score is the fitness of the last step whose state was finite.
    auto numericalFailure = [this](const std::string &where) {
        m_endKind = EndKind::NumericalFailure;
        char time[40];
        std::snprintf(time, sizeof time, "%.17g", m_time);
        m_endReason = std::string("numerical failure at t = ") + time + " in " + where;
        return true;
    };
    if (!m_odeError.empty())
        return numericalFailure("ODE (" + m_odeError + ")");
    if (!m_odeMessage.empty())
        return numericalFailure("ODE (ODE message " + m_odeMessage + ")");
    if (const std::string element = firstNonFiniteElement(); !element.empty())
        return numericalFailure(element + " (a value is not finite)");
    if (m_contactAbort)
        return abort("contact abort");
    if (m_dataTargetAbort)
        return abort("DataTarget abort");
    for (const auto &b : m_bodies) {
        const int e = b->boundsError();
        if (e >= 1 && e <= 3)
            return abort("position error " + std::to_string(e) + " in: " + b->id());
        if (e >= 4)
            return abort("velocity error " + std::to_string(e) + " in: " + b->id());
    }
    for (const auto &j : m_joints)
        if (auto reason = j->abortReason())
            return abort(*reason);
    for (const auto &r : m_reporters)
        if (auto reason = r->abortReason())
            return abort(*reason);
    if (m_modelStateWritten && m_global.abortAfterModelStateOutput) {
        m_endKind = EndKind::Abort;
        m_endReason = "Abort because ModelState successfully written";
        return true;
    }
    m_lastFiniteFitness = fitness();
    m_lastFiniteMechanicalEnergy = m_mechanicalEnergy;
    m_lastFiniteMetabolicEnergy = m_metabolicEnergy;
    return false;
}

double Simulation::fitness() const
{
    if (m_endKind == EndKind::NumericalFailure)
        return m_lastFiniteFitness;
    switch (m_global.fitnessType) {
    case FitnessType::DistanceTravelled: {
        if (!m_fitnessBody)
            return 0;
        const double x = m_fitnessBody->position().x();
        return std::isfinite(x) ? x : 0;
    }
    case FitnessType::KinematicMatch:
        return m_kinematicMatch;
    case FitnessType::KinematicMatchMiniMax:
        return m_kinematicMatchMiniMax;
    }
    return 0;
}

} // namespace gaitsym
