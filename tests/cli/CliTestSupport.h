// SPDX-License-Identifier: GPL-3.0-or-later
// CliTestSupport: running gaitsym as a script would, and reading what it prints, for the command
// line's test classes.
#pragma once

#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

#include <cmath>

namespace clitest {

struct Run {
    int exitCode = -1;
    bool crashed = false;
    QString out, err;
};

inline Run runGaitsym(const QStringList &arguments, const QString &workingDirectory = QString(),
                      int timeoutMs = 120000)
{
    QProcess p;
    if (!workingDirectory.isEmpty())
        p.setWorkingDirectory(workingDirectory);
    p.start(GAITSYM_BINARY, arguments);
    Run r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.crashed = true;
        return r;
    }
    r.crashed = p.exitStatus() != QProcess::NormalExit;
    r.exitCode = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

// The number of steps GaitSym 2014 takes to pass a time limit, adding the step to the time.
inline int stepsToPass(double limit, double h)
{
    double t = 0;
    int n = 0;
    while (!(t > limit)) {
        t += h;
        ++n;
    }
    return n;
}

// The end-of-run line (the last line starting "Simulation Time:"; a sanitizer runtime may print
// after it).
inline QString lastSummaryLine(const QString &err)
{
    const QStringList lines = err.split('\n', Qt::SkipEmptyParts);
    for (qsizetype i = lines.size() - 1; i >= 0; --i)
        if (lines[i].startsWith("Simulation Time:"))
            return lines[i];
    return QString();
}

inline double summaryValue(const QString &line, const QString &key)
{
    const QStringList f = line.split(' ', Qt::SkipEmptyParts);
    const qsizetype i = f.indexOf(key);
    return i >= 0 && i + 1 < f.size() ? f[i + 1].toDouble() : NAN;
}

// The time and the element of a numerical failure's end reason ("End: numerical failure at t =
// T in ELEMENT (...)"); the element is empty when the line has no such reason.
struct NumericalFailure {
    double time = NAN;
    QString element;
};

inline NumericalFailure numericalFailure(const QString &summaryLine)
{
    NumericalFailure f;
    const QString marker = "End: numerical failure at t = ";
    const qsizetype at = summaryLine.indexOf(marker);
    if (at < 0)
        return f;
    const QString rest = summaryLine.mid(at + marker.size());
    f.time = rest.section(' ', 0, 0).toDouble();
    const qsizetype in = rest.indexOf(" in ");
    const qsizetype open = rest.indexOf(" (", in);
    if (in >= 0 && open > in)
        f.element = rest.mid(in + 4, open - in - 4);
    return f;
}

inline const char *kModel = R"(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-3" ERP="0.2" CFM="1e-10"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false" BMR="2"
 TimeLimit="0.5" DistanceTravelledBodyID="Bob" FitnessType="DistanceTravelled" %GLOBAL%/>
<BODY ID="Bob" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="1 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Bob" Type="Slider" Body1ID="Bob" Body2ID="World" SliderAxis="World 1 0 0"/>
%EXTRA%
</GAITSYMODE>
)";

inline QString writeModel(const QTemporaryDir &dir, const QString &global = QString(),
                          const QString &extra = QString(), const QString &name = "model.xml")
{
    QString text = QString::fromUtf8(kModel);
    text.replace("%GLOBAL%", global).replace("%EXTRA%", extra);
    QFile f(dir.filePath(name));
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write the test model");
    f.write(text.toUtf8());
    return f.fileName();
}

// The shared objects a run maps, from the dynamic loader's own trace (LD_DEBUG=files).
inline QStringList loadedObjects(const QString &binary, const QStringList &arguments,
                                 const QString &workingDirectory)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("LD_DEBUG", "files");
    p.setProcessEnvironment(env);
    p.setWorkingDirectory(workingDirectory);
    p.start(binary, arguments);
    p.waitForFinished(120000);
    QStringList objects;
    static const QRegularExpression file("file=(\\S+)");
    for (const QString &line : QString::fromUtf8(p.readAllStandardError()).split('\n')) {
        const auto m = file.match(line);
        if (m.hasMatch())
            objects << QFileInfo(m.captured(1)).fileName();
    }
    return objects;
}

inline bool mapsAny(const QStringList &objects, const QStringList &prefixes,
                    QString *which = nullptr)
{
    for (const QString &o : objects)
        for (const QString &p : prefixes)
            if (o.startsWith(p)) {
                if (which)
                    *which = o;
                return true;
            }
    return false;
}

// mpirun (empty when OpenMPI's openmpi-bin is not installed), and gaitsym started by it with
// `ranks` ranks (as root, and with more ranks than cores).
inline QString mpirun()
{
    return QStandardPaths::findExecutable("mpirun");
}

inline Run runMpi(int ranks, const QStringList &arguments, const QString &dir)
{
    QProcess p;
    p.setWorkingDirectory(dir);
    // In the sanitizer build the ranks are checked by AddressSanitizer and UBSan but not for
    // leaks: OpenMPI leaves its own allocations at MPI_Finalize, from plugins it has already
    // unloaded when LeakSanitizer reports, so they cannot be told apart by library. The same
    // evaluation code is leak-checked in the worker-process runs.
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    if (environment.contains("ASAN_OPTIONS"))
        environment.insert("ASAN_OPTIONS", environment.value("ASAN_OPTIONS") + ":detect_leaks=0");
    p.setProcessEnvironment(environment);
    p.start(mpirun(), QStringList{"--allow-run-as-root", "--oversubscribe", "-np",
                                  QString::number(ranks), GAITSYM_BINARY} +
                          arguments);
    Run r;
    if (!p.waitForFinished(300000)) {
        p.kill();
        p.waitForFinished();
        r.crashed = true;
        return r;
    }
    r.exitCode = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

} // namespace clitest
