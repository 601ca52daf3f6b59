#include "app/gui/main_window.h"

#include "core/analysis/analysis.h"
#include "core/experiment/plan_analysis.h"
#include "core/math/allan/allan.h"
#include "core/math/allan/noise_fit.h"
#include "core/math/allan/streaming.h"
#include "core/math/filter/paper_rate_filter.h"
#include "core/math/units.h"
#include "core/version.h"
#include "widgets/compass/compass_dial.h"
#include "widgets/panels/device_panel.h"
#include "widgets/panels/plan_panel.h"
#include "widgets/plots/allan_plot.h"
#include "widgets/plots/heading_convergence_plot.h"
#include "widgets/plots/rate_angle_plot.h"
#include "widgets/plots/rate_time_plot.h"
#include "widgets/theme/theme.h"
#ifdef NORTHSEEK_HAVE_REPORT
#include "widgets/report/report.h"
#endif

#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QSaveFile>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace northseek;
namespace xp = northseek::experiment;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaxRecent = 8;
constexpr int kMaxLogRows = 5000;

QString hms(double s) {
    if (!std::isfinite(s) || s < 0)
        return QStringLiteral("–");
    const long t = std::lround(s);
    return QStringLiteral("%1:%2:%3")
        .arg(t / 3600)
        .arg((t / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(t % 60, 2, 10, QLatin1Char('0'));
}

QDockWidget* dock(QMainWindow* w, const QString& title, const QString& name, QWidget* content) {
    auto* d = new QDockWidget(title, w);
    d->setObjectName(name); // saveState() needs names
    d->setWidget(content);
    d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                   QDockWidget::DockWidgetClosable);
    return d;
}
} // namespace

// What the window derives from the sample stream, live or replayed.
struct MainWindow::Stream {
    filter::PaperRateFilter filter;
    Phase lastPhase = Phase::Unknown;
    int lastPosition = -2;
    double firstT = kNaN, lastT = kNaN;
    quint64 samples = 0, dropped = 0, gaps = 0;
    std::uint64_t lastSeq = 0;
    bool haveSeq = false;
    std::vector<double> filtered;
    // Allan: live over a static run; over the longest dwell so far for a positions run.
    std::unique_ptr<allan::StreamingAllan> streaming;
    std::vector<double> dwellRates;
    std::size_t longestDwell = 0;
    double tau0 = 0.0;
    QElapsedTimer allanClock;
    bool staticPlan = false;
    double plannedDurationS = 0.0;
};

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), stream_(std::make_unique<Stream>()) {
    setObjectName(QStringLiteral("MainWindow"));
    setWindowTitle(tr("NorthSeek"));
    buildUi();
    buildMenus();
    resize(1560, 960);
    loadSettings();
    restoreLayout();
    updatePrediction();
    updateActions();
    onState(QStringLiteral("idle"));
}

MainWindow::~MainWindow() {
    // Stop the run before the views it feeds are gone.
    if (experiment_)
        experiment_->disconnect(this);
    if (replay_)
        replay_->disconnect(this);
    experiment_.reset();
    replay_.reset();
}

