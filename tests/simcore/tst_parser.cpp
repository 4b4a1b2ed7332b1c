// SPDX-License-Identifier: GPL-3.0-or-later
// Parser: the string grammar of the manual (numbers, angles, quaternions, relative positions)
// and located diagnostics for bad input.
#include "TestModels.h"
#include "TestRegistry.h"

#include "config/StringGrammar.h"
#include "config/XmlReader.h"

#include <cmath>

using namespace gaitsym;
using namespace gaitsym::test;

class TestParser : public QObject {
    Q_OBJECT

private:
    static const BodyDescription &body(const ModelDescription &d, const std::string &id)
    {
        const BodyDescription *b = d.findBody(id);
        if (!b)
            qFatal("no body %s", id.c_str());
        return *b;
    }

private slots:
    void angleAxisQuaternionInDegrees()
    {
        std::string problem;
        auto q = parseQuaternionTokens({"90d", "0", "0", "1"}, problem);
        QVERIFY(q);
        QVERIFY(std::abs(q->w() - std::cos(M_PI / 4)) < 1e-15);
        QVERIFY(std::abs(q->z() - std::sin(M_PI / 4)) < 1e-15);
        QVERIFY(std::abs(q->x()) < 1e-15 && std::abs(q->y()) < 1e-15);
        auto r = parseQuaternionTokens({"1.5707963267948966r", "0", "0", "2"}, problem);
        QVERIFY(r && r->isApprox(*q, 1e-15));
        auto raw = parseQuaternionTokens({"2", "0", "0", "0"}, problem);
        QVERIFY(raw && raw->isApprox(Eigen::Quaterniond::Identity()));
        QVERIFY(!parseQuaternionTokens({"0", "0", "0", "0"}, problem));
        QVERIFY(!parseQuaternionTokens({"30d", "0", "0", "0"}, problem));
    }

    void hugeAndTinyQuaternionsAndAxesAreNormalisedStably()
    {
        // A fuzz finding: the norm of (0.996 0 0.085 1e308) overflowed, the quaternion became
        // zero and ODE failed an assertion while the body was built.
        std::string problem;
        auto huge = parseQuaternionTokens({"0.996", "0", "0.085", "1e308"}, problem);
        QVERIFY(huge && huge->isApprox(Eigen::Quaterniond(0, 0, 0, 1), 1e-15));
        auto tiny = parseQuaternionTokens({"1e-300", "1e-300", "0", "0"}, problem);
        QVERIFY(tiny && tiny->isApprox(Eigen::Quaterniond(M_SQRT1_2, M_SQRT1_2, 0, 0), 1e-15));
        auto axis = parseQuaternionTokens({"90d", "0", "1e-200", "1e308"}, problem);
        QVERIFY(axis && axis->isApprox(Eigen::Quaterniond(M_SQRT1_2, 0, 0, M_SQRT1_2), 1e-15));
        const std::string text =
            model(R"xml(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1"
 Quaternion="World 0.996 0 0.085 1e308" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Pin" Type="Hinge" Body1ID="Ball" Body2ID="World" HingeAnchor="World 0 0 1"
 HingeAxis="World 0 1e308 1e308"/>
)xml");
        const auto d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        QVERIFY(d.joints[0].axis.isApprox(Eigen::Vector3d(0, M_SQRT1_2, M_SQRT1_2), 1e-15));
        auto sim = load(text);
        QVERIFY(sim);
        QCOMPARE(runToEnd(*sim, 10), 10LL);
        QVERIFY(sim->bodies()[0]->orientation().isApprox(Eigen::Quaterniond(0, 0, 0, 1), 1e-12));
    }

    void numbersAreStrict()
    {
        QCOMPARE(parseNumber("1e-4").value(), 1e-4);
        QVERIFY(!parseNumber("1.0x"));
        QVERIFY(!parseNumber("nan"));
        QVERIFY(!parseNumber("inf"));
        QVERIFY(!parseNumber("0x10"));
        QVERIFY(std::isinf(parseNumber("Infinity", true).value()));
        QCOMPARE(parseAngleToken("180d").value(), M_PI);
        QCOMPARE(parseAngleToken("2r").value(), 2.0);
        QCOMPARE(parseBoolean(" TRUE ").value(), true);
        QCOMPARE(parseBoolean("0").value(), false);
        QCOMPARE(parseBoolean("2").value(), true);
        QVERIFY(!parseBoolean("maybe"));
    }

