// SPDX-License-Identifier: GPL-3.0-or-later
// ModelDescription: everything a model file says, as plain resolved values (world coordinates
// at the starting pose) with source locations. Built by parseModel(), consumed by Simulation.
#pragma once

#include "Corrections.h"
#include "Diagnostics.h"
#include "XmlReader.h"
#include "mesh/TriangleMesh.h"

#include <Eigen/Geometry>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

class AttributeObserver;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

enum class StepType { WorldStep, QuickStep };
enum class FitnessType { DistanceTravelled, KinematicMatch, KinematicMatchMiniMax };

struct GlobalDescription {
    SourceLocation location;
    Eigen::Vector3d gravity{0, 0, -9.81};
    double integrationStepSize = 1e-4;
    double erp = 0.2;
    double cfm = 1e-10;
    StepType stepType = StepType::WorldStep;
    double contactMaxCorrectingVel = kInfinity;
    double contactSurfaceLayer = 0;
    bool allowInternalCollisions = false;
    bool allowConnectedCollisions = false;
    double bmr = 0;
    double timeLimit = 0;
    double mechanicalEnergyLimit = 0;
    double metabolicEnergyLimit = 0;
    FitnessType fitnessType = FitnessType::DistanceTravelled;
    std::string distanceTravelledBodyID;
    std::string outputModelStateFilename;
    double outputModelStateAtTime = -1;
    double outputModelStateAtCycle = -1;
    bool mungeModelState = false;
    bool abortAfterModelStateOutput = false;
    bool yUp = false;
    std::string outputKinematicsFile;
    std::string inputKinematicsFile;
    // Which of the output settings the file gave (they override the command line).
    bool hasOutputModelStateFilename = false;
    bool hasOutputModelStateAtTime = false;
    bool hasOutputModelStateAtCycle = false;
    bool hasMungeModelState = false;
    // Where the file names to write were given: a name that leaves the output folder is
    // reported there (io/OutputPaths.h).
    SourceLocation outputModelStateFilenameLocation;
    SourceLocation outputKinematicsFileLocation;
};

struct BodyDescription {
    std::string id;
    SourceLocation location;
    size_t elementIndex = 0; // index into the XmlDocument, for writing the model state
    double mass = 1;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity(); // about the COM, body axes
    Eigen::Vector3d position = Eigen::Vector3d::Zero();    // world COM
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d linearVelocity = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
    Eigen::Vector3d positionLowBound = Eigen::Vector3d::Constant(-kInfinity);
    Eigen::Vector3d positionHighBound = Eigen::Vector3d::Constant(kInfinity);
    Eigen::Vector3d linearVelocityLowBound = Eigen::Vector3d::Constant(-kInfinity);
    Eigen::Vector3d linearVelocityHighBound = Eigen::Vector3d::Constant(kInfinity);
    std::optional<double> linearDamping, angularDamping;
    std::optional<double> linearDampingThreshold, angularDampingThreshold;
    std::optional<double> maxAngularSpeed;
    // Graphics and mass-from-mesh attributes, kept for the viewers and for Density.
    std::string graphicFile;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    bool clockwise = false;
    bool badMesh = false;
    double verticesAsSpheresRadius = 0;
    double density = -1;
};

struct MarkerDescription {
    std::string id;
    SourceLocation location;
    std::string bodyID; // empty for World
    Eigen::Vector3d worldPosition = Eigen::Vector3d::Zero();
    Eigen::Quaterniond worldOrientation = Eigen::Quaterniond::Identity();
};

enum class JointType { Hinge, FloatingHinge, Ball, Fixed, Universal, AMotor, Slider };
enum class BallAxisMode { None, FixedEuler, UserEuler };

// Stop parameters shared by hinge-like joints (ODE dParam* values after conversion).
struct StopParameters {
    std::optional<double> cfm, erp;
    double bounce = 0;
};

struct JointDescription {
    JointType type = JointType::Hinge;
    std::string typeName;
    std::string id;
    SourceLocation location;
    size_t elementIndex = 0;
    std::string body1ID, body2ID; // empty means World
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero(); // world
    // The anchor's point on Body2, when a model-state file gives it (Body2HingeAnchor,
    // Body2BallAnchor): the joint then keeps the small separation it had when saved.
    std::optional<Eigen::Vector3d> anchor2;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // world, unit
    Eigen::Vector3d axis2 = Eigen::Vector3d::UnitY(); // world, unit (Universal)
    double startReference = 0;                        // angle or distance at the start pose
    double loStop = -kInfinity, hiStop = kInfinity;   // as given (before shifting)
    bool hasStops = false;
    StopParameters stop;
    double loStopTorqueLimit = -kInfinity, hiStopTorqueLimit = kInfinity;
    int stopTorqueWindow = 0;
    // Ball joints with stops.
    BallAxisMode axisMode = BallAxisMode::None;
    Eigen::Vector3d ballAxes[3]; // world, unit
    double ballLo[3] = {-kInfinity, -kInfinity, -kInfinity};
    double ballHi[3] = {kInfinity, kInfinity, kInfinity};
    // AMotor.
    std::optional<double> maxTorque;
    double targetVelocity = 0;
};