void MainWindow::buildUi() {
    using namespace northseek::widgets;
    setDockNestingEnabled(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                   QMainWindow::AllowNestedDocks);

    // Centre: rate against time, with its trace switches.
    auto* centre = new QWidget(this);
    auto* cl = new QVBoxLayout(centre);
    cl->setContentsMargins(4, 2, 4, 2);
    auto* toggles = new QHBoxLayout;
    rateTime_ = new RateTimePlot(centre);
    auto toggle = [&](const QString& text, bool on, auto setter) {
        auto* c = new QCheckBox(text, centre);
        c->setChecked(on);
        connect(c, &QCheckBox::toggled, rateTime_, setter);
        toggles->addWidget(c);
        return c;
    };
    toggle(tr("Raw rate"), true, &RateTimePlot::setRawVisible);
    toggle(tr("Filtered rate"), true, &RateTimePlot::setFilteredVisible);
    toggle(tr("Table angle"), true, &RateTimePlot::setTableAngleVisible);
    toggle(tr("Phases"), true, &RateTimePlot::setPhasesVisible);
    auto* showAll = new QCheckBox(tr("Follow"), centre);
    showAll->setChecked(true);
    showAll->setToolTip(tr("Show the whole run as it grows (wheel zoom or drag stops following)"));
    connect(showAll, &QCheckBox::toggled, this, [this](bool on) {
        if (on)
            rateTime_->showAll();
    });
    toggles->addWidget(showAll);
    toggles->addStretch(1);
    auto* hint = new QLabel(tr("Wheel: zoom time · drag: pan · double-click: all"), centre);
    hint->setEnabled(false);
    toggles->addWidget(hint);
    cl->addLayout(toggles);
    cl->addWidget(rateTime_, 1);
    setCentralWidget(centre);

    devices_ = new DevicePanel(this);
    plan_ = new PlanPanel(this);
    auto scrolled = [this](QWidget* w) {
        auto* s = new QScrollArea(this);
        s->setWidget(w);
        s->setWidgetResizable(true);
        s->setFrameShape(QFrame::NoFrame);
        return s;
    };
    devicesDock_ = dock(this, tr("Devices"), QStringLiteral("devicesDock"), scrolled(devices_));
    planDock_ = dock(this, tr("Plan"), QStringLiteral("planDock"), scrolled(plan_));
    compass_ = new CompassDial(this);
    compassDock_ = dock(this, tr("Heading"), QStringLiteral("compassDock"), compass_);
    convergence_ = new HeadingConvergencePlot(this);
    convergenceDock_ = dock(this, tr("Heading convergence"), QStringLiteral("convergenceDock"), convergence_);
    rateAngle_ = new RateAnglePlot(this);
    angleDock_ = dock(this, tr("Rate vs table angle"), QStringLiteral("angleDock"), rateAngle_);
    allan_ = new AllanPlot(this);
    allanDock_ = dock(this, tr("Allan deviation"), QStringLiteral("allanDock"), allan_);
    log_ = new QTreeWidget(this);
    log_->setColumnCount(4);
    log_->setHeaderLabels({tr("Gyro time"), tr("Kind"), tr("Position"), tr("Message")});
    log_->setRootIsDecorated(false);
    log_->setUniformRowHeights(true);
    log_->setAlternatingRowColors(true);
    log_->header()->setStretchLastSection(true);
    log_->setColumnWidth(0, 76);
    log_->setColumnWidth(1, 68);
    log_->setColumnWidth(2, 56);
    logDock_ = dock(this, tr("Event log"), QStringLiteral("logDock"), log_);
    notes_ = new QPlainTextEdit(this);
    notes_->setPlaceholderText(tr("Operator notes: saved in the session (session.json) when the run ends."));
    notesDock_ = dock(this, tr("Notes"), QStringLiteral("notesDock"), notes_);

    addDockWidget(Qt::LeftDockWidgetArea, planDock_);
    tabifyDockWidget(planDock_, devicesDock_);
    planDock_->raise();
    addDockWidget(Qt::RightDockWidgetArea, compassDock_);
    splitDockWidget(compassDock_, convergenceDock_, Qt::Vertical);
    addDockWidget(Qt::BottomDockWidgetArea, angleDock_);
    splitDockWidget(angleDock_, allanDock_, Qt::Horizontal);
    splitDockWidget(allanDock_, logDock_, Qt::Horizontal);
    tabifyDockWidget(logDock_, notesDock_);
    logDock_->raise();
    resizeDocks({planDock_, compassDock_}, {390, 400}, Qt::Horizontal);
    resizeDocks({compassDock_, convergenceDock_}, {300, 420}, Qt::Vertical);
    resizeDocks({angleDock_}, {330}, Qt::Vertical);
    resizeDocks({angleDock_, allanDock_, logDock_}, {420, 420, 300}, Qt::Horizontal);

    // Status bar: state, position k/N, elapsed/remaining, sample rate, dropped frames.
    stateLabel_ = new QLabel(this);
    positionLabel_ = new QLabel(this);
    timeLabel_ = new QLabel(this);
    rateLabel_ = new QLabel(this);
    droppedLabel_ = new QLabel(this);
    for (QLabel* l : {stateLabel_, positionLabel_, timeLabel_, rateLabel_, droppedLabel_}) {
        l->setContentsMargins(6, 0, 6, 0);
        statusBar()->addPermanentWidget(l);
    }
    statusBar()->setSizeGripEnabled(true);

    connect(devices_, &DevicePanel::changed, this, [this] { updatePrediction(); });
    connect(plan_, &PlanPanel::planChanged, this, [this] {
        updatePrediction();
        updateActions();
    });
}

