// Run control: start, pause, resume and abort a run, replay a recorded session, re-analyse what was recorded,
// export the report and keep the operator's notes in session.json.
#include "app/gui/main_window.h"

#include "core/analysis/analysis.h"
#include "core/experiment/plan_analysis.h"
#include "core/live/live_view.h"
#include "core/recording/estimate_json.h"
#include "widgets/compass/bubble_level.h"
#include "widgets/compass/compass_dial.h"
#include "widgets/panels/device_panel.h"
#include "widgets/panels/plan_panel.h"
#include "widgets/plots/heading_convergence_plot.h"
#include "widgets/plots/rate_angle_plot.h"
#ifdef NORTHSEEK_HAVE_REPORT
#include "widgets/report/report.h"
#endif

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSaveFile>
#include <QStatusBar>

#include <limits>

using namespace northseek;
namespace xp = northseek::experiment;

void MainWindow::setSimulated(bool simulated) {
    devices_->setSimulated(simulated);
}
void MainWindow::setAccel(double accel) {
    devices_->setAccel(accel);
}

bool MainWindow::loadPlan(const QString& fileOrPreset, QString* error) {
    return plan_->loadPlanFile(fileOrPreset, error);
}

bool MainWindow::isRunning() const {
    return experiment_ && !experiment_->isFinished();
}

QString MainWindow::stateText() const {
    return live_->stateName();
}

bool MainWindow::startRun(QString* error) {
    auto fail = [&](const QString& m) {
        if (error)
            *error = m;
        logInfo(stream::EventKind::Error, m);
        return false;
    };
    if (isRunning())
        return fail(tr("A run is already going."));
    const auto plan = plan_->plan();
    if (!plan)
        return fail(tr("Plan: %1").arg(plan_->error()));
    if (const QString e = devices_->validate(); !e.isEmpty())
        return fail(e);
    // Connect before Start: nothing is created or moved for a device that has not said what it is.
    if (const QString e = devices_->startBlocker(); !e.isEmpty()) {
        devicesDock_->show();
        devicesDock_->raise();
        return fail(e);
    }
    const QString out = plan_->outputDir();
    if (out.isEmpty() || !QDir().mkpath(out))
        return fail(tr("Cannot create the session folder %1.").arg(out));

    if (replay_) {
        replay_->stop();
        live_->attach(nullptr);
        replay_.reset();
    }
    xp::ExperimentConfig cfg;
    cfg.plan = *plan;
    cfg.latitude_deg = plan_->latitudeDeg();
    cfg.outDir = out;
    cfg.notes = notes_->toPlainText();
    cfg.simulated = devices_->simulated();
    cfg.sim = devices_->simulatedSettings();
    cfg.devices = devices_->deviceSettings();
    cfg.sensor = devices_->sensorName(); // recorded with its noise model, which then weighs the dwells
    saveSettings();

    devices_->setSessionView(QJsonObject()); // today's settings again, editable
    plan_->setSessionPlan(std::nullopt, std::numeric_limits<double>::quiet_NaN());
    resetViews(*plan, cfg.latitude_deg, std::nullopt, false);
    if (live_->isStaticPlan())
        showAllanView(); // a static run is for the Allan deviation: give it the room
    else {
        angleDock_->show();
        angleDock_->raise(); // in front when the bottom row is tabs (small screen)
    }
    if (devices_->simulated())
        convergence_->setTrueHeading(cfg.sim.heading_deg);

    setManualAvailable(false); // the run opens the ports: manual control and consoles let go of them
    experiment_ = std::make_unique<xp::Experiment>(cfg);
    xp::Experiment* x = experiment_.get();
    live_->attach(x); // the stream, as for a replay
    connect(x, &xp::Experiment::deviceStateChanged, this,
            [this, x](const QString& device, io::DeviceState st, const QString& detail) {
                devices_->setDeviceState(device, st, detail);
                const QJsonObject dev = x->sessionJson().value(QLatin1String("devices")).toObject();
                const QString id = dev.value(device)
                                       .toObject()
                                       .value(QLatin1String("identity"))
                                       .toObject()
                                       .value(QLatin1String("text"))
                                       .toString();
                if (!id.isEmpty())
                    devices_->setIdentity(device, id);
            });
    QString err;
    if (!x->start(&err)) {
        live_->attach(nullptr);
        experiment_->disconnect(this);
        experiment_.reset();
        updateActions();
        return fail(err.isEmpty() ? tr("The run could not start.") : err);
    }
    sessionDir_ = x->sessionDir();
    writeDeviceLogInto(x);   // what was done to the devices by hand since the last run
    savedNotes_ = cfg.notes; // the session starts with them
    devicesDock_->raise();   // connection state, identities and frame counts matter while it runs
    setWindowTitle(
        tr("NorthSeek — %1%2").arg(plan->name, cfg.simulated ? tr(" (simulated bench)") : QString()));
    logInfo(stream::EventKind::Info, tr("Recording into %1").arg(sessionDir_));
    updateActions();
    return true;
}

