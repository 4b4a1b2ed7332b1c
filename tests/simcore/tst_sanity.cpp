// SPDX-License-Identifier: GPL-3.0-or-later
// The IOCONTROL left/right sanity check: mirrored pairs of bodies, joints, geoms and muscles,
// on a small generated model (mirrored across Y or Z) and on the shared chimpanzee model.
#include "TestModels.h"
#include "TestRegistry.h"

#include <QFile>

#include <cstdio>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

std::string format(const Eigen::Vector3d &v)
{
    char s[128];
    std::snprintf(s, sizeof s, "%.17g %.17g %.17g", v.x(), v.y(), v.z());
    return s;
}

std::string format(const Eigen::Quaterniond &q)
{
    char s[160];
    std::snprintf(s, sizeof s, "%.17g %.17g %.17g %.17g", q.w(), q.x(), q.y(), q.z());
    return s;
}

std::string formatMoi(const Eigen::Matrix3d &I)
{
    char s[200];
    std::snprintf(s, sizeof s, "%.17g %.17g %.17g %.17g %.17g %.17g", I(0, 0), I(1, 1), I(2, 2),
                  I(0, 1), I(0, 2), I(1, 2));
    return s;
}

// Deliberate asymmetries on the right side.
struct Changes {
    double thighMass = 0, hipAnchorUp = 0, glutOriginSide = 0;
};

// A trunk and one thigh per side, with a hip, a heel contact and two muscles each. Coordinates
// are written as (forward, side, up); the side coordinate is world Y (axis 'y') or world Z
// (axis 'z'), and the right side is the left one mirrored across it.
class SymmetricModel {
public:
    explicit SymmetricModel(char axis) : m_axis(axis)
    {
        if (axis == 'z')
            m_permutation << 1, 0, 0, 0, 0, 1, 0, 1, 0;
        else
            m_permutation.setIdentity();
        m_mirror.setIdentity();
        m_mirror(axis == 'z' ? 2 : 1, axis == 'z' ? 2 : 1) = -1;
    }

    std::string text(const Changes &changes = {}, const std::string &ioExtra = "") const
    {
        std::string global = globalElement();
        global.replace(global.find("\"Ball\""), 6, "\"Trunk\"");
        std::string body = "<BODY ID=\"Trunk\" Mass=\"30\" MOI=\"1 2 3 0 0 0\" Position=\"World " +
                           format(w(0, 0, 1)) +
                           "\" Quaternion=\"1 0 0 0\" LinearVelocity=\"0 0 0\" "
                           "AngularVelocity=\"0 0 0\"/>\n";
        body += side("Left", false, {}) + side("Right", true, changes);
        std::string t = model(body, global);
        const std::string io = "<IOCONTROL OldStyleInputs=\"false\"/>";
        t.replace(t.find(io), io.size(),
                  "<IOCONTROL OldStyleInputs=\"false\" SanityCheckLeft=\"Left\" "
                  "SanityCheckRight=\"Right\" SanityCheckAxis=\"" +
                      std::string(1, m_axis) + "\" " + ioExtra + "/>");
        return t;
    }

private:
    Eigen::Vector3d w(double forward, double sideways, double up) const
    {
        return m_permutation * Eigen::Vector3d(forward, sideways, up);
    }

