// SPDX-License-Identifier: GPL-3.0-or-later
// Posing (sim/Posing.h) and the pose made the model's start (io/StartPose.h): the joint tree
// and its ranges, the kinematics against ODE's own joint angles, and models written with a pose
// as their start that load with the posed angles and bodies.
#include "TestModels.h"
#include "TestRegistry.h"

#include "config/StringGrammar.h"
#include "io/StartPose.h"
#include "model/joints/HingeJoint.h"
#include "model/joints/SliderJoint.h"
#include "sim/Posing.h"

#include <QFile>
#include <QTemporaryDir>

#include <cmath>
#include <fstream>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

const double kDegree = M_PI / 180;

// GLOBAL with the score's body named `body`.
std::string globalFor(const std::string &body)
{
    std::string g = globalElement();
    const std::string ball = "DistanceTravelledBodyID=\"Ball\"";
    return g.replace(g.find(ball), ball.size(), "DistanceTravelledBodyID=\"" + body + "\"");
}

// Thigh (the score's body, so fixed), Shank on a knee, Foot on an ankle; a geom and a muscle in
// world coordinates on the shank, a marker and a reporter on the foot.
std::string chain(const std::string &kneeExtra = "", const std::string &more = "")
{
    return model(
        "<BODY ID=\"Thigh\" Mass=\"2\" MOI=\"0.02 0.02 0.005 0 0 0\" Position=\"0 0 0.8\" "
        "Quaternion=\"1 0 0 0\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
        "<BODY ID=\"Shank\" Mass=\"1\" MOI=\"0.01 0.01 0.002 0 0 0\" Position=\"0 0 0.35\" "
        "Quaternion=\"1 0 0 0\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
        "<BODY ID=\"Foot\" Mass=\"0.5\" MOI=\"0.001 0.002 0.002 0 0 0\" Position=\"0.05 0 0.1\" "
        "Quaternion=\"1 0 0 0\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
        "<JOINT ID=\"Knee\" Type=\"Hinge\" Body1ID=\"Thigh\" Body2ID=\"Shank\" "
        "HingeAnchor=\"0 0 0.575\" HingeAxis=\"0 1 0\" StartAngleReference=\"0\" "
        "ParamLoStop=\"-2\" ParamHiStop=\"1\" " +
            kneeExtra +
            "/>\n"
            "<JOINT ID=\"Ankle\" Type=\"Hinge\" Body1ID=\"Shank\" Body2ID=\"Foot\" "
            "HingeAnchor=\"0 0 0.12\" HingeAxis=\"0 1 0\" StartAngleReference=\"0.1\"/>\n"
            "<GEOM ID=\"Heel\" Type=\"Sphere\" BodyID=\"Shank\" Position=\"0 0 0.15\" "
            "Quaternion=\"1 0 0 0\" Radius=\"0.05\"/>\n"
            "<MARKER ID=\"Toe\" BodyID=\"Foot\" Position=\"0.15 0 0.05\" Quaternion=\"1 0 0 0\"/>\n"
            "<MUSCLE ID=\"Extensor\" Type=\"MinettiAlexander\" Strap=\"TwoPoint\" "
            "OriginBodyID=\"Thigh\" Origin=\"0.05 0 0.7\" InsertionBodyID=\"Shank\" "
            "Insertion=\"0.05 0 0.45\" PCA=\"0.001\" FibreLength=\"0.1\" "
            "ForcePerUnitArea=\"300000\" VMaxFactor=\"8.4\" ActivationK=\"0.17\"/>\n" +
            more,
        globalFor("Thigh"));
}

std::vector<double> valuesWith(const PoseModel &pose, const std::string &joint, double value,
                               int index = 0)
{
    std::vector<double> values = pose.startValues();
    for (size_t k = 0; k < pose.coordinates().size(); ++k)
        if (pose.coordinates()[k].jointID == joint && pose.coordinates()[k].index == index)
            values[k] = value;
    return values;
}

double hingeAngle(const Simulation &sim, const std::string &id)
{
    for (const auto &j : sim.joints())
        if (j->id() == id)
            return static_cast<const HingeJoint *>(j.get())->angle();
    return NAN;
}