void MainWindow::buildMenus() {
    auto* file = menuBar()->addMenu(tr("&File"));
    auto* openAct = file->addAction(tr("&Open session…"), QKeySequence::Open, this, [this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Open session folder"), plan_->outputDir());
        if (dir.isEmpty())
            return;
        QString err;
        if (!openSession(dir, &err))
            QMessageBox::warning(this, tr("Open session"), err);
    });
    openAct->setToolTip(tr("Replay a recorded session into the plots"));
    file->addAction(tr("Open gyro &log (CSV)…"), this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Open gyro log"), plan_->outputDir(),
                                                       tr("Gyro logs (*.csv)"));
        if (f.isEmpty())
            return;
        QString err;
        if (!openSession(f, &err))
            QMessageBox::warning(this, tr("Open gyro log"), err);
    });
    recentMenu_ = file->addMenu(tr("&Recent sessions"));
    file->addSeparator();
    exportAct_ = file->addAction(tr("&Export report…"), this, [this] { exportReport(); });
    exportAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    file->addAction(tr("Save &screenshot…"), this, [this] {
        const QString f = QFileDialog::getSaveFileName(
            this, tr("Save screenshot"), QStringLiteral("northseek.png"), tr("PNG images (*.png)"));
        if (!f.isEmpty() && !saveScreenshot(f))
            QMessageBox::warning(this, tr("Save screenshot"), tr("Could not write %1.").arg(f));
    });
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    auto* run = menuBar()->addMenu(tr("&Run"));
    startAct_ = run->addAction(tr("&Start"), this, [this] {
        QString err;
        if (!startRun(&err))
            QMessageBox::warning(this, tr("Start"), err);
    });
    startAct_->setShortcut(QKeySequence(Qt::Key_F5));
    pauseAct_ = run->addAction(tr("&Pause"), this, [this] { pauseRun(); });
    pauseAct_->setShortcut(QKeySequence(Qt::Key_F6));
    resumeAct_ = run->addAction(tr("&Resume"), this, [this] { resumeRun(); });
    resumeAct_->setShortcut(QKeySequence(Qt::Key_F7));
    abortAct_ = run->addAction(tr("&Abort"), this, [this] { abortRun(true); });
    abortAct_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
    for (QAction* a : {startAct_, pauseAct_, resumeAct_, abortAct_})
        a->setToolTip(QStringLiteral("%1 (%2)").arg(a->text().remove(QLatin1Char('&')),
                                                    a->shortcut().toString(QKeySequence::NativeText)));

    auto* bar = addToolBar(tr("Run"));
    bar->setObjectName(QStringLiteral("runToolBar"));
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    startAct_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    pauseAct_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
    resumeAct_->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
    abortAct_->setIcon(style()->standardIcon(QStyle::SP_MediaStop));
    bar->addActions({startAct_, pauseAct_, resumeAct_, abortAct_});

    analysisMenu_ = menuBar()->addMenu(tr("&Analysis"));
    reanalyzeAct_ = analysisMenu_->menuAction();
    const std::pair<QString, QString> methods[] = {
        {QStringLiteral("fit"), tr("N-position &fit")},
        {QStringLiteral("four-position"), tr("F&our-position")},
        {QStringLiteral("two-position"), tr("&Two-position (paper)")},
        {QStringLiteral("continuous"), tr("&Continuous rotation")}};
    for (const auto& [id, text] : methods) {
        const QString m = id;
        analysisMenu_->addAction(tr("Re-analyze: %1").arg(text), this, [this, m] { reanalyze(m); });
    }
    analysisMenu_->addSeparator();
    auto* rawPoints = analysisMenu_->addAction(tr("Show raw points in rate vs angle"));
    rawPoints->setCheckable(true);
    connect(rawPoints, &QAction::toggled, rateAngle_, &widgets::RateAnglePlot::setRawPointsVisible);
    auto* ciBars = analysisMenu_->addAction(tr("Allan confidence as bars"));
    ciBars->setCheckable(true);
    connect(ciBars, &QAction::toggled, this, [this](bool bars) {
        allan_->setCiStyle(bars ? widgets::AllanPlot::CiStyle::Bars : widgets::AllanPlot::CiStyle::Band);
    });

    auto* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* d : {planDock_, devicesDock_, compassDock_, convergenceDock_, angleDock_, allanDock_,
                           logDock_, notesDock_})
        view->addAction(d->toggleViewAction());
    view->addSeparator();
    view->addAction(tr("Show the &Allan view"), this, [this] { showAllanView(); });

    auto* settings = menuBar()->addMenu(tr("&Settings"));
    auto* theme = settings->addMenu(tr("&Theme"));
    auto* themes = new QActionGroup(this);
    const QString currentTheme =
        QSettings().value(QStringLiteral("ui/theme"), QStringLiteral("system")).toString();
    const std::pair<QString, QString> themeItems[] = {{QStringLiteral("system"), tr("Follow the system")},
                                                      {QStringLiteral("light"), tr("Light")},
                                                      {QStringLiteral("dark"), tr("Dark")}};
    for (const auto& [id, text] : themeItems) {
        QAction* a = theme->addAction(text);
        a->setCheckable(true);
        a->setChecked(id == widgets::themeToString(widgets::themeFromString(currentTheme)));
        themes->addAction(a);
        const QString name = id;
        connect(a, &QAction::triggered, this, [name] {
            QSettings().setValue(QStringLiteral("ui/theme"), name);
            widgets::applyTheme(*qApp, widgets::themeFromString(name));
        });
    }
    auto* lang = settings->addMenu(tr("&Language"));
    auto* langs = new QActionGroup(this);
    const QString currentLang = QSettings().value(QStringLiteral("ui/language")).toString();
    const std::pair<QString, QString> langItems[] = {
        {QString(), tr("Follow the system")},
        {QStringLiteral("en"), QStringLiteral("English")},
        {QStringLiteral("de"), QStringLiteral("Deutsch")},
        {QStringLiteral("zh_CN"), QStringLiteral("中文 (简体)")}};
    for (const auto& [id, text] : langItems) {
        QAction* a = lang->addAction(text);
        a->setCheckable(true);
        a->setChecked(id == currentLang);
        langs->addAction(a);
        const QString code = id;
        connect(a, &QAction::triggered, this, [this, code] {
            QSettings().setValue(QStringLiteral("ui/language"), code);
            statusBar()->showMessage(tr("The language changes at the next start."), 8000);
        });
    }

    auto* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About NorthSeek"), this, [this] {
        QMessageBox::about(this, tr("About NorthSeek"),
                           tr("%1\nNorth finding with a MEMS gyroscope on a turntable.")
                               .arg(QString::fromStdString(northseek::versionLine("NorthSeek"))));
    });
    rebuildRecentMenu();
}

