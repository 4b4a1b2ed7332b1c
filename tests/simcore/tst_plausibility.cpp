// SPDX-License-Identifier: GPL-3.0-or-later
// The plausibility checks (config/Plausibility.h): for each, a model that trips it and one just
// inside the line that does not, with the numbers of the message worked out by hand; and
// IgnoreWarnings.
#include "TestModels.h"
#include "TestRegistry.h"

#include "config/Plausibility.h"

#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <cmath>
#include <cstdio>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

std::string num(double v)
{
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

// A body whose inertia is that of a uniform solid sphere of radius r and density rho.
std::string sphereBody(const std::string &id, const Eigen::Vector3d &position, double r = 0.1,
                       double rho = 1000, const std::string &extra = "")
{
    const double mass = rho * 4.0 / 3.0 * M_PI * r * r * r;
    const double moment = 0.4 * mass * r * r;
    return "<BODY ID=\"" + id + "\" Mass=\"" + num(mass) + "\" MOI=\"" + num(moment) + " " +
           num(moment) + " " + num(moment) + " 0 0 0\" Position=\"World " + num(position.x()) +
           " " + num(position.y()) + " " + num(position.z()) +
           "\" Quaternion=\"World 1 0 0 0\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\" " +
           extra + "/>\n";
}

const std::string kTwoBalls = sphereBody("Ball", {0, 0, 1}) + sphereBody("Other", {1, 0, 1});

std::string hinge(const std::string &anchor, const std::string &extra = "")
{
    return "<JOINT ID=\"Knee\" Type=\"Hinge\" Body1ID=\"Ball\" Body2ID=\"Other\" HingeAnchor=\"World " +
           anchor + "\" HingeAxis=\"World 0 1 0\" " + extra + "/>\n";
}

const std::string kStops = "ParamLoStop=\"-1\" ParamHiStop=\"1\"";

std::string spring(const std::string &id, const std::string &origin)
{
    return "<MUSCLE ID=\"" + id +
           "\" Type=\"DampedSpring\" Strap=\"TwoPoint\" OriginBodyID=\"Ball\" Origin=\"Ball " +
           origin +
           "\" InsertionBodyID=\"Other\" Insertion=\"Other 0 0 0\" UnloadedLength=\"1\" "
           "SpringConstant=\"1000\" Area=\"0.0001\" Damping=\"1\"/>\n";
}

std::string sphereGeom(const std::string &id, const std::string &body, double radius)
{
    return "<GEOM ID=\"" + id + "\" Type=\"Sphere\" BodyID=\"" + body + "\" Position=\"" + body +
           " 0 0 0\" Quaternion=\"" + body + " 1 0 0 0\" Radius=\"" + num(radius) + "\"/>\n";
}

// The diagnostics of one check, with the model checked at the default limits.
std::vector<Diagnostic> found(const std::string &text, const std::string &check,
                              const PlausibilityLimits &limits = {},
                              const std::string &fileName = "test.xml")
{
    const ModelDescription d = parseModelText(text, fileName, ParseOptions());
    if (d.diagnostics.hasErrors()) {
        qWarning("%s", d.diagnostics.formatAll().c_str());
        return {Diagnostic{Severity::Error, {}, "", "", "", "the model has errors", check}};
    }
    DiagnosticList out;
    checkPlausibility(d, limits, PlausibilityInputs(), out);
    std::vector<Diagnostic> named;
    for (const Diagnostic &x : out.items())
        if (x.check == check)
            named.push_back(x);
    return named;
}

// The first number after `after` in a message.
double numberAfter(const std::string &message, const std::string &after)
{
    const auto at = message.find(after);
    if (at == std::string::npos)
        return NAN;
    return std::strtod(message.c_str() + at + after.size(), nullptr);
}

} // namespace

class TestPlausibility : public QObject {
    Q_OBJECT

private slots:
    void hingeWithoutStopsSwingsFreely()
    {
        auto d = found(model(kTwoBalls + hinge("0.5 0 1")), "hinge-no-stops");
        QCOMPARE(d.size(), size_t(1));
        QCOMPARE(d[0].severity, Severity::Warning);
        QCOMPARE(d[0].id, std::string("Knee"));
        QVERIFY(d[0].message.find("has no stops") != std::string::npos);
        QVERIFY(d[0].format().find("[hinge-no-stops]") != std::string::npos);
        // Stops within ±π of the start angle (here 0) are stops.
        QVERIFY(found(model(kTwoBalls + hinge("0.5 0 1", "ParamLoStop=\"-3.14\" ParamHiStop=\"3.14\"")),
                      "hinge-no-stops")
                    .empty());
        // A high stop of 3.15 rad is beyond π: ignored, so the hinge is free that way.
        d = found(model(kTwoBalls + hinge("0.5 0 1", "ParamLoStop=\"-1\" ParamHiStop=\"3.15\"")),
                  "hinge-no-stops");
        QCOMPARE(d.size(), size_t(1));
        QCOMPARE(numberAfter(d[0].message, "high stop beyond π ("), 3.15);
    }