// The model text `text` with `values` as its start, parsed again (with no errors).
ModelDescription posedAndReparsed(const std::string &text, const PoseModel &pose,
                                  const std::vector<double> &values, StartPoseEdits *out = nullptr)
{
    const StartPoseEdits edits = startPoseEdits(text, pose, values);
    if (out)
        *out = edits;
    if (!edits.problem.empty())
        qWarning("%s", edits.problem.c_str());
    return parse(edits.text);
}

std::string attributeOf(const std::string &text, const std::string &kind, const std::string &id,
                        const std::string &attribute)
{
    DiagnosticList ignored;
    for (const auto &e : readXmlText(text, "", ParseLimits(), ignored).elements)
        if (e.name == kind && elementIdOf(e) == id)
            for (const auto &a : e.attributes)
                if (a.name == attribute)
                    return a.value;
    return "(absent)";
}

} // namespace

class TestPosing : public QObject {
    Q_OBJECT

private slots:
    void theTreeGrowsFromTheScoredBodyWithTheStopsAsRanges()
    {
        const ModelDescription d = parse(chain());
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const PoseModel pose(d);
        QCOMPARE(pose.root(), std::string("Thigh"));
        QCOMPARE(pose.coordinates().size(), size_t(2));
        const PoseCoordinate &knee = pose.coordinates()[0];
        QCOMPARE(knee.jointID, std::string("Knee"));
        QCOMPARE(knee.lo, -2.0);
        QCOMPARE(knee.hi, 1.0);
        const PoseCoordinate &ankle = pose.coordinates()[1];
        QCOMPARE(ankle.start, 0.1);
        QCOMPARE(ankle.lo, -M_PI); // no stops: a whole turn
        QCOMPARE(ankle.hi, M_PI);
        QVERIFY(pose.notPosed().empty());
        QVERIFY(pose.unreachable().empty());
        // At the start values nothing moves, exactly.
        const auto poses = pose.poses(pose.startValues());
        QCOMPARE(poses.at("Foot").position, Eigen::Vector3d(0.05, 0, 0.1));
    }

    void posesAgreeWithOdesJointAngles()
    {
        const std::string text = chain();
        const ModelDescription d = parse(text);
        const PoseModel pose(d);
        std::vector<double> values = valuesWith(pose, "Knee", 30 * kDegree);
        values[1] = -0.4;
        Simulation sim(d, {});
        setBodyPoses(sim, pose.poses(values));
        // ODE measures the angles the pose was asked for: the signs are ODE's.
        QVERIFY(std::abs(hingeAngle(sim, "Knee") - 30 * kDegree) < 1e-12);
        QVERIFY(std::abs(hingeAngle(sim, "Ankle") + 0.4) < 1e-12);
        // The joints still hold: each anchor is where both its bodies have it.
        for (const auto &j : sim.joints()) {
            auto *h = static_cast<const HingeJoint *>(j.get());
            QVERIFY((h->anchor() - h->anchor2()).norm() < 1e-12);
        }
    }

