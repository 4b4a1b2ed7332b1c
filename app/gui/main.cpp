// SPDX-License-Identifier: GPL-3.0-or-later
// gaitsym-gui: the desktop application. `gaitsym-gui [FILE]` opens FILE (the bundled example
// when none is given). For scripts and tests: --run-steps N, --screenshot FILE.png (after
// the steps) and --quit.
#include "MainWindow.h"

#include "io/InstallLayout.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDirIterator>
#include <QIcon>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>

namespace {

struct Options {
    QCommandLineOption runSteps{"run-steps", "run N steps after opening", "N"};
    QCommandLineOption screenshot{"screenshot", "after the steps, save the window as PNG", "FILE"};
    QCommandLineOption quit{"quit", "quit when the steps and the screenshot are done"};
};

void describe(QCommandLineParser &parser, const Options &options)
{
    parser.setApplicationDescription("GaitSym: build, run and watch gait models");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("file", "the model to open (default: the bundled example)");
    parser.addOptions({options.runSteps, options.screenshot, options.quit});
}

void nameTheApplication()
{
    QCoreApplication::setOrganizationName("GaitSym");
    QCoreApplication::setApplicationName("gaitsym-gui");
    QCoreApplication::setApplicationVersion(GAITSYM_VERSION);
}

// The application's icon at every size compiled in (packaging/icons), for the window and the
// task bar; the desktop's own menu finds the installed icons by GAITSYM_DESKTOP_ID.
QIcon applicationIcon()
{
    QIcon icon;
    QDirIterator it(":/icons", {"*.png"}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        icon.addFile(it.next());
    return icon;
}

} // namespace

int main(int argc, char **argv)
{
    // --help and --version need no display: they are answered before the window system is
    // opened (QCommandLineParser prints them and exits).
    for (int i = 1; i < argc; ++i) {
        const QByteArray arg(argv[i]);
        if (arg == "-h" || arg == "--help" || arg == "-?" || arg == "--help-all" || arg == "-v" ||
            arg == "--version") {
            QCoreApplication core(argc, argv);
            nameTheApplication();
            QCommandLineParser parser;
            Options options;
            describe(parser, options);
            parser.process(core);
            return 0;
        }
    }

    gaitsym::gui::setDefaultSurfaceFormat();

    QApplication app(argc, argv);
    nameTheApplication();
    QGuiApplication::setDesktopFileName(GAITSYM_DESKTOP_ID);
    QApplication::setWindowIcon(applicationIcon());
    gaitsym::gui::registerMetaTypes();

    QCommandLineParser parser;
    Options options;
    describe(parser, options);
    parser.process(app);
    const QCommandLineOption &runSteps = options.runSteps, &screenshot = options.screenshot,
                             &quit = options.quit;

    QString file = parser.positionalArguments().value(0);
    if (file.isEmpty())
        file = QString::fromStdString(gaitsym::dataFilePath("examples/walker/hopper.xml"));
    const long long steps = parser.value(runSteps).toLongLong();
    const QString shot = parser.value(screenshot);
    const bool quitAfter = parser.isSet(quit);

    gaitsym::gui::MainWindow window;
    window.show();
    int status = 0;
    auto finish = [&] {
        if (!shot.isEmpty()) {
            QApplication::processEvents();
            if (!window.grab().save(shot, "PNG")) {
                std::fprintf(stderr, "gaitsym-gui: cannot write the screenshot %s\n",
                             qPrintable(shot));
                status = 1;
            }
        }
        if (quitAfter)
            QApplication::exit(status);
    };
    QObject::connect(&window, &gaitsym::gui::MainWindow::modelLoaded, &window, [&] {
        if (steps > 0)
            window.stepSimulation(steps);
        else
            QTimer::singleShot(200, &window, finish);
    });
    QObject::connect(&window, &gaitsym::gui::MainWindow::modelFailed, &window, [&] {
        status = 1;
        if (quitAfter)
            QTimer::singleShot(0, &window, finish);
    });
    QObject::connect(&window, &gaitsym::gui::MainWindow::frameShown, &window, [&] {
        static bool done = false;
        if (steps > 0 && !done && window.lastStatus().steps >= steps) {
            done = true;
            QTimer::singleShot(200, &window, finish);
        }
    });
    window.openFile(file);
    const int code = app.exec();
    return code != 0 ? code : status;
}
