// SPDX-License-Identifier: GPL-3.0-or-later
// Simulation: the running model: ODE world and space, the elements built from a
// ModelDescription, and one step in GaitSym 2014's order of operations.
#pragma once

#include "config/ModelDescription.h"
#include "io/DumpFile.h"
#include "model/Body.h"
#include "model/geoms/Geom.h"
#include "model/joints/Joint.h"
#include "io/KinematicsFile.h"
#include "model/controllers/PIDMuscleLengthController.h"
#include "model/controllers/PIDTargetMatchController.h"
#include "model/datatargets/DataTarget.h"
#include "model/drivers/Driver.h"
#include "model/muscles/Muscle.h"
#include "model/reporters/PositionReporter.h"

#include <ode/ode.h>

#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace gaitsym {

enum class ModelStateForm { Relative, World, Munged };

struct ModelStateSettings {
    std::string fileName = "ModelState.xml";
    double atTime = -1;  // > 0 to take effect
    double atCycle = -1; // >= 0 to take effect (needs a cyclic driver)
    ModelStateForm form = ModelStateForm::Relative;
    bool mungeRotation = false;
};

struct SimulationOptions {
    std::string outputDirectory; // dumps and model state go here (empty: working folder)
    ModelStateSettings modelState;
    std::optional<double> simulationTimeLimit; // -ST, applied after loading
    bool continueTime = false;                 // start at STATE SimulationTime
    std::string kinematicsOutput;              // -K (wins over GLOBAL OutputKinematicsFile)
    // -M given: modelState.fileName wins over GLOBAL OutputModelStateFilename.
    bool modelStateNamedByUser = false;
    // --allow-model-paths: the files a model names may lie outside outputDirectory.
    bool allowModelPaths = false;
    int kinematicsStride = 1;                  // -S: a kinematics row every n steps
    // -J / GLOBAL InputKinematicsFile: recorded poses replayed instead of simulated.
    std::shared_ptr<const KinematicsRecord> kinematicsInput;
    // Batch evaluation: the model state and the kinematics are not written, but the run goes
    // on as if the model state had been (AbortAfterModelStateOutput still ends it), so the score
    // is the one a plain run of the same model gives.
    bool writeNoFiles = false;
};

// A file the model file itself names for writing, and whether the run may write it: only inside
// the output folder, unless allowModelPaths (io/OutputPaths.h). A name the command line
// overrides is not listed.
struct ModelNamedOutput {
    std::string attribute; // GLOBAL OutputModelStateFilename or OutputKinematicsFile
    std::string fileName;  // as the model gives it
    std::string path;      // where it would be written (outputDirectory prefixed)
    std::string when;      // "at t = 0.5 s", "before every step", ...
    SourceLocation location;
    std::string problem; // why it may not be written; empty when it may
};
std::vector<ModelNamedOutput> modelNamedOutputs(const ModelDescription &description,
                                                const SimulationOptions &options);
// For each model-named output a located note ("this model asks to write ModelState.xml at
// t = 0.5 s, in FOLDER") or, when it may not be written, a located error naming the option that
// allows it. A Simulation is not built while there is an error.
DiagnosticList modelOutputDiagnostics(const ModelDescription &description,
                                      const SimulationOptions &options);

enum class EndKind {
    Running,
    TimeLimit,
    MechanicalEnergyLimit,
    MetabolicEnergyLimit,
    KinematicsEnd,
    Abort,
    // A non-finite value in the state, or an ODE error or message: the run cannot go on.
    NumericalFailure
};

class Simulation {
public:
    // Builds the world; throws ModelError for a description with errors.
    Simulation(const ModelDescription &description, const SimulationOptions &options);
    ~Simulation();
    Simulation(const Simulation &) = delete;
    Simulation &operator=(const Simulation &) = delete;

    // Turns on NAME.dump for every element with that ID; returns the files it will write. A file
    // that cannot be created is reported in `error`.
    std::vector<std::string> enableDump(const std::string &name, std::string *error = nullptr);
    // Dump files that could not be written to (full disk, say), with the reason.
    std::vector<std::string> dumpErrors() const;

    void step();
    // True when a normal end condition holds (checked before each step).
    bool shouldQuit();
    // True when the run must abort (checked after each step); the reason is in endReason().
    bool testForCatastrophe();

    double time() const { return m_time; }
    long long stepCount() const { return m_stepCount; }
    double stepSize() const { return m_global.integrationStepSize; }
    double timeLimit() const { return m_global.timeLimit; }
    double fitness() const;
    // Problems opening output files found while building (kinematics output).
    const std::string &buildError() const { return m_buildError; }
    // After a numerical failure, the energies (like the fitness) are those of the last step
    // whose state was finite.
    double mechanicalEnergy() const
    {
        return m_endKind == EndKind::NumericalFailure ? m_lastFiniteMechanicalEnergy
                                                      : m_mechanicalEnergy;
    }
    double metabolicEnergy() const
    {
        return m_endKind == EndKind::NumericalFailure ? m_lastFiniteMetabolicEnergy
                                                      : m_metabolicEnergy;
    }
    EndKind endKind() const { return m_endKind; }
    const std::string &endReason() const { return m_endReason; }
    // Model-state files written during the run.
    const std::vector<std::string> &modelStateFiles() const { return m_modelStateFiles; }
    // Diagnostics produced while running (for example a model state that could not be written).
    const std::vector<std::string> &runMessages() const { return m_runMessages; }