// ---------------------------------------------------------------------------------------------------------
// Run control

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
    return state_;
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
    const QString out = plan_->outputDir();
    if (out.isEmpty() || !QDir().mkpath(out))
        return fail(tr("Cannot create the session folder %1.").arg(out));

    if (replay_) {
        replay_->stop();
        replay_->disconnect(this);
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

    resetViews();
    runPlan_ = *plan;
    runLatitude_ = cfg.latitude_deg;
    stream_->staticPlan = plan->scheme == xp::Scheme::Static;
    if (stream_->staticPlan)
        showAllanView(); // a static run is for the Allan deviation: give it the room
    else
        angleDock_->show();
    stream_->plannedDurationS = xp::planDataTimeS(*plan);
    if (devices_->simulated())
        convergence_->setTrueHeading(cfg.sim.heading_deg);

    experiment_ = std::make_unique<xp::Experiment>(cfg);
    xp::Experiment* x = experiment_.get();
    connect(x, &xp::Experiment::samplesReady, this, &MainWindow::onSamples);
    connect(x, &xp::Experiment::estimateUpdated, this, &MainWindow::onEstimate);
    connect(x, &xp::Experiment::progress, this, &MainWindow::onProgress);
    connect(x, &xp::Experiment::eventRaised, this, &MainWindow::logEvent);
    connect(x, &xp::Experiment::stateChanged, this,
            [this](xp::Sequencer::State s, xp::Sequencer::State) { onState(xp::Sequencer::stateName(s)); });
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
    connect(x, &xp::Experiment::finished, this,
            [this](xp::Sequencer::State s, const QString& m) { onFinished(xp::Sequencer::stateName(s), m); });
    QString err;
    if (!x->start(&err)) {
        experiment_->disconnect(this);
        experiment_.reset();
        updateActions();
        return fail(err.isEmpty() ? tr("The run could not start.") : err);
    }
    sessionDir_ = x->sessionDir();
    devicesDock_->raise(); // connection state, identities and frame counts matter while it runs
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
    if (!replay->open(path, kNaN, &err)) {
        if (error)
            *error = err.isEmpty() ? tr("Cannot open %1.").arg(path) : err;
        return false;
    }
    experiment_.reset();
    replay_ = std::move(replay);
    resetViews();
    runPlan_ = replay_->plan();
    runLatitude_ = replay_->latitudeDeg();
    stream_->staticPlan = runPlan_.scheme == xp::Scheme::Static;
    if (stream_->staticPlan)
        showAllanView();
    else
        angleDock_->show();
    stream_->plannedDurationS = xp::planDataTimeS(runPlan_);
    sessionDir_ = QFileInfo(path).isDir() ? QFileInfo(path).absoluteFilePath() : QString();
    const QJsonObject sj = replay_->sessionJson();
    {
        const QSignalBlocker b(notes_);
        notes_->setPlainText(sj.value(QLatin1String("notes")).toString());
    }
    xp::Replay* r = replay_.get();
    connect(r, &xp::Replay::samplesReady, this, &MainWindow::onSamples);
    connect(r, &xp::Replay::estimateUpdated, this, &MainWindow::onEstimate);
    connect(r, &xp::Replay::progress, this, &MainWindow::onProgress);
    connect(r, &xp::Replay::eventRaised, this, &MainWindow::logEvent);
    connect(r, &xp::Replay::finished, this,
            [this](xp::Sequencer::State s, const QString& m) { onFinished(xp::Sequencer::stateName(s), m); });
    setWindowTitle(tr("NorthSeek — %1 (replay)").arg(QFileInfo(path).fileName()));
    logInfo(stream::EventKind::Info, tr("Replaying %1 (%2 samples)").arg(path).arg(r->samples().size()));
    if (!sessionDir_.isEmpty())
        addRecent(sessionDir_);
    onState(QStringLiteral("replay"));
    r->play(0.0);
    updateActions();
    return true;
}

