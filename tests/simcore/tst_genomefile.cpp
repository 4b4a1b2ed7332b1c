// SPDX-License-Identifier: GPL-3.0-or-later
// Genome files (GaitSym's GA format) and population files (batch/GenomeFile.h): what is read,
// values used as given, type -2's fifth number with its warning, and located errors for
// malformed files.
#include "TestRegistry.h"

#include "batch/GenomeFile.h"

#include <QFile>
#include <QTemporaryDir>

#include <vector>

using namespace gaitsym;

namespace {

bool has(const DiagnosticList &d, const std::string &text)
{
    return d.formatAll().find(text) != std::string::npos;
}

} // namespace

class TestGenomeFile : public QObject {
    Q_OBJECT

private slots:
    void readsTheGaFormatWithValuesAsGiven()
    {
        // As AsynchronousGA writes it: type, count, one gene a line, then its fitness line.
        DiagnosticList d;
        const auto g = readGenomeText("-1\n3\n0.5\t0\t1\t0.1\n-7\t0\t1\t0.1\n2e3 0 1 0.1\n"
                                      "1.5\t0\t0\t0\t0\n",
                                      "genome.txt", d);
        QVERIFY2(g, d.formatAll().c_str());
        QVERIFY(d.items().empty());
        QCOMPARE(g->type, -1);
        // -7 and 2000 are outside [0, 1] and are used as given, as in GaitSym 2014.
        QCOMPARE(g->values, (std::vector<double>{0.5, -7, 2000}));
        QCOMPARE(g->lowBounds, (std::vector<double>{0, 0, 0}));
        QCOMPARE(g->highBounds, (std::vector<double>{1, 1, 1}));
        QCOMPARE(g->standardDeviations, (std::vector<double>{0.1, 0.1, 0.1}));
        QVERIFY(g->circular.empty());
    }

    void numbersAreReadBitForBit()
    {
        DiagnosticList d;
        const auto g = readGenomeText("-1 2 0.10000000000000001 0 1 0 "
                                      "3.3333333333333331e-01 0 1 0",
                                      "g", d);
        QVERIFY(g);
        QCOMPARE(g->values[0], 0.1);
        QCOMPARE(g->values[1], 1.0 / 3);
    }

    void typeMinusTwoReadsTheCircularFlagWithAWarning()
    {
        DiagnosticList d;
        const auto g = readGenomeText("-2\n2\n1 0 2 0.1 1\n3 0 4 0.1 0\n", "genome.txt", d);
        QVERIFY2(g, d.formatAll().c_str());
        QCOMPARE(g->values, (std::vector<double>{1, 3}));
        QCOMPARE(g->circular, (std::vector<bool>{true, false}));
        QCOMPARE(d.warningCount(), 1);
        QVERIFY(!d.hasErrors());
        QVERIFY2(has(d, "genome.txt:1:1: warning: genome type -2"), d.formatAll().c_str());
        QVERIFY(has(d, "GaitSym 2014's gaitsym -m read four numbers a gene"));
    }

    void writtenGenomesReadBackBitForBit()
    {
        // An optimiser's genome: new values with the start file's type, bounds, deviations and
        // (type -2) circular flags, read back as the same doubles.
        for (const char *start :
             {"-1\n2\n1 0 5 0.5\n1 -1 1 0.25\n", "-2\n2\n1 0 5 0.5 1\n1 -1 1 0.25 0\n"}) {
            DiagnosticList d;
            const auto like = readGenomeText(start, "start.txt", d);
            QVERIFY(like);
            const std::vector<double> values = {1.0 / 3, -0.1 - 1e-17};
            const std::string text = genomeFileText(*like, values);
            const auto back = readGenomeText(text, "best.txt", d);
            QVERIFY2(back, text.c_str());
            QCOMPARE(back->type, like->type);
            QCOMPARE(back->values, values);
            QCOMPARE(back->lowBounds, like->lowBounds);
            QCOMPARE(back->highBounds, like->highBounds);
            QCOMPARE(back->standardDeviations, like->standardDeviations);
            QCOMPARE(back->circular, like->circular);
        }
    }

    void zeroGenesIsAGenome()
    {
        DiagnosticList d;
        const auto g = readGenomeText("-1 0\n", "g", d);
        QVERIFY(g);
        QVERIFY(g->values.empty());
    }