void MainWindow::pauseRun() {
    if (isRunning())
        experiment_->pause();
}

void MainWindow::resumeRun() {
    if (isRunning())
        experiment_->resume();
}

void MainWindow::abortRun(bool confirm) {
    if (!isRunning()) {
        if (replay_)
            replay_->stop();
        return;
    }
    if (confirm &&
        QMessageBox::question(this, tr("Abort the run"),
                              tr("Abort the run? What was recorded so far stays in the session.")) !=
            QMessageBox::Yes)
        return;
    experiment_->abort(tr("aborted by the operator"));
}

bool MainWindow::openSession(const QString& path, QString* error) {
    if (isRunning()) {
        if (error)
            *error = tr("Finish or abort the run before opening a session.");
        return false;
    }
    auto replay = std::make_unique<xp::Replay>();
    QString err;
    if (!replay->open(path, std::numeric_limits<double>::quiet_NaN(), &err)) {
        if (error)
            *error = err.isEmpty() ? tr("Cannot open %1.").arg(path) : err;
        return false;
    }
    live_->attach(nullptr);
    experiment_.reset();
    replay_ = std::move(replay);
    resetViews(replay_->plan(), replay_->latitudeDeg(), replay_->sensorNoise(), true);
    if (live_->isStaticPlan())
        showAllanView();
    else {
        angleDock_->show();
        angleDock_->raise(); // in front when the bottom row is tabs (small screen)
    }
    sessionDir_ = QFileInfo(path).isDir() ? QFileInfo(path).absoluteFilePath() : QString();
    const QJsonObject sj = replay_->sessionJson();
    {
        const QSignalBlocker b(notes_);
        notes_->setPlainText(sj.value(QLatin1String("notes")).toString());
    }
    savedNotes_ = notes_->toPlainText();
    showSessionDevices(sj);
    // The plan it was recorded with (and its caveats), not today's: a replay is read as its own run.
    plan_->setSessionPlan(replay_->plan(), replay_->latitudeDeg());
    xp::Replay* r = replay_.get();
    live_->attach(r);
    setWindowTitle(tr("NorthSeek — %1 (replay)").arg(QFileInfo(path).fileName()));
    logInfo(stream::EventKind::Info, tr("Replaying %1 (%2 samples)").arg(path).arg(r->samples().size()));
    if (!sessionDir_.isEmpty())
        addRecent(sessionDir_);
    r->play(0.0);
    updateActions();
    return true;
}

void MainWindow::showSessionDevices(const QJsonObject& session) {
    // What the session was recorded with, not today's settings: the panel shows the recorded devices
    // read-only until a new run starts.
    devices_->setSessionView(session);
}

void MainWindow::reanalyze(const QString& method) {
    // The whole stream as recorded (the replay's or the run's record), through the one analysis path.
    const std::vector<Sample>& samples = live_->recordedSamples();
    if (samples.empty()) {
        statusBar()->showMessage(tr("Nothing to analyze: run a plan or open a session first."), 8000);
        return;
    }
    const double lat = plan_->latitudeDeg();
    // As `analyze` reads samples.csv: every phase, the analysis finds the dwells itself.
    const auto m = analysis::parseMethod(method.toStdString());
    const HeadingEstimate e =
        analysis::analyze(samples, xp::planAnalysisOptions(live_->plan(), lat, devices_->sensorNoise(),
                                                           m.value_or(analysis::Method::Default)))
            .first();
    if (!e.valid) {
        logInfo(stream::EventKind::Error,
                tr("Re-analysis (%1) failed: %2").arg(method, QString::fromStdString(e.error)));
        compass_->setEstimate(e);
        showNoHeading(QString::fromStdString(e.error));
        return;
    }
    if (noHeadingShown_)
        showWarning(QString()); // this method has a heading: the "no heading" banner was another's
    lastEstimate_ = e;
    compass_->setEstimate(e);
    level_->setTilt(e.tilt);
    rateAngle_->setEstimate(e);
    logInfo(stream::EventKind::Estimate, tr("Re-analysis (%1, latitude %2°): heading %3° ± %4° (1σ)")
                                             .arg(method)
                                             .arg(lat)
                                             .arg(e.heading_deg, 0, 'f', 3)
                                             .arg(e.sigma_deg, 0, 'f', 3));
}

