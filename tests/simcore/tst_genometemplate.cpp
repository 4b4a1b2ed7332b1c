// SPDX-License-Identifier: GPL-3.0-or-later
// Genome templates (batch/GenomeTemplate.h): [[expression]] anywhere in the text, replaced by
// %.17e of its value; a missing ]], an expression that cannot be read or evaluated, and the
// model's own diagnostics are located in the template.
#include "TestModels.h"
#include "TestRegistry.h"

#include "batch/GenomeTemplate.h"

#include <algorithm>
#include <cstdio>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

std::string e17(double v)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17e", v);
    return buffer;
}

bool has(const DiagnosticList &d, const std::string &text)
{
    return d.formatAll().find(text) != std::string::npos;
}

const char *kBall =
    R"xml(<BODY ID="Ball" Mass="[[g(0)]]" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 [[ g(1) +
 1 ]]" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0" Bogus="1"/>
)xml";

} // namespace

class TestGenomeTemplate : public QObject {
    Q_OBJECT

private slots:
    void placeholdersAreReplacedByPercent17e()
    {
        DiagnosticList d;
        const auto t = GenomeTemplate::fromText("a[[1/3]]b[[ g(0) ]]c[[-g(1)*2]]", "t.xml", d);
        QVERIFY(t.usable());
        QCOMPARE(t.placeholderCount(), size_t(3));
        const auto s = t.substitute(std::vector<double>{2.5, 1e-300}, d);
        QVERIFY2(s, d.formatAll().c_str());
        QCOMPARE(s->text, "a" + e17(1.0 / 3) + "b" + e17(2.5) + "c" + e17(-1e-300 * 2));
        QCOMPARE(e17(2.5), std::string("2.50000000000000000e+00"));
    }

    void oneScanServesManyGenomes()
    {
        DiagnosticList d;
        const auto t = GenomeTemplate::fromText("<X A=\"[[g(0)]]\" B=\"[[g(0)+g(1)]]\"/>", "t", d);
        for (double a : {0.0, -1.5, 3.25, 1e10}) {
            const auto s = t.substitute(std::vector<double>{a, 1}, d);
            QVERIFY(s);
            QCOMPARE(s->text, "<X A=\"" + e17(a) + "\" B=\"" + e17(a + 1) + "\"/>");
        }
        QVERIFY(!d.hasErrors());
    }

    void textWithoutPlaceholdersIsKept()
    {
        DiagnosticList d;
        const std::string text = "<GAITSYMODE> [ [ ] ] ]] </GAITSYMODE>";
        const auto t = GenomeTemplate::fromText(text, "t", d);
        QCOMPARE(t.placeholderCount(), size_t(0));
        QCOMPARE(t.substitute({}, d)->text, text);
    }

    void theFirstClosingBracketsEndAPlaceholder()
    {
        // As GaitSym 2014's strstr search: "]]" ends it, whatever is inside.
        DiagnosticList d;
        const auto t = GenomeTemplate::fromText("[[1]]]]", "t", d);
        QVERIFY(t.usable());
        QCOMPARE(t.substitute({}, d)->text, e17(1) + "]]");
    }

    void aMissingClosingBracketIsALocatedError()
    {
        DiagnosticList d;
        const auto t = GenomeTemplate::fromText("<A>\n  <B x=\"[[g(0)\"/>\n</A>\n", "t.xml", d);
        QVERIFY(!t.usable());
        QVERIFY2(has(d, "t.xml:2:9: error: this [[ has no ]] after it"), d.formatAll().c_str());
        QVERIFY(!t.substitute(std::vector<double>{1}, d));
    }

    void anExpressionThatCannotBeReadIsALocatedError()
    {
        DiagnosticList d;
        const auto t =
            GenomeTemplate::fromText("line one\nab[[ 1 + * 2 ]] [[ 2 3 ]] [[ok]]", "t.xml", d);
        QVERIFY(!t.usable());
        QVERIFY2(has(d, "t.xml:2:10: error: [[ 1 + * 2 ]]: expected a number, a name or '('"),
                 d.formatAll().c_str());
        // Every placeholder is read: the second one's error is listed too.
        QVERIFY2(has(d, "t.xml:2:22: error: [[ 2 3 ]]: expected an operator"),
                 d.formatAll().c_str());
    }