    const ModelDescription &description() const { return m_description; }
    const GlobalDescription &global() const { return m_global; }
    const std::vector<std::unique_ptr<Body>> &bodies() const { return m_bodies; }
    const std::vector<std::unique_ptr<Joint>> &joints() const { return m_joints; }
    const std::vector<std::unique_ptr<Geom>> &geoms() const { return m_geoms; }
    const std::vector<std::unique_ptr<Reporter>> &reporters() const { return m_reporters; }
    const std::vector<std::unique_ptr<DataTarget>> &dataTargets() const { return m_dataTargets; }
    const std::vector<std::unique_ptr<Muscle>> &muscles() const { return m_muscles; }
    const std::vector<std::unique_ptr<Driver>> &drivers() const { return m_drivers; }
    const std::vector<std::unique_ptr<PIDMuscleLengthController>> &controllers() const
    {
        return m_controllers;
    }
    const std::vector<std::unique_ptr<PIDTargetMatchController>> &targetControllers() const
    {
        return m_targetControllers;
    }
    Muscle *findMuscle(const std::string &id) const;
    // The cycle time of the last cyclic driver in the file (for OutputModelStateAtCycle).
    double cycleTime() const { return m_cycleTime; }
    Body *findBody(const std::string &id) const;
    // The contacts of the last step.
    std::span<const std::unique_ptr<Contact>> contacts() const
    {
        return {m_contactPool.data(), m_contactCount};
    }
    // Recomputes the paths of the straps the step loop skips (muscles that no driver targets
    // and nobody dumps), so that a drawn snapshot shows every muscle where it is now. Their
    // lengths and velocities are untouched.
    void updateIdleStrapPaths();

    // Writes the current state as a model file (see io/ModelStateWriter). Returns false and a
    // message if it cannot be written.
    bool writeModelState(const std::string &path, ModelStateForm form, bool mungeRotation,
                         std::string &message) const;
    void flushDumps();
    dWorldID world() const { return m_world; }

    // Wall time spent in step() and in ODE's world step inside it (for the benchmarks).
    struct StepTimings {
        double stepSeconds = 0;
        double worldStepSeconds = 0;
    };
    void setProfiling(bool on) { m_profiling = on; }
    const StepTimings &timings() const { return m_timings; }

private:
    static void nearCallback(void *data, dGeomID o1, dGeomID o2);
    void collide(dGeomID o1, dGeomID o2);
    void writeDumps();
    std::string outputPath(const std::string &fileName) const;

    ModelDescription m_description;
    GlobalDescription m_global;
    SimulationOptions m_options;
    dWorldID m_world = nullptr;
    dSpaceID m_space = nullptr;
    dJointGroupID m_contactGroup = nullptr;
    std::vector<dGeomID> m_planes;
    std::vector<std::unique_ptr<Body>> m_bodies; // alphabetical by ID, as every list here
    std::vector<std::unique_ptr<Joint>> m_joints;
    std::vector<std::unique_ptr<Geom>> m_geoms;
    std::vector<std::unique_ptr<Reporter>> m_reporters;
    std::vector<std::unique_ptr<DataTarget>> m_dataTargets;
    std::vector<std::unique_ptr<PIDTargetMatchController>> m_targetControllers;
    std::vector<std::unique_ptr<Muscle>> m_muscles;
    std::vector<std::unique_ptr<Driver>> m_drivers;
    std::vector<std::unique_ptr<PIDMuscleLengthController>> m_controllers;
    // Muscles whose strap must be recomputed each step: driven ones (their force) and dumped
    // ones (their output). The others make no force and nobody reads their geometry.
    std::vector<Muscle *> m_activeMuscles;
    double m_cycleTime = 0;
    Body *m_fitnessBody = nullptr;
    // Contacts of the current step; the storage is reused from step to step.
    std::vector<std::unique_ptr<Contact>> m_contactPool;
    size_t m_contactCount = 0;

    struct Dump {
        enum Kind {
            BodyDump,
            JointDump,
            GeomDump,
            MuscleDump,
            StrapDump,
            DriverDump,
            DataTargetDump,
            ReporterDump
        } kind;
        const void *element;
        std::unique_ptr<DumpFile> file;
    };
    std::vector<Dump> m_dumps;
    std::string m_row;

    double m_time = 0;
    long long m_stepCount = 0;
    double m_mechanicalEnergy = 0;
    double m_metabolicEnergy = 0;
    bool m_contactAbort = false;
    bool m_dataTargetAbort = false;
    double m_lastFiniteFitness = 0;
    double m_lastFiniteMechanicalEnergy = 0, m_lastFiniteMetabolicEnergy = 0;
    // The first element whose state is not finite, or empty.
    std::string firstNonFiniteElement() const;
    double m_kinematicMatch = 0, m_kinematicMatchMiniMax = 0;
    std::unique_ptr<KinematicsWriter> m_kinematicsWriter;
    size_t m_kinematicsFrame = 0;
    void replayStep();
    void matchDataTargets();
    bool m_modelStateWritten = false;
    ModelStateSettings m_modelState;
    std::vector<std::string> m_modelStateFiles;
    std::vector<std::string> m_runMessages;
    EndKind m_endKind = EndKind::Running;
    std::string m_endReason;
    std::string m_odeMessage;
    std::string m_odeError;
    std::string m_buildError;
    bool m_profiling = false;
    StepTimings m_timings;
};

} // namespace gaitsym