    std::string side(const std::string &s, bool right, const Changes &c) const
    {
        const Eigen::Matrix3d M = right ? m_mirror : Eigen::Matrix3d::Identity();
        const Eigen::Quaterniond qLeft(
            Eigen::AngleAxisd(0.35, w(1, 0.5, 0.2).normalized()).toRotationMatrix());
        const Eigen::Quaterniond q(M * qLeft.toRotationMatrix() * M);
        Eigen::Matrix3d I;
        I << 0.1, 0.01, 0.02, 0.01, 0.12, 0.005, 0.02, 0.005, 0.06;
        I = m_permutation * I * m_permutation.transpose();
        const std::string thigh = s + "Thigh";
        auto local = [&](const Eigen::Vector3d &v) { return format(M * v); };
        const std::string muscle = "Type=\"MinettiAlexander\" ForcePerUnitArea=\"300000\" "
                                   "VMaxFactor=\"8.4\" PCA=\"0.001\" FibreLength=\"0.1\" "
                                   "ActivationK=\"0.17\"";
        std::string x;
        x += "<BODY ID=\"" + thigh + "\" Mass=\"" + std::to_string(5 + c.thighMass) + "\" MOI=\"" +
             formatMoi(M * I * M) + "\" Position=\"World " + format(M * w(0, 0.1, 0.7)) +
             "\" Quaternion=\"World " + format(q) +
             "\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n";
        x += "<JOINT ID=\"" + s + "Hip\" Type=\"Hinge\" Body1ID=\"Trunk\" Body2ID=\"" + thigh +
             "\" HingeAnchor=\"World " + format(M * w(0, 0.1, 0.9) + w(0, 0, c.hipAnchorUp)) +
             "\" HingeAxis=\"World " + format(w(0, 1, 0)) +
             "\" StartAngleReference=\"0\" ParamLoStop=\"-1\" ParamHiStop=\"2\"/>\n";
        x += "<GEOM ID=\"" + s + "Heel\" Type=\"Sphere\" BodyID=\"" + thigh + "\" Position=\"" +
             thigh + " " + local(w(0.05, 0.01, -0.3)) + "\" Quaternion=\"" + thigh +
             " 1 0 0 0\" Radius=\"0.02\" SpringConstant=\"100000\" DampingConstant=\"10000\" "
             "Bounce=\"0\" Mu=\"1\" Abort=\"false\"/>\n";
        x += "<MUSCLE ID=\"" + s + "Glut\" " + muscle +
             " Strap=\"TwoPoint\" OriginBodyID=\"Trunk\" Origin=\"Trunk " +
             local(w(-0.1, 0.05, 0)) + "\" " + "InsertionBodyID=\"" + thigh + "\" Insertion=\"" +
             thigh + " " + local(w(0, 0.02, 0.1)) + "\"/>\n";
        // The glut's origin change is in world terms: moved further out on the right.
        if (c.glutOriginSide != 0) {
            const std::string origin = "Origin=\"Trunk " + local(w(-0.1, 0.05, 0)) + "\"";
            const std::string moved =
                "Origin=\"Trunk " + local(w(-0.1, 0.05 + c.glutOriginSide, 0)) + "\"";
            x.replace(x.find(origin), origin.size(), moved);
        }
        x += "<MUSCLE ID=\"" + s + "Quad\" " + muscle +
             " Strap=\"CylinderWrap\" OriginBodyID=\"Trunk\" Origin=\"Trunk " +
             local(w(0.1, 0.1, -0.2)) + "\" InsertionBodyID=\"" + thigh + "\" Insertion=\"" +
             thigh + " " + local(w(0.03, 0, -0.2)) + "\" CylinderBodyID=\"" + thigh +
             "\" CylinderPosition=\"" + thigh + " " + local(w(0.05, 0, 0.1)) +
             "\" CylinderRadius=\"0.02\" CylinderAxis=\"" + thigh + " " + format(w(0, 1, 0)) +
             "\"/>\n";
        return x;
    }

    char m_axis;
    Eigen::Matrix3d m_permutation, m_mirror;
};

std::vector<const Diagnostic *> mismatches(const ModelDescription &d)
{
    std::vector<const Diagnostic *> found;
    for (const auto &item : d.diagnostics.items())
        if (item.message.find("left/right mismatch") != std::string::npos)
            found.push_back(&item);
    return found;
}

std::string messages(const ModelDescription &d)
{
    return d.diagnostics.formatAll();
}

} // namespace

class TestSanity : public QObject {
    Q_OBJECT

private slots:
    void symmetricModelGivesNoWarnings()
    {
        for (char axis : {'y', 'z'}) {
            const ModelDescription d = parse(SymmetricModel(axis).text());
            QVERIFY2(!d.diagnostics.hasErrors(), messages(d).c_str());
            QVERIFY2(d.diagnostics.warningCount() == 0, messages(d).c_str());
        }
    }

