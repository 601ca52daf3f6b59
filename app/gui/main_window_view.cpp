// The window as a view of the live-view model (core/live): LiveView derives everything from the stream, and
// these slots only draw it into the plots, the compass, the log and the status bar.
#include "app/gui/main_window.h"
#include "app/gui/run_notice.h"

#include "core/analysis/noise_terms.h"
#include "core/io/devices.h"
#include "core/live/live_view.h"
#include "widgets/compass/bubble_level.h"
#include "widgets/compass/compass_dial.h"
#include "widgets/i18n/event_text.h"
#include "widgets/panels/device_panel.h"
#include "widgets/panels/plan_panel.h"
#include "widgets/panels/table_angle_readout.h"
#include "widgets/plots/allan_plot.h"
#include "widgets/plots/heading_convergence_plot.h"
#include "widgets/plots/rate_angle_plot.h"
#include "widgets/plots/rate_time_plot.h"

#include <QLabel>
#include <QLocale>
#include <QStatusBar>
#include <QTreeWidget>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace northseek;

namespace {
QString hms(double s) {
    if (!std::isfinite(s) || s < 0)
        return QStringLiteral("–");
    const long t = std::lround(s);
    return QStringLiteral("%1:%2:%3")
        .arg(t / 3600)
        .arg((t / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(t % 60, 2, 10, QLatin1Char('0'));
}
} // namespace

void MainWindow::bindLiveView() {
    using live::LiveView;
    connect(live_, &LiveView::samplesAdded, this,
            [this](const QVector<Sample>& batch, const std::vector<double>& filtered) {
                const auto n = static_cast<std::size_t>(batch.size());
                const std::vector<double>&fy = live_->lastFilteredY(), &fz = live_->lastFilteredZ();
                rateTime_->appendSamples(batch.constData(), n, filtered.data(),
                                         fy.empty() ? nullptr : fy.data(), fz.empty() ? nullptr : fz.data());
                rateAngle_->appendRawSamples(batch.constData(), n);
            });
    connect(live_, &LiveView::statsChanged, this, [this](const live::StreamStats& s) {
        rateLabel_->setText(tr("%1 Hz").arg(QLocale().toString(s.hz, 'f', 1)));
        droppedLabel_->setText(tr("dropped %1").arg(QLocale().toString(s.dropped)));
        devices_->setStreamStats(s.hz, s.samples, s.dropped, s.gaps);
    });
    connect(live_, &LiveView::allanChanged, this,
            [this](const allan::AllanCurve& c, const allan::NoiseFit& fit) {
                allan_->setCurve(c.tau, c.dev, c.ciLow, c.ciHigh);
                if (fit.ok)
                    allan_->setNoiseFit(fit); // each term as the CLI and the report state it
            });
    connect(live_, &LiveView::estimateChanged, this, [this](const HeadingEstimate& e, double elapsedS) {
        showEstimate(e);
        convergence_->appendEstimate(elapsedS, e);
    });
    connect(live_, &LiveView::eventAdded, this, &MainWindow::logEvent);
    connect(live_, &LiveView::eventsTrimmed, this, [this](int removed) {
        for (int i = 0; i < removed && log_->topLevelItemCount() > 0; ++i)
            delete log_->takeTopLevelItem(0);
    });
    connect(live_, &LiveView::stateChanged, this, &MainWindow::showState);
    connect(live_, &LiveView::progressChanged, this, &MainWindow::showProgress);
    connect(live_, &LiveView::finished, this, &MainWindow::onFinished);
}

void MainWindow::resetViews(const experiment::Plan& plan, double latitudeDeg,
                            const std::optional<NoiseModel>& noise, bool replay) {
    rateTime_->clear();
    rateAngle_->clear();
    allan_->clear();
    convergence_->clear();
    convergence_->setTrueHeading(std::numeric_limits<double>::quiet_NaN());
    compass_->clear();
    level_->clear();
    devices_->resetStatus();
    log_->clear();
    showWarning(QString());
    lastEstimate_ = HeadingEstimate{};
    live_->reset(plan, latitudeDeg, noise, replay);
    updatePrediction();
}

void MainWindow::showEstimate(const HeadingEstimate& e) {
    lastEstimate_ = e;
    compass_->setEstimate(e);
    level_->setTilt(e.tilt);
    rateAngle_->setEstimate(e);
}

void MainWindow::showProgress(int position, int count, double elapsedS, double remainingS) {
    positionLabel_->setText(count > 0 ? tr("position %1/%2").arg(std::min(position + 1, count)).arg(count)
                                      : tr("position –"));
    timeLabel_->setText(tr("elapsed %1 · remaining %2").arg(hms(elapsedS), hms(remainingS)));
    // A live rotation: where its table angles come from (replays and static plans show nothing).
    if (const auto st =
            experiment_ ? experiment_->tableAngleStatus() : experiment::Experiment::TableAngleStatus{};
        st.rotation)
        angleReadout_->showStatus(st.source, st.measuredShare, st.fittedShare, st.readings, st.latencyS);
    else
        angleReadout_->clearStatus();
}

QString MainWindow::stateDisplayName(const QString& state) {
    static const char* const names[][2] = {{"idle", QT_TR_NOOP("idle")},
                                           {"connecting", QT_TR_NOOP("connecting")},
                                           {"warm-up", QT_TR_NOOP("warm-up")},
                                           {"moving", QT_TR_NOOP("moving")},
                                           {"settling", QT_TR_NOOP("settling")},
                                           {"dwelling", QT_TR_NOOP("dwelling")},
                                           {"computing", QT_TR_NOOP("computing")},
                                           {"done", QT_TR_NOOP("done")},
                                           {"paused", QT_TR_NOOP("paused")},
                                           {"failed", QT_TR_NOOP("failed")},
                                           {"aborted", QT_TR_NOOP("aborted")},
                                           {"replay", QT_TR_NOOP("replaying")},
                                           {"done (replay)", QT_TR_NOOP("done (replay)")}};
    for (const auto& n : names)
        if (state == QLatin1String(n[0]))
            return tr(n[1]);
    return state;
}

void MainWindow::showState(const QString& state) {
    stateLabel_->setText(tr("State: %1").arg(stateDisplayName(state)));
    if (state == QLatin1String("idle")) {
        positionLabel_->setText(tr("position –"));
        timeLabel_->setText(tr("elapsed – · remaining –"));
        rateLabel_->setText(tr("– Hz"));
        droppedLabel_->setText(tr("dropped 0"));
    }
    updateActions();
}

// LiveView has drawn the final result and the state by now; what is left is the window's own: the notes go
// into session.json, the session into the recent list, and one line into the log and the status bar.
void MainWindow::onFinished(const QString& state, const QString& message) {
    if (experiment_) {
        saveNotesToSession();
        if (!sessionDir_.isEmpty())
            addRecent(sessionDir_);
    }
    if (live_->isStaticPlan() && !lastEstimate_.valid && live_->allanFit().ok) {
        // A static run's result is the sensor's noise, not a heading: say so where the heading would be.
        // The terms as the CLI and the report state them (an unresolved B is an upper limit, not 0).
        const QString point = QLocale().decimalPoint();
        const char dp = point.size() == 1 && point[0].unicode() < 128 ? char(point[0].unicode()) : '.';
        const auto term = [&](allan::Term t) {
            const analysis::NoiseTermText n =
                analysis::noiseTermText(live_->allanFit(), t, analysis::TermStyle::Unicode, dp);
            // The symbol, value and unit are the CLI's; the words in the UI language.
            return n.resolved ? QString::fromStdString(n.statement)
                              : tr("%1 %2 %3 (not resolved: upper limit)")
                                    .arg(QString::fromStdString(n.symbol), QString::fromStdString(n.value),
                                         QString::fromStdString(n.unit));
        };
        // The symbols alone, so the line fits a narrow dock (the Allan box names them).
        const QString terms =
            QStringLiteral("%1, %2").arg(term(allan::AngleRandomWalk), term(allan::BiasInstability));
        compass_->setNoHeadingText(tr("Static run: no heading"), terms);
        compass_->setToolTip(terms);
    }
    // A positions run whose result is invalid (the stream's last estimate) has no heading, whatever an
    // earlier dwell suggested: the compass and the banner say so, with the reason.
    const HeadingEstimate& outcome = live_->finalResult();
    if (!live_->isStaticPlan() && !outcome.method.empty() && !outcome.valid) {
        lastEstimate_ = outcome;
        compass_->setEstimate(outcome);
        level_->setTilt(outcome.tilt);
        rateAngle_->setEstimate(outcome);
        showNoHeading(QString::fromStdString(outcome.error));
    }
    const HeadingEstimate& last = lastEstimate_; // the stream's final result, or a re-analysis of it
    const QLocale l;
    const QString result =
        last.valid ? tr("heading %1° ± %2° (1σ)")
                         .arg(l.toString(last.heading_deg, 'f', 2), l.toString(last.sigma_deg, 'f', 2))
                   : tr("no heading");
    logInfo(state == QLatin1String("done") ? stream::EventKind::Info : stream::EventKind::Error,
            tr("Finished: %1 — %2%3")
                .arg(stateDisplayName(state), result,
                     message.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(message)));
    statusBar()->showMessage(tr("Finished: %1").arg(result), 15000);
    if (experiment_) // a live run, not a replay: tell an operator who is not looking
        gui::announceRunEnd(this,
                            state == QLatin1String("done")
                                ? tr("NorthSeek: run finished")
                                : tr("NorthSeek: run ended: %1").arg(stateDisplayName(state)),
                            message.isEmpty() ? result : QStringLiteral("%1 (%2)").arg(result, message),
                            state != QLatin1String("done"));
    updateActions();
    emit runFinished(state, message);
}

void MainWindow::updatePrediction() {
    plan_->setNoiseModel(devices_->sensorNoise(), devices_->sensorName());
    // A three-axis IMU (the protocol says so, as it decides what the session records) gives x and y.
    const QString protocol = devices_->simulated() ? devices_->simulatedSettings().gyroProtocol
                                                   : devices_->deviceSettings().gyroProtocol;
    plan_->setGyroAxes(io::gyroProtocolIsImu(protocol) ? 2 : 1);
    std::vector<double> t, s;
    const double end = plan_->planTotalTimeS();
    // Only the plan's own span, so the live estimates fill the convergence plot.
    for (std::size_t i = 0; i < plan_->predictedTimeS().size(); ++i)
        if (plan_->predictedTimeS()[i] <= end * 1.05) {
            t.push_back(plan_->predictedTimeS()[i]);
            s.push_back(plan_->predictedSigmaDeg()[i]);
        }
    convergence_->setPredictedSigma(t, s);
    const auto p = plan_->plan();
    convergence_->setTargetSigma(p && p->target_sigma_deg > 0 ? p->target_sigma_deg
                                                              : plan_->predictionTargetDeg());
}

void MainWindow::logEvent(const stream::Event& e) {
    auto* item = new QTreeWidgetItem(log_);
    item->setText(0, std::isfinite(e.t_s) ? hms(e.t_s) : QStringLiteral("–"));
    item->setText(1, eventKindDisplayName(e.kind));
    // events.csv's English kind and message, for a language switched while the row is shown (retranslateUi).
    item->setData(1, Qt::UserRole, static_cast<int>(e.kind));
    item->setData(3, Qt::UserRole, e.message);
    // An event that changes the result: the sequencer says so with a leading "warning:" (events.csv keeps
    // the row as it is); the operator sees it as a banner and as a caveat on the heading.
    static const QLatin1String kWarning("warning:");
    const bool warning = e.message.startsWith(kWarning, Qt::CaseInsensitive);
    if (warning)
        showWarning(widgets::eventMessageText(e.message.mid(kWarning.size()).trimmed()));
    item->setText(2, e.position >= 0 ? QString::number(e.position + 1) : QString());
    item->setText(3, widgets::eventMessageText(e.message));
    item->setToolTip(3, item->text(3));
    if (e.isProblem() || warning)
        for (int c = 0; c < 4; ++c)
            item->setForeground(c, warning ? QColor(200, 120, 0) : QColor(210, 50, 50));
    log_->scrollToItem(item);
}

QString MainWindow::eventKindDisplayName(stream::EventKind kind) {
    switch (kind) {
    case stream::EventKind::State:
        return tr("state", "event kind");
    case stream::EventKind::Move:
        return tr("move", "event kind");
    case stream::EventKind::Position:
        return tr("position", "event kind");
    case stream::EventKind::Fault:
        return tr("fault", "event kind");
    case stream::EventKind::Recovery:
        return tr("recovery", "event kind");
    case stream::EventKind::Estimate:
        return tr("estimate", "event kind");
    case stream::EventKind::Info:
        return tr("info", "event kind");
    case stream::EventKind::Error:
        return tr("error", "event kind");
    }
    return stream::eventKindName(kind);
}

void MainWindow::logInfo(stream::EventKind kind, const QString& message) {
    live_->addInfo(kind, message); // shares the log's cap and time column; drawn through eventAdded
}