    void relativePositionFormsPlaceBodiesWhereTheManualSays()
    {
        const auto d = parse(model(R"(
<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="1 2 3" Quaternion="90d 0 0 1"
 LinearVelocity="1 0 0" AngularVelocity="0 0 2"/>
<BODY ID="Point" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="Ball 1 0 0" Quaternion="Ball 1 0 0 0"
 LinearVelocity="Ball 1 0 0" AngularVelocity="Ball 0 0 1"/>
<BODY ID="Joined" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="Ball 0 0 1 0 0.5 0"
 Quaternion="Ball 90d 1 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="InWorld" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="World 4 5 6" Quaternion="World 1 0 0 0"
 LinearVelocity="World 1 2 3" AngularVelocity="0 0 0"/>
<MARKER ID="Mark" BodyID="Ball" Position="Ball 0 1 0" Quaternion="Ball 1 0 0 0"/>
<BODY ID="OnMarker" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="Mark" Quaternion="Mark"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)"));
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        // Ball is turned 90° about Z: its local X is world Y.
        QVERIFY(body(d, "Point").position.isApprox(Eigen::Vector3d(1, 3, 3), 1e-14));
        QVERIFY(body(d, "Point").orientation.isApprox(body(d, "Ball").orientation, 1e-14));
        // "BodyID x y z" velocities are in the body's axes with its own velocity added.
        QVERIFY(body(d, "Point").linearVelocity.isApprox(Eigen::Vector3d(1, 1, 0), 1e-14));
        QVERIFY(body(d, "Point").angularVelocity.isApprox(Eigen::Vector3d(0, 0, 3), 1e-14));
        // Six numbers: Ball's (0 0 1) meets Joined's (0 0.5 0). Joined = Ball × 90° about X, so
        // its local Y is world Z; its point (0 0.5 0) is 0.5 above its centre.
        const auto &joined = body(d, "Joined");
        QVERIFY(joined.position.isApprox(Eigen::Vector3d(1, 2, 3.5), 1e-14));
        QVERIFY((joined.position + joined.orientation * Eigen::Vector3d(0, 0.5, 0))
                    .isApprox(Eigen::Vector3d(1, 2, 4), 1e-14));
        QVERIFY(body(d, "InWorld").position.isApprox(Eigen::Vector3d(4, 5, 6)));
        QVERIFY(body(d, "InWorld").linearVelocity.isApprox(Eigen::Vector3d(1, 2, 3)));
        // A marker name alone: the marker's world position and orientation.
        QVERIFY(body(d, "OnMarker").position.isApprox(Eigen::Vector3d(0, 2, 3), 1e-14));
        QVERIFY(body(d, "OnMarker").orientation.isApprox(body(d, "Ball").orientation, 1e-14));
    }

    void oldStyleInputsAreLocalToBody1()
    {
        const std::string text = R"(<?xml version="1.0"?>
<GAITSYMODE>
)" + globalElement() + R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="1 0 0" Quaternion="90d 0 0 1"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Pin" Type="Hinge" Body1ID="Ball" Body2ID="World" HingeAnchor="1 0 0" HingeAxis="1 0 0"/>
<GEOM ID="Shoe" Type="Sphere" BodyID="Ball" Position="0 0 -1" Quaternion="1 0 0 0" Radius="0.1"/>
<IOCONTROL OldStyleInputs="false"/>
<JOINT ID="Pin2" Type="Hinge" Body1ID="Ball" Body2ID="World" HingeAnchor="1 0 0" HingeAxis="1 0 0"/>
</GAITSYMODE>
)";
        const auto d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        // Old style (the default): numbers in Ball's frame (its X is world Y).
        QVERIFY(d.joints[0].anchor.isApprox(Eigen::Vector3d(1, 1, 0), 1e-14));
        QVERIFY(d.joints[0].axis.isApprox(Eigen::Vector3d(0, 1, 0), 1e-14));
        QVERIFY(d.geoms[0].offset.isApprox(Eigen::Vector3d(0, 0, -1), 1e-14));
        // After OldStyleInputs="false": world coordinates.
        QVERIFY(d.joints[1].anchor.isApprox(Eigen::Vector3d(1, 0, 0), 1e-14));
        QVERIFY(d.joints[1].axis.isApprox(Eigen::Vector3d(1, 0, 0), 1e-14));
    }

    void attributeNamesAreCaseInsensitive()
    {
        const auto d = parse(model(R"(<BODY id="Ball" mass="3" moi="0.1 0.1 0.1 0 0 0" POSITION="0 0 1"
 quaternion="1 0 0 0" linearvelocity="0 0 0" angularVelocity="0 0 0"/>
)"));
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        QCOMPARE(d.bodies[0].mass, 3.0);
    }

    void missingAttributeNamesLineElementIdAndAttribute()
    {
        const auto d = parse(model(R"(<BODY ID="Ball" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)"));
        QVERIFY(contains(d, "test.xml:5:1: error: BODY \"Ball\" attribute Mass: required attribute "
                            "Mass is missing"));
    }

    void badNumberPointsAtTheAttribute()
    {
        const auto d = parse(model(R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1x"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 nan"/>
)"));
        QVERIFY2(contains(d, "test.xml:5:50: error: BODY \"Ball\" attribute Position: expected a "
                             "finite number, found \"1x\""),
                 d.diagnostics.formatAll().c_str());
        // Every problem is listed, not just the first.
        QVERIFY(contains(d, "test.xml:6:46: error: BODY \"Ball\" attribute AngularVelocity"));
        QCOMPARE(d.diagnostics.errorCount(), 2);
    }

    void wholeNumbersOutsideIntAreErrors()
    {
        // A fuzz finding: converting -1e12 to int was undefined behaviour, not an error.
        const auto d =
            parse(model(R"xml(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Pin" Type="Hinge" Body1ID="Ball" Body2ID="World" HingeAnchor="World 0 0 1"
 HingeAxis="World 0 1 0" StopTorqueWindow="1e300"/>
<MUSCLE ID="Flexor" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="World" Origin="0 0 2"
 InsertionBodyID="Ball" Insertion="Ball 0 0 0" PCA="0.001" FibreLength="0.1" ForcePerUnitArea="300000"
 VMaxFactor="8" ActivationK="0.17"/>
<DRIVER ID="Drive" Type="StackedBoxCar" TargetID="Flexor" StackSize="-1e12" CycleTimes="1" Delays="0"
 Widths="0.2" Heights="1"/>
)xml"));
        QVERIFY2(
            contains(d, "test.xml:8:26: error: JOINT \"Pin\" attribute StopTorqueWindow: expected "
                        "a whole number from -2147483648 to 2147483647, found 1e+300"),
            d.diagnostics.formatAll().c_str());
        QVERIFY2(contains(d,
                          "test.xml:12:59: error: DRIVER \"Drive\" attribute StackSize: expected "
                          "a whole number from -2147483648 to 2147483647, found -1e+12"),
                 d.diagnostics.formatAll().c_str());
        QCOMPARE(d.diagnostics.errorCount(), 2);
    }

    void referencesMustPointBackwards()
    {
        const auto d = parse(model(R"(<JOINT ID="Pin" Type="Hinge" Body1ID="Ball" Body2ID="World"
 HingeAnchor="World 0 0 1" HingeAxis="World 0 1 0"/>
<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)"));
        QVERIFY2(contains(d, "test.xml:5:30: error: JOINT \"Pin\" attribute Body1ID: BODY \"Ball\" "
                             "is defined later, at line 7"),
                 d.diagnostics.formatAll().c_str());
    }

    void duplicateIdsWithinATypeAreErrorsAcrossTypesWarnings()
    {
        const auto d = parse(model(R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Ball" Type="Fixed" Body1ID="Ball" Body2ID="World"/>
<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)"));
        QVERIFY(contains(d, "test.xml:7:8: warning: JOINT \"Ball\" attribute ID: the ID \"Ball\" is "
                            "also used by a BODY at line 5"));
        QVERIFY(contains(d, "test.xml:8:7: error: BODY \"Ball\" attribute ID: duplicate BODY ID"));
        QCOMPARE(d.diagnostics.errorCount(), 1);
    }

    void unknownAttributesAndElementsWarn()
    {
        const auto d = parse(model(R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0" Colour="red"/>
<WIDGET Size="3"/>
)"));
        QVERIFY(!d.diagnostics.hasErrors());
        QVERIFY(contains(d, "test.xml:6:70: warning: BODY \"Ball\" attribute Colour: unknown "
                            "attribute"));
        QVERIFY(contains(d, "test.xml:7:1: warning: WIDGET: unknown element <WIDGET>"));
    }

    void gaitsym2014ExtraAttributesLoadSilently()
    {
        const auto d = parse(model(R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0" Density="-1" Offset="0 0 0"/>
<JOINT ID="Pin" Type="Hinge" Body1ID="Ball" Body2ID="World" HingeAnchor="Ball 0 0 0.5"
 HingeAxis="Ball 0 1 0" Body2HingeAnchor="World 0 0 1.5" Body2HingeAxis="World 0 1 0"/>
<JOINT ID="Knot" Type="Ball" Body1ID="Ball" Body2ID="World" BallAnchor="Ball 0 0 0.5"
 Body2BallAnchor="World 0 0 1.5" EulerReferenceVectors="1 0 0 0 1 0"/>
)"));
        QVERIFY2(d.diagnostics.items().empty(), d.diagnostics.formatAll().c_str());
    }

    void planeNormalIsCheckedAndNormalised()
    {
        auto planeModel = [](const char *plane) {
            return parse(model(std::string("<ENVIRONMENT Plane=\"") + plane + "\"/>\n" +
                               R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)"));
        };
        auto silent = planeModel("0 0 1.0000001 0");
        QVERIFY(silent.diagnostics.items().empty());
        auto warned = planeModel("0 0 1.0005 2");
        QCOMPARE(warned.diagnostics.warningCount(), 1);
        QVERIFY(std::abs(warned.planes[0].plane.head<3>().norm() - 1) < 1e-15);
        QVERIFY(std::abs(warned.planes[0].plane[3] - 2 / 1.0005) < 1e-15);
        auto bad = planeModel("0 0 2 0");
        QVERIFY(contains(bad, "error: ENVIRONMENT attribute Plane: the plane normal"));
    }

    void springConstantsBecomeErpAndCfm()
    {
        const auto d = parse(model(R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<GEOM ID="G" Type="Sphere" BodyID="Ball" Position="Ball 0 0 0" Quaternion="Ball 1 0 0 0" Radius="0.1"
 SpringConstant="20000" DampingConstant="100"/>
<GEOM ID="H" Type="Sphere" BodyID="Ball" Position="Ball 0 0 0" Quaternion="Ball 1 0 0 0" Radius="0.1"
 SpringConstant="20000" ContactSoftERP="0.4"/>
)"));
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const double h = 1e-4, k = 20000, c = 100;
        QVERIFY(std::abs(d.geoms[0].softERP - h * k / (h * k + c)) < 1e-15);
        QVERIFY(std::abs(d.geoms[0].softCFM - 1 / (h * k + c)) < 1e-15);
        QVERIFY(std::abs(d.geoms[1].softCFM - 0.4 / (h * k)) < 1e-15);
    }

    void springConstantsBeforeGlobalUseAStepOfZeroAsGaitSym2014Did_data()
    {
        QTest::addColumn<QString>("corrections");
        QTest::newRow("gaitsym2014") << "none";
        QTest::newRow("global-first") << "global-first";
    }

    void springConstantsBeforeGlobalUseAStepOfZeroAsGaitSym2014Did()
    {
        // G comes before GLOBAL, H after it. GaitSym 2014 read GLOBAL where it stands, so G's
        // constants were converted with h = 0: ERP = 0, CFM = 1 / damping. A spring with ERP
        // before GLOBAL would give CFM = ERP / 0: GaitSym 2014 could not run that, so the
        // manual's conversion stands, with a warning. global-first converts everything with h.
        QFETCH(QString, corrections);
        const bool first = corrections == "global-first";
        const std::string text = R"(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<GEOM ID="G" Type="Sphere" BodyID="Ball" Position="Ball 0 0 0" Quaternion="Ball 1 0 0 0" Radius="0.1"
 SpringConstant="20000" DampingConstant="100"/>
<GEOM ID="F" Type="Sphere" BodyID="Ball" Position="Ball 0 0 0" Quaternion="Ball 1 0 0 0" Radius="0.1"
 SpringConstant="20000" ContactSoftERP="0.4"/>
)" + globalElement("Corrections=\"" + corrections.toStdString() + "\"") +
                                 R"(<GEOM ID="H" Type="Sphere" BodyID="Ball" Position="Ball 0 0 0"
 Quaternion="Ball 1 0 0 0" Radius="0.1" SpringConstant="20000" DampingConstant="100"/>
</GAITSYMODE>
)";
        const auto d = parse(text);
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const double h = 1e-4, k = 20000, c = 100;
        const GeomDescription &g = d.geoms[0], &f = d.geoms[1], &after = d.geoms[2];
        QCOMPARE(g.softERP, first ? h * k / (h * k + c) : 0.0);
        QCOMPARE(g.softCFM, first ? 1 / (h * k + c) : 1 / c);
        QCOMPARE(f.softCFM, 0.4 / (h * k));
        QCOMPARE(after.softERP, h * k / (h * k + c));
        QCOMPARE(after.softCFM, 1 / (h * k + c));
        QCOMPARE(d.diagnostics.warningCount(), first ? 0 : 1);
        QVERIFY(first || contains(d, "test.xml:9:2: warning: GEOM \"F\" attribute SpringConstant: "
                                     "GaitSym 2014 converted"));
        // One note, citing the first element converted with h = 0.
        QCOMPARE(d.diagnostics.noteCount(), first ? 0 : 1);
        QVERIFY2(first || contains(d, "test.xml:7:2: note: GEOM \"G\" attribute SpringConstant: "
                                      "GaitSym 2014's computation is used: spring and damping "
                                      "constants of elements placed before GLOBAL"),
                 d.diagnostics.formatAll().c_str());
    }

    void notesAreOnePerCorrectionAndStrictLeavesThem()
    {
        // Two UGM muscles and a cylinder wrap: a note for ugm-heat citing the first muscle and
        // counting both, a note for wrap-reaction; none for corrections in force.
        auto muscles = [](const std::string &corrections) {
            std::string text;
            for (const char *id : {"U1", "U2"})
                text += std::string("<MUSCLE ID=\"") + id + "\"" +
                        R"( Type="UmbergerGerritsenMartin" Strap="TwoPoint" OriginBodyID="World"
 Origin="World 0 0 2" InsertionBodyID="Ball" Insertion="Ball 0 0 0" PCA="0.001" FibreLength="0.1"
 TendonLength="0.5" SerialStrainModel="Linear" SerialStrainAtFmax="0.06" ParallelStrainModel="Linear"
 ParallelStrainAtFmax="0.6" ForcePerUnitArea="300000" VMaxFactor="12" MuscleDensity="1060"
 FastTwitchProportion="0.5" Width="0.5" Aerobic="true" AllowReverseWork="false"/>
)";
            text += R"(<MUSCLE ID="W" Type="MinettiAlexander" Strap="CylinderWrap" OriginBodyID="World"
 Origin="World -0.3 0 1" InsertionBodyID="Ball" Insertion="Ball 0.3 0 0" CylinderBodyID="World"
 CylinderPosition="World 0 -0.2 1" CylinderRadius="0.1" CylinderAxis="World 1 0 0" PCA="0.001"
 FibreLength="0.1" ForcePerUnitArea="300000" VMaxFactor="10" ActivationK="0.17"/>
)";
            return parse(model(R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)" + text,
                               globalElement("Corrections=\"" + corrections + "\"")));
        };
        ModelDescription d = muscles("none");
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        QCOMPARE(d.diagnostics.noteCount(), 2);
        QCOMPARE(d.diagnostics.warningCount(), 0);
        QVERIFY2(contains(d, "note: MUSCLE \"U1\" attribute FastTwitchProportion: GaitSym 2014's "
                             "computation is used: UmbergerGerritsenMartin heat rates use the "
                             "fast-twitch proportion where Umberger et al. (2003) use the "
                             "percentage (2 elements; this is the first). The correction "
                             "ugm-heat"),
                 d.diagnostics.formatAll().c_str());
        QVERIFY(contains(d, "note: MUSCLE \"W\": GaitSym 2014's computation is used: a "
                            "CylinderWrap's cylinder takes the rope's pull as one force on its "
                            "axis. The correction wrap-reaction"));
        d.diagnostics.promoteWarnings();
        QCOMPARE(d.diagnostics.noteCount(), 2);
        QVERIFY(!d.diagnostics.hasErrors());
        QCOMPARE(muscles("ugm-heat").diagnostics.noteCount(), 1);
        QCOMPARE(muscles("all").diagnostics.noteCount(), 0);
        QCOMPARE(muscles("ALL").corrections, CorrectionSet::all());
    }

    // The reader records where each element and each attribute's raw value stand in the text
    // (UTF-16 positions), for the window's edits of the model text.
    void textRangesOfElementsAndRawValues()
    {
        const std::string text =
            "<?xml version=\"1.0\"?>\n<!-- <BODY ID=\"Commented\"/> -->\n<GAITSYMODE>\n"
            "<IOCONTROL OldStyleInputs = 'false' />\n"
            "<GLOBAL Name=\"a &amp; b\"   Other=\"x\"></GLOBAL>\n"
            "<BODY ID=\"Bé\" Mass=\"2\"/></GAITSYMODE>\n";
        DiagnosticList diagnostics;
        const XmlDocument doc = readXmlText(text, "t.xml", ParseLimits(), diagnostics);
        QVERIFY(!diagnostics.hasErrors());
        QCOMPARE(doc.elements.size(), size_t(3));
        const QString q = QString::fromStdString(text);
        auto at = [&](const TextRange &r) {
            return r.valid() ? q.mid(qsizetype(r.begin), qsizetype(r.end - r.begin)) : QString("?");
        };
        QCOMPARE(at(doc.elements[0].range), QString("<IOCONTROL OldStyleInputs = 'false' />"));
        QCOMPARE(at(doc.elements[0].attributes[0].nameRange), QString("OldStyleInputs"));
        QCOMPARE(at(doc.elements[0].attributes[0].valueRange), QString("false"));
        QCOMPARE(at(doc.elements[1].range),
                 QString("<GLOBAL Name=\"a &amp; b\"   Other=\"x\"></GLOBAL>"));
        QCOMPARE(at(doc.elements[1].startTag), QString("<GLOBAL Name=\"a &amp; b\"   Other=\"x\">"));
        // The raw text, entity and all; the value is the decoded one.
        QCOMPARE(at(doc.elements[1].attributes[0].valueRange), QString("a &amp; b"));
        QCOMPARE(doc.elements[1].attributes[0].value, std::string("a & b"));
        QCOMPARE(at(doc.elements[1].attributes[1].valueRange), QString("x"));
        // Positions count UTF-16 code units, as the editor does: after "é" they still line up.
        QCOMPARE(at(doc.elements[2].range), QString::fromUtf8("<BODY ID=\"Bé\" Mass=\"2\"/>"));
        QCOMPARE(at(doc.elements[2].attributes[1].valueRange), QString("2"));
    }
};

GAITSYM_REGISTER_TEST(TestParser)
#include "tst_parser.moc"