    void hingePosedTo30DegreesStartsAt30Degrees()
    {
        const std::string text = chain();
        const ModelDescription d = parse(text);
        const PoseModel pose(d);
        const std::vector<double> values = valuesWith(pose, "Knee", 30 * kDegree);
        const auto posed = pose.poses(values);
        StartPoseEdits edits;
        const ModelDescription written = posedAndReparsed(text, pose, values, &edits);
        QVERIFY2(!written.diagnostics.hasErrors(), written.diagnostics.formatAll().c_str());
        // The fixed body and the knee's anchor (in the world, on the fixed thigh) stay as written.
        QCOMPARE(attributeOf(edits.text, "BODY", "Thigh", "Position"), std::string("0 0 0.8"));
        QCOMPARE(attributeOf(edits.text, "JOINT", "Knee", "HingeAnchor"), std::string("0 0 0.575"));
        QCOMPARE(attributeOf(edits.text, "MUSCLE", "Extensor", "Origin"),
                 std::string("0.05 0 0.7"));

        Simulation sim(written, {});
        QVERIFY(std::abs(hingeAngle(sim, "Knee") - 30 * kDegree) < 1e-9);
        QVERIFY(std::abs(hingeAngle(sim, "Ankle") - 0.1) < 1e-9);
        for (const auto &[id, p] : posed) {
            const Body *b = sim.findBody(id);
            QVERIFY(b);
            QVERIFY2((b->position() - p.position).norm() < 1e-9, id.c_str());
            QVERIFY2(b->orientation().angularDistance(p.orientation) < 1e-9, id.c_str());
        }
        // The shank turned 30° about the knee (Body2 turns the other way to the angle).
        const Eigen::Vector3d anchor(0, 0, 0.575);
        const Eigen::Vector3d expected =
            anchor + Eigen::AngleAxisd(-30 * kDegree, Eigen::Vector3d::UnitY()) *
                         (Eigen::Vector3d(0, 0, 0.35) - anchor);
        QVERIFY((sim.findBody("Shank")->position() - expected).norm() < 1e-12);
        // What rides on the shank and the foot went with them.
        const Body *shank = sim.findBody("Shank");
        const GeomDescription &heel = written.geoms[0];
        QVERIFY((heel.offset - Eigen::Vector3d(0, 0, -0.2)).norm() < 1e-12);
        QCOMPARE(heel.bodyID, std::string("Shank"));
        const auto &insertion = written.muscles[0].strap.insertion;
        QVERIFY((insertion.local - Eigen::Vector3d(0.05, 0, 0.1)).norm() < 1e-12);
        QVERIFY((insertion.world - shank->pointToWorld(insertion.local)).norm() < 1e-12);
        const Body *foot = sim.findBody("Foot");
        QVERIFY(
            (written.markers[0].worldPosition - foot->pointToWorld(Eigen::Vector3d(0.1, 0, -0.05)))
                .norm() < 1e-12);
        // The ankle's anchor moved with the shank, and the joint is whole at the start.
        for (const auto &j : sim.joints()) {
            auto *h = static_cast<const HingeJoint *>(j.get());
            QVERIFY((h->anchor() - h->anchor2()).norm() < 1e-12);
        }
        QVERIFY(std::find(edits.changed.begin(), edits.changed.end(), "BODY Thigh") ==
                edits.changed.end());
    }

    void anglesInDegreesStayInDegrees()
    {
        const std::string text = chain().replace(chain().find("StartAngleReference=\"0\""), 23,
                                                 "StartAngleReference=\"0d\"");
        const ModelDescription d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const PoseModel pose(d);
        const StartPoseEdits edits = startPoseEdits(text, pose, valuesWith(pose, "Knee", -0.5));
        const std::string written = attributeOf(edits.text, "JOINT", "Knee", "StartAngleReference");
        QVERIFY2(written.back() == 'd', written.c_str());
        QVERIFY(std::abs(*parseAngleToken(written) + 0.5) < 1e-12);
    }

    void valuesBeyondTheStopsAreClamped()
    {
        const ModelDescription d = parse(chain());
        const PoseModel pose(d);
        const auto a = pose.poses(valuesWith(pose, "Knee", 5));
        const auto b = pose.poses(valuesWith(pose, "Knee", 1));
        QCOMPARE(a.at("Shank").position, b.at("Shank").position);
    }

