// Runs the driver suites: scripted peers on ptys, and the simulated bench when it is built.
#include <QCoreApplication>
#include <QtTest>

int runScriptedDriverTests(int argc, char** argv);
#ifdef NORTHSEEK_HAVE_BENCH
int runBenchDriverTests(int argc, char** argv);
#endif

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    int status = runScriptedDriverTests(argc, argv);
#ifdef NORTHSEEK_HAVE_BENCH
    status |= runBenchDriverTests(argc, argv);
#endif
    return status;
}