    void densityOfTheInertiaEllipsoid()
    {
        // A sphere of radius 0.1 m with the mass and moments of 99 kg/m^3: the ellipsoid with
        // them is that sphere again, so the density found is 99.
        auto d = found(model(sphereBody("Ball", {0, 0, 1}, 0.1, 99)), "implausible-density");
        QCOMPARE(d.size(), size_t(1));
        QCOMPARE(d[0].attribute, std::string("MOI"));
        QVERIFY(std::abs(numberAfter(d[0].message, "a density of ") - 99) < 1e-6);
        QVERIFY(std::abs(numberAfter(d[0].message, "semi-axes ") - 0.1) < 1e-9);
        QVERIFY(found(model(sphereBody("Ball", {0, 0, 1}, 0.1, 101)), "implausible-density").empty());
        QVERIFY(found(model(sphereBody("Ball", {0, 0, 1}, 0.1, 19900)), "implausible-density")
                    .empty());
        d = found(model(sphereBody("Ball", {0, 0, 1}, 0.1, 20100)), "implausible-density");
        QCOMPARE(d.size(), size_t(1));
        QVERIFY(std::abs(numberAfter(d[0].message, "a density of ") - 20100) < 1e-6);
        // The range is an option.
        PlausibilityLimits limits;
        limits.minDensity = 50;
        QVERIFY(found(model(sphereBody("Ball", {0, 0, 1}, 0.1, 99)), "implausible-density", limits)
                    .empty());
    }