    void sliderDistanceIsWrittenAsTheStart()
    {
        const std::string text = chain(
            "", "<BODY ID=\"Sled\" Mass=\"1\" MOI=\"0.01 0.01 0.01 0 0 0\" Position=\"0.3 0 0.8\" "
                "Quaternion=\"1 0 0 0\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
                "<JOINT ID=\"Rail\" Type=\"Slider\" Body1ID=\"Thigh\" Body2ID=\"Sled\" "
                "SliderAxis=\"1 0 0\" StartDistanceReference=\"0.02\" ParamLoStop=\"-0.5\" "
                "ParamHiStop=\"0.5\"/>\n");
        const ModelDescription d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const PoseModel pose(d);
        const std::vector<double> values = valuesWith(pose, "Rail", -0.1);
        const ModelDescription written = posedAndReparsed(text, pose, values);
        QVERIFY2(!written.diagnostics.hasErrors(), written.diagnostics.formatAll().c_str());
        Simulation sim(written, {});
        for (const auto &j : sim.joints())
            if (j->id() == "Rail")
                QVERIFY(std::abs(static_cast<const SliderJoint *>(j.get())->distance() + 0.1) <
                        1e-9);
        // Body1 is 0.12 less far along the axis than at the start: Sled (Body2) is 0.12 further.
        QVERIFY((sim.findBody("Sled")->position() - Eigen::Vector3d(0.42, 0, 0.8)).norm() < 1e-12);
        // ODE agrees on the original model.
        Simulation original(d, {});
        setBodyPoses(original, pose.poses(values));
        for (const auto &j : original.joints())
            if (j->id() == "Rail")
                QVERIFY(std::abs(static_cast<const SliderJoint *>(j.get())->distance() + 0.1) <
                        1e-12);
    }

    void densityBodyIsWrittenWithItsComputedValues()
    {
        QTemporaryDir dir;
        const std::string obj = dir.filePath("cube.obj").toStdString();
        {
            // The cube [0, 0.1]^3 about (0.2, 0, 0.3), wound outwards.
            std::ofstream out(obj);
            for (int i = 0; i < 8; ++i)
                out << "v " << 0.15 + 0.1 * (i & 1) << " " << -0.05 + 0.1 * ((i >> 1) & 1) << " "
                    << 0.25 + 0.1 * ((i >> 2) & 1) << "\n";
            for (const char *f : {"1 3 2", "2 3 4", "5 6 7", "6 8 7", "1 2 5", "2 6 5", "3 7 4",
                                  "4 7 8", "1 5 3", "3 5 7", "2 4 6", "4 8 6"})
                out << "f " << f << "\n";
        }
        const std::string text = chain(
            "", "<BODY ID=\"Block\" GraphicFile=\"" + obj +
                    "\" Density=\"1000\" Mass=\"1\" MOI=\"1 1 1 0 0 0\" Position=\"0 0 0\" "
                    "Quaternion=\"1 0 0 0\" Offset=\"0 0 0\" Scale=\"1\" LinearVelocity=\"0 0 0\" "
                    "AngularVelocity=\"0 0 0\"/>\n"
                    "<JOINT ID=\"Wrist\" Type=\"Hinge\" Body1ID=\"Shank\" Body2ID=\"Block\" "
                    "HingeAnchor=\"0.2 0 0.35\" HingeAxis=\"1 0 0\"/>\n");
        const ModelDescription d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const BodyDescription *block = d.findBody("Block");
        // 0.001 m³ of 1000 kg/m³ (the mesh reader keeps vertices in single precision).
        QVERIFY2(std::abs(block->mass - 1.0) < 1e-6, QByteArray::number(block->mass, 'g', 17));
        const PoseModel pose(d);
        std::vector<double> values = valuesWith(pose, "Knee", 20 * kDegree);
        values = valuesWith(pose, "Wrist", 0.3);
        values[0] = 20 * kDegree;
        StartPoseEdits edits;
        const ModelDescription written = posedAndReparsed(text, pose, values, &edits);
        QVERIFY2(!written.diagnostics.hasErrors(), written.diagnostics.formatAll().c_str());
        QCOMPARE(attributeOf(edits.text, "BODY", "Block", "Density"), std::string("-1"));
        const BodyDescription *after = written.findBody("Block");
        QCOMPARE(after->density, -1.0);
        QVERIFY(std::abs(after->mass - block->mass) < 1e-12);
        QVERIFY((after->inertia - block->inertia).norm() < 1e-12);
        QVERIFY((after->offset - block->offset).norm() < 1e-12);
        const auto posed = pose.poses(values);
        QVERIFY((after->position - posed.at("Block").position).norm() < 1e-12);
        QVERIFY(after->orientation.angularDistance(posed.at("Block").orientation) < 1e-12);
        Simulation sim(written, {});
        QVERIFY(std::abs(hingeAngle(sim, "Wrist") - 0.3) < 1e-9);
        QVERIFY(std::abs(hingeAngle(sim, "Knee") - 20 * kDegree) < 1e-9);
    }

