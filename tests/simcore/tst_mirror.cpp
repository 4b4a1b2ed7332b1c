// SPDX-License-Identifier: GPL-3.0-or-later
// Mirroring (config/Mirror.h, config/MirrorElements.h): the reflection of each kind of value
// worked by hand, mirrored elements as text, a mirrored side that moves as the mirror image of
// the original, and the shared chimpanzee's left side mirrored over its right.
#include "SchemaExamples.h"
#include "TestModels.h"
#include "TestRegistry.h"

#include "config/AttributeSchema.h"
#include "config/Mirror.h"
#include "config/MirrorElements.h"
#include "config/StringGrammar.h"
#include "model/Body.h"
#include "model/joints/HingeJoint.h"
#include "model/joints/Joint.h"
#include "model/muscles/Muscle.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <chrono>
#include <cmath>
#include <map>
#include <set>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

const char *const kMuscle = "Type=\"MinettiAlexander\" ForcePerUnitArea=\"300000\" "
                            "VMaxFactor=\"8.4\" PCA=\"0.001\" FibreLength=\"0.1\" "
                            "ActivationK=\"0.17\"";

// A model whose GLOBAL scores Trunk, with these elements after it.
std::string trunkModel(const std::string &elements, const std::string &io = "")
{
    std::string global = globalElement();
    global.replace(global.find("\"Ball\""), 6, "\"Trunk\"");
    std::string text = model(elements, global);
    if (!io.empty()) {
        const std::string old = "<IOCONTROL OldStyleInputs=\"false\"/>";
        text.replace(text.find(old), old.size(), io);
    }
    return text;
}

size_t indexOf(const ModelDescription &d, const std::string &kind, const std::string &id)
{
    for (size_t i = 0; i < d.document.elements.size(); ++i)
        if (d.document.elements[i].name == kind && elementIdOf(d.document.elements[i]) == id)
            return i;
    return size_t(-1);
}

// The attributes of one element's text.
std::map<std::string, std::string> attributesOf(const std::string &elementText)
{
    DiagnosticList problems;
    const XmlDocument doc =
        readXmlText("<GAITSYMODE>" + elementText + "</GAITSYMODE>", "", ParseLimits(), problems);
    std::map<std::string, std::string> out;
    if (!doc.elements.empty())
        for (const auto &a : doc.elements[0].attributes)
            out[a.name] = a.value;
    return out;
}

std::string mirrored(const std::string &text, const std::string &kind, const std::string &id,
                     const MirrorOptions &options = {}, std::vector<std::string> together = {})
{
    const ModelDescription d = parse(text);
    if (d.diagnostics.hasErrors())
        return "model errors: " + d.diagnostics.formatAll();
    std::vector<size_t> sources;
    for (const auto &t : together)
        sources.push_back(indexOf(d, t.substr(0, t.find(' ')), t.substr(t.find(' ') + 1)));
    sources.push_back(indexOf(d, kind, id));
    std::string problem;
    auto out = mirroredElementText(text, d, indexOf(d, kind, id), options, sources, problem);
    return out ? *out : "problem: " + problem;
}

// Every number of `a` within `tolerance` of `b`'s, every word the same, attribute by attribute.
QString numbersDiffer(const std::map<std::string, std::string> &a,
                      const std::map<std::string, std::string> &b, double tolerance,
                      double *largest = nullptr)
{
    if (a.size() != b.size())
        return "different attributes";
    for (const auto &[name, value] : a) {
        auto other = b.find(name);
        if (other == b.end())
            return QString::fromStdString("no " + name + " in the original");
        const auto x = tokenize(value), y = tokenize(other->second);
        if (x.size() != y.size())
            return QString::fromStdString(name + ": " + value + " vs " + other->second);
        for (size_t i = 0; i < x.size(); ++i) {
            const auto u = parseNumber(x[i]), v = parseNumber(y[i]);
            if (u && v) {
                const double d = std::abs(*u - *v);
                if (largest)
                    *largest = std::max(*largest, d);
                if (d > tolerance)
                    return QString::fromStdString(name + ": " + value + " vs " + other->second);
            } else if (x[i] != y[i]) {
                return QString::fromStdString(name + ": " + value + " vs " + other->second);
            }
        }
    }
    return {};
}

std::vector<const Diagnostic *> mismatches(const ModelDescription &d)
{
    std::vector<const Diagnostic *> found;
    for (const auto &item : d.diagnostics.items())
        if (item.message.find("left/right mismatch") != std::string::npos)
            found.push_back(&item);
    return found;
}

// The text of every element of a kind, by ID.
std::map<std::string, std::string> elementTexts(const std::string &text, const std::string &kind)
{
    const ModelDescription d = parse(text);
    const QString utf16 = QString::fromStdString(text);
    std::map<std::string, std::string> out;
    for (const auto &e : d.document.elements)
        if (e.name == kind)
            out[elementIdOf(e)] =
                utf16.mid(qsizetype(e.range.begin), qsizetype(e.range.end - e.range.begin))
                    .toStdString();
    return out;
}

