// SPDX-License-Identifier: GPL-3.0-or-later
// GaitSym 2014's expression language for genome templates (batch/Expression.h): its odd
// precedence (every operator below * and / at one level, left to right), unary minus before
// '^', the index rounding of g() and v(), every function and constant, and the errors.
#include "TestRegistry.h"

#include "batch/Expression.h"

#include <cmath>
#include <vector>

using namespace gaitsym;

namespace {

// The value of `text` for `genes`; NaN (and a test failure message) when it has none.
double value(const char *text, const std::vector<double> &genes = {})
{
    ExpressionError error;
    const auto e = Expression::parse(text, error);
    if (!e) {
        qWarning("%s: %s at %d", text, error.message.c_str(), error.offset);
        return NAN;
    }
    const auto v = e->evaluate(genes, error);
    if (!v) {
        qWarning("%s: %s at %d", text, error.message.c_str(), error.offset);
        return NAN;
    }
    return *v;
}

// The error of `text` (at parse or evaluation); an empty message when it has none.
ExpressionError failure(const char *text, const std::vector<double> &genes = {})
{
    ExpressionError error;
    const auto e = Expression::parse(text, error);
    if (!e)
        return error;
    if (e->evaluate(genes, error))
        return {};
    return error;
}

} // namespace

class TestExpression : public QObject {
    Q_OBJECT

private slots:
    void everythingBelowProductsIsOneLevelLeftToRight()
    {
        QCOMPARE(value("2>1+1"), 2.0); // (2 > 1) + 1
        QCOMPARE(value("1+1<2"), 0.0); // (1 + 1) < 2
        QCOMPARE(value("1<2+4"), 5.0);
        QCOMPARE(value("3-1-1"), 1.0);
        QCOMPARE(value("1=1&0"), 0.0);
        QCOMPARE(value("0|1=1"), 1.0);
        QCOMPARE(value("5-2<=3"), 1.0);
        QCOMPARE(value("2*3>=7"), 0.0);
    }

    void powerBindsTightestThenProducts()
    {
        QCOMPARE(value("1+2*3^2"), 19.0);
        QCOMPARE(value("2*3^2"), 18.0);
        QCOMPARE(value("2^3^2"), 64.0); // left to right
        QCOMPARE(value("8/2/2"), 2.0);
        QCOMPARE(value("8/2*2"), 8.0);
        QCOMPARE(value("2^0.5"), std::pow(2.0, 0.5));
    }

    void unaryMinusBindsBeforePower()
    {
        QCOMPARE(value("-3"), -3.0);
        QCOMPARE(value("-2^2"), 4.0); // GaitSym 2014 negates before '^'
        QCOMPARE(value("2^-1"), 0.5);
        QCOMPARE(value("3--2"), 5.0);
        QCOMPARE(value("3*-2"), -6.0);
        QCOMPARE(value("-(2+3)"), -5.0);
        QCOMPARE(value("+-2"), -2.0);
        QCOMPARE(value("-+2"), -2.0);
        QCOMPARE(value("++2"), 2.0);
        QCOMPARE(value("-g(0)", {1.5}), -1.5);
        QVERIFY(std::signbit(value("-0")));
        const ExpressionError twice = failure("--2");
        QVERIFY(twice.message.find("second unary '-'") != std::string::npos);
        QCOMPARE(twice.offset, 1);
        QVERIFY(!failure("-").message.empty());
    }

    void nestedParentheses()
    {
        QCOMPARE(value("((1+2)*(3+(4-1)))"), 18.0);
        QCOMPARE(value("(((2)))"), 2.0);
        QCOMPARE(value(" ( 2 > 1 ) + ( 1 + 1 ) "), 3.0);
        QCOMPARE(value("2*(3+1)^2"), 32.0);
        const ExpressionError open = failure("(1+2");
        QVERIFY(open.message.find("not closed") != std::string::npos);
        QCOMPARE(open.offset, 0);
        QCOMPARE(failure("1+2)").offset, 3);
        QVERIFY(!failure("()").message.empty());
    }

    void numbersAreReadAsStrtodReadsThem()
    {
        QCOMPARE(value("1e-3"), 1e-3);
        QCOMPARE(value(".5"), 0.5);
        QCOMPARE(value("2."), 2.0);
        QCOMPARE(value("0x10"), 16.0);
        QCOMPARE(value("1.5E+2"), 150.0);
        QCOMPARE(value("0.1"), 0.1);
        QVERIFY(!failure("1.2.3").message.empty());
        QVERIFY(!failure("2 3").message.empty());
        QVERIFY(!failure("2pi").message.empty());
    }

    void everyOperatorGivesGaitSym2014sValue()
    {
        QCOMPARE(value("7/2"), 3.5);
        QCOMPARE(value("1&2"), 1.0);
        QCOMPARE(value("0&1"), 0.0);
        QCOMPARE(value("0|0"), 0.0);
        QCOMPARE(value("0|-3"), 1.0);
        QCOMPARE(value("5!3"), 1.0); // '!' is "not equal"
        QCOMPARE(value("5!5"), 0.0);
        QCOMPARE(value("2=2"), 1.0);
        QCOMPARE(value("2=3"), 0.0);
        QCOMPARE(value("1<1"), 0.0);
        QCOMPARE(value("1<=1"), 1.0);
        QCOMPARE(value("2>2"), 0.0);
        QCOMPARE(value("2>=2"), 1.0);
        // "< =" is not "<=": the '=' must follow directly.
        QVERIFY(!failure("1< =1").message.empty());
        QVERIFY(!failure("!1").message.empty());
    }