    void anIndexOutOfRangeIsALocatedError()
    {
        DiagnosticList scan;
        const auto t = GenomeTemplate::fromText("<A>\n <B x=\"[[ 2 * g(2) ]]\"/>\n", "t.xml", scan);
        QVERIFY(t.usable());
        DiagnosticList d;
        QVERIFY(!t.substitute(std::vector<double>{1, 2}, d));
        QVERIFY2(has(d, "t.xml:2:15: error: [[ 2 * g(2) ]]: g(...) asks for gene 2, and the "
                        "genome has 2 genes, g(0) to g(1)"),
                 d.formatAll().c_str());
        DiagnosticList fine;
        QVERIFY(t.substitute(std::vector<double>{1, 2, 3}, fine));
        QCOMPARE(t.constantGenesNeeded(), 3);
    }

    void aValueThatIsNotANumberIsALocatedError()
    {
        // GaitSym 2014 printed "does not evaluate to number" and put 0 in its place.
        DiagnosticList scan;
        const auto t = GenomeTemplate::fromText("x=\"[[{1, 2, 3}]]\" y=\"[[foo]]\"", "t", scan);
        DiagnosticList d;
        QVERIFY(!t.substitute({}, d));
        QVERIFY2(has(d, "t:1:6: error: [[{1, 2, 3}]]: a vector ({...}) is not a number"),
                 d.formatAll().c_str());
        QVERIFY2(has(d, "t:1:24: error: [[foo]]: unknown name \"foo\""), d.formatAll().c_str());
    }

    void theModelsDiagnosticsAreLocatedInTheTemplate()
    {
        // Bogus is on line 7 of the template, after a placeholder with a line break in it:
        // on line 6, at another column, of the filled-in text.
        const std::string text = model(kBall);
        DiagnosticList d;
        const auto t = GenomeTemplate::fromText(text, "t.xml", d);
        QVERIFY(t.usable());
        const ModelDescription m = t.parseModel(std::vector<double>{2, 0.5}, ParseOptions());
        QVERIFY2(!m.diagnostics.hasErrors(), m.diagnostics.formatAll().c_str());
        QCOMPARE(m.bodies.size(), size_t(1));
        QCOMPARE(m.bodies[0].mass, 2.0);
        const size_t bogus = text.find("Bogus");
        const int line = int(std::count(text.begin(), text.begin() + long(bogus), '\n')) + 1;
        const int column = int(bogus - text.rfind('\n', bogus));
        const std::string where = "t.xml:" + std::to_string(line) + ":" + std::to_string(column);
        QVERIFY2(has(m.diagnostics, where + ": warning: BODY \"Ball\" attribute Bogus"),
                 (where + "\n" + m.diagnostics.formatAll()).c_str());
    }

    void aFailedSubstitutionGivesOnlyItsDiagnostics()
    {
        DiagnosticList d;
        const auto t = GenomeTemplate::fromText(model(kBall), "t.xml", d);
        const ModelDescription m = t.parseModel(std::vector<double>{2}, ParseOptions());
        QVERIFY(m.diagnostics.hasErrors());
        QVERIFY(m.bodies.empty());
        QVERIFY(has(m.diagnostics, "asks for gene 1"));
    }

    void aMissingTemplateFileIsAnError()
    {
        DiagnosticList d;
        const auto t = GenomeTemplate::readFile("/nonexistent/template.xml", ParseLimits(), d);
        QVERIFY(!t.usable());
        QVERIFY(has(d, "does not exist"));
    }
};

GAITSYM_REGISTER_TEST(TestGenomeTemplate)
#include "tst_genometemplate.moc"