void MainWindow::showAllanView() {
    allanDock_->show();
    allanDock_->raise();
    // A static run has no positions: its rate-vs-angle view would only take room (View menu brings it back).
    if (stream_->staticPlan)
        angleDock_->hide();
    // Give the Allan plot the room of the bottom row.
    resizeDocks({angleDock_, allanDock_, logDock_}, {260, 760, 260}, Qt::Horizontal);
}

// ---------------------------------------------------------------------------------------------------------
// Stream consumers

void MainWindow::resetViews() {
    rateTime_->clear();
    rateAngle_->clear();
    allan_->clear();
    convergence_->clear();
    convergence_->setTrueHeading(kNaN);
    compass_->clear();
    devices_->resetStatus();
    log_->clear();
    lastEstimate_ = HeadingEstimate{};
    finished_ = false;
    stream_ = std::make_unique<Stream>();
    stream_->allanClock.start();
    updatePrediction();
}

void MainWindow::onSamples(const QVector<Sample>& batch) {
    Stream& s = *stream_;
    if (batch.isEmpty())
        return;
    s.filtered.resize(static_cast<std::size_t>(batch.size()));
    std::vector<double> fresh; // rates for the Allan engine from this batch
    for (int i = 0; i < batch.size(); ++i) {
        const Sample& x = batch[i];
        // The paper's filter smooths within one position: it restarts when the table arrives at a new one,
        // and shows nothing while the table moves (its lag would smear the step).
        const bool moving = x.phase == Phase::Move;
        if (x.position != s.lastPosition || (s.lastPhase == Phase::Move && !moving)) {
            filter::PaperRateFilter::Options o;
            o.initial_rate_dps = x.rate_dps;
            s.filter = filter::PaperRateFilter(o);
        }
        s.filtered[static_cast<std::size_t>(i)] = moving ? kNaN : s.filter.update(x.rate_dps);
        // Dwell bookkeeping for the Allan view of positions runs.
        const bool dwell = x.phase == Phase::Dwell || (s.staticPlan && x.phase != Phase::Move);
        if (s.staticPlan) {
            if (dwell)
                fresh.push_back(x.rate_dps);
        } else if (dwell) {
            s.dwellRates.push_back(x.rate_dps);
        } else if (!s.dwellRates.empty()) {
            if (s.dwellRates.size() > s.longestDwell && s.tau0 > 0.0 && s.dwellRates.size() >= 200) {
                s.longestDwell = s.dwellRates.size();
                const long maxM = allan::maxClusterSize(allan::Deviation::OADEV, s.dwellRates.size());
                const allan::AllanCurve c = allan::oadev(s.dwellRates, s.tau0, allan::octaveGrid(maxM));
                allan_->setCurve(c.tau, c.dev, c.ciLow, c.ciHigh);
                const allan::NoiseFit fit = allan::fitNoiseModel(c);
                if (fit.ok)
                    allan_->setNoiseModel(fit.model, fit.sigma);
            }
            s.dwellRates.clear();
        }
        s.lastPhase = x.phase;
        s.lastPosition = x.position;
        if (s.haveSeq && x.seq > s.lastSeq + 1) {
            s.dropped += x.seq - s.lastSeq - 1;
            ++s.gaps;
        }
        s.lastSeq = x.seq;
        s.haveSeq = true;
    }
    if (!std::isfinite(s.firstT))
        s.firstT = batch.front().t_s;
    if (s.tau0 <= 0.0 && batch.size() >= 2) {
        const double dt = (batch.back().t_s - batch.front().t_s) / (batch.size() - 1);
        if (dt > 0.0)
            s.tau0 = dt;
    }
    s.lastT = batch.back().t_s;
    s.samples += static_cast<quint64>(batch.size());
    rateTime_->appendSamples(batch.constData(), static_cast<std::size_t>(batch.size()), s.filtered.data());
    rateAngle_->appendRawSamples(batch.constData(), static_cast<std::size_t>(batch.size()));

    if (s.staticPlan && s.tau0 > 0.0 && !fresh.empty()) {
        if (!s.streaming) {
            const double expected = std::max(s.plannedDurationS / s.tau0, 1000.0);
            const long maxM =
                allan::maxClusterSize(allan::Deviation::OADEV, static_cast<std::size_t>(expected));
            s.streaming = std::make_unique<allan::StreamingAllan>(s.tau0, allan::octaveGrid(maxM));
        }
        s.streaming->push(fresh.data(), fresh.size());
        // The curve and its fit at 2 Hz: plenty for a curve that changes slowly.
        if (s.allanClock.elapsed() > 500) {
            s.allanClock.restart();
            const allan::AllanCurve c = s.streaming->curve();
            allan_->setCurve(c.tau, c.dev, c.ciLow, c.ciHigh);
            if (c.tau.size() >= 4) {
                const allan::NoiseFit fit = allan::fitNoiseModel(c);
                if (fit.ok)
                    allan_->setNoiseModel(fit.model, fit.sigma);
            }
        }
    }
    const double span = s.lastT - s.firstT;
    const double hz = span > 0 ? static_cast<double>(s.samples - 1) / span : 0.0;
    rateLabel_->setText(tr("%1 Hz").arg(hz, 0, 'f', 1));
    droppedLabel_->setText(tr("dropped %1").arg(s.dropped));
    devices_->setStreamStats(hz, s.samples, s.dropped, s.gaps);
}