// One side of a trunk held fixed in the world: a thigh on a skew hinge with stops, a contact
// sphere, and two wrapping muscles (an axis and a quaternion for their cylinders), one driven.
std::string oneSidedModel()
{
    return trunkModel(
        std::string(
            R"(<BODY ID="Trunk" Mass="30" MOI="1 2 3 0 0 0" Position="0.1 0.05 1" Quaternion="20d 0.3 0.2 1" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="LeftThigh" Mass="5" MOI="0.1 0.12 0.06 0.01 0.02 0.005" Position="Trunk 0.02 0.15 -0.35" Quaternion="Trunk 10d 1 0.5 0.2" LinearVelocity="0.1 0.2 0" AngularVelocity="Trunk 1 -2 0.5"/>
<JOINT ID="TrunkInWorld" Type="Fixed" Body1ID="World" Body2ID="Trunk"/>
<JOINT ID="LeftHip" Type="Hinge" Body1ID="Trunk" Body2ID="LeftThigh" HingeAnchor="Trunk 0 0.15 -0.15" HingeAxis="Trunk 0.2 1 0.1" StartAngleReference="0.05" ParamLoStop="-0.3" ParamHiStop="11.5d" LoStopTorqueLimit="-1e6" StopBounce="0"/>
<GEOM ID="LeftKnee" Type="Sphere" BodyID="LeftThigh" Position="LeftThigh 0.01 0.02 -0.2" Quaternion="LeftThigh 1 0 0 0" Radius="0.03"/>
<MUSCLE ID="LeftQuad" )") +
        kMuscle +
        R"( Strap="CylinderWrap" OriginBodyID="Trunk" Origin="Trunk 0.1 0.12 -0.1" InsertionBodyID="LeftThigh" Insertion="LeftThigh 0.04 0.01 -0.2" CylinderBodyID="LeftThigh" CylinderPosition="LeftThigh 0.03 0 0.2" CylinderRadius="0.04" CylinderAxis="LeftThigh 0.1 1 0.2"/>
<MUSCLE ID="LeftHam" )" +
        kMuscle +
        R"( Strap="CylinderWrap" OriginBodyID="Trunk" Origin="Trunk -0.1 0.14 -0.1" InsertionBodyID="LeftThigh" Insertion="LeftThigh -0.04 0.01 -0.2" CylinderBodyID="Trunk" CylinderPosition="Trunk -0.03 0.15 -0.15" CylinderRadius="-0.03" CylinderQuaternion="Trunk 80d 1 0.1 0.3"/>
<DRIVER ID="LeftQuadDriver" Type="Cyclic" Target="LeftQuad" DurationValuePairs="0.02 1 0.03 0.2" PhaseDelay="0.25"/>
)");
}

} // namespace

class TestMirror : public QObject {
    Q_OBJECT

private slots:
    // Across y: a point's y negated; a rotation's quaternion keeps w and y and negates x and
    // z (M R(a, θ) M = R(−M a, θ)); an angular velocity (axial) has x and z negated.
    void mirrorMathsWorkedByHand()
    {
        const Mirror y(1);
        QCOMPARE(y.point({1, 2, 3}), Eigen::Vector3d(1, -2, 3));
        QCOMPARE(y.axial({1, 2, 3}), Eigen::Vector3d(-1, 2, -3));
        const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
        const Eigen::Quaterniond m = y.orientation(q);
        QCOMPARE(m.w(), q.w());
        QCOMPARE(m.x(), -q.x());
        QCOMPARE(m.y(), q.y());
        QCOMPARE(m.z(), -q.z());
        const Eigen::Matrix3d M = y.matrix();
        QVERIFY((m.toRotationMatrix() - M * q.toRotationMatrix() * M).cwiseAbs().maxCoeff() <
                1e-15);
        // A wrapping cylinder's frame: Z becomes −M z, and the frame stays a rotation.
        for (int axis = 0; axis < 3; ++axis) {
            const Mirror mirror(axis);
            const Eigen::Matrix3d R = mirror.axialZOrientation(q).toRotationMatrix();
            const Eigen::Vector3d z = q * Eigen::Vector3d::UnitZ();
            QVERIFY((R * Eigen::Vector3d::UnitZ() - mirror.axial(z)).norm() < 1e-15);
            QVERIFY(std::abs(R.determinant() - 1) < 1e-15);
        }
        // Stops about a mirrored axis swap and change sign; bounds on the axis too.
        QCOMPARE(y.stops(-0.3, 0.2), std::make_pair(-0.2, 0.3));
        const auto [low, high] = y.bounds({-1, -2, -3}, {4, 5, 6});
        QCOMPARE(low, Eigen::Vector3d(-1, -5, -3));
        QCOMPARE(high, Eigen::Vector3d(4, 2, 6));
        QCOMPARE(mirrorName("LeftArmRight", "Left", "Right"), std::string("RightArmLeft"));
        QCOMPARE(Mirror::fromAxisName("Z")->axis(), 2);
        QVERIFY(!Mirror::fromAxisName("w"));
    }

