// northseek: the bench operator's window.
#include "app/gui/main_window.h"
#include "core/numeric_locale.h"
#include "core/version.h"
#include "widgets/i18n/language.h"
#include "widgets/plots/plot_widget.h"
#include "widgets/theme/theme.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QIcon>
#include <QSettings>
#include <QTimer>
#include <cstdio>
#include <sys/resource.h>

namespace {

// --help and --version answer without a display (over ssh, in scripts): they need no QApplication.
bool wantsOnlyText(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const QByteArray a(argv[i]);
        if (a == "-h" || a == "--help" || a == "--help-all" || a == "-?" || a == "-v" || a == "--version")
            return true;
    }
    return false;
}

// Without any display Qt aborts with a paragraph about platform plugins; say what to do instead.
bool haveDisplay() {
    return !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") ||
           !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
}

double peakResidentMb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0; // Linux: kB
}

// --open with --print-timings / --quit-when-drawn (issue 20: "opens the session and draws it within 15 s"):
// once the replay has streamed the whole record through the views and finished, every plot is replotted and
// the window rendered once, as the screen would show it; then the phases go to stderr, seconds since start.
void whenSessionDrawn(MainWindow& window, const QElapsedTimer& clock, double openedAtS, double readS,
                      bool print, bool quit, const QString& path) {
    QObject::connect(
        &window, &MainWindow::runFinished, &window,
        [&window, &clock, openedAtS, readS, print, quit, path] {
            const double streamedS = static_cast<double>(clock.nsecsElapsed()) / 1e9;
            QTimer::singleShot(0, &window, [&window, &clock, openedAtS, readS, streamedS, print, quit, path] {
                for (auto* plot : window.findChildren<northseek::widgets::PlotWidget*>())
                    plot->replotNow();
                (void)window.grab();
                const double drawnS = static_cast<double>(clock.nsecsElapsed()) / 1e9;
                if (print)
                    std::fprintf(
                        stderr,
                        "northseek: opened %s, drawn %.2f s after start (window %.2f s, read %.2f s, "
                        "replayed and analysed %.2f s, drawn %.2f s), peak %.0f MB resident\n",
                        qPrintable(path), drawnS, openedAtS, readS - openedAtS, streamedS - readS,
                        drawnS - streamedS, peakResidentMb());
                if (quit)
                    QApplication::exit(0);
            });
        },
        Qt::SingleShotConnection);
}

} // namespace