    void malformedGenomeFilesAreLocatedErrors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("empty") << ""
                               << "g.txt:1:1: error: the genome file is empty";
        QTest::newRow("type not a number") << "abc 1\n"
                                           << "g.txt:1:1: error: expected the genome type";
        QTest::newRow("type not whole") << "-1.5 1"
                                        << "g.txt:1:1: error: expected the genome type";
        QTest::newRow("no count") << "-1\n"
                                  << "g.txt:2:1: error: the file ends after the genome "
                                     "type";
        QTest::newRow("count not a number") << "-1\n  x\n"
                                            << "g.txt:2:3: error: expected the gene count";
        QTest::newRow("negative count") << "-1 -3"
                                        << "g.txt:1:4: error: expected the gene count";
        QTest::newRow("ends in a gene")
            << "-1\n2\n1 0 1 0.1\n2 0\n"
            << "g.txt:5:1: error: the file ends in gene g(1) of 2: expected its high bound";
        QTest::newRow("huge count") << "-1 999999999999\n1 0 1 0\n"
                                    << "the file ends in gene g(1) of 999999999999";
        QTest::newRow("bad standard deviation")
            << "-1\n2\n1 0 1 0.1\n2 0 1 zz\n"
            << "g.txt:4:7: error: gene g(1): expected its mutation standard deviation (a "
               "number), found \"zz\"";
        QTest::newRow("value with junk") << "-1 1 1.5x 0 1 0"
                                         << "g.txt:1:6: error: gene g(0): expected its value";
        QTest::newRow("type -2 reads five")
            << "-2 2 1 0 1 0.1 1 2 0 1 0.1"
            << "the file ends in gene g(1) of 2: expected its circular-mutation flag";
    }

    void malformedGenomeFilesAreLocatedErrors()
    {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        DiagnosticList d;
        QVERIFY(!readGenomeText(text.toStdString(), "g.txt", d));
        QVERIFY2(has(d, expected.toStdString()), d.formatAll().c_str());
    }

    void genomeFilesAreReadFromDisk()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("genome.txt");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("-1\n1\n0.25 0 1 0.1\n");
        f.close();
        DiagnosticList d;
        const auto g = readGenomeFile(path.toStdString(), d);
        QVERIFY(g);
        QCOMPARE(g->values, std::vector<double>{0.25});
        DiagnosticList missing;
        QVERIFY(!readGenomeFile(dir.filePath("none.txt").toStdString(), missing));
        QVERIFY(has(missing, "cannot open the genome file: it does not exist"));
        DiagnosticList tooBig;
        QVERIFY(!readGenomeFile(path.toStdString(), tooBig, 4));
        QVERIFY(has(tooBig, "over the limit"));
    }

    void readsPopulationFiles()
    {
        DiagnosticList d;
        const auto rows = readPopulationText("# a comment\n1\t2\t3\n\n4, 5, 6\n7 8 9 # three "
                                             "genes\n  1e-3,2,3\r\n   \n# end\n10\t,\t11",
                                             "p.tsv", d);
        QVERIFY2(rows, d.formatAll().c_str());
        QCOMPARE(rows->size(), size_t(5));
        const std::vector<std::vector<double>> genes = {
            {1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {1e-3, 2, 3}, {10, 11}};
        const std::vector<int> lines = {2, 4, 5, 6, 9};
        for (size_t i = 0; i < rows->size(); ++i) {
            QCOMPARE((*rows)[i].row, int(i) + 1);
            QCOMPARE((*rows)[i].line, lines[i]);
            QCOMPARE((*rows)[i].genes, genes[i]);
        }
    }

    void anEmptyPopulationHasNoRows()
    {
        DiagnosticList d;
        const auto rows = readPopulationText("# nothing\n\n", "p", d);
        QVERIFY(rows);
        QVERIFY(rows->empty());
    }

    void malformedPopulationFilesAreLocatedErrors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("header") << "a\tb\tc\n1 2 3\n"
                                << "p.tsv:1:1: error: gene 1: expected a number, found \"a\" (a "
                                   "population file has no header line";
        QTest::newRow("two commas") << "1 2\n1,,2\n"
                                    << "p.tsv:2:3: error: an empty gene between "
                                       "two commas";
        QTest::newRow("leading comma") << ",1"
                                       << "p.tsv:1:1: error: a comma before the first gene";
        QTest::newRow("trailing comma") << "1,2,\n"
                                        << "p.tsv:1:5: error: a comma after the last "
                                           "gene";
        QTest::newRow("not a number") << "1 x 3"
                                      << "p.tsv:1:3: error: gene 2: expected a number, "
                                         "found \"x\"";
    }

    void malformedPopulationFilesAreLocatedErrors()
    {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        DiagnosticList d;
        QVERIFY(!readPopulationText(text.toStdString(), "p.tsv", d));
        QVERIFY2(has(d, expected.toStdString()), d.formatAll().c_str());
    }

    void manyBadLinesAreCountedNotAllListed()
    {
        std::string text;
        for (int i = 0; i < 30; ++i)
            text += "1 x\n";
        DiagnosticList d;
        QVERIFY(!readPopulationText(text, "p", d));
        QCOMPARE(d.errorCount(), 21);
        QVERIFY(has(d, "10 more error(s) not listed"));
    }
};

GAITSYM_REGISTER_TEST(TestGenomeFile)
#include "tst_genomefile.moc"