enum class GeomType { Sphere, CappedCylinder, Box };

struct GeomDescription {
    GeomType type = GeomType::Sphere;
    std::string id;
    SourceLocation location;
    size_t elementIndex = 0;
    std::string bodyID;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(); // in the body frame
    Eigen::Quaterniond offsetOrientation = Eigen::Quaterniond::Identity();
    double radius = 0, length = 0;
    Eigen::Vector3d dimensions = Eigen::Vector3d::Zero();
    double softCFM = -1;      // < 0: not set
    double softERP = 2;       // > 1: not set
    double bounce = -1;       // < 0: not set
    double mu = kInfinity;
    bool abort = false;
};

enum class ReporterType { Position, Torque, SwingClearanceAbort };

struct ReporterDescription {
    ReporterType type = ReporterType::Position;
    std::string id;
    SourceLocation location;
    size_t elementIndex = 0;
    std::string bodyID;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(); // in the body frame (Torque: pivot)
    Eigen::Quaterniond offsetOrientation = Eigen::Quaterniond::Identity();
    // Torque reporters.
    std::string muscleID;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX(); // in the body frame, unit
    // SwingClearanceAbort reporters.
    double heightThreshold = 0, velocityThreshold = 0;
    int upAxis = 2;
    std::optional<Eigen::Vector3d> directionAxis; // world, unit
};

enum class DataTargetType { Scalar, Vector, Quaternion };
enum class DataType {
    XP, YP, ZP, Q0, Q1, Q2, Q3, XV, YV, ZV, XRV, YRV, ZRV, Angle, MetabolicEnergy, MechanicalEnergy
};
enum class TargetKind { None, Body, Joint, Geom, Reporter };

struct DataTargetDescription {
    DataTargetType type = DataTargetType::Scalar;
    std::string id;
    SourceLocation location;
    size_t elementIndex = 0;
    DataType dataType = DataType::XP;
    std::string targetID;
    TargetKind targetKind = TargetKind::None;
    std::vector<double> times;
    std::vector<double> values; // 1, 3 or 4 (w x y z, unit) numbers per time
    double intercept = 1, slope = 1;
    bool square = false;
    double abortThreshold = -kInfinity;
    bool visible = true;
};

enum class StrapType { TwoPoint, ThreePoint, NPoint, CylinderWrap, TwoCylinderWrap };

// A point fixed to a body (null body ID: World), in that body's frame.
struct AttachmentDescription {
    std::string bodyID;
    Eigen::Vector3d local = Eigen::Vector3d::Zero();
    Eigen::Vector3d world = Eigen::Vector3d::Zero(); // at the starting pose
};

struct StrapDescription {
    StrapType type = StrapType::TwoPoint;
    AttachmentDescription origin, insertion;
    std::vector<AttachmentDescription> viaPoints; // ThreePoint: the midpoint; NPoint: in order
    // Cylinder wraps: the cylinder's body, its centre(s) and orientation in that body's frame
    // (the cylinder axis is the local Z of the orientation), and radius(es).
    std::string cylinderBodyID;
    Eigen::Vector3d cylinderPosition = Eigen::Vector3d::Zero();
    Eigen::Vector3d cylinder2Position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond cylinderOrientation = Eigen::Quaterniond::Identity();
    double cylinderRadius = 0, cylinder2Radius = 0;
};

enum class MuscleType {
    MinettiAlexander,
    MinettiAlexanderExtended,
    MinettiAlexanderComplete,
    UmbergerGerritsenMartin,
    DampedSpring
};
enum class StrainModel { Linear, Square };