int main(int argc, char** argv) {
    QElapsedTimer sinceStart;
    sinceStart.start();
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("NorthSeek: find true north with a MEMS gyroscope on a motorized turntable."));
    parser.addHelpOption();
    const QCommandLineOption versionOpt({QStringLiteral("v"), QStringLiteral("version")},
                                        QStringLiteral("Show the version and git revision."));
    const QCommandLineOption simulateOpt(QStringLiteral("simulate"),
                                         QStringLiteral("Use the simulated bench."));
    const QCommandLineOption accelOpt(
        QStringLiteral("accel"), QStringLiteral("Run the simulated bench X times faster than real time."),
        QStringLiteral("X"), QStringLiteral("1"));
    const QCommandLineOption planOpt(QStringLiteral("plan"), QStringLiteral("Load the plan from FILE."),
                                     QStringLiteral("FILE"));
    const QCommandLineOption autostartOpt(QStringLiteral("autostart"),
                                          QStringLiteral("Start the plan at once."));
    const QCommandLineOption openOpt(QStringLiteral("open"),
                                     QStringLiteral("Open (replay) a recorded session."),
                                     QStringLiteral("SESSION"));
    const QCommandLineOption shotOpt(QStringLiteral("screenshot"),
                                     QStringLiteral("Save a PNG of the window to FILE."),
                                     QStringLiteral("FILE"));
    const QCommandLineOption shotAfterOpt(QStringLiteral("screenshot-after-s"),
                                          QStringLiteral("Take the screenshot after S seconds (default 2)."),
                                          QStringLiteral("S"), QStringLiteral("2"));
    const QCommandLineOption quitAfterShotOpt(QStringLiteral("quit-after-screenshot"),
                                              QStringLiteral("Quit once the screenshot is saved."));
    const QCommandLineOption langOpt(
        QStringLiteral("lang"),
        QStringLiteral("User-interface language (en, de, zh_CN); default: the system's."),
        QStringLiteral("CODE"));
    const QCommandLineOption themeOpt(QStringLiteral("theme"), QStringLiteral("system, light or dark."),
                                      QStringLiteral("NAME"));
    const QCommandLineOption timingsOpt(
        QStringLiteral("print-timings"),
        QStringLiteral("With --open: print on stderr when the whole session was drawn, how long reading, "
                       "replaying and drawing it took, and the peak memory."));
    const QCommandLineOption quitDrawnOpt(
        QStringLiteral("quit-when-drawn"),
        QStringLiteral("With --open: quit once the whole session is drawn."));
    parser.addOptions({versionOpt, simulateOpt, accelOpt, planOpt, autostartOpt, openOpt, shotOpt,
                       shotAfterOpt, quitAfterShotOpt, langOpt, themeOpt, timingsOpt, quitDrawnOpt});
    if (wantsOnlyText(argc, argv)) {
        QCoreApplication textOnly(argc, argv);
        parser.process(textOnly); // --help prints and exits here
        std::printf("%s\n", northseek::versionLine("northseek").c_str());
        return 0;
    }
    if (!haveDisplay()) {
        std::fprintf(stderr,
                     "northseek: no display (DISPLAY is not set): run it on a desktop, as `xvfb-run -a "
                     "northseek ...`, or with QT_QPA_PLATFORM=offscreen\n");
        return 1;
    }

    QApplication app(argc, argv);
    northseek::useCNumericLocale();
    QApplication::setApplicationName(QStringLiteral("NorthSeek"));
    QApplication::setOrganizationName(QStringLiteral("NorthSeek"));
    QApplication::setApplicationVersion(QString::fromLatin1(northseek::versionString()));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/northseek.svg")));
    parser.process(app);

    if (parser.isSet(versionOpt)) {
        std::printf("%s\n", northseek::versionLine("northseek").c_str());
        return 0;
    }

    QSettings settings;
    const QString lang = parser.isSet(langOpt) ? parser.value(langOpt)
                                               : settings.value(QStringLiteral("ui/language")).toString();
    // NorthSeek's and Qt's own translations (file dialogs, standard buttons), and the language's number
    // format for readouts and inputs ("Kurs 41,2°"); files and frames stay C (useCNumericLocale,
    // QString::number). Settings > Language switches it again while the window is open.
    QString langError;
    if (!northseek::widgets::setUiLanguage(lang, &langError)) {
        if (parser.isSet(langOpt)) {
            std::fprintf(stderr, "northseek: --lang: %s\n", qPrintable(langError));
            return 2;
        }
        northseek::widgets::setUiLanguage(QString()); // a stale setting: the system's language
    }

    const QString themeName = parser.isSet(themeOpt) ? parser.value(themeOpt)
                                                     : settings.value(QStringLiteral("ui/theme")).toString();
    northseek::widgets::applyTheme(app, northseek::widgets::themeFromString(themeName));
    // What the Settings menu ticks: the theme and language in use, also when given on the command line.
    app.setProperty("northseekTheme", themeName);
    app.setProperty("northseekLanguage", lang);

    MainWindow window;
    window.show();

    // Bad options get one clear line on stderr and exit code 2 (usage) or 3 (bad input), never a dialog.
    if (parser.isSet(simulateOpt))
        window.setSimulated(true);
    if (parser.isSet(accelOpt)) {
        bool ok = false;
        const double accel = parser.value(accelOpt).toDouble(&ok);
        if (!ok || !(accel > 0.0)) {
            std::fprintf(stderr, "northseek: --accel must be a number > 0 (got \"%s\")\n",
                         qPrintable(parser.value(accelOpt)));
            return 2;
        }
        window.setAccel(accel);
    }
    if (parser.isSet(planOpt)) {
        QString error;
        if (!window.loadPlan(parser.value(planOpt), &error)) {
            std::fprintf(stderr, "northseek: --plan %s: %s\n", qPrintable(parser.value(planOpt)),
                         qPrintable(error));
            return 3;
        }
    }
    if (parser.isSet(openOpt)) {
        QString error;
        const double openedAtS = static_cast<double>(sinceStart.nsecsElapsed()) / 1e9;
        if (!window.openSession(parser.value(openOpt), &error)) {
            std::fprintf(stderr, "northseek: --open %s: %s\n", qPrintable(parser.value(openOpt)),
                         qPrintable(error));
            return 3;
        }
        if (parser.isSet(timingsOpt) || parser.isSet(quitDrawnOpt))
            whenSessionDrawn(window, sinceStart, openedAtS,
                             static_cast<double>(sinceStart.nsecsElapsed()) / 1e9, parser.isSet(timingsOpt),
                             parser.isSet(quitDrawnOpt), parser.value(openOpt));
    } else if (parser.isSet(autostartOpt)) {
        QTimer::singleShot(0, &window, [&window] {
            QString error;
            if (!window.startRun(&error))
                std::fprintf(stderr, "northseek: --autostart: %s\n", qPrintable(error));
        });
    }

    if (parser.isSet(shotOpt)) {
        bool ok = false;
        const double after = parser.value(shotAfterOpt).toDouble(&ok);
        const QString file = parser.value(shotOpt);
        const bool quit = parser.isSet(quitAfterShotOpt);
        QTimer::singleShot(static_cast<int>((ok ? after : 2.0) * 1000.0), &window, [&window, file, quit] {
            const bool saved = window.saveScreenshot(file);
            std::fprintf(saved ? stdout : stderr, "northseek: %s %s\n",
                         saved ? "screenshot saved to" : "could not write", qPrintable(file));
            if (quit)
                QApplication::exit(saved ? 0 : 1);
        });
    }
    return QApplication::exec();
}
