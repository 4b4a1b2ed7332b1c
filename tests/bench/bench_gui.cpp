// SPDX-License-Identifier: GPL-3.0-or-later
// bench_gui: the desktop application's cost. Runs the bundled example to its end in the
// command line's loop and in gaitsym-gui's window (as fast as possible, drawing every Stride
// steps), and prints the viewport's frames per second and the share of wall time the GUI
// adds; then the real-time frame rate in the default look and in GaitSym 2014's flat one (no
// shadows, no sky), alternating in one run. Run under a display, e.g. xvfb-run. Prints
// figures; never fails on speed.
// Usage: bench_gui [model.xml] [--csv FILE]
#include "MainWindow.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QSurfaceFormat>
#include <QSysInfo>
#include <QTest>

#include <cstdio>

using namespace gaitsym;

int main(int argc, char **argv)
{
    gui::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("GaitSymBench");
    gui::registerMetaTypes();

    QString model = GAITSYM_RESOURCE_DIR "/examples/walker/hopper.xml";
    QString csv;
    for (int i = 1; i < argc; ++i) {
        if (QString(argv[i]) == "--csv" && i + 1 < argc)
            csv = argv[++i];
        else
            model = argv[i];
    }

    // The command line's loop.
    ModelDescription d = parseModelFile(model.toStdString(), ParseOptions());
    if (d.diagnostics.hasErrors()) {
        std::fprintf(stderr, "%s", d.diagnostics.formatAll().c_str());
        return 1;
    }
    QElapsedTimer clock;
    clock.start();
    Simulation sim(d, SimulationOptions());
    while (!sim.shouldQuit()) {
        sim.step();
        if (sim.testForCatastrophe())
            break;
    }
    const double cliSeconds = clock.nsecsElapsed() * 1e-9;
    const long long steps = sim.stepCount();

    // The window: open, run to the end, count the frames drawn.
    gui::MainWindow window;
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return 1;
    // The viewport at 814×573, the size of the earlier results, whatever the docks take.
    const QSize viewportSize(814, 573);
    window.resize(window.size() + viewportSize - window.viewport()->size());
    QTest::qWait(200);
    window.openFile(model);
    if (!QTest::qWaitFor([&] { return window.loadsCompleted() > 0; }, 60000))
        return 1;
    QTest::qWait(200);
    const int framesBefore = window.viewport()->framesDrawn();
    clock.restart();
    window.runSimulation();
    if (!QTest::qWaitFor([&] { return window.lastStatus().ended; }, 600000))
        return 1;
    const double guiSeconds = clock.nsecsElapsed() * 1e-9;
    const int frames = window.viewport()->framesDrawn() - framesBefore;
    const QSize size = window.viewport()->size();

    // Real time: the viewport's frame rate while simulated time keeps pace with the clock, in
    // the default look and in the flat one, two seconds at a time, twice each, alternating.
    const render::RenderStyle look = window.viewport()->style();
    render::RenderStyle flatLook = render::RenderStyle::gaitsym2014();
    window.setRealTime(true);
    double realTimeSeconds[2] = {0, 0};
    int realTimeFrames[2] = {0, 0};
    for (int round = 0; round < 4; ++round) {
        // Each round from the start of the run (the example lasts 3 simulated seconds).
        const int which = round % 2; // 0 the default look, 1 the flat one
        window.viewport()->style() = which == 0 ? look : flatLook;
        window.restartSimulation();
        QTest::qWait(300);
        window.runSimulation();
        QTest::qWait(200);
        const int before = window.viewport()->framesDrawn();
        clock.restart();
        QTest::qWait(2000);
        realTimeSeconds[which] += clock.nsecsElapsed() * 1e-9;
        realTimeFrames[which] += window.viewport()->framesDrawn() - before;
        window.pauseSimulation();
    }
    const double realTimeFps = realTimeFrames[0] / realTimeSeconds[0],
                 flatRealTimeFps = realTimeFrames[1] / realTimeSeconds[1];

    std::printf("%s: %lld steps\n", qPrintable(model), steps);
    std::printf("real time: %.1f viewport frames/s (flat look %.1f: %.2fx)\n", realTimeFps,
                flatRealTimeFps, realTimeFps / flatRealTimeFps);
    std::printf("command-line loop   %.3f s\n", cliSeconds);
    std::printf("gaitsym-gui         %.3f s, %d viewport frames (%dx%d): %.1f frames/s\n",
                guiSeconds, frames, size.width(), size.height(), frames / guiSeconds);
    std::printf("wall time the GUI adds: %.1f%%\n", 100 * (guiSeconds - cliSeconds) / guiSeconds);
    if (!csv.isEmpty()) {
        QFile f(csv);
        if (!f.open(QIODevice::WriteOnly))
            return 1;
        f.write(
            QString(
                "# %1, %2, %3\nmodel,steps,cli_s,gui_s,viewport_frames,viewport_fps,"
                "viewport_w,viewport_h,gui_share,realtime_fps,realtime_fps_flat,realtime_ratio\n"
                "%4,%5,%6,%7,%8,%9,%10,%11,%12,%13,%14,%15\n")
                .arg(QSysInfo::prettyProductName(), QSysInfo::currentCpuArchitecture(),
                     window.viewport()->glDescription())
                .arg(QFileInfo(model).fileName())
                .arg(steps)
                .arg(cliSeconds, 0, 'f', 3)
                .arg(guiSeconds, 0, 'f', 3)
                .arg(frames)
                .arg(frames / guiSeconds, 0, 'f', 1)
                .arg(size.width())
                .arg(size.height())
                .arg((guiSeconds - cliSeconds) / guiSeconds, 0, 'f', 4)
                .arg(realTimeFps, 0, 'f', 1)
                .arg(flatRealTimeFps, 0, 'f', 1)
                .arg(realTimeFps / flatRealTimeFps, 0, 'f', 3)
                .toUtf8());
    }
    return 0;
}