    void inertiaAgainstTheMesh()
    {
        // A closed cube of side 0.2 m: its moments per unit mass are s²/6 = 1/150 m² each.
        QTemporaryDir dir;
        QFile obj(dir.filePath("cube.obj"));
        QVERIFY(obj.open(QIODevice::WriteOnly));
        obj.write("v -0.1 -0.1 -0.1\nv 0.1 -0.1 -0.1\nv 0.1 0.1 -0.1\nv -0.1 0.1 -0.1\n"
                  "v -0.1 -0.1 0.1\nv 0.1 -0.1 0.1\nv 0.1 0.1 0.1\nv -0.1 0.1 0.1\n"
                  "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                  "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
        obj.close();
        const std::string file = dir.filePath("model.xml").toStdString();
        auto body = [](double factor) {
            const double moment = factor / 150.0; // for 1 kg
            return "<BODY ID=\"Ball\" Mass=\"1\" MOI=\"" + num(moment) + " " + num(moment) + " " +
                   num(moment) +
                   " 0 0 0\" Position=\"World 0 0 1\" Quaternion=\"World 1 0 0 0\" "
                   "LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\" GraphicFile=\"cube.obj\"/>\n";
        };
        QVERIFY(found(model(body(19)), "inertia-vs-mesh", {}, file).empty());
        QVERIFY(found(model(body(1.0 / 19)), "inertia-vs-mesh", {}, file).empty());
        auto d = found(model(body(21)), "inertia-vs-mesh", {}, file);
        QCOMPARE(d.size(), size_t(1));
        QVERIFY(std::abs(numberAfter(d[0].message, "by a factor of ") - 21) < 1e-6);
        QVERIFY(std::abs(numberAfter(d[0].message, "at uniform density (") - 1.0 / 150) < 1e-9);
        d = found(model(body(1.0 / 21)), "inertia-vs-mesh", {}, file);
        QCOMPARE(d.size(), size_t(1));
        QVERIFY(std::abs(numberAfter(d[0].message, "by a factor of ") - 21) < 1e-6);
        // Without the mesh (not found) there is nothing to compare.
        QVERIFY(found(model(body(21)), "inertia-vs-mesh", {}, "elsewhere/model.xml").empty());
    }

    void anchorFarFromBothBodies()
    {
        // Each ball's extent is its inertia ellipsoid's box: ±0.1 m (the sphere), size 0.1 m.
        // The anchor at x = 0.5 is 0.4 m from each box: 4 sizes.
        auto d = found(model(kTwoBalls + hinge("0.5 0 1", kStops)), "anchor-far");
        QCOMPARE(d.size(), size_t(1));
        QVERIFY2(std::abs(numberAfter(d[0].message, "is ") - 4) < 1e-9, d[0].message.c_str());
        QVERIFY(std::abs(numberAfter(d[0].message, "times the size of Ball from its inertia "
                                                   "ellipsoid and ") -
                         4) < 1e-9);
        // At x = 0.19 it is 0.09 m from Ball's box (0.9 sizes): near one body is enough.
        QVERIFY(found(model(kTwoBalls + hinge("0.19 0 1", kStops)), "anchor-far").empty());
        // 0.11 m above Ball and 1 m from Other: far from both.
        d = found(model(kTwoBalls + hinge("0 0 1.21", kStops)), "anchor-far");
        QCOMPARE(d.size(), size_t(1));
        QVERIFY(std::abs(numberAfter(d[0].message, "is ") - 1.1) < 1e-9);
    }

    void attachmentFarFromItsBody()
    {
        const std::string driven = "<DRIVER ID=\"D\" Type=\"Fixed\" Target=\"M\" Value=\"0.5\"/>\n";
        auto d = found(model(kTwoBalls + spring("M", "0.21 0 0") + driven), "attachment-far");
        QCOMPARE(d.size(), size_t(1));
        QCOMPARE(d[0].element, std::string("MUSCLE"));
        QVERIFY(d[0].message.find("the origin 0.21 0 1") != std::string::npos);
        QVERIFY(std::abs(numberAfter(d[0].message, "is ") - 1.1) < 1e-9);
        QVERIFY(found(model(kTwoBalls + spring("M", "0.19 0 0") + driven), "attachment-far")
                    .empty());
        // The distance is an option.
        PlausibilityLimits limits;
        limits.attachmentDistance = 1.2;
        QVERIFY(found(model(kTwoBalls + spring("M", "0.21 0 0") + driven), "attachment-far", limits)
                    .empty());
    }

    void bodyOutsideItsBounds()
    {
        const std::string bounds =
            "PositionLowBound=\"-1 -1 0.5\" PositionHighBound=\"1 1 2\"";
        auto d = found(model(sphereBody("Ball", {0, 0, 0.4}, 0.1, 1000, bounds)),
                       "outside-bounds");
        QCOMPARE(d.size(), size_t(1));
        QCOMPARE(d[0].attribute, std::string("PositionLowBound"));
        QVERIFY(std::abs(numberAfter(d[0].message, "z = ") - 0.4) < 1e-12);
        QVERIFY(d[0].message.find("outside its bounds 0.5 to 2") != std::string::npos);
        QVERIFY(found(model(sphereBody("Ball", {0, 0, 0.6}, 0.1, 1000, bounds)), "outside-bounds")
                    .empty());
    }

    void floorWithoutContacts()
    {
        const std::string floor = "<ENVIRONMENT Plane=\"0 0 1 0\"/>\n";
        auto d = found(model(floor + sphereBody("Ball", {0, 0, 1})), "no-contacts");
        QCOMPARE(d.size(), size_t(1));
        QCOMPARE(d[0].element, std::string("ENVIRONMENT"));
        QVERIFY(found(model(floor + sphereBody("Ball", {0, 0, 1}) + sphereGeom("Foot", "Ball", 0.1)),
                      "no-contacts")
                    .empty());
        // No gravity: nothing falls, so no contact is needed.
        QVERIFY(found(model(floor + sphereBody("Ball", {0, 0, 1}), globalElement("", "0 0 0")),
                      "no-contacts")
                    .empty());
    }

    void belowTheFloorAtTheStart()
    {
        const std::string floor = "<ENVIRONMENT Plane=\"0 0 1 0\"/>\n";
        // The centre of mass 0.01 m below the floor.
        auto d = found(model(floor + sphereBody("Ball", {0, 0, -0.01}) +
                             sphereGeom("Foot", "Ball", 0.001)),
                       "below-floor");
        QVERIFY(!d.empty());
        QCOMPARE(d[0].element, std::string("BODY"));
        QVERIFY(std::abs(numberAfter(d[0].message, "starts ") - 0.01) < 1e-12);
        // A sphere of radius 0.05 with its centre at 0.045 m is 0.005 m in: within 0.01 m.
        QVERIFY(found(model(floor + sphereBody("Ball", {0, 0, 0.045}) +
                            sphereGeom("Foot", "Ball", 0.05)),
                      "below-floor")
                    .empty());
        // At 0.035 m it is 0.015 m in.
        d = found(model(floor + sphereBody("Ball", {0, 0, 0.035}) + sphereGeom("Foot", "Ball", 0.05)),
                  "below-floor");
        QCOMPARE(d.size(), size_t(1));
        QCOMPARE(d[0].element, std::string("GEOM"));
        QVERIFY(std::abs(numberAfter(d[0].message, "starts ") - 0.015) < 1e-12);
    }

    void undrivenMusclesAreOneNote()
    {
        const std::string muscles = spring("A", "0 0 0") + spring("B", "0 0 0") +
                                    spring("C", "0 0 0") + spring("D", "0 0 0") +
                                    spring("E", "0 0 0");
        const std::string driveE = "<DRIVER ID=\"DE\" Type=\"Fixed\" Target=\"E\" Value=\"0.5\"/>\n";
        auto d = found(model(kTwoBalls + muscles + driveE), "undriven-muscles");
        QCOMPARE(d.size(), size_t(1));
        QCOMPARE(d[0].severity, Severity::Note);
        QVERIFY2(d[0].message.rfind("4 of the 5 muscles have no DRIVER", 0) == 0,
                 d[0].message.c_str());
        QVERIFY(d[0].message.find(": A, B, C and 1 more") != std::string::npos);
        QCOMPARE(d[0].id, std::string("A"));
        // Driven through a controller counts.
        const std::string all =
            "<CONTROLLER ID=\"Hold\" Type=\"PIDMuscleLength\" MuscleID=\"A\" NominalLength=\"1\" "
            "Kp=\"1\" Ki=\"0\" Kd=\"0\"/>\n"
            "<DRIVER ID=\"DA\" Type=\"Fixed\" Target=\"Hold\" Value=\"1\"/>\n";
        QVERIFY(found(model(kTwoBalls + spring("A", "0 0 0") + all), "undriven-muscles").empty());
        // --strict leaves it a note.
        DiagnosticList list;
        list.add(d[0]);
        list.promoteWarnings();
        QCOMPARE(list.noteCount(), 1);
    }

    void ignoreWarningsSilencesByName()
    {
        const std::string text = kTwoBalls + hinge("0.5 0 1") + spring("M", "0 0 0");
        QCOMPARE(found(model(text), "hinge-no-stops").size(), size_t(1));
        const std::string ignoring =
            "<?xml version=\"1.0\"?>\n<GAITSYMODE>\n<IOCONTROL OldStyleInputs=\"false\" "
            "IgnoreWarnings=\"hinge-no-stops, undriven-muscles\"/>\n" +
            globalElement() + text + "</GAITSYMODE>\n";
        QVERIFY(found(ignoring, "hinge-no-stops").empty());
        QVERIFY(found(ignoring, "undriven-muscles").empty());
        QCOMPARE(found(ignoring, "anchor-far").size(), size_t(1)); // not named: still there
        // The command line's names work the same way.
        const ModelDescription d = parse(model(text));
        PlausibilityInputs inputs;
        inputs.ignored = {"anchor-far"};
        DiagnosticList out;
        checkPlausibility(d, {}, inputs, out);
        for (const Diagnostic &x : out.items())
            QVERIFY(x.check != "anchor-far");
        // An unknown name is a located warning that lists the names.
        const ModelDescription bad = parse(
            "<?xml version=\"1.0\"?>\n<GAITSYMODE>\n<IOCONTROL IgnoreWarnings=\"hinge-no-stop\"/>\n" +
            globalElement() + kTwoBalls + "</GAITSYMODE>\n");
        QCOMPARE(bad.diagnostics.warningCount(), 1);
        QVERIFY(bad.diagnostics.items()[0].format().find(
                    "test.xml:3:12: warning: IOCONTROL attribute IgnoreWarnings: unknown warning "
                    "name \"hinge-no-stop\": expected some of hinge-no-stops") == 0);
    }

    void modelStateKeepsIgnoreWarnings()
    {
        QTemporaryDir dir;
        const std::string text =
            "<?xml version=\"1.0\"?>\n<GAITSYMODE>\n<IOCONTROL OldStyleInputs=\"false\" "
            "IgnoreWarnings=\"hinge-no-stops\"/>\n" +
            globalElement() + kTwoBalls + hinge("0.5 0 1") + "</GAITSYMODE>\n";
        auto sim = load(text);
        QVERIFY(sim);
        std::string message;
        const std::string path = dir.filePath("state.xml").toStdString();
        QVERIFY2(sim->writeModelState(path, ModelStateForm::World, false, message), message.c_str());
        const ModelDescription state = parseModelFile(path, ParseOptions());
        QVERIFY(!state.diagnostics.hasErrors());
        QCOMPARE(state.ignoredWarnings, std::vector<std::string>{"hinge-no-stops"});
    }
};

GAITSYM_REGISTER_TEST(TestPlausibility)

#include "tst_plausibility.moc"
