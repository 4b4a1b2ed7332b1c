// SPDX-License-Identifier: GPL-3.0-or-later
// AttributeSchema: the table of every element's attributes, one row per attribute (and per
// set of Type values where the meaning or the need differs), and the look-ups over it.
#include "AttributeSchema.h"

#include "StringGrammar.h"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace gaitsym {

namespace {

using K = ValueKind;
constexpr Presence Req = Presence::Required;
constexpr Presence Opt = Presence::Optional;
constexpr Presence Req14 = Presence::RequiredIn2014;
constexpr Use State = Use::ModelState;
constexpr Use Ignored = Use::Ignored;

using Words = std::vector<std::string>;
const Words kBodyOrWorld = {"BODY", "World"};

// The columns of each row: name, kind, presence, example, default, unit, help, then (where
// needed) Type values, Strap values, words, count, use. The examples are valid in the test
// models of tst_attributeschema (bodies Thigh and Shank, MUSCLE Muscle1, DATATARGET
// DataTarget1, OldStyleInputs="false").

ElementDescription globalElement()
{
    const Words fitness = {"DistanceTravelled", "KinematicMatch", "KinematicMatchMiniMax"};
    ElementDescription e{"GLOBAL", "Settings of the whole simulation; exactly one per model",
                         {}, "", {}, {}, {}};
    e.attributes = {
        {"IntegrationStepSize", K::PositiveNumber, Req, "1e-4", "", "s",
         "Simulated time advanced by each integration step"},
        {"Corrections", K::Text, Opt, "none", "none", "",
         "Which of this version's corrections of GaitSym 2014 apply: none, all or their names"},
        {"GravityVector", K::Vector3, Req, "0 0 -9.81", "", "m/s^2",
         "Acceleration of gravity, in world axes"},
        {"ERP", K::Number, Opt, "0.2", "", "",
         "Error reduction parameter (0 to 1): how much joint error is corrected each step"},
        {"CFM", K::Number, Opt, "1e-10", "", "",
         "Constraint force mixing (0 or more): how soft every constraint is"},
        {"SpringConstant", K::PositiveNumber, Opt, "2e6", "", "N/m",
         "Constraint stiffness, converted to ERP and CFM with DampingConstant or ERP"},
        {"DampingConstant", K::Number, Opt, "800", "", "N s/m",
         "Constraint damping, converted to ERP and CFM with SpringConstant"},
        {"StepType", K::Choice, Opt, "WorldStep", "WorldStep", "",
         "ODE's integrator: WorldStep (accurate) or QuickStep (faster)", {}, {},
         {"WorldStep", "QuickStep"}},
        {"ContactMaxCorrectingVel", K::NumberOrInfinity, Req, "100", "", "m/s",
         "Largest speed the solver may use to push interpenetrating contacts apart"},
        {"ContactSurfaceLayer", K::Number, Req, "0.001", "", "m",
         "Depth contacts may sink into each other before they push back"},
        {"AllowInternalCollisions", K::Boolean, Req, "false", "", "",
         "Whether geoms on different bodies collide with each other, not only the ground"},
        {"AllowConnectedCollisions", K::Boolean, Opt, "false", "false", "",
         "Whether geoms on two bodies joined by a joint may collide"},
        {"BMR", K::Number, Req14, "0", "0", "W",
         "Resting metabolic power added to the muscles' cost (0 for net costs)"},
        {"TimeLimit", K::Number, Req, "0", "", "s", "Simulated time at which a run ends (0: none)"},
        {"MechanicalEnergyLimit", K::Number, Req14, "0", "0", "J",
         "Muscle work at which a run ends (0: no limit)"},
        {"MetabolicEnergyLimit", K::Number, Req14, "0", "0", "J",
         "Metabolic energy at which a run ends (0: no limit)"},
        {"FitnessType", K::Choice, Req, "DistanceTravelled", "", "",
         "What the end-of-run score measures", {}, {}, fitness},
        {"DistanceTravelledBodyID", K::Reference, Req, "Thigh", "", "",
         "The body whose centre of mass gives the distance travelled", {}, {}, {"BODY"}},
        {"OutputModelStateFilename", K::FileName, Opt, "state.xml", "ModelState.xml", "",
         "File the model state is written to"},
        {"OutputModelStateAtTime", K::Number, Opt, "0.5", "", "s",
         "Simulated time at which the model state is written"},
        {"OutputModelStateAtCycle", K::Number, Opt, "2", "", "",
         "Driver cycle count at which the model state is written"},
        {"MungeModelState", K::Boolean, Opt, "false", "false", "",
         "Whether the written state moves the model back so the distance body is at the origin"},
        {"AbortAfterModelStateOutput", K::Boolean, Opt, "false", "false", "",
         "Whether the run ends once the model state is written"},
        {"YUp", K::Boolean, Opt, "false", "false", "", "Whether Y rather than Z is up"},
        {"OutputKinematicsFile", K::FileName, Opt, "kinematics.tsv", "", "",
         "File every body's pose is written to at each step"},
        {"InputKinematicsFile", K::FileName, Opt, "kinematics.tsv", "", "",
         "File of body poses to play back instead of simulating"},
        {"WarehouseFailDistanceAbort", K::Number, Opt, "0", "", "",
         "A stub of GaitSym 2014; ignored with a warning", {}, {}, {}, 0, Ignored},
        {"WarehouseUnitIncreaseDistanceThreshold", K::Number, Opt, "0", "", "",
         "A stub of GaitSym 2014; ignored with a warning", {}, {}, {}, 0, Ignored},
        {"WarehouseDecreaseThresholdFactor", K::Number, Opt, "0", "", "",
         "A stub of GaitSym 2014; ignored with a warning", {}, {}, {}, 0, Ignored},
        {"CurrentWarehouse", K::Text, Opt, "none", "", "",
         "A stub of GaitSym 2014; ignored with a warning", {}, {}, {}, 0, Ignored},
    };
    e.groups = {{Req,
                 {{"ERP", "CFM"}, {"SpringConstant", "DampingConstant"}, {"SpringConstant", "ERP"}},
                 "World stiffness: ERP with CFM, or SpringConstant with DampingConstant or ERP"}};
    return e;
}

ElementDescription ioControlElement()
{
    ElementDescription e{"IOCONTROL", "How the elements after it are read, and checks to run",
                         {}, "", {}, {}, {}};
    e.attributes = {
        {"OldStyleInputs", K::Boolean, Opt, "false", "true", "",
         "Whether bare numbers in later anchors, axes and points are in the body's frame"},
        {"IgnoreWarnings", K::Text, Opt, "hinge-no-stops", "", "",
         "Plausibility warnings to silence, by name, separated by commas or spaces"},
        {"SanityCheckLeft", K::Text, Opt, "Left", "", "",
         "Part of the IDs of left-side bodies, for the left/right symmetry check"},
        {"SanityCheckRight", K::Text, Opt, "Right", "", "",
         "Part of the IDs of right-side bodies (needed with SanityCheckLeft)"},
        {"SanityCheckAxis", K::Choice, Opt, "y", "", "",
         "Axis across which left and right mirror each other (needed with SanityCheckLeft)", {},
         {}, {"x", "y", "z"}},
        {"SanityCheckTolerance", K::Number, Opt, "1e-9", "1e-9", "",
         "Largest left/right difference the symmetry check lets pass"},
    };
    return e;
}

ElementDescription environmentElement()
{
    ElementDescription e{"ENVIRONMENT", "The ground", {}, "", {}, {}, {}};
    e.attributes = {
        {"Plane", K::NumberList, Opt, "0 0 1 0", "", "",
         "Ground plane a b c d with a x + b y + c z = d; (a b c) has length 1", {}, {}, {}, 4},
    };
    return e;
}

ElementDescription interfaceElement()
{
    ElementDescription e{"INTERFACE",
                         "Viewer settings; GaitSym 2014's colours and sizes are accepted unread",
                         {}, "", {}, {}, {}};
    e.attributes = {
        {"TrackBodyID", K::Reference, Opt, "Thigh", "", "", "The body the viewers follow", {}, {},
         {"BODY"}},
    };
    return e;
}

ElementDescription stateElement()
{
    ElementDescription e{"STATE", "Written by model-state files: when the state was taken", {},
                         "", {}, {}, {}};
    e.attributes = {
        {"SimulationTime", K::Number, Opt, "0", "", "s",
         "Simulated time of the saved state (the start time with --continue-time)", {}, {}, {},
         0, State},
    };
    return e;
}

ElementDescription bodyElement()
{
    ElementDescription e{"BODY", "A rigid body", {}, "", {}, {}, {}};
    e.attributes = {
        {"ID", K::Identifier, Req, "Femur", "", "", "The body's unique name"},
        {"Density", K::Number, Req14, "-1", "-1", "kg/m^3",
         "Above 0: mass properties from the GraphicFile mesh at this density; -1: Mass and MOI"},
        {"Mass", K::PositiveNumber, Req, "5", "", "kg", "Mass of the body (unread with Density)"},
        {"MOI", K::NumberList, Req, "0.05 0.05 0.01 0 0 0", "", "kg m^2",
         "Inertia about the centre of mass: I11 I22 I33 I12 I13 I23 (unread with Density)", {},
         {}, {}, 6},
        {"Position", K::Point, Req, "0.1 0 0.75", "", "m",
         "Starting centre of mass: x y z, BodyID x y z, BodyID and two points, or markers"},
        {"Quaternion", K::Orientation, Req, "1 0 0 0", "", "",
         "Starting orientation: w x y z, angle[d|r] and axis, after an optional BodyID"},
        {"LinearVelocity", K::Point, Req, "0 0 0", "", "m/s",
         "Starting velocity of the centre of mass (after a BodyID: in that body's axes)"},
        {"AngularVelocity", K::Point, Req, "0 0 0", "", "rad/s",
         "Starting angular velocity (after a BodyID: in that body's axes)"},
        {"PositionLowBound", K::Vector3, Opt, "-100 -100 -1", "no bound", "m",
         "The run aborts when the centre of mass goes below any of these coordinates"},
        {"PositionHighBound", K::Vector3, Opt, "100 100 10", "no bound", "m",
         "The run aborts when the centre of mass goes above any of these coordinates"},
        {"LinearVelocityLowBound", K::Vector3, Opt, "-100 -100 -100", "no bound", "m/s",
         "The run aborts when the velocity goes below any of these components"},
        {"LinearVelocityHighBound", K::Vector3, Opt, "100 100 100", "no bound", "m/s",
         "The run aborts when the velocity goes above any of these components"},
        {"LinearDamping", K::Number, Opt, "0", "none", "",
         "ODE's linear damping: the share of the velocity taken away each step"},
        {"AngularDamping", K::Number, Opt, "0", "none", "",
         "ODE's angular damping: the share of the angular velocity taken away each step"},
        {"LinearDampingThreshold", K::Number, Opt, "0", "0", "m/s",
         "Speed below which the linear damping does not act"},
        {"AngularDampingThreshold", K::Number, Opt, "0", "0", "rad/s",
         "Angular speed below which the angular damping does not act"},
        {"MaxAngularSpeed", K::Number, Opt, "100", "no limit", "rad/s",
         "Largest angular speed ODE lets the body reach"},
        {"GraphicFile", K::FileName, Opt, "femur.obj", "", "",
         "Mesh drawn for the body (and measured when Density is above 0)"},
        {"Scale", K::NumberList, Req14, "1", "1", "",
         "Scale of the mesh: one number, or one each for x, y and z"},
        {"Offset", K::Vector3, Req14, "0 0 0", "0 0 0", "m",
         "Where the mesh's origin lies relative to the centre of mass"},
        {"Clockwise", K::Boolean, Opt, "false", "false", "",
         "Whether the mesh's triangles are wound clockwise (their order is reversed)"},
        {"BadMesh", K::Boolean, Opt, "false", "false", "",
         "Whether each triangle is drawn from both sides"},
        {"VerticesAsSpheresRadius", K::Number, Opt, "0", "0", "m",
         "Above 0: the mesh is drawn as a sphere of this radius at each vertex"},
    };
    return e;
}

ElementDescription markerElement()
{
    ElementDescription e{"MARKER", "A named point and frame fixed to a body", {}, "", {}, {}, {}};
    e.attributes = {
        {"ID", K::Identifier, Req, "KneeMarker", "", "", "The marker's unique name"},
        {"BodyID", K::Reference, Req, "Thigh", "", "", "The body it is fixed to", {}, {},
         kBodyOrWorld},
        {"Position", K::Point, Opt, "Thigh 0 0 -0.25", "the body's origin", "m",
         "Where the marker is: x y z in the world, or BodyID x y z"},
        {"Quaternion", K::Orientation, Opt, "1 0 0 0", "the body's orientation", "",
         "The marker's orientation, in the world or after a BodyID"},
    };
    return e;
}

ElementDescription jointElement()
{
    const Words hingeSlider = {"Hinge", "Slider"};
    const Words hinges = {"Hinge", "FloatingHinge"};
    ElementDescription e{"JOINT",
                         "A constraint between two bodies (or a body and the world)",
                         {"Hinge", "FloatingHinge", "Ball", "Fixed", "Universal", "AMotor",
                          "Slider"},
                         "",
                         {},
                         {},
                         {}};
    e.attributes = {
        {"ID", K::Identifier, Req, "Knee", "", "", "The joint's unique name"},
        {"Type", K::Choice, Req, "Hinge", "", "", "The kind of joint", {}, {}, e.types},
        {"Body1ID", K::Reference, Req, "Thigh", "", "", "The first body, or World", {}, {},
         kBodyOrWorld},
        {"Body2ID", K::Reference, Req, "Shank", "", "", "The second body, or World", {}, {},
         kBodyOrWorld},
        // Hinge
        {"HingeAnchor", K::Point, Req, "World 0 0 0.75", "", "m",
         "The point the two bodies turn about", {"Hinge"}},
        {"HingeAxis", K::Direction, Req, "World 0 1 0", "", "", "The axis they turn about",
         {"Hinge"}},
        {"StartAngleReference", K::Angle, Req14, "0", "0", "rad",
         "The joint angle of the starting pose (stops are measured from it)", hinges},
        {"ParamLoStop", K::Angle, Req14, "-2", "no stop", "rad", "Lowest joint angle", hinges},
        {"ParamHiStop", K::Angle, Req14, "0.2", "no stop", "rad", "Highest joint angle", hinges},
        {"LoStopTorqueLimit", K::Number, Opt, "-1000", "no limit", "N m",
         "The run aborts when the averaged stop torque falls below this", {"Hinge"}},
        {"HiStopTorqueLimit", K::Number, Opt, "1000", "no limit", "N m",
         "The run aborts when the averaged stop torque rises above this", {"Hinge"}},
        {"StopTorqueWindow", K::Integer, Opt, "10", "0", "steps",
         "Number of steps the stop torque is averaged over", {"Hinge"}},
        {"StopERP", K::Number, Opt, "0.2", "GLOBAL ERP", "", "Error reduction of the stops",
         hingeSlider},
        {"StopCFM", K::Number, Opt, "1e-10", "GLOBAL CFM", "", "Softness of the stops",
         hingeSlider},
        {"StopSpringConstant", K::PositiveNumber, Opt, "1e5", "", "N m/rad or N/m",
         "Stiffness of the stops, converted to StopERP and StopCFM", hingeSlider},
        {"StopDampingConstant", K::Number, Opt, "100", "", "N m s/rad or N s/m",
         "Damping of the stops, converted with StopSpringConstant", hingeSlider},
        {"StopBounce", K::Restitution, Opt, "0", "0", "",
         "How much the stops bounce: false, true or a restitution from 0 to 1", hingeSlider},
        {"Body2HingeAnchor", K::Point, Opt, "Shank 0 0 0.25", "HingeAnchor", "m",
         "Where the anchor lies on the second body", {"Hinge"}, {}, {}, 0, State},
        {"Body2HingeAxis", K::Direction, Opt, "Shank 0 1 0", "", "",
         "Written by GaitSym 2014's model states; not read", {"Hinge"}, {}, {}, 0, Ignored},
        // FloatingHinge
        {"FloatingHingeAxis", K::Direction, Req, "World 0 1 0", "", "",
         "The only axis the bodies may turn about relative to each other", {"FloatingHinge"}},
        // Ball
        {"BallAnchor", K::Point, Req, "World 0 0 0.75", "", "m",
         "The point the two bodies turn about", {"Ball"}},
        {"Body2BallAnchor", K::Point, Opt, "Shank 0 0 0.25", "BallAnchor", "m",
         "Where the anchor lies on the second body", {"Ball"}, {}, {}, 0, State},
        {"EulerReferenceVectors", K::Text, Opt, "1 0 0 0 0 1", "", "",
         "Written by GaitSym 2014's model states; not read", {"Ball"}, {}, {}, 0, Ignored},
        {"AxisMode", K::Choice, Opt, "FixedEuler", "", "",
         "How the Euler axes of the stops are given (absent: no stops)", {"Ball"}, {},
         {"FixedEuler", "UserEuler"}},
        {"Axis0", K::Vector3, Opt, "1 0 0", "", "", "First Euler axis, in Body1's frame",
         {"Ball"}},
        {"Axis1", K::Vector3, Opt, "0 1 0", "", "",
         "Second Euler axis, in Body1's frame (UserEuler only)", {"Ball"}},
        {"Axis2", K::Vector3, Opt, "0 0 1", "", "",
         "Third Euler axis (FixedEuler: in Body2's frame; UserEuler: in Body1's)", {"Ball"}},
        {"ParamLoStop0", K::Angle, Opt, "-0.5", "no stop", "rad",
         "Lowest angle about the first axis", {"Ball"}},
        {"ParamHiStop0", K::Angle, Opt, "0.5", "no stop", "rad",
         "Highest angle about the first axis", {"Ball"}},
        {"ParamLoStop1", K::Angle, Opt, "-0.5", "no stop", "rad",
         "Lowest angle about the second axis", {"Ball"}},
        {"ParamHiStop1", K::Angle, Opt, "0.5", "no stop", "rad",
         "Highest angle about the second axis", {"Ball"}},
        {"ParamLoStop2", K::Angle, Opt, "-0.5", "no stop", "rad",
         "Lowest angle about the third axis", {"Ball"}},
        {"ParamHiStop2", K::Angle, Opt, "0.5", "no stop", "rad",
         "Highest angle about the third axis", {"Ball"}},
        // Universal
        {"UniversalAnchor", K::Point, Req, "World 0 0 0.75", "", "m",
         "The point the two bodies turn about", {"Universal"}},
        {"UniversalAxis1", K::Direction, Req, "World 1 0 0", "", "",
         "First axis, fixed to Body1", {"Universal"}},
        {"UniversalAxis2", K::Direction, Req, "World 0 1 0", "", "",
         "Second axis, fixed to Body2, at right angles to the first", {"Universal"}},
        // AMotor
        {"Axis", K::Direction, Req, "World 0 1 0", "", "",
         "The axis the motor's torque acts about", {"AMotor"}},
        {"ParamLoStop", K::Angle, Opt, "-1", "no stop", "rad",
         "Lowest angle between the bodies, from -pi", {"AMotor"}},
        {"ParamHiStop", K::Angle, Opt, "1", "no stop", "rad",
         "Highest angle between the bodies, up to pi", {"AMotor"}},
        {"MaxTorque", K::Number, Opt, "10", "no motor", "N m",
         "Largest torque the motor applies to reach TargetVelocity", {"AMotor"}},
        {"TargetVelocity", K::Number, Opt, "0", "", "rad/s",
         "Relative angular velocity the motor drives towards (needed with MaxTorque)",
         {"AMotor"}},
        // Slider
        {"SliderAxis", K::Direction, Req, "World 0 0 1", "", "",
         "The direction the bodies slide along", {"Slider"}},
        {"StartDistanceReference", K::Number, Req14, "0", "0", "m",
         "The slider distance of the starting pose (stops are measured from it)", {"Slider"}},
        {"ParamLoStop", K::Number, Req14, "-0.1", "no stop", "m", "Shortest slider distance",
         {"Slider"}},
        {"ParamHiStop", K::Number, Req14, "0.1", "no stop", "m", "Longest slider distance",
         {"Slider"}},
    };
    e.groups = {{Opt,
                 {{"StopERP", "StopCFM"},
                  {"StopSpringConstant", "StopDampingConstant"},
                  {"StopSpringConstant", "StopERP"}},
                 "Stop stiffness: StopERP with StopCFM, or StopSpringConstant with "
                 "StopDampingConstant or StopERP",
                 hingeSlider}};
    return e;
}

ElementDescription geomElement()
{
    ElementDescription e{"GEOM", "A contact shape fixed to a body",
                         {"Sphere", "CappedCylinder", "Box"}, "", {}, {}, {}};
    e.attributes = {
        {"ID", K::Identifier, Req, "Foot", "", "", "The geom's unique name"},
        {"Type", K::Choice, Req, "Sphere", "", "", "The shape", {}, {}, e.types},
        {"BodyID", K::Reference, Req, "Shank", "", "", "The body it is fixed to", {}, {},
         {"BODY"}},
        {"Position", K::Point, Req, "Shank 0 0 -0.25", "", "m", "Centre of the shape"},
        {"Quaternion", K::Orientation, Req, "1 0 0 0", "", "",
         "Orientation of the shape (a capped cylinder lies along its Z axis)"},
        {"Radius", K::PositiveNumber, Req, "0.05", "", "m", "Radius of the sphere or cylinder",
         {"Sphere", "CappedCylinder"}},
        {"Length", K::Number, Req, "0.1", "", "m",
         "Length of the cylinder between the centres of its end caps", {"CappedCylinder"}},
        {"Dimensions", K::Vector3, Req, "0.1 0.05 0.02", "", "m",
         "Lengths of the box's sides along x, y and z", {"Box"}},
        {"ContactSoftERP", K::Number, Opt, "0.2", "GLOBAL ERP", "",
         "Error reduction of this geom's contacts"},
        {"ContactSoftCFM", K::Number, Opt, "1e-10", "GLOBAL CFM", "",
         "Softness of this geom's contacts"},
        {"SpringConstant", K::PositiveNumber, Opt, "2e6", "", "N/m",
         "Contact stiffness, converted to ContactSoftERP and ContactSoftCFM"},
        {"DampingConstant", K::Number, Opt, "800", "", "N s/m",
         "Contact damping, converted with SpringConstant"},
        {"Bounce", K::Number, Opt, "0", "no bounce", "",
         "Restitution of the contacts: 0 loses the most momentum, 1 the least"},
        {"Mu", K::NumberOrInfinity, Opt, "1", "infinity", "",
         "Coulomb friction coefficient (infinity: no slip)"},
        {"Abort", K::Boolean, Opt, "false", "false", "",
         "Whether the run aborts when this geom touches anything"},
    };
    e.groups = {{Opt,
                 {{"ContactSoftERP", "ContactSoftCFM"},
                  {"SpringConstant", "DampingConstant"},
                  {"SpringConstant", "ContactSoftERP"}},
                 "Contact stiffness: ContactSoftERP with ContactSoftCFM, or SpringConstant with "
                 "DampingConstant or ContactSoftERP"}};
    return e;
}

ElementDescription muscleElement()
{
    const std::string ma = "MinettiAlexander", mae = "MinettiAlexanderExtended",
                      mac = "MinettiAlexanderComplete", ugm = "UmbergerGerritsenMartin";
    const Words minetti = {ma, mae, mac}, contractile = {ma, mae, mac, ugm},
                elastic = {mae, mac, ugm}, macUgm = {mac, ugm};
    const Words cylinders = {"CylinderWrap", "TwoCylinderWrap"};
    const Words strain = {"Linear", "Square"};
    ElementDescription e{"MUSCLE",
                         "A force between bodies along a path (Strap), set by a contraction "
                         "model (Type)",
                         {ma, mae, mac, ugm, "DampedSpring"},
                         "",
                         {"TwoPoint", "ThreePoint", "NPoint", "CylinderWrap", "TwoCylinderWrap"},
                         {},
                         {}};
    e.attributes = {
        {"ID", K::Identifier, Req, "Vastus", "", "", "The muscle's unique name"},
        {"Type", K::Choice, Req, ma, "", "", "The contraction and energy model", {}, {},
         e.types},
        {"Strap", K::Choice, Req, "TwoPoint", "", "", "How the muscle's path is found", {}, {},
         e.straps},
        // The strap
        {"OriginBodyID", K::Reference, Req, "Thigh", "", "", "The body the origin is on", {},
         {}, kBodyOrWorld},
        {"Origin", K::Point, Req, "Thigh 0.05 0 0.1", "", "m", "Where the path starts"},
        {"InsertionBodyID", K::Reference, Req, "Shank", "", "", "The body the insertion is on",
         {}, {}, kBodyOrWorld},
        {"Insertion", K::Point, Req, "Shank 0.05 0 -0.1", "", "m", "Where the path ends"},
        {"MidPointBodyID", K::Reference, Req, "Thigh", "", "", "The body the via point is on",
         {}, {"ThreePoint"}, kBodyOrWorld},
        {"MidPoint", K::Point, Req, "Thigh 0.06 0 -0.25", "", "m",
         "The point the path passes through between origin and insertion", {}, {"ThreePoint"}},
        {"ViaPoint#", K::Point, Req, "Thigh 0.06 0 -0.25", "", "m",
         "Via point n (from 0, without gaps): the path runs through them in order", {},
         {"NPoint"}},
        {"ViaPointBody#", K::Reference, Opt, "Thigh", "", "", "The body via point n is on", {},
         {"NPoint"}, kBodyOrWorld},
        {"ViaPoint#BodyID", K::Reference, Opt, "Thigh", "", "", "The body via point n is on",
         {}, {"NPoint"}, kBodyOrWorld},
        {"CylinderBodyID", K::Reference, Req, "Thigh", "", "",
         "The body the wrapping cylinder(s) are fixed to", {}, cylinders, kBodyOrWorld},
        {"CylinderPosition", K::Point, Req, "World 0 0 0.75", "", "m",
         "A point on the cylinder's axis", {}, {"CylinderWrap"}},
        {"CylinderRadius", K::Number, Req, "0.03", "", "m",
         "Radius of the cylinder; its sign picks the side the path wraps round", {},
         {"CylinderWrap"}},
        {"Cylinder1Position", K::Point, Req, "World 0 0 0.8", "", "m",
         "A point on the first cylinder's axis", {}, {"TwoCylinderWrap"}},
        {"Cylinder1Radius", K::Number, Req, "0.03", "", "m",
         "Radius of the first cylinder; its sign picks the wrapping side", {},
         {"TwoCylinderWrap"}},
        {"Cylinder2Position", K::Point, Req, "World 0 0 0.6", "", "m",
         "A point on the second cylinder's axis", {}, {"TwoCylinderWrap"}},
        {"Cylinder2Radius", K::Number, Req, "0.03", "", "m",
         "Radius of the second cylinder; its sign picks the wrapping side", {},
         {"TwoCylinderWrap"}},
        {"CylinderQuaternion", K::Orientation, Opt, "0.7071067811865476 0.7071067811865476 0 0",
         "", "", "Orientation of the cylinder(s), whose axis is their Z axis", {}, cylinders},
        {"CylinderAxis", K::Direction, Opt, "World 0 1 0", "", "",
         "Direction of the cylinder axis (instead of CylinderQuaternion)", {}, cylinders},
        {"StrapLength", K::Number, Opt, "0.7", "", "m", "Path length when the state was saved",
         {}, {}, {}, 0, State},
        {"StrapVelocity", K::Number, Opt, "0", "", "m/s",
         "Lengthening speed of the path when the state was saved (with StrapLength)", {}, {},
         {}, 0, State},
        // Minetti-Alexander and Umberger-Gerritsen-Martin contractile elements
        {"PCA", K::PositiveNumber, Req, "0.001", "", "m^2", "Physiological cross-section area",
         contractile},
        {"FibreLength", K::PositiveNumber, Req, "0.1", "", "m", "Resting length of the fibres",
         contractile},
        {"ForcePerUnitArea", K::PositiveNumber, Req, "300000", "", "Pa",
         "Largest isometric stress of the fibres", contractile},
        {"VMaxFactor", K::PositiveNumber, Req, "8.4", "", "1/s",
         "Fastest shortening, in fibre lengths per second (UGM: of fast-twitch fibres)",
         contractile},
        {"ActivationK", K::PositiveNumber, Req, "0.17", "", "",
         "Shape of the force-velocity curve (0.17 is usual)", minetti},
        {"TendonLength", K::Number, Req, "-1", "", "m",
         "Slack length of the tendon; -1 (UGM: 0 or less) sizes it to the starting pose",
         elastic},
        {"SerialStrainAtFmax", K::PositiveNumber, Req, "0.06", "", "",
         "Strain of the series (tendon) spring at the largest isometric force", elastic},
        {"ParallelStrainAtFmax", K::Number, Req, "0.6", "", "",
         "Strain of the parallel spring at the largest isometric force (0 or less: none)",
         elastic},
        {"InitialFibreLength", K::Number, Opt, "-1", "least stored strain energy", "m",
         "Fibre length at the start", elastic, {}, {}, 0, State},
        {"ActivationKinetics", K::Boolean, Req, "false", "", "",
         "Whether activation follows first-order kinetics (He et al. 1991)", {mae}},
        {"ActivationKinetics", K::Boolean, Req14, "false", "false", "",
         "Whether activation follows first-order kinetics (He et al. 1991)", {mac}},
        {"StartActivation", K::Number, Opt, "0", "0", "", "Activation at the start", {mae, ugm},
         {}, {}, 0, State},
        {"StartActivation", K::Number, Opt, "0", "0", "", "Activation at the start", {mac}},
        {"SerialStiffness", K::PositiveNumber, Opt, "1e5", "", "N/m",
         "Tendon stiffness saved by a model state (when TendonLength was -1)", {mae}, {}, {}, 0,
         State},
        {"Width", K::PositiveNumber, Req, "1", "", "",
         "Width of the force-length curve, relative to the fibre length", {mac}},
        {"Width", K::PositiveNumber, Req, "0.5", "", "",
         "Half width of the force-length curve, relative to the fibre length", {ugm}},
        {"SerialStrainRateAtFmax", K::Number, Req, "0", "", "1/s",
         "Tendon strain rate whose damping force equals the largest force (0: no damping)",
         {mac}},
        {"ParallelStrainRateAtFmax", K::Number, Req, "0", "", "1/s",
         "Parallel strain rate whose damping force equals the largest force (0: no damping)",
         {mac}},
        {"SerialStrainModel", K::Choice, Req, "Linear", "", "",
         "Whether the tendon's force grows with its strain or the strain's square", macUgm, {},
         strain},
        {"ParallelStrainModel", K::Choice, Req, "Linear", "", "",
         "Whether the parallel spring's force grows with its strain or the strain's square",
         macUgm, {}, strain},
        {"FastTwitchProportion", K::Number, Opt, "0.5", "", "",
         "Share of fast-twitch fibres, for the activation kinetics", {mac}},
        {"FastTwitchProportion", K::Number, Req, "0.5", "", "",
         "Share of fast-twitch fibres, from 0 to 1", {ugm}},
        {"TActivationA", K::PositiveNumber, Opt, "80e-3", "", "s",
         "Activation time constant (with ActivationKinetics)", {mac}},
        {"TActivationB", K::Number, Opt, "0.47e-3", "", "s",
         "Activation time constant's fibre-type term (with ActivationKinetics)", {mac}},
        {"TDeactivationA", K::PositiveNumber, Opt, "90e-3", "", "s",
         "Deactivation time constant (with ActivationKinetics)", {mac}},
        {"TDeactivationB", K::Number, Opt, "0.56e-3", "", "s",
         "Deactivation time constant's fibre-type term (with ActivationKinetics)", {mac}},
        {"ActivationRate", K::PositiveNumber, Opt, "100", "", "1/s",
         "Fastest change of activation per second, instead of ActivationKinetics", {mac}},
        {"MuscleDensity", K::PositiveNumber, Req, "1059.7", "", "kg/m^3",
         "Density of the muscle tissue", {ugm}},
        {"Aerobic", K::Boolean, Req, "true", "", "",
         "Whether the aerobic rather than the anaerobic energy model is used", {ugm}},
        {"AllowReverseWork", K::Boolean, Req, "false", "", "",
         "Whether negative work may count against the energy cost", {ugm}},
        // DampedSpring
        {"UnloadedLength", K::PositiveNumber, Req, "0.5", "", "m",
         "Length of the spring without tension", {"DampedSpring"}},
        {"SpringConstant", K::Number, Req, "1e6", "", "Pa",
         "Stress per unit strain, 0 or more", {"DampedSpring"}},
        {"Area", K::PositiveNumber, Req, "1e-4", "", "m^2", "Cross-section area of the spring",
         {"DampedSpring"}},
        {"Damping", K::Number, Req, "1e4", "", "Pa s", "Stress per unit strain rate, 0 or more",
         {"DampedSpring"}},
    };
    e.groups = {
        {Req, {{"ViaPointBody#"}, {"ViaPoint#BodyID"}},
         "The body of each via point, in either spelling", {}, {"NPoint"}},
        {Req, {{"CylinderQuaternion"}, {"CylinderAxis"}},
         "The cylinder's orientation, as a quaternion or as its axis", {}, cylinders},
    };
    return e;
}

ElementDescription driverElement()
{
    const Words ranged = {"Cyclic", "Step", "BoxCar", "StackedBoxCar"};
    const Words drivable = {"MUSCLE", "CONTROLLER"};
    ElementDescription e{"DRIVER", "A value over time for a muscle or controller",
                         {"Cyclic", "Step", "BoxCar", "StackedBoxCar", "Fixed"}, "", {}, {}, {}};
    e.attributes = {
        {"ID", K::Identifier, Req, "VastusDriver", "", "", "The driver's unique name"},
        {"Type", K::Choice, Req, "Cyclic", "", "", "How the value changes with time", {}, {},
         e.types},
        {"Target", K::Reference, Opt, "Muscle1", "", "", "The muscle or controller driven", {},
         {}, drivable},
        {"TargetID", K::Reference, Opt, "Muscle1", "", "",
         "The muscle or controller driven (GaitSym 2014's name for Target)", {}, {}, drivable},
        {"DurationValuePairs", K::NumberList, Req, "0.25 1 0.5 0", "", "",
         "Pairs of a duration (s) and the value held for it, repeated every cycle",
         {"Cyclic"}},
        {"DurationValuePairs", K::NumberList, Req, "0.25 1 0.5 0", "", "",
         "Pairs of a start time (s, increasing) and the value from then on", {"Step"}},
        {"DriverRange", K::NumberList, Opt, "0 1", "no clipping", "",
         "Lowest and highest value the output is clipped to", ranged, {}, {}, 2},
        {"DriverRange", K::NumberList, Opt, "0 1", "", "",
         "Has no effect on a Fixed driver", {"Fixed"}, {}, {}, 2, Ignored},
        {"PhaseDelay", K::Number, Opt, "0", "0", "",
         "Fraction of the cycle (0 to 1) by which the pattern starts late", {"Cyclic"}},
        {"LinearInterpolation", K::Boolean, Opt, "false", "false", "",
         "Whether the value ramps between the given values instead of stepping",
         {"Cyclic", "Step"}},
        {"CycleTime", K::PositiveNumber, Req, "1", "", "s", "Length of one cycle", {"BoxCar"}},
        {"Delay", K::Number, Req, "0.1", "", "",
         "Fraction of the cycle (0 to 1) at which the box starts", {"BoxCar"}},
        {"Width", K::Number, Req, "0.5", "", "", "Fraction of the cycle (0 to 1) the box lasts",
         {"BoxCar"}},
        {"Height", K::Number, Req, "1", "", "", "Value inside the box (0 outside it)",
         {"BoxCar"}},
        {"StackSize", K::Integer, Req, "2", "", "", "Number of box cars added together",
         {"StackedBoxCar"}},
        {"CycleTimes", K::NumberList, Req, "1 1", "", "s", "Cycle length of each box car",
         {"StackedBoxCar"}},
        {"Delays", K::NumberList, Req, "0 0.5", "", "",
         "Start of each box car, as a fraction of its cycle", {"StackedBoxCar"}},
        {"Widths", K::NumberList, Req, "0.25 0.25", "", "",
         "Length of each box car, as a fraction of its cycle", {"StackedBoxCar"}},
        {"Heights", K::NumberList, Req, "1 0.5", "", "", "Value of each box car inside its box",
         {"StackedBoxCar"}},
        {"Value", K::Number, Req, "0.5", "", "", "The constant output", {"Fixed"}},
    };
    e.groups = {{Req, {{"Target"}, {"TargetID"}}, "The driven element, in either spelling"}};
    return e;
}

ElementDescription controllerElement()
{
    ElementDescription e{"CONTROLLER",
                         "A feedback controller between a driver and a muscle",
                         {"PIDMuscleLength", "PIDTargetMatch"},
                         "",
                         {},
                         {},
                         {}};
    e.attributes = {
        {"ID", K::Identifier, Req, "VastusController", "", "", "The controller's unique name"},
        {"Type", K::Choice, Req, "PIDMuscleLength", "", "", "What the controller holds", {}, {},
         e.types},
        {"MuscleID", K::Reference, Req, "Muscle1", "", "", "The muscle it activates", {}, {},
         {"MUSCLE"}},
        {"NominalLength", K::PositiveNumber, Req, "0.5", "", "m",
         "Length the driver's value is relative to (often the slack length)",
         {"PIDMuscleLength"}},
        {"DataTargetID", K::Reference, Req, "DataTarget1", "", "",
         "The data target whose error is driven to zero", {"PIDTargetMatch"}, {},
         {"DATATARGET"}},
        {"Kp", K::Number, Req, "1", "", "", "Gain on the error"},
        {"Ki", K::Number, Req, "0", "", "", "Gain on the error's integral"},
        {"Kd", K::Number, Req, "0.1", "", "", "Gain on the error's rate of change"},
        {"Setpoint", K::Number, Opt, "0", "", "", "Setpoint when the state was saved", {}, {},
         {}, 0, State},
        {"Integral", K::Number, Opt, "0", "", "", "Error integral when the state was saved", {},
         {}, {}, 0, State},
        {"PreviousError", K::Number, Opt, "0", "", "", "Last error when the state was saved",
         {}, {}, {}, 0, State},
        {"Activation", K::Number, Opt, "0", "", "", "Output when the state was saved", {}, {},
         {}, 0, State},
    };
    return e;
}

ElementDescription dataTargetElement()
{
    const Words dataTypes = {"XP", "YP",  "ZP",  "Q0",  "Q1",    "Q2",
                             "Q3", "XV",  "YV",  "ZV",  "XRV",   "YRV",
                             "ZRV", "Angle", "MetabolicEnergy", "MechanicalEnergy"};
    const Words targets = {"BODY", "JOINT", "GEOM", "REPORTER"};
    const Words vectors = {"Vector", "Quaternion"};
    ElementDescription e{"DATATARGET", "Values over time that a run is scored against",
                         {"Scalar", "Vector", "Quaternion"}, "Scalar", {}, {}, {}};
    e.attributes = {
        {"ID", K::Identifier, Req, "HipTarget", "", "", "The data target's unique name"},
        {"Type", K::Choice, Opt, "Scalar", "Scalar", "", "What kind of value is matched", {},
         {}, e.types},
        {"Intercept", K::Number, Opt, "1", "1", "", "Score for a perfect match at one time"},
        {"Slope", K::Number, Opt, "1", "1", "", "How fast the score falls with the error"},
        {"MatchType", K::Choice, Opt, "Linear", "Linear", "",
         "Whether the error counts as its size or its square", {}, {}, {"Linear", "Square"}},
        {"AbortThreshold", K::Number, Opt, "-100", "no abort", "",
         "The run aborts when a match scores below this"},
        {"Visible", K::Boolean, Opt, "true", "true", "", "Whether the viewers draw the target"},
        {"DataType", K::Choice, Req, "XP", "", "", "The quantity matched", {"Scalar"}, {},
         dataTypes},
        {"Target", K::Reference, Opt, "Thigh", "", "",
         "The element matched (not for the energy data types)", {}, {}, targets},
        {"TargetID", K::Reference, Opt, "Thigh", "", "",
         "The element matched (GaitSym 2014's name for Target)", {}, {}, targets},
        {"TargetTimes", K::NumberList, Opt, "0 1", "", "s", "Times of the target values",
         {"Scalar"}},
        {"TargetTimes", K::NumberList, Req, "0 1", "", "s", "Times of the target values",
         vectors},
        {"TargetValues", K::NumberList, Opt, "0.1 0.2", "", "",
         "One value for each time (angles may end in d or r)", {"Scalar"}},
        {"TargetValues", K::NumberList, Req, "0.1 0 1 0.2 0 1", "", "m",
         "Three coordinates for each time", {"Vector"}},
        {"TargetValues", K::NumberList, Req, "1 0 0 0 1 0 0 0", "", "",
         "A quaternion w x y z (or angle[d|r] x y z) for each time", {"Quaternion"}},
        {"DurationValuePairs", K::NumberList, Opt, "0 0.1 1 0.2", "", "",
         "Pairs of a time (s) and a value, instead of TargetTimes and TargetValues",
         {"Scalar"}},
        {"DurationValuePairs", K::NumberList, Opt, "0 0.1 1 0.2", "", "",
         "For Scalar targets only; ignored beside TargetTimes", vectors, {}, {}, 0, Ignored},
    };
    e.groups = {
        {Req, {{"Target"}, {"TargetID"}},
         "The element matched, in either spelling (none for the energy data types)"},
        {Req, {{"TargetTimes", "TargetValues"}, {"DurationValuePairs"}},
         "The target values with their times", {"Scalar"}},
    };
    return e;
}

ElementDescription reporterElement()
{
    const Words positioned = {"Position", "SwingClearanceAbort"};
    ElementDescription e{"REPORTER", "A measuring point on a body",
                         {"Position", "Torque", "SwingClearanceAbort"}, "", {}, {}, {}};
    e.attributes = {
        {"ID", K::Identifier, Req, "AnkleReporter", "", "", "The reporter's unique name"},
        {"Type", K::Choice, Req, "Position", "", "", "What is reported", {}, {}, e.types},
        {"BodyID", K::Reference, Req, "Shank", "", "", "The body it is fixed to", {}, {},
         {"BODY"}},
        {"Position", K::Point, Opt, "Shank 0 0 -0.25", "the body's origin", "m",
         "The point reported", {"Position"}},
        {"Position", K::Point, Req, "Shank 0 0 -0.25", "", "m",
         "The point whose clearance is checked", {"SwingClearanceAbort"}},
        {"Quaternion", K::Orientation, Opt, "1 0 0 0", "the body's orientation", "",
         "Orientation of the reported frame", positioned},
        {"PivotPoint", K::Point, Req, "World 0 0 0.75", "", "m",
         "Point the muscle's torque and moment arm are measured about", {"Torque"}},
        {"Axis", K::Direction, Opt, "World 0 1 0", "the body's x axis", "",
         "First axis of the torque's frame (for example a hinge axis)", {"Torque"}},
        {"MuscleID", K::Reference, Req, "Muscle1", "", "",
         "The muscle measured; it must attach to the reporter's body", {"Torque"}, {},
         {"MUSCLE"}},
        {"HeightThreshold", K::Number, Req, "0.05", "", "m",
         "Least height above the ground while moving forward faster than VelocityThreshold",
         {"SwingClearanceAbort"}},
        {"VelocityThreshold", K::Number, Req, "0.1", "", "m/s",
         "Forward speed above which the height is checked", {"SwingClearanceAbort"}},
        {"UpAxis", K::Choice, Opt, "Z", "Z", "", "The up direction", {"SwingClearanceAbort"},
         {}, {"X", "Y", "Z"}},
        {"DirectionAxis", K::Direction, Opt, "World 1 0 0", "the velocity itself", "",
         "Direction that counts as forward", {"SwingClearanceAbort"}},
    };
    return e;
}

ElementDescription warehouseElement()
{
    return {"WAREHOUSE", "A stub of GaitSym 2014: read with a warning and ignored", {}, "", {},
            {}, {}};
}

bool contains(const Words &words, const std::string &word)
{
    return std::find(words.begin(), words.end(), word) != words.end();
}

bool appliesTo(const Words &types, const Words &straps, const std::string &type,
               const std::string &strap)
{
    return (types.empty() || contains(types, type)) &&
           (straps.empty() || contains(straps, strap));
}

std::string effectiveType(const ElementDescription &element, const std::string &type)
{
    return type.empty() ? element.defaultType : type;
}

} // namespace