    void oldStyleNumbersInBodyFramesAreLeftAlone()
    {
        const std::string text =
            "<?xml version=\"1.0\"?>\n<GAITSYMODE>\n" + globalFor("A") +
            "<BODY ID=\"A\" Mass=\"1\" MOI=\"1 1 1 0 0 0\" Position=\"0 0 1\" Quaternion=\"1 0 0 "
            "0\" "
            "LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
            "<BODY ID=\"B\" Mass=\"1\" MOI=\"1 1 1 0 0 0\" Position=\"0 0 0.5\" Quaternion=\"1 0 0 "
            "0\" "
            "LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
            "<JOINT ID=\"J\" Type=\"Hinge\" Body1ID=\"A\" Body2ID=\"B\" HingeAnchor=\"0 0 -0.25\" "
            "HingeAxis=\"0 1 0\"/>\n"
            "<GEOM ID=\"G\" Type=\"Sphere\" BodyID=\"B\" Position=\"0 0 -0.2\" "
            "Quaternion=\"1 0 0 0\" Radius=\"0.05\"/>\n</GAITSYMODE>\n";
        const ModelDescription d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const PoseModel pose(d);
        QCOMPARE(pose.root(), std::string("A"));
        StartPoseEdits edits;
        const ModelDescription written = posedAndReparsed(text, pose, {0.7}, &edits);
        QVERIFY2(!written.diagnostics.hasErrors(), written.diagnostics.formatAll().c_str());
        QCOMPARE(edits.changed, (std::vector<std::string>{"BODY B", "JOINT J"}));
        QCOMPARE(attributeOf(edits.text, "GEOM", "G", "Position"), std::string("0 0 -0.2"));
        Simulation sim(written, {});
        QVERIFY(std::abs(hingeAngle(sim, "J") - 0.7) < 1e-9);
        QVERIFY((sim.findBody("B")->position() - pose.poses({0.7}).at("B").position).norm() <
                1e-12);
    }

    void worldJointsTurnTheirBodiesAndLoopsAreListed()
    {
        const std::string text = model(
            "<BODY ID=\"Arm\" Mass=\"1\" MOI=\"1 1 1 0 0 0\" Position=\"0 0 0.5\" "
            "Quaternion=\"1 0 0 0\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
            "<BODY ID=\"Hand\" Mass=\"1\" MOI=\"1 1 1 0 0 0\" Position=\"0 0 0.1\" "
            "Quaternion=\"1 0 0 0\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
            "<BODY ID=\"Ball\" Mass=\"1\" MOI=\"1 1 1 0 0 0\" Position=\"2 0 0.1\" "
            "Quaternion=\"1 0 0 0\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
            "<JOINT ID=\"Shoulder\" Type=\"Ball\" Body1ID=\"World\" Body2ID=\"Arm\" "
            "BallAnchor=\"0 0 1\"/>\n"
            "<JOINT ID=\"Elbow\" Type=\"Universal\" Body1ID=\"Arm\" Body2ID=\"Hand\" "
            "UniversalAnchor=\"0 0 0.2\" UniversalAxis1=\"0 1 0\" UniversalAxis2=\"1 0 0\"/>\n"
            "<JOINT ID=\"Strap\" Type=\"Hinge\" Body1ID=\"Hand\" Body2ID=\"Arm\" "
            "HingeAnchor=\"0 0 0.2\" HingeAxis=\"0 1 0\"/>\n",
            globalFor("Arm"));
        const ModelDescription d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const PoseModel pose(d);
        QCOMPARE(pose.root(), std::string("World"));
        QCOMPARE(pose.coordinates().size(), size_t(5)); // 3 ball angles, 2 universal angles
        QCOMPARE(pose.notPosed().size(), size_t(1));
        QVERIFY(pose.notPosed()[0].find("Strap closes a loop") != std::string::npos);
        QCOMPARE(pose.unreachable(), std::vector<std::string>{"Ball"});
        std::vector<double> values = {0.2, -0.3, 0.1, 0.5, -0.25};
        const auto posed = pose.poses(values);
        // The ball's anchor stays where both bodies have it, and so does the universal's.
        const Eigen::Vector3d shoulder(0, 0, 1), elbow(0, 0, 0.2);
        auto local = [&](const std::string &id, const Eigen::Vector3d &p) -> Eigen::Vector3d {
            const BodyDescription *b = d.findBody(id);
            return b->orientation.conjugate() * (p - b->position);
        };
        auto world = [&](const std::string &id, const Eigen::Vector3d &l) -> Eigen::Vector3d {
            return posed.at(id).position + posed.at(id).orientation * l;
        };
        QVERIFY((world("Arm", local("Arm", shoulder)) - shoulder).norm() < 1e-12);
        QVERIFY((world("Arm", local("Arm", elbow)) - world("Hand", local("Hand", elbow))).norm() <
                1e-12);
        QVERIFY((posed.at("Arm").position - d.findBody("Arm")->position).norm() > 0.01);
        // Written as the start and loaded again, the bodies are where the pose put them.
        const ModelDescription written = posedAndReparsed(text, pose, values);
        QVERIFY2(!written.diagnostics.hasErrors(), written.diagnostics.formatAll().c_str());
        for (const char *id : {"Arm", "Hand", "Ball"}) {
            QVERIFY((written.findBody(id)->position - posed.at(id).position).norm() < 1e-12);
            QVERIFY(written.findBody(id)->orientation.angularDistance(posed.at(id).orientation) <
                    1e-12);
        }
        QVERIFY((written.joints[1].anchor - world("Arm", local("Arm", elbow))).norm() < 1e-12);
    }