void MainWindow::onEstimate(const HeadingEstimate& e) {
    if (!e.valid)
        return;
    lastEstimate_ = e;
    compass_->setEstimate(e);
    rateAngle_->setEstimate(e);
    const double elapsed = std::isfinite(stream_->firstT) ? stream_->lastT - stream_->firstT : 0.0;
    convergence_->appendEstimate(elapsed, e);
}

void MainWindow::onProgress(int position, int count, double elapsedS, double remainingS) {
    positionLabel_->setText(count > 0 ? tr("position %1/%2").arg(std::min(position + 1, count)).arg(count)
                                      : tr("position –"));
    timeLabel_->setText(tr("elapsed %1 · remaining %2").arg(hms(elapsedS), hms(remainingS)));
}

// The sequencer's state names (as in events.csv) in the user's language.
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

void MainWindow::onState(const QString& state) {
    state_ = state;
    const QString shown = stateDisplayName(state);
    stateLabel_->setText(tr("State: %1").arg(shown));
    if (state == QLatin1String("idle")) {
        positionLabel_->setText(tr("position –"));
        timeLabel_->setText(tr("elapsed – · remaining –"));
        rateLabel_->setText(tr("– Hz"));
        droppedLabel_->setText(tr("dropped 0"));
    }
    updateActions();
}