const std::vector<ElementDescription> &elementDescriptions()
{
    static const std::vector<ElementDescription> elements = {
        stateElement(),   ioControlElement(),  globalElement(),     interfaceElement(),
        environmentElement(), bodyElement(),   markerElement(),     jointElement(),
        geomElement(),    muscleElement(),     dataTargetElement(), reporterElement(),
        controllerElement(), driverElement(),  warehouseElement()};
    return elements;
}

const ElementDescription *findElementDescription(const std::string &name)
{
    for (const auto &e : elementDescriptions())
        if (e.name == name)
            return &e;
    return nullptr;
}

std::vector<const AttributeDescription *> attributesFor(const ElementDescription &element,
                                                        const std::string &type,
                                                        const std::string &strap)
{
    const std::string t = effectiveType(element, type);
    std::vector<const AttributeDescription *> result;
    for (const auto &a : element.attributes)
        if (appliesTo(a.types, a.straps, t, strap))
            result.push_back(&a);
    return result;
}

std::vector<const AttributeGroup *> groupsFor(const ElementDescription &element,
                                              const std::string &type, const std::string &strap)
{
    const std::string t = effectiveType(element, type);
    std::vector<const AttributeGroup *> result;
    for (const auto &g : element.groups)
        if (appliesTo(g.types, g.straps, t, strap))
            result.push_back(&g);
    return result;
}