void MainWindow::exportReport() {
#ifdef NORTHSEEK_HAVE_REPORT
    if (sessionDir_.isEmpty())
        return;
    const QString f = QFileDialog::getSaveFileName(this, tr("Export report"),
                                                   QDir(sessionDir_).filePath(QStringLiteral("report.pdf")),
                                                   tr("PDF (*.pdf);;HTML (*.html)"));
    if (f.isEmpty())
        return;
    northseek::report::ReportOptions o;
    (f.endsWith(QLatin1String(".html"), Qt::CaseInsensitive) ? o.htmlPath : o.pdfPath) = f;
    QString err;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const bool ok = northseek::report::writeReport(sessionDir_, o, &err);
    QApplication::restoreOverrideCursor();
    if (ok)
        statusBar()->showMessage(tr("Report written to %1").arg(f), 10000);
    else
        QMessageBox::warning(this, tr("Export report"), err);
#endif
}

void MainWindow::saveNotesToSession() {
    QString err;
    if (hasUnsavedNotes() && !saveNotes(&err))
        logInfo(stream::EventKind::Error, tr("Notes not saved: %1").arg(err));
}

bool MainWindow::hasUnsavedNotes() const {
    return notes_->toPlainText() != savedNotes_;
}

bool MainWindow::saveNotes(QString* error) {
    auto fail = [error](const QString& m) {
        if (error)
            *error = m;
        return false;
    };
    if (sessionDir_.isEmpty())
        return fail(tr("no session is open to keep them"));
    const QString path = QDir(sessionDir_).filePath(QStringLiteral("session.json"));
    QFile in(path);
    if (!in.open(QIODevice::ReadOnly))
        return fail(tr("cannot read %1").arg(path));
    QJsonObject o = QJsonDocument::fromJson(in.readAll()).object();
    in.close();
    if (o.isEmpty())
        return fail(tr("%1 is not a session file").arg(path));
    const QString text = notes_->toPlainText();
    if (o.value(QLatin1String("notes")).toString() != text) {
        o.insert(QStringLiteral("notes"), text);
        QSaveFile out(path); // atomic: a crash leaves the old file, never half of one
        if (!out.open(QIODevice::WriteOnly) || out.write(QJsonDocument(o).toJson()) < 0 || !out.commit())
            return fail(tr("cannot write %1").arg(path));
    }
    savedNotes_ = text;
    return true;
}

bool MainWindow::saveSensorFile(const QString& path, QString* error) {
    auto fail = [error](const QString& m) {
        if (error)
            *error = m;
        return false;
    };
    const allan::NoiseFit& fit = live_->allanFit();
    if (!fit.ok)
        return fail(tr("this run has no fitted noise model yet"));
    // Terms the fit could not resolve are 0 in the model (their upper limits are in the description): the
    // file states what was measured, not a guess.
    QStringList limits;
    const std::pair<allan::Term, const char*> terms[] = {
        {allan::AngleRandomWalk, "N"}, {allan::BiasInstability, "B"}, {allan::RateRandomWalk, "K"}};
    for (const auto& [term, symbol] : terms)
        if (!fit.resolved[term])
            limits << QString::fromLatin1(symbol);
    const QString from = sessionDir_.isEmpty() ? tr("this run") : QFileInfo(sessionDir_).fileName();
    QJsonObject o;
    o.insert(QStringLiteral("name"), QFileInfo(path).completeBaseName());
    o.insert(QStringLiteral("description"),
             tr("Noise model fitted to the Allan deviation of %1%2")
                 .arg(from, limits.isEmpty()
                                ? QString()
                                : tr(" (not resolved, 0 here: %1)").arg(limits.join(QStringLiteral(", ")))));
    const double hz = live_->tau0() > 0.0 ? 1.0 / live_->tau0() : 0.0;
    if (hz > 0.0 && hz <= 100000.0)
        o.insert(QStringLiteral("rate_hz"), hz);
    o.insert(QStringLiteral("noise"), recording::noiseModelToJson(fit.model));
    QSaveFile out(path);
    const QByteArray text = QJsonDocument(o).toJson();
    if (!out.open(QIODevice::WriteOnly) || out.write(text) != text.size() || !out.commit())
        return fail(tr("cannot write %1: %2").arg(path, out.errorString()));
    QString err;
    if (!devices_->addSensorFile(path, &err)) // read back by the sensor-file reader a run uses
        return fail(tr("%1 was written but does not load: %2").arg(path, err));
    statusBar()->showMessage(tr("Sensor file %1 saved and chosen for the gyro.").arg(path), 10000);
    return true;
}