    void everyFunctionAndConstant()
    {
        QCOMPARE(value("pi"), M_PI);
        QCOMPARE(value("x"), 0.0);
        QCOMPARE(value("y"), 1.0);
        QCOMPARE(value("z"), 2.0);
        QCOMPARE(value("sin(pi/6)"), std::sin(M_PI / 6));
        QCOMPARE(value("cos(1)"), std::cos(1.0));
        QCOMPARE(value("sin(0)"), 0.0);
        QCOMPARE(value("if(1, 2, 3)"), 2.0);
        QCOMPARE(value("if(0, 2, 3)"), 3.0);
        QCOMPARE(value("if(g(0) > 0.5, g(1), -g(1))", {0.7, 4}), 4.0);
        // Only the branch taken is evaluated, as in GaitSym 2014.
        QCOMPARE(value("if(1, 2, {1, 2, 3})"), 2.0);
        QCOMPARE(value("if(0, g(99), 5)", {1}), 5.0);
        QCOMPARE(value("g(0) + v(1)", {1.25, 2.5}), 3.75);
        QCOMPARE(value("g(z)", {1, 2, 3}), 3.0);
        QCOMPARE(value("sin(g(0))*2", {0.3}), std::sin(0.3) * 2);
        // A name's '(' must follow it directly; names are case-sensitive.
        QVERIFY(failure("sin (1)").message.find("directly") != std::string::npos);
        QVERIFY(failure("Pi").message.find("unknown name") != std::string::npos);
        QVERIFY(failure("tan(1)").message.find("unknown function") != std::string::npos);
        QVERIFY(failure("sin(1, 2)").message.find("one argument") != std::string::npos);
        QVERIFY(failure("if(1, 2)").message.find("three arguments") != std::string::npos);
        QVERIFY(failure("g()").message.find("empty argument") != std::string::npos);
    }

    void geneIndexRoundsAsGaitSym2014()
    {
        const std::vector<double> genes = {10, 20, 30};
        QCOMPARE(value("g(0.49)", genes), 10.0);
        QCOMPARE(value("g(0.5)", genes), 20.0);
        QCOMPARE(value("g(1.5)", genes), 30.0);
        QCOMPARE(value("g(2.4)", genes), 30.0);
        // (int)(i + 0.5) truncates towards zero: everything above -1.5 is gene 0.
        QCOMPARE(value("g(-0.6)", genes), 10.0);
        QCOMPARE(value("g(-1.4)", genes), 10.0);
        QVERIFY(!failure("g(-1.5)", genes).message.empty());
        QCOMPARE(value("v(1.2)", genes), 20.0);
    }

    void geneIndexOutOfRangeIsAnError()
    {
        const ExpressionError e = failure("1 + g(3)", {1, 2, 3});
        QVERIFY2(e.message.find("gene 3") != std::string::npos, e.message.c_str());
        QVERIFY2(e.message.find("3 genes, g(0) to g(2)") != std::string::npos, e.message.c_str());
        QCOMPARE(e.offset, 4);
        const ExpressionError rounded = failure("g(2.5)", {1, 2, 3});
        QVERIFY2(rounded.message.find("gene 3 (2.5 rounded") != std::string::npos,
                 rounded.message.c_str());
        QVERIFY(failure("v(0)").message.find("no genes") != std::string::npos);
        QVERIFY(!failure("g(1e300)", {1}).message.empty());
        QVERIFY(!failure("g(0/0)", {1}).message.empty());
    }

    void vectorsAndMatricesAreNotNumbers()
    {
        QVERIFY(failure("{1, 2, 3}").message.find("not a number") != std::string::npos);
        QVERIFY(failure("{1, 2, 3} * 2").message.find("not a number") != std::string::npos);
        QVERIFY(failure("RotMat(1, x)").message.find("not a number") != std::string::npos);
        QVERIFY(failure("2'").message.find("not a number") != std::string::npos);
        QVERIFY(failure("sin({1,2,3})").message.find("not a number") != std::string::npos);
    }

    void malformedExpressionsAreLocated()
    {
        QCOMPARE(failure("").message, std::string("the expression is empty"));
        QCOMPARE(failure("1 + * 2").offset, 4);
        QCOMPARE(failure("1 +").offset, 3);
        QCOMPARE(failure("*2").offset, 0);
        QCOMPARE(failure("1 # 2").offset, 2);
        QCOMPARE(failure("g(1,").offset, 4);
    }

    void constantIndicesGiveTheGenesNeeded()
    {
        ExpressionError error;
        QCOMPARE(Expression::parse("1", error)->constantGenesNeeded(), 0);
        QCOMPARE(Expression::parse("g(4) + g(g(0)) + v(1.6)", error)->constantGenesNeeded(), 5);
    }
};

GAITSYM_REGISTER_TEST(TestExpression)
#include "tst_expression.moc"