    // The shared chimpanzee (12 hinges, 102 muscles with relative attachments): every joint
    // turned halfway to a stop and written as the start loads with those angles and the bodies
    // and muscle attachments where the pose put them.
    void chimpanzeePosedLoadsAsPosed()
    {
        const QString path = GAITSYM_SHARED_DIR "/models/chimpanzee/model.xml";
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            QSKIP("the shared chimpanzee model is not available");
        const std::string text = file.readAll().toStdString();
        const ModelDescription d = parseModelText(text, path.toStdString(), {});
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const PoseModel pose(d);
        QCOMPARE(pose.coordinates().size(), size_t(12));
        QVERIFY(pose.unreachable().empty());
        std::vector<double> values;
        for (const auto &c : pose.coordinates())
            values.push_back(c.start +
                             0.5 * ((c.hi - c.start > c.start - c.lo ? c.hi : c.lo) - c.start));
        const StartPoseEdits edits = startPoseEdits(text, pose, values);
        QVERIFY2(edits.problem.empty(), edits.problem.c_str());
        const ModelDescription written = parseModelText(edits.text, path.toStdString(), {});
        QVERIFY2(!written.diagnostics.hasErrors(), written.diagnostics.formatAll().c_str());
        const auto posed = pose.poses(values);
        for (const auto &b : written.bodies) {
            QVERIFY2((b.position - posed.at(b.id).position).norm() < 1e-9, b.id.c_str());
            QVERIFY2(b.orientation.angularDistance(posed.at(b.id).orientation) < 1e-9,
                     b.id.c_str());
        }
        // Each attachment is where its body, posed, carries it from the start.
        const auto motion = pose.displacements(values);
        for (size_t m = 0; m < d.muscles.size(); ++m) {
            const auto &before = d.muscles[m].strap.insertion;
            const auto &after = written.muscles[m].strap.insertion;
            const Eigen::Vector3d expected =
                before.bodyID.empty() ? before.world : motion.at(before.bodyID).point(before.world);
            QVERIFY2((after.world - expected).norm() < 1e-9, d.muscles[m].id.c_str());
        }
        Simulation sim(written, {});
        for (size_t k = 0; k < values.size(); ++k)
            QVERIFY2(std::abs(hingeAngle(sim, pose.coordinates()[k].jointID) - values[k]) < 1e-9,
                     pose.coordinates()[k].jointID.c_str());
    }
};

GAITSYM_REGISTER_TEST(TestPosing)
#include "tst_posing.moc"