// Every muscle type's parameters (each type reads the ones it needs).
struct MuscleDescription {
    MuscleType type = MuscleType::MinettiAlexander;
    std::string typeName;
    std::string id;
    SourceLocation location;
    size_t elementIndex = 0;
    StrapDescription strap;
    double pca = 0, fibreLength = 0, forcePerUnitArea = 0, vMaxFactor = 0, activationK = 0;
    double tendonLength = 0, serialStrainAtFmax = 0, parallelStrainAtFmax = 0;
    double serialStrainRateAtFmax = 0, parallelStrainRateAtFmax = 0;
    StrainModel serialStrainModel = StrainModel::Linear, parallelStrainModel = StrainModel::Linear;
    bool activationKinetics = false;
    double initialFibreLength = -1;
    double width = 0;
    double fastTwitchProportion = 0.5;
    double tActivationA = 0, tActivationB = 0, tDeactivationA = 0, tDeactivationB = 0;
    std::optional<double> activationRate;
    std::optional<double> startActivation;
    double muscleDensity = 0;
    bool aerobic = false, allowReverseWork = false;
    double unloadedLength = 0, springConstant = 0, area = 0, damping = 0;
    // Written by model-state files so that a continued run carries on exactly: the strap's
    // length and rate of change as of the last step.
    std::optional<double> savedStrapLength, savedStrapVelocity;
    // MinettiAlexanderExtended: the tendon's stiffness (N/m), written by model-state files when
    // it was sized with 1 mm (TendonLength <= 0) and so does not follow from the written
    // TendonLength.
    std::optional<double> savedSerialStiffness;
};

enum class DriverType { Cyclic, Step, BoxCar, StackedBoxCar, Fixed };

struct DriverDescription {
    DriverType type = DriverType::Cyclic;
    std::string typeName;
    std::string id;
    SourceLocation location;
    size_t elementIndex = 0;
    std::string targetID;
    bool targetIsController = false;
    std::vector<double> durations, values; // Cyclic: intervals; Step: absolute times
    double phaseDelay = 0;
    bool linearInterpolation = false;
    std::optional<std::pair<double, double>> range;
    double cycleTime = 0, delay = 0, width = 0, height = 0;      // BoxCar
    std::vector<double> cycleTimes, delays, widths, heights;     // StackedBoxCar
    double value = 0;                                            // Fixed
};

enum class ControllerType { PIDMuscleLength, PIDTargetMatch };

struct ControllerDescription {
    ControllerType type = ControllerType::PIDMuscleLength;
    std::string id;
    SourceLocation location;
    size_t elementIndex = 0;
    std::string muscleID;
    std::string dataTargetID; // PIDTargetMatch
    double nominalLength = 1, kp = 0, ki = 0, kd = 0;
    // The integrator state, written by model-state files.
    std::optional<double> savedSetpoint, savedIntegral, savedPreviousError, savedActivation;
};

struct PlaneDescription {
    SourceLocation location;
    Eigen::Vector4d plane{0, 0, 1, 0}; // a b c d with a unit normal
};

struct ModelDescription {
    std::string fileName;
    XmlDocument document; // the file as read, for writing the model state
    GlobalDescription global;
    // The corrections of GaitSym 2014's computations in force (GLOBAL Corrections, or the
    // command line's --corrections): each element reads them when it is built.
    CorrectionSet corrections;
    bool hasGlobal = false;
    std::vector<PlaneDescription> planes;
    std::vector<BodyDescription> bodies;
    std::vector<MarkerDescription> markers;
    std::vector<JointDescription> joints;
    std::vector<GeomDescription> geoms;
    std::vector<ReporterDescription> reporters;
    std::vector<MuscleDescription> muscles;
    std::vector<DriverDescription> drivers;
    std::vector<ControllerDescription> controllers;
    std::vector<DataTargetDescription> dataTargets;
    std::string trackBodyID;
    std::optional<double> stateSimulationTime;
    std::string sanityCheckLeft, sanityCheckRight, sanityCheckAxis;
    double sanityCheckTolerance = 1e-9; // IOCONTROL SanityCheckTolerance, or the command line
    SourceLocation sanityCheckLocation; // the IOCONTROL that asked for the check
    // IOCONTROL IgnoreWarnings: the plausibility checks silenced in this model, by name.
    std::vector<std::string> ignoredWarnings;
    DiagnosticList diagnostics;

    const BodyDescription *findBody(const std::string &id) const;
};

// What the parser needs beyond the file itself.
struct ParseOptions {
    ParseLimits limits;
    bool newStyleInputs = false; // -N: start with OldStyleInputs="false"
    std::string graphicsRoot;    // -g: searched first for GraphicFile meshes
    MeshLimits meshLimits;
    std::optional<double> sanityTolerance; // overrides IOCONTROL SanityCheckTolerance
    std::optional<CorrectionSet> corrections; // --corrections: overrides GLOBAL Corrections
    AttributeObserver *attributeObserver = nullptr; // told of every attribute asked for
};

// Reads and checks a model file. Never throws for bad input: problems are in the returned
// description's diagnostics (hasErrors() tells whether it can be built).
ModelDescription parseModelFile(const std::string &path, const ParseOptions &options);
ModelDescription parseModelText(const std::string &text, const std::string &fileName,
                                const ParseOptions &options);

} // namespace gaitsym