    // I = [[I11 I12 I13] [I12 I22 I23] [I13 I23 I33]]: the products that involve the axis
    // change sign, the moments do not.
    void inertiaProductsChangeSignWithTheAxis()
    {
        Eigen::Matrix3d I;
        I << 1, 0.1, 0.2, 0.1, 2, 0.3, 0.2, 0.3, 3;
        const double expected[3][3] = {{-0.1, -0.2, 0.3},  // x: I12, I13
                                       {-0.1, 0.2, -0.3},  // y: I12, I23
                                       {0.1, -0.2, -0.3}}; // z: I13, I23
        for (int axis = 0; axis < 3; ++axis) {
            const Eigen::Matrix3d m = Mirror(axis).inertia(I);
            QCOMPARE(m.diagonal(), I.diagonal());
            QCOMPARE(m(0, 1), expected[axis][0]);
            QCOMPARE(m(0, 2), expected[axis][1]);
            QCOMPARE(m(1, 2), expected[axis][2]);
            QVERIFY(m.isApprox(m.transpose()));
        }
        const std::string text = trunkModel(
            R"(<BODY ID="Trunk" Mass="30" MOI="1 2 3 0 0 0" Position="0 0 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="LeftArm" Mass="2" MOI="2 3 4 0.1 0.2 0.3" Position="0 0.2 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)");
        QCOMPARE(attributesOf(mirrored(text, "BODY", "LeftArm"))["MOI"],
                 std::string("2 3 4 -0.1 0.2 -0.3"));
    }

    // A body at (1, 2, 3) turned 30 degrees about (1 1 0), moving, mirrored across y.
    void bodyAtOneTwoThreeMirroredAcrossY()
    {
        const std::string text = trunkModel(
            R"(<BODY ID="Trunk" Mass="30" MOI="1 2 3 0 0 0" Position="0 0 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="LeftArm" Mass="2" MOI="1 2 3 0 0 0" Position="1 2 3" Quaternion="30d 1 1 0" LinearVelocity="0.5 0.6 0.7" AngularVelocity="1 2 3" PositionLowBound="-10 -1 0" PositionHighBound="10 5 4" Offset="-1 -2 -3"/>
<BODY ID="LeftHand" Mass="1" MOI="1 2 3 0 0 0" Position="1 2 3" Quaternion="0.9 0.1 0.3 0.2" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)");
        auto a = attributesOf(mirrored(text, "BODY", "LeftArm"));
        QCOMPARE(a["ID"], std::string("RightArm"));
        QCOMPARE(a["Position"], std::string("1 -2 3"));
        QCOMPARE(a["Quaternion"], std::string("30d -1 1 0")); // R(a, θ) → R(−M a, θ)
        QCOMPARE(a["LinearVelocity"], std::string("0.5 -0.6 0.7"));
        QCOMPARE(a["AngularVelocity"], std::string("-1 2 -3"));
        QCOMPARE(a["PositionLowBound"], std::string("-10 -5 0"));
        QCOMPARE(a["PositionHighBound"], std::string("10 1 4"));
        QCOMPARE(a["Offset"], std::string("-1 2 -3"));
        QCOMPARE(attributesOf(mirrored(text, "BODY", "LeftHand"))["Quaternion"],
                 std::string("0.9 -0.1 0.3 -0.2"));

        // What the parser makes of it: the mirrored pose, M p and M R M.
        std::string withRight = text;
        withRight.insert(withRight.find("</GAITSYMODE>"), mirrored(text, "BODY", "LeftArm") + "\n");
        const ModelDescription d = parse(withRight);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const BodyDescription *left = d.findBody("LeftArm"), *right = d.findBody("RightArm");
        const Eigen::Matrix3d M = Mirror(1).matrix();
        QVERIFY((right->position - Eigen::Vector3d(1, -2, 3)).norm() < 1e-15);
        QVERIFY(
            (right->orientation.toRotationMatrix() - M * left->orientation.toRotationMatrix() * M)
                .cwiseAbs()
                .maxCoeff() < 1e-15);
    }