    void threeChangesGiveExactlyThreeWarnings()
    {
        for (char axis : {'y', 'z'}) {
            Changes c;
            c.thighMass = 0.25;
            c.hipAnchorUp = 0.03;
            c.glutOriginSide = 0.01;
            const ModelDescription d = parse(SymmetricModel(axis).text(c));
            QVERIFY2(!d.diagnostics.hasErrors(), messages(d).c_str());
            const auto found = mismatches(d);
            QVERIFY2(found.size() == 3 && d.diagnostics.warningCount() == 3, messages(d).c_str());
            const std::string all = messages(d);
            const std::string axisName(1, axis);
            // Each names both elements, the quantity, both values and the difference.
            QVERIFY2(all.find("BODY \"LeftThigh\" attribute Mass: left/right mismatch with BODY "
                              "\"RightThigh\"") != std::string::npos &&
                         all.find("mass 5 (LeftThigh) and 5.25 (RightThigh) differ by 0.25") !=
                             std::string::npos,
                     all.c_str());
            QVERIFY2(all.find("JOINT \"LeftHip\" attribute HingeAnchor: left/right mismatch "
                              "with JOINT \"RightHip\"") != std::string::npos &&
                         all.find("anchor (world, " + axisName + " negated)") !=
                             std::string::npos &&
                         all.find("differ by 0.03 ") != std::string::npos,
                     all.c_str());
            QVERIFY2(all.find("MUSCLE \"LeftGlut\" attribute Origin: left/right mismatch with "
                              "MUSCLE \"RightGlut\"") != std::string::npos &&
                         all.find("differ by 0.01 ") != std::string::npos,
                     all.c_str());
            // Located at the left element, naming the right one's line.
            QVERIFY(found[0]->location.line > 0);
            QVERIFY(all.find("mirrored across " + axisName) != std::string::npos);
        }
    }

    void toleranceIsSettable()
    {
        Changes c;
        c.thighMass = 0.25;
        c.hipAnchorUp = 0.03;
        c.glutOriginSide = 0.01;
        const ModelDescription file =
            parse(SymmetricModel('y').text(c, "SanityCheckTolerance=\"0.05\""));
        QVERIFY2(mismatches(file).size() == 1, messages(file).c_str());
        ParseOptions options;
        options.sanityTolerance = 0.3; // the command line's value wins
        const ModelDescription cli = parseModelText(
            SymmetricModel('y').text(c, "SanityCheckTolerance=\"0.05\""), "test.xml", options);
        QVERIFY2(mismatches(cli).empty(), messages(cli).c_str());
        const ModelDescription negative =
            parse(SymmetricModel('y').text({}, "SanityCheckTolerance=\"-1\""));
        QVERIFY(negative.diagnostics.hasErrors());
    }

    void mirroredAcrossTheWrongAxisWarns()
    {
        // The Y model checked across Z is not symmetric.
        std::string t = SymmetricModel('y').text();
        t.replace(t.find("SanityCheckAxis=\"y\""), 19, "SanityCheckAxis=\"Z\"");
        const ModelDescription d = parse(t);
        QVERIFY2(!d.diagnostics.hasErrors(), messages(d).c_str());
        QVERIFY(mismatches(d).size() > 3);
    }

    void unknownAxisIsALocatedError()
    {
        std::string t = SymmetricModel('y').text();
        t.replace(t.find("SanityCheckAxis=\"y\""), 19, "SanityCheckAxis=\"w\"");
        const ModelDescription d = parse(t);
        QVERIFY(d.diagnostics.hasErrors());
        QVERIFY2(contains(d, "test.xml:3:") && contains(d, "attribute SanityCheckAxis") &&
                     contains(d, "\"w\""),
                 messages(d).c_str());
    }

    void chimpanzeeIsSymmetricToAMicron()
    {
        const QString path = GAITSYM_SHARED_DIR "/models/chimpanzee/model.xml";
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            QSKIP("the shared chimpanzee model is not available");
        std::string text = file.readAll().toStdString();
        const std::string io = "<IOCONTROL OldStyleInputs=\"false\"";
        const size_t at = text.find(io);
        QVERIFY(at != std::string::npos);
        text.insert(at + io.size(),
                    " SanityCheckLeft=\"Left\" SanityCheckRight=\"Right\" SanityCheckAxis=\"y\"");

        ParseOptions options;
        options.sanityTolerance = 1e-6;
        const ModelDescription loose = parseModelText(text, path.toStdString(), options);
        QVERIFY2(!loose.diagnostics.hasErrors(), messages(loose).c_str());
        QVERIFY2(mismatches(loose).empty(), messages(loose).c_str());

        options.sanityTolerance = 1e-7;
        const ModelDescription tight = parseModelText(text, path.toStdString(), options);
        const auto found = mismatches(tight);
        QVERIFY2(!found.empty(), messages(tight).c_str());
        bool shoulder = false;
        for (const Diagnostic *w : found) {
            // Points on the trunk: world positions 1e-7 to 1e-6 m apart.
            QVERIFY2(w->message.find("world, y negated") != std::string::npos, w->message.c_str());
            QVERIFY(w->id.find("Left") != std::string::npos);
            shoulder = shoulder || w->id == "LeftShoulderJoint" || w->id == "LeftShoulder";
        }
        QVERIFY2(shoulder, messages(tight).c_str());
    }
};

GAITSYM_REGISTER_TEST(TestSanity)
#include "tst_sanity.moc"