const AttributeDescription *findAttribute(const ElementDescription &element,
                                          const std::string &type, const std::string &strap,
                                          const std::string &attribute)
{
    for (const AttributeDescription *a : attributesFor(element, type, strap))
        if (attributeNameMatches(a->name, attribute))
            return a;
    return nullptr;
}

bool attributeNameMatches(const std::string &pattern, const std::string &name)
{
    const size_t hash = pattern.find('#');
    if (hash == std::string::npos)
        return iequals(pattern, name);
    const std::string before = pattern.substr(0, hash), after = pattern.substr(hash + 1);
    if (name.size() <= before.size() + after.size())
        return false;
    const std::string digits = name.substr(before.size(), name.size() - before.size() -
                                                              after.size());
    return iequals(name.substr(0, before.size()), before) &&
           iequals(name.substr(name.size() - after.size()), after) &&
           std::all_of(digits.begin(), digits.end(),
                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

std::string attributeName(const std::string &pattern, int index)
{
    std::string name = pattern;
    if (const size_t hash = name.find('#'); hash != std::string::npos)
        name.replace(hash, 1, std::to_string(index));
    return name;
}

bool isRequired(const AttributeDescription &attribute)
{
    return attribute.presence == Presence::Required;
}

bool isAlwaysWritten(const AttributeDescription &attribute)
{
    return attribute.presence != Presence::Optional;
}

const char *valueKindName(ValueKind kind)
{
    // In the order of ValueKind.
    static const char *const names[] = {
        "identifier",      "text",         "file name",       "number",
        "number or infinity", "positive number", "angle",     "whole number",
        "boolean",         "boolean or restitution", "choice", "reference",
        "three numbers",   "list of numbers", "point",        "direction",
        "orientation"};
    static_assert(std::size(names) == size_t(ValueKind::Orientation) + 1);
    return names[size_t(kind)];
}

} // namespace gaitsym