    // A hinge on a body mirrored with it: its axis mirrored as a point, its angles negated,
    // its stops [lo, hi] become [−hi, −lo], each in its own unit; a stop given alone changes
    // ends; torque limits too.
    void hingeStopsSwapAndChangeSign()
    {
        const std::string text = oneSidedModel();
        auto j = attributesOf(mirrored(text, "JOINT", "LeftHip", {}, {"BODY LeftThigh"}));
        QCOMPARE(j["ID"], std::string("RightHip"));
        QCOMPARE(j["Body2ID"], std::string("RightThigh"));
        QCOMPARE(j["StartAngleReference"], std::string("-0.05"));
        QCOMPARE(j["ParamLoStop"], std::string("-11.5d"));
        QCOMPARE(j["ParamHiStop"], std::string("0.3"));
        QCOMPARE(j["HiStopTorqueLimit"], std::string("1e+06"));
        QVERIFY(!j.count("LoStopTorqueLimit"));
        // On the trunk, which is its own mirror and not on the plane: through world coordinates.
        QCOMPARE(tokenize(j["HingeAxis"])[0], std::string("Trunk"));
        const MirrorPlan plan = planMirror(
            text, parse(text),
            {indexOf(parse(text), "BODY", "LeftThigh"), indexOf(parse(text), "JOINT", "LeftHip")},
            {});
        QVERIFY2(plan.problem.empty(), plan.problem.c_str());
        const ModelDescription m = parse(plan.text);
        const JointDescription *left = nullptr, *right = nullptr;
        for (const auto &joint : m.joints) {
            if (joint.id == "LeftHip")
                left = &joint;
            if (joint.id == "RightHip")
                right = &joint;
        }
        QVERIFY(left && right);
        QVERIFY((right->axis - Mirror(1).point(left->axis)).norm() < 1e-15);
        QVERIFY((right->anchor - Mirror(1).point(left->anchor)).norm() < 1e-15);
        QCOMPARE(right->loStop, -left->hiStop);
        QCOMPARE(right->hiStop, -left->loStop);
    }

    // The mirrored side, made by the command, moves as the mirror image of the original: the
    // thigh's pose, the hinge's angle (negated), the muscles' lengths and tensions, for 3000
    // steps against its high stop. (The two sides differ by roundoff, which the impact
    // amplifies: about 1e-9 here.)
    void mirroredSideMovesAsTheMirrorImage()
    {
        const std::string text = oneSidedModel();
        const ModelDescription d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        MirrorOptions options;
        options.drivers = true;
        options.phaseOffset = 0; // the same activation on both sides
        const MirrorPlan plan = planMirror(text, d, leftElements(d.document, options), options);
        QVERIFY2(plan.problem.empty(), plan.problem.c_str());
        QCOMPARE(plan.elements.size(), size_t(6));
        QCOMPARE(plan.replaced(), size_t(0));
        const ModelDescription both = parse(plan.text);
        QVERIFY2(!both.diagnostics.hasErrors(), both.diagnostics.formatAll().c_str());
        QVERIFY2(mismatches(both).empty(), both.diagnostics.formatAll().c_str());
        QCOMPARE(both.sanityCheckLeft, std::string("Left"));

        Simulation sim(both, {});
        const Eigen::Matrix3d M = Mirror(1).matrix();
        const Body *l = sim.findBody("LeftThigh"), *r = sim.findBody("RightThigh");
        const Muscle *lq = sim.findMuscle("LeftQuad"), *rq = sim.findMuscle("RightQuad");
        const Muscle *lh = sim.findMuscle("LeftHam"), *rh = sim.findMuscle("RightHam");
        auto hinge = [&](const std::string &id) {
            for (const auto &j : sim.joints())
                if (j->id() == id)
                    return dynamic_cast<const HingeJoint *>(j.get());
            return static_cast<const HingeJoint *>(nullptr);
        };
        const HingeJoint *lj = hinge("LeftHip"), *rj = hinge("RightHip");
        QVERIFY(l && r && lq && rq && lh && rh && lj && rj);
        double lowest = 0, highest = 0, maxTension = 0, largest = 0;
        for (int step = 0; step < 3000; ++step) {
            sim.step();
            // Roundoff alone (a stop reached a step apart would differ by far more).
            const double tolerance = 1e-6;
            largest = std::max({largest, (r->position() - M * l->position()).norm(),
                                std::abs(rj->angle() + lj->angle())});
            QVERIFY2((r->position() - M * l->position()).norm() < tolerance,
                     qPrintable(QString("step %1").arg(step)));
            QVERIFY(
                (r->orientation().toRotationMatrix() - M * l->orientation().toRotationMatrix() * M)
                    .cwiseAbs()
                    .maxCoeff() < tolerance);
            QVERIFY2(std::abs(rj->angle() + lj->angle()) < tolerance,
                     qPrintable(QString("step %1: %2 %3")
                                    .arg(step)
                                    .arg(lj->angle(), 0, 'g', 17)
                                    .arg(rj->angle(), 0, 'g', 17)));
            QVERIFY(std::abs(rq->strap().length() - lq->strap().length()) < tolerance);
            QVERIFY(std::abs(rh->strap().length() - lh->strap().length()) < tolerance);
            QVERIFY2(std::abs(rq->tension() - lq->tension()) < 1e-4 * (1 + lq->tension()),
                     qPrintable(QString("step %1: %2 %3 (lengths %4 %5)")
                                    .arg(step)
                                    .arg(lq->tension(), 0, 'g', 17)
                                    .arg(rq->tension(), 0, 'g', 17)
                                    .arg(lq->strap().length(), 0, 'g', 17)
                                    .arg(rq->strap().length(), 0, 'g', 17)));
            lowest = std::min(lowest, lj->angle());
            highest = std::max(highest, lj->angle());
            maxTension = std::max(maxTension, lq->tension());
        }
        // It swung through its range, and the muscle pulled.
        qInfo("hinge angles from %g to %g, largest tension %g N, largest difference %g", lowest,
              highest, maxTension, largest);
        QVERIFY2(highest - lowest > 0.2, qPrintable(QString("%1 %2").arg(lowest).arg(highest)));
        QVERIFY(maxTension > 1);
    }