void MainWindow::onFinished(const QString& state, const QString& message) {
    finished_ = true;
    if (experiment_) {
        const HeadingEstimate r = experiment_->result();
        if (r.valid)
            onEstimate(r);
        saveNotesToSession();
        if (!sessionDir_.isEmpty())
            addRecent(sessionDir_);
    } else if (replay_ && stream_->staticPlan == false && !replay_->samples().empty() &&
               !lastEstimate_.valid) {
        const HeadingEstimate r =
            xp::estimateForPlan(runPlan_, replay_->samples(), runLatitude_, replay_->sensorNoise());
        if (r.valid)
            onEstimate(r);
    }
    // A static run's final Allan curve over every sample (the streaming one is the same numbers, so this just
    // makes sure the last point is drawn).
    if (stream_->streaming) {
        const allan::AllanCurve c = stream_->streaming->curve();
        allan_->setCurve(c.tau, c.dev, c.ciLow, c.ciHigh);
        const allan::NoiseFit fit = allan::fitNoiseModel(c);
        if (fit.ok)
            allan_->setNoiseModel(fit.model, fit.sigma);
    }
    onState(state == QLatin1String("done") && replay_ ? QStringLiteral("done (replay)") : state);
    const QString result = lastEstimate_.valid ? tr("heading %1° ± %2° (1σ)")
                                                     .arg(lastEstimate_.heading_deg, 0, 'f', 2)
                                                     .arg(lastEstimate_.sigma_deg, 0, 'f', 2)
                                               : tr("no heading");
    logInfo(state == QLatin1String("done") ? stream::EventKind::Info : stream::EventKind::Error,
            tr("Finished: %1 — %2%3")
                .arg(state, result, message.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(message)));
    statusBar()->showMessage(tr("Finished: %1").arg(result), 15000);
    updateActions();
    emit runFinished(state, message);
}

// ---------------------------------------------------------------------------------------------------------