    // GraphicFile: the file named with Right where there is one; otherwise the same mesh with
    // its scale negated on the axis and its winding reversed.
    void graphicFileIsTheNamedFileOrTheMeshMirrored()
    {
        QTemporaryDir dir;
        const QString cube =
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
        for (const char *name : {"BoneLeftArm.obj", "BoneRightArm.obj", "LeftHand.obj"}) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(cube.toUtf8());
        }
        const std::string text = trunkModel(
            R"(<BODY ID="Trunk" Mass="30" MOI="1 2 3 0 0 0" Position="0 0 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="LeftArm" GraphicFile="BoneLeftArm.obj" Scale="1" Offset="0 -0.2 0" Mass="2" MOI="1 2 3 0 0 0" Position="0 0.2 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="LeftHand" GraphicFile="LeftHand.obj" Scale="2" Clockwise="true" Mass="1" MOI="1 2 3 0 0 0" Position="0 0.3 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="LeftFoot" GraphicFile="LeftHand.obj" Mass="1" MOI="1 2 3 0 0 0" Position="0 0.3 0" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)");
        const std::string path = QDir(dir.path()).filePath("model.xml").toStdString();
        const ModelDescription d = parseModelText(text, path, ParseOptions());
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        auto one = [&](const std::string &id) {
            std::string problem;
            auto out = mirroredElementText(text, d, indexOf(d, "BODY", id), MirrorOptions(),
                                           {indexOf(d, "BODY", id)}, problem);
            return attributesOf(out ? *out : problem);
        };
        auto arm = one("LeftArm");
        QCOMPARE(arm["GraphicFile"], std::string("BoneRightArm.obj"));
        QCOMPARE(arm["Scale"], std::string("1"));
        QCOMPARE(arm["Offset"], std::string("0 0.2 0"));
        QVERIFY(!arm.count("Clockwise"));
        auto hand = one("LeftHand"); // RightHand.obj does not exist
        QCOMPARE(hand["GraphicFile"], std::string("LeftHand.obj"));
        QCOMPARE(hand["Scale"], std::string("2 -2 2"));
        QCOMPARE(hand["Clockwise"], std::string("false"));
        auto foot = one("LeftFoot");
        QCOMPARE(foot["Scale"], std::string("1 -1 1"));
        QCOMPARE(foot["Clockwise"], std::string("true"));
    }

    // Drivers: Left and Right swapped in ID and target, the phase moved on by the offset for
    // the patterns that repeat, refused with the reason for those that do not.
    void driversTakeThePhaseOffset()
    {
        const std::string muscles =
            std::string(
                R"(<BODY ID="Trunk" Mass="30" MOI="1 2 3 0 0 0" Position="0 0 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<MUSCLE ID="LeftM" )") +
            kMuscle +
            R"( Strap="TwoPoint" OriginBodyID="Trunk" Origin="Trunk 0 0.1 0" InsertionBodyID="World" Insertion="0 0.2 0"/>
<MUSCLE ID="RightM" )" +
            kMuscle +
            R"( Strap="TwoPoint" OriginBodyID="Trunk" Origin="Trunk 0 -0.1 0" InsertionBodyID="World" Insertion="0 -0.2 0"/>
)";
        const std::string text = trunkModel(
            muscles +
            R"(<DRIVER ID="LeftCyclic" Type="Cyclic" Target="LeftM" DurationValuePairs="0.5 1 0.5 0" PhaseDelay="0.75"/>
<DRIVER ID="LeftPlain" Type="Cyclic" TargetID="LeftM" DurationValuePairs="0.5 1 0.5 0"/>
<DRIVER ID="LeftBox" Type="BoxCar" Target="LeftM" CycleTime="1" Delay="0.2" Width="0.3" Height="1"/>
<DRIVER ID="LeftStacked" Type="StackedBoxCar" Target="LeftM" StackSize="2" CycleTimes="1 1" Delays="0 0.75" Widths="0.2 0.2" Heights="1 1"/>
<DRIVER ID="LeftUneven" Type="StackedBoxCar" Target="LeftM" StackSize="2" CycleTimes="1 2" Delays="0 0.5" Widths="0.2 0.2" Heights="1 1"/>
<DRIVER ID="LeftStep" Type="Step" Target="LeftM" DurationValuePairs="0 0 0.5 1"/>
<DRIVER ID="LeftFixed" Type="Fixed" Target="LeftM" Value="0.3"/>
)");
        MirrorOptions o;
        o.drivers = true;
        auto cyclic = attributesOf(mirrored(text, "DRIVER", "LeftCyclic", o));
        QCOMPARE(cyclic["ID"], std::string("RightCyclic"));
        QCOMPARE(cyclic["Target"], std::string("RightM"));
        QCOMPARE(cyclic["PhaseDelay"], std::string("0.25"));
        auto plain = attributesOf(mirrored(text, "DRIVER", "LeftPlain", o));
        QCOMPARE(plain["TargetID"], std::string("RightM"));
        QCOMPARE(plain["PhaseDelay"], std::string("0.5"));
        QCOMPARE(attributesOf(mirrored(text, "DRIVER", "LeftBox", o))["Delay"], std::string("0.7"));
        QCOMPARE(attributesOf(mirrored(text, "DRIVER", "LeftStacked", o))["Delays"],
                 std::string("0.5 0.25"));
        QCOMPARE(attributesOf(mirrored(text, "DRIVER", "LeftFixed", o))["Value"],
                 std::string("0.3"));
        const std::string step = mirrored(text, "DRIVER", "LeftStep", o);
        QVERIFY2(step.find("problem: DRIVER LeftStep: a Step driver") == 0, step.c_str());
        QVERIFY(mirrored(text, "DRIVER", "LeftUneven", o).find("different CycleTimes") !=
                std::string::npos);
        o.phaseOffset = 0;
        QVERIFY(mirrored(text, "DRIVER", "LeftStep", o).find("problem") == std::string::npos);
        QVERIFY(!attributesOf(mirrored(text, "DRIVER", "LeftPlain", o)).count("PhaseDelay"));

        // Without drivers asked for, a plan leaves them alone and says so.
        const ModelDescription d = parse(text);
        const MirrorPlan plan = planMirror(text, d, {indexOf(d, "DRIVER", "LeftCyclic")}, {});
        QCOMPARE(plan.problem, std::string("there is nothing to mirror"));
        QCOMPARE(plan.skipped.size(), size_t(1));
        QVERIFY(plan.skipped[0].find("drivers are mirrored only when asked") != std::string::npos);
    }

    // A reference whose mirror neither exists nor is made is refused, naming what to mirror.
    void aReferenceWithoutAMirrorIsRefused()
    {
        const std::string text = oneSidedModel();
        const ModelDescription d = parse(text);
        const MirrorPlan plan = planMirror(text, d, {indexOf(d, "JOINT", "LeftHip")}, {});
        QVERIFY2(plan.problem.find("JOINT LeftHip: Body2ID: names LeftThigh, whose mirror "
                                   "RightThigh is not in the model: mirror LeftThigh too") == 0,
                 plan.problem.c_str());
        QVERIFY(plan.edits.empty());
        // Both sides of one pair at once cannot be mirrored.
        const MirrorPlan again = planMirror(plan.text.empty() ? text : plan.text, d, {}, {});
        QCOMPARE(again.problem, std::string("there is nothing to mirror"));
    }

    // New mirrors go after their sources and after what they name; a model without the
    // strings gets them in its IOCONTROL; a second mirror replaces the first's elements.
    void newMirrorsGoWhereTheirReferencesPointEarlier()
    {
        const std::string text = oneSidedModel();
        const ModelDescription d = parse(text);
        QVERIFY(!hasMirrorStrings(d));
        const MirrorOptions o = mirrorOptionsOf(d);
        QCOMPARE(o.left, std::string("Left"));
        QCOMPARE(o.axis, 1);
        const MirrorPlan plan = planMirror(text, d, leftElements(d.document, o), o);
        QVERIFY2(plan.problem.empty(), plan.problem.c_str());
        QCOMPARE(plan.elements.size(), size_t(5)); // the driver is not asked for
        QVERIFY(plan.text.find("<IOCONTROL SanityCheckLeft=\"Left\" SanityCheckRight=\"Right\" "
                               "SanityCheckAxis=\"y\" OldStyleInputs=\"false\"/>") !=
                std::string::npos);
        QVERIFY(plan.text.find("ID=\"RightThigh\"") < plan.text.find("ID=\"RightHip\""));
        QVERIFY(plan.text.find("ID=\"LeftThigh\"") < plan.text.find("ID=\"RightThigh\""));
        const ModelDescription mirrored = parse(plan.text);
        QVERIFY2(mismatches(mirrored).empty(), mirrored.diagnostics.formatAll().c_str());
        QVERIFY(hasMirrorStrings(mirrored));

        // One muscle alone, onto bodies that exist: through their poses, the same numbers.
        const size_t quad = indexOf(mirrored, "MUSCLE", "LeftQuad");
        std::string why;
        const auto alone = mirroredElementText(plan.text, mirrored, quad, o, {quad}, why);
        QVERIFY2(alone, why.c_str());
        const auto existing = elementTexts(plan.text, "MUSCLE");
        const QString differ =
            numbersDiffer(attributesOf(*alone), attributesOf(existing.at("RightQuad")), 1e-15);
        QVERIFY2(differ.isEmpty(), qPrintable(differ));

        // Mirroring again: every mirror now replaces its counterpart, and nothing else moves.
        const MirrorPlan again =
            planMirror(plan.text, mirrored, leftElements(mirrored.document, o), o);
        QVERIFY2(again.problem.empty(), again.problem.c_str());
        QCOMPARE(again.replaced(), size_t(5));
        QCOMPARE(again.edits.size(), size_t(5)); // no IOCONTROL edit this time
        QCOMPARE(again.text, plan.text);
    }

    // A model without IOCONTROL gets one, after the root's start tag, naming the sides and
    // the axis chosen (and nothing else: OldStyleInputs stays as it was).
    void ioControlIsMadeWhenThereIsNone()
    {
        std::string text = oneSidedModel();
        const std::string io = "<IOCONTROL OldStyleInputs=\"false\"/>\n";
        text.erase(text.find(io), io.size());
        const ModelDescription d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        MirrorOptions o;
        o.axis = 2; // a model whose sides lie across z, say
        const MirrorPlan plan = planMirror(text, d, {indexOf(d, "BODY", "LeftThigh")}, o);
        QVERIFY2(plan.problem.empty(), plan.problem.c_str());
        QVERIFY2(plan.text.find("<GAITSYMODE>\n<IOCONTROL SanityCheckLeft=\"Left\" "
                                "SanityCheckRight=\"Right\" SanityCheckAxis=\"z\"/>\n<GLOBAL") !=
                     std::string::npos,
                 plan.text.c_str());
        const ModelDescription m = parse(plan.text);
        QCOMPARE(m.sanityCheckAxis, std::string("z"));
        QVERIFY((m.findBody("RightThigh")->position -
                 Mirror(2).point(m.findBody("LeftThigh")->position))
                    .norm() < 1e-15);
    }

    // Old-style inputs: bare numbers in the joint's first body's frame, which here is the
    // trunk (its own mirror, turned and off the plane): written bare again, in the same frame.
    void oldStyleBareNumbersStayInTheirBodysFrame()
    {
        std::string text = oneSidedModel();
        text.replace(text.find("<IOCONTROL OldStyleInputs=\"false\"/>"), 35, "<IOCONTROL/>");
        text.replace(text.find("HingeAnchor=\"Trunk 0 0.15 -0.15\""), 32,
                     "HingeAnchor=\"0 0.15 -0.15\"");
        const ModelDescription d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const MirrorPlan plan = planMirror(text, d, leftElements(d.document, {}), {});
        QVERIFY2(plan.problem.empty(), plan.problem.c_str());
        const ModelDescription m = parse(plan.text);
        const JointDescription *left = nullptr, *right = nullptr;
        for (const auto &j : m.joints) {
            if (j.id == "LeftHip")
                left = &j;
            if (j.id == "RightHip")
                right = &j;
        }
        QVERIFY(left && right);
        QVERIFY((right->anchor - Mirror(1).point(left->anchor)).norm() < 1e-12);
        QVERIFY(tokenize(attributesOf(plan.elements[1].text)["HingeAnchor"]).size() == 3);
        QVERIFY2(mismatches(m).empty(), m.diagnostics.formatAll().c_str());
    }

    // Every type (and strap) of every kind mirrored, written from the schema's examples with
    // every attribute (the first of each group's alternatives): the mirror loads, and mirrored
    // again it gives the original's numbers back (a reflection is its own inverse).
    void everyTypeMirrorsBackToItself()
    {
        std::string global = globalElement();
        global.replace(global.find("\"Ball\""), 6, "\"Thigh\"");
        int cases = 0;
        for (const ElementDescription &e : elementDescriptions()) {
            if (!isMirrorable(e.name))
                continue;
            const std::vector<std::string> none = {""};
            for (const auto &type : e.types.empty() ? none : e.types)
                for (const auto &strap : e.straps.empty() ? none : e.straps) {
                    std::set<std::string> others; // the groups' other alternatives
                    for (const AttributeGroup *g : groupsFor(e, type, strap))
                        for (size_t k = 1; k < g->alternatives.size(); ++k)
                            for (const auto &name : g->alternatives[k])
                                others.insert(name);
                    for (const AttributeGroup *g : groupsFor(e, type, strap))
                        for (const auto &name : g->alternatives[0])
                            others.erase(name);
                    std::string element = "<" + e.name;
                    for (const AttributeDescription *a : attributesFor(e, type, strap)) {
                        if (others.count(a->name) || a->name == "GraphicFile")
                            continue;
                        std::string value = a->name == "Type"    ? type
                                            : a->name == "Strap" ? strap
                                            : a->name == "ID"    ? "Left" + a->example
                                                                 : a->example;
                        element += " " + attributeName(a->name) + "=\"" + value + "\"";
                    }
                    element += "/>\n";
                    const std::string what = element.substr(0, 60);
                    const std::string text =
                        model(std::string(kSchemaExamplePrelude) + element, global);
                    const ModelDescription d = parse(text);
                    QVERIFY2(!d.diagnostics.hasErrors(),
                             (what + ": " + d.diagnostics.formatAll()).c_str());
                    const size_t index = d.document.elements.size() - 1;
                    MirrorOptions o;
                    o.drivers = true;
                    std::string problem;
                    const auto once = mirroredElementText(text, d, index, o, {index}, problem);
                    if (type == "Step") { // no cycle to shift
                        QVERIFY2(!once && problem.find("Step driver") != std::string::npos,
                                 problem.c_str());
                        continue;
                    }
                    QVERIFY2(once, (what + ": " + problem).c_str());
                    std::string mirroredText = text;
                    mirroredText.replace(mirroredText.find(element), element.size(), *once + "\n");
                    const ModelDescription m = parse(mirroredText);
                    QVERIFY2(!m.diagnostics.hasErrors(),
                             (*once + ": " + m.diagnostics.formatAll()).c_str());
                    const auto twice =
                        mirroredElementText(mirroredText, m, index, o, {index}, problem);
                    QVERIFY2(twice, (*once + ": " + problem).c_str());
                    const QString differ =
                        numbersDiffer(attributesOf(*twice), attributesOf(element), 1e-12);
                    QVERIFY2(differ.isEmpty(), qPrintable(QString::fromStdString(*twice) + differ));
                    ++cases;
                }
        }
        qInfo("%d element types mirrored there and back", cases);
        QVERIFY(cases > 20);
    }

    // The issue's test: the shared chimpanzee with IOCONTROL's strings set, every Left body,
    // joint, geom and muscle mirrored over the Right ones: every number within 1e-6 of the
    // original Right element's, no sanity-check warning, the drivers untouched, and 10001
    // steps to a score within 1% of the original's.
    void chimpanzeeLeftMirroredOverRightMatchesTheRight()
    {
        const QString path = GAITSYM_SHARED_DIR "/models/chimpanzee/model.xml";
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            QSKIP("the shared chimpanzee model is not available");
        std::string text = file.readAll().toStdString();
        const std::string io = "<IOCONTROL OldStyleInputs=\"false\"";
        text.insert(text.find(io) + io.size(),
                    " SanityCheckLeft=\"Left\" SanityCheckRight=\"Right\" SanityCheckAxis=\"y\"");
        const ModelDescription original = parseModelText(text, path.toStdString(), {});
        QVERIFY2(!original.diagnostics.hasErrors(), original.diagnostics.formatAll().c_str());

        const MirrorOptions options = mirrorOptionsOf(original);
        const std::vector<size_t> left = leftElements(original.document, options);
        const MirrorPlan plan = planMirror(text, original, left, options);
        QVERIFY2(plan.problem.empty(), plan.problem.c_str());
        QCOMPARE(plan.elements.size(), size_t(6 + 6 + 4 + 51));
        QCOMPARE(plan.replaced(), plan.elements.size());
        QCOMPARE(plan.edits.size(), plan.elements.size()); // the strings were there

        // Number by number against the Right element it replaces.
        const QString utf16 = QString::fromStdString(text);
        double largest = 0;
        for (const MirroredElement &m : plan.elements) {
            const XmlElement &right = original.document.elements[*m.counterpart];
            const std::string rightText = utf16
                                              .mid(qsizetype(right.range.begin),
                                                   qsizetype(right.range.end - right.range.begin))
                                              .toStdString();
            const QString differ =
                numbersDiffer(attributesOf(m.text), attributesOf(rightText), 1e-6, &largest);
            QVERIFY2(differ.isEmpty(),
                     qPrintable(QString::fromStdString(m.kind + " " + m.id + ": ") + differ));
        }
        qInfo("largest difference from the original Right elements: %g", largest);

        const ModelDescription mirrored = parseModelText(plan.text, path.toStdString(), {});
        QVERIFY2(!mirrored.diagnostics.hasErrors(), mirrored.diagnostics.formatAll().c_str());
        QVERIFY2(mismatches(mirrored).empty(), mirrored.diagnostics.formatAll().c_str());
        QVERIFY(elementTexts(plan.text, "DRIVER") == elementTexts(text, "DRIVER"));
        QCOMPARE(elementTexts(plan.text, "DRIVER").size(), size_t(12));

        auto score = [](const ModelDescription &d, long long &steps) {
            Simulation sim(d, {});
            steps = runToEnd(sim);
            return sim.fitness();
        };
        const auto start = std::chrono::steady_clock::now();
        long long originalSteps = 0, mirroredSteps = 0;
        const double before = score(original, originalSteps);
        const double after = score(mirrored, mirroredSteps);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        qInfo("scores %.9g (original) and %.9g (mirrored), 2 x 10001 steps in %.1f s", before,
              after, seconds);
        QCOMPARE(originalSteps, 10001LL);
        QCOMPARE(mirroredSteps, 10001LL);
        QVERIFY2(std::abs(after - before) <= 0.01 * std::abs(before),
                 qPrintable(QString("%1 vs %2").arg(after).arg(before)));
    }
};

GAITSYM_REGISTER_TEST(TestMirror)
#include "tst_mirror.moc"