void MainWindow::updatePrediction() {
    plan_->setNoiseModel(devices_->sensorNoise(), devices_->sensorName());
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

void MainWindow::updateActions() {
    const bool running = isRunning();
    const bool paused = running && experiment_->state() == xp::Sequencer::State::Paused;
    startAct_->setEnabled(!running && plan_->plan().has_value());
    pauseAct_->setEnabled(running && !paused);
    resumeAct_->setEnabled(paused);
    abortAct_->setEnabled(running);
    devices_->setEditable(!running);
    plan_->setEditable(!running);
#ifdef NORTHSEEK_HAVE_REPORT
    exportAct_->setEnabled(!running && !sessionDir_.isEmpty());
#else
    exportAct_->setEnabled(false);
    exportAct_->setToolTip(tr("This build has no report writer."));
#endif
    analysisMenu_->setEnabled(!running);
}

void MainWindow::reanalyze(const QString& method) {
    const std::vector<Sample>* samples = nullptr;
    if (replay_)
        samples = &replay_->samples();
    else if (experiment_ && experiment_->sequencer())
        samples = &experiment_->sequencer()->recordedSamples();
    if (!samples || samples->empty()) {
        statusBar()->showMessage(tr("Nothing to analyze: run a plan or open a session first."), 8000);
        return;
    }
    const double lat = plan_->latitudeDeg();
    // The whole stream as recorded, through the one analysis path (as `analyze` reads samples.csv).
    const auto m = analysis::parseMethod(method.toStdString());
    const HeadingEstimate e =
        analysis::analyze(*samples, xp::planAnalysisOptions(runPlan_, lat, devices_->sensorNoise(),
                                                            m.value_or(analysis::Method::Default)))
            .first();
    if (!e.valid) {
        logInfo(stream::EventKind::Error,
                tr("Re-analysis (%1) failed: %2").arg(method, QString::fromStdString(e.error)));
        compass_->setEstimate(e);
        return;
    }
    lastEstimate_ = e;
    compass_->setEstimate(e);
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
    if (sessionDir_.isEmpty())
        return;
    const QString path = QDir(sessionDir_).filePath(QStringLiteral("session.json"));
    QFile in(path);
    if (!in.open(QIODevice::ReadOnly))
        return;
    QJsonObject o = QJsonDocument::fromJson(in.readAll()).object();
    in.close();
    if (o.isEmpty() || o.value(QLatin1String("notes")).toString() == notes_->toPlainText())
        return;
    o.insert(QStringLiteral("notes"), notes_->toPlainText());
    QSaveFile out(path); // atomic: a crash leaves the old file, never half of one
    if (out.open(QIODevice::WriteOnly)) {
        out.write(QJsonDocument(o).toJson());
        out.commit();
    }
}

void MainWindow::logEvent(const stream::Event& e) {
    auto* item = new QTreeWidgetItem(log_);
    item->setText(0, std::isfinite(e.t_s) ? hms(e.t_s) : QStringLiteral("–"));
    item->setText(1, stream::eventKindName(e.kind));
    item->setText(2, e.position >= 0 ? QString::number(e.position + 1) : QString());
    item->setText(3, e.message);
    item->setToolTip(3, e.message);
    if (e.isProblem())
        for (int c = 0; c < 4; ++c)
            item->setForeground(c, QColor(210, 50, 50));
    while (log_->topLevelItemCount() > kMaxLogRows)
        delete log_->takeTopLevelItem(0);
    log_->scrollToItem(item);
}

void MainWindow::logInfo(stream::EventKind kind, const QString& message) {
    stream::Event e;
    e.t_s = stream_ && std::isfinite(stream_->lastT) ? stream_->lastT : kNaN;
    e.kind = kind;
    e.message = message;
    logEvent(e);
}

// ---------------------------------------------------------------------------------------------------------
// Settings, recent sessions, layout

QStringList MainWindow::recentSessions() const {
    return QSettings().value(QStringLiteral("sessions/recent")).toStringList();
}

void MainWindow::addRecent(const QString& dir) {
    QStringList r = recentSessions();
    r.removeAll(dir);
    r.prepend(dir);
    while (r.size() > kMaxRecent)
        r.removeLast();
    QSettings().setValue(QStringLiteral("sessions/recent"), r);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList r = recentSessions();
    for (const QString& dir : r)
        recentMenu_->addAction(dir, this, [this, dir] {
            QString err;
            if (!openSession(dir, &err))
                QMessageBox::warning(this, tr("Open session"), err);
        });
    recentMenu_->setEnabled(!r.isEmpty());
}

void MainWindow::saveSettings() {
    QSettings s;
    devices_->saveSettings(s);
    plan_->saveSettings(s);
}

void MainWindow::loadSettings() {
    QSettings s;
    devices_->loadSettings(s);
    plan_->loadSettings(s);
}

bool MainWindow::saveScreenshot(const QString& file) {
    // Draw pending plot updates first, so the picture shows what the data says now.
    for (auto* p : findChildren<widgets::PlotWidget*>())
        p->replotNow();
    return grab().save(file, "PNG");
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (isRunning() &&
        QMessageBox::question(this, tr("Quit"),
                              tr("A run is going. Abort it and quit? The data so far is kept.")) !=
            QMessageBox::Yes) {
        event->ignore();
        return;
    }
    if (isRunning())
        experiment_->abort(tr("window closed"));
    saveSettings();
    saveLayout();
    event->accept();
}

void MainWindow::restoreLayout() {
    QSettings s;
    restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(s.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::saveLayout() {
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
}
